"""Whether a shorter track gives the full track's wear rate (issue 47, a cheaper state): every curve of the
paper's track kept with its transitions, its circular part and the tangents shortened to a share f of their
length and each of their samples weighed 1/f, against the full track; beside it, the full track with another
irregularity seed (how far the rate moves with the track's random part alone).

    .venv/bin/python bench/study_wear_sections.py PROFILE [PROFILE ...] [--share 0.333 0.5] [--seed 2]

PROFILE: a wheel name (S1002) or a profile file (a `wpfts wear` output's worn_50000km.csv). Prints one Markdown row
per profile and track: the largest smoothed rate (mm per 10 000 km), the worn area rate (mm² per 10 000 km), the L1
distance of the smoothed rate across the profile from the full track's (relative to its L1 norm), the run's wall time.
"""

import argparse
import time
import types

import numpy as np

import wpfts.assess.wear as assess_wear
from wpfts.cli import configured_inputs
from wpfts.profiles import read_profile, wheel_profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.run import prepare_track_run
from wpfts.wear.archard import run_wear
from wpfts.wear.evolution import WearSettings, smoothed_rate
from wpfts.wear.run import loop_vehicle


def shortened(track: dict, share: float) -> dict:
    """The track with every curve's circular part and the straight at ``share`` of their length."""
    curves = [{**c, "circular_m": c["circular_m"] * share} for c in track["curves"]]
    return {**track, "curves": curves, "straight_m": track["straight_m"] * share}


def sample_weights(track: dict, share: float):
    """The weight of a sample at distance s (m) on the shortened track: 1/share on tangents and circular parts."""
    layout = design_layout(track["curves"], track["straight_m"], track["transitions"], track["directions"])
    ends = np.array([g.start + g.length for g in layout.segments])
    w = np.array([1.0 if g.kind == "transition" else 1.0 / share for g in layout.segments])
    return lambda s: w[np.minimum(np.searchsorted(ends, s), w.size - 1)]


def rate_of(profile, cfg, track, irr, vehicle, settings, weight=None):
    """The loop's smoothed wear rate (m/km) of one run of ``profile`` on ``track``, its samples weighed by
    ``weight(s)`` (the distance each stands for times it), and the run's wall time."""
    t = time.perf_counter()
    res = prepare_track_run(profile, cfg["track_params"], track, irr, cfg["contact"], vehicle, cfg["geometry"]).run()
    wall = time.perf_counter() - t
    run = res.stored()
    every = max(1, int(round(float(res.fs) / settings.sample_hz)))
    plain = assess_wear.interval_weights
    if weight is not None:
        assess_wear.interval_weights = lambda s: plain(s) * weight(np.asarray(s, float))
    try:
        rw = run_wear(run, profile, settings.law, cfg["contact"]["mu"], cfg["wheelset"]["r0_mm"] * 1e-3, every=every)
    finally:
        assess_wear.interval_weights = plain
    if weight is not None:  # the distance the weighed samples stand for
        s = np.asarray(run["time/s"][::every], float)
        rw.distance = float(np.sum(plain(s) * weight(s)))
    return smoothed_rate(rw, settings)[0], wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("profiles", nargs="+")
    ap.add_argument("--share", nargs="+", type=float, default=[1 / 3, 0.5])
    ap.add_argument("--seed", type=int, default=2, help="the other irregularity seed of the full track")
    ap.add_argument("--config", default=None)
    a = ap.parse_args()
    cfg, _, _, vehicle = configured_inputs(types.SimpleNamespace(config=a.config, wheel="S1002", rail="60E2"))
    settings = WearSettings.from_config(cfg["wear"], cfg["contact"])
    veh = loop_vehicle(vehicle, cfg["wear"])
    tc, seed = cfg["track"], cfg["seeds"]["irregularities"]

    def irregularities(track, seed):
        layout = design_layout(track["curves"], track["straight_m"], track["transitions"], track["directions"])
        return configured_irregularities(track["irregularities"], layout.length, seed)[0]

    print("| profile | track | max rate mm/10⁴ km | area rate mm²/10⁴ km | L1 from the full track | run s |")
    print("|---|---|---|---|---|---|")
    for name in a.profiles:
        p = read_profile(name) if name.endswith((".csv", ".prw", ".whl")) else wheel_profile(name, 1e-4)
        full, wall = rate_of(p, cfg, tc, irregularities(tc, seed), veh, settings)
        cases = [(f"seed {a.seed}", tc, irregularities(tc, a.seed), None)]
        for f in a.share:
            t = shortened(tc, f)
            cases.append((f"share {f:.3g}", t, irregularities(t, seed), sample_weights(t, f)))
        dsig = 1e-4 * 1e10  # m² per 10 000 km of a rate in m/km on the 0.1 mm grid

        def row(label, r, w):
            n = min(r.size, full.size)
            l1 = np.abs(r[:n] - full[:n]).sum() / np.abs(full).sum()
            print(
                f"| {p.name} | {label} | {r.max() * 1e7:.3f} | {r.sum() * dsig:.2f} | {l1:.3f} | {w:.1f} |", flush=True
            )

        row("full", full, wall)
        for label, track, irr, weight in cases:
            r, w = rate_of(p, cfg, track, irr, veh, settings, weight)
            row(label, r, w)


if __name__ == "__main__":
    main()
