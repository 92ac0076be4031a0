"""The Snakemake workflow end to end on config/test.yaml: lint, format, a run, reruns, bad input.

Each test works in its own temporary directory (``--directory``), so nothing is written into the repo.
"""

import contextlib
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pandas as pd
import pytest
import yaml
from _testcfg import changed_config, package_files_lock, session_lock, session_root

from wpfts.assess.stability import VCR_STEP_LIMIT
from wpfts.optimise.recommend import usable_samples
from wpfts.optimise.weights import scenario_objective, weighted_objective
from wpfts.profiles import s1002, write_profile
from wpfts.vehicle.step_limit import STEP_LIMIT

pytestmark = pytest.mark.pipeline

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
#: targets up to the contact geometry (profiles, summary, tables, conicity): for the rerun tests that do not
#: need the vehicle runs
GEOMETRY = ("results/test/profiles/summary.csv", "results/test/geometry/conicity.csv")
#: the design of the tests that run the geometry for themselves and count its jobs: three samples show which
#: jobs a change re-runs as ten do (the surrogate's ten are needed only by targets beyond the objective table)
FEW_SAMPLES = {"design.samples": 3}
#: the optimisation's jobs when the objective table changes (7 weight cases; the recommended profiles' own
#: jobs come after the checkpoint, so a dry run does not list them)
# wear_comparison takes the recommendations after the checkpoint, as the report does
OPTIMISATION = {
    "surrogates": 1,
    "recommend": 7,
    "recommendations": 1,
    "verification": 1,
    "pareto": 1,
    "report": 1,
    "wear_comparison": 1,
    "run_config": 1,
}


def smk(workdir, *args, check=True):
    """Snakemake in ``workdir`` as ``make run`` calls it (``python -m wpfts.launch``: its jobs through the fork
    server of wpfts.forkserver, where they run)."""
    where = ["--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir)]
    cmd = [sys.executable, "-m", "wpfts.launch", *where, *args]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=workdir)
    if check and r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    return r


def planned(workdir, config, *targets):
    """Rule -> number of jobs a dry run would execute ({} when there is nothing to do); default target all."""
    r = smk(workdir, "-n", *targets, "--configfile", str(config))  # targets before the (nargs=+) configfile
    out = r.stdout + r.stderr
    if "Nothing to be done" in out:
        return {}
    table = out.split("Job stats:", 1)[1]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M) if m.group(1) != "total"}


def write_config(workdir, **changes):
    cfg = changed_config(changes)
    f = Path(workdir) / f"config_{len(list(Path(workdir).glob('config_*.yaml')))}.yaml"
    f.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return f


#: the one lint the workflow keeps: its software environment is the project's .venv (``make``), not a conda
#: env or container per rule (the Snakefile imports wpfts when it is parsed, so the package must be installed
#: where snakemake runs anyway; a per-rule conda env was never tested and was removed)
ACCEPTED_LINTS = {"Specify a conda environment or container for each rule."}


def test_lint(tmp_path):
    r = smk(tmp_path, "--lint", check=False)
    out = r.stdout + r.stderr
    lints = set(re.findall(r"^\s+\* (.+?):$", out, re.M))
    assert lints <= ACCEPTED_LINTS, out
    assert r.returncode == 0 or lints, out


def test_snakefmt():
    r = subprocess.run(
        [str(BIN / "snakefmt"), "--check", "Snakefile", "rules"], cwd=REPO, capture_output=True, text=True
    )
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.parametrize("args", (["check", "."], ["format", "--check", "."]), ids=("ruff-lint", "ruff-format"))
def test_ruff(args):
    """The Python code passes ruff's lint and is ruff-formatted (settings in pyproject.toml)."""
    r = subprocess.run([str(BIN / "ruff"), *args], cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.fixture(autouse=True)
def package_files_held(request, tmp_path_factory):
    """A pipeline test holds the package's data files still: the tests that edit them in place for a
    moment (``edits_package_files``, TestDataFileEdits) wait for the others on the other pytest-xdist worker
    to end, and they for them (Snakemake, planning beside the edit, would see a changed input). A test that
    works in place on the shared test run holds it too, so that no copy is taken while its Snakemake has the
    directory locked (a dry run locks it as well)."""
    root = session_root(tmp_path_factory)
    editing = request.node.get_closest_marker("edits_package_files") is not None  # holds it (TestDataFileEdits)
    in_place = "test_run" in request.fixturenames and not request.node.get_closest_marker("copies_the_test_run")
    with contextlib.nullcontext() if editing else package_files_lock(root):
        with session_lock(root, "test_run_in_place") if in_place else contextlib.nullcontext():
            yield


def copy_test_run(wd: Path, dst: Path, **copytree):
    """A copy of the shared test run ``wd`` (its mtimes kept), taken while no test works on it in place."""
    with session_lock(wd.parent, "test_run_in_place"):
        shutil.copytree(wd, dst, symlinks=True, **copytree)


@pytest.fixture(scope="module")
def test_run(tmp_path_factory):
    """config/test.yaml run once per test session, to completion, in a fresh directory: built by the first
    pytest-xdist worker that asks (the others wait for it), then shared. Tests work on it in place only in
    its own group (tests/conftest.py); the ``copies_the_test_run`` group copies it."""
    root = session_root(tmp_path_factory)
    wd, done = root / "test_run", root / "test_run.done"
    with session_lock(root, "test_run"):
        if not done.exists():
            shutil.rmtree(wd, ignore_errors=True)  # a build that failed on another worker
            wd.mkdir()
            shutil.copy(REPO / "config" / "test.yaml", wd / "test.yaml")
            with package_files_lock(root):
                smk(wd, "--cores", "2", "--configfile", str(wd / "test.yaml"))
            done.touch()
    return wd, wd / "test.yaml"


def test_evaluate_gives_the_workflows_numbers(test_run):
    """``wpfts evaluate`` of the baseline's profile file on the run's config gives the objective table's
    numbers bit for bit: the same models, the run's channels at the file's precision, the distribution as
    the CCI job reads it from its CSV, integration times that do not depend on the chunks, and wheelset and
    rail modes computed with one BLAS thread whatever the process has (Snakemake's job has one, the CLI the
    machine's; the wheelset's canonical basis on two threads had put RD 7e-16 apart)."""
    wd, cfg = test_run
    res = wd / "results" / "test"
    out = wd / "evaluate_baseline.json"
    r = subprocess.run(
        [str(BIN / "wpfts"), "evaluate", "--wheel", str(res / "profiles" / "baseline.csv"), "--config", str(cfg),
         "--out", str(out), "--check-vcr"],
        capture_output=True, text=True, cwd=wd,
    )  # fmt: skip
    assert r.returncode == 0, r.stdout + r.stderr
    got = json.loads(out.read_text())["objectives"]
    row = pd.read_parquet(res / "objectives" / "table.parquet").set_index("sid").loc[-1]
    differ = {k: (got[k], float(row[k])) for k in got if got[k] != float(row[k])}
    assert not differ, differ


def test_run_outputs(test_run):
    wd, cfg = test_run
    res = wd / "results" / "test"
    design = pd.read_csv(res / "design.csv", comment="#")
    assert list(design.columns) == ["sid", "alpha1", "alpha2"] and len(design) == 10
    summary = pd.read_csv(res / "profiles" / "summary.csv", comment="#")
    assert list(summary.sid) == list(range(-1, 10))
    assert summary.loc[0, "Sd_mm"] == pytest.approx(32.5, abs=1e-4)
    for sid in range(10):
        assert (res / "profiles" / f"s{sid}.csv").is_file()
    for f in ("summary.csv", "summary.parquet", "overlay.png", "rsft_steps.png"):
        assert (res / "profiles" / f).stat().st_size > 0
    assert not list(res.rglob("*.part*")), "a temporary file was left behind"
    for f in (
        "conicity.csv",
        "conicity_curves.parquet",
        "conicity.png",
        "contact_lines_baseline.png",
        "rail_comparison.csv",
        "rail_comparison.png",
        "baseline.h5",
        "s0.h5",
        "cci_baseline.png",
    ):
        assert (res / "geometry" / f).stat().st_size > 0
    for f in ("irregularities.h5", "irregularities.png", "layout.csv", "layout.png"):
        assert (res / "track" / f).stat().st_size > 0
    con = pd.read_csv(res / "geometry" / "conicity.csv", comment="#")
    assert list(con.pid) == ["baseline"] + [f"s{i}" for i in range(10)] and con.conicity_3mm.notna().all()
    assert (con.CCI_gauss_per_mm > 0).all()
    for rule in (
        "design",
        "baseline_profile",
        "profile_summary",
        "rsft_figure",
        "conicity_summary",
        "rail_comparison",
        "track",
    ):
        assert (wd / "logs" / "test" / f"{rule}.log").is_file()
        assert (wd / "benchmarks" / "test" / f"{rule}.tsv").is_file()
    # the jobs went through the fork server (wpfts.launch), none declined, and a job's log gives its own CPU
    # time and memory (the benchmark file's are the hand-over process's: about 0.1 s and 25 MB)
    assert "declined" not in (wd / ".snakemake" / "fork-server.log").read_text()
    track = next((wd / "logs" / "test").glob("track_run*/baseline.log")).read_text()
    cpu, rss = map(float, re.search(r"job resources: ([\d.]+) s CPU, ([\d.]+) MB peak", track).groups())
    assert cpu > 0.3 and rss > 50.0, (cpu, rss)
    table = pd.read_parquet(res / "objectives" / "table.parquet")
    assert list(table.sid) == list(range(-1, 10)) and (table.status == "ok").all()
    for c in ("wt", "wf", "fsu", "Q", "H", "fde", "eta", "vcr", "Nmv", "CCI", "RD"):
        assert table[c].notna().all(), c
    assert (table.RD > 0).all() and (table.rd_status == "ok").all()
    # the step guard (wpfts.vehicle.step_guard): every track run and deceleration run the table took is inside
    # the creep forces' step limit, at vehicle.dt_s or a halving of it; a refined one's log says why
    base = yaml.safe_load(cfg.read_text())["vehicle"]["dt_s"]
    for dt, p999, rule, limit in (
        ("run_dt_s", "creep_step_p999", "track_run", STEP_LIMIT),
        ("vcr_run_dt_s", "vcr_creep_step_p999", "critical_speed", VCR_STEP_LIMIT),
    ):
        assert (table[p999] < limit).all() and table[dt].isin([base / 2**k for k in range(4)]).all(), rule
        for sid in table.sid[table[dt] < base]:
            pid = "baseline" if sid == -1 else f"s{sid}"
            assert "again at" in (wd / "logs" / "test" / rule / f"{pid}.log").read_text(), (rule, pid)
    # the deceleration starts at the linear critical speed + 30 km/h where that is sure, at most at v0 (340 km/h
    # here), and at v0 for every run that ends in a car-body mode (critical_speed.start_margin_kmh)
    assert (table.vcr_start_kmh <= 340.0).all() and (table.vcr_start_kmh < 340.0).any()
    assert (table.vcr_start_kmh[table.vcr_status == "found_carbody"] == 340.0).all()
    # the test config starts the deceleration at 340 km/h: a profile stable there is reported as ">= 340"
    assert table.vcr_status.isin(["found", "found_carbody", "stable_at_v0"]).all()
    assert table.vcr_status.str.startswith("found").any()
    assert (table.vcr[table.vcr_status == "stable_at_v0"] == 340.0).all() and (table.Q > 0.9 * table.Q0).all()
    found = table.vcr_status.str.startswith("found")
    assert table.vcr_mode[found].isin(["bogie", "carbody"]).all() and (table.vcr_freq_Hz[found] > 0).all()
    base = table[table.sid == -1].iloc[0]  # the baseline's v_cr is checked at constant speed (v_cr ± 5 km/h)
    assert base.vcr_status != "found" or base.vcr_confirmed in (True, False)
    # the optimisation: every case (those weighing RD too) recommends, and every recommendation is verified
    ver = pd.read_parquet(res / "optimisation" / "verification.parquet")
    recs = pd.read_csv(res / "optimisation" / "recommendations.csv", comment="#")
    assert len(recs) >= 4 and sorted(ver.rid) == sorted(recs.rid) and (ver.status == "ok").all()
    assert {"all_equal", "oor", "oor_shape_stability", "stability_safety"} <= set(recs.case)
    assert ver.RD.notna().all()
    html = (res / "report.html").read_text()
    assert "Baseline and recommended profiles" in html and html.count("data:image/png;base64") >= 8
    # provenance: version, commit, the run's configuration (its hash, a link to the copy beside the page)
    from wpfts import __version__

    cfg_copy = (res / "config.yaml").read_text()
    assert f"wpfts {__version__}, commit " in html and "<a href='config.yaml'>" in html
    assert yaml.safe_load(cfg_copy)["run"]["name"] == "test"
    # one configuration path: the CLI's wpfts.config.load of the same file gives what the workflow saw
    from wpfts.config import load

    assert yaml.safe_load(cfg_copy) == load(cfg)
    import hashlib

    assert hashlib.sha256(cfg_copy.encode()).hexdigest() in html
    # units as in the main table (kN, kJ), never raw SI in the per-case tables
    assert "Q [kN]" in html and "predicted wt [kJ]" in html
    assert "Long-term wear of the baseline and the recommendations" in html  # the paper's Fig. 14 comparison
    # every recommendation on a design bound is flagged
    b = yaml.safe_load(cfg.read_text())["design"]["bounds"]
    edge = [
        r.rid
        for r in ver.itertuples()
        if any(abs(getattr(r, k) - v) <= 1e-3 * (b[k][1] - b[k][0]) for k in ("alpha1", "alpha2") for v in b[k])
    ]
    assert ("On a design bound" in html) == bool(edge)
    for rid in edge:
        assert rid in html.split("On a design bound", 1)[1].split("</p>", 1)[0]
    assert (res / "objectives" / "table.csv").stat().st_size > 0
    for sub, f in (
        ("track", "baseline.png"),
        ("track", "s0_ydist.csv"),
        ("cci", "s1.png"),
        ("stability", "s2.png"),
        ("rd", "s3.png"),
        ("rd", "baseline_oor.csv"),
    ):
        assert (res / "objectives" / sub / f).stat().st_size > 0
    for pid in ("baseline", "s0"):
        assert (wd / "results" / "test" / "runs" / f"{pid}.png").is_file()
        with h5py.File(wd / "results" / "test" / "runs" / f"{pid}.h5", "r") as f:
            assert f.attrs["status"] == "ok"
            assert f["contact/Q"].shape[1:] == (4, 2, 2)


CHROMIUM, CHROMEDRIVER = Path("/usr/bin/chromium"), Path("/usr/bin/chromedriver")


def test_report_in_a_headless_browser(test_run):
    """report.html in real headless Chromium: no console errors, every figure decoded, the tables there."""
    if not (CHROMIUM.is_file() and CHROMEDRIVER.is_file()):
        pytest.skip("no Chromium here: install Debian's chromium and chromium-driver (.ci/run does) to run this test")
    webdriver = pytest.importorskip(
        "selenium.webdriver", reason="selenium is in the test extras: pip install -e '.[test]'"
    )
    from selenium.webdriver.chrome.service import Service

    wd, _ = test_run
    opts = webdriver.ChromeOptions()
    opts.binary_location = str(CHROMIUM)
    for a in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        f"--user-data-dir={wd / 'chromium-profile'}",
    ):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=opts)
    try:
        driver.get((wd / "results" / "test" / "report.html").resolve().as_uri())
        images = driver.execute_script(
            "return Array.from(document.images).map(i => [i.complete, i.naturalWidth, i.naturalHeight]);"
        )
        tables = driver.execute_script("return document.querySelectorAll('table.t').length;")
        title = driver.title
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    finally:
        driver.quit()
    assert title == "WPFTS-open report"
    assert len(images) >= 8 and all(ok and w > 0 and h > 0 for ok, w, h in images), images
    assert tables >= 3
    assert errors == [], errors


def test_snakemake_report(test_run):
    # `snakemake --report` (make report): the figures marked for the report, with their captions, in one zip
    wd, cfg = test_run
    out = wd / "snakemake-report.zip"
    smk(wd, "--report", str(out), "--configfile", str(cfg))
    import zipfile

    z = zipfile.ZipFile(out)
    names = [Path(n).name for n in z.namelist()]
    # per profile its track-run, CCI, critical-speed and RD figures; the cases, the Pareto front, conicity
    assert names.count("baseline.png") == 5 and names.count("s0.png") == 4  # the baseline also has its wear figure
    for f in ("pareto.png", "all_equal.png", "oor.png", "conicity.png", "recommended_profiles.png", "report.html"):
        assert f in names, f
    assert "RD (rigid" in z.read("snakemake-report/report.html").decode()  # the category (JSON-escaped dash)


@pytest.mark.copies_the_test_run
def test_a_job_runs_again_by_hand_from_its_record(test_run, tmp_path):
    """Every job of the run left its call beside its log (scripts/_helpers.py); a rule's script run by hand on
    that record (``python scripts/recommend.py logs/test/recommend/all_equal.job.json``) writes the job's
    output again, the same, and logs to the terminal; without a record it says how it is called."""
    wd, _ = test_run
    copy_test_run(wd, tmp_path, dirs_exist_ok=True)
    logs = list((tmp_path / "logs" / "test").rglob("*.log"))
    assert logs and [p for p in logs if not p.with_suffix(".job.json").is_file()] == []
    out = tmp_path / "results" / "test" / "optimisation" / "all_equal.json"
    before = out.read_text()
    out.unlink()
    script = str(REPO / "scripts" / "recommend.py")
    r = subprocess.run(
        [sys.executable, script, "logs/test/recommend/all_equal.job.json"], cwd=tmp_path, capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    assert out.read_text() == before and "case all_equal" in r.stderr
    r = subprocess.run([sys.executable, script], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0 and "usage: python" in r.stderr and ".job.json" in r.stderr


def test_a_jobs_logged_start_is_the_time_since_its_process_began():
    """The "process start and imports" each job logs (scripts/_helpers.py ``process_age_s``): a process that
    sleeps 0.3 s before asking is between 0.3 s and the wall time its parent saw old (the clock ticks'
    0.01 s beside). psutil's ``create_time()`` is off by the boot time's fraction of a second, which had added
    up to 1 s to every job's start."""
    import time

    code = f"import sys, time; time.sleep(0.3); sys.path.insert(0, {str(REPO / 'scripts')!r})\n"
    code += "import _helpers; print(_helpers.process_age_s())"
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    assert r.returncode == 0, r.stderr
    age = float(r.stdout)
    assert 0.3 - 0.01 <= age <= wall + 0.01, (age, wall)


def test_second_dry_run_has_nothing_to_do(test_run):
    wd, cfg = test_run
    assert planned(wd, cfg) == {}


def test_rail_change_reruns_geometry_only(test_run):
    wd, _ = test_run
    cfg = write_config(wd, **{"rail.cant": "1:20"})
    jobs = planned(wd, cfg)
    assert jobs.get("contact_table") == 11 and jobs.get("track_run") == 11 and jobs.get("rd") == 11
    assert "profile" not in jobs and "design" not in jobs and "track" not in jobs


def test_track_change_reruns_track_and_runs_only(test_run):
    wd, _ = test_run
    cfg = write_config(wd, **{"seeds.irregularities": 8})
    # the optimisation re-runs on the new objectives (the recommended profiles' runs after its checkpoint)
    assert planned(wd, cfg) == {
        "track": 1,
        "track_run": 11,
        "track_objectives": 11,
        "objective_table": 1,
        **OPTIMISATION,
        "all": 1,
    }


def test_critical_speed_change_reruns_no_track_run(test_run):
    wd, _ = test_run
    cfg = write_config(wd, **{"critical_speed.accel": -0.2})
    assert planned(wd, cfg) == {"critical_speed": 11, "objective_table": 1, **OPTIMISATION, "all": 1}


def test_rd_change_reruns_the_rigid_flexible_runs_only(test_run):
    wd, _ = test_run
    cfg = write_config(wd, **{"rd.revolutions": 2})
    assert planned(wd, cfg) == {"rd": 11, "objective_table": 1, **OPTIMISATION, "all": 1}


def test_objective_option_reruns_post_processing_only(test_run):
    wd, _ = test_run
    cfg = write_config(wd, **{"objectives.wear_include_spin": True})
    assert planned(wd, cfg) == {"track_objectives": 11, "objective_table": 1, **OPTIMISATION, "all": 1}


def test_weight_change_reruns_no_sample_simulation(test_run):
    # only the optimisation of the changed case (and, after the checkpoint, a recommendation that moved)
    wd, _ = test_run
    cfg = write_config(wd, **{"weights.cases.total_wear": {"w": 100, "fde": 10}})
    assert planned(wd, cfg) == {
        "recommend": 1,
        "recommendations": 1,
        "verification": 1,
        "pareto": 1,
        "report": 1,
        "wear_comparison": 1,
        "run_config": 1,
        "all": 1,
    }


@pytest.mark.copies_the_test_run
def test_a_stability_margin_reruns_no_simulation_and_holds_vcr_to_it(test_run, tmp_path):
    """profiles.vcr_margin on a finished run: no simulation re-runs; the objective table holds every profile's
    v_cr to margin × speed (feasible = as before and v_cr at or above the limit)."""
    wd, _ = test_run
    copy_test_run(wd, tmp_path, dirs_exist_ok=True)
    table = tmp_path / "results" / "test" / "objectives" / "table.parquet"
    before = pd.read_parquet(table).set_index("sid")
    speed = changed_config({})["vehicle"]["speed_kmh"]
    margin = max(1.0, float(before.vcr.median()) / speed)
    cfg = write_config(tmp_path, **{"profiles.vcr_margin": margin})
    jobs = planned(tmp_path, cfg)
    assert "objective_table" in jobs and not SIMULATIONS & set(jobs), jobs
    smk(tmp_path, str(table.relative_to(tmp_path)), "--cores", "1", "--configfile", str(cfg))
    t = pd.read_parquet(table).set_index("sid")
    limit = margin * speed
    assert (t.vcr_limit == limit).all() and np.allclose(t.vcr_reserve, t.vcr - limit, rtol=0, atol=1e-9)
    assert (t.feasible == (before.feasible & (t.vcr >= limit))).all()


def test_configfile_replaces_the_weight_cases_whole(test_run):
    """A config naming one weight case runs that one, not the seven it would inherit by Snakemake's merge."""
    wd, _ = test_run
    cfg = yaml.safe_load((REPO / "config" / "test.yaml").read_text())
    cfg["weights"]["cases"] = {"wear_only": {"w": 100}}
    f = wd / "one_case.yaml"
    f.write_text(yaml.safe_dump(cfg, sort_keys=False))
    jobs = planned(wd, f)
    assert jobs.get("recommend") == 1 and "track_run" not in jobs  # the new case alone, not the seven
    r = smk(wd, "-n", "--configfile", str(f))
    assert "wear_only.json" in r.stdout + r.stderr and "all_equal.json" not in r.stdout + r.stderr


def _planned_after_edit(wd, cfg, path):
    """The dry-run jobs after an in-place edit of `path` (a blank line appended: new content, same data),
    the file's bytes restored afterwards. Snakemake compares checksums, so a touch alone would not count."""
    original = path.read_bytes()
    try:
        path.write_bytes(original + b"\n")
        return planned(wd, cfg)
    finally:
        path.write_bytes(original)


@pytest.fixture(scope="class")
def package_files_alone(tmp_path_factory):
    """The package-files lock held exclusively for a class's tests (TestDataFileEdits)."""
    with package_files_lock(session_root(tmp_path_factory), exclusive=True):
        yield


@pytest.mark.edits_package_files
@pytest.mark.usefixtures("package_files_alone")
class TestDataFileEdits:
    """The package's data files edited in place, one at a time, for a dry run each: no other pipeline test
    runs meanwhile (the package-files lock held exclusively for the class, once, not per case: a case waits
    for the other worker's running test to end)."""

    @pytest.mark.parametrize(
        "key,rules",
        [
            ("vehicle", {"track_run", "track_objectives", "critical_speed", "rd"}),
            ("wheelset", {"rd"}),
            ("flexible_track", {"rd"}),
            ("oor", {"rd"}),
        ],
    )
    def test_data_file_edit_reruns_its_rules(self, test_run, key, rules):
        """Each data file a job reads is an input of its rules: editing it re-runs exactly those (on every profile)
        and what follows from their results, never the profiles, the geometry or the track."""
        from wpfts.flexible.oor import DEFAULT_FILE as OOR
        from wpfts.flexible.track import DEFAULT_FILE as TRACK
        from wpfts.flexible.wheelset import DEFAULT_FILE as WHEELSET
        from wpfts.vehicle.parameters import DEFAULT_FILE as VEHICLE

        path = {"vehicle": VEHICLE, "wheelset": WHEELSET, "flexible_track": TRACK, "oor": OOR}[key]
        wd, cfg = test_run
        jobs = _planned_after_edit(wd, cfg, Path(path))
        sims = {"track_run", "track_objectives", "critical_speed", "rd", "contact_table", "profile", "track"}
        assert {r for r in sims if r in jobs} == rules, jobs
        assert all(jobs[r] == 11 for r in rules) and jobs.get("objective_table") == 1


def test_rail_file_edit_reruns_the_geometry(tmp_path, data_dir):
    rail = tmp_path / "my_rail.prr"
    shutil.copy(data_dir / "MBench_UIC60_v3.prr", rail)
    cfg = write_config(tmp_path, **{"rail.profile": str(rail), **FEW_SAMPLES})
    smk(tmp_path, "--cores", "2", *GEOMETRY, "--configfile", str(cfg))
    assert planned(tmp_path, cfg, *GEOMETRY) == {}
    rail.write_text(rail.read_text() + "! edited\n")  # a comment line: new content, the same rail
    jobs = planned(tmp_path, cfg, *GEOMETRY)
    assert jobs.get("contact_table") == 4 and "profile" not in jobs and "baseline_profile" not in jobs


@pytest.mark.copies_the_test_run
def test_run_files_and_figures_not_kept_change_no_objective(test_run, tmp_path):
    """vehicle.keep_runs none with report.profile_figures baseline: no run file is written (each run's
    objectives are computed in its own job, rule track_run_objectives), no sample has its figures, and the
    objective table is the same, value for value, as with every run file written, read back and every figure
    drawn (the fixture's); the default keeps the baseline's (and the recommendations') runs and figures only."""
    wd, _ = test_run
    table = "results/test/objectives/table.csv"
    every = planned(tmp_path, write_config(tmp_path), table)
    assert every["track_run"] == every["track_objectives"] == 11
    in_one_job = {"track_run": 1, "track_objectives": 1}
    assert planned(tmp_path, write_config(tmp_path, **{"vehicle.keep_runs": "baseline"}), table) == {
        **every,
        **in_one_job,
        "track_run_objectives": 10,
    }
    default = {"vehicle.keep_runs": "baseline", "report.profile_figures": "baseline"}
    nofig = {"track_run_objectives_nofig": 10, "critical_speed_nofig": 10, "rd_nofig": 10}
    assert planned(tmp_path, write_config(tmp_path, **default), table) == {
        **every,
        **in_one_job,
        **nofig,
        "critical_speed": 1,
        "rd": 1,
    }
    # three of the fixture's samples (its design rows, same sids) and the baseline: a row depends only on its
    # own profile, so the rows must equal the fixture's, at a third of a whole test run's cost. The design is
    # the fixture's own Latin hypercube at full precision (design.csv keeps 10 digits, as every CSV table)
    from wpfts.optimise.design import latin_hypercube_design

    base = changed_config({})
    design = latin_hypercube_design(base["design"]["samples"], base["design"]["bounds"], base["seeds"]["design"])
    design.head(3).to_csv(tmp_path / "three.csv", index=False)
    changes = {
        "vehicle.keep_runs": "none",
        "report.profile_figures": "baseline",
        "design.file": str(tmp_path / "three.csv"),
    }
    smk(tmp_path, "--cores", "2", table, "--configfile", str(write_config(tmp_path, **changes)))
    res = tmp_path / "results" / "test"
    assert not list((res / "runs").glob("*.h5"))
    for sub in ("runs", "objectives/track", "objectives/cci", "objectives/stability", "objectives/rd"):
        assert sorted(f.name for f in (res / sub).glob("*.png")) == ["baseline.png"], sub
    ta, tb = (pd.read_csv(d / "results" / "test" / "objectives" / "table.csv", comment="#") for d in (wd, tmp_path))
    ta = ta[ta.sid.isin(tb.sid)].reset_index(drop=True)
    assert list(tb.sid) == [-1, 0, 1, 2]
    wall = [c for c in ta.columns if "wall_time" in c]
    pd.testing.assert_frame_equal(ta.drop(columns=wall), tb.drop(columns=wall), check_exact=True)


#: the rules that simulate (a re-run of post-processing alone starts none of them)
SIMULATIONS = {
    *("baseline_profile", "design", "profile", "track", "contact_table", "wear"),
    *(f"{r}{v}" for r in ("track_run", "track_run_objectives", "critical_speed", "rd") for v in ("", "_nofig")),
}

#: two scenarios over the test config: the base's own operating point, and 60E1 wet
SCENARIOS = {"dry": {"weight": 3}, "wet_60E1": {"weight": 1, "rail": {"profile": "60E1"}, "contact": {"mu": 0.2}}}
#: the jobs of one scenario's 11 profiles (10 samples and the baseline) that read what it overrides
SCENARIO_JOBS = ("contact_table_scenario", "track_run_objectives_scenario", "critical_speed_scenario", "rd_scenario")


@pytest.mark.copies_the_test_run
def test_scenarios_run_each_profile_in_each_and_aggregate(test_run, tmp_path):
    """config scenarios on the fixture's run: a scenario without overrides is the base's (no job of its own);
    the other runs every profile's jobs once (under results/test/scenarios/wet_60E1/); the objective table
    keeps each scenario's values (the base's bit for bit), the weighted mean (what the optimisation sees) and
    the worst case with its scenario; the recommendation is simulated in both, and `wpfts evaluate` in the same
    scenarios gives the table's numbers bit for bit. A weight change re-runs no
    simulation; a new scenario (a speed) runs only its jobs that read the speed; one scenario's new μ re-runs
    only that scenario's jobs that read μ."""
    wd, _ = test_run
    copy_test_run(wd, tmp_path, dirs_exist_ok=True)
    table = "results/test/objectives/table.parquet"
    one_case = {"weights.cases": {"all_equal": changed_config({})["weights"]["cases"]["all_equal"]}}
    per_scenario = {"wear.profiles": "none", "weights.scenario_objective": "per_scenario"}
    cfg = write_config(tmp_path, scenarios=SCENARIOS, **one_case, **per_scenario)
    assert planned(tmp_path, cfg, table) == {**{r: 11 for r in SCENARIO_JOBS}, "objective_table": 1}
    smk(tmp_path, "--cores", "2", "--configfile", str(cfg))
    res = tmp_path / "results" / "test"
    assert (res / "scenarios" / "wet_60E1" / "geometry" / "s3.h5").is_file()
    assert not (res / "scenarios" / "dry").exists()
    base = pd.read_parquet(wd / "results" / "test" / "objectives" / "table.parquet").set_index("sid")
    t = pd.read_parquet(tmp_path / table).set_index("sid")
    assert (t.status == "ok").all() and not (t.feasible & ~base.feasible).any()
    for c in ("wt", "wf", "fsu", "Q", "H", "fde", "eta", "vcr", "Nmv", "CCI", "RD"):
        dry, wet = t[f"{c}@dry"], t[f"{c}@wet_60E1"]
        pd.testing.assert_series_equal(dry, base[c], check_names=False, check_exact=True)
        assert (wet != dry).any(), c
        pd.testing.assert_series_equal(t[c], (3 * dry + wet) / 4, check_names=False, rtol=1e-12)
        worst = pd.concat([dry, wet], axis=1).max(axis=1) if c != "vcr" else pd.concat([dry, wet], axis=1).min(axis=1)
        pd.testing.assert_series_equal(t[f"{c}_worst"], worst, check_names=False, check_exact=True)
        named = t[f"{c}_worst_scenario"]
        assert ((named == "all alike") == (dry == wet)).all(), c
        assert ((named == "dry") == ((t[f"{c}_worst"] == dry) & (dry != wet))).all(), c
    ver = pd.read_parquet(res / "optimisation" / "verification.parquet")
    assert len(ver) >= 1 and ver["RD@wet_60E1"].notna().all() and ver["RD@dry"].notna().all()
    assert "Operating scenarios" in (res / "report.html").read_text()
    # the optimisation minimised the method's objective in each scenario, weighted (weights.scenario_objective);
    # the reference case its objective in the first scenario alone
    case = one_case["weights.cases"]["all_equal"]
    rec = json.loads((res / "optimisation" / "all_equal.json").read_text())
    o, _ = scenario_objective(usable_samples(t.reset_index()), case, [("dry", 3), ("wet_60E1", 1)], 0.0)
    np.testing.assert_allclose(rec["o_samples"], o, rtol=1e-12)
    ref = json.loads((res / "optimisation" / "reference" / "all_equal.json").read_text())
    o_ref, _ = weighted_objective(
        usable_samples(pd.read_parquet(res / "optimisation" / "reference" / "table.parquet")), case
    )
    np.testing.assert_allclose(ref["o_samples"], o_ref, rtol=1e-12)
    # wpfts evaluate with the same scenarios gives the table's numbers bit for bit, scenario by scenario and
    # the aggregate the optimisation saw
    out = tmp_path / "evaluate_scenarios.json"
    r = subprocess.run(
        [str(BIN / "wpfts"), "evaluate", "--wheel", str(res / "profiles" / "baseline.csv"), "--config", str(cfg),
         "--out", str(out), "--check-vcr"],
        capture_output=True, text=True, cwd=tmp_path,
    )  # fmt: skip
    assert r.returncode == 0, r.stdout + r.stderr
    d = json.loads(out.read_text())
    row = t.loc[-1]
    for name, doc in d["scenarios"].items():
        assert {k: v for k, v in doc["objectives"].items() if v != float(row[f"{k}@{name}"])} == {}, name
    assert {k: a["value"] for k, a in d["aggregates"].items() if a["value"] != float(row[k])} == {}
    reweighed = write_config(
        tmp_path, scenarios={**SCENARIOS, "dry": {"weight": 1}}, **one_case, **{"wear.profiles": "none"}
    )
    jobs = planned(tmp_path, reweighed)
    assert jobs.get("objective_table") == 1 and not any(
        r.endswith("_scenario") or r.startswith(("track", "rd", "critical")) for r in jobs
    ), jobs
    # the objective over the scenarios (here back to the default) re-runs the robust optimisation alone
    other = write_config(tmp_path, scenarios=SCENARIOS, **one_case, **{"wear.profiles": "none"})
    jobs = planned(tmp_path, other)
    assert jobs.get("recommend") == 1 and not {"objective_table", "recommend_reference"} & set(jobs), jobs
    assert not any(r.endswith("_scenario") or r.startswith(("track", "rd", "critical")) for r in jobs), jobs
    slow = {**SCENARIOS, "slow": {"weight": 1, "vehicle": {"speed_kmh": 180.0}}}
    cfg = write_config(tmp_path, scenarios=slow, **one_case, **{"wear.profiles": "none"})
    assert planned(tmp_path, cfg, table) == {
        "track_run_objectives_scenario": 11,
        "rd_scenario": 11,
        "objective_table": 1,
    }
    wetter = {**SCENARIOS, "wet_60E1": {**SCENARIOS["wet_60E1"], "contact": {"mu": 0.25}}}
    cfg = write_config(tmp_path, scenarios=wetter, **one_case, **{"wear.profiles": "none"})
    assert planned(tmp_path, cfg, table) == {**{r: 11 for r in SCENARIO_JOBS[1:]}, "objective_table": 1}


@pytest.mark.copies_the_test_run
def test_killed_run_resumes(test_run, tmp_path):
    """kill -9 of the whole pipeline at a random moment, then the documented `make resume` (python -m
    wpfts.resume): the objective table and the recommendations equal those of the uninterrupted run (the
    fixture's) value for value, exactly, but for the jobs' wall times. The run killed is the fixture's, copied
    with three samples' track runs and the critical speeds of three others removed: what is left to do then
    spans every kind of job after the geometry (runs, objectives, the tables, the optimisation, the
    recommended profiles' simulations and wear, the report) at about half the cost of a run from nothing."""
    import os
    import random
    import signal
    import time

    wd, cfg = test_run
    tmp_path = tmp_path / "run"
    copy_test_run(wd, tmp_path)  # mtimes kept: the copy is as complete as the fixture's run
    mine = tmp_path / "test.yaml"
    assert planned(tmp_path, mine) == {}
    res = tmp_path / "results" / "test"
    for pid in ("s0", "s4", "s8"):
        (res / "runs" / f"{pid}.h5").unlink()
    for pid in ("baseline", "s3", "s7"):
        (res / "objectives" / "stability" / f"{pid}.parquet").unlink()
    # the rest of the run takes 40-70 s on the CI's two cores: a kill within 5-35 s lands while jobs run
    delay = random.Random().uniform(5.0, 35.0)
    where = ["--snakefile", str(REPO / "Snakefile"), "--directory", str(tmp_path)]
    p = subprocess.Popen(
        [str(BIN / "snakemake"), *where, "--cores", "2", "--configfile", str(mine)],
        cwd=tmp_path,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    time.sleep(delay)
    killed = p.poll() is None
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except ProcessLookupError:  # a fast machine finished first: nothing left to kill, the resume has nothing to do
        killed = False
    p.wait()
    r = subprocess.run(
        [sys.executable, "-m", "wpfts.resume", *where, "--cores", "2", "--configfile", str(mine)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, f"killed after {delay:.0f} s (still running: {killed}):\n{r.stdout}\n{r.stderr}"
    for rel in ("objectives/table.csv", "optimisation/recommendations.csv", "optimisation/verification.csv"):
        a, b = wd / "results" / "test" / rel, tmp_path / "results" / "test" / rel
        if a.exists():
            ta, tb = (pd.read_csv(f, comment="#") for f in (a, b))
            wall = [c for c in ta.columns if "wall_time" in c]  # how long a job took: the one column that differs
            pd.testing.assert_frame_equal(
                ta.drop(columns=wall),
                tb.drop(columns=wall),
                check_exact=True,
                obj=f"{rel} after a kill at {delay:.0f} s",
            )
    assert not list((tmp_path / "results").rglob(".*.part*"))


def test_touch_without_change_reruns_nothing(test_run):
    wd, cfg = test_run
    (wd / "results" / "test" / "profiles" / "baseline.csv").touch()
    assert planned(wd, cfg) == {}


def test_baseline_content_change_reruns_profiles(tmp_path):
    base = tmp_path / "my_wheel.csv"
    write_profile(s1002(1e-4), base)
    cfg = write_config(tmp_path, **{"baseline.profile": str(base), **FEW_SAMPLES})
    smk(tmp_path, "--cores", "2", *GEOMETRY, "--configfile", str(cfg))
    assert planned(tmp_path, cfg, *GEOMETRY) == {}
    base.touch()  # same content, newer time: checksums say nothing changed
    assert planned(tmp_path, cfg, *GEOMETRY) == {}
    p = s1002(1e-4)
    changed = type(p)(p.y, p.z * 1.001, p.name, "test: S1002 heights scaled by 1.001")
    write_profile(changed, base)
    jobs = planned(tmp_path, cfg, *GEOMETRY)
    assert jobs.get("baseline_profile") == 1 and jobs.get("profile") == 3 and jobs.get("profile_summary") == 1
    assert jobs.get("contact_table") == 4 and "design" not in jobs


def test_measured_whl_baseline_to_the_objective_table(tmp_path):
    """A MiniProf wheel as the baseline (two samples): RSFT, geometry, every simulation, the objective table."""
    d = tmp_path / "design.csv"
    d.write_text("sid,alpha1,alpha2\n0,1.0,1.0\n1,0.97,1.01\n")
    whl = REPO / "tests" / "data" / "Car7216_0001r.whl"
    cfg = write_config(tmp_path, **{"baseline.profile": str(whl), "design.file": str(d)})
    smk(tmp_path, "--cores", "2", "results/test/objectives/table.csv", "--configfile", str(cfg))
    table = pd.read_csv(tmp_path / "results/test/objectives/table.csv", comment="#")
    assert list(table["sid"]) == [-1, 0, 1] and set(table["status"]) == {"ok"}
    assert table.loc[0, "Sd_mm"] == pytest.approx(33.06, abs=0.01)  # the measured wheel's own flange
    assert "doubled back" in (tmp_path / "logs/test/baseline_profile.log").read_text()


def test_one_design_row_reruns_one_sample(tmp_path):
    d = tmp_path / "design.csv"
    d.write_text("sid,alpha1,alpha2\n0,1.0,1.0\n1,0.96,0.99\n2,1.04,1.01\n")
    cfg = write_config(tmp_path, **{"design.file": str(d)})
    smk(tmp_path, "--cores", "2", *GEOMETRY, "--configfile", str(cfg))
    d.write_text("sid,alpha1,alpha2\n0,1.0,1.0\n1,0.97,0.99\n2,1.04,1.01\n")
    jobs = planned(tmp_path, cfg, *GEOMETRY)
    assert jobs.get("profile") == 1 and jobs.get("design") == 1 and "baseline_profile" not in jobs
    assert jobs.get("contact_table") == 1  # only the changed sample's geometry


def test_interrupted_run_continues(tmp_path):
    cfg = write_config(tmp_path, **FEW_SAMPLES)
    smk(
        tmp_path,
        "results/test/profiles/s0.csv",
        "results/test/profiles/s1.csv",
        "--cores",
        "1",
        "--configfile",
        str(cfg),
    )
    jobs = planned(tmp_path, cfg, *GEOMETRY)
    assert jobs.get("profile") == 1  # s2 only
    smk(tmp_path, "--cores", "2", *GEOMETRY, "--configfile", str(cfg))
    assert planned(tmp_path, cfg, *GEOMETRY) == {}


@pytest.mark.parametrize(
    "changes,message",
    [
        ({"design.samples": "many"}, r"'many' is not of type 'integer'"),
        ({"design.sample": 4}, r"'sample' was unexpected"),
        ({"design.bounds.alpha1": [1.05, 0.95]}, r"design.bounds.alpha1 = \[1.05, 0.95\]"),
        ({"rail.cant": "1/40"}, r"'1/40' does not match"),
        ({"baseline.profile": "S1003"}, r"unknown wheel profile 'S1003'"),
        ({"scenarios": {"wet": {"weight": 1, "contact": {"muu": 0.2}}}}, r"scenarios\.wet\.contact\.muu: not a key"),
        ({"scenarios": {"wet": {"weight": -1, "contact": {"mu": 0.2}}}}, r"scenarios\.wet\.weight: -1"),
        (
            {"scenarios": {"worn": {"weight": 1, "rail": {"profile": "no_such.ban"}}}},
            r"scenarios\.worn\.rail: .*no_such",
        ),
        ({"scenarios": {"worn": {"weight": 1, "rail": {"gauge_mm": 900}}}}, r"scenarios\.worn.*900"),
        ({"scenarios": {}}, r"scenarios: no scenario"),
    ],
)
def test_bad_config_is_named(tmp_path, changes, message):
    cfg = write_config(tmp_path, **changes)
    r = smk(tmp_path, "-n", "--configfile", str(cfg), check=False)
    assert r.returncode != 0
    assert re.search(message, r.stdout + r.stderr), r.stdout + r.stderr


def test_bad_input_files_are_named(tmp_path):
    d = tmp_path / "design.csv"
    d.write_text("sid,alpha1,alpha2\n0,1.0,1.0\n1,0.90,1.0\n")
    r = smk(tmp_path, "-n", "--configfile", str(write_config(tmp_path, **{"design.file": str(d)})), check=False)
    assert r.returncode != 0 and "sid=1 has alpha1 = 0.9 outside its bounds" in r.stdout + r.stderr
    w = tmp_path / "zigzag.csv"
    w.write_text("y_mm,z_mm\n-70,9\n-10,0.5\n-20,1\n0,0\n60,-2\n")
    r = smk(tmp_path, "-n", "--configfile", str(write_config(tmp_path, **{"baseline.profile": str(w)})), check=False)
    assert r.returncode != 0 and "zigzag.csv" in r.stdout + r.stderr and "not single-valued" in r.stdout + r.stderr


def test_weighing_the_long_term_wear_waits_for_every_sample_worn(tmp_path):
    """wear.profiles: all makes every sample's wear an input of the objective table, so a weight case can
    name it; a case that names it without all is refused when the workflow is parsed."""
    cases = {"keep_shape": {"CCI": 50, "wear_depth": 25, "reprofiling_km": 25}}
    jobs = planned(tmp_path, write_config(tmp_path, **{"wear.profiles": "all", "weights.cases": cases}))
    n = changed_config({})["design"]["samples"] + 1
    assert jobs["wear"] == n and jobs["objective_table"] == 1
    r = smk(tmp_path, "-n", "--configfile", str(write_config(tmp_path, **{"weights.cases": cases})), check=False)
    assert r.returncode != 0 and "weighs reprofiling_km, wear_depth" in r.stdout + r.stderr


#: the wear of the test case in six steps of about 0.6 s per profile (the test config's threshold gives one)
FINE_WEAR = {"wear.threshold_mm": 0.01}
WEAR_TARGET = "results/test/wear/comparison.csv"


def _worn_copy(test_run, dst):
    """The fixture's directory (results and Snakemake's records) copied to ``dst``, without the wear loops'
    checkpoints (their files, not outputs), so that every checkpoint written there is this copy's."""
    wd, _ = test_run
    copy_test_run(wd, dst)
    for f in dst.glob("results/test/wear/*/checkpoint.npz"):
        f.unlink()
    return dst


def _start(workdir, *args, module=None):
    """Snakemake (or ``python -m module``) in ``workdir`` in a process group of its own, output discarded."""
    where = ["--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir)]
    head = [sys.executable, "-m", module] if module else [str(BIN / "snakemake")]
    return subprocess.Popen(
        [*head, *where, *args],
        cwd=workdir,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )


def _first_checkpoint(workdir, p, newer_than=0.0, timeout=600.0):
    """The wear directory whose checkpoint is first written after ``newer_than`` (a time stamp) while ``p``
    runs, with its progress.json (written just after the checkpoint: an uncontended machine read the gap),
    polled every 10 ms; None if ``p`` ends first."""
    import time

    t0 = time.time()
    while p.poll() is None and time.time() - t0 < timeout:
        for f in workdir.glob("results/test/wear/*/checkpoint.npz"):
            try:
                if f.stat().st_mtime > newer_than and (f.parent / "progress.json").exists():
                    return f.parent
            except FileNotFoundError:  # renamed into place meanwhile
                continue
        time.sleep(0.01)
    return None


def _resume(workdir, cfg):
    where = ["--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir)]
    return subprocess.run(
        [sys.executable, "-m", "wpfts.resume", *where, "--cores", "2", WEAR_TARGET, "--configfile", str(cfg)],
        cwd=workdir,
        capture_output=True,
        text=True,
    )


def _same_wear(ref, run):
    """Every wear output of two runs equal, bit for bit but for the wall times and the .prw's date."""
    base = Path("results/test/wear")
    pids = sorted(d.name for d in (ref / base).iterdir() if d.is_dir())
    assert pids and pids == sorted(d.name for d in (run / base).iterdir() if d.is_dir())
    for pid in pids:
        a, b = ref / base / pid, run / base / pid
        sa, sb = (json.loads((d / "summary.json").read_text()) for d in (a, b))
        assert sa.pop("wall_time_s") >= 0 and sb.pop("wall_time_s") >= 0 and sa == sb, pid
        assert sa["status"] == "ok" and sa["steps"] >= 3, pid
        for name in ("depth.csv", "worn.csv"):
            assert (a / name).read_bytes() == (b / name).read_bytes(), f"{pid}/{name}"
        ea, eb = (pd.read_parquet(d / "evolution.parquet").drop(columns="wall_time_s") for d in (a, b))
        pd.testing.assert_frame_equal(ea, eb, check_exact=True, obj=f"{pid}/evolution.parquet")
        assert not (b / "progress.json").exists()
    ca, cb = (pd.read_csv(d / base / "comparison.csv", comment="#").drop(columns="wall_time_s") for d in (ref, run))
    pd.testing.assert_frame_equal(ca, cb, check_exact=True)
    return pids


@pytest.fixture(scope="module")
def fine_wear(test_run, tmp_path_factory):
    """The fixture's run with the wear loops in six steps, uninterrupted: the reference of the interrupted
    ones. The wear jobs enter the DAG behind the checkpoint `recommendations`, as in the default case."""
    ref = _worn_copy(test_run, tmp_path_factory.mktemp("fine") / "ref")
    cfg = write_config(ref.parent, **FINE_WEAR)
    with package_files_lock(session_root(tmp_path_factory)):
        jobs = planned(ref, cfg, WEAR_TARGET)  # the threshold is the wear's only: no other job
        assert set(jobs) == {"wear", "wear_comparison"} and jobs["wear"] >= 2
        smk(ref, "--cores", "2", WEAR_TARGET, "--configfile", str(cfg))
    return ref, cfg


@pytest.mark.copies_the_test_run
def test_a_run_killed_during_the_wear_resumes_every_killed_job_from_its_checkpoint(test_run, fine_wear, tmp_path):
    """kill -9 of the whole run (Snakemake and its jobs) the moment a wear job has written a step's checkpoint
    (between steps), `make resume` (python -m wpfts.resume), kill -9 again 0.2 s after a checkpoint of the
    resumed run (inside the next state's run), resume again: every killed wear job is run again from its
    checkpoint (its log says from which km), and the wear outputs and Fig. 14's table equal the uninterrupted
    run's bit for bit. Before issue 48, the killed jobs' outputs were written after every step and Snakemake
    9.27 did not re-run them behind the checkpoint: the comparison took loops stopped part-way as final."""
    import os
    import signal
    import time

    ref, cfg = fine_wear
    run = _worn_copy(test_run, tmp_path / "run")
    p = _start(run, "--cores", "2", WEAR_TARGET, "--configfile", str(cfg))
    first = _first_checkpoint(run, p)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    assert first is not None, "the run ended before a wear job wrote a checkpoint"
    assert not (first / "summary.json").exists()  # nothing of a killed loop reads as its result
    t = time.time()
    p = _start(run, "--cores", "2", WEAR_TARGET, "--configfile", str(cfg), module="wpfts.resume")
    second = _first_checkpoint(run, p, newer_than=t)
    time.sleep(0.2)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    assert second is not None, "the resumed run ended before a wear job wrote a checkpoint"
    r = _resume(run, cfg)
    assert r.returncode == 0, r.stdout + r.stderr
    _same_wear(ref, run)
    for d in {first, second}:
        log = (run / "logs" / "test" / "wear" / f"{d.name}.log").read_text()
        assert re.search(r"going on from .*checkpoint.npz at \d+ km \(step \d+\)", log), log


@pytest.mark.copies_the_test_run
def test_a_run_stopped_by_sigterm_ends_within_a_wear_step_and_resumes(test_run, fine_wear, tmp_path):
    """SIGTERM to `make run`'s launcher (python -m wpfts.launch) while a wear job runs: the launcher passes it
    on to Snakemake and its jobs, the wear loops stop at their next step boundary (their logs say so, their
    checkpoints kept, no result written) and the run ends; `make resume` then ends as the uninterrupted run,
    bit for bit."""
    import signal

    ref, cfg = fine_wear
    run = _worn_copy(test_run, tmp_path / "run")
    p = _start(run, "--cores", "2", WEAR_TARGET, "--configfile", str(cfg), module="wpfts.launch")
    first = _first_checkpoint(run, p)
    assert first is not None, "the run ended before a wear job wrote a checkpoint"
    step = json.loads((first / "progress.json").read_text())["steps"]
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=300) != 0
    progress = json.loads((first / "progress.json").read_text())
    assert progress["status"] == "stopped" and "on SIGTERM" in progress["reason"]
    assert progress["steps"] <= step + 1  # it ended within one wear step of the request
    assert not (first / "summary.json").exists()
    log = (run / "logs" / "test" / "wear" / f"{first.name}.log").read_text()
    assert "stopped on request" in log and "goes on from" in log, log
    r = _resume(run, cfg)
    assert r.returncode == 0, r.stdout + r.stderr
    _same_wear(ref, run)
    log = (run / "logs" / "test" / "wear" / f"{first.name}.log").read_text()
    assert f"going on from {first / 'checkpoint.npz'}" in log or "going on from" in log, log


def test_resume_reruns_a_killed_job_behind_a_checkpoint(tmp_path):
    """The minimal workflow of issue 48: a rule behind a checkpoint writes its output, then works on, and the
    run is killed meanwhile. Snakemake 9.27's --rerun-incomplete alone keeps the half-written output (its
    incomplete check does not look at jobs that enter the DAG through a checkpoint); `make resume` removes the
    outputs that Snakemake's incomplete markers name, so the job runs again."""
    import os
    import signal
    import time

    (tmp_path / "Snakefile").write_text(
        "rule all:\n    input: 'all.txt'\n\n"
        "checkpoint pick:\n    output: 'pick.txt'\n    shell: 'echo a > {output}'\n\n"
        "rule slow:\n    output: 'slow_{x}.txt'\n"
        "    shell: 'echo partial > {output}; sleep 3; echo done >> {output}'\n\n"
        "def after_pick(wc):\n    names = open(checkpoints.pick.get().output[0]).read().split()\n"
        "    return [f'slow_{n}.txt' for n in names]\n\n"
        "rule gather:\n    input: after_pick\n    output: 'all.txt'\n    shell: 'cat {input} > {output}'\n"
    )
    where = ["--snakefile", str(tmp_path / "Snakefile"), "--directory", str(tmp_path), "--cores", "1"]
    p = subprocess.Popen([str(BIN / "snakemake"), *where], cwd=tmp_path, start_new_session=True,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    while not (tmp_path / "slow_a.txt").exists() and p.poll() is None:
        time.sleep(0.05)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    assert (tmp_path / "slow_a.txt").read_text() == "partial\n"
    r = subprocess.run(
        [sys.executable, "-m", "wpfts.resume", *where], cwd=tmp_path, capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "removed 1 output(s) of killed jobs, to be made again: slow_a.txt" in r.stderr
    assert (tmp_path / "all.txt").read_text() == "partial\ndone\n"
