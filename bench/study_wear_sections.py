"""Whether a shortened track gives the whole track's wear rate (``wear.track_share``, :mod:`wpfts.wear.sections`;
issue 47, a cheaper state): one run of each profile on the whole paper's track and on the track shortened to each
share as the wear loop runs it (the whole track's irregularities, the samples weighed back), and beside them the
whole track with another irregularity seed (how far the rate moves with the track's random part alone).

    .venv/bin/python bench/study_wear_sections.py PROFILE [PROFILE ...] [--share 0.3333333333 0.5] [--seed 2]

PROFILE: a wheel name (S1002) or a profile file (a `wpfts wear` output's worn_<km>km.csv). Prints one Markdown row
per profile and track: the largest smoothed rate, the worn area rate and the L1 distance of the rate across the
profile, each against the whole track's, and the run's wall time.
"""

import argparse
import time
import types

import numpy as np

from wpfts.cli import configured_inputs
from wpfts.profiles import read_profile, wheel_profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.run import prepare_track_run
from wpfts.wear.archard import run_wear
from wpfts.wear.evolution import WearSettings, smoothed_rate
from wpfts.wear.run import loop_vehicle
from wpfts.wear.sections import short_track


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("profiles", nargs="+")
    ap.add_argument("--share", nargs="+", type=float, default=[0.3333333333, 0.5])
    ap.add_argument("--seed", type=int, default=2, help="the other irregularity seed of the whole track")
    ap.add_argument("--config", default=None)
    a = ap.parse_args()
    cfg, _, irr, vehicle = configured_inputs(types.SimpleNamespace(config=a.config, wheel="S1002", rail="60E2"))
    settings = WearSettings.from_config(cfg["wear"], cfg["contact"])
    veh = loop_vehicle(vehicle, cfg["wear"])
    tc = cfg["track"]
    length = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"]).length
    other, _ = configured_irregularities(tc["irregularities"], length, a.seed)
    mu, r0 = cfg["contact"]["mu"], cfg["wheelset"]["r0_mm"] * 1e-3

    def rate(profile, track, irregularities, weight):
        """The loop's smoothed wear rate (m/km) of one run of ``profile``, and the run's wall time."""
        t = time.perf_counter()
        res = prepare_track_run(
            profile, cfg["track_params"], track, irregularities, cfg["contact"], veh, cfg["geometry"]
        )
        res = res.run()
        wall = time.perf_counter() - t
        every = max(1, int(round(float(res.fs) / settings.sample_hz)))
        rw = run_wear(res.stored(), profile, settings.law, mu, r0, every=every, weight=weight)
        return smoothed_rate(rw, settings)[0], wall

    print("| profile | track | largest rate | worn area rate | L1 across the profile | run s |")
    print("|---|---|---|---|---|---|")
    for name in a.profiles:
        p = read_profile(name) if name.endswith((".csv", ".prw", ".whl")) else wheel_profile(name, 1e-4)
        whole, wall = rate(p, tc, irr, None)
        print(f"| {p.name} | whole | {whole.max() * 1e7:.3f} mm/10⁴ km | – | – | {wall:.1f} |", flush=True)
        cases = [(f"whole, seed {a.seed}", tc, other, None)]
        cases += [(f"a share of {f:.3g}", (st := short_track(tc, f)).track, irr, st.weight) for f in a.share]
        for label, track, irregularities, weight in cases:
            r, wall = rate(p, track, irregularities, weight)
            n = min(r.size, whole.size)
            l1 = 100 * np.abs(r[:n] - whole[:n]).sum() / whole.sum()
            print(
                f"| {p.name} | {label} | {100 * (r.max() / whole.max() - 1):+.1f} % | "
                f"{100 * (r.sum() / whole.sum() - 1):+.1f} % | {l1:.1f} % | {wall:.1f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
