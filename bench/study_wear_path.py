"""Compare wear loops of one wheel run with other step settings (docs/model.md §18, "The step"): the largest
depth and the worn area at the given mileages (linear between states), the states and rejected trial steps each
loop took to get there, and the track runs they cost. Reads a finished loop's ``evolution.parquet`` or a running
one's ``checkpoint.npz``.

    .venv/bin/python bench/study_wear_path.py DIR [DIR …] --at 10000 25000 50000 150000
    .venv/bin/python bench/study_wear_path.py DIR_H DIR_H/2 [DIR_H/4 …] --richardson --at 75000 150000

``--richardson``: the loops are the same loop at successive halvings of its mileage-step bound
(``wear.max_step_km``): each pair's first-order Richardson estimate of the limit, 2·f(h/2) − f(h), of the largest
depth and the worn area, and, from three on, the observed ratio of successive differences (0.5 for a
first-order error).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np


def rows_of(d: Path) -> list[dict]:
    if (d / "summary.json").exists() and not (d / "progress.json").exists():  # else it goes on to a longer mileage
        import pandas as pd

        return pd.read_parquet(d / "evolution.parquet").to_dict("records")
    with np.load(d / "checkpoint.npz") as c:
        return json.loads(str(c["meta"]))["rows"]


def at(rows: list[dict], km: float, key: str) -> float:
    x = np.array([r["km"] for r in rows])
    return float(np.interp(km, x, [r[key] for r in rows])) if x[-1] >= km - 1e-6 else np.nan


def runs(rows: list[dict]) -> int:
    """The track runs these states cost: each state's own, and its step's trials beyond the one that became the
    next state (``step_runs`` where the loop records it; else one trial per rejection under the explicit control)."""
    extra = 0
    for r in rows:
        if not np.isfinite(r.get("step_km", np.nan)):
            continue
        n, it = r.get("step_runs"), r.get("step_iterations")
        rej = int(np.nan_to_num(r.get("step_rejected", 0) or 0))
        if n is not None and np.isfinite(n) and n > 0:
            extra += int(n) - 1
        else:  # a loop that did not record it: its last trial's runs and one a rejection (a lower bound)
            extra += (int(it) - 1 if it is not None and np.isfinite(it) and it > 0 else 0) + rej
    return len(rows) + extra


def richardson(dirs: list[Path], mileages) -> int:
    """The limit of successive halvings of the bound by first-order extrapolation (module text)."""
    loops = [rows_of(d) for d in dirs]
    for key, unit in (("max_depth_mm", "mm"), ("worn_area_mm2", "mm²")):
        print(f"\n{key} ({unit}) | " + " | ".join(d.name for d in dirs) + " | Richardson of each pair | ratio")
        for k in mileages:
            f = np.array([at(rows, k, key) for rows in loops])
            rich = 2 * f[1:] - f[:-1]
            diffs = np.diff(f)
            ratio = diffs[1:] / diffs[:-1] if diffs.size > 1 else np.array([])
            print(
                f"{k:.0f} km | "
                + " | ".join(f"{v:.3f}" for v in f)
                + " | "
                + ", ".join(f"{v:.3f}" for v in rich)
                + " | "
                + (", ".join(f"{v:.2f}" for v in ratio) or "-")
            )
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="+", type=Path)
    ap.add_argument("--at", nargs="+", type=float, default=[10000.0, 50000.0, 100000.0, 150000.0])
    ap.add_argument("--richardson", action="store_true", help="the loops are successive halvings of the bound")
    args = ap.parse_args(argv)
    if args.richardson:
        return richardson(args.dirs, args.at)
    print("loop | " + " | ".join(f"{k:.0f} km: depth mm / area mm² (states + rejected; runs)" for k in args.at))
    for d in args.dirs:
        rows = rows_of(d)
        cells = []
        for k in args.at:
            upto = [r for r in rows if r["km"] <= k + 1e-6]
            rej = int(np.nansum([r.get("step_rejected", 0) or 0 for r in upto]))  # NaN: a state without a step
            depth, area = at(rows, k, "max_depth_mm"), at(rows, k, "worn_area_mm2")
            cells.append("-" if np.isnan(depth) else f"{depth:.3f} / {area:.1f} ({len(upto)} + {rej}; {runs(upto)})")
        print(f"{d.name} | " + " | ".join(cells) + f" | reached {rows[-1]['km']:.0f} km")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
