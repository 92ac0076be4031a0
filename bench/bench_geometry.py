"""Benchmark: one full contact table with roll (S1002 on 60E2 at 1:40, ±15 mm, 0.05 mm: 601 positions).

Prints the median wall time of several runs after a warm-up call (numba compilation is cached on disk).
"""

import statistics
import time

from wpfts.geometry.layout import track_geometry
from wpfts.profiles import s1002


def main(repeat=7):
    geo = track_geometry(s1002(), "60E2", "1:40")
    geo.table()  # warm-up (loads or compiles the kernels)
    runs = []
    for _ in range(repeat):
        t = time.perf_counter()
        geo.table()
        runs.append(time.perf_counter() - t)
    t0 = time.perf_counter()
    geo.table(roll=False)
    t_noroll = time.perf_counter() - t0
    print(
        f"contact table with roll, 601 positions: median {statistics.median(runs) * 1e3:.0f} ms "
        f"(min {min(runs) * 1e3:.0f}, max {max(runs) * 1e3:.0f}, {repeat} runs); without roll {t_noroll * 1e3:.0f} ms"
    )


if __name__ == "__main__":
    main()
