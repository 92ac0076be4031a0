"""``wpfts wear``: the profile worn over the mileage on the configured track, resumable from its checkpoint."""

from __future__ import annotations

import sys

from wpfts.cli._common import Progress, configured_inputs
from wpfts.errors import InputError


def cmd_wear(args) -> int:
    """Long-term wear of one profile over the configured track: summary.json, worn.csv and the evolution."""
    from pathlib import Path

    from wpfts.stopping import StopRequested
    from wpfts.wear.evolution import unfinished

    for name, v in (("--km", args.km), ("--threshold", args.threshold)):
        if v is not None and not v > 0:
            raise InputError(f"{name} {v}: must be > 0")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out '{out}': exists and is not a directory")
    cfg, wheel, irr, vehicle = configured_inputs(args)
    wear = dict(cfg["wear"])
    if args.km is not None:
        wear["total_km"] = args.km
        wear["save_km"] = [k for k in (wear["save_km"] or []) if k <= args.km] or [args.km]
    if args.threshold is not None:
        wear["threshold_mm"] = args.threshold
    try:
        summary = _wear_loop(args, out, cfg, wheel, irr, vehicle, wear)
    except StopRequested as e:
        print(f"wpfts wear: {e}", file=sys.stderr)
        return e.exit_code
    rk, why = summary["reprofiling_km"], summary["reprofiling_reason"]
    when = f"at {rk:.0f} km ({why})" if rk is not None else why
    state = unfinished(summary)
    print(
        f"{wheel.name} on {args.rail}: {summary['status']}; {summary['km'][-1]:.0f} km in {summary['steps']} steps, "
        f"max depth {summary['max_depth_mm'][-1]:.3f} mm; reprofiling {when}; "
        f"{summary['wall_time_s']:.0f} s; files in {out}"
        + (f"; NOT the configured mileage: {state}" if state and summary["status"] != "reprofiled" else "")
    )
    return 0 if summary["status"] in ("ok", "reprofiled") else 1


def _wear_loop(args, out, cfg, wheel, irr, vehicle, wear) -> dict:
    from wpfts.wear.run import wear_of_config

    # a line per step at once, also when stderr goes to a file (hours of work)
    return wear_of_config(
        wheel, out, cfg, irregularities=irr, vehicle=vehicle, wear=wear, log=Progress(), fresh=args.fresh
    )
