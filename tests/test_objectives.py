"""The objective registry (src/wpfts/objectives.py): one place that names the objectives, read by the table,
the weights, the workflow's checks and the report; a new objective needs only its entry and its function."""

import ast
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import wpfts.objectives as registry
from wpfts.assess.table import objective_table, table_units
from wpfts.errors import InputError
from wpfts.optimise.weights import objective_columns, weighted_objective
from wpfts.report.page import _in_units, _recommendations

REPO = Path(__file__).resolve().parents[1]
PAPER = ("wt", "wf", "fsu", "Q", "H", "fde", "eta", "vcr", "Nmv", "CCI", "RD")


def test_the_registry_holds_the_papers_eleven_in_its_order():
    """Eq. 22's eleven in the paper's order, vcr maximised (higher critical speed is better), the long-term
    wear's two beyond them; every source names an existing function."""
    import importlib

    assert registry.names(paper=True) == PAPER
    assert registry.names(paper=False) == ("wear_depth", "reprofiling_km")
    assert registry.maximised() == ("vcr", "reprofiling_km")
    for o in registry.objectives():
        module, func = o.source.split(":")
        assert callable(getattr(importlib.import_module(module), func)), o.source
    with pytest.raises(KeyError, match="unknown objective 'speed'"):
        registry.get("speed")


def test_the_eleven_are_named_in_one_place_only():
    """No module of the package or script spells out the objectives as a literal sequence (a tuple, list or
    set of six or more of their names, or a dict keyed by them): the registry builds its entries one by one.
    The row builders that compute a few of them (``track_row``, EN 14363's four limits) name fewer."""
    found = []
    for f in [*(REPO / "src" / "wpfts").rglob("*.py"), *(REPO / "scripts").glob("*.py")]:
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, (ast.Tuple, ast.List, ast.Set)):
                items = node.elts
            elif isinstance(node, ast.Dict):
                items = [k for k in node.keys if k is not None]
            else:
                continue
            named = {e.value for e in items if isinstance(e, ast.Constant) and isinstance(e.value, str)}
            if len(named & set(PAPER)) >= 6:
                found.append(f"{f.relative_to(REPO)}:{node.lineno}")
    assert found == [], found
    schema = (REPO / "src" / "wpfts" / "resources" / "config" / "schema.yaml").read_text()
    assert "Nmv" not in schema


def _profiles(n=4):
    return pd.DataFrame({"sid": range(-1, n - 1), "alpha1": 1.0, "alpha2": 1.0, "en15313_ok": True})


def test_a_new_objective_reaches_the_table_the_weights_and_the_report(monkeypatch):
    """A toy objective added to the registry alone (its rule's row carrying its column): it stands in the
    table in the registry's order with its unit, a weight case can weigh it, and the report shows it in its
    own report unit."""
    toy = registry.Objective(
        "toy", "m", 1e3, "mm", "min", "track_objectives", "tests.test_objectives:_profiles", "a toy objective"
    )
    monkeypatch.setattr(registry, "REGISTRY", [*registry.REGISTRY, toy])
    rng = np.random.default_rng(1)
    pids = ["baseline", "s0", "s1", "s2"]
    track = pd.DataFrame({"pid": pids, **{c: rng.uniform(1.0, 2.0, 4) for c in PAPER}, "toy": [1e-3, 2e-3, 3e-3, 4e-3]})
    table = objective_table(_profiles(), {"track": track})
    cols = list(table.columns)
    assert cols.index("toy") == cols.index("RD") + 1
    assert table_units(table)["toy"] == "m"
    assert "toy" in objective_columns({"toy": 1.0})
    o, details = weighted_objective(table[table.sid >= 0], {"toy": 1.0})
    # Eq. 16-18 by hand: toy over s0..s2 = 2, 3, 4 mm: normalised 0, ½, 1; adaptive weight 2/3 (span/mean)
    assert list(o) == pytest.approx([0.0, 1 / 3, 2 / 3], rel=1e-12)
    assert details["w_manual"]["toy"] == 1.0 and details["w_adaptive"]["toy"] == pytest.approx(2 / 3)
    shown = _in_units(table[["sid", "toy"]])
    assert list(shown["toy [mm]"]) == pytest.approx([1.0, 2.0, 3.0, 4.0])
    html = "\n".join(_recommendations(table[table.sid == -1].iloc[0], pd.DataFrame(), ["toy"], {}))
    assert "toy [mm]" in html
    with pytest.raises(InputError, match="unknown objective"):
        objective_columns({"toy2": 1.0})


def test_a_profile_below_the_stability_limit_is_infeasible():
    """profiles.vcr_margin: the table carries the limit, the reserve v_cr − limit and stability_ok; a profile
    whose v_cr is below the limit (or not computed) is infeasible, one at it feasible; without a limit the
    table is as before."""
    from wpfts.assess.table import with_stability_limit

    pids = ["baseline", "s0", "s1", "s2"]
    track = pd.DataFrame({"pid": pids, "safety_ok": True})
    stability = pd.DataFrame({"pid": pids, "vcr": [250.0, 219.9, 220.0, np.nan]})
    plain = objective_table(_profiles(), {"track": track, "stability": stability})
    assert plain.feasible.tolist() == [True] * 4 and "vcr_reserve" not in plain.columns
    t = objective_table(_profiles(), {"track": track, "stability": stability}, vcr_limit_kmh=220.0)
    assert t.vcr_reserve.tolist()[:3] == pytest.approx([30.0, -0.1, 0.0], abs=1e-12)
    assert t.stability_ok.tolist() == [True, False, True, False] and t.feasible.tolist() == t.stability_ok.tolist()
    assert (t.vcr_limit == 220.0).all() and table_units(t)["vcr_reserve"] == "km/h"
    with pytest.raises(InputError, match="vcr_margin"):
        with_stability_limit(track, 220.0)


def test_evaluate_holds_vcr_to_the_configs_stability_limit():
    """``wpfts evaluate`` says the limit, the reserve and stability_ok as the objective table does."""
    from wpfts.cli.vehicle import _stability_limit
    from wpfts.config import load

    cfg = load(None)
    assert _stability_limit(cfg, 250.0) == {}
    cfg["profiles"]["vcr_margin"] = 1.1
    got = _stability_limit(cfg, 219.0)
    assert got["vcr_limit"] == pytest.approx(220.0) and got["vcr_reserve"] == pytest.approx(-1.0)
    assert got["stability_ok"] is False and _stability_limit(cfg, None)["stability_ok"] is False
