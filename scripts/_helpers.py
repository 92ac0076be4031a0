"""Shared by the rule scripts: send logging and any error to the rule's log file."""

import logging
import sys
import time
import traceback
from contextlib import contextmanager

import psutil

from wpfts.stopping import StopRequested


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


def optional_output(snakemake, name="figure"):
    """The path of output `name`, or None in a rule variant that does not declare it: the figures in the
    "_nofig" variants (report.profile_figures), the run file in track_run_objectives and the objective rows in
    track_run. The scripts import their plotting modules only when there is a figure to draw: matplotlib's
    import is about 0.45 s of a job's start."""
    return getattr(snakemake.output, name, None)


def run(snakemake, main):
    """Call ``main(snakemake)`` with logging to ``snakemake.log[0]``; log and re-raise any error."""
    logging.basicConfig(
        filename=snakemake.log[0],
        filemode="w",
        level=logging.INFO,
        format="%(asctime)s %(levelname)s %(message)s",
    )
    logging.captureWarnings(True)  # e.g. the points a measured profile's reader dropped, into the log
    log = logging.getLogger(snakemake.rule)
    # where a job's time goes (BENCHMARKS.md): the process start (interpreter, Snakemake's script preamble and
    # the imports) against the rule's own work
    started = time.time() - psutil.Process().create_time()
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
    sys.stdout.flush()
