"""Snakemake's own CPU time during a workflow run (issue 44): the scheduler's process itself (its threads,
not its jobs), against the run's wall time. On two cores the jobs and Snakemake share the CPUs, so what
Snakemake spends between jobs (outputs checked, metadata written, the DAG updated, the next job's script
written) lengthens the jobs' logged starts.

    .venv/bin/python bench/snakemake_cpu.py -- .venv/bin/snakemake --cores 2 --configfile config/test.yaml

The command must be Snakemake itself (not ``python -m wpfts.launch``, whose own process only waits): it
prints the wall time, Snakemake's own user and system CPU, and its CPU per job (the jobs counted from
Snakemake's "Finished job" lines).
"""

import argparse
import re
import subprocess
import sys
import threading
import time

import psutil


def main(cmd: list[str], interval: float):
    t0 = time.perf_counter()
    child = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    proc = psutil.Process(child.pid)
    last = None
    lines = []
    reader = threading.Thread(target=lambda: lines.extend(child.stdout), daemon=True)
    reader.start()
    while child.poll() is None:
        try:
            last = proc.cpu_times()
        except psutil.NoSuchProcess:
            break
        time.sleep(interval)
    reader.join()
    wall = time.perf_counter() - t0
    jobs = sum(1 for line in lines if re.search(r"Finished job", line))
    if child.returncode != 0:
        sys.stdout.writelines(lines[-40:])
        raise SystemExit(f"the run failed (exit {child.returncode})")
    own = last.user + last.system
    print(f"wall {wall:.1f} s; {jobs} jobs; Snakemake's own CPU {own:.1f} s (user {last.user:.1f}, "
          f"system {last.system:.1f}; sampled every {interval} s), {own / max(jobs, 1):.2f} s a job")  # fmt: skip


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--interval", type=float, default=0.2, help="sampling interval, s (the last sample counts)")
    ap.add_argument("cmd", nargs=argparse.REMAINDER, help="the Snakemake command, after --")
    a = ap.parse_args()
    main([c for c in a.cmd if c != "--"] if a.cmd[:1] == ["--"] else a.cmd, a.interval)
