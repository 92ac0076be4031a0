"""``wpfts simulate`` (the vehicle over the configured track) and ``wpfts evaluate`` (all eleven objectives of
one profile, as the workflow computes them)."""

from __future__ import annotations

import json

from wpfts.cli._common import Progress, configured_run, rtf, warn_step
from wpfts.errors import InputError


def cmd_simulate(args) -> int:
    from pathlib import Path

    from wpfts.vehicle.simulate import write_run

    out = Path(args.out)
    if out.suffix.lower() not in (".h5", ".hdf5"):
        raise InputError(f"--out '{out}': the run is written as HDF5 (.h5)")
    progress = Progress()
    cfg, wheel, res, _ = configured_run(args, progress)
    progress(f"track run {res.status}: {res.t[-1]:.1f} s simulated; {rtf(res)}; writing {out}")
    warn_step(res)
    write_run(res, out, attrs={"profile": wheel.name, "rail": args.rail})
    print(
        f"{wheel.name} on {args.rail}: {res.status} ({res.reason}); {res.t[-1]:.1f} s simulated over "
        f"{res.s[-1] - res.s[0]:.0f} m; wall time {res.wall_time:.1f} s; real-time factor {res.real_time_factor:.1f}"
    )
    return 0 if res.status == "ok" else 1


def _overall_status(track_status: str, vrow: dict, rd: dict, obj: dict) -> str:
    """One profile's status as the objective table states it: the first run that ended early, else ok."""
    if track_status != "ok":
        return track_status
    if vrow.get("vcr_status") in ("derailed", "diverged"):
        return f"critical-speed run {vrow['vcr_status']}"
    if rd["rd_status"] != "ok":
        return f"rigid–flexible run {rd['rd_status']}"
    missing = [k for k, val in obj.items() if val is None]
    return f"incomplete: {', '.join(missing)} not computed" if missing else "ok"


def _track_objectives(cfg, wheel, res, sim) -> tuple[dict, dict]:
    """The eight track-run objectives and the CCI of a completed track run, as the workflow computes them from
    its files: (objectives, details)."""
    from wpfts.assess.cci import cci_row
    from wpfts.assess.track_run import OBJECTIVES as TRACK_OBJECTIVES
    from wpfts.assess.track_run import displacement_distribution, track_row
    from wpfts.geometry.contact import lateral_grid
    from wpfts.geometry.layout import track_geometry
    from wpfts.tables import as_in_csv

    run = res.stored(as_written=True)  # the file's precision, as the workflow computes them
    spin = cfg["objectives"]["wear_include_spin"]
    tr = track_row(run, sim.model.wheel_load, include_spin=spin, name=f"{wheel.name} run")
    obj = {k: tr[k] for k in TRACK_OBJECTIVES}
    g, c = cfg["geometry"], cfg["cci"]
    grid = lateral_grid(g["range_mm"], g["step_mm"])
    table = track_geometry(wheel, **cfg["track_params"]).table(y=grid, roll=g["roll"])
    # the distribution as the workflow's CCI reads it from its CSV file
    centres, dens = (as_in_csv(v) for v in displacement_distribution(run)[:2])
    crow = cci_row(
        table.y * 1e3, table["s_right"] * 1e3, (centres, dens), sigma_mm=c["sigma_mm"], window_mm=c["window_mm"]
    )
    obj["CCI"] = crow["CCI"]
    return obj, {"safety_ok": tr["safety_ok"], "CCI_gauss": crow["CCI_gauss"]}


def _critical_speed(cfg, sim, check: bool, progress) -> dict:
    """The stability row of the profile of ``sim`` (the deceleration run from its own start, through its step
    guard from vehicle.dt_s; the linear critical speed; with ``check`` the constant-speed check)."""
    from dataclasses import replace

    from wpfts.assess.stability import CriticalSpeedSettings, stability_row

    cs = CriticalSpeedSettings.from_config(cfg["critical_speed"])
    progress("critical speed: the linear analysis, then the decelerating run")
    vrow, _, _ = stability_row(
        sim.model,
        sim.wrt,
        cs,
        replace(sim.settings, dt=float(cfg["vehicle"]["dt_s"])),  # its own guard starts at vehicle.dt_s
        check=check,
        notes=lambda m: progress(f"the deceleration run: {m}"),
    )
    progress(f"critical speed {vrow['vcr']:.1f} km/h ({vrow.get('vcr_status', '')}); rigid–flexible run for RD")
    return vrow


def _radial_deviation(cfg, wheel) -> dict:
    """The rigid–flexible run's row (RD and its status) of ``wheel``."""
    from wpfts.flexible.run import prepare_rd_run, rd_row

    rf = prepare_rd_run(wheel, cfg["track_params"], cfg["contact"], cfg["vehicle"], cfg["geometry"], cfg["rd"])
    return rd_row(rf)[0]


def _stability_limit(cfg: dict, vcr) -> dict:
    """With ``profiles.vcr_margin``, the limit, the reserve and ``stability_ok`` of ``vcr`` (None: not
    computed), as the objective table has them (:func:`wpfts.assess.table.with_stability_limit`)."""
    import pandas as pd

    from wpfts.assess.table import with_stability_limit
    from wpfts.objectives import stability_limit_kmh

    limit = stability_limit_kmh(cfg)
    if limit is None:
        return {}
    row = with_stability_limit(pd.DataFrame({"vcr": [float("nan") if vcr is None else vcr]}), limit)
    return {
        "vcr_limit": float(row.vcr_limit[0]),
        "vcr_reserve": float(row.vcr_reserve[0]),
        "stability_ok": bool(row.stability_ok[0]),
    }


def _evaluation(args, progress, cfg: dict | None = None) -> dict:
    """The objectives of ``--wheel`` on ``--rail`` of one operating point (``--config``, or the complete config
    ``cfg``): the document ``wpfts evaluate`` writes, without its wall time."""
    from wpfts.objectives import names
    from wpfts.objectives import units as objective_units

    cfg, wheel, res, sim = configured_run(args, progress, cfg)
    progress(f"track run {res.status}: {res.t[-1]:.1f} s simulated; {rtf(res)}")
    warn_step(res)
    obj = {c: None for c in names(paper=True)}
    extra = {"creep_step_p999": res.meta.get("creep_step_p999"), "run_dt_s": res.meta.get("dt")}
    if res.status == "ok":
        track, details = _track_objectives(cfg, wheel, res, sim)
        obj.update(track)
        extra.update(details)
        progress(f"track objectives and CCI done (CCI {obj['CCI']:.3f})")
    vrow = _critical_speed(cfg, sim, args.check_vcr, progress)
    obj["vcr"] = None if vrow["vcr"] != vrow["vcr"] else vrow["vcr"]
    extra.update({k: v for k, v in vrow.items() if k not in ("vcr", "wall_time")})
    rd = _radial_deviation(cfg, wheel)
    obj["RD"] = None if rd["RD"] != rd["RD"] else rd["RD"]
    progress(f"RD {rd['rd_status']}")
    extra.update(rd_status=rd["rd_status"], rd_reason=rd["rd_reason"], RD_wheel=rd.get("RD_wheel"))
    extra.update(_stability_limit(cfg, obj["vcr"]))
    status = _overall_status(res.status, vrow, rd, obj)
    if status != "ok":  # a run that ended early: no objective values beside its status (the workflow's rule)
        obj = {k: None for k in obj}
    return {
        "profile": wheel.name,
        "rail": args.rail,
        "objectives": obj,
        "units": {k: objective_units()[k] for k in obj},
        "status": status,
        "reason": res.reason,
        "details": extra,
    }


def _scenario_evaluation(args, progress, cfg: dict, scenarios) -> dict:
    """Every scenario's evaluation of ``--wheel`` (``--rail`` the base config's rail, a scenario's own rail
    over it) and each objective's aggregates over them (:func:`wpfts.scenarios.aggregate`)."""
    from copy import copy

    from wpfts.objectives import get
    from wpfts.scenarios import aggregate, blend, scenario_config

    if args.rail is not None:
        cfg = {**cfg, "rail": {**cfg["rail"], "profile": args.rail}}
    b = blend(cfg["weights"]["aggregate"])
    per = {}
    for sc in scenarios:
        progress(f"scenario {sc.name} (weight {sc.weight:g}): {sc.overrides}")
        one = copy(args)
        one.rail = None  # the scenario's rail (its own, or the base config's)
        doc = _evaluation(one, lambda m, n=sc.name: progress(f"{n}: {m}"), scenario_config(cfg, sc))
        per[sc.name] = {"weight": sc.weight, "overrides": sc.overrides, **doc}
    first = per[scenarios[0].name]
    values = {k: {n: d["objectives"][k] for n, d in per.items()} for k in first["objectives"]}
    return {
        "profile": first["profile"],
        "scenarios": per,
        "aggregates": {k: _aggregates(aggregate(v, scenarios, get(k).sense), b) for k, v in values.items()},
        "aggregate": cfg["weights"]["aggregate"],
        "units": first["units"],
        "status": "ok" if all(d["status"] == "ok" for d in per.values()) else "not ok in every scenario",
        "safe_in_every_scenario": all(d["details"].get("safety_ok") is True for d in per.values()),
        **(
            {"stable_in_every_scenario": all(d["details"]["stability_ok"] for d in per.values())}
            if cfg["profiles"]["vcr_margin"] is not None
            else {}
        ),
    }


def _aggregates(agg: dict, b: float) -> dict:
    """An objective's mean, worst case and its scenario, and ``value``: what the workflow's optimisation sees
    (weights.aggregate: the blend b of mean and worst)."""
    from wpfts.scenarios import blended

    return {**agg, "value": blended(agg, b)}


def cmd_evaluate(args) -> int:
    """All eleven objectives of one profile: track run, critical speed, CCI, rigid–flexible run (RD); with
    scenarios (``--scenarios FILE`` or the ``scenarios`` section of ``--config``), in each of them and their
    aggregates."""
    import time
    from pathlib import Path

    from wpfts.config import load as load_config
    from wpfts.files import atomic_path, read_yaml
    from wpfts.scenarios import scenarios_of

    out = Path(args.out)
    if out.suffix.lower() != ".json":
        raise InputError(f"--out '{out}': the objectives are written as JSON (.json)")
    t0 = time.perf_counter()
    progress = Progress()
    cfg = load_config(args.config)
    if args.scenarios is not None:
        doc = read_yaml(args.scenarios, "--scenarios")
        if not isinstance(doc, dict) or "scenarios" not in doc:
            raise InputError(f"--scenarios '{args.scenarios}': a YAML file with a section scenarios:")
        cfg["scenarios"] = doc["scenarios"]
        if cfg["scenarios"] is None:
            raise InputError(f"--scenarios '{args.scenarios}': scenarios: null; name at least one")
    scenarios = scenarios_of(cfg)
    if scenarios:
        doc = _scenario_evaluation(args, progress, cfg, scenarios)
    else:
        doc = _evaluation(args, progress, cfg)
    doc["wall_time_s"] = time.perf_counter() - t0
    progress(f"writing {out}")
    with atomic_path(out) as tmp:
        tmp.write_text(json.dumps(doc, indent=1))
    print(json.dumps(doc, indent=1))
    return 0 if doc["status"] == "ok" else 1
