"""How the wear of one track run depends on the integration step (docs/model.md §18, the step of the wear
loop's runs): for each profile (new or a worn state of a loop) one run of the paper's track per step, its
wear as the loop takes it (Jendel's map on the configured slip field, the mean of the configured wheels,
smoothed), compared with the smallest step's.

    .venv/bin/python bench/study_wear_step.py PROFILE [PROFILE ...] [--dt MS ...] [--hz HZ] [--config F]

PROFILE: a wheel name (S1002) or a profile file (a `wpfts wear` output's worn_50000km.csv). --dt: the steps
in ms (default 0.25 0.5 1); --hz: the runs' record rate (default vehicle.output_hz, 500 Hz; the loop's is
wear.sample_hz, 100 Hz). Prints one Markdown row per profile and step: the largest depth rate (mm per
10 000 km, the number the loop's mileage step follows) and where on the profile it lies, the worn area rate,
the L1 distance of the smoothed rate across the profile from the first step's (relative to its L1 norm),
the MBS-based CCI and the EN 14363 ΣY RMS of the run, the run's wall time.
"""

import argparse
import time
import types

import numpy as np

from wpfts.assess.cci import mbs_cci
from wpfts.assess.track_run import displacement_distribution, run_instability
from wpfts.cli import configured_inputs
from wpfts.geometry.contact import lateral_grid
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import read_profile, wheel_profile
from wpfts.vehicle.parameters import static_wheel_load
from wpfts.vehicle.run import prepare_track_run
from wpfts.wear.archard import run_wear
from wpfts.wear.evolution import WearSettings, smoothed_rate
from wpfts.wear.update import arc_length


def wear_of_run(profile, cfg, irr, vehicle, settings, q0) -> dict:
    """One run of ``profile`` with the ``vehicle`` section given, and the loop's smoothed wear rate of it."""
    t = time.perf_counter()
    res = prepare_track_run(profile, cfg["track_params"], cfg["track"], irr, cfg["contact"], vehicle, cfg["geometry"])
    res = res.run()
    wall = time.perf_counter() - t
    if res.status != "ok":
        return {"status": res.status}
    run = res.stored()
    every = max(1, int(round(float(res.fs) / settings.sample_hz)))
    rw = run_wear(run, profile, settings.law, cfg["contact"]["mu"], cfg["wheelset"]["r0_mm"] * 1e-3, every=every)
    dsig = float(rw.sigma[1] - rw.sigma[0])
    rate = smoothed_rate(rw, settings)[0] * 1e7  # mm per 10 000 km
    y = np.interp(rw.sigma, arc_length(profile), profile.y)
    g = cfg["geometry"]
    tab = track_geometry(profile, **cfg["track_params"]).table(y=lateral_grid(g["range_mm"], g["step_mm"]), roll=True)
    centres, dens, _ = displacement_distribution(run)
    cci = mbs_cci(tab.y * 1e3, tab["s_right"] * 1e3, centres, dens, cfg["cci"]["window_mm"])["CCI"]
    return {
        "status": "ok",
        "rate": rate,
        "max_rate": float(rate.max()),
        "y_max_mm": float(y[np.argmax(rate)] * 1e3),
        "area_rate": float(np.sum(rate) * dsig * 1e3),  # mm² per 10 000 km
        "CCI": float(cci),
        "sumY": float(run_instability(run, q0)["sumY_rms_kN"]),
        "wall": wall,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("profiles", nargs="+")
    ap.add_argument("--dt", nargs="+", type=float, default=[0.25, 0.5, 1.0], help="steps, ms")
    ap.add_argument("--hz", type=float, default=None, help="record rate of the runs, Hz [vehicle.output_hz]")
    ap.add_argument("--config", default=None)
    a = ap.parse_args()
    cfg, _, irr, vehicle = configured_inputs(types.SimpleNamespace(config=a.config, wheel="S1002", rail="60E2"))
    if a.hz is not None:
        vehicle["output_hz"] = a.hz
    settings = WearSettings.from_config(cfg["wear"], cfg["contact"])
    q0 = static_wheel_load(vehicle.get("parameters"))
    print(
        "| profile | step ms | max rate mm/10⁴ km | at y mm | area rate mm²/10⁴ km | L1 from the first step "
        "| CCI 1/mm | ΣY RMS kN | run s |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for spec in a.profiles:
        p = wheel_profile(spec, cfg["baseline"]["step_mm"] * 1e-3) if "." not in spec else read_profile(spec)
        ref = None
        for dt in a.dt:
            r = wear_of_run(p, cfg, irr, {**vehicle, "dt_s": dt * 1e-3}, settings, q0)
            if r["status"] != "ok":
                print(f"| {spec} | {dt:g} | run {r['status']} | | | | | | |", flush=True)
                continue
            ref = r if ref is None else ref
            n = min(ref["rate"].size, r["rate"].size)
            l1 = np.abs(r["rate"][:n] - ref["rate"][:n]).sum() / np.abs(ref["rate"][:n]).sum()
            print(
                f"| {spec} | {dt:g} | {r['max_rate']:.4f} | {r['y_max_mm']:.1f} | {r['area_rate']:.3f} | {l1:.4f} "
                f"| {r['CCI']:.3g} | {r['sumY']:.2f} | {r['wall']:.1f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
