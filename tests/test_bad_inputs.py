"""Bad input refused when the workflow starts: the message names the culprit, no job runs, and an earlier
results tree under the same run.name is byte for byte unchanged (issue: nothing stale, nothing lost)."""

import hashlib
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from _testcfg import changed_config

from wpfts.profiles import s1002, write_profile

pytestmark = pytest.mark.pipeline

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
RES = REPO / "src" / "wpfts" / "resources"


def _tree(root: Path) -> dict:
    return {
        str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
        if p.is_file()
    }


def _earlier_results(wd: Path) -> Path:
    """A results tree of an earlier run named 'test' (files a failing job would have removed first)."""
    res = wd / "results" / "test"
    for rel, text in (
        ("objectives/table.csv", "sid,wt\n-1,1.0\n"),
        ("track/irregularities.h5", "earlier"),
        ("profiles/baseline.csv", "earlier"),
        ("report.html", "<html>earlier</html>"),
    ):
        (res / rel).parent.mkdir(parents=True, exist_ok=True)
        (res / rel).write_text(text)
    return wd / "results"


def _file(wd, name, text):
    f = wd / name
    f.write_text(text)
    return str(f)


def _irregularities(wd, name, scale=1.0, length=2000.0, drop=None):
    s = np.arange(0.0, length, 0.25)
    cols = {
        "s_m": s,
        **{
            c: scale * 0.5 * np.sin(s / (7.0 + k))
            for k, c in enumerate(("y_left_mm", "y_right_mm", "z_left_mm", "z_right_mm"))
        },
    }
    if drop:
        cols.pop(drop)
    rows = [",".join(cols)] + [",".join(f"{cols[c][i]:.6g}" for c in cols) for i in range(s.size)]
    return _file(wd, name, "\n".join(rows) + "\n")


def _baseline_shifted(wd):
    p = s1002(1e-4)
    f = wd / "lifted.csv"
    write_profile(type(p)(p.y, p.z + 1e-3, p.name, "S1002 lifted by 1 mm"), f)  # z(0) = 1 mm: RSFT refuses
    return str(f)


def _baseline_metres(wd):
    p = s1002(1e-3)
    return _file(wd, "metres.csv", "y_mm,z_mm\n" + "\n".join(f"{a * 1e-3},{b * 1e-3}" for a, b in zip(p.y_mm, p.z_mm)))


def _rail_metres(wd):
    from wpfts.profiles.rails import rail_profile

    r = rail_profile("60E2", step_mm=0.5).profile
    return _file(
        wd,
        "metres.csv",
        "# kind: rail\ny_mm,z_mm\n" + "\n".join(f"{a * 1e-3},{b * 1e-3}" for a, b in zip(r.y_mm, r.z_mm)),
    )


def _oor(wd, name, scale):
    th = np.arange(0, 360, 10.0)
    return _file(
        wd,
        name,
        "theta_deg,right_mm,left_mm\n"
        + "\n".join(
            f"{t},{scale * 0.02 * np.sin(np.radians(3 * t))},{scale * 0.02 * np.cos(np.radians(2 * t))}" for t in th
        ),
    )


#: (config changes as a function of the work directory, a regular expression the message must match)
CASES = {
    "too_few_samples": (lambda wd: {"design.samples": 5}, r"5 samples; the surrogate .* needs at least 10"),
    "rail_name": (lambda wd: {"rail.profile": "UIC61"}, r"rail.profile: unknown rail profile 'UIC61'"),
    "rail_file_missing": (lambda wd: {"rail.profile": str(wd / "none.prr")}, r"none\.prr' does not exist"),
    "rail_in_metres": (lambda wd: {"rail.profile": _rail_metres(wd)}, r"metres\.csv.*spans .* is the file in metres"),
    "comparison_rail": (
        lambda wd: {"geometry.comparison_rails": ["60E1", "60E9"]},
        r"geometry.comparison_rails: unknown rail profile '60E9'",
    ),
    "vehicle_missing": (
        lambda wd: {"vehicle.parameters": str(wd / "none.yaml")},
        r"vehicle.parameters: vehicle parameter file '.*none\.yaml': cannot be read",
    ),
    "vehicle_empty": (
        lambda wd: {"vehicle.parameters": _file(wd, "empty.yaml", "")},
        r"empty\.yaml': the file is empty",
    ),
    "vehicle_group": (
        lambda wd: {"vehicle.parameters": _file(wd, "v.yaml", "carbody: {}\n")},
        r"v\.yaml': missing group",
    ),
    "irregularity_column": (
        lambda wd: {"track.irregularities.file": _irregularities(wd, "i.csv", drop="z_left_mm")},
        r"i\.csv': missing column\(s\) z_left_mm",
    ),
    "irregularity_metres": (
        lambda wd: {"track.irregularities.file": _irregularities(wd, "m.csv", scale=1e-3)},
        r"m\.csv'.* looks like it holds metres",
    ),
    "irregularity_short": (
        lambda wd: {"track.irregularities.file": _irregularities(wd, "s.csv", length=300.0)},
        r"s\.csv' covers 300 m, the track is",
    ),
    "track_curve_schema": (
        lambda wd: {
            "track.curves": [{"radius_m": -500, "transition_m": 100, "circular_m": 200, "superelevation_mm": 120}]
        },
        r"track\.curves\.0\.radius_m: -500 is less than",
    ),
    "track_cant_step": (
        lambda wd: {
            "track.curves": [{"radius_m": 5000, "transition_m": 0, "circular_m": 200, "superelevation_mm": 120}]
        },
        r"track: track curve .* cant without a transition",
    ),
    "baseline_not_transformable": (
        lambda wd: {"baseline.profile": _baseline_shifted(wd)},
        r"RSFT of sample 0.*z at the taping line is 1\.0+ mm",
    ),
    "baseline_metres": (lambda wd: {"baseline.profile": _baseline_metres(wd)}, r"metres\.csv'.*is the file in metres"),
    "baseline_family_range": (lambda wd: {"baseline.profile": "S1002-h27-e32.5-6.7"}, r"h = 27 is outside"),
    "weights_all_zero": (
        lambda wd: {"weights.cases": {"nothing": {"wt": 0, "CCI": 0}}},
        r"weights.cases.nothing: .*all weights are zero",
    ),
    "weights_w_and_wt": (
        lambda wd: {"weights.cases": {"both": {"w": 50, "wt": 50}}},
        r"weights.cases.both: .*do not weigh both",
    ),
    "weights_unknown": (
        lambda wd: {"weights.cases": {"typo": {"CC1": 50}}},
        r"weights.cases.typo: weight case: unknown objective\(s\) \['CC1'\]",
    ),
    "pareto_unknown": (lambda wd: {"weights.pareto": ["vcr", "speed"]}, r"weights.pareto: .*\('speed' unknown\)"),
    "run_name_parent": (lambda wd: {"run.name": ".."}, r"run.name '\.\.': must be a plain directory name"),
    "oor_metres": (
        lambda wd: {"rd.oor_file": _oor(wd, "oor_m.csv", 1e-3)},
        r"oor_m\.csv'.* looks like it holds metres",
    ),
    "wheelset_empty": (lambda wd: {"rd.wheelset_file": _file(wd, "ws.yaml", "")}, r"rd.wheelset_file: .*ws\.yaml'"),
    "flexible_track_missing": (lambda wd: {"rd.track_file": str(wd / "nope.yaml")}, r"rd.track_file: .*nope\.yaml'"),
}


def _config(wd, changes):
    f = wd / "bad.yaml"
    f.write_text(yaml.safe_dump(changed_config(changes), sort_keys=False))
    return f


@pytest.mark.parametrize("case", CASES)
def test_bad_input_stops_before_the_first_job(tmp_path, case):
    make, message = CASES[case]
    cfg = _config(tmp_path, make(tmp_path))
    results = _earlier_results(tmp_path)
    before = _tree(results)
    r = subprocess.run(
        [
            str(BIN / "snakemake"),
            "--snakefile",
            str(REPO / "Snakefile"),
            "--directory",
            str(tmp_path),
            "--cores",
            "1",
            "--configfile",
            str(cfg),
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    out = r.stdout + r.stderr
    assert r.returncode != 0, out
    assert re.search(message, out), out
    # no job was scheduled (Snakemake prints "rule NAME:" or "localrule NAME:" for each job it starts)
    assert "Select jobs to execute" not in out and not re.search(r"^\s*(local)?rule \w+:$", out, re.M), out
    assert _tree(results) == before
