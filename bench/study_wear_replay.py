"""Whether a run replayed on a worn profile gives the wear rate of a new run on it (``wear.substep_km``,
:mod:`wpfts.vehicle.replay`; issue 47): from a profile state, the step of each mileage at the state's own smoothed
rate is worn in, and on the worn profile the rate of (a) the state's rate kept (no sub-step), (b) the state's run
replayed, (c) a new run is taken, each against (c). The paper's track shortened to a third, as the loop runs it.

    .venv/bin/python bench/study_wear_replay.py PROFILE [PROFILE ...] --km 62.5 250 1000

PROFILE: a wheel name (S1002) or a profile file (a `wpfts wear` output's worn_<km>km.csv). Prints one Markdown row
per profile and step: the step's largest depth, the largest smoothed rate and the worn-area rate of (a), (b) and
(c) (mm per 10 000 km, mm² per 10 000 km), the L1 distance of (a) and (b) from (c) across the profile, the
replay's wall time (the worn profile's contact table and simulation set-up included) and the new run's.
"""

import argparse
import time
import types

import numpy as np

from wpfts.cli import configured_inputs
from wpfts.profiles import read_profile, wheel_profile
from wpfts.vehicle.replay import replay_run
from wpfts.vehicle.run import prepare_track_run
from wpfts.wear.archard import run_wear
from wpfts.wear.evolution import WearSettings, _worn, smoothed_rate
from wpfts.wear.run import loop_vehicle
from wpfts.wear.sections import short_track


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("profiles", nargs="+")
    ap.add_argument("--km", type=float, nargs="+", default=[62.5, 250.0, 1000.0])
    ap.add_argument("--share", type=float, default=0.3333333333)
    args = ap.parse_args()
    cfg, _, irr, vehicle = configured_inputs(types.SimpleNamespace(config=None, wheel=None, rail=None))
    wear = {**cfg["wear"], "track_share": args.share}
    short = short_track(cfg["track"], args.share)
    veh = loop_vehicle(vehicle, wear)
    s = WearSettings.from_config(wear, cfg["contact"])
    mu, r0 = cfg["contact"]["mu"], cfg["track_params"]["r0_mm"] * 1e-3

    def prepare(p):
        return prepare_track_run(p, cfg["track_params"], short.track, irr, cfg["contact"], veh, cfg["geometry"])

    def rate(res, p):
        rw = run_wear(res.stored(), p, s.law, mu, r0, every=1, weight=short.weight)
        return rw, smoothed_rate(rw, s)[0] * 1e7  # mm per 10 000 km

    print(
        "| profile | step km | depth mm | largest rate kept / replayed / run | area rate kept / replayed / run "
        "| L1 kept, replayed | replay s | run s |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name in args.profiles:
        p0 = wheel_profile(name, 1e-4) if "." not in name else read_profile(name)
        res = prepare(p0).run()
        rw0, kept = rate(res, p0)
        dsig = float(rw0.sigma[1] - rw0.sigma[0]) * 1e3
        for km in args.km:
            worn, inc = _worn(p0, rw0.sigma, kept * 1e-7, km, p0, 0.0)
            t = time.perf_counter()
            _, replayed = rate(replay_run(res, prepare(worn)), worn)
            t_replay = time.perf_counter() - t
            t = time.perf_counter()
            _, run = rate(prepare(worn).run(), worn)
            t_run = time.perf_counter() - t
            n = min(kept.size, replayed.size, run.size)
            a, b, c = kept[:n], replayed[:n], run[:n]
            l1 = [np.abs(x - c).sum() / np.abs(c).sum() for x in (a, b)]
            print(
                f"| {p0.name} | {km:g} | {inc.max() * 1e3:.4f} | {a.max():.3f} / {b.max():.3f} / {c.max():.3f} "
                f"| {a.sum() * dsig:.2f} / {b.sum() * dsig:.2f} / {c.sum() * dsig:.2f} | {l1[0]:.3f}, {l1[1]:.3f} "
                f"| {t_replay:.2f} | {t_run:.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
