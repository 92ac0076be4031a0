"""Shared by the rule scripts: send logging and any error to the rule's log file; record each job's call
beside its log (``<log>.job.json``) so that the script can be run again by hand on it, outside Snakemake:

    .venv/bin/python scripts/recommend.py logs/test/recommend/all_equal.job.json

That job then logs to the terminal and writes the job's outputs again (Snakemake sees them as newer than
their dependants, which it re-runs on its next call)."""

import sys

from wpfts import forkserver


def _job_of_snakemake() -> bool:
    """Whether this process is a rule script Snakemake started (its ``snakemake`` object set by Snakemake's
    preamble before the script's first line), not a script run by hand or a module importing this one."""
    main = sys.modules.get("__main__")
    return main is not None and hasattr(main, "snakemake") and hasattr(main, "__real_file__")


# a job of a local run (make run) goes to the fork server before this module's and the script's imports: the
# server's child runs it (wpfts.forkserver), and this process ends with its code
if _job_of_snakemake() and (_code := forkserver.delegate()) is not None:
    sys.exit(_code)

import json  # noqa: E402 - after the hand-over, which needs none of them
import logging  # noqa: E402
import os  # noqa: E402
import time  # noqa: E402
import traceback  # noqa: E402
from contextlib import contextmanager  # noqa: E402
from pathlib import Path  # noqa: E402

import psutil  # noqa: E402

from wpfts.stopping import StopRequested  # noqa: E402


class Stages:
    """Wall time per named stage of a job, logged at its end (``with stage("integration"): ...``)."""

    def __init__(self):
        self.times = {}

    @contextmanager
    def __call__(self, name):
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.times[name] = self.times.get(name, 0.0) + time.perf_counter() - t0

    def summary(self) -> str:
        return ", ".join(f"{k} {v:.2f} s" for k, v in self.times.items())


def stability_limit(snakemake, scenario: str = ""):
    """The running-stability limit of ``scenario`` ("" the base), km/h (``profiles.vcr_margin`` × its speed),
    or None when the margin is null (the rule then has no ``vcr_limits`` param)."""
    limits = getattr(snakemake.params, "vcr_limits", None)
    return None if limits is None else limits[scenario]


def optional_output(snakemake, name="figure"):
    """The path of output `name`, or None in a rule variant that does not declare it: the figures in the
    "_nofig" variants (report.profile_figures), the run file in track_run_objectives and the objective rows in
    track_run. The scripts import their plotting modules only when there is a figure to draw: matplotlib's
    import is about 0.45 s of a job's start."""
    return getattr(snakemake.output, name, None)


#: the job record beside a job's log: ``logs/…/x.log`` → ``logs/…/x.job.json``
JOB_SUFFIX = ".job.json"
#: the parts of Snakemake's ``snakemake`` object a job record keeps (each a list with named entries)
RECORDED = ("input", "output", "log", "params", "wildcards")


class Named(list):
    """A list whose named entries are also attributes and keys, as the parts of Snakemake's ``snakemake``
    object are in a script (``snakemake.input.table``, ``snakemake.input["table"]``, ``snakemake.log[0]``)."""

    def __init__(self, items, named: dict):
        super().__init__(items)
        self._named = dict(named)

    def __getattr__(self, name):
        try:
            return self.__dict__["_named"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __getitem__(self, key):
        return self._named[key] if isinstance(key, str) else super().__getitem__(key)

    def items(self):
        return self._named.items()


def _plain(value):
    """A value of a job's part as JSON takes it: lists of files as lists, the rest as they are."""
    return [_plain(v) for v in value] if isinstance(value, list) else str(value) if hasattr(value, "flags") else value


def record_job(snakemake) -> Path | None:
    """Write the job's call (rule, threads and each of :data:`RECORDED`: its items and its named entries)
    beside its log; None, and nothing written, when a param is not JSON (said in the log)."""
    doc = {"rule": snakemake.rule, "threads": snakemake.threads}
    for part in RECORDED:
        nl = getattr(snakemake, part)
        doc[part] = {"items": _plain(list(nl)), "named": {k: _plain(v) for k, v in nl.items()}}
    path = Path(snakemake.log[0]).with_suffix(JOB_SUFFIX)
    try:
        text = json.dumps(doc, indent=1)
    except TypeError as e:
        logging.getLogger(snakemake.rule).warning("job not recorded for a run by hand: %s", e)
        return None
    path.write_text(text)
    return path


def recorded_job(path) -> object:
    """The ``snakemake`` object of a job from its record (:func:`record_job`)."""
    from types import SimpleNamespace

    doc = json.loads(Path(path).read_text())
    return SimpleNamespace(
        rule=doc["rule"],
        threads=doc["threads"],
        **{part: Named(doc[part]["items"], doc[part]["named"]) for part in RECORDED},
    )


def _by_hand():
    """The job of a script run by hand: its record, the one argument."""
    if len(sys.argv) != 2 or not sys.argv[1].endswith(JOB_SUFFIX):
        sys.exit(f"usage: python {sys.argv[0]} logs/<run>/<rule>/<job>{JOB_SUFFIX} (a job's record, beside its log)")
    if not Path(sys.argv[1]).is_file():
        sys.exit(f"{sys.argv[1]}: no such job record (a job writes it beside its log when it runs)")
    job = recorded_job(sys.argv[1])
    job.by_hand = True
    return job


# Snakemake puts its ``snakemake`` object in the script's globals before the script's first line; a script
# run by hand (``python scripts/x.py <record>``) gets it here, from the job record, before it reads it: the
# scripts stay as Snakemake runs them (a script's text is part of what Snakemake re-runs a job for)
_main = sys.modules.get("__main__")
if _main is not None and Path(getattr(_main, "__file__", "")).resolve().parent == Path(__file__).resolve().parent:
    if not hasattr(_main, "snakemake"):
        _main.snakemake = _by_hand()


def process_age_s() -> float:
    """Seconds since the job's process was created: this process, or for a job the fork server runs, the
    process Snakemake started, which handed the job over (:data:`wpfts.forkserver.STARTED_ENV`). On Linux
    from the process's start in clock ticks since boot (``/proc/self/stat``) against the boot-time clock:
    psutil's ``create_time()`` adds the boot time, which Linux gives in whole seconds (``btime``), so its age
    is off by up to 1 s (0.5 s on the machine of BENCHMARKS.md's rows before 2026-12-24: every job's logged
    start had that added)."""
    try:
        started = os.environ.get(forkserver.STARTED_ENV)
        started = float(started) if started else forkserver.started_boottime()
        return time.clock_gettime(time.CLOCK_BOOTTIME) - started
    except (OSError, AttributeError, ValueError, IndexError):  # not Linux
        return time.time() - psutil.Process().create_time()


def peak_rss_mb() -> float:
    """This process's peak resident memory, MB (Linux ``VmHWM``; a forked job's counts the pages it shares
    with the fork server, as a fresh process counts its imports); NaN where it is not known."""
    try:
        with open("/proc/self/status") as f:
            return next(int(line.split()[1]) for line in f if line.startswith("VmHWM:")) / 1024.0
    except (OSError, StopIteration, ValueError, IndexError):
        return float("nan")


def run(snakemake, main):
    """Call ``main(snakemake)`` with logging to ``snakemake.log[0]``, the job recorded beside it; log and
    re-raise any error. A job run by hand (its record) logs to the terminal."""
    by_hand = getattr(snakemake, "by_hand", False)
    logging.basicConfig(
        **({"stream": sys.stderr} if by_hand else {"filename": snakemake.log[0], "filemode": "w"}),
        level=logging.INFO,
        format="%(asctime)s %(levelname)s %(message)s",
    )
    if not by_hand:
        record_job(snakemake)
    logging.captureWarnings(True)  # e.g. the points a measured profile's reader dropped, into the log
    log = logging.getLogger(snakemake.rule)
    # where a job's time goes (BENCHMARKS.md): the process start (interpreter, Snakemake's script preamble and
    # the imports) against the rule's own work
    started = process_age_s()
    t0 = time.perf_counter()
    try:
        main(snakemake, log)
    except StopRequested as e:  # a long job stopped on request at a step boundary: no output is declared done
        log.warning("rule %s stopped on request: %s", snakemake.rule, e)
        sys.exit(e.exit_code)
    except Exception:
        log.error("rule %s failed:\n%s", snakemake.rule, traceback.format_exc())
        raise
    log.info("job time: %.2f s process start and imports, %.2f s the rule's work", started, time.perf_counter() - t0)
    # the job's own figures: under the fork server, Snakemake's benchmark file measures the process that handed
    # the job over, not the child that did the work (README, "Logs")
    log.info("job resources: %.2f s CPU, %.0f MB peak resident memory", time.process_time(), peak_rss_mb())
    sys.stdout.flush()
