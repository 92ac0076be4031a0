"""Rule wear_comparison: the paper's Fig. 14 for the baseline and the recommendations, and their table."""

import json
from pathlib import Path

import pandas as pd
from _helpers import run

from wpfts.profiles import read_profile
from wpfts.report.wear import plot_wear_comparison
from wpfts.tables import write_csv_table
from wpfts.wear.evolution import comparison_row


def main(snakemake, log):
    total = float(snakemake.params.total_km)
    rows, curves = [], {}
    for summary, depth, new in zip(snakemake.input.summaries, snakemake.input.depths, snakemake.input.new):
        pid = Path(summary).parent.name
        rows.append(comparison_row(json.loads(Path(summary).read_text()), pid, total))
        if rows[-1]["state"]:
            log.warning("%s: not the result at %.0f km: %s", pid, total, rows[-1]["state"])
        curves[pid] = (pd.read_csv(depth, comment="#"), read_profile(new))
    table = pd.DataFrame(rows)
    write_csv_table(
        table,
        snakemake.output.table,
        f"long-term wear over {snakemake.params.total_km:.0f} km (rule wear): the state at the end; "
        "CCI_new: MBS-based CCI of the new profile (1/mm); sumY_rms_kN_max: the largest EN 14363 running-instability "
        "ΣY RMS of any state's run (kN); *_rate_mm_per_10000km_mean: the largest tread and flange wear rates of "
        "each state, mean over the mileage (mm per 10 000 km); reprofiling_km empty = no limit crossed; final = the "
        "loop reached the configured mileage (else state says where and why it ended: its values are not the result "
        "at that mileage)",
    )
    plot_wear_comparison(curves, table, snakemake.output.figure, total_km=total)
    log.info("%s", table.to_string())


run(snakemake, main)  # noqa: F821
