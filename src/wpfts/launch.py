"""Running the workflow so that a stop request reaches its jobs: ``make run`` (``python -m wpfts.launch``).

Snakemake, sent SIGTERM, waits for its running jobs to finish ("Will exit after finishing currently running
jobs"), and a wear job can run for an hour. This launcher runs Snakemake as its child and passes a SIGTERM
(or SIGHUP) it receives on to Snakemake and every process below it, so the jobs hear it too: the wear loop
stops at its next step boundary with its checkpoint written and its outputs not (:mod:`wpfts.stopping`),
the short jobs end at once, and Snakemake then exits with the jobs marked failed; ``make resume`` goes on.
Ctrl-C (SIGINT) reaches every process of the terminal's process group, Snakemake's jobs included, by
itself: the launcher only waits for Snakemake then.

For a run on this machine the launcher also starts the fork server of :mod:`wpfts.forkserver` for the length of
the run (its log ``.snakemake/fork-server.log``), in the launcher's process group, so that a kill of the group
ends it and its children with the rest; ``WPFTS_FORK_SERVER=off`` runs every job in a fresh process instead.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path

import psutil

from wpfts import forkserver

#: Snakemake options after which its jobs do not run on this machine (a cluster's profile), or do not run
#: at all
NO_LOCAL_JOBS = (
    *("--profile", "--workflow-profile"),
    *("--dry-run", "--dryrun", "-n", "--lint", "--report", "--unlock", "--touch", "-t", "--help", "-h"),
)
#: the executor option: the jobs run here only with the local executor
EXECUTOR = ("--executor", "-e")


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


def option(args: list[str], *names: str) -> str | None:
    """The value of the first of Snakemake's options ``names`` in ``args`` (``--name value`` or
    ``--name=value``), or None."""
    for i, a in enumerate(args):
        name, eq, value = a.partition("=")
        if name in names:
            return value if eq else (args[i + 1] if i + 1 < len(args) else "")
    return None


def workdir(args: list[str]) -> Path:
    """The working directory Snakemake's ``args`` name (``--directory``/``-d``), else the current one."""
    return Path(option(args, "--directory", "-d") or ".")


def jobs_run_here(args: list[str]) -> bool:
    """Whether Snakemake called with ``args`` runs its jobs on this machine (no executor but the local one, no
    profile, not a dry run)."""
    if option(args, *EXECUTOR) not in (None, "local"):
        return False
    return not any(a.partition("=")[0] in NO_LOCAL_JOBS for a in args)


def scripts_dir(args: list[str]) -> Path:
    """The rule scripts beside the Snakefile that ``args`` name (``--snakefile``/``-s``, else the one in the
    current directory)."""
    snakefile = option(args, "--snakefile", "-s")
    return Path(snakefile).resolve().parent / "scripts" if snakefile else Path("scripts").resolve()


@contextmanager
def fork_server(args: list[str]):
    """The fork server for the jobs of a Snakemake run with ``args`` (none where its jobs do not run here, or
    ``WPFTS_FORK_SERVER=off``): started before it, its socket named in this process's environment (which
    Snakemake and its jobs inherit), stopped after it."""
    if os.environ.get(forkserver.ENV) == "off" or not jobs_run_here(args):
        yield None
        return
    tmp = tempfile.mkdtemp(prefix="wpfts-fork-")
    sock = os.path.join(tmp, "socket")
    logdir = workdir(args) / ".snakemake"
    logdir.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, **{v: "1" for v in forkserver.THREAD_VARS}}  # as Snakemake sets them for 1 thread
    with open(logdir / "fork-server.log", "w") as log:
        server = subprocess.Popen(
            [sys.executable, "-m", "wpfts.forkserver", sock, str(scripts_dir(args))],
            stdout=log,
            stderr=subprocess.STDOUT,
            env=env,
        )
    os.environ[forkserver.ENV] = sock
    try:
        yield server
    finally:
        del os.environ[forkserver.ENV]
        server.terminate()
        try:
            server.wait(timeout=60)
        except subprocess.TimeoutExpired:
            server.kill()
        shutil.rmtree(tmp, ignore_errors=True)


def run_forwarding(cmd: list[str]) -> int:
    """Run ``cmd`` (Snakemake and its arguments) beside a fork server for its jobs (:func:`fork_server`); a
    SIGTERM or SIGHUP received meanwhile is sent to it and its descendants as SIGTERM. Returns its exit
    code."""
    with fork_server(cmd[1:]):
        return _forwarding(cmd)


def _forwarding(cmd: list[str]) -> int:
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
