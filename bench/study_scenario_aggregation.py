"""How the aggregation over scenarios shapes the surrogate (issue 46; README "Operating scenarios"): on a finished
scenario run's objective table, each weight case's leave-one-out error (absolute, and relative to the range of
o over the samples, which differs between the variants) and recommendations: the method's objective o in each
scenario, then its weighted mean (``weights.scenario_objective: per_scenario``); o of each objective's
weighted mean (``of_aggregates``, the default); o of every scenario's objective min–max normalised before the
weighted mean; and ``of_aggregates`` on the samples feasible in every scenario only. Nothing is
simulated; the recommendations of the variants are not the workflow's (evaluate them with `wpfts profile` and
`wpfts evaluate --config config/robust.yaml`).

    .venv/bin/python bench/study_scenario_aggregation.py results/S1002_60E2_robust --config config/robust.yaml \\
        --cases total_wear shape_stability
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from wpfts.config import load
from wpfts.objectives import names
from wpfts.optimise.recommend import recommend_profiles
from wpfts.scenarios import objective_kwargs, scenarios_of


def normalised_per_scenario(t: pd.DataFrame, scenarios, objectives) -> pd.DataFrame:
    """Each objective's column the weighted mean of its per-scenario values, each min–max normalised over the
    samples first (the baseline, sid −1, takes the samples' range)."""
    out = t.copy()
    samples = t.sid >= 0
    total = sum(s.weight for s in scenarios)
    for c in objectives:
        acc = 0.0
        for s in scenarios:
            v = t[f"{c}@{s.name}"]
            lo, hi = v[samples].min(), v[samples].max()
            acc = acc + s.weight * ((v - lo) / (hi - lo) if hi > lo else 0.0 * v)
        out[c] = acc / total
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", type=Path)
    ap.add_argument("--config", required=True, help="the run's config (its scenarios and weight cases)")
    ap.add_argument("--cases", nargs="+", required=True)
    a = ap.parse_args()
    cfg = load(a.config)
    scenarios = scenarios_of(cfg)
    t = pd.read_parquet(a.results / "objectives" / "table.parquet")
    objectives = [c for c in names() if c in t.columns]
    robust = objective_kwargs(scenarios, {**cfg["weights"], "scenario_objective": "per_scenario"})
    variants = {
        "o per scenario, mean": (t, robust),
        "o of the means": (t, {}),
        "normalised, then mean": (normalised_per_scenario(t, scenarios, objectives), {}),
        "o of the means, feasible": (t[(t.sid < 0) | t.feasible], {}),
    }
    for case in a.cases:
        for name, (table, kwargs) in variants.items():
            r = recommend_profiles(
                table,
                cfg["weights"]["cases"][case],
                cfg["design"]["bounds"],
                cfg["seeds"]["pso"],
                cfg["profiles"]["en15313_limits"],
                **kwargs,
            )
            span = max(r["o_samples"]) - min(r["o_samples"])
            recs = ", ".join(f"({x['alpha1']:.4f}, {x['alpha2']:.4f})" for x in r["recommendations"]) or "none"
            print(
                f"{case:18s} {name:25s} LOO RMSE {r['loo_rmse']:8.3f} ({100 * r['loo_rmse'] / span:5.1f} % of range)"
                f"   recommendations {recs}"
            )


if __name__ == "__main__":
    main()
