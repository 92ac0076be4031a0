"""Operating scenarios (wpfts.scenarios): which jobs a scenario shares with the base, the aggregates the
objective table keeps, the blend the optimisation sees, and the table as one scenario alone saw it."""

import numpy as np
import pandas as pd
import pytest

from wpfts.config import load
from wpfts.errors import InputError
from wpfts.scenarios import (
    Scenario,
    blend,
    one_scenario,
    same_jobs,
    scenario_columns,
    scenario_config,
    scenario_table,
)

SCENARIOS = [Scenario("dry", 3.0, {}), Scenario("wet", 1.0, {"contact": {"mu": 0.2}})]


def _table(wt, vcr, status=("ok", "ok"), feasible=(True, True)):
    return pd.DataFrame(
        {
            "sid": [-1, 0],
            "status": list(status),
            "feasible": list(feasible),
            "wt": wt,
            "vcr": vcr,
            "Sd_mm": [32.5, 31.0],
        }
    )


def test_a_scenario_shares_the_jobs_that_read_none_of_its_keys():
    base = load(None)
    wet = scenario_config(base, Scenario("wet", 1.0, {"contact": {"mu": 0.2}}))
    slow = scenario_config(base, Scenario("slow", 1.0, {"vehicle": {"speed_kmh": 160.0}}))
    rail = scenario_config(base, Scenario("e1", 1.0, {"rail": {"profile": "60E1"}}))
    kinds = ("track", "geometry", "run", "stability", "rd")
    assert [same_jobs(base, wet, k) for k in kinds] == [True, True, False, False, False]
    assert [same_jobs(base, slow, k) for k in kinds] == [True, True, False, True, False]
    assert [same_jobs(base, rail, k) for k in kinds] == [True, False, False, False, False]
    # a finer contact table (a measured worn rail, docs/model.md §6): its own tables and every run on them
    fine = scenario_config(base, Scenario("fine", 1.0, {"geometry": {"step_mm": 0.025}}))
    assert [same_jobs(base, fine, k) for k in kinds] == [True, False, False, False, False]
    assert all(same_jobs(base, scenario_config(base, Scenario("same", 2.0, {})), k) for k in kinds)


def test_the_table_keeps_each_scenario_its_mean_and_its_worst_case():
    tables = {
        "dry": _table([1.0, 2.0], [300.0, 250.0]),
        "wet": _table([3.0, 1.0], [280.0, 260.0], feasible=(True, False)),
    }
    t = scenario_table(tables, SCENARIOS, 0.0, "sid", ["wt", "vcr"]).set_index("sid")
    assert t["wt"].tolist() == pytest.approx([(3 * 1 + 3) / 4, (3 * 2 + 1) / 4], rel=1e-15)
    assert t["wt_worst"].tolist() == [3.0, 2.0] and t["wt_worst_scenario"].tolist() == ["wet", "dry"]
    # v_cr is maximised: its worst case is the smallest
    assert t["vcr_worst"].tolist() == [280.0, 250.0] and t["vcr_worst_scenario"].tolist() == ["wet", "dry"]
    assert t["wt@wet"].tolist() == [3.0, 1.0] and t["Sd_mm"].tolist() == [32.5, 31.0]
    assert t["feasible"].tolist() == [True, False] and t["feasible@dry"].tolist() == [True, True]
    worst = scenario_table(tables, SCENARIOS, 1.0, "sid", ["wt", "vcr"]).set_index("sid")
    assert worst["wt"].tolist() == [3.0, 2.0] and worst["vcr"].tolist() == [280.0, 250.0]
    half = scenario_table(tables, SCENARIOS, 0.5, "sid", ["wt"]).set_index("sid")
    assert half["wt"].tolist() == pytest.approx([0.5 * 1.5 + 0.5 * 3.0, 0.5 * 1.75 + 0.5 * 2.0], rel=1e-15)


def test_a_value_alike_in_every_scenario_names_no_scenario():
    tables = {"dry": _table([0.0, 2.0], [300.0, 250.0]), "wet": _table([0.0, 1.0], [280.0, 250.0])}
    t = scenario_table(tables, SCENARIOS, 0.0, "sid", ["wt", "vcr"]).set_index("sid")
    assert t["wt_worst_scenario"].tolist() == ["all alike", "dry"]
    assert t["vcr_worst_scenario"].tolist() == ["wet", "all alike"]


def test_a_failure_in_one_scenario_is_named_and_leaves_no_aggregate():
    tables = {
        "dry": _table([1.0, 2.0], [300.0, 250.0]),
        "wet": _table([3.0, np.nan], [280.0, np.nan], status=("ok", "track run derailed: at 812 m")),
    }
    t = scenario_table(tables, SCENARIOS, 0.0, "sid", ["wt", "vcr"]).set_index("sid")
    assert t.at[0, "status"] == "scenario wet: track run derailed: at 812 m" and t.at[-1, "status"] == "ok"
    assert np.isnan(t.at[0, "wt"]) and np.isnan(t.at[0, "wt_worst"]) and t.at[0, "wt@dry"] == 2.0


def test_one_scenario_is_the_table_that_scenario_alone_gives():
    tables = {
        "dry": _table([1.0, 2.0], [300.0, 250.0]),
        "wet": _table([3.0, 1.0], [280.0, 260.0], feasible=(True, False)),
    }
    t = scenario_table(tables, SCENARIOS, 0.0, "sid", ["wt", "vcr"])
    for name in ("dry", "wet"):
        got = one_scenario(t, name, ["wt", "vcr"])
        assert not scenario_columns(got, ["wt", "vcr"])
        pd.testing.assert_frame_equal(got[tables[name].columns], tables[name], check_dtype=False)
    with pytest.raises(InputError, match="scenario 'icy'"):
        one_scenario(t, "icy", ["wt"])


@pytest.mark.parametrize("setting,b", [("mean", 0.0), ("worst", 1.0), (0.25, 0.25), (1, 1.0)])
def test_the_aggregate_setting(setting, b):
    assert blend(setting) == b


@pytest.mark.parametrize("setting", ["median", 1.5, -0.1, True])
def test_a_bad_aggregate_setting_is_named(setting):
    with pytest.raises(InputError, match="weights.aggregate"):
        blend(setting)


def test_the_stability_reserve_is_the_least_over_the_scenarios():
    """profiles.vcr_margin with scenarios: each scenario's reserve at its own speed, the least of them what the
    optimisation holds at 0 or above; stable only when stable in every scenario."""
    tables = {
        "dry": _table([1.0, 2.0], [300.0, 250.0]).assign(
            vcr_limit=220.0, vcr_reserve=[80.0, 30.0], stability_ok=[True, True]
        ),
        "wet": _table([3.0, 1.0], [280.0, 215.0]).assign(
            vcr_limit=220.0, vcr_reserve=[60.0, -5.0], stability_ok=[True, False]
        ),
    }
    t = scenario_table(tables, SCENARIOS, 0.0, "sid", ["wt", "vcr"]).set_index("sid")
    assert t["vcr_reserve"].tolist() == [60.0, -5.0] and t["vcr_reserve@dry"].tolist() == [80.0, 30.0]
    assert t["stability_ok"].tolist() == [True, False] and t["stability_ok@dry"].tolist() == [True, True]
    alone = one_scenario(t.reset_index(), "dry", ["wt", "vcr"]).set_index("sid")
    assert alone["vcr_reserve"].tolist() == [80.0, 30.0] and alone["stability_ok"].tolist() == [True, True]
