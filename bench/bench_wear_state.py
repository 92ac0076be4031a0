"""What one state of the wear loop costs (issue 47 item 3): S1002 on the paper's track, the loop's own runs (1 ms,
100 Hz), ``N`` states of 250 km each from new (the run, its wear, the smoothing, the update, the measures), on
the whole track and on shortened ones (``wear.track_share``), each state's step worn in sub-steps of ``--substep``
km if given (``wear.substep_km``: the run replayed on the profile as it wears). Prints the median, min and max of
the states' wall times (the first state, which compiles, left out) per share, and the run steps the states took.
``--wheel`` another profile (a catalogue name or a file: a flange-wearing recommendation's states need finer steps).

    .venv/bin/python bench/bench_wear_state.py [--states 6] [--share 1 0.3333333333] [--substep 62.5] [--wheel W]
"""

import argparse
import statistics
import tempfile
import types
from pathlib import Path

from wpfts.cli import configured_inputs
from wpfts.wear.run import wear_of_config


def state_walls(share: float, states: int, substep: float | None = None, wheel: str = "S1002"):
    """The states' wall times (s, the first left out), their runs' steps (ms) and the mileage reached (km)."""
    cfg, wheel, irr, vehicle = configured_inputs(types.SimpleNamespace(config=None, wheel=wheel, rail="60E2"))
    km = 250.0 * states  # a flange-wearing profile's steps are shorter: it stops at ``states`` states instead
    wear = {**cfg["wear"], "track_share": share, "max_step_km": 250.0, "total_km": km, "save_km": [km]}
    wear["max_steps"] = states
    wear["substep_km"] = substep
    with tempfile.TemporaryDirectory() as tmp:
        summary = wear_of_config(
            wheel, Path(tmp), cfg, irregularities=irr, vehicle=vehicle, wear=wear, log=lambda m: None
        )
        import pandas as pd

        rows = pd.read_parquet(Path(tmp) / "evolution.parquet")
    assert summary["status"] in ("ok", "max_steps"), summary["status"]
    walls = [float(w) for w in rows["wall_time_s"].dropna()][1:]
    return walls, sorted(set(rows["run_dt_s"].dropna() * 1e3)), float(rows["km"].iloc[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--states", type=int, default=6)
    ap.add_argument("--share", nargs="+", type=float, default=[1.0, 0.3333333333])
    ap.add_argument("--substep", type=float, default=None, help="wear.substep_km (default: none)")
    ap.add_argument("--wheel", default="S1002", help="the profile: a catalogue name or a file (default S1002)")
    a = ap.parse_args()
    for share in a.share:
        w, dt, km = state_walls(share, a.states, a.substep, a.wheel)
        print(
            f"{a.wheel}, track_share {share:.3g}, substep_km {a.substep}: a state {statistics.median(w):.2f} s "
            f"median (min {min(w):.2f}, max {max(w):.2f}; {len(w)} states to {km:.0f} km; run steps {dt} ms)",
            flush=True,
        )


if __name__ == "__main__":
    main()
