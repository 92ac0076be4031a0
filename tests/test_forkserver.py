"""The fork server of the workflow's local jobs (wpfts.forkserver): a job handed over runs in a child with its
own streams, working directory, arguments, environment and exit code; a job whose import-time environment
differs runs in its own process; a stop request to the job's process reaches the child, and a job's process
killed outright takes its child with it. The pipeline's tests run through it too (``smk`` in test_pipeline.py
calls ``python -m wpfts.launch``), and ``test_evaluate_gives_the_workflows_numbers`` checks a forked run's
objectives against an in-process evaluation bit for bit."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from wpfts import forkserver
from wpfts.launch import jobs_run_here

REPO = Path(__file__).resolve().parents[1]

#: a rule script as Snakemake writes it: its preamble's names, then the script, which imports _helpers first
SCRIPT = f"""
import sys; sys.path.extend([{str(REPO / "scripts")!r}]); snakemake = object(); __real_file__ = __file__
import _helpers
import os, signal, time
print("pid", os.getpid(), "ppid", os.getppid(), flush=True)
print("cwd", os.getcwd(), "argv", " ".join(sys.argv[1:]), "x", os.environ.get("X"), flush=True)
print("started", os.environ.get({forkserver.STARTED_ENV!r}), "server", os.environ.get({forkserver.ENV!r}))
print("to stderr", file=sys.stderr)
what = sys.argv[1]
if what == "raise":
    raise ValueError("the job failed")
if what == "wait":
    signal.signal(signal.SIGTERM, lambda s, f: (open("terminated", "w").close(), sys.exit(42)))
    print("ready", flush=True)
    time.sleep(60)
sys.exit(int(what))
"""


@pytest.fixture
def server(tmp_path):
    """A fork server (as wpfts.launch starts it: one thread per linear algebra library), its socket, its log
    and the environment of a job that it takes; stopped afterwards."""
    sock = str(tmp_path / "s")
    env = {**os.environ, **{v: "1" for v in forkserver.THREAD_VARS}}
    log = tmp_path / "server.log"
    with open(log, "w") as f:
        p = subprocess.Popen(
            [sys.executable, "-m", "wpfts.forkserver", sock, str(REPO / "scripts")], stdout=f, stderr=f, env=env
        )
    for _ in range(500):
        if os.path.exists(sock):
            break
        time.sleep(0.01)
    (tmp_path / "job.py").write_text(SCRIPT)
    (tmp_path / "work").mkdir()
    yield {"proc": p, "log": log, "env": {**env, forkserver.ENV: sock, "X": "from the job"}, "dir": tmp_path}
    p.terminate()
    assert p.wait(timeout=60) == 0
    assert not os.path.exists(sock), "the server left its socket"


def _job(server, *args, env=None, **kw):
    return subprocess.Popen(
        [sys.executable, str(server["dir"] / "job.py"), *args],
        cwd=server["dir"] / "work",
        env=env or server["env"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kw,
    )


def _lines(out: str) -> dict:
    return {line.split()[0]: line.split()[1:] for line in out.splitlines() if line.strip()}


def test_a_job_runs_in_a_child_of_the_server_with_its_streams_directory_arguments_and_exit_code(server):
    p = _job(server, "3")
    out, err = p.communicate(timeout=120)
    assert p.returncode == 3, err
    got = _lines(out)
    assert int(got["pid"][0]) != p.pid and int(got["pid"][2]) == server["proc"].pid  # the server's child
    assert got["cwd"] == [str(server["dir"] / "work"), "argv", "3", "x", "from", "the", "job"]
    # the job's own start (for its log's "process start" figure), and no server for anything it starts
    assert float(got["started"][0]) > 0 and got["started"][2] == "None"
    assert err.strip() == "to stderr"
    assert "child" in server["log"].read_text()


def test_a_job_that_raises_fails_with_its_traceback_on_its_stderr(server):
    p = _job(server, "raise")
    out, err = p.communicate(timeout=120)
    assert p.returncode == 1 and "ValueError: the job failed" in err


def test_a_job_whose_import_environment_differs_runs_in_its_own_process(server):
    p = _job(server, "0", env={**server["env"], "OMP_NUM_THREADS": "2"})
    out, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    assert int(_lines(out)["pid"][0]) == p.pid  # not handed over
    assert "declined" in server["log"].read_text() and "OMP_NUM_THREADS" in server["log"].read_text()


def test_without_a_server_a_job_runs_in_its_own_process(tmp_path):
    (tmp_path / "job.py").write_text(SCRIPT)
    env = {**os.environ, forkserver.ENV: str(tmp_path / "no-such-socket")}
    p = subprocess.run([sys.executable, str(tmp_path / "job.py"), "5"], env=env, capture_output=True, text=True)
    assert p.returncode == 5 and int(_lines(p.stdout)["pid"][0]) != os.getpid()
    assert _lines(p.stdout)["started"][0] == "None"


def test_sigterm_to_the_jobs_process_reaches_the_child(server):
    """The stop request of a wear loop (wpfts.launch's SIGTERM, Snakemake's): the child's handler runs and its
    exit code is the job's."""
    p = _job(server, "wait")
    assert p.stdout.readline().startswith("pid")
    while not p.stdout.readline().startswith("ready"):
        pass
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=30) == 42


def test_sigint_to_the_jobs_process_alone_is_not_passed_on(server):
    """Ctrl-C reaches the child from the terminal (the run's process group): passed on by the job's process
    too, it would be a wear loop's second stop request, which ends it inside its step."""
    p = _job(server, "wait")
    while not p.stdout.readline().startswith("ready"):
        pass
    p.send_signal(signal.SIGINT)
    time.sleep(1.0)
    assert p.poll() is None, "the job's process ended on SIGINT"
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=30) == 42


def test_a_jobs_process_killed_outright_takes_its_child_with_it(server):
    p = _job(server, "wait")
    child = int(p.stdout.readline().split()[1])
    while not p.stdout.readline().startswith("ready"):
        pass
    p.kill()
    p.wait()
    for _ in range(300):
        if (server["dir"] / "work" / "terminated").exists():
            break
        time.sleep(0.05)
    assert (server["dir"] / "work" / "terminated").exists(), "the orphaned child was not stopped"
    for _ in range(300):
        try:
            os.kill(child, 0)
        except ProcessLookupError:
            break
        time.sleep(0.05)
    else:
        pytest.fail(f"the orphaned child {child} still runs")


def test_the_server_is_started_only_where_the_jobs_run_here():
    assert jobs_run_here(["--cores", "2", "--configfile", "x.yaml"])
    assert jobs_run_here(["--executor", "local", "--cores", "2"])
    for args in (["--executor", "slurm"], ["-e", "slurm"], ["--executor=slurm"], ["--workflow-profile", "p"]):
        assert not jobs_run_here(["--cores", "2", *args]), args
    for args in (["-n"], ["--dry-run"], ["--lint"], ["--unlock"]):
        assert not jobs_run_here(args), args


def test_import_differences_names_the_variables_read_at_import():
    own = {"OMP_NUM_THREADS": "1", "HOME": "/h", "TMPDIR": "/a", forkserver.ENV: "/s"}
    assert forkserver.import_differences({**own, "TMPDIR": "/b", forkserver.ENV: "/t"}, own) == []
    assert forkserver.import_differences({**own, "OMP_NUM_THREADS": "2", "NUMBA_OPT": "0"}, own) == [
        "NUMBA_OPT",
        "OMP_NUM_THREADS",
    ]
