"""Study (not a timing benchmark): the objectives of S1002 and of RSFT candidates at the corners and the
centre of the paper's α box, on the default config, at vehicle.dt_s = 1 ms and 0.5 ms against 0.25 ms
(issue 44's step study): the nine of the track run, as `wpfts evaluate` computes them, and the critical
speed by the paper's deceleration method (RD has its own step, rd.dt_s), with each track run's creep step
figure. Prints one line per profile and step and the relative differences; writes the table to --out (CSV).

Usage: python bench/study_objective_step.py [--out FILE] [--steps 2.5e-4 5e-4 1e-3] [--profiles NAME ...]"""

import argparse
import json

import pandas as pd

from wpfts.objectives import names
from wpfts.profiles import rsft, wheel_profile

OBJ = [n for n in names(paper=True) if n not in ("RD", "vcr")]
#: (name, α1, α2): the baseline and the α box's corners and centre (the corners span the candidates'
#: conicity, 0.004 … 0.29 at 3 mm, and their flange contact)
PROFILES = {
    "S1002": None,
    "a0.95_0.98": (0.95, 0.98),
    "a0.95_1.02": (0.95, 1.02),
    "a1.05_0.98": (1.05, 0.98),
    "a1.05_1.02": (1.05, 1.02),
    "a1.025_1.00": (1.025, 1.0),
}


def evaluate(wheel, dt: float) -> dict:
    """The ten objectives that depend on the vehicle's step (RD has its own, rd.dt_s) of ``wheel`` on the
    default config at ``dt``, as `wpfts evaluate` computes them, and the track run's creep step figure."""
    from wpfts.assess.cci import cci_row
    from wpfts.assess.stability import CriticalSpeedSettings, stability_row
    from wpfts.assess.track_run import OBJECTIVES, displacement_distribution, track_row
    from wpfts.config import load
    from wpfts.geometry.contact import lateral_grid
    from wpfts.geometry.layout import track_geometry, track_params
    from wpfts.track.irregularities import configured_irregularities
    from wpfts.track.layout import design_layout
    from wpfts.vehicle.run import prepare_track_run

    cfg = load(None)
    tc, g, c = cfg["track"], cfg["geometry"], cfg["cci"]
    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])
    tp = track_params(cfg)
    sim = prepare_track_run(wheel, tp, tc, irr, cfg["contact"], {**cfg["vehicle"], "dt_s": dt}, g)
    res = sim.run()
    out = {"status": res.status, "creep_step_p999": res.meta.get("creep_step_p999"), "track_wall_s": res.wall_time}
    if res.status == "ok":
        run = res.stored(as_written=True)
        tr = track_row(run, sim.model.wheel_load, include_spin=cfg["objectives"]["wear_include_spin"])
        out.update({k: tr[k] for k in OBJECTIVES})
        table = track_geometry(wheel, **tp).table(y=lateral_grid(g["range_mm"], g["step_mm"]), roll=g["roll"])
        centres, dens = displacement_distribution(run)[:2]
        crow = cci_row(table.y * 1e3, table["s_right"] * 1e3, (centres, dens), sigma_mm=c["sigma_mm"],
                       window_mm=c["window_mm"])  # fmt: skip
        out["CCI"] = crow["CCI"]
    vrow, vres, _ = stability_row(sim.model, sim.wrt, CriticalSpeedSettings.from_config(cfg["critical_speed"]),
                                  sim.settings)  # fmt: skip
    out.update(vcr=vrow["vcr"], vcr_mode=vrow["vcr_mode"], vcr_status=vrow["vcr_status"], vcr_wall_s=vres.wall_time)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="objective_step.csv")
    ap.add_argument("--steps", type=float, nargs="+", default=[2.5e-4, 5e-4, 1e-3])
    ap.add_argument("--profiles", nargs="+", default=list(PROFILES))
    a = ap.parse_args()
    rows = []
    base = wheel_profile("S1002", 1e-4)
    for name in a.profiles:
        alphas = PROFILES[name]
        wheel = base if alphas is None else rsft(base, *alphas)
        for dt in a.steps:
            r = {"profile": name, "dt_s": dt, **evaluate(wheel, dt)}
            rows.append(r)
            print(json.dumps(r), flush=True)
    t = pd.DataFrame(rows)
    t.to_csv(a.out, index=False)
    ref = t[t.dt_s == min(a.steps)].set_index("profile")
    objs = [c for c in (*OBJ, "vcr") if c in t.columns]
    for dt in sorted(a.steps)[1:]:
        d = t[t.dt_s == dt].set_index("profile")
        rel = (d[objs] - ref[objs]) / ref[objs].abs()
        print(f"\nrelative difference at {dt:g} s against {min(a.steps):g} s (%):")
        print((rel * 100).round(3).to_string())
        print("creep_step_p999:", d["creep_step_p999"].round(2).to_dict())


if __name__ == "__main__":
    main()
