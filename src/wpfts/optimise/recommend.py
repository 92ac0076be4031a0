"""Module IV on an objective table: weighted objective → RBF surrogate → PSO/grid → recommended (α1, α2),
with the predicted value of every objective at each recommendation (from one surrogate per objective)."""

from __future__ import annotations

import numpy as np
import pandas as pd

import wpfts.objectives as registry
from wpfts.errors import InputError
from wpfts.optimise.pso import recommend
from wpfts.optimise.rbf import MIN_SAMPLES, RBFNetwork, fit_rbf, fit_rbfs
from wpfts.optimise.weights import scenario_objective, weighted_objective
from wpfts.profiles import Profile, flange_dimensions, rsft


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


#: constrained quantities: objective-table column -> (limit column or config limits key, lower/upper)
EN15313 = ("Sh_mm", "Sd_mm", "qR_mm")
EN14363 = ("Q", "H", "fde", "eta")
#: the running-stability reserve v_cr − profiles.vcr_margin × speed, km/h (with scenarios the least over them;
#: :func:`wpfts.assess.table.with_stability_limit`), held at or above 0 where the table has it
STABILITY = "vcr_reserve"


def constrained_column(table: pd.DataFrame, c: str) -> str:
    """The column an EN 14363 quantity's limit is held against: with operating scenarios its worst case
    (``<c>_worst``, :func:`wpfts.scenarios.scenario_table`: the limit holds in every scenario), else ``c``."""
    return f"{c}_worst" if f"{c}_worst" in table.columns else c


def fit_surrogates(table: pd.DataFrame, bounds: dict) -> dict[str, RBFNetwork]:
    """One RBF network per objective and per constrained dimension the table has, on its usable samples:
    they do not depend on the weights, so every weight case and the Pareto front share them."""
    t = usable_samples(table)
    A = t[["alpha1", "alpha2"]].to_numpy(float)
    cols = [c for c in (*registry.names(paper=True), *EN15313) if c in t.columns]
    cols += [constrained_column(t, c) for c in EN14363 if c in t.columns and constrained_column(t, c) != c]
    cols += [STABILITY] if STABILITY in t.columns else []
    # the long-term wear objectives where every sample has them (wear_depth is NaN for a loop that ended at its
    # reprofiling, wear.stop_at_reprofiling: no weight case may name it then, inputs.check_weights)
    cols += [c for c in registry.names(paper=False) if c in t.columns and np.isfinite(t[c].to_numpy(float)).all()]
    return dict(zip(cols, fit_rbfs(A, t[cols].to_numpy(float), bounds)))


def _surrogate(t: pd.DataFrame, c: str, bounds: dict, surrogates: dict | None) -> RBFNetwork:
    """The network of column ``c`` from ``surrogates`` (checked to belong to these samples), else fitted."""
    A = t[["alpha1", "alpha2"]].to_numpy(float)
    if surrogates is None:
        return fit_rbf(A, t[c].to_numpy(float), bounds)
    if c not in surrogates:
        raise InputError(f"surrogates: no network for '{c}' (fitted on another objective table?)")
    net = surrogates[c]
    if net.centres.shape != A.shape or not np.allclose(net.scale(A), net.centres, rtol=0, atol=1e-12):
        raise InputError(f"surrogates: the network of '{c}' was fitted on other samples than this objective table's")
    return net


def _g(v) -> str:
    return "None" if v is None else f"{v:.8g}"


def feasibility(
    table: pd.DataFrame,
    bounds: dict,
    en15313_limits: dict | None,
    surrogates: dict | None = None,
    held: dict | None = None,
):
    """A predicate over design points: the RBF surrogates of the EN 15313 dimensions (within
    ``en15313_limits``, {name: [lo, hi]} with None for no limit) and of the EN 14363 quantities (below the
    limit columns ``Q_limit`` …) and, where the table has it, of the running-stability reserve (:data:`STABILITY`,
    at or above 0) all satisfied. Returns (predicate, description of the constraints used).
    ``surrogates``: networks of :func:`fit_surrogates` of the same table (else each is fitted here).
    ``held``: tighter limits that the surrogates of the dimensions are held to (:func:`recommend_profiles`)."""
    cons, text = [], []
    for c in EN15313:
        if en15313_limits and c in table.columns and c in en15313_limits:
            lo, hi = en15313_limits[c]
            hlo, hhi = (held or en15313_limits)[c]
            cons.append((_surrogate(table, c, bounds, surrogates), hlo, hhi))
            held_text = "" if [hlo, hhi] == [lo, hi] else f" (surrogate within [{_g(hlo)}, {_g(hhi)}])"
            text.append(f"{c} in [{lo}, {hi}]{held_text}")
    for c in EN14363:
        lim = f"{c}_limit"
        if c in table.columns and lim in table.columns:
            hi = float(table[lim].iloc[0])
            col = constrained_column(table, c)
            cons.append((_surrogate(table, col, bounds, surrogates), None, hi))
            text.append(f"{c} < {hi:.6g}" + (" in every scenario" if col != c else ""))
    if STABILITY in table.columns:
        cons.append((_surrogate(table, STABILITY, bounds, surrogates), 0.0, None))
        if any(c.startswith(f"{STABILITY}@") for c in table.columns):
            text.append("vcr >= profiles.vcr_margin x speed in every scenario")
        else:
            text.append(f"vcr >= {float(table['vcr_limit'].iloc[0]):.6g}")

    def ok(P):
        good = np.ones(np.atleast_2d(P).shape[0], bool)
        for net, lo, hi in cons:
            v = net(P)
            if lo is not None:
                good &= v >= lo
            if hi is not None:
                good &= v <= hi
        return good

    return ok, text


def exact_dimensions(baseline: Profile, step_m: float):
    """The EN 15313 dimensions of the RSFT profiles of ``baseline`` as the workflow builds them (grid step
    ``step_m``), computed on each profile itself: a callable (n, 2) design points -> {column: (n,) mm}."""

    def dims(P):
        rows = [flange_dimensions(rsft(baseline, a1, a2, step=step_m)).as_mm() for a1, a2 in np.atleast_2d(P)]
        return {c: np.array([r[c] for r in rows]) for c in EN15313}

    return dims


#: how often the surrogate limits of the dimensions may be tightened before a recommendation is dropped
MAX_TIGHTENING = 8
#: the least tightening, mm: well above the rounding of α in the recommendations table
MIN_TIGHTENING_MM = 1e-6


def _tighten(held: dict, limits: dict, exact: dict) -> bool:
    """Move each held limit that a recommended profile's own dimension crosses inwards by the excess and a
    tenth (the surrogate's error varies little over the few µm of α that this moves); True if any moved."""
    moved = False
    for c, (lo, hi) in limits.items():
        if c not in exact:
            continue
        hlo, hhi = held[c]
        if hi is not None and exact[c].max() > hi:
            hhi -= 1.1 * (exact[c].max() - hi) + MIN_TIGHTENING_MM
            moved = True
        if lo is not None and exact[c].min() < lo:
            hlo += 1.1 * (lo - exact[c].min()) + MIN_TIGHTENING_MM
            moved = True
        held[c] = [hlo, hhi]
    return moved


def _within(limits: dict, exact: dict, k: int) -> bool:
    """Recommendation k's own dimensions within the limits."""
    return all(
        (lo is None or exact[c][k] >= lo) and (hi is None or exact[c][k] <= hi)
        for c, (lo, hi) in limits.items()
        if c in exact
    )


def _box(bounds: dict) -> tuple[list, list]:
    """The (lower, upper) corners of the design box ``bounds`` ({alpha1: [lo, hi], alpha2: [lo, hi]})."""
    return [bounds["alpha1"][0], bounds["alpha2"][0]], [bounds["alpha1"][1], bounds["alpha2"][1]]


def _feasible_recommendations(net, t, bounds, seed, limits, surrogates, dimensions):
    """PSO inside the surrogates' feasible region. With ``dimensions`` (:func:`exact_dimensions`) each
    recommended profile's own EN 15313 dimensions are checked: where one crosses its limit (the optimum on a
    limit, where the surrogate errs by its small interpolation error), the surrogate's limit is tightened and
    the search repeated. Returns (recommendations, exact dimensions or None, predicate, constraint text)."""
    lower, upper = _box(bounds)
    limits = {c: list(v) for c, v in (limits or {}).items() if c in EN15313 and c in t.columns}
    held = {c: list(v) for c, v in limits.items()}
    for _ in range(MAX_TIGHTENING + 1):
        ok, text = feasibility(t, bounds, limits, surrogates, held=held)
        recs = recommend(net, lower, upper, seed, feasible=ok)
        if dimensions is None or not recs:
            return recs, None, ok, text
        exact = dimensions(np.array([[r.alpha1, r.alpha2] for r in recs]))
        if not _tighten(held, limits, exact):
            return recs, exact, ok, text
    keep = [k for k in range(len(recs)) if _within(limits, exact, k)]  # still outside: dropped, and said
    text.append(f"{len(recs) - len(keep)} recommendation(s) dropped: their profiles cross an EN 15313 limit")
    return [recs[k] for k in keep], {c: v[keep] for c, v in exact.items()}, ok, text


def recommend_profiles(
    table: pd.DataFrame,
    case: dict,
    bounds: dict,
    seed: int,
    en15313_limits: dict | None = None,
    feasible_only: bool = True,
    surrogates: dict | None = None,
    dimensions=None,
    scenarios=None,
    blend: float = 0.0,
) -> dict:
    """Recommendations for one weight case: surrogate LOO error, adaptive weights, (α1, α2) and predictions.
    With ``feasible_only`` the recommendations come from the region where the surrogates of the EN 15313
    dimensions and EN 14363 quantities meet their limits (those the table has). ``surrogates``: the
    per-objective networks of :func:`fit_surrogates` of this table (else they are fitted here, once).
    ``dimensions`` (:func:`exact_dimensions` of the samples' baseline): every recommended profile meets the
    EN 15313 limits with its own dimensions, not only with their surrogates', and reports them.
    ``scenarios`` ((name, weight) pairs, the table's ``<objective>@<name>`` columns): o is
    :func:`~wpfts.optimise.weights.scenario_objective` with the worst-case share ``blend``, else Eq. (18) on
    the table's objective columns."""
    t = usable_samples(table)
    if surrogates is None:  # one fit per column for the constraints and the predictions alike
        surrogates = fit_surrogates(t, bounds)
    o, det = weighted_objective(t, case) if not scenarios else scenario_objective(t, case, scenarios, blend)
    A = t[["alpha1", "alpha2"]].to_numpy(float)
    net = fit_rbf(A, o, bounds)
    if feasible_only:
        recs, exact, ok, constraints = _feasible_recommendations(
            net, t, bounds, seed, en15313_limits, surrogates, dimensions
        )
    else:
        recs, exact, ok, constraints = recommend(net, *_box(bounds), seed), None, None, []
    present = [c for c in registry.names() if c in t.columns]
    per_obj = {c: _surrogate(t, c, bounds, surrogates) for c in present}
    out = []
    for k, r in enumerate(recs):
        pt = np.array([[r.alpha1, r.alpha2]])
        out.append(
            {
                "alpha1": r.alpha1,
                "alpha2": r.alpha2,
                "predicted_o": r.predicted,
                "region": r.region,
                # every objective is >= 0 by definition: a surrogate that undershoots is clipped at 0
                "predicted": {c: max(0.0, float(net_c(pt)[0])) for c, net_c in per_obj.items()},
                **({} if exact is None else {"dimensions": {c: float(v[k]) for c, v in exact.items()}}),
            }
        )
    return {
        "objectives": list(det["objectives"]),
        "w_adaptive": det["w_adaptive"],
        "w_manual": det["w_manual"],
        **({"w_adaptive_per_scenario": det["w_adaptive_per_scenario"]} if scenarios else {}),
        "loo_rmse": net.loo_rmse,
        "samples": len(t),
        "o_samples": o.tolist(),
        "constraints": constraints,
        "loo_rmse_per_objective": {c: n.loo_rmse for c, n in per_obj.items()},
        "recommendations": out,
        "_surrogate": net,
        "_feasible": ok,
    }


def pareto_front(
    table: pd.DataFrame,
    pair: tuple[str, str],
    bounds: dict,
    en15313_limits: dict | None = None,
    grid: int = 201,
    surrogates: dict | None = None,
    dimensions=None,
):
    """The Pareto front of two objectives over the design space from their RBF surrogates (dense grid,
    predicted-feasible points only; ``vcr`` and ``reprofiling_km`` maximised, the others minimised).
    Returns a DataFrame of the non-dominated grid points (alpha1, alpha2 and the two predicted
    objectives), sorted along the front. With ``dimensions`` (:func:`exact_dimensions`) every point of the
    front also meets the EN 15313 limits with its own profile's dimensions (a point on a limit where the
    surrogate errs is dropped and the front taken again without it), and the front lists them."""
    t = usable_samples(table)
    a, b = pair
    for c in pair:
        if c not in t.columns:
            raise InputError(f"Pareto front: objective '{c}' is not in the objective table (not computed)")
    nets = [_surrogate(t, c, bounds, surrogates) for c in pair]
    G1, G2 = np.meshgrid(np.linspace(*bounds["alpha1"], grid), np.linspace(*bounds["alpha2"], grid), indexing="ij")
    P = np.column_stack([G1.ravel(), G2.ravel()])
    ok, _ = feasibility(t, bounds, en15313_limits, surrogates)
    P = P[ok(P)]
    V = np.column_stack([n(P) for n in nets]) if P.shape[0] else np.zeros((0, 2))
    S = V * np.array([-1.0 if c in registry.maximised() else 1.0 for c in pair])  # both to be minimised
    limits = {c: v for c, v in (en15313_limits or {}).items() if c in EN15313 and c in t.columns}
    keep = np.ones(P.shape[0], bool)
    while True:
        front = np.flatnonzero(keep)[_non_dominated(S[keep])]
        if dimensions is None or front.size == 0:
            break
        exact = dimensions(P[front])
        outside = [k for k in range(front.size) if not _within(limits, exact, k)]
        if not outside:
            break
        keep[front[outside]] = False
    out = pd.DataFrame({"alpha1": P[front, 0], "alpha2": P[front, 1], a: V[front, 0], b: V[front, 1]})
    if dimensions is not None and front.size:
        out = out.assign(**{c: v for c, v in exact.items()})
    return out


def _non_dominated(S: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated rows of ``S`` (n, 2), both columns minimised, sorted along the front."""
    front, best = [], np.inf
    for i in np.lexsort((S[:, 1], S[:, 0])):  # sweep in the first objective: keep points that improve the second
        if S[i, 1] < best:
            front.append(i)
            best = S[i, 1]
    return np.array(front, int)
