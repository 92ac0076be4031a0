"""Module IV on an objective table: weighted objective → RBF surrogate → PSO/grid → recommended (α1, α2),
with the predicted value of every objective at each recommendation (from one surrogate per objective)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from wpfts.errors import InputError
from wpfts.optimise.pso import recommend
from wpfts.optimise.rbf import MIN_SAMPLES, fit_rbf
from wpfts.optimise.weights import OBJECTIVES, objective_columns, weighted_objective


def usable_samples(table: pd.DataFrame) -> pd.DataFrame:
    """Samples (sid >= 0) with design variables and status 'ok' (when the table has these columns)."""
    for c in ("alpha1", "alpha2"):
        if c not in table.columns:
            raise InputError(f"objective table: missing column '{c}'")
    t = table if "status" not in table.columns else table[table["status"] == "ok"]
    if "sid" in t.columns:
        t = t[t["sid"] >= 0]  # the baseline (sid -1) is not a sample of the design
    if len(t) < MIN_SAMPLES:
        raise InputError(f"objective table: {len(t)} usable samples; the surrogate needs at least {MIN_SAMPLES}")
    return t.reset_index(drop=True)


def recommend_profiles(table: pd.DataFrame, case: dict, bounds: dict, seed: int) -> dict:
    """Recommendations for one weight case: surrogate LOO error, adaptive weights, (α1, α2) and predictions."""
    t = usable_samples(table)
    o, det = weighted_objective(t, case)
    A = t[["alpha1", "alpha2"]].to_numpy(float)
    net = fit_rbf(A, o, bounds)
    lower = [bounds["alpha1"][0], bounds["alpha2"][0]]
    upper = [bounds["alpha1"][1], bounds["alpha2"][1]]
    recs = recommend(net, lower, upper, seed)
    present = [c for c in OBJECTIVES if c in t.columns]
    per_obj = {c: fit_rbf(A, t[c].to_numpy(float), bounds) for c in present}
    out = []
    for r in recs:
        pt = np.array([[r.alpha1, r.alpha2]])
        out.append({"alpha1": r.alpha1, "alpha2": r.alpha2, "predicted_o": r.predicted, "region": r.region,
                    "predicted": {c: float(net_c(pt)[0]) for c, net_c in per_obj.items()}})
    return {"objectives": list(objective_columns(case)), "w_adaptive": det["w_adaptive"],
            "w_manual": det["w_manual"], "loo_rmse": net.loo_rmse, "samples": len(t),
            "loo_rmse_per_objective": {c: n.loo_rmse for c, n in per_obj.items()}, "recommendations": out}
