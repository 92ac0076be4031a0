"""Weights of the objectives (paper Sect. 3.3, Eqs. 16–18 and 21–22).

* Adaptive weight (Eq. 16): w_a,i = (max O_i − min O_i)/mean O_i over the samples: how sensitive an
  objective is to the profile.
* Min–max normalisation (Eq. 17): O_i# = (O_i − min O_i)/(max O_i − min O_i).
* Manual weights W_m from a named case (config ``weights.cases``): a mapping objective → weight; objectives
  not named weigh 0; ``w`` stands for the total wear wt + wf and replaces wt and wf (Eqs. 25–26). Beyond
  the paper, a case can also name the simulated long-term wear of every sample (``wear_depth``,
  ``reprofiling_km``: :data:`EXTRA_OBJECTIVES`, in the table with ``wear.profiles: all``).
* Final objective (Eq. 18): o = Σ w_a,i w_m,i O_i#, to be minimised.

Choices: the critical speed (and the mileage to reprofiling) enters negated (Eq. 22, higher is better):
its normalised value is (−vcr)# = 1 − vcr#, while its adaptive weight is computed from vcr itself (a
ratio to the mean of −vcr would be negative). An objective that takes the same value for every sample
(max = min) has w_a = 0 and O# = 0: the profile does not change it, so it cannot steer the choice.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

import wpfts.objectives as registry
from wpfts.errors import InputError

#: the eleven objectives in the paper's order (Eq. 22), the others a case can name, and those where larger is
#: better (entered negated): all from the registry :mod:`wpfts.objectives`
OBJECTIVES = registry.names(paper=True)
EXTRA_OBJECTIVES = registry.names(paper=False)
MAXIMISED = registry.maximised()


def objective_columns(case: dict) -> tuple[str, ...]:
    """The objective set of a weight case: the eleven, or with ``w`` (total wear) in place of wt and wf,
    followed by the long-term wear objectives the case names (all as the registry has them now)."""
    paper, extra, total = registry.names(paper=True), registry.names(paper=False), registry.TOTAL_WEAR
    names = set(case)
    unknown = names - set(paper) - set(extra) - {total}
    if unknown:
        known = ", ".join((*paper, total, *extra))
        raise InputError(f"weight case: unknown objective(s) {sorted(unknown)} (known: {known})")
    named = tuple(c for c in extra if c in names)
    if total in names:
        if names & {"wt", "wf"}:
            raise InputError("weight case: 'w' (total wear) replaces wt and wf; do not weigh both")
        return (total,) + tuple(c for c in paper if c not in ("wt", "wf")) + named
    return paper + named


def weight_vector(case: dict) -> np.ndarray:
    """W_m of a case as an array over :func:`objective_columns` (missing objectives: 0)."""
    cols = objective_columns(case)
    w = np.array([float(case.get(c, 0.0)) for c in cols])
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise InputError(f"weight case {case}: weights must be finite and >= 0")
    if not np.any(w > 0):
        raise InputError(f"weight case {case}: all weights are zero")
    return w


def parse_weight_list(text: str) -> dict:
    """A case from a comma-separated list: eleven weights in the order of :data:`OBJECTIVES`, or named
    weights ``wt=25,wf=25,CCI=50`` (objectives not named weigh 0; ``w`` is the total wear wt + wf)."""
    if "=" in text:
        case = {}
        for item in text.split(","):
            name, sep, val = item.partition("=")
            name = name.strip()
            try:
                case[name] = float(val)
            except ValueError as e:
                raise InputError(f"weights '{text}': '{item}' is not name=number") from e
            if not sep or not name:
                raise InputError(f"weights '{text}': '{item}' is not name=number")
        weight_vector(case)
        return case
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError as e:
        raise InputError(f"weights '{text}': not a comma-separated list of numbers (or name=number pairs)") from e
    paper = registry.names(paper=True)
    if len(vals) != len(paper):
        raise InputError(f"weights '{text}': {len(vals)} values, expected {len(paper)} ({', '.join(paper)})")
    case = dict(zip(paper, vals))
    weight_vector(case)
    return case


def objective_matrix(table: pd.DataFrame, cols) -> np.ndarray:
    """The samples × objectives matrix of ``cols`` (``w`` computed as wt + wf)."""
    out = []
    for c in cols:
        if c == "w":
            if not {"wt", "wf"} <= set(table.columns):
                raise InputError("objective table: total wear 'w' needs columns wt and wf")
            out.append(table["wt"].to_numpy(float) + table["wf"].to_numpy(float))
        elif c in table.columns:
            out.append(table[c].to_numpy(float))
        else:
            raise InputError(f"objective table: missing column '{c}'")
    M = np.column_stack(out)
    if not np.all(np.isfinite(M)):
        raise InputError("objective table: NaN or infinite objective values among the samples used")
    return M


def adaptive_weights(M: np.ndarray) -> np.ndarray:
    """Eq. (16) per column of the samples × objectives matrix."""
    mean = M.mean(axis=0)
    span = M.max(axis=0) - M.min(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        wa = np.where(span > 0, span / np.abs(mean), 0.0)
    return wa


def normalised(M: np.ndarray, cols) -> np.ndarray:
    """Eq. (17) per column; maximised objectives enter as (−O)# = 1 − O#."""
    lo, hi = M.min(axis=0), M.max(axis=0)
    span = hi - lo
    with np.errstate(divide="ignore", invalid="ignore"):
        N = np.where(span > 0, (M - lo) / np.where(span > 0, span, 1.0), 0.0)
    for j, c in enumerate(cols):
        if c in registry.maximised() and span[j] > 0:
            N[:, j] = 1.0 - N[:, j]
    return N


def weighted_objective(table: pd.DataFrame, case: dict) -> tuple[np.ndarray, dict]:
    """Eq. (18) for every sample; returns (o, details with the adaptive and manual weights).

    An objective the table does not have is left out when the case gives it weight 0 (its term is zero
    either way); one the case weighs must be there."""
    cols_all, wm_all = objective_columns(case), weight_vector(case)
    have = [c in table.columns or (c == "w" and {"wt", "wf"} <= set(table.columns)) for c in cols_all]
    absent = [c for c, w, h in zip(cols_all, wm_all, have) if w > 0 and not h]
    if absent:
        raise InputError(f"weight case {case}: weighs {', '.join(absent)}, not in the objective table (not computed)")
    cols = tuple(c for c, h in zip(cols_all, have) if h)
    wm = np.array([w for w, h in zip(wm_all, have) if h])
    M = objective_matrix(table, cols)
    wa = adaptive_weights(M)
    o = normalised(M, cols) @ (wa * wm)
    return o, {"objectives": cols, "w_adaptive": dict(zip(cols, wa)), "w_manual": dict(zip(cols, wm))}


def scenario_view(table: pd.DataFrame, name: str) -> pd.DataFrame:
    """The objective columns of one operating scenario (``<objective>@<name>``) under their own names."""
    cols = {c: f"{c}@{name}" for c in registry.names() if f"{c}@{name}" in table.columns}
    if not cols:
        raise InputError(f"objective table: no column of scenario '{name}' (<objective>@{name})")
    return pd.DataFrame({c: table[col].to_numpy(float) for c, col in cols.items()}, index=table.index)


def scenario_objective(table: pd.DataFrame, case: dict, scenarios, b: float) -> tuple[np.ndarray, dict]:
    """o over operating scenarios (``weights.scenario_objective: per_scenario``): Eq. (18) in each scenario on
    its own columns, with its own adaptive weights and min–max normalisation over the samples, then
    (1 − b) × the weighted mean + b × the largest over the scenarios (``scenarios``: (name, weight) pairs;
    ``b`` the share of the worst case, ``weights.aggregate``). Each scenario's objective is normalised over
    its own samples and weighted by its own sensitivity (range over mean), not by its physical values.
    Returns (o, details: the objectives, the scenario-weighted mean adaptive weights, the manual weights,
    and each scenario's adaptive weights)."""
    if not scenarios:
        raise InputError("scenario objective: no scenario")
    per, det = [], {}
    for name, _ in scenarios:
        o_s, det_s = weighted_objective(scenario_view(table, name), case)
        per.append(o_s)
        det[name] = det_s
    p = np.array([float(w) for _, w in scenarios])
    p = p / p.sum()
    O = np.column_stack(per)
    o = (1.0 - b) * (O @ p) + b * O.max(axis=1)
    first = det[scenarios[0][0]]
    names = [n for n, _ in scenarios]
    mean_wa = {c: float(sum(pk * det[n]["w_adaptive"][c] for n, pk in zip(names, p))) for c in first["objectives"]}
    return o, {
        "objectives": first["objectives"],
        "w_adaptive": mean_wa,
        "w_manual": first["w_manual"],
        "w_adaptive_per_scenario": {n: d["w_adaptive"] for n, d in det.items()},
    }
