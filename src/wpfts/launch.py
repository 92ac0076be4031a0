"""Running the workflow so that a stop request reaches its jobs: ``make run`` (``python -m wpfts.launch``).

Snakemake, sent SIGTERM, waits for its running jobs to finish ("Will exit after finishing currently running
jobs"), and a wear job can run for an hour. This launcher runs Snakemake as its child and passes a SIGTERM
(or SIGHUP) it receives on to Snakemake and every process below it, so the jobs hear it too: the wear loop
stops at its next step boundary with its checkpoint written and its outputs not (:mod:`wpfts.stopping`),
the short jobs end at once, and Snakemake then exits with the jobs marked failed; ``make resume`` goes on.
Ctrl-C (SIGINT) reaches every process of the terminal's process group, Snakemake's jobs included, by
itself: the launcher only waits for Snakemake then.
"""

from __future__ import annotations

import signal
import subprocess
import sys
from pathlib import Path

import psutil


def snakemake_executable() -> str:
    """The ``snakemake`` of the interpreter that runs this module (the project's .venv)."""
    return str(Path(sys.executable).parent / "snakemake")


def signal_tree(pid: int, signum: int) -> list[int]:
    """Send ``signum`` to process ``pid`` and all its descendants; returns the process ids signalled."""
    try:
        root = psutil.Process(pid)
        procs = [root, *root.children(recursive=True)]
    except psutil.NoSuchProcess:
        return []
    sent = []
    for p in procs:
        try:
            p.send_signal(signum)
            sent.append(p.pid)
        except psutil.NoSuchProcess:
            pass
    return sent


def run_forwarding(cmd: list[str]) -> int:
    """Run ``cmd``; a SIGTERM or SIGHUP received meanwhile is sent to it and its descendants as SIGTERM.
    Returns its exit code."""
    child = subprocess.Popen(cmd)

    def forward(signum, frame):
        print(
            f"wpfts: {signal.Signals(signum).name} received: asking Snakemake and its jobs to stop (a wear loop "
            "stops at its next step, its checkpoint kept; `make resume` goes on)",
            file=sys.stderr,
        )
        signal_tree(child.pid, signal.SIGTERM)

    previous = {s: signal.signal(s, forward) for s in (signal.SIGTERM, signal.SIGHUP)}
    previous[signal.SIGINT] = signal.signal(signal.SIGINT, signal.SIG_IGN)  # the terminal sends it to all
    try:
        return child.wait()
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def main(argv: list[str] | None = None) -> int:
    """``snakemake ARGS`` with stop requests passed on to its jobs."""
    args = list(sys.argv[1:] if argv is None else argv)
    return run_forwarding([snakemake_executable(), *args])


if __name__ == "__main__":
    sys.exit(main())
