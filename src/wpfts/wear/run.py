"""The long-term wear of one profile as configured, and its files — one builder for the CLI (``wpfts wear``)
and the workflow (rule ``wear``).

Files written into the output directory, each atomically. While the loop runs, after every step, only
``checkpoint.npz`` and ``progress.json`` (the summary so far, status ``running``; ``stopped`` after a stop
on request): a loop killed at any moment leaves no file that reads as its result, and goes on from its
checkpoint when run again. The results, once, when the loop has ended (``summary.json`` last, so that a
directory with a summary holds the rest):

* ``evolution.parquet`` (and ``evolution.csv``): one row per profile state against mileage (units in the
  Parquet metadata, :data:`wpfts.wear.evolution.UNITS`);
* ``summary.json``: the series the CLI promises, the reprofiling mileage, the status (``ok`` only at the
  configured mileage ``total_km``, :func:`wpfts.wear.evolution.unfinished`), the wall time;
* ``worn.csv`` / ``worn.prw``: the profile at the end; ``worn_<km>km.csv`` / ``.prw`` at each saved mileage;
* ``depth.csv``: the cumulative wear depth across the profile (arc length and lateral position of the new
  profile, mm);
* ``checkpoint.npz``: the loop's state at full precision; a loop of the same wheel, configuration and code
  goes on from it (after a kill, a stop, or to a longer mileage), :mod:`wpfts.wear.checkpoint`.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from wpfts.assess.cci import mbs_cci
from wpfts.assess.safety import instability_limit
from wpfts.assess.track_run import displacement_distribution, run_instability
from wpfts.config import keys_of
from wpfts.contact.creep import friction
from wpfts.errors import StepTooLarge
from wpfts.files import atomic_path
from wpfts.geometry.conicity import annex_b
from wpfts.geometry.contact import contact_jumps, lateral_grid
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import write_profile
from wpfts.profiles.dimensions import flange_dimensions, hollow_depth
from wpfts.profiles.profile import Profile
from wpfts.stopping import StopRequested, stop_requests
from wpfts.tables import write_csv_table, write_parquet
from wpfts.vehicle.parameters import static_wheel_load
from wpfts.vehicle.replay import replay_run
from wpfts.vehicle.run import prepare_track_run
from wpfts.vehicle.step_guard import FINEST_STEP_S, first_step, run_refined
from wpfts.wear.checkpoint import NAME as CHECKPOINT
from wpfts.wear.checkpoint import file_hashes, fingerprint, load_checkpoint, save_checkpoint
from wpfts.wear.evolution import UNITS, WearHistory, WearSettings, reprofiling, wear_evolution
from wpfts.wear.realisations import configured_realisations
from wpfts.wear.sections import short_track
from wpfts.wear.update import arc_length

SERIES = (
    "km",
    "max_depth_mm",
    "Sh_mm",
    "Sd_mm",
    "qR_mm",
    "hollow_mm",
    "conicity_3mm",
    "conicity_max_2_4mm",
    "conicity_np_per_m",
    "CCI",
    "sumY_rms_kN",
    "tread_rate_mm_per_10000km",
    "flange_rate_mm_per_10000km",
    "area_rate_mm2_per_10000km",
)
#: the amplitudes (mm) at which every worn state's equivalent conicity is recorded (:func:`conicity_function`)
CONICITY_AMPLITUDES_MM = tuple(np.arange(1.0, 6.01, 0.5).round(1))
#: ``wear.conicity_measure`` → the state's column that ``wear.conicity_limit`` is held against
CONICITY_MEASURES = {"nominal_3mm": "conicity_3mm", "max_2_4mm": "conicity_max_2_4mm"}


def conicity_function(y, dr) -> dict:
    """A worn state's EN 15302 Annex B equivalent conicity (Δr table ``dr`` over ``y``, m): the nominal value at
    3 mm (``conicity_3mm``, the same bits as ``nominal_conicity``), the function at every amplitude of
    :data:`CONICITY_AMPLITUDES_MM` (``conicity_<A>mm``), its largest value over 2–4 mm (``conicity_max_2_4mm``:
    a hollow tread's contact jump between 3 and 3.5 mm decides the nominal value, not this one) and EN 15302's
    nonlinearity parameter (``conicity_np_per_m``, 1/m). NaN where no orbit of an amplitude exists."""
    c = annex_b(y, dr, np.asarray(CONICITY_AMPLITUDES_MM) * 1e-3)
    by = dict(zip(CONICITY_AMPLITUDES_MM, c))
    band = [v for a, v in by.items() if 2.0 <= a <= 4.0 and np.isfinite(v)]
    return {
        "conicity_3mm": float(by[3.0]),
        "conicity_max_2_4mm": float(max(band)) if band else float("nan"),
        "conicity_np_per_m": float((by[4.0] - by[2.0]) / 2e-3),
        **{f"conicity_{a:g}mm": float(v) for a, v in by.items() if a != 3.0},
    }


def contact_jump_record(table) -> dict:
    """What decides a state's nominal conicity, beside it: the wheels' contact jumps within 0–6 mm
    (:func:`wpfts.geometry.contact.contact_jumps`; ``contact_jumps_n`` of them, both wheels), the one nearest
    the nominal amplitude (``contact_jump_y_mm``, its displacement's magnitude, and ``contact_jump_mm``, how far
    the contact point moves on the wheel; NaN without one) and Δr at 3 mm (``dr_3mm_mm``). EN 15302 Annex B's
    wavelength is decided near the orbit's turning points, so a jump near 3 mm, or one crossing it, moves the
    nominal value by whatever Δr steps by there (docs/model.md §18)."""
    jumps = contact_jumps(table)
    near = min(jumps, key=lambda j: abs(j[0] - 3.0), default=(np.nan, np.nan))
    return {
        "contact_jumps_n": float(len(jumps)),
        "contact_jump_y_mm": float(near[0]),
        "contact_jump_mm": float(near[1]),
        "dr_3mm_mm": float(np.interp(3e-3, table.y, table["dr"]) * 1e3),
    }


def profile_measures(track_params: dict, geometry: dict, cci: dict, static_wheel_load: float):
    """``measure(profile, run)`` of the loop: EN 15313 dimensions, the hollow depth, EN 15302 conicity (Annex B,
    on the configured rails, with roll: :func:`conicity_function`); of the run (NaN without one): the MBS-based
    CCI and the EN 14363 running instability (ΣY RMS of the worst wheelset against its limit for
    ``static_wheel_load``, N)."""
    with keys_of("geometry"):
        grid, roll = lateral_grid(geometry["range_mm"], geometry["step_mm"]), geometry["roll"]
    with keys_of("cci"):
        window = cci["window_mm"]

    def measure(profile: Profile, run) -> dict:
        dims = flange_dimensions(profile).as_mm()
        hollow, y_hollow = hollow_depth(profile)
        table = track_geometry(profile, **track_params).table(y=grid, roll=roll)
        out = {
            "Sh_mm": dims["Sh_mm"],
            "Sd_mm": dims["Sd_mm"],
            "qR_mm": dims["qR_mm"],
            "hollow_mm": hollow * 1e3,
            "hollow_y_mm": y_hollow * 1e3,
            **conicity_function(table.y, table["dr"]),
            **contact_jump_record(table),
            "CCI": np.nan,
            **dict.fromkeys(("sumY_rms_kN", "sumY_f0_Hz", "sumY_wheelset"), np.nan),
            "sumY_rms_limit_kN": instability_limit(static_wheel_load) * 1e-3,
        }
        if run is not None:
            centres, dens, _ = displacement_distribution(run)
            out["CCI"] = mbs_cci(table.y * 1e3, table["s_right"] * 1e3, centres, dens, window)["CCI"]
            out.update(run_instability(run, static_wheel_load))
        return out

    return measure


def loop_vehicle(vehicle: dict, wear: dict) -> dict:
    """The ``vehicle`` section of the loop's track runs: their step ``wear.dt_s`` (null: ``vehicle.dt_s``), and
    their record at the wear's own sampling ``wear.sample_hz`` (at least 100 Hz) instead of
    ``vehicle.output_hz``.

    Why: at 1 ms the largest wear rate of a run lies within 3 % of a 4-8 times smaller step's on ten of eleven
    worn states measured (9 % on one, whose distribution is 6-7 % off at 0.5 ms too), where one loop's depth
    at 150 000 km carries 6-7 %; recording only the samples the wear takes leaves its wear bit for bit the
    same and moves the state's CCI by < 0.1 % and its ΣY RMS by < 2 %. A run then takes 2.4-2.8 s instead of
    5.8-9.8 s (docs/model.md §18, ``bench/study_wear_step.py``)."""
    with keys_of("wear"):
        dt, hz = wear["dt_s"], float(wear["sample_hz"])  # their ranges: the configuration schema
    out = {**vehicle, "output_hz": max(100.0, hz)}
    return out if dt is None else {**out, "dt_s": float(dt)}


def confirmed_states(rows: list, base_dt: float, limit_kN: float) -> list[str]:
    """The states of ``rows`` (a loop's, or its checkpoint's) whose running instability above ``limit_kN`` held
    at a step finer than the loop's ``base_dt``: a resumed loop does not confirm a later crossing again."""
    return [
        f"{r['km']:.0f} km"
        for r in rows
        if r.get("run_dt_s", base_dt) < base_dt * (1 - 1e-9) and r.get("sumY_rms_kN", 0.0) > limit_kN
    ]


#: the summary of a loop still running (or stopped on request): not a result, never a declared output
PROGRESS = "progress.json"


def write_summary(summary: dict, path: Path) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(summary, indent=1))


def write_history(hist: WearHistory, out: Path, summary: dict) -> None:
    """The loop's result files (module text), ``summary.json`` last."""
    out.mkdir(parents=True, exist_ok=True)
    df = pd.DataFrame(hist.rows)
    write_parquet(df, out / "evolution.parquet", {k: v for k, v in UNITS.items() if k in df.columns})
    write_csv_table(
        df,
        out / "evolution.csv",
        "long-term wear: one row per profile state (wpfts wear); units: "
        + ", ".join(f"{k} {v}" for k, v in UNITS.items() if k in df.columns and v),
    )
    write_profile(hist.final, out / "worn.csv")
    write_profile(hist.final, out / "worn.prw")
    for km, p in hist.saved.items():
        write_profile(p, out / f"worn_{km}km.csv")
        write_profile(p, out / f"worn_{km}km.prw")
    y = np.interp(hist.sigma, arc_length(hist.final), hist.final.y) if hist.depth.size else np.zeros(0)
    write_csv_table(
        pd.DataFrame({"sigma_mm": hist.sigma * 1e3, "y_mm": y * 1e3, "depth_mm": hist.depth * 1e3}),
        out / "depth.csv",
        "cumulative wear depth normal to the profile against its arc length from "
        "the first point (sigma) and the worn profile's lateral position y (EN 13715), mm",
    )
    write_summary(summary, out / "summary.json")


def reprofiling_of(rows: list, limits: dict, wear: dict) -> dict:
    """:func:`reprofiling` with the config's limits: EN 15313 ``limits``, ``wear.conicity_limit`` on the measure
    ``wear.conicity_measure`` and ``wear.hollow_limit_mm``."""
    with keys_of("wear"):
        return reprofiling(
            rows,
            limits,
            wear["conicity_limit"],
            wear["hollow_limit_mm"],
            conicity_measure=CONICITY_MEASURES[wear["conicity_measure"]],
        )


def summarise(hist: WearHistory, limits: dict, wear: dict, wall_time: float, name: str) -> dict:
    rows = hist.rows
    doc = {k: [float(r.get(k, np.nan)) for r in rows] for k in SERIES}
    doc.update(reprofiling_of(rows, limits, wear))
    doc.update(
        steps=max((int(r["step"]) for r in rows), default=0),
        rejected_steps=int(sum(r.get("step_rejected", 0) for r in rows)),
        total_km=float(wear["total_km"]),
        wall_time_s=wall_time,
        status=hist.status,
        reason=hist.reason,
        profile=name,
    )
    return json.loads(json.dumps(doc).replace("NaN", "null"))


def configured_wear(
    wheel: Profile,
    out: Path,
    *,
    track_params: dict,
    track_cfg: dict,
    irregularities,
    irregularity_seed: int,
    contact: dict,
    vehicle: dict,
    geometry: dict,
    cci: dict,
    wear: dict,
    limits: dict,
    log=print,
    fresh: bool = False,
) -> dict:
    """Wear ``wheel`` as configured; writes its checkpoint and progress into ``out`` after every step and its
    results when it has ended (module text); returns the summary. ``irregularities``: the track's, made with
    ``irregularity_seed`` (the config's ``seeds.irregularities``, which also seeds the states' own with
    ``wear.realisations: per_state`` or ``per_segment``, :mod:`wpfts.wear.realisations`).

    The loop goes on from the checkpoint in ``out`` when it is of the same wheel, configuration and code
    (:mod:`wpfts.wear.checkpoint`) unless ``fresh``. A SIGTERM or SIGINT stops it before its next state's run,
    its checkpoint written and its results not: :class:`wpfts.stopping.StopRequested` is raised."""
    settings = WearSettings.from_config(wear, contact)
    vehicle = loop_vehicle(vehicle, wear)
    q0 = static_wheel_load(vehicle["parameters"])
    measure = profile_measures(track_params, geometry, cci, q0)
    key = fingerprint(
        wheel,
        settings,
        track_params=track_params,
        track_cfg=track_cfg,
        irregularities=irregularities,
        irregularity_seed=int(irregularity_seed) if settings.realisations != "fixed" else None,
        contact=contact,
        vehicle={k: v for k, v in vehicle.items() if k != "keep_runs"},
        geometry=geometry,
        cci=cci,
        files=file_hashes(vehicle["parameters"], track_params["rail"]),
    )
    resume, why = (None, "a fresh start was asked") if fresh else load_checkpoint(out / CHECKPOINT, key, settings)
    log(f"wear loop: {why}" if resume else f"wear loop from 0 km: {why}")

    base_dt = float(vehicle["dt_s"])
    limit_kN = instability_limit(q0) * 1e-3
    # the first state whose running instability a finer step confirmed: later ones are not confirmed again
    done = [r for r in resume.rows if r["step"] < resume.step] if resume else []  # the rows a resume keeps
    confirmed = confirmed_states(done, base_dt, limit_kN)
    previous = dict(done[-1]) if done else {}  # the last state's run: where the next one starts (first_step)

    def unstable(res):
        """A reason to confirm a run at a finer step: its EN 14363 running instability above the limit (the
        loop's one limit taken from its runs), until one state's is confirmed so."""
        if confirmed:
            return None
        rms = run_instability(res.stored(), q0)["sumY_rms_kN"]
        return f"ΣY RMS {rms:.1f} kN above its limit {limit_kN:.1f} kN" if rms > limit_kN else None

    short = short_track(track_cfg, settings.track_share) if settings.track_share < 1 else None
    run_track = short.track if short is not None else track_cfg
    states = configured_realisations(
        settings.realisations, irregularities, track_cfg["irregularities"], irregularity_seed
    )

    def simulate(profile, state):
        irr = states.of_state(state)

        def prepare(dt):
            veh = {**vehicle, "dt_s": dt}
            return prepare_track_run(profile, track_params, run_track, irr, contact, veh, geometry)

        try:
            start = first_step(base_dt, previous)
            res, dt, why = run_refined(prepare, start, log=lambda m: log(f"{profile.name}: {m}"), suspect=unstable)
        except StepTooLarge as e:  # refused even at the finest step: name the loop's own steps
            raise StepTooLarge(
                f"{profile.name}: {e} (the wear loop's runs take wear.dt_s, null: vehicle.dt_s, refined down to "
                f"{FINEST_STEP_S:g} s)"
            ) from e
        if dt < base_dt and res.status == "ok" and why:
            confirmed.append(profile.name)
        previous.update(run_dt_s=dt, creep_step_p999=res.meta.get("creep_step_p999", np.nan))
        return res

    def replay(res, profile, state):
        veh = {**vehicle, "dt_s": float(res.meta["dt"])}
        sim = prepare_track_run(profile, track_params, run_track, states.of_state(state), contact, veh, geometry)
        return replay_run(res, sim)

    def on_step(h):
        save_checkpoint(out / CHECKPOINT, h, key, settings)
        write_summary(summarise(h, limits, wear, h.wall_time, wheel.name), out / PROGRESS)

    def stop(rows):
        if not wear["stop_at_reprofiling"]:
            return None
        r = reprofiling_of(rows, limits, wear)
        return (
            None
            if r["reprofiling_km"] is None
            else f"reprofiling at {r['reprofiling_km']:.0f} km ({r['reprofiling_reason']})"
        )

    out.mkdir(parents=True, exist_ok=True)
    with stop_requests() as requested:
        hist = wear_evolution(
            wheel,
            simulate,
            measure,
            settings,
            r0=track_params["r0_mm"] * 1e-3,
            mu=friction(contact),  # the friction the runs use
            on_step=on_step,
            log=log,
            resume=resume,
            stop=stop,
            stop_requested=requested,
            sample_weight=short.weight if short is not None else None,
            replay=replay,
        )
    summary = summarise(hist, limits, wear, hist.wall_time, wheel.name)
    if hist.status == "stopped":  # the checkpoint of the last step stands; no result is written
        write_summary(summary, out / PROGRESS)
        raise StopRequested(
            f"{wheel.name}: the wear loop stopped {hist.reason}; its checkpoint {out / CHECKPOINT} goes on from "
            f"{hist.km:.0f} km when it is run again",
            requested(),
        )
    write_history(hist, out, summary)  # the checkpoint of the last step stands: a resume redoes the final state
    (out / PROGRESS).unlink(missing_ok=True)
    return summary


def wear_of_config(
    wheel: Profile,
    out: Path,
    cfg: dict,
    *,
    irregularities,
    vehicle: dict,
    wear: dict | None = None,
    log=print,
    fresh: bool = False,
) -> dict:
    """:func:`configured_wear` with every section from the complete configuration ``cfg`` (with its
    ``track_params``, as :func:`wpfts.cli.configured_inputs` gives it), the ``vehicle`` section and the ``wear``
    section given (None: the configuration's)."""
    return configured_wear(
        wheel,
        out,
        track_params=cfg["track_params"],
        track_cfg=cfg["track"],
        irregularities=irregularities,
        irregularity_seed=cfg["seeds"]["irregularities"],
        contact=cfg["contact"],
        vehicle=vehicle,
        geometry=cfg["geometry"],
        cci=cfg["cci"],
        wear=cfg["wear"] if wear is None else wear,
        limits=cfg["profiles"]["en15313_limits"],
        log=log,
        fresh=fresh,
    )
