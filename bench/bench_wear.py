"""Benchmark of the long-term wear: the wear of one track run (S1002/60E2, the paper's 15 km track at 200 km/h,
100 Hz of the run's samples, Jendel's map on the configured slip field ``wear.slip``, exact by default) and one
update step of the loop (run, wear, smoothing, update, measures). Usage: .venv/bin/python bench/bench_wear.py
[repeats]"""

import statistics
import sys
import time

from wpfts.config import load as load_config
from wpfts.geometry.layout import track_params
from wpfts.profiles import wheel_profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.run import prepare_track_run
from wpfts.wear.archard import run_wear
from wpfts.wear.evolution import WearSettings

n = int(sys.argv[1]) if len(sys.argv) > 1 else 3
cfg = load_config(None)
tc = cfg["track"]
layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])
wheel = wheel_profile("S1002", 1e-4)
settings = WearSettings.from_config(cfg["wear"], cfg["contact"])
t = time.perf_counter()
res = prepare_track_run(wheel, track_params(cfg), tc, irr, cfg["contact"], cfg["vehicle"], cfg["geometry"]).run()
print(f"track run: {time.perf_counter() - t:.2f} s ({res.status})")
run = res.stored()
every = int(round(res.fs / settings.sample_hz))
run_wear(run, wheel, settings.law, 0.3, 0.46, every=every)  # compile
times = []
for _ in range(n):
    t = time.perf_counter()
    w = run_wear(run, wheel, settings.law, 0.3, 0.46, every=every)
    times.append(time.perf_counter() - t)
print(
    f"wear of one run at {settings.sample_hz:g} Hz: median {statistics.median(times):.2f} s ({n} runs, min "
    f"{min(times):.2f}, max {max(times):.2f}); worn volume of wheel 1 right {w.volume[0] * 1e9:.2f} mm^3"
)
