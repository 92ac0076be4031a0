"""Step study of the rigid–flexible run (issue 44): RD and its companions of S1002/60E2 and the RSFT corners
and centre at RK4 steps around the default (`rd.dt_s`), against a 4e-5 s reference, on the default config;
the integration's wall time alongside.

    .venv/bin/python bench/study_rd_step.py [dt_s ...] [profile ...]   # default: 8e-5 1e-4 1.25e-4 1.6e-4, all

Every step studied is inside `RDSettings.check`'s bound (RK4's stability limit for the highest wheelset mode kept,
3.5e-4 s at 1280 Hz).
"""

import sys

from wpfts.config import load as load_config
from wpfts.flexible.run import prepare_rd_run, rd_row
from wpfts.geometry.layout import track_params
from wpfts.profiles import wheel_profile
from wpfts.profiles.rsft import rsft

REFERENCE_S = 4e-5
PROFILES = (("S1002", None), ("0.95/0.98", (0.95, 0.98)), ("1.05/1.02", (1.05, 1.02)), ("0.95/1.02", (0.95, 1.02)))
PROFILES += (("1.05/0.98", (1.05, 0.98)), ("1.00/1.00", (1.0, 1.0)), ("1.035/1.00", (1.035, 1.0)))
COLUMNS = ("RD", "wear_mean_nm")


def rd_at(wheel, cfg, tp, dt):
    rf = prepare_rd_run(wheel, tp, cfg["contact"], cfg["vehicle"], cfg["geometry"], {**cfg["rd"], "dt_s": dt})
    return rd_row(rf)[0]


def main(steps, names=None):
    cfg = load_config(None)
    tp = track_params(cfg)
    base = wheel_profile("S1002", 1e-4)
    print(f"| profile | step s | RD nm | RD against {REFERENCE_S:g} s | mean wear against it | worst wheel | run s |")
    print("|---|---|---|---|---|---|---|")
    for name, alpha in PROFILES:
        if names and name not in names:
            continue
        wheel = base if alpha is None else rsft(base, *alpha)
        ref = rd_at(wheel, cfg, tp, REFERENCE_S)
        print(f"| {name} | {REFERENCE_S:g} | {ref['RD']:.6f} | | | {ref['RD_wheel']} | {ref['rd_wall_time']:.1f} |")
        for dt in steps:
            r = rd_at(wheel, cfg, tp, dt)
            d = {c: (r[c] / ref[c] - 1) * 100 for c in COLUMNS}
            print(
                f"| {name} | {dt:g} | {r['RD']:.6f} | {d['RD']:+.3f} % | {d['wear_mean_nm']:+.3f} % | "
                f"{r['RD_wheel']} | {r['rd_wall_time']:.1f} |",
                flush=True,
            )


if __name__ == "__main__":
    args = sys.argv[1:]
    only = [a for a in args if "/" in a or a == "S1002"]  # profile names as in PROFILES, e.g. S1002 1.05/1.02
    main([float(a) for a in args if a not in only] or [8e-5, 1e-4, 1.25e-4, 1.6e-4], only)
