"""How stiff the wear loop is at one state (docs/model.md §18, "Why the step decides"): the explicit step of the
threshold (its largest smoothed depth = ``wear.threshold_mm``) cut into fractions c, each worn profile run, and
the rate at the point of the state's largest rate read again, with Jendel's map and without its seizure region.
A rate that falls by half at c = 0.1 relieves itself within a tenth of the step: an explicit step that long is
beyond its stability limit there.

    .venv/bin/python bench/study_wear_stiffness.py PROFILE [--c 0.02 0.05 0.1 0.2 0.5 1] [--config F]

PROFILE: a wheel name (S1002) or a profile file (a `wpfts wear` output's worn_<km>km.csv). Prints one line per
fraction: the largest rate and where it lies, the rate at the state's own largest point (with and without
seizure), the L1 change of the rate across the profile and the worn-area rate, relative to the state's.
"""

import argparse
import dataclasses
import types

import numpy as np

from wpfts.cli import configured_inputs
from wpfts.profiles import read_profile, wheel_profile
from wpfts.vehicle.run import prepare_track_run
from wpfts.wear.archard import run_wear
from wpfts.wear.evolution import WearSettings, smoothed_rate
from wpfts.wear.run import loop_vehicle
from wpfts.wear.update import arc_length, worn_profile


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("profile")
    ap.add_argument("--c", nargs="+", type=float, default=[0.02, 0.05, 0.1, 0.2, 0.5, 1.0])
    ap.add_argument("--config", default=None)
    a = ap.parse_args()
    cfg, _, irr, vehicle = configured_inputs(types.SimpleNamespace(config=a.config, wheel="S1002", rail="60E2"))
    settings = WearSettings.from_config(cfg["wear"], cfg["contact"])
    veh = loop_vehicle(vehicle, cfg["wear"])
    no_seizure = dataclasses.replace(settings.law, p_seizure_H=1e9)
    mu, r0 = cfg["contact"]["mu"], cfg["wheelset"]["r0_mm"] * 1e-3

    def rates(profile):
        """(arc-length grid, smoothed rate, the same without seizure), m/km."""
        prep = prepare_track_run(profile, cfg["track_params"], cfg["track"], irr, cfg["contact"], veh, cfg["geometry"])
        res = prep.run()
        run = res.stored()
        every = max(1, int(round(float(res.fs) / settings.sample_hz)))
        out = [run_wear(run, profile, law, mu, r0, every=every) for law in (settings.law, no_seizure)]
        return out[0].sigma, smoothed_rate(out[0], settings)[0], smoothed_rate(out[1], settings)[0]

    name = a.profile
    p0 = read_profile(name) if name.endswith((".csv", ".prw", ".whl")) else wheel_profile(name, 1e-4)
    sigma, r, r_ns = rates(p0)
    h = settings.threshold_mm * 1e-3 / r.max()
    y = np.interp(sigma, arc_length(p0), p0.y) * 1e3
    i = int(np.argmax(r))
    print(
        f"{p0.name}: explicit step {h:.0f} km; largest rate {r.max() * 1e7:.3f} mm per 10 000 km at y {y[i]:.1f} mm "
        f"({r_ns[i] * 1e7:.3f} without seizure)"
    )
    for c in a.c:
        pc = worn_profile(p0, sigma, c * h * r, "probe", "probe")
        s2, rc, rc_ns = rates(pc)
        n = min(rc.size, r.size)
        yc = np.interp(s2[np.argmax(rc)], arc_length(pc), pc.y) * 1e3
        print(
            f"c {c:4.2f} ({c * settings.threshold_mm:.3f} mm there): largest {rc.max() * 1e7:.3f} at y {yc:.1f} mm; "
            f"at y {y[i]:.1f} mm {rc[i] * 1e7:.3f} ({rc_ns[i] * 1e7:.3f} without seizure); "
            f"L1 change {np.abs(rc[:n] - r[:n]).sum() / r.sum():.3f}; area rate x{rc.sum() / r.sum():.3f}",
            flush=True,
        )


if __name__ == "__main__":
    main()
