"""Long-term wheel wear: the profile worn step by step over the mileage (the paper's Fig. 14 procedure).

One step: the vehicle runs the virtual track on the current profile; the wear of the run (:mod:`wpfts.wear.
archard`) is averaged over the wheels that feed the profile, smoothed (:mod:`wpfts.wear.update`) and
scaled to the mileage at which its largest depth reaches the threshold (the paper: 0.1 mm), capped at the
next mileage to be saved and the total; the profile is worn by it, and the next step runs on the worn
profile with its own contact tables. Every profile state is measured (EN 15313 Sh, Sd, qR, the EN 15302
equivalent conicity at 3 mm, the MBS-based CCI of its run), so the table has one row per state from 0 km to
the end.

Which wheels feed the profile (``wheels``): ``all`` (default) averages the eight wheels, left and right in
the wheel's own coordinate: the model has one profile for every wheel and its contact geometry is that of
a wheelset of two equal wheels; a train in service runs in both directions, so each wheelset leads as
often as it trails, and the wheels of a vehicle are reprofiled together. ``leading`` takes the first
wheelset's two wheels (the worst case when a vehicle always runs the same way round). Left and right
wheels worn separately would need a wheelset of two different profiles in the vehicle model: not done.
"""

from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from wpfts.config import keys_of
from wpfts.errors import InputError
from wpfts.objectives import names as objective_names
from wpfts.profiles.en13715 import TREAD_FLANGE_BOUNDARY_M
from wpfts.profiles.profile import Profile
from wpfts.stopping import signal_name
from wpfts.wear.archard import RunWear, WearLaw, run_wear
from wpfts.wear.implicit import PointRoots
from wpfts.wear.realisations import CHOICES as REALISATIONS
from wpfts.wear.update import arc_length, smooth_wear, worn_profile

WHEEL_CHOICES = ("all", "leading")
#: a mileage this close (in segments) below a segment's end counts as its end (the steps that end there sum to
#: it only to rounding)
SEGMENT_ROUNDING = 1e-9
STEP_SCHEMES = ("explicit", "implicit", "heun")
#: columns of the evolution table and their units
UNITS = {
    "km": "km",
    "step": "1",
    "max_depth_mm": "mm",
    "worn_area_mm2": "mm^2",
    "Sh_mm": "mm",
    "Sd_mm": "mm",
    "qR_mm": "mm",
    "hollow_mm": "mm",
    "hollow_y_mm": "mm",
    "conicity_3mm": "1",
    "conicity_max_2_4mm": "1",
    "conicity_np_per_m": "1/m",
    **{f"conicity_{a:g}mm": "1" for a in (1.0, 1.5, 2.0, 2.5, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0)},
    "contact_jumps_n": "1",
    "contact_jump_y_mm": "mm",
    "contact_jump_mm": "mm",
    "dr_3mm_mm": "mm",
    "CCI": "1/mm",
    "sumY_rms_kN": "kN",
    "sumY_f0_Hz": "Hz",
    "sumY_wheelset": "1",
    "sumY_rms_limit_kN": "kN",
    "run_status": "",
    "realisation": "1",
    "run_dt_s": "s",
    "creep_step_p999": "1",
    "step_km": "km",
    "step_rejected": "1",
    "step_error_mm": "mm",
    "step_iterations": "1",
    "step_residual_mm": "mm",
    "step_runs": "1",
    "step_substeps": "1",
    "max_rate_mm_per_10000km": "mm/10000km",
    "tread_rate_mm_per_10000km": "mm/10000km",
    "flange_rate_mm_per_10000km": "mm/10000km",
    "area_rate_mm2_per_10000km": "mm^2/10000km",
    "smoothing_factor": "1",
    "wall_time_s": "s",
}


@dataclass(frozen=True)
class WearSettings:
    """The loop's settings (config section ``wear``; SI units except where the name says)."""

    total_km: float = 150000.0
    threshold_mm: float = 0.1
    wheels: str = "all"
    moving_mm: float = 1.0
    lowess_mm: float = 3.0
    save_km: tuple = (50000.0, 100000.0, 150000.0)
    sample_hz: float = 100.0
    max_steps: int = 300
    #: local error of one step held against its end's rate, mm (None: the paper's rule, every step taken)
    step_tolerance_mm: float | None = None
    #: the longest step, km (None: no bound)
    max_step_km: float | None = None
    #: the longest sub-step within a step, km (None: none): the sub-steps after the first take the rate of the
    #: state's run replayed on the profile as worn so far (:mod:`wpfts.vehicle.replay`)
    substep_km: float | None = None
    #: ``explicit`` (the paper's: a state's own rate over its step), ``implicit`` (the step's end's rate,
    #: the step's equation solved to ``implicit_tolerance_mm`` within ``implicit_iterations`` runs) or ``heun``
    #: (the mean of the state's rate and the rate at the explicit step's end: second order, two runs a step)
    #: (``step_tolerance_mm`` holds either scheme's local error)
    step_scheme: str = "explicit"
    implicit_tolerance_mm: float = 0.005
    implicit_iterations: int = 4
    #: the share of the circular parts and the straight the loop's runs take (1: the whole track;
    #: :mod:`wpfts.wear.sections`)
    track_share: float = 1.0
    #: ``fixed`` (every state on the track's irregularities), ``per_state`` (state k on its own realisation of
    #: their spectrum) or ``per_segment`` (the states of each ``segment_km`` of mileage on that segment's own
    #: realisation: :mod:`wpfts.wear.realisations`)
    realisations: str = "fixed"
    #: the mileage of one ``per_segment`` realisation, km (None: ``max_step_km``); at least ``max_step_km``
    segment_km: float | None = None
    law: WearLaw = field(default_factory=WearLaw)

    def __post_init__(self):
        if not (np.isfinite(self.total_km) and self.total_km > 0):
            raise InputError(f"wear.total_km = {self.total_km!r}: must be > 0")
        if not (np.isfinite(self.threshold_mm) and self.threshold_mm > 0):
            raise InputError(f"wear.threshold_mm = {self.threshold_mm!r}: must be > 0")
        if self.wheels not in WHEEL_CHOICES:
            raise InputError(f"wear.wheels = {self.wheels!r}: one of {', '.join(WHEEL_CHOICES)}")
        if any(not (0 < k <= self.total_km) for k in self.save_km):
            raise InputError(f"wear.save_km = {list(self.save_km)}: every mileage must lie in (0, total_km]")
        if not (self.sample_hz > 0 and self.max_steps >= 1):
            raise InputError("wear.sample_hz must be > 0 and wear.max_steps >= 1")
        for key in ("step_tolerance_mm", "max_step_km", "substep_km", "segment_km"):
            v = getattr(self, key)
            if v is not None and not (np.isfinite(v) and v > 0):
                raise InputError(f"wear.{key} = {v!r}: must be > 0 (or null)")
        if self.step_scheme not in STEP_SCHEMES:
            raise InputError(f"wear.step_scheme = {self.step_scheme!r}: one of {', '.join(STEP_SCHEMES)}")
        if not (np.isfinite(self.track_share) and 0 < self.track_share <= 1):
            raise InputError(f"wear.track_share = {self.track_share!r}: must lie in (0, 1]")
        if self.realisations not in REALISATIONS:
            raise InputError(f"wear.realisations = {self.realisations!r}: one of {', '.join(REALISATIONS)}")
        if self.realisations == "per_segment" and (
            self.max_step_km is None or self.step_scheme != "explicit" or self.step_tolerance_mm is not None
        ):
            raise InputError(
                "wear.realisations = per_segment: a segment is wear.max_step_km of mileage (set it), worn by "
                "explicit steps that end at its end (wear.step_scheme: explicit, wear.step_tolerance_mm: null)"
            )
        if self.segment_km is not None and self.realisations != "per_segment":
            raise InputError(f"wear.segment_km = {self.segment_km}: only with wear.realisations: per_segment")
        if self.segment_km is not None and self.segment_km < self.max_step_km:
            raise InputError(
                f"wear.segment_km = {self.segment_km}: at least wear.max_step_km = {self.max_step_km} (the steps "
                "end at the segments' ends, so a shorter segment would be the bound)"
            )
        if self.substep_km is not None and (self.step_scheme != "explicit" or self.step_tolerance_mm is not None):
            raise InputError(
                "wear.substep_km: sub-steps replay the state's run within an explicit step that is not tried first "
                "(wear.step_scheme: explicit, wear.step_tolerance_mm: null)"
            )
        if not (self.implicit_tolerance_mm > 0 and self.implicit_iterations >= 1):
            raise InputError("wear.implicit: tolerance_mm must be > 0 and max_iterations >= 1")

    @classmethod
    def from_config(cls, w: dict, contact: dict) -> "WearSettings":
        """From the config's complete ``wear`` and ``contact`` sections (the contact model's G, ν, FASTSIM grid);
        every value is the configuration's (the schema holds the defaults)."""
        with keys_of("wear"):
            m, sm, save = w["jendel_map"], w["smoothing"], w["save_km"]
            total = float(w["total_km"])
            kw = {
                "law": w["law"],
                "hardness": w["hardness_GPa"] * 1e9,
                "k": tuple(float(m[k]) for k in ("k1", "k2", "k3", "k4")),
                "p_seizure_H": m["p_seizure_H"],
                "seizure_band_H": m["seizure_band_H"],
                "v_bounds": (m["v1_m_s"], m["v2_m_s"]),
                "slip": w["slip"],
            }
            out = {
                "total_km": total,
                "threshold_mm": float(w["threshold_mm"]),
                "wheels": w["wheels"],
                "moving_mm": sm["moving_mm"],
                "lowess_mm": sm["lowess_mm"],
                "save_km": tuple(float(k) for k in (save if save is not None else (total,))),
                "sample_hz": w["sample_hz"],
                "max_steps": int(w["max_steps"]),
                "step_tolerance_mm": _optional(w["step_tolerance_mm"]),
                "max_step_km": _optional(w["max_step_km"]),
                "substep_km": _optional(w["substep_km"]),
                "step_scheme": w["step_scheme"],
                "implicit_tolerance_mm": float(w["implicit"]["tolerance_mm"]),
                "implicit_iterations": int(w["implicit"]["max_iterations"]),
                "track_share": float(w["track_share"]),
                "realisations": w["realisations"],
                "segment_km": _optional(w["segment_km"]),
            }
        with keys_of("contact"):
            grid = contact["fastsim_grid"]
            kw.update(
                G=contact["G_GPa"] * 1e9,
                nu=contact["nu"],
                nx=int(grid[0]),
                ny=int(grid[1]),
                bound=contact["traction_bound"],
            )
        return cls(**out, law=WearLaw(**kw))

    def draw(self, step: int, km: float) -> int:
        """Which realisation of the irregularities the state ``step`` at ``km`` runs on
        (:mod:`wpfts.wear.realisations`; 0 the track's own, always with ``fixed``): its step number with
        ``per_state``, the number of its segment of mileage with ``per_segment``."""
        if self.realisations == "per_segment":
            return self.segment(km)
        return step if self.realisations == "per_state" else 0

    @property
    def segment_length_km(self) -> float:
        """A ``per_segment`` realisation's mileage: ``segment_km``, else ``max_step_km``."""
        return self.segment_km if self.segment_km is not None else self.max_step_km

    def segment(self, km: float) -> int:
        """The number of the segment of mileage that ``km`` lies in (its end counts as the next one's start)."""
        return int(np.floor(km / self.segment_length_km + SEGMENT_ROUNDING))

    def wheel_rows(self, nw: int) -> list[int]:
        return list(range(2 * nw)) if self.wheels == "all" else [0, 1]


def _optional(v) -> float | None:
    return None if v is None else float(v)


@dataclass
class WearHistory:
    """What the loop produced: one row per profile state, the saved profiles by mileage, the cumulative depth
    (m) on the arc-length grid ``sigma`` of the new profile, the profile reached, and how the loop ended."""

    rows: list
    saved: dict
    sigma: np.ndarray
    depth: np.ndarray
    final: Profile
    #: ``running`` until the loop ends: ``ok`` only at ``total_km`` (:func:`wear_evolution`)
    status: str = "running"
    reason: str = ""
    wall_time: float = 0.0
    #: the mileage and step of ``final``
    km: float = 0.0
    step: int = 0


def smoothed_rate(rw: RunWear, settings: WearSettings) -> tuple[np.ndarray, float]:
    """The wear rate of one run as the loop takes it: the mean depth of the wheels that feed the profile,
    smoothed, per km run (m/km across the profile's arc-length grid), and the smoothing's area factor."""
    d, factor = smooth_wear(
        rw.mean_depth(settings.wheel_rows(len(rw.wheels) // 2)),
        float(rw.sigma[1] - rw.sigma[0]),
        settings.moving_mm,
        settings.lowess_mm,
    )
    return d / (rw.distance * 1e-3), factor


def rate_row(rate: np.ndarray, sigma: np.ndarray, profile: Profile) -> dict:
    """A state's wear rate on record: the largest rate on the tread and on the flange (mm per 10 000 km; the
    boundary: y = −26 mm of EN 13715, point C1* of the method) and the worn area's rate (mm² per 10 000 km), of
    the smoothed ``rate`` (m/km) on the arc-length grid ``sigma`` (m) of ``profile``."""
    n = min(rate.size, sigma.size)
    r, y = rate[:n], np.interp(sigma[:n], arc_length(profile), profile.y)
    flange = y < TREAD_FLANGE_BOUNDARY_M
    dsig = float(sigma[1] - sigma[0]) if n > 1 else 0.0
    return {
        "tread_rate_mm_per_10000km": float(r[~flange].max() * 1e7) if (~flange).any() else 0.0,
        "flange_rate_mm_per_10000km": float(r[flange].max() * 1e7) if flange.any() else 0.0,
        "area_rate_mm2_per_10000km": float(r.sum() * dsig * 1e10),
    }


def _run_row(res) -> dict:
    """A state's row of its run: its integration step, s, and its creep forces' step figure (NaN for a run that
    does not say: a test's stand-in)."""
    meta = getattr(res, "meta", {})
    return {"run_dt_s": float(meta.get("dt", np.nan)), "creep_step_p999": float(meta.get("creep_step_p999", np.nan))}


def _state_row(km, step, profile, measure, run, depth, dsig, extra) -> dict:
    row = {
        "km": km,
        "step": step,
        "max_depth_mm": float(depth.max() * 1e3) if depth.size else 0.0,
        "worn_area_mm2": float(depth.sum() * dsig * 1e6),
    }
    row.update(measure(profile, run))
    row.update(extra)
    return row


def _start(wheel: Profile, resume: WearHistory | None) -> WearHistory:
    """The history a loop starts from: empty at 0 km, or ``resume`` without the row of the state it reached
    (that state's run is done again: the row of a finished or failed loop is its last)."""
    if resume is None or resume.step == 0:
        return WearHistory([], {}, np.zeros(0), np.zeros(0), wheel)
    rows = [r for r in resume.rows if r["step"] < resume.step]
    return dataclasses.replace(resume, rows=rows, saved=dict(resume.saved), status="running", reason="")


#: rejected trial steps at most from one state (each shrinks the step at least five-fold): the step then taken is
#: accepted whatever its error (flagged in the row)
MAX_REJECTIONS = 4


@dataclass
class _Evaluated:
    """One profile state's run and wear rate (m/km on the run's arc-length grid), or the run's failure."""

    profile: Profile
    res: object
    run: object
    rw: RunWear | None = None
    rate: np.ndarray | None = None
    factor: float = 1.0


@dataclass(frozen=True)
class _Runs:
    """How the loop takes a profile state's wear rate: ``simulate(profile, state)`` runs the track for state
    number ``state``, the wear of the run's samples (each standing for its distance times ``weight(s)`` if given:
    a shortened track, :mod:`wpfts.wear.sections`) with the loop's law, friction ``mu`` and nominal rolling
    radius ``r0``."""

    simulate: object
    settings: WearSettings
    mu: float
    r0: float
    weight: object = None
    #: the state the runs are for (its irregularities: :mod:`wpfts.wear.realisations`)
    state: int = 0
    #: ``replay(res, profile, state)``: the run ``res`` of state ``state`` replayed on ``profile``
    #: (:func:`wpfts.vehicle.replay.replay_run`), for ``settings.substep_km``
    replay: object = None

    def of_state(self, state: int) -> "_Runs":
        return dataclasses.replace(self, state=state)

    def evaluate(self, profile) -> _Evaluated:
        """Run the track on ``profile`` and take its wear rate (``run`` None when the run did not complete)."""
        return self._rate(profile, self.simulate(profile, self.state))

    def replayed(self, ev: _Evaluated, profile) -> _Evaluated:
        """The wear rate of state ``ev``'s run replayed on ``profile`` (its motions kept)."""
        if self.replay is None:
            raise InputError("wear.substep_km: this loop was given no way to replay its runs")
        return self._rate(profile, self.replay(ev.res, profile, self.state))

    def _rate(self, profile, res) -> _Evaluated:
        run = res.stored() if res.status == "ok" else None
        if run is None:
            return _Evaluated(profile, res, None)
        every = max(1, int(round(float(res.fs) / self.settings.sample_hz)))
        rw = run_wear(run, profile, self.settings.law, self.mu, self.r0, every=every, weight=self.weight)
        rate, factor = smoothed_rate(rw, self.settings)
        return _Evaluated(profile, res, run, rw, rate, factor)


def _rate_extra(ev: _Evaluated) -> dict:
    return {
        "run_status": "ok",
        **_run_row(ev.res),
        "max_rate_mm_per_10000km": float(ev.rate.max() * 1e7),
        **rate_row(ev.rate, ev.rw.sigma, ev.profile),
        "smoothing_factor": ev.factor,
    }


def _step_error_mm(a: np.ndarray, b: np.ndarray, dkm: float) -> float:
    """Local error of an explicit step of ``dkm`` km, mm: half the step times the largest change of the rate
    (m/km) between its start and its end (the explicit step's depth against the trapezoid's)."""
    n = min(a.size, b.size)
    return float(0.5 * dkm * np.abs(b[:n] - a[:n]).max() * 1e3)


def _first_step_km(rate: np.ndarray, km: float, targets, settings, rows) -> float:
    """The step a state proposes: its largest depth reaches the threshold, capped at the next mileage to be saved
    (or the total) and at ``settings.max_step_km``; with a tolerance, also at the previous step grown or shrunk
    by its own error (local error ∝ step², so the factor 0.9 √(tol/err), at most 5); with the implicit scheme,
    at the previous step grown by how easily its equation was solved (:func:`_implicit_growth`). Both read from
    the previous state's row, so that a resumed loop proposes the same."""
    nxt = next(t for t in targets if t > km + 1e-9)
    dkm = min(settings.threshold_mm * 1e-3 / rate.max(), nxt - km)
    if settings.max_step_km is not None:
        dkm = min(dkm, settings.max_step_km)
    if settings.realisations == "per_segment":  # a segment's draw wears exactly its segment
        dkm = min(dkm, (settings.segment(km) + 1) * settings.segment_length_km - km)
    prev = rows[-2] if len(rows) >= 2 else {}
    err = prev.get("step_error_mm", np.nan)
    if settings.step_tolerance_mm is not None and np.isfinite(err):
        grow = 5.0 if err <= 0 else min(5.0, 0.9 * np.sqrt(settings.step_tolerance_mm / err))
        dkm = min(dkm, prev["step_km"] * grow)
    if settings.step_scheme == "implicit" and "step_km" in prev:
        dkm = min(dkm, prev["step_km"] * _implicit_growth(prev, settings))
    return dkm


def _implicit_growth(prev: dict, settings: WearSettings) -> float:
    """How much longer than the previous step the next implicit one may be: twice when its equation was solved
    within half the iterations allowed, as long when it needed them all or was shortened, else a quarter more."""
    if prev.get("step_rejected", 0) > 0 or prev.get("step_iterations", 0) >= settings.implicit_iterations:
        return 1.0
    return 2.0 if 2 * prev.get("step_iterations", 0) <= settings.implicit_iterations else 1.25


def _worn(profile, sigma, rate, dkm, wheel, km) -> tuple[Profile, np.ndarray]:
    inc = _on_grid(rate, sigma.size) * dkm
    return _worn_by(profile, sigma, inc, wheel, km + dkm), inc


def _worn_by(profile, sigma, inc, wheel, km) -> Profile:
    """``profile`` worn by the depth ``inc`` (m on the arc-length grid ``sigma``), named for the mileage ``km``."""
    return worn_profile(
        profile, sigma, inc, f"{wheel.name}_{km:.0f}km", f"{wheel.name} worn over {km:.0f} km (wpfts wear)"
    )


def wear_evolution(
    wheel: Profile,
    simulate,
    measure,
    settings: WearSettings,
    r0: float,
    mu: float,
    on_step=None,
    log=print,
    resume: WearHistory | None = None,
    stop=None,
    stop_requested=None,
    sample_weight=None,
    replay=None,
) -> WearHistory:
    """Wear ``wheel`` over ``settings.total_km``, from 0 km or from the history ``resume`` (a checkpoint of
    the same wheel and settings, :mod:`wpfts.wear.checkpoint`).

    ``simulate(profile, state)`` runs the track on a profile for state number ``state`` (0 the new profile;
    its irregularities, ``settings.realisations``) and returns a ``RunResult``; ``measure(profile, run)``
    returns the profile's quantities (Sh_mm, Sd_mm, qR_mm, conicity_3mm, CCI; ``run`` may be None);
    ``on_step(history)`` is called after every step (to write what is done so far); ``stop(rows)``, if given,
    after every measured state: a reason (str) ends the loop there with status ``reprofiled`` (the wheel would
    be reprofiled; ``wear.stop_at_reprofiling``). A run that does not complete, or a profile that cannot be
    worn further, ends the loop with its status, keeping the steps done. ``stop_requested()``, if given, is
    asked before every run (after the previous step's ``on_step``): a signal number ends the loop there with
    status ``stopped`` (:mod:`wpfts.stopping`). The status is ``ok`` only when the loop reached
    ``settings.total_km``. ``sample_weight(s)``: the weight of a run's sample at track distance s in its wear
    (the runs on a shortened track standing for the full one, :mod:`wpfts.wear.sections`). ``replay(res, profile,
    state)``: state ``state``'s run ``res`` replayed on ``profile`` (:func:`wpfts.vehicle.replay.replay_run`),
    for the sub-steps of ``settings.substep_km`` (:func:`_substepped`).

    The step (``settings.step_tolerance_mm`` set): the proposed step (:func:`_first_step_km`) is tried, the
    worn profile run, and the step's local error (:func:`_step_error_mm`) held against the tolerance; a step
    above it is rejected and tried again shorter (at most :data:`MAX_REJECTIONS` times); the accepted trial's
    run is the next state's. Without a tolerance, the paper's rule: every proposed step is taken.
    """
    t0 = time.perf_counter()
    hist = _start(wheel, resume)
    before = hist.wall_time
    profile, km, step = hist.final, hist.km, hist.step
    sigma, depth = (hist.sigma, hist.depth) if hist.sigma.size else (None, None)
    targets = sorted(set(settings.save_km) | {settings.total_km})
    cur, ts = None, time.perf_counter()
    runs = _Runs(simulate, settings, mu, r0, sample_weight, replay=replay)

    def stopped() -> bool:
        if stop_requested is not None and (signum := stop_requested()) is not None:
            hist.status, hist.reason = "stopped", f"at {km:.0f} km (step {step}) on {signal_name(signum)}"
            return True
        return False

    while True:
        if cur is None:
            if stopped():
                break
            ts = time.perf_counter()
            cur = runs.of_state(settings.draw(step, km)).evaluate(profile)
        if cur.run is None:
            extra = {"run_status": cur.res.status, **_run_row(cur.res), "realisation": settings.draw(step, km)}
            hist.rows.append(_state_row(km, step, profile, measure, None, _zeros(depth), 1e-4, extra))
            hist.status, hist.reason = f"run {cur.res.status}", f"at {km:.0f} km: {cur.res.reason}"
            break
        if sigma is None:
            sigma, depth = cur.rw.sigma, np.zeros_like(cur.rw.sigma)
        dsig = float(sigma[1] - sigma[0])
        extra = {**_rate_extra(cur), "realisation": settings.draw(step, km)}
        hist.rows.append(_state_row(km, step, profile, measure, cur.run, depth, dsig, extra))
        why = _why_stop(hist, stop, km, step, cur.rate, settings)
        if why:
            break
        dkm = _first_step_km(cur.rate, km, targets, settings, hist.rows)
        if settings.substep_km is not None:
            st = _substepped(cur, sigma, dkm, wheel, km, runs.of_state(settings.draw(step, km)))
        else:
            st = _take_step(cur, sigma, dkm, wheel, km, runs.of_state(settings.draw(step + 1, km + dkm)), stopped)
        if st.next is None:  # the profile update failed, or a stop was asked for during the trials
            if st.failure is not None:
                hist.status, hist.reason = "profile update failed", f"at {km:.0f} km: {st.failure}"
            break
        nxt, inc, dkm, trials = st.next, st.inc, st.km, st.rejected
        profile = nxt.profile
        depth = depth + inc
        km += dkm
        step += 1
        hist.rows[-1].update(
            step_km=dkm,
            step_rejected=trials,
            step_error_mm=st.error_mm,
            step_iterations=st.runs,
            step_runs=st.total_runs,
            step_residual_mm=st.residual_mm,
            step_substeps=st.substeps,
        )
        hist.rows[-1]["wall_time_s"] = time.perf_counter() - ts
        ts = time.perf_counter()
        cur = nxt if nxt.res is not None else None
        if any(abs(km - t) < 1e-6 for t in settings.save_km):
            hist.saved[round(km)] = profile
        hist.final, hist.sigma, hist.depth, hist.km, hist.step = profile, sigma, depth, km, step
        hist.wall_time = before + time.perf_counter() - t0
        log(
            f"wear step {step}: {km:.0f} km (+{dkm:.0f} km{f', {trials} rejected' if trials else ''}"
            f"{f', {st.runs} runs' if settings.step_scheme == 'implicit' else ''}), "
            f"max depth {depth.max() * 1e3:.3f} mm, {hist.rows[-1]['wall_time_s']:.1f} s"
        )
        if on_step is not None:
            on_step(hist)
    hist.final, hist.sigma, hist.depth = profile, _zeros(sigma), _zeros(depth)
    hist.km, hist.step = km, step
    hist.wall_time = before + time.perf_counter() - t0
    return hist


def _zeros(a):
    return a if a is not None else np.zeros(0)


def _why_stop(hist, stop, km, step, rate, settings) -> bool:
    """Whether the loop ends at the state just recorded (its status and reason set in ``hist``)."""
    why = stop(hist.rows) if stop is not None else None
    if why:
        hist.status, hist.reason = "reprofiled", f"at {km:.0f} km: {why}"
    elif km >= settings.total_km - 1e-9:
        hist.status, hist.reason = "ok", ""
    elif step >= settings.max_steps:
        hist.status, hist.reason = "max_steps", f"{step} steps reached at {km:.0f} km"
    elif not rate.max() > 0:
        hist.status, hist.reason = "no wear", f"the run on the profile at {km:.0f} km wears nothing"
    else:
        return False
    return True


@dataclass
class _Step:
    """One step taken from a state: the next state (evaluated, or only worn: ``res`` None), the depth increment
    (m on the loop's arc-length grid), its mileage, the trials rejected before it, its local error (mm; NaN
    where no trial was run: the paper's rule) and the runs its last trial took. ``next`` None: the update failed
    (``failure`` the error) or a stop was asked for during the trials."""

    next: _Evaluated | None
    inc: np.ndarray | None
    km: float
    rejected: int = 0
    error_mm: float = np.nan
    runs: int = 0
    failure: Exception | None = None
    #: the implicit step's residual |d − Δs · r(end)|, mm (NaN for an explicit step)
    residual_mm: float = np.nan
    #: the runs of every trial, rejected ones included (the step's cost)
    total_runs: int = 0
    #: the sub-steps the step was worn in (``settings.substep_km``)
    substeps: int = 1


def _take_step(cur, sigma, dkm, wheel, km, runs: _Runs, stopped) -> _Step:
    """The step from state ``cur`` (:class:`_Step`): the paper's rule, its explicit step under error control
    (``settings.step_tolerance_mm``), the implicit step or Heun's (``settings.step_scheme``)."""
    settings = runs.settings
    if settings.step_scheme == "implicit":
        return _take_implicit_step(cur, sigma, dkm, wheel, km, runs, stopped)
    if settings.step_scheme == "heun":
        return _take_heun_step(cur, sigma, dkm, wheel, km, runs, stopped)
    return _explicit_trial(cur, sigma, dkm, wheel, km, runs, stopped, run=False)


def _explicit_trial(cur, sigma, dkm, wheel, km, runs: _Runs, stopped, *, run: bool) -> _Step:
    """The explicit step from state ``cur``: its worn profile, run when ``run`` or when a tolerance
    (``settings.step_tolerance_mm``) holds its local error (:func:`_step_error_mm`, the rates at its start and
    end), shortened and tried again while above it (at most :data:`MAX_REJECTIONS` times); the trial's run is
    ``next``. Without either, the paper's rule: the step is taken and its profile not run here."""
    tol = runs.settings.step_tolerance_mm
    trials = 0
    while True:
        try:
            prof, inc = _worn(cur.profile, sigma, cur.rate, dkm, wheel, km)
        except InputError as e:
            return _Step(None, None, dkm, trials, failure=e)
        if not run and tol is None:
            return _Step(_Evaluated(prof, None, None), inc, dkm, trials)
        if stopped():
            return _Step(None, None, dkm, trials)
        nxt = runs.evaluate(prof)
        if nxt.run is None:  # the trial's run failed: the loop ends there, on its row
            return _Step(nxt, inc, dkm, trials, runs=1, total_runs=trials + 1)
        err = _step_error_mm(cur.rate, nxt.rate, dkm)
        shorter = _shorter(err, tol)
        if shorter is None or trials >= MAX_REJECTIONS:
            return _Step(nxt, inc, dkm, trials, err, runs=1, total_runs=trials + 1)
        trials += 1
        dkm *= shorter


def _substepped(cur, sigma, dkm, wheel, km, here: _Runs) -> _Step:
    """The explicit step of ``dkm`` km from state ``cur`` in equal sub-steps of at most ``settings.substep_km``:
    the first at the state's own rate, each further one at the rate of the state's run replayed on the profile
    worn so far (``here``: the runs of the state ``cur`` is, whose irregularities the run had). A band that
    relieves itself within the step (docs/model.md §18) is followed at a replay's cost, not a run's.

    The step keeps the depth threshold: a replayed rate that would take the step's depth past
    ``settings.threshold_mm`` (a band that grows within the step) ends the step there, its last sub-step
    shortened to the mileage where the first point of the profile reaches the threshold
    (:func:`_substep_to_threshold`); the next state is a new run on that profile."""
    n = max(1, int(np.ceil(dkm / here.settings.substep_km - 1e-9)))
    h = dkm / n
    limit = here.settings.threshold_mm * 1e-3
    prof, ev, total, done = cur.profile, cur, np.zeros(sigma.size), 0.0
    try:
        for i in range(n):
            hi = h  # the first sub-step is at the state's rate, which proposed the step within the threshold
            if i > 0:
                ev = here.replayed(cur, prof)
                hi = _substep_to_threshold(total, _on_grid(ev.rate, sigma.size), h, limit)
            prof, inc = _worn(prof, sigma, ev.rate, hi, wheel, km + done)
            total += inc
            done += hi
            if hi < h:
                return _Step(_Evaluated(prof, None, None), total, done, substeps=i + 1)
    except InputError as e:
        return _Step(None, None, dkm, failure=e, substeps=n)
    return _Step(_Evaluated(prof, None, None), total, dkm, substeps=n)


def _substep_to_threshold(total: np.ndarray, rate: np.ndarray, h: float, limit: float) -> float:
    """The sub-step (km, at most ``h``) at ``rate`` (m/km) after which the step's depth ``total`` (m) first
    reaches ``limit`` (m) somewhere: ``h`` when it stays below, else min over the wearing points of
    (limit − total) / rate."""
    if not np.max(total + rate * h) > limit:
        return h
    on = rate > 0
    return float(min(h, np.min((limit - total[on]) / rate[on])))


def _take_heun_step(cur, sigma, dkm, wheel, km, runs: _Runs, stopped) -> _Step:
    """Heun's step (explicit trapezoid, second order): the explicit step's worn profile run (the predictor, for
    the next state's irregularities; under ``settings.step_tolerance_mm`` as for the explicit step), the profile
    then worn by the mean of the state's rate and the predictor's over the step; the next state's own run is
    made on that profile (counted in ``total_runs``)."""
    st = _explicit_trial(cur, sigma, dkm, wheel, km, runs, stopped, run=True)
    if st.next is None or st.next.run is None:
        return st
    n = sigma.size
    mean = 0.5 * (_on_grid(cur.rate, n) + _on_grid(st.next.rate, n))
    try:
        prof, inc = _worn(cur.profile, sigma, mean, st.km, wheel, km)
    except InputError as e:
        return _Step(None, None, st.km, st.rejected, failure=e)
    return dataclasses.replace(st, next=_Evaluated(prof, None, None), inc=inc, total_runs=st.total_runs + 1)


def _on_grid(rate: np.ndarray, n: int) -> np.ndarray:
    """``rate`` on the loop's arc-length grid of ``n`` points (a run's grid may end a point short or long)."""
    out = np.zeros(n)
    m = min(n, rate.size)
    out[:m] = rate[:m]
    return out


def _take_implicit_step(cur, sigma, dkm, wheel, km, runs: _Runs, stopped) -> _Step:
    """The implicit (backward Euler) step: the increment d that the rate at the step's end wears over the step,
    d = Δs · r(profile + d), solved point by point (:class:`wpfts.wear.implicit.PointRoots`) from the explicit
    step's d = Δs · r (each iterate one run) until the largest residual |d − Δs · r| is within
    ``settings.implicit_tolerance_mm``. Not solved within ``settings.implicit_iterations`` runs, or (with
    ``settings.step_tolerance_mm``) solved with a local error above it (:func:`_step_error_mm`, the rates at the
    step's start and end), the step is shortened and solved again (at most :data:`MAX_REJECTIONS` times; then
    the last iterate is taken, flagged by its residual or error). The last iterate's run is the next state's."""
    settings = runs.settings
    n, tol = sigma.size, settings.implicit_tolerance_mm * 1e-3
    r_start = _on_grid(cur.rate, n)
    trials = done = 0
    while True:
        roots, x = PointRoots(-dkm * r_start), dkm * r_start
        for it in range(1, settings.implicit_iterations + 1):
            try:
                prof = _worn_by(cur.profile, sigma, x, wheel, km + dkm)
            except InputError as e:
                return _Step(None, None, dkm, trials, failure=e)
            if stopped():
                return _Step(None, None, dkm, trials)
            nxt = runs.evaluate(prof)
            if nxt.run is None:
                return _Step(nxt, x, dkm, trials, runs=it, total_runs=done + it)
            r = _on_grid(nxt.rate, n)
            resid = x - dkm * r
            res = float(np.abs(resid).max())
            if res <= tol:
                break
            if it < settings.implicit_iterations:
                x = roots.next(x, resid)
        err = _step_error_mm(r_start, r, dkm) if settings.step_tolerance_mm is not None else np.nan
        shorter = 0.5 if res > tol else _shorter(err, settings.step_tolerance_mm)
        if shorter is None or trials >= MAX_REJECTIONS:
            return _Step(nxt, x, dkm, trials, err, runs=it, residual_mm=res * 1e3, total_runs=done + it)
        trials += 1
        done += it
        dkm *= shorter


def _shorter(err: float, tol: float | None) -> float | None:
    """The factor a step with local error ``err`` (mm) above the tolerance ``tol`` is shortened by, or None
    when it keeps to it (or no tolerance is set)."""
    if tol is None or err <= tol:
        return None
    return max(0.2, 0.9 * np.sqrt(tol / err))


def crossing_km(km, values, lo=None, hi=None):
    """The first mileage (linear between states) at which ``values`` leaves [lo, hi]; None if it never does.
    A profile outside the limits at 0 km gives 0."""
    km, v = np.asarray(km, float), np.asarray(values, float)
    bad = np.zeros(v.size, bool)
    if lo is not None:
        bad |= v < lo
    if hi is not None:
        bad |= v > hi
    if not bad.any():
        return None
    i = int(np.flatnonzero(bad)[0])
    if i == 0:
        return 0.0
    for limit in (lo, hi):
        if limit is None:
            continue
        a, b = v[i - 1] - limit, v[i] - limit
        if np.isfinite(a) and (a >= 0) != (b >= 0) and b != a:
            return float(km[i - 1] + (km[i] - km[i - 1]) * a / (a - b))
    return float(km[i])


def _first_undefined(km, values):
    """The mileage of the first state whose value is NaN, or None."""
    bad = np.flatnonzero(~np.isfinite(np.asarray(values, float)))
    return float(km[bad[0]]) if bad.size else None


def reprofiling(
    rows: list,
    limits: dict,
    conicity_limit: float | None = None,
    hollow_limit_mm: float | None = None,
    conicity_measure: str = "conicity_3mm",
):
    """The mileage at which the first limit is crossed (linear between states):
    ``{"reprofiling_km": km or None, "reprofiling_reason": which limit, or "beyond: …"}``. The limits: EN 15313
    (``{"Sh_mm": [lo, hi], …}``); the equivalent conicity (``conicity_limit``, held against the states' column
    ``conicity_measure``: the nominal value at 3 mm, or the largest over 2–4 mm; a state whose measure EN 15302
    leaves undefined, the Δr function falling at small amplitudes, is outside it); the hollow depth
    (``hollow_limit_mm``); and always the EN 14363 running instability of the state's run (ΣY RMS above its
    limit; states without a run do not count)."""
    km = [r["km"] for r in rows]
    found = []

    def check(key, lo, hi, why):
        k = crossing_km(km, [r.get(key, np.nan) for r in rows], lo, hi)
        if k is not None:
            found.append((k, why))

    for key in ("Sh_mm", "Sd_mm", "qR_mm"):
        if key in limits:
            lo, hi = limits[key]
            check(key, lo, hi, f"{key[:-3]} limit {lo if lo is not None else ''}…{hi if hi is not None else ''} mm")
    if conicity_limit is not None:
        what = "at 3 mm" if conicity_measure == "conicity_3mm" else "over 2–4 mm"
        check(conicity_measure, None, conicity_limit, f"equivalent conicity limit {conicity_limit} ({what})")
        k = _first_undefined(km, [r.get(conicity_measure, np.nan) for r in rows])
        if k is not None:
            found.append((k, f"equivalent conicity {what} undefined (EN 15302: Δr falls at small amplitudes)"))
    if hollow_limit_mm is not None:
        check("hollow_mm", None, hollow_limit_mm, f"hollow limit {hollow_limit_mm} mm")
    ratio = [r.get("sumY_rms_kN", np.nan) / r.get("sumY_rms_limit_kN", np.nan) for r in rows]
    k = crossing_km(km, ratio, None, 1.0)
    if k is not None:
        found.append((k, "EN 14363 running instability: ΣY RMS above (10 kN + 2Q0/3)/2"))
    if found:
        k, why = min(found)
        return {"reprofiling_km": k, "reprofiling_reason": why}
    last = rows[-1] if rows else {}
    return {
        "reprofiling_km": None,
        "reprofiling_reason": "beyond {:.0f} km: Sh {:.2f}, Sd {:.2f}, qR {:.2f}, hollow {:.2f} mm, "
        "conicity {:.3f}".format(
            last.get("km", 0.0),
            last.get("Sh_mm", np.nan),
            last.get("Sd_mm", np.nan),
            last.get("qR_mm", np.nan),
            last.get("hollow_mm", np.nan),
            last.get("conicity_3mm", np.nan),
        ),
    }


def unfinished(summary: dict, total_km: float | None = None) -> str | None:
    """None when ``summary`` (a loop's ``summary.json``) is a finished loop's at its mileage: status ``ok`` and
    its last state at ``total_km`` (the configuration's, if given; else the summary's own ``total_km``).
    Otherwise what it is, for a reader to flag or refuse instead of taking it as final: a loop that stopped
    before its mileage for a reason of its own (``reprofiled``, ``max_steps``, ``run derailed``, …), one that
    is still running or was stopped on request (a ``progress.json``), or one run to another mileage."""
    status = summary.get("status", "missing")
    reached = float(summary["km"][-1]) if summary.get("km") else 0.0
    total = float(total_km if total_km is not None else summary.get("total_km", reached))
    if status == "ok" and abs(reached - total) <= 1e-6:
        return None
    why = summary.get("reason") or ("a loop to another mileage" if status == "ok" else "")
    return f"{status} at {reached:.0f} of {total:.0f} km" + (f" ({why})" if why else "")


def wear_row(summary: dict, pid: str, total_km: float | None = None) -> dict:
    """The objective-table row of one profile's wear summary, with the objectives beyond the paper's
    (:mod:`wpfts.objectives`) a weight case can name when every sample is worn (``wear.profiles: all``):
    ``wear_depth``, the largest wear depth at the end of the mileage (minimised), and ``reprofiling_km``,
    the mileage at which the first limit is crossed (maximised). A profile that crosses no limit within the
    mileage gets the mileage reached, with ``reprofiling_beyond`` true: a lower bound, so such profiles tie at
    the top. A loop that did not reach the mileage (:func:`unfinished`) gives NaN objectives with its status
    and reason; one that ended at its reprofiling (status ``reprofiled``, ``wear.stop_at_reprofiling``) keeps
    its ``reprofiling_km``, and its ``wear_depth`` is NaN (the mileage was not run). ``total_km``: the
    configured mileage (None: the summary's own)."""
    status = summary.get("status")
    done = unfinished(summary, total_km) is None
    beyond = summary.get("reprofiling_km") is None
    reached = float(summary["km"][-1]) if summary.get("km") else np.nan
    if done:
        rk = reached if beyond else float(summary["reprofiling_km"])
    else:
        rk = float(summary["reprofiling_km"]) if status == "reprofiled" and not beyond else np.nan
    return {
        "pid": pid,
        "wear_depth": float(summary["max_depth_mm"][-1]) if done else np.nan,
        "reprofiling_km": rk,
        "reprofiling_beyond": bool(beyond),
        "wear_km": reached,
        "wear_status": summary.get("status", "missing"),
        "wear_reason": summary.get("reason", ""),
    }


def mileage_mean(summary: dict, key: str) -> float | None:
    """The mean of a state's series ``key`` over the mileage: each state's value weighs the mileage its step
    ran on it (the last state, which ran no step, none); None without a step or the series."""
    km, v = summary.get("km") or [], summary.get(key) or []
    n = min(len(km), len(v)) - 1
    if n < 1:
        return None
    dk = np.diff(np.asarray(km[: n + 1], float))
    x = np.asarray([np.nan if e is None else e for e in v[:n]], float)
    ok = np.isfinite(x)
    return float(np.sum(x[ok] * dk[ok]) / np.sum(dk[ok])) if ok.any() and np.sum(dk[ok]) > 0 else None


def comparison_row(summary: dict, pid: str, total_km: float) -> dict:
    """The row of the wear comparison (the paper's Fig. 14 table) of one profile's summary: the state at the
    end, with ``final`` (the loop reached the configured ``total_km`` with status ok) and ``state`` (empty
    when final, else what the loop is: :func:`unfinished`), so that no reader takes a loop stopped short of
    its mileage for the result at that mileage."""
    state = unfinished(summary, total_km)
    last = {k: (summary[k][-1] if summary.get(k) else None) for k in ("km", "max_depth_mm", "Sh_mm", "Sd_mm")}
    return {
        "pid": pid,
        "profile": summary.get("profile", ""),
        "final": state is None,
        "state": state or "",
        "status": summary.get("status", "missing"),
        "km": last["km"],
        "steps": summary.get("steps"),
        "max_depth_mm": last["max_depth_mm"],
        "Sh_mm": last["Sh_mm"],
        "Sd_mm": last["Sd_mm"],
        "qR_mm": summary["qR_mm"][-1] if summary.get("qR_mm") else None,
        "hollow_mm": summary["hollow_mm"][-1] if summary.get("hollow_mm") else None,
        "conicity_3mm_new": summary["conicity_3mm"][0] if summary.get("conicity_3mm") else None,
        "conicity_3mm_worn": summary["conicity_3mm"][-1] if summary.get("conicity_3mm") else None,
        "conicity_max_2_4mm_worn": (summary["conicity_max_2_4mm"] or [None])[-1]
        if "conicity_max_2_4mm" in summary
        else None,
        "CCI_new": summary["CCI"][0] if summary.get("CCI") else None,
        "sumY_rms_kN_max": max((v for v in summary.get("sumY_rms_kN", []) if v is not None), default=None),
        **{f"{k}_mean": mileage_mean(summary, k) for k in ("tread_rate_mm_per_10000km", "flange_rate_mm_per_10000km")},
        "reprofiling_km": summary.get("reprofiling_km"),
        "reprofiling_reason": summary.get("reprofiling_reason", ""),
        "wall_time_s": summary.get("wall_time_s"),
    }


def wear_rows(summary_paths, total_km: float | None = None) -> pd.DataFrame:
    """The :func:`wear_row` of every ``<pid>/summary.json`` (the workflow's ``wear/<pid>/``), one per pid, at
    the configured mileage ``total_km`` (None: each summary's own, which in the workflow is the configured one:
    a wear job runs again whenever a key of ``wear`` changes)."""
    rows = [wear_row(json.loads(Path(p).read_text()), Path(p).parent.name, total_km) for p in summary_paths]
    return pd.DataFrame(
        rows,
        columns=["pid", *objective_names(paper=False), "reprofiling_beyond", "wear_km", "wear_status", "wear_reason"],
    )
