"""Interrupted long jobs (issue 48): a wear loop stopped short of its mileage is never read as final, a stop
request ends it at a step boundary with its checkpoint and without results, and `make resume` finds the
outputs of killed jobs."""

import json
import os
import signal
import subprocess
import sys
import time
from base64 import urlsafe_b64encode

import numpy as np
import pandas as pd
import pytest
import yaml

from wpfts.report.page import _wear
from wpfts.report.wear import comparison_label, plot_wear_comparison
from wpfts.resume import killed_outputs, workdir
from wpfts.stopping import StopRequested, stop_requests
from wpfts.wear.evolution import comparison_row, unfinished, wear_rows

#: a loop's summary at 1500 km of 1500 (the keys the readers take)
DONE = {
    "km": [0.0, 700.0, 1500.0],
    "max_depth_mm": [0.0, 0.05, 0.09],
    "Sh_mm": [28.0] * 3,
    "Sd_mm": [32.5] * 3,
    "qR_mm": [10.8] * 3,
    "hollow_mm": [0.0] * 3,
    "conicity_3mm": [0.05] * 3,
    "CCI": [0.03] * 3,
    "sumY_rms_kN": [3.0] * 3,
    "reprofiling_km": None,
    "reprofiling_reason": "beyond 1500 km",
    "steps": 2,
    "total_km": 1500.0,
    "wall_time_s": 3.0,
    "status": "ok",
    "reason": "",
    "profile": "S1002",
}


def _short(status, reason="", km=700.0, **more):
    return {**DONE, "km": [0.0, km], "max_depth_mm": [0.0, 0.05], "status": status, "reason": reason, **more}


SHORT = {
    "max_steps": _short("max_steps", "1 steps reached at 700 km"),
    "derailed": _short("run derailed", "at 700 km: flange climb"),
    "running": _short("running"),
    "stopped": _short("stopped", "at 700 km (step 1) on SIGTERM"),
    "old ok": {**_short("ok"), "total_km": 700.0},  # a loop to another mileage
    "ok, no total": {k: v for k, v in _short("ok").items() if k != "total_km"},  # a summary of the old code
}


def test_only_a_loop_at_its_configured_mileage_is_final():
    assert unfinished(DONE) is None and unfinished(DONE, 1500.0) is None
    assert "ok at 1500 of 3000 km" in unfinished(DONE, 3000.0)  # another configuration's mileage
    for name, s in SHORT.items():
        why = unfinished(s, 1500.0)
        assert why is not None and why.startswith(f"{s['status']} at 700 of 1500 km"), name
    assert "(1 steps reached at 700 km)" in unfinished(SHORT["max_steps"], 1500.0)


def test_the_objective_table_takes_no_loop_short_of_its_mileage(tmp_path):
    paths = []
    for pid, s in {"baseline": DONE, "s0": SHORT["old ok"], "s1": SHORT["max_steps"]}.items():
        (tmp_path / pid).mkdir()
        paths.append(tmp_path / pid / "summary.json")
        paths[-1].write_text(json.dumps(s))
    rows = wear_rows(paths, 1500.0).set_index("pid")
    assert rows.loc["baseline", "wear_depth"] == 0.09
    assert np.isnan(rows.loc["s0", "wear_depth"]) and np.isnan(rows.loc["s1", "wear_depth"])
    assert np.isnan(rows.loc["s1", "reprofiling_km"]) and rows.loc["s1", "wear_status"] == "max_steps"


def test_the_wear_comparison_flags_every_loop_short_of_its_mileage(tmp_path):
    """The table's row, the figure's legend and the report's page: a loop short of the configured mileage says
    so in each, with where and why it ended; a finished one is plain."""
    rows = [comparison_row(DONE, "baseline", 1500.0)]
    rows += [comparison_row(s, f"rec-{i}", 1500.0) for i, s in enumerate(SHORT.values())]
    table = pd.DataFrame(rows)
    assert list(table.final) == [True] + [False] * len(SHORT)
    assert table.state[0] == "" and all(table.state[1:].str.contains("at 700 of 1500 km"))
    labels = [comparison_label(r.pid, r._asdict()) for r in table.itertuples()]
    assert labels[0] == "baseline" and all("NOT FINAL: " in lab for lab in labels[1:])
    depth = pd.DataFrame({"sigma_mm": [0.0, 1.0], "y_mm": [0.0, 1.0], "depth_mm": [0.0, 0.05]})
    curves = {pid: (depth, None) for pid in table.pid}
    plot_wear_comparison(curves, table, tmp_path / "fig.png", total_km=1500.0)
    assert (tmp_path / "fig.png").stat().st_size > 0
    table.to_csv(tmp_path / "comparison.csv", index=False)
    page = "\n".join(_wear(tmp_path / "comparison.csv", tmp_path / "fig.png"))
    assert f"Not final:</b> {len(SHORT)} of {len(table)} loops" in page
    assert "rec-0: max_steps at 700 of 1500 km (1 steps reached at 700 km)" in page
    done = pd.DataFrame(rows[:1])
    done.to_csv(tmp_path / "done.csv", index=False)
    assert "Not final" not in "\n".join(_wear(tmp_path / "done.csv", tmp_path / "fig.png"))


def test_a_first_stop_request_is_noted_and_a_second_acts():
    before = signal.getsignal(signal.SIGINT)
    with stop_requests() as requested:
        assert requested() is None
        os.kill(os.getpid(), signal.SIGTERM)
        assert requested() == signal.SIGTERM
        with pytest.raises(KeyboardInterrupt):  # a second request: as without the context
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(1.0)
    assert signal.getsignal(signal.SIGINT) is before
    assert StopRequested("x", signal.SIGTERM).exit_code == 143


def test_resume_finds_the_outputs_that_killed_jobs_left(tmp_path):
    """Snakemake's incomplete markers (``.snakemake/incomplete/<urlsafe base64 of the path>``, names longer
    than the file system's limit in ``@``-prefixed segments) name the outputs to remove before going on."""
    marks = tmp_path / ".snakemake" / "incomplete"
    marks.mkdir(parents=True)
    short = "results/test/wear/baseline/summary.json"
    long = "results/test/" + ("d" * 100 + "/") * 3 + "f.csv"  # its base64: 436 characters
    for name in (short, long, "results/gone.csv"):  # an output the killed job never wrote is not listed
        b64 = urlsafe_b64encode(name.encode()).decode()
        parts = [b64[i : i + 254] for i in range(0, len(b64), 254)]
        f = marks.joinpath(*["@" + p for p in parts[:-1]], parts[-1])
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text('{"external_jobid": null}')
    (marks / "migration_underway").write_text("")
    for name in (short, long):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("{}")
    assert sorted(killed_outputs(tmp_path)) == sorted(tmp_path / n for n in (short, long))
    assert workdir(["--cores", "2", "--directory", "/x/y"]).as_posix() == "/x/y" and str(workdir([])) == "."


def test_a_wear_loop_stops_on_request_at_its_next_step_and_goes_on_from_there(tmp_path, repo):
    """`wpfts wear` sent SIGTERM while it runs: it ends at the step boundary after the signal (exit 143), its
    checkpoint and progress.json (status stopped) written and no result file; run again, it goes on from the
    checkpoint and ends bit for bit as an uninterrupted loop (but for the wall times)."""
    cfg = yaml.safe_load((repo / "config" / "test.yaml").read_text())
    cfg["wear"]["threshold_mm"] = 0.01  # six steps of about 0.6 s over the test track's 1500 km
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    cmd = [sys.executable, "-m", "wpfts.cli", "wear", "--config", str(tmp_path / "c.yaml"), "--out"]
    out, ref = tmp_path / "stopped", tmp_path / "whole"
    p = subprocess.Popen([*cmd, str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    while not (out / "progress.json").exists() and p.poll() is None:  # the first step is done
        time.sleep(0.02)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=300)
    assert p.returncode == 143, err
    progress = json.loads((out / "progress.json").read_text())
    assert progress["status"] == "stopped" and "on SIGTERM" in progress["reason"]
    assert sorted(f.name for f in out.iterdir()) == ["checkpoint.npz", "progress.json"]
    assert "goes on from" in err
    again = subprocess.run([*cmd, str(out)], capture_output=True, text=True)
    assert again.returncode == 0 and "going on from" in again.stderr, again.stderr
    assert not (out / "progress.json").exists()
    whole = subprocess.run([*cmd, str(ref)], capture_output=True, text=True)
    assert whole.returncode == 0, whole.stderr
    a, b = (json.loads((d / "summary.json").read_text()) for d in (out, ref))
    assert a.pop("wall_time_s") > 0 and b.pop("wall_time_s") > 0 and a == b and a["steps"] >= 4
    for name in ("depth.csv", "worn.csv", "worn.prw"):
        a, b = ((d / name).read_text().splitlines() for d in (out, ref))
        dated = [i for i, line in enumerate(a) if "Creation Date" in line]  # the .prw's header says when
        assert [x for i, x in enumerate(a) if i not in dated] == [x for i, x in enumerate(b) if i not in dated], name
    ea, eb = (pd.read_parquet(d / "evolution.parquet").drop(columns="wall_time_s") for d in (out, ref))
    pd.testing.assert_frame_equal(ea, eb, check_exact=True)


def test_the_cli_says_when_a_loop_ended_short_of_its_mileage(tmp_path, repo):
    cfg = yaml.safe_load((repo / "config" / "test.yaml").read_text())
    cfg["wear"].update(threshold_mm=0.02, max_steps=1)
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    r = subprocess.run(
        [sys.executable, "-m", "wpfts.cli", "wear", "--config", str(tmp_path / "c.yaml"), "--out", str(tmp_path / "w")],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1 and "NOT the configured mileage: max_steps at" in r.stdout, r.stdout + r.stderr
    doc = json.loads((tmp_path / "w" / "summary.json").read_text())
    assert doc["status"] == "max_steps" and doc["total_km"] == 1500.0 and doc["km"][-1] < 1500.0


def test_the_comparison_gives_each_loops_wear_rates_over_its_mileage():
    """Fig. 14's table: the tread and flange rates of the states, each weighed by the mileage its step ran
    (the last state ran none), by hand."""
    s = {**DONE, "tread_rate_mm_per_10000km": [1.0, 3.0, 99.0], "flange_rate_mm_per_10000km": [0.0, None, 5.0]}
    row = comparison_row(s, "baseline", 1500.0)
    assert row["tread_rate_mm_per_10000km_mean"] == pytest.approx((1.0 * 700 + 3.0 * 800) / 1500)
    assert row["flange_rate_mm_per_10000km_mean"] == 0.0  # the state without a value does not count
    assert comparison_row(DONE, "baseline", 1500.0)["tread_rate_mm_per_10000km_mean"] is None
