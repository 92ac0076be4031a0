"""Benchmark: the whole 15 km track run of the default config (S1002 on 60E2 1:40, 200 km/h, TB/T 3352
irregularities), one core; wall time of the integration (the contact table and the irregularities are
built once outside the timing) and the real-time factor. Median of several runs."""

import statistics
import sys
import time
from pathlib import Path

import yaml

from wpfts.geometry.layout import track_params
from wpfts.profiles import wheel_profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.run import prepare_track_run


def main(repeat: int = 3):
    cfg = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
    tc = cfg["track"]
    lay = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], lay.length, cfg["seeds"]["irregularities"])
    track = track_params(cfg)
    wheel = wheel_profile("S1002", 1e-4)
    t0 = time.perf_counter()
    prepare_track_run(wheel, track, tc, irr, cfg["contact"], cfg["vehicle"], cfg["geometry"]).run(2.0)  # compile
    setup = time.perf_counter() - t0
    walls, rtf = [], []
    for _ in range(repeat):
        sim = prepare_track_run(wheel, track, tc, irr, cfg["contact"], cfg["vehicle"], cfg["geometry"])
        res = sim.run()
        walls.append(res.wall_time)
        rtf.append(res.real_time_factor)
    print(
        f"track run {lay.length / 1e3:.2f} km at {cfg['vehicle']['speed_kmh']:.0f} km/h, {res.t[-1]:.1f} s simulated "
        f"({res.status}): median wall {statistics.median(walls):.2f} s over {repeat} runs "
        f"(min {min(walls):.2f}, max {max(walls):.2f}); real-time factor {statistics.median(rtf):.1f}; "
        f"first call incl. compile/cache load and table {setup:.1f} s"
    )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
