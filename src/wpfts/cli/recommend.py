"""``wpfts recommend``: weights, surrogate and PSO on a user's objective table."""

from __future__ import annotations

import json

from wpfts.config import load as load_config
from wpfts.errors import InputError


def cmd_recommend(args) -> int:
    from pathlib import Path

    import pandas as pd

    from wpfts.optimise.recommend import exact_dimensions, recommend_profiles
    from wpfts.optimise.weights import parse_weight_list
    from wpfts.profiles import wheel_profile
    from wpfts.scenarios import objective_kwargs, scenarios_of

    path = Path(args.table)
    if not path.is_file():
        raise InputError(f"--table '{path}': no such file")
    table = pd.read_parquet(path) if path.suffix == ".parquet" else pd.read_csv(path, comment="#")
    if args.weights:
        case, label = parse_weight_list(args.weights), args.weights
    else:
        cases = load_config(args.config)["weights"]["cases"]
        if args.case not in cases:
            raise InputError(
                f"--case '{args.case}': not in {args.config or 'the default configuration'} "
                f"(cases: {', '.join(cases) or 'none'})"
            )
        case, label = cases[args.case], args.case
    b = [float(v) for v in args.bounds.split(",")]
    if len(b) != 4:
        raise InputError(f"--bounds '{args.bounds}': four numbers a1_lo,a1_hi,a2_lo,a2_hi")
    if not (b[0] < b[1] and b[2] < b[3]):
        raise InputError(
            f"--bounds '{args.bounds}': each lower bound must be below its upper bound (a1_lo < a1_hi, a2_lo < a2_hi)"
        )
    cfg = load_config(args.config)
    limits = cfg["profiles"]["en15313_limits"]  # they bound the recommendations
    dims = None
    if args.wheel:  # the samples' baseline: each recommended profile's own EN 15313 dimensions meet the limits
        step = cfg["baseline"]["step_mm"] * 1e-3
        dims = exact_dimensions(wheel_profile(args.wheel, step), step)
    # a scenario run's table with the config's scenarios: the method's objective in each, aggregated
    robust = objective_kwargs(scenarios_of(cfg), cfg["weights"]) if any("@" in c for c in table.columns) else {}
    res = recommend_profiles(
        table, case, {"alpha1": b[:2], "alpha2": b[2:]}, args.seed, limits, dimensions=dims, **robust
    )
    if args.json:
        print(json.dumps({"case": label, **{k: v for k, v in res.items() if not k.startswith("_")}}))
        return 0
    print(
        f"weight case {label}: {res['samples']} samples, surrogate LOO RMSE {res['loo_rmse']:.4g}; constraints: "
        f"{'; '.join(res['constraints']) or 'none'}"
    )
    if not res["recommendations"]:
        print("  no recommendation: no point of the design space is predicted feasible")
    for r in res["recommendations"]:
        pred = ", ".join(f"{k}={v:.4g}" for k, v in r["predicted"].items())
        own = ", ".join(f"{k}={v:.4f}" for k, v in r.get("dimensions", {}).items())
        print(
            f"  region {r['region']}: alpha1 = {r['alpha1']:.5f}, alpha2 = {r['alpha2']:.5f}, "
            f"o = {r['predicted_o']:.4g}; predicted {pred}" + (f"; the profile's own {own}" if own else "")
        )
    return 0
