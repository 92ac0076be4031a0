"""The workflow on a real SLURM cluster (cluster/slurm_local.sh start): run by `make test-cluster`.

Skipped unless WPFTS_SLURM=1 (the cluster must be running). Prints the number of SLURM jobs submitted and the
wall time of each run, for the CI log.
"""

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

pytestmark = [
    pytest.mark.cluster,
    pytest.mark.skipif(os.environ.get("WPFTS_SLURM") != "1", reason="needs a SLURM cluster (make test-cluster)"),
]

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
FAST = [
    "--slurm-status-command",
    "squeue",
    "--slurm-init-seconds-before-status-checks",
    "5",
    "--seconds-between-status-checks",
    "2",
]
TABLES = [
    "design.csv",
    "profiles/summary.csv",
    "geometry/conicity.csv",
    "geometry/rail_comparison.csv",
    "objectives/table.csv",
]
#: up to Module II's output, every sample simulated (the optimisation after it runs locally in the pipeline
#: tests), and the geometry summaries compared below
TARGETS = (
    "results/test/objectives/table.parquet",
    "results/test/geometry/conicity.csv",
    "results/test/geometry/rail_comparison.csv",
)
#: up to the contact geometry (the resume test)
GEOMETRY = "results/test/geometry/conicity.csv"
#: samples of the cluster runs: enough for the grouping (several per-sample jobs in one submission: the samples'
#: profiles and contact tables) and for a damaged one beside a healthy one (and the baseline); the targets stop
#: before the surrogate, which needs the test config's 10. Each run is then 3 profiles instead of 11 (the cluster
#: tests were 18 of CI's 47 minutes; 4 profiles until 2026-12-25: 6.6 min)
SAMPLES = 2


def smk(workdir, *args, env=None, slurm=True):
    cmd = [str(BIN / "snakemake"), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir)]
    if slurm:
        cmd += ["--workflow-profile", str(REPO / "profiles" / "slurm"), *FAST]
    else:
        cmd += ["--cores", "2"]
    cmd += [*args, "--configfile", str(workdir / "test.yaml")]
    t = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=workdir, env={**os.environ, **(env or {})})
    wall = time.perf_counter() - t
    out = r.stdout + r.stderr
    n = len(re.findall(r"has been submitted with SLURM jobid", out))
    print(
        f"\n[cluster] {'slurm' if slurm else 'local'} run in {workdir.name}: exit {r.returncode}, "
        f"{n} SLURM jobs submitted, wall time {wall:.1f} s"
    )
    return r.returncode, out, n


def fresh(tmp_path, name):
    wd = tmp_path / name
    wd.mkdir()
    cfg = yaml.safe_load((REPO / "config" / "test.yaml").read_text())
    cfg["design"]["samples"] = SAMPLES
    (wd / "test.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    return wd


def test_slurm_run_equals_local_run(tmp_path):
    local = fresh(tmp_path, "local")
    rc, out, _ = smk(local, *TARGETS, slurm=False)
    assert rc == 0, out
    cl = fresh(tmp_path, "slurm")
    rc, out, n = smk(cl, *TARGETS)
    assert rc == 0, out
    assert n >= 5  # design, baseline, the grouped samples, summaries and figures
    assert "group_sample" in out  # the per-sample jobs went as group jobs
    for t in TABLES:
        a, b = (pd.read_csv(d / "results" / "test" / t, comment="#") for d in (local, cl))
        timing = [c for c in a.columns if c.endswith("wall_time")]  # how long a job took: not a result
        pd.testing.assert_frame_equal(a.drop(columns=timing), b.drop(columns=timing), check_exact=True)
    # a second run has nothing to do
    rc, out, n = smk(cl, *TARGETS, "-n")
    assert rc == 0 and "Nothing to be done" in out


def test_no_slurm_reachable_is_reported(tmp_path):
    wd = fresh(tmp_path, "unreachable")
    conf = tmp_path / "slurm_nowhere.conf"
    conf.write_text(
        Path("/etc/slurm/slurm.conf")
        .read_text()
        .replace("(127.0.0.1)", "(127.0.0.3)")
        .replace("SlurmctldHost=", "SlurmctldPort=6999\nSlurmctldHost=", 1)
        + "\nMessageTimeout=2\n"
    )
    rc, out, n = smk(wd, env={"SLURM_CONF": str(conf)})
    assert rc != 0 and n == 0
    assert re.search(r"sbatch|SLURM|slurm", out), out[-2000:]


def test_failed_job_then_resume(tmp_path):
    wd = fresh(tmp_path, "resume")
    # the profiles first (locally), then one of them damaged: its contact table job fails on the cluster
    rc, out, _ = smk(
        wd,
        *[f"results/test/profiles/s{k}.csv" for k in range(SAMPLES)],
        "results/test/profiles/baseline.csv",
        slurm=False,
    )
    assert rc == 0, out
    bad = wd / "results" / "test" / "profiles" / f"s{SAMPLES - 1}.csv"
    bad.write_text("y_mm,z_mm\n0,0\n1,1\n")
    # one sample per group job here: a failing job takes down only its own group, whose other samples would
    # be redone (cheap ones, by design of the grouping in profiles/slurm)
    rc, out, n = smk(wd, GEOMETRY, "--group-components", "sample=1")
    assert rc != 0, "the damaged sample must fail"
    assert "contact_table" in out and "Error" in out
    geo = wd / "results" / "test" / "geometry"
    done = {p.name: p.stat().st_mtime for p in geo.glob("s*.h5")}
    assert set(done) == {f"s{k}.h5" for k in range(SAMPLES - 1)}  # keep-going: the other samples finished
    # repair (remove the damaged file) and run again: only the missing sample and the summaries are redone
    bad.unlink()
    rc, out, n = smk(wd, GEOMETRY, "--group-components", "sample=1")
    assert rc == 0, out
    assert {p.name: p.stat().st_mtime for p in geo.glob("s*.h5") if p.name in done} == done
    assert (geo / f"s{SAMPLES - 1}.h5").is_file() and (wd / "results" / "test" / "geometry" / "conicity.csv").is_file()
