"""The one registry of objectives: what each objective is, in one place (DESIGN.md §5).

Every reader of objectives takes them from here: the objective table (``wpfts.assess.table``: column order,
units, a failed run's NaN), the weights, surrogate and PSO (``wpfts.optimise``: the eleven of Eq. 22, which
are maximised), the workflow's checks of a weight case and of the Pareto pair (``wpfts.inputs``), the report
(``wpfts.report.page``: report units and scale) and the CLI (``wpfts evaluate``). This module imports nothing
of the package, so the optimisation stands below the simulation packages.

Adding an objective (docs/architecture.md, "Adding things"): one :class:`Objective` in :data:`REGISTRY`, and
the function it names (``source``) putting its column into the row its rule writes; the table, the weights,
the surrogate, the report and the checks then carry it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Objective:
    """One objective: ``name`` is its column in the objective table and its key in a weight case."""

    name: str
    #: the table's unit (SI, as computed)
    unit: str
    #: the report shows ``value * report_scale`` in ``report_unit``
    report_scale: float
    report_unit: str
    #: ``min``: lower is better; ``max``: higher is better (entered negated, Eq. 22)
    sense: str
    #: the rule whose output row carries it
    rule: str
    #: ``module:function`` that computes it (its rule's row builder)
    source: str
    description: str
    #: one of the paper's eleven (Eq. 22); the others are in the table only when their rule runs for every
    #: sample (the long-term wear: ``wear.profiles: all``)
    paper: bool = True

    def __post_init__(self):
        if self.sense not in ("min", "max"):
            raise ValueError(f"objective {self.name}: sense {self.sense!r} is not min or max")


REGISTRY: list[Objective] = [
    Objective("wt", "J", 1e-3, "kJ", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "tread wear index: frictional work on the tread over the track (Eq. 7)"),
    Objective("wf", "J", 1e-3, "kJ", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "flange wear index: frictional work on the flange over the track (Eq. 7)"),
    Objective("fsu", "m", 1.0, "m", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "surface fatigue index: track length with the shakedown limit exceeded (Eq. 8)"),
    Objective("Q", "N", 1e-3, "kN", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "largest wheel–rail vertical force, EN 14363 processing"),
    Objective("H", "N", 1e-3, "kN", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "largest wheelset track-shifting force, EN 14363 processing"),
    Objective("fde", "1", 1.0, "–", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "derailment coefficient Y/Q, EN 14363 processing"),
    Objective("eta", "1", 1.0, "–", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "overturning (wheel unloading) coefficient ΔQ/Q0"),
    Objective("vcr", "km/h", 1.0, "km/h", "max", "critical_speed", "wpfts.assess.stability:stability_row",
              "nonlinear critical speed, deceleration method (Sect. 3.2.1.2)"),
    Objective("Nmv", "1", 1.0, "–", "min", "track_objectives", "wpfts.assess.track_run:track_row",
              "EN 12299 mean comfort index N_MV, worst of three floor positions"),
    Objective("CCI", "1/mm", 1.0, "1/mm", "min", "track_objectives", "wpfts.assess.cci:cci_row",
              "MBS-based contact concentration index (Eq. 15)"),
    Objective("RD", "nm", 1.0, "nm", "min", "rd", "wpfts.flexible.run:rd_row",
              "wheel radial deviation of out-of-roundness growth (rigid–flexible run)"),
    Objective("wear_depth", "mm", 1.0, "mm", "min", "wear", "wpfts.wear.evolution:wear_row",
              "largest wear depth at the end of the long-term wear", paper=False),
    Objective("reprofiling_km", "km", 1.0, "km", "max", "wear", "wpfts.wear.evolution:wear_row",
              "mileage to the first reprofiling limit of the long-term wear", paper=False),
]  # fmt: skip


def objectives(paper: bool | None = None) -> tuple[Objective, ...]:
    """The registered objectives in the table's order; ``paper``: only the paper's eleven (True) or only
    the others (False)."""
    return tuple(o for o in REGISTRY if paper is None or o.paper == paper)


def names(paper: bool | None = None) -> tuple[str, ...]:
    """The names of :func:`objectives`."""
    return tuple(o.name for o in objectives(paper))


def get(name: str) -> Objective:
    """The objective ``name``; a KeyError naming the known ones otherwise."""
    for o in REGISTRY:
        if o.name == name:
            return o
    raise KeyError(f"unknown objective {name!r} (known: {', '.join(names())})")


def maximised() -> tuple[str, ...]:
    """The objectives where higher is better."""
    return tuple(o.name for o in REGISTRY if o.sense == "max")


def units() -> dict[str, str]:
    """Each objective's unit in the table."""
    return {o.name: o.unit for o in REGISTRY}


def report_scale() -> dict[str, tuple[float, str]]:
    """Each objective's report scale and unit: ``{name: (factor, unit)}``."""
    return {o.name: (o.report_scale, o.report_unit) for o in REGISTRY}


#: ``w`` in a weight case: the total wear wt + wf in place of both (Eqs. 25–26)
TOTAL_WEAR = "w"


def stability_limit_kmh(cfg: dict) -> float | None:
    """The running-stability limit on ``vcr`` of the complete config ``cfg``: ``profiles.vcr_margin`` × its
    ``vehicle.speed_kmh``, km/h; None when the margin is null (:func:`wpfts.assess.table.with_stability_limit`
    applies it)."""
    m = cfg["profiles"]["vcr_margin"]
    return None if m is None else m * cfg["vehicle"]["speed_kmh"]
