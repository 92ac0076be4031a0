"""Benchmark of the rigid–flexible model (issue 9): the RD of S1002/60E2 on the default config on one core —
wall time of the whole per-profile computation (model, track modes, run, wear), median of several runs —
and RD of two clearly different RSFT profiles (the α corners)."""

import statistics
import sys
import time

from wpfts.config import load as load_config
from wpfts.flexible.run import prepare_rd_run, rd_row
from wpfts.geometry.conicity import nominal_conicity
from wpfts.geometry.contact import lateral_grid
from wpfts.geometry.layout import track_geometry, track_params
from wpfts.profiles import wheel_profile
from wpfts.profiles.rsft import rsft


def one(wheel, cfg, tp):
    t0 = time.perf_counter()
    rf = prepare_rd_run(wheel, tp, cfg["contact"], cfg["vehicle"], cfg["geometry"], cfg["rd"])
    row, res, _ = rd_row(rf)
    return row, rf, time.perf_counter() - t0


def main(repeat: int = 3):
    cfg = load_config(None)
    tp = track_params(cfg)
    base = wheel_profile("S1002", 1e-4)
    one(base, {**cfg, "rd": {**cfg["rd"], "revolutions": 1}}, tp)  # compile / cache load
    walls, runs = [], []
    for _ in range(repeat):
        row, rf, w = one(base, cfg, tp)
        walls.append(w)
        runs.append(row["rd_wall_time"])
    print(
        f"RD S1002/{tp['rail']}: {row['RD']:.5f} nm (worst {row['RD_wheel']}; mean wear {row['wear_mean_nm']:.4f} "
        f"nm) over {cfg['rd']['revolutions']} revolutions; {rf.n_state} states ({rf.wom.size} wheelset modes per "
        f"wheelset, {rf.track_modes['vertical'].n} + {rf.track_modes['lateral'].n} modes per rail); one core: "
        f"median wall per profile {statistics.median(walls):.2f} s over {repeat} runs (min {min(walls):.2f}, "
        f"max {max(walls):.2f}; integration alone median {statistics.median(runs):.2f} s)"
    )
    t = track_geometry(base, **tp).table(y=lateral_grid(15.0, 0.05), roll=True)
    print(f"S1002 conicity at 3 mm {nominal_conicity(t.y, t['dr']):.4f}")
    for a1, a2 in ((0.95, 0.98), (1.05, 1.02)):
        w = rsft(base, a1, a2)
        row, _, wall = one(w, cfg, tp)
        t = track_geometry(w, **tp).table(y=lateral_grid(15.0, 0.05), roll=True)
        c = nominal_conicity(t.y, t["dr"])
        print(
            f"RSFT α1 = {a1}, α2 = {a2}: RD {row['RD']:.5f} nm (worst {row['RD_wheel']}), mean wear "
            f"{row['wear_mean_nm']:.4f} nm, conicity at 3 mm {c:.4f}; {wall:.1f} s"
        )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
