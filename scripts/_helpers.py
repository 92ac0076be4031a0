"""Shared by the rule scripts: send logging and any error to the rule's log file."""

import logging
import sys
import traceback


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
    try:
        main(snakemake, log)
    except Exception:
        log.error("rule %s failed:\n%s", snakemake.rule, traceback.format_exc())
        raise
    sys.stdout.flush()
