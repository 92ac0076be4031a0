"""What a worn profile does on the paper's track: its hollow depth, the Δr function near the centre, and of
one track run on it the EN 14363 running instability (worst wheelset's ΣY RMS, its f0), the leading
wheelset's lateral RMS, how often a leading wheel has two contact patches, and the worst wheelset's ΣY RMS
in three frequency bands (docs/model.md §18, the deep-hollow states of Case I).

    .venv/bin/python bench/study_worn_states.py PROFILE [PROFILE ...] [--config F]

PROFILE: a wheel name (S1002) or a profile file (a `wpfts wear` output's worn.csv, worn_50000km.csv). One
track run per profile on the default config (about 10-30 s each). Prints a Markdown table.
"""

import argparse
import types

import numpy as np
from scipy.signal import welch

from wpfts.assess.safety import instability_limit
from wpfts.assess.track_run import run_instability
from wpfts.cli import configured_inputs
from wpfts.geometry.contact import lateral_grid
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import read_profile, wheel_profile
from wpfts.profiles.dimensions import hollow_depth
from wpfts.vehicle.parameters import static_wheel_load
from wpfts.vehicle.run import prepare_track_run

AT_MM = (1.0, 2.0, 4.0)
#: ΣY RMS bands of the table (Welch spectrum of each wheelset's ΣY over the whole run), Hz
BANDS_HZ = ((2.0, 30.0), (30.0, 60.0), (60.0, 250.0))


def state(profile, cfg, irr, vehicle, q0) -> dict:
    g = cfg["geometry"]
    tab = track_geometry(profile, **cfg["track_params"]).table(y=lateral_grid(g["range_mm"], g["step_mm"]), roll=True)
    out = {"hollow_mm": hollow_depth(profile)[0] * 1e3}
    out.update({f"dr_{a:g}mm": float(np.interp(a * 1e-3, tab.y, tab["dr"]) * 1e3) for a in AT_MM})
    res = prepare_track_run(profile, cfg["track_params"], cfg["track"], irr, cfg["contact"], vehicle, g).run()
    if res.status != "ok":
        return {"status": res.status, **out}
    run = res.stored()
    n = np.asarray(run["contact/N"])[:, 0]
    sum_y = np.asarray(run["contact/Y"], float).sum(axis=(2, 3))  # (n, wheelset)
    fr, psd = welch(sum_y - sum_y.mean(axis=0), fs=res.fs, nperseg=4096, axis=0)
    bands = {}
    for lo, hi in BANDS_HZ:  # ΣY RMS per band, the worst wheelset's
        m = (fr >= lo) & (fr < hi)
        rms = np.sqrt(np.trapezoid(psd[m], fr[m], axis=0)) * 1e-3
        bands[f"sumY_{lo:g}_{hi:g}Hz_kN"] = float(rms.max())
    return {
        "status": "ok",
        **out,
        **run_instability(run, q0),
        "y1_rms_mm": float(np.std(np.asarray(run["wheelsets/y_rel"])[:, 0]) * 1e3),
        "two_patch_share": float(((n[..., 0] > 0) & (n[..., 1] > 0)).mean()),
        **bands,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("profiles", nargs="+")
    ap.add_argument("--config", default=None)
    a = ap.parse_args()
    cfg, _, irr, vehicle = configured_inputs(types.SimpleNamespace(config=a.config, wheel="S1002", rail="60E2"))
    q0 = static_wheel_load(vehicle.get("parameters"))
    cols = ["hollow_mm", *(f"dr_{x:g}mm" for x in AT_MM), "sumY_rms_kN", "sumY_f0_Hz", "sumY_wheelset"]
    cols += ["y1_rms_mm", "two_patch_share", *(f"sumY_{lo:g}_{hi:g}Hz_kN" for lo, hi in BANDS_HZ)]
    print("| profile | status | " + " | ".join(cols) + " |")
    print("|---" * (len(cols) + 2) + "|")
    for spec in a.profiles:
        p = wheel_profile(spec) if "." not in spec else read_profile(spec)
        r = state(p, cfg, irr, vehicle, q0)
        vals = " | ".join(f"{r[c]:.3g}" if c in r else "" for c in cols)
        print(f"| {spec} | {r['status']} | {vals} |", flush=True)
    print(f"EN 14363 limit of the ΣY RMS: {instability_limit(q0) * 1e-3:.1f} kN")


if __name__ == "__main__":
    main()
