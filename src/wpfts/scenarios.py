"""Operating scenarios (issue 46): a profile scored where the fleet runs, not at one operating point.

A config's ``scenarios`` section names scenarios, each a ``weight`` (> 0) and the config keys it overrides:
the rail (profile name or file, ``mirror`` for a file whose gauge face points to +y, inclination ``cant``,
``gauge_mm``), the friction coefficient ``contact.mu``, the speed of the runs ``vehicle.speed_kmh``, the
irregularity seed ``seeds.irregularities`` and the contact tables' lateral step ``geometry.step_mm``
(:data:`OVERRIDABLE`). ``null`` (the default) is the paper's single
operating point.
Every scenario is checked when it is read (:func:`scenarios_of`): a known key, a positive weight, a
configuration the schema accepts and a rail that reads, each error naming the scenario and the key.

The aggregates of one objective over the scenarios (:func:`aggregate`): the weighted mean, and the worst
case (the largest value of an objective to minimise, the smallest of one to maximise, such as v_cr) with
the scenario that gives it; :func:`blend` reads ``weights.aggregate`` (mean, worst, or a blend of the two),
what the optimisation sees. ``wpfts evaluate --scenarios FILE`` computes them for one profile; the workflow
(``rules/scenarios.smk``) runs every profile's jobs in every scenario and joins them with
:func:`scenario_table`, the same aggregates. A scenario reuses the base configuration's jobs of a kind
(:data:`DEPENDS`) whose keys it does not change: a wet rail needs no contact tables of its own.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from wpfts.config import complete, keys_of, merge
from wpfts.errors import InputError

#: the keys a scenario may override, by section
OVERRIDABLE = {
    "rail": ("profile", "mirror", "cant", "gauge_mm"),
    "contact": ("mu",),
    "vehicle": ("speed_kmh",),
    "seeds": ("irregularities",),
    "geometry": ("step_mm",),
}
#: what the contact tables read: the rail and the tables' lateral step (a measured worn rail needs a finer
#: step than the new rails: docs/model.md §6)
_TABLES = (*(("rail", k) for k in OVERRIDABLE["rail"]), ("geometry", "step_mm"))
#: the overridable keys each kind of job depends on (the others it does not read): the irregularities, the
#: contact tables, the track run (and its objectives, CCI), the deceleration run, the rigid–flexible run
DEPENDS = {
    "track": (("seeds", "irregularities"),),
    "geometry": _TABLES,
    "run": (*_TABLES, ("contact", "mu"), ("vehicle", "speed_kmh"), ("seeds", "irregularities")),
    "stability": (*_TABLES, ("contact", "mu")),
    "rd": (*_TABLES, ("contact", "mu"), ("vehicle", "speed_kmh")),
}
#: a scenario's name: it goes into file names
NAME = re.compile(r"[A-Za-z0-9_]+")


@dataclass(frozen=True)
class Scenario:
    """One operating scenario: its name, weight and overrides (``{section: {key: value}}``)."""

    name: str
    weight: float
    overrides: dict


def _scenario(name, body) -> Scenario:
    where = f"scenarios.{name}"
    if not isinstance(name, str) or not NAME.fullmatch(name):
        raise InputError(f"{where}: a scenario's name is letters, digits and _ (it names its result files)")
    if not isinstance(body, dict):
        raise InputError(f"{where}: {body!r} is not a mapping (weight and the overridden sections)")
    w = body.get("weight")
    if isinstance(w, bool) or not isinstance(w, (int, float)) or not (math.isfinite(w) and w > 0):
        raise InputError(f"{where}.weight: {w!r}; every scenario needs a weight > 0")
    overrides = {}
    for section, keys in body.items():
        if section == "weight":
            continue
        if section not in OVERRIDABLE:
            raise InputError(f"{where}.{section}: not a section a scenario overrides ({_known()})")
        if not isinstance(keys, dict) or not keys:
            raise InputError(f"{where}.{section}: give the keys it overrides as a mapping ({_known()})")
        unknown = [k for k in keys if k not in OVERRIDABLE[section]]
        if unknown:
            raise InputError(f"{where}.{section}.{unknown[0]}: not a key a scenario overrides ({_known()})")
        overrides[section] = dict(keys)
    return Scenario(name, float(w), overrides)


def _known() -> str:
    return "known: " + ", ".join(f"{s}.{k}" for s, keys in OVERRIDABLE.items() for k in keys)


def scenarios_of(cfg: dict) -> list[Scenario]:
    """The scenarios of the complete config ``cfg``, each checked (module text); [] for ``scenarios: null``."""
    with keys_of("the configuration"):  # the schema's default: null
        section = cfg["scenarios"]
    if section is None:
        return []
    if not isinstance(section, dict) or not section:
        raise InputError("scenarios: no scenario; name at least one (or null for the paper's single operating point)")
    out = [_scenario(name, body) for name, body in section.items()]
    for s in out:
        check_rail(scenario_config(cfg, s), s.name)
    return out


def scenario_config(cfg: dict, scenario: Scenario) -> dict:
    """``cfg`` with the scenario's overrides, checked against the schema; its own ``scenarios`` section null."""
    out = merge({**cfg, "scenarios": None}, scenario.overrides)
    return complete(out, f"scenarios.{scenario.name}")


def check_rail(cfg: dict, name: str) -> None:
    """The scenario's rail reads and its track geometry builds with a new S1002."""
    from wpfts.geometry.layout import track_geometry, track_params
    from wpfts.profiles import wheel_profile

    try:
        track_geometry(wheel_profile("S1002"), **track_params(cfg))
    except InputError as e:
        raise InputError(f"scenarios.{name}.rail: {e}") from e


def aggregate(values: dict, scenarios: list[Scenario], sense: str) -> dict:
    """One objective's aggregates over ``scenarios`` from its value per scenario name (None or NaN: not
    computed, which makes every aggregate None): the weighted ``mean``, the ``worst`` value (``sense`` min: the
    largest; max: the smallest) and ``worst_scenario`` (:data:`ALL_ALIKE` when every scenario gives the same)."""
    vals = [values.get(s.name) for s in scenarios]
    if not scenarios or any(v is None or v != v for v in vals):
        return {"mean": None, "worst": None, "worst_scenario": None}
    total = sum(s.weight for s in scenarios)
    mean = sum(s.weight * v for s, v in zip(scenarios, vals)) / total
    pick = max if sense == "min" else min
    worst = pick(range(len(vals)), key=lambda i: vals[i])
    # a value the same in every scenario (e.g. no flange wear anywhere) has no scenario that drives it
    name = ALL_ALIKE if all(v == vals[0] for v in vals) else scenarios[worst].name
    return {"mean": mean, "worst": vals[worst], "worst_scenario": name}


#: :func:`aggregate`'s ``worst_scenario`` of an objective with the same value in every scenario
ALL_ALIKE = "all alike"


def same_jobs(base: dict, cfg: dict, kind: str) -> bool:
    """Whether the complete scenario config ``cfg`` runs the jobs of ``kind`` (:data:`DEPENDS`) as the base
    config ``base`` does: none of the keys they read differs."""
    return all(base[section][key] == cfg[section][key] for section, key in DEPENDS[kind])


def blend(setting) -> float:
    """``weights.aggregate`` as the share b of the worst case in (1 − b) mean + b worst."""
    if setting == "mean":
        return 0.0
    if setting == "worst":
        return 1.0
    if isinstance(setting, bool) or not isinstance(setting, (int, float)) or not 0.0 <= setting <= 1.0:
        raise InputError(f"weights.aggregate: {setting!r}; mean, worst or a blend b in [0, 1]")
    return float(setting)


def objective_kwargs(scenarios: list[Scenario], weights: dict) -> dict:
    """The keyword arguments of :func:`wpfts.optimise.recommend.recommend_profiles` that make it minimise the
    method's objective per scenario, aggregated (``weights.scenario_objective: per_scenario``); none without
    scenarios or with ``of_aggregates`` (o of the table's aggregate columns)."""
    if not scenarios or weights["scenario_objective"] != "per_scenario":
        return {}
    return {"scenarios": [(s.name, s.weight) for s in scenarios], "blend": blend(weights["aggregate"])}


def blended(agg: dict, b: float):
    """(1 − b) mean + b worst of one objective's :func:`aggregate` (None when not computed)."""
    if agg["mean"] is None:
        return None
    return agg["mean"] if b == 0.0 else agg["worst"] if b == 1.0 else (1.0 - b) * agg["mean"] + b * agg["worst"]


def scenario_table(tables: dict, scenarios: list[Scenario], b: float, key: str, objectives: list[str]):
    """One row per ``key`` (sid or pid) from each scenario's table (name → DataFrame, the same rows): every
    objective's column the blend ``b`` of its :func:`aggregate` (what the optimisation sees), beside it
    ``<objective>@<scenario>``, ``<objective>_mean``, ``<objective>_worst``, ``<objective>_worst_scenario``;
    ``status`` ok when ok in every scenario (else the first scenario's failure, named), ``feasible``,
    ``safety_ok`` and ``stability_ok`` when so in every scenario, ``vcr_reserve`` the least over the scenarios;
    the other columns are the first scenario's."""
    import numpy as np
    import pandas as pd

    from wpfts.objectives import get

    names = [s.name for s in scenarios]
    idx = {n: t.set_index(key) for n, t in tables.items()}
    first = idx[names[0]]
    out = first.copy()
    if "status" in first.columns:
        out["status"] = [_status({n: idx[n].at[k, "status"] for n in names}) for k in first.index]
        for n in names:
            out[f"status@{n}"] = idx[n]["status"]
    for flag in ("feasible", "safety_ok", "stability_ok"):
        if flag in first.columns:
            out[flag] = np.logical_and.reduce([idx[n][flag].fillna(False).astype(bool) for n in names])
            for n in names:
                out[f"{flag}@{n}"] = idx[n][flag].fillna(False).astype(bool)
    # the running-stability reserve (profiles.vcr_margin): each scenario's at its own speed, the least of them
    if "vcr_reserve" in first.columns:
        for n in names:
            out[f"vcr_limit@{n}"] = idx[n]["vcr_limit"].astype(float)
            out[f"vcr_reserve@{n}"] = idx[n]["vcr_reserve"].astype(float)
        out["vcr_reserve"] = np.minimum.reduce([idx[n]["vcr_reserve"].astype(float).to_numpy() for n in names])
    for c in [c for c in objectives if c in first.columns]:
        rows = [aggregate({n: _num(idx[n].at[k, c]) for n in names}, scenarios, get(c).sense) for k in first.index]
        out[c] = [_nan(blended(a, b)) for a in rows]
        for n in names:
            out[f"{c}@{n}"] = idx[n][c].astype(float)
        out[f"{c}_mean"] = [_nan(a["mean"]) for a in rows]
        out[f"{c}_worst"] = [_nan(a["worst"]) for a in rows]
        out[f"{c}_worst_scenario"] = [a["worst_scenario"] or "" for a in rows]
    return pd.DataFrame(out).reset_index()


def one_scenario(table, name: str, objectives: list[str]):
    """:func:`scenario_table`'s table as scenario ``name`` alone saw it: each objective, the status and the
    feasibility that scenario's (what the single-scenario optimisation reads), the other scenarios' columns
    and the aggregates dropped."""
    if not any(c.endswith(f"@{name}") for c in table.columns):
        raise InputError(f"scenario '{name}': not in the table (its columns <objective>@{name})")
    out = table.drop(columns=scenario_columns(table, objectives))
    for c in [c for c in table.columns if c.endswith(f"@{name}")]:
        out[c[: -len(name) - 1]] = table[c]
    return out


def scenario_columns(table, objectives: list[str]) -> list[str]:
    """The columns :func:`scenario_table` adds: per scenario (``…@<scenario>``) and the aggregates."""
    aggregates = {f"{c}{sfx}" for c in objectives for sfx in ("_mean", "_worst", "_worst_scenario")}
    return [c for c in table.columns if "@" in c or c in aggregates]


def _status(per: dict) -> str:
    bad = [(n, s) for n, s in per.items() if s != "ok"]
    return "ok" if not bad else f"scenario {bad[0][0]}: {bad[0][1]}"


def _num(v):
    return None if v is None or v != v else float(v)


def _nan(v):
    return float("nan") if v is None else v


def scenario_units(table, objectives: list[str]) -> dict:
    """The units of :func:`scenario_table`'s columns of each objective: the objective's own."""
    from wpfts.objectives import units

    u = units()
    return {
        col: u[c]
        for c in objectives
        if c in u
        for col in table.columns
        if col in (f"{c}_mean", f"{c}_worst") or col.startswith(f"{c}@")
    }
