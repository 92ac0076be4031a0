"""Benchmark: the whole 15 km track run of the default config (S1002 on 60E2 1:40, 200 km/h, TB/T 3352
irregularities), one core; wall time of the integration (the contact table and the irregularities are
built once outside the timing), the real-time factor and the time per right-hand-side evaluation (4 per RK4
step). Median of several runs.

    .venv/bin/python bench/bench_vehicle.py [REPEAT] [--creep-model table kalker …] [--km 3]

With several creep models, each is timed in turn: the difference to ``kalker`` (Kalker's linear law, the
cheapest) is what the configured law costs inside the right-hand side.
"""

import argparse
import statistics
import time

from wpfts.config import load as load_config
from wpfts.geometry.layout import track_params
from wpfts.profiles import wheel_profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.run import prepare_track_run


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("repeat", nargs="?", type=int, default=3)
    ap.add_argument("--creep-model", nargs="+", default=[None], help="contact.creep_model values [the config's]")
    ap.add_argument("--km", type=float, default=None, help="run length, km [the whole track]")
    a = ap.parse_args()
    cfg = load_config(None)
    tc = cfg["track"]
    lay = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], lay.length, cfg["seeds"]["irregularities"])
    track = track_params(cfg)
    wheel = wheel_profile("S1002", 1e-4)
    vehicle = {**cfg["vehicle"], "length_km": a.km}
    for model in a.creep_model:
        contact = {**cfg["contact"], **({"creep_model": model} if model else {})}
        t0 = time.perf_counter()
        prepare_track_run(wheel, track, tc, irr, contact, vehicle, cfg["geometry"]).run(2.0)  # compile
        setup = time.perf_counter() - t0
        walls, rtf = [], []
        for _ in range(a.repeat):
            res = prepare_track_run(wheel, track, tc, irr, contact, vehicle, cfg["geometry"]).run()
            walls.append(res.wall_time)
            rtf.append(res.real_time_factor)
        wall = statistics.median(walls)
        evals = 4 * (res.t[-1] - res.t[0]) / vehicle["dt_s"]
        print(
            f"{contact['creep_model']}: track run {(a.km or lay.length / 1e3):.2f} km at {vehicle['speed_kmh']:.0f} "
            f"km/h, {res.t[-1]:.1f} s simulated ({res.status}): median wall {wall:.2f} s over {a.repeat} runs "
            f"(min {min(walls):.2f}, max {max(walls):.2f}); real-time factor {statistics.median(rtf):.1f}; "
            f"{wall / evals * 1e6:.2f} µs per right-hand side; first call incl. compile/cache load and table "
            f"{setup:.1f} s",
            flush=True,
        )


if __name__ == "__main__":
    main()
