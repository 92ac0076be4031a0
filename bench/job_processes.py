"""What the per-sample jobs' processes cost (issue 44): the five jobs of one design sample (profile, contact
table, track run, critical speed, RD) run by hand from their job records (``logs/<run>/<rule>/<pid>.job.json``)
in three layouts, one after the other:

* ``separate``: five processes, as the workflow runs them (each pays Python's start, the imports and the numba
  kernels' cache loads);
* ``one``: the five in one interpreter (imports and kernels loaded once per sample);
* ``forked``: a parent warmed up on one sample (imports and kernels loaded), then every job of the next samples
  in a child forked from it (each job still its own process, as a fork server would give the workflow).

    .venv/bin/python bench/job_processes.py RUN_DIR --warm s11 --samples s12 s13 s14

RUN_DIR is a project directory after a run of the default case (its ``logs/S1002_60E2`` records, its
``scripts/``). **The jobs rewrite that run's outputs** (the same bits): use a scratch clone's run, not one you
keep. The records name the rules' scripts: ``track_run`` for a run not kept is rule ``track_run_objectives``,
the same script. Prints each sample's wall time per layout; nothing else should run on the machine.
"""

import argparse
import os
import runpy
import subprocess
import sys
import time
from pathlib import Path

JOBS = ("profile", "contact_table", "track_run", "critical_speed", "rd")


def by_hand(scripts: Path, record: Path):
    """One job in this interpreter: its script run as ``__main__`` with the recorded ``snakemake`` object."""
    import _helpers

    job = _helpers.recorded_job(record)
    job.by_hand = True
    runpy.run_path(str(scripts / f"{record.parent.name}.py"), init_globals={"snakemake": job}, run_name="__main__")


def forked(scripts: Path, record: Path):
    """One job in a child forked from this (warm) process."""
    child = os.fork()
    if child == 0:
        code = 1
        try:
            by_hand(scripts, record)
            code = 0
        finally:
            os._exit(code)
    _, status = os.waitpid(child, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{record}: the forked job failed")


def separate(scripts: Path, record: Path):
    """One job in its own process, as the workflow runs it."""
    subprocess.run(
        [sys.executable, str(scripts / f"{record.parent.name}.py"), str(record)], check=True, capture_output=True
    )


def timed(layout, scripts: Path, logs: Path, pid: str) -> float:
    t = time.perf_counter()
    for rule in JOBS:
        layout(scripts, logs / rule / f"{pid}.job.json")
    return time.perf_counter() - t


def main(root: Path, warm: str, samples: list[str], run: str):
    scripts, logs = root / "scripts", root / "logs" / run
    sys.path.insert(0, str(scripts))
    os.chdir(root)  # the records' paths are relative to the project directory
    for pid in samples:
        print(f"separate {pid}: {timed(separate, scripts, logs, pid):.2f} s", flush=True)
    for pid in samples:  # children of this process, before it has imported or loaded anything
        child = os.fork()
        if child == 0:
            print(f"one (a child per sample, cold) {pid}: {timed(by_hand, scripts, logs, pid):.2f} s", flush=True)
            os._exit(0)
        os.waitpid(child, 0)
    print(f"warm-up {warm}: {timed(by_hand, scripts, logs, warm):.2f} s", flush=True)
    for pid in samples:
        print(f"forked {pid}: {timed(forked, scripts, logs, pid):.2f} s", flush=True)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", type=Path, help="project directory after a run of the default case")
    ap.add_argument("--warm", required=True, help="the sample the forked layout's parent warms up on")
    ap.add_argument("--samples", nargs="+", required=True)
    ap.add_argument("--run", default="S1002_60E2", help="the run's name (logs/<run>)")
    a = ap.parse_args()
    main(a.root.resolve(), a.warm, a.samples, a.run)
