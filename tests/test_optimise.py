"""Weights (Eqs. 16–18), the RBF network (Eqs. 19–20) and PSO with the dense-grid check."""

import numpy as np
import pandas as pd
import pytest

from wpfts.errors import InputError
from wpfts.optimise.design import latin_hypercube_design
from wpfts.optimise.pso import pso, recommend
from wpfts.optimise.rbf import fit_rbf
from wpfts.optimise.weights import (
    OBJECTIVES,
    adaptive_weights,
    normalised,
    parse_weight_list,
    scenario_objective,
    weight_vector,
    weighted_objective,
)

BOUNDS = {"alpha1": [0.95, 1.05], "alpha2": [0.98, 1.02]}


def hand_table():
    # three samples, two non-trivial objectives (wt, vcr), the rest constant
    t = pd.DataFrame({c: [1.0, 1.0, 1.0] for c in OBJECTIVES})
    t["wt"] = [2.0, 4.0, 6.0]
    t["wf"] = [1.0, 1.0, 4.0]
    t["vcr"] = [300.0, 400.0, 500.0]
    return t


def test_weights_by_hand():
    t = hand_table()
    M = t[list(OBJECTIVES)].to_numpy()
    wa = adaptive_weights(M)
    # Eq. 16: wt (6−2)/4 = 1; wf (4−1)/2 = 1.5; vcr (500−300)/400 = 0.5; constant objectives 0
    assert wa[0] == pytest.approx(1.0) and wa[1] == pytest.approx(1.5) and wa[7] == pytest.approx(0.5)
    assert np.all(wa[[2, 3, 4, 5, 6, 8, 9, 10]] == 0)
    N = normalised(M, OBJECTIVES)
    assert np.allclose(N[:, 0], [0, 0.5, 1]) and np.allclose(N[:, 7], [1, 0.5, 0])  # (−vcr)#
    # Eq. 18 for W_m = wt 25, vcr 50: o = 1·25·wt# + 0.5·50·(−vcr)#
    o, det = weighted_objective(t, {"wt": 25, "vcr": 50})
    assert np.allclose(o, 25 * np.array([0, 0.5, 1]) + 25 * np.array([1, 0.5, 0]))
    assert det["w_adaptive"]["wt"] == pytest.approx(1.0)
    # total wear w = wt + wf = 3, 5, 10: w_a = 7/6, w# = 0, 2/7, 1
    o, det = weighted_objective(t, {"w": 100})
    assert det["objectives"][0] == "w"
    assert np.allclose(o, 100 * (7 / 6) * np.array([0, 2 / 7, 1]))


def test_weight_input_errors():
    with pytest.raises(InputError, match="11"):
        parse_weight_list("1,1,1")
    with pytest.raises(InputError, match=">= 0"):
        weight_vector({"wt": -1})
    with pytest.raises(InputError, match="all weights are zero"):
        parse_weight_list(",".join(["0"] * 11))
    with pytest.raises(InputError, match="unknown objective"):
        weight_vector({"comfort": 1})
    with pytest.raises(InputError, match="replaces wt and wf"):
        weight_vector({"w": 1, "wt": 1})
    assert parse_weight_list("0,0,0,0,0,50,0,50,0,0,0") == {**dict.fromkeys(OBJECTIVES, 0.0), "fde": 50.0, "vcr": 50.0}


def smooth(A):
    x = (A[:, 0] - 0.95) / 0.1
    y = (A[:, 1] - 0.98) / 0.04
    return np.sin(3 * x) * np.cos(2 * y) + 0.5 * x * y


def test_rbf_reproduces_a_smooth_function_within_its_loo_error():
    d = latin_hypercube_design(79, BOUNDS, seed=11)
    A = d[["alpha1", "alpha2"]].to_numpy()
    net = fit_rbf(A, smooth(A), BOUNDS)
    g = np.random.default_rng(0).random((2000, 2)) * [0.1, 0.04] + [0.95, 0.98]
    rmse = np.sqrt(np.mean((net(g) - smooth(g)) ** 2))
    assert net.loo_rmse < 0.05  # the function spans about ±1.5
    assert rmse <= 1.5 * net.loo_rmse  # honest LOO is a fair estimate of the error between samples
    assert np.max(np.abs(net(A) - smooth(A))) < 3 * net.loo_rmse


def test_batched_leave_one_out_equals_refitting_without_each_sample():
    # the batched LOO (each sample's row and column zeroed, neighbours' widths from the sorted distances)
    # against the plain loop that refits without the sample, for well-conditioned penalties
    from wpfts.optimise.rbf import _loo_rmse, _loo_rmse_batched

    rng = np.random.default_rng(3)
    X = rng.uniform(0, 1, (25, 2))
    y = np.cos(4 * X[:, 0]) + X[:, 1] ** 2
    for k, p in ((0.7, 1), (2.0, 4), (5.6, 8)):
        lams = (1e-6, 1e-4, 1e-2)
        assert np.allclose(_loo_rmse_batched(X, y, k, p, lams), [_loo_rmse(X, y, k, p, lam) for lam in lams], rtol=1e-6)


def test_networks_fitted_together_equal_networks_fitted_one_by_one():
    # fit_rbfs shares the leave-one-out batch between responses on the same samples: each column's network
    # (its k, p, λ and weights) is the one fit_rbf gives it alone, its LOO error the same to round-off of the
    # response's range (the solves of several right-hand sides round otherwise, and at λ = 1e-10 the systems
    # amplify it: 1.5e-9 of a range of 2 here)
    from wpfts.optimise.rbf import fit_rbfs

    A = latin_hypercube_design(30, BOUNDS, seed=5)[["alpha1", "alpha2"]].to_numpy()
    u = (A - [0.95, 0.98]) / [0.1, 0.04]
    Y = np.column_stack([smooth(A), u[:, 0] ** 3 - u[:, 1], np.exp(-4 * ((u - 0.5) ** 2).sum(axis=1))])
    for net, y in zip(fit_rbfs(A, Y, BOUNDS), Y.T):
        alone = fit_rbf(A, y, BOUNDS)
        assert (net.k, net.p, net.lam) == (alone.k, alone.p, alone.lam)
        assert np.array_equal(net.weights, alone.weights) and net.bias == alone.bias
        assert net.loo_rmse == pytest.approx(alone.loo_rmse, rel=0, abs=1e-8 * np.ptp(y))


def test_rbf_needs_enough_samples():
    with pytest.raises(InputError, match="at least"):
        fit_rbf(np.full((5, 2), 1.0), np.zeros(5), BOUNDS)


def test_pso_finds_the_grid_optimum():
    f = lambda A: (A[:, 0] - 1.013) ** 2 / 0.1**2 + (A[:, 1] - 0.991) ** 2 / 0.04**2 + 0.2  # noqa: E731
    x, fx = pso(f, [0.95, 0.98], [1.05, 1.02], seed=3)
    assert x == pytest.approx([1.013, 0.991], abs=1e-4) and fx == pytest.approx(0.2, abs=1e-6)
    recs = recommend(f, [0.95, 0.98], [1.05, 1.02], seed=3)
    assert len(recs) == 1 and recs[0].predicted <= recs[0].grid_value + 1e-12
    # deterministic with the seed
    assert pso(f, [0.95, 0.98], [1.05, 1.02], seed=3)[0].tolist() == x.tolist()


def test_two_basins_give_two_recommendations():
    def f(A):
        u = (A[:, 0] - 0.95) / 0.1
        v = (A[:, 1] - 0.98) / 0.04
        b1 = np.exp(-((u - 0.2) ** 2 + (v - 0.3) ** 2) / 0.01)
        b2 = np.exp(-((u - 0.8) ** 2 + (v - 0.7) ** 2) / 0.01)
        return 1.0 - b1 - 0.99 * b2

    recs = recommend(f, [0.95, 0.98], [1.05, 1.02], seed=1)
    assert len(recs) == 2
    pts = sorted((r.alpha1, r.alpha2) for r in recs)
    assert pts[0] == pytest.approx((0.97, 0.992), abs=2e-4) and pts[1] == pytest.approx((1.03, 1.008), abs=2e-4)


def synthetic_table(n=30):
    """An objective table made in the test: smooth functions of (α1, α2) with a known joint optimum."""
    d = latin_hypercube_design(n, BOUNDS, seed=4)
    u = (d.alpha1 - 0.95) / 0.1
    v = (d.alpha2 - 0.98) / 0.04
    t = d.copy()
    for k, c in enumerate(OBJECTIVES):
        t[c] = 10.0 + (u - 0.3) ** 2 + (v - 0.6) ** 2 + 0.01 * k * u
    t["vcr"] = 400.0 - 50 * ((u - 0.3) ** 2 + (v - 0.6) ** 2)  # larger is better, same optimum
    t["status"] = "ok"
    return t


def test_recommend_on_an_objective_table(tmp_path, capsys):
    import json

    from wpfts.cli import main
    from wpfts.optimise.recommend import recommend_profiles

    t = synthetic_table()
    res = recommend_profiles(t, {"wt": 25, "vcr": 50}, BOUNDS, seed=2)
    best = res["recommendations"][0]
    assert best["alpha1"] == pytest.approx(0.95 + 0.03, abs=2e-3) and best["alpha2"] == pytest.approx(
        0.98 + 0.024, abs=1e-3
    )
    assert best["predicted"]["vcr"] == pytest.approx(400.0, abs=1.0)
    f = tmp_path / "objectives.csv"
    t.to_csv(f, index=False)
    assert main(["recommend", "--table", str(f), "--weights", "0,0,0,0,0,50,0,50,0,0,0", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["recommendations"]) >= 1 and out["samples"] == 30
    assert main(["recommend", "--table", str(f), "--case", "nope"]) == 2
    assert "--case 'nope'" in capsys.readouterr().err
    t.iloc[:25].assign(status="derailed").pipe(lambda x: x.to_csv(f, index=False))
    assert main(["recommend", "--table", str(f), "--weights", ",".join(["1"] * 11)]) == 2
    assert "usable samples" in capsys.readouterr().err


def test_an_objective_not_computed_may_be_left_out_only_with_zero_weight():
    rng = np.random.default_rng(3)
    t = pd.DataFrame(
        {
            "alpha1": rng.uniform(size=12),
            "alpha2": rng.uniform(size=12),
            **{c: rng.uniform(1, 2, 12) for c in OBJECTIVES if c != "RD"},
        }
    )
    o, det = weighted_objective(t, {"fde": 50, "vcr": 50})
    assert "RD" not in det["objectives"] and o.shape == (12,)
    full = t.assign(RD=rng.uniform(1, 2, 12))
    assert np.allclose(weighted_objective(full, {"fde": 50, "vcr": 50})[0], o)
    with pytest.raises(InputError, match="weighs RD, not in the objective table"):
        weighted_objective(t, {"CCI": 50, "RD": 50})


def test_recommendations_stay_in_the_feasible_region():
    from wpfts.optimise.recommend import recommend_profiles

    t = synthetic_table(40)
    u = (t.alpha1 - 0.95) / 0.1
    t["Sd_mm"] = 30.0 + 5.0 * u  # linear in α1: Sd <= 33 mm means u <= 0.6 … the optimum (u = 0.3) is inside
    free = recommend_profiles(t, {"wt": 1}, BOUNDS, seed=2, en15313_limits={"Sd_mm": [22.0, 33.0]})
    assert free["recommendations"][0]["alpha1"] == pytest.approx(0.98, abs=2e-3)
    t["Sd_mm"] = 32.0 + 5.0 * u  # now Sd <= 33 mm means u <= 0.2: the optimum moves onto that boundary
    cut = recommend_profiles(t, {"wt": 1}, BOUNDS, seed=2, en15313_limits={"Sd_mm": [22.0, 33.0]})
    best = cut["recommendations"][0]
    assert best["alpha1"] <= 0.95 + 0.1 * 0.2 + 1e-3 and best["alpha1"] == pytest.approx(0.97, abs=2e-3)
    assert cut["constraints"] == ["Sd_mm in [22.0, 33.0]"]
    t["Sd_mm"] = 40.0  # nowhere feasible: no recommendation
    assert (
        recommend_profiles(t, {"wt": 1}, BOUNDS, seed=2, en15313_limits={"Sd_mm": [22.0, 33.0]})["recommendations"]
        == []
    )


def test_with_scenarios_an_en14363_limit_holds_in_every_scenario():
    """A table joined over scenarios (wpfts.scenarios.scenario_table) constrains Q by its worst case: where the
    mean is inside the limit but one scenario is not, the point is infeasible."""
    from wpfts.optimise.recommend import feasibility, fit_surrogates

    t = synthetic_table(40)
    u = ((t.alpha1 - 0.95) / 0.1).to_numpy()
    t["Q"], t["Q_limit"] = 80e3 + 20e3 * u, 110e3  # the mean: inside everywhere
    ok_mean, text = feasibility(t, BOUNDS, None, fit_surrogates(t, BOUNDS))
    t["Q_worst"] = 100e3 + 20e3 * u  # the worst scenario: over the limit for u > 0.5
    ok_worst, text_worst = feasibility(t, BOUNDS, None, fit_surrogates(t, BOUNDS))
    P = np.array([[0.95 + 0.1 * v, 1.0] for v in (0.2, 0.4, 0.6, 0.8)])
    assert ok_mean(P).tolist() == [True] * 4 and ok_worst(P).tolist() == [True, True, False, False]
    assert text == ["Q < 110000"] and text_worst == ["Q < 110000 in every scenario"]


def scenario_hand_table():
    """hand_table in scenario 'a', and in 'b' with wt a thousandfold and over a wider relative range
    (1, 2, 60: a heavy tail), the other objectives as in 'a'."""
    t = hand_table()
    out = pd.DataFrame({f"{c}@a": t[c] for c in OBJECTIVES})
    for c in OBJECTIVES:
        out[f"{c}@b"] = t[c]
    out["wt@b"] = [1e3, 2e3, 60e3]
    return out


def test_the_objective_over_scenarios_is_the_methods_objective_in_each_aggregated():
    """weights.scenario_objective per_scenario: Eq. 18 in each scenario on its own columns (its own adaptive
    weights and min-max normalisation), then the scenarios' weighted mean, or the largest (b = 1), or a blend."""
    t = scenario_hand_table()
    case = {"wt": 25, "vcr": 50}
    a, _ = weighted_objective(hand_table(), case)
    # in b, wt: w_a = 59/21, wt# = 0, 1/59, 1; vcr as in a
    b = 25 * (59e3 / 21e3) * np.array([0.0, 1 / 59, 1.0]) + 25 * np.array([1.0, 0.5, 0.0])
    o, det = scenario_objective(t, case, [("a", 3.0), ("b", 1.0)], 0.0)
    assert np.allclose(o, (3 * a + b) / 4, rtol=1e-12)
    assert det["w_adaptive_per_scenario"]["b"]["wt"] == pytest.approx(59 / 21)
    assert det["w_adaptive"]["wt"] == pytest.approx((3 * 1.0 + 59 / 21) / 4)
    worst, _ = scenario_objective(t, case, [("a", 3.0), ("b", 1.0)], 1.0)
    assert np.allclose(worst, np.maximum(a, b), rtol=1e-12)
    half, _ = scenario_objective(t, case, [("a", 3.0), ("b", 1.0)], 0.5)
    assert np.allclose(half, 0.5 * (3 * a + b) / 4 + 0.5 * np.maximum(a, b), rtol=1e-12)
    # a scenario alone is the method's objective in it, whatever its weight; two equal scenarios likewise
    alone, _ = scenario_objective(t, case, [("a", 7.0)], 0.3)
    assert np.allclose(alone, a, rtol=1e-12)
    t2 = t.assign(**{f"{c}@b": t[f"{c}@a"] for c in OBJECTIVES})
    same, _ = scenario_objective(t2, case, [("a", 1.0), ("b", 5.0)], 0.7)
    assert np.allclose(same, a, rtol=1e-12)
    with pytest.raises(InputError, match="scenario 'c'"):
        scenario_objective(t, case, [("a", 1.0), ("c", 1.0)], 0.0)


def test_recommendations_over_scenarios_minimise_the_objective_over_them():
    """recommend_profiles with scenarios fits its surrogate to scenario_objective's o (not to o of the
    aggregate columns) and says each scenario's adaptive weights."""
    from wpfts.optimise.recommend import recommend_profiles

    t = synthetic_table(30)
    for c in OBJECTIVES:
        t[f"{c}@a"] = t[c]
        t[f"{c}@b"] = t[c] * (1.0 + 0.5 * (t.alpha1 - 0.95))
    case = {"wt": 1, "CCI": 1}
    r = recommend_profiles(t, case, BOUNDS, 1, scenarios=[("a", 1.0), ("b", 2.0)], blend=0.0)
    o, _ = scenario_objective(t, case, [("a", 1.0), ("b", 2.0)], 0.0)
    assert np.allclose(r["o_samples"], o, rtol=1e-12) and set(r["w_adaptive_per_scenario"]) == {"a", "b"}
    plain = recommend_profiles(t, case, BOUNDS, 1)
    assert not np.allclose(plain["o_samples"], o) and "w_adaptive_per_scenario" not in plain


def test_the_cli_recommends_over_the_scenarios_of_its_config(tmp_path, capsys):
    """``wpfts recommend --config`` on a scenario run's table: the config's scenarios and
    weights.scenario_objective, as the workflow's rule recommend."""
    import json

    import yaml

    from wpfts.cli import main

    t = synthetic_table(30)
    for c in OBJECTIVES:
        t[f"{c}@dry"] = t[c]
        t[f"{c}@wet"] = t[c] * (1.0 + 0.5 * (t.alpha1 - 0.95))
    f = tmp_path / "table.csv"
    t.to_csv(f, index=False)
    scenarios = {"dry": {"weight": 1}, "wet": {"weight": 2, "contact": {"mu": 0.2}}}
    for setting, expect in (("per_scenario", True), ("of_aggregates", False)):
        cfg = tmp_path / f"{setting}.yaml"
        cfg.write_text(yaml.safe_dump({"scenarios": scenarios, "weights": {"scenario_objective": setting}}))
        assert main(["recommend", "--table", str(f), "--config", str(cfg), "--weights", "wt=1,CCI=1", "--json"]) == 0
        out = json.loads(capsys.readouterr().out)
        o, _ = scenario_objective(t, {"wt": 1, "CCI": 1}, [("dry", 1.0), ("wet", 2.0)], 0.0)
        assert np.allclose(out["o_samples"], o, rtol=1e-12) == expect, setting


def test_the_recommendations_hold_the_stability_reserve():
    """profiles.vcr_margin: the surrogate of the reserve v_cr − limit is held at 0 or above (synthetic v_cr =
    400 − 50 r² km/h about the optimum, limit 395: feasible within r² ≤ 0.1)."""
    from wpfts.optimise.recommend import feasibility, fit_surrogates

    t = synthetic_table(40)
    t["vcr_limit"], t["vcr_reserve"] = 395.0, t["vcr"] - 395.0
    ok, text = feasibility(t, BOUNDS, None, fit_surrogates(t, BOUNDS))
    P = np.array([[0.95 + 0.1 * 0.3, 0.98 + 0.04 * 0.6], [0.95 + 0.1 * 1.0, 0.98]])
    assert ok(P).tolist() == [True, False] and text == ["vcr >= 395"]


def test_a_recommended_profile_meets_the_flange_limit_with_its_own_dimensions(tmp_path, capsys):
    # The optimum lies on the Sd limit and the samples' Sd is that of S1002's RSFT profiles minus 0.05 mm (a
    # surrogate that errs low, as an interpolation does by a little): by its surrogate the recommendation is
    # feasible, by its own profile it is not, until the limit the surrogate is held to is tightened.
    from wpfts.optimise.recommend import exact_dimensions, recommend_profiles
    from wpfts.profiles import flange_dimensions, rsft, s1002

    base = s1002()
    dims = exact_dimensions(base, 1e-4)
    t = synthetic_table(40)
    t["Sd_mm"] = dims(t[["alpha1", "alpha2"]].to_numpy())["Sd_mm"] - 0.05
    lim = {"Sd_mm": [22.0, 32.5]}  # the free optimum (0.98, 1.004) has Sd ≈ 32.9 mm
    surrogate_only = recommend_profiles(t, {"wt": 1}, BOUNDS, seed=2, en15313_limits=lim)["recommendations"][0]
    own = float(dims(np.array([[surrogate_only["alpha1"], surrogate_only["alpha2"]]]))["Sd_mm"][0])
    assert own == pytest.approx(32.55, abs=0.01)  # over the limit by the surrogate's error
    res = recommend_profiles(t, {"wt": 1}, BOUNDS, seed=2, en15313_limits=lim, dimensions=dims)
    r = res["recommendations"][0]
    prof = rsft(base, r["alpha1"], r["alpha2"], step=1e-4)
    assert flange_dimensions(prof).as_mm()["Sd_mm"] == pytest.approx(r["dimensions"]["Sd_mm"], abs=1e-12)
    assert 32.5 - 0.01 < r["dimensions"]["Sd_mm"] <= 32.5  # on the limit, inside it
    assert "surrogate within [22, 32.44" in res["constraints"][0]
    # a case whose optimum is inside the limits is left as the surrogate puts it
    inside = {"Sd_mm": [22.0, 34.0]}
    a = recommend_profiles(t, {"wt": 1}, BOUNDS, seed=2, en15313_limits=inside)["recommendations"][0]
    b = recommend_profiles(t, {"wt": 1}, BOUNDS, seed=2, en15313_limits=inside, dimensions=dims)["recommendations"][0]
    assert (a["alpha1"], a["alpha2"]) == (b["alpha1"], b["alpha2"])
    # the command line: --wheel names the samples' baseline
    import json

    from wpfts.cli import main

    f = tmp_path / "objectives.csv"
    t.to_csv(f, index=False)
    assert main(["recommend", "--table", str(f), "--weights", "wt=1", "--wheel", "S1002", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)["recommendations"][0]
    own = dims(np.array([[r["alpha1"], r["alpha2"]]]))
    assert r["dimensions"] == {c: float(v[0]) for c, v in own.items()}


def test_pareto_front_of_two_conflicting_objectives():
    from wpfts.optimise.recommend import pareto_front

    t = synthetic_table(40)
    u = (t.alpha1 - 0.95) / 0.1
    t["fde"] = 0.1 + 0.2 * u  # smaller with small α1
    t["vcr"] = 300.0 + 100.0 * u  # larger with large α1: the two conflict along α1, α2 does not matter
    f = pareto_front(t, ("vcr", "fde"), BOUNDS)
    assert len(f) > 10
    # non-dominated: along the front vcr rises while fde rises
    assert np.all(np.diff(f.vcr.to_numpy()) < 0) or np.all(np.diff(f.vcr.to_numpy()) > 0)
    v = f.sort_values("vcr")
    assert np.all(np.diff(v.fde.to_numpy()) >= -1e-9)
    assert f.vcr.max() == pytest.approx(400.0, abs=3.0) and f.fde.min() == pytest.approx(0.1, abs=0.01)
    with pytest.raises(InputError, match="'RD' is not in the objective table"):
        pareto_front(t.drop(columns="RD"), ("RD", "fde"), BOUNDS)


def test_every_point_of_the_pareto_front_meets_the_flange_limit_with_its_own_dimensions():
    # the samples' Sd errs 0.05 mm low against their profiles' (as in the recommendation's test above): by the
    # surrogates alone the front runs along the Sd limit outside it; with the profiles' own dimensions it does not
    from wpfts.optimise.recommend import exact_dimensions, pareto_front
    from wpfts.profiles import s1002

    dims = exact_dimensions(s1002(), 1e-4)
    t = synthetic_table(40)
    t["Sd_mm"] = dims(t[["alpha1", "alpha2"]].to_numpy())["Sd_mm"] - 0.05
    u = (t.alpha1 - 0.95) / 0.1
    t["fde"], t["vcr"] = 0.1 + 0.2 * u, 300.0 + 100.0 * u
    lim = {"Sd_mm": [22.0, 32.5]}
    surrogate_only = pareto_front(t, ("vcr", "fde"), BOUNDS, lim, grid=41)
    own = dims(surrogate_only[["alpha1", "alpha2"]].to_numpy())["Sd_mm"]
    assert own.max() > 32.5 + 0.01  # the check below can fail
    f = pareto_front(t, ("vcr", "fde"), BOUNDS, lim, grid=41, dimensions=dims)
    assert len(f) > 5 and f.Sd_mm.max() <= 32.5
    assert np.array_equal(f.Sd_mm.to_numpy(), dims(f[["alpha1", "alpha2"]].to_numpy())["Sd_mm"])
    v = f.sort_values("vcr")  # still a front: fde rises with vcr
    assert np.all(np.diff(v.fde.to_numpy()) >= -1e-9)


def test_shared_surrogates_equal_fitting_in_place_and_belong_to_their_table(tmp_path):
    from wpfts.optimise.rbf import read_networks, write_networks
    from wpfts.optimise.recommend import fit_surrogates, recommend_profiles

    t = synthetic_table(40)
    u = (t.alpha1 - 0.95) / 0.1
    t["Sd_mm"] = 32.0 + 5.0 * u
    nets = fit_surrogates(t, BOUNDS)
    assert "Sd_mm" in nets and set(OBJECTIVES) <= set(nets)
    # a long-term wear column is fitted where every sample has it (wear_depth NaN: a loop ended at reprofiling)
    worn = t.assign(reprofiling_km=5e4 + 1e4 * u, wear_depth=np.where(u > 0.5, np.nan, 1.0 + u))
    assert {"reprofiling_km"} <= set(fit_surrogates(worn, BOUNDS)) and "wear_depth" not in fit_surrogates(worn, BOUNDS)
    write_networks(nets, tmp_path / "s.json")
    back = read_networks(tmp_path / "s.json")
    P = np.array([[0.96, 0.99], [1.04, 1.01]])
    for c, n in nets.items():  # JSON keeps every bit
        assert np.array_equal(back[c](P), n(P)) and back[c].loo_rmse == n.loo_rmse
    lim = {"Sd_mm": [22.0, 33.0]}
    a = recommend_profiles(t, {"wt": 1, "vcr": 1}, BOUNDS, seed=2, en15313_limits=lim)
    b = recommend_profiles(t, {"wt": 1, "vcr": 1}, BOUNDS, seed=2, en15313_limits=lim, surrogates=back)
    assert a["recommendations"] == b["recommendations"]
    assert a["loo_rmse_per_objective"] == b["loo_rmse_per_objective"]
    other = t.assign(alpha1=t.alpha1[::-1].to_numpy())  # other samples: the file does not belong to them
    with pytest.raises(InputError, match="fitted on other samples"):
        recommend_profiles(other, {"wt": 1}, BOUNDS, seed=2, surrogates=back)
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(InputError, match="surrogates file"):
        read_networks(tmp_path / "bad.json")


def test_named_weights_on_the_command_line():
    assert parse_weight_list("wt=25,wf=25,CCI=50") == {"wt": 25.0, "wf": 25.0, "CCI": 50.0}
    assert parse_weight_list("w=100") == {"w": 100.0}
    assert parse_weight_list("25,25,0,0,0,0,0,0,0,50,0")["CCI"] == 50.0
    for bad, msg in (
        ("wt=a", "not name=number"),
        ("foo=1", "unknown objective"),
        ("w=1,wt=1", "replaces wt"),
        ("wt=0", "all weights are zero"),
        ("1,2", "11"),
    ):
        with pytest.raises(InputError, match=msg):
            parse_weight_list(bad)


def test_simulated_long_term_wear_as_weighted_objectives():
    """With every sample worn (wear.profiles: all) a case can weigh the wear depth (minimised) and the
    mileage to reprofiling (maximised, like vcr): by hand on three samples."""
    t = hand_table().assign(wear_depth=[1.0, 2.0, 4.0], reprofiling_km=[60000.0, 40000.0, 20000.0])
    o, det = weighted_objective(t, {"wear_depth": 50, "reprofiling_km": 50})
    assert det["objectives"][-2:] == ("wear_depth", "reprofiling_km")
    # wear_depth: w_a = 3/(7/3) = 9/7, O# = 0, 1/3, 1; reprofiling_km: w_a = 40000/40000 = 1, (−km)# = 0, 1/2, 1
    assert np.allclose(o, 50 * (9 / 7) * np.array([0, 1 / 3, 1]) + 50 * np.array([0, 0.5, 1]))
    # the eleven alone when the case names none of them; a case naming one needs its column
    assert weighted_objective(t, {"wt": 1})[1]["objectives"] == OBJECTIVES
    with pytest.raises(InputError, match="weighs wear_depth, not in the objective table"):
        weighted_objective(hand_table(), {"wear_depth": 1})
    assert parse_weight_list("CCI=50,reprofiling_km=50") == {"CCI": 50.0, "reprofiling_km": 50.0}


def test_weighing_the_long_term_wear_needs_every_sample_worn():
    from wpfts.config import schema_defaults
    from wpfts.inputs import check_weights

    cfg = schema_defaults()  # a complete configuration: the workflow's checks read every key of it
    cfg["weights"]["cases"] = {"keep_shape": {"CCI": 50, "wear_depth": 50}}
    with pytest.raises(InputError, match=r"weights.cases.keep_shape: weighs wear_depth.*wear.profiles: all"):
        check_weights(cfg)
    cfg["wear"]["profiles"] = "all"
    check_weights(cfg)
    # a loop that ends at its reprofiling has no depth at the mileage: wear_depth cannot be weighed then
    cfg["wear"]["stop_at_reprofiling"] = True
    with pytest.raises(InputError, match=r"keep_shape: weighs wear_depth.*weigh reprofiling_km"):
        check_weights(cfg)
    cfg["weights"]["cases"]["keep_shape"] = {"CCI": 50, "reprofiling_km": 50}
    check_weights(cfg)
    other = schema_defaults()
    other["weights"].update(cases={"cci": {"CCI": 1}}, pareto=["vcr", "reprofiling_km"])
    with pytest.raises(InputError, match="weights.pareto: reprofiling_km needs wear.profiles: all"):
        check_weights(other)
