"""Rule pareto: the Pareto front of two objectives (config weights.pareto) from their surrogates, with the
samples and every weighted-sum recommendation (predicted and simulated)."""

import pandas as pd
from _helpers import run

from wpfts.errors import InputError
from wpfts.optimise.rbf import read_networks
from wpfts.optimise.recommend import exact_dimensions, pareto_front, usable_samples
from wpfts.profiles import read_profile
from wpfts.report.optimise import plot_message, plot_pareto
from wpfts.tables import read_parquet, write_csv_table


def main(snakemake, log):
    p = snakemake.params
    pair = tuple(p.pair)
    table, _ = read_parquet(snakemake.input.table)
    ver, _ = read_parquet(snakemake.input.verification)
    surrogates = read_networks(snakemake.input.surrogates)
    try:
        dims = exact_dimensions(read_profile(snakemake.input.baseline), p.step_mm * 1e-3)
        front = pareto_front(table, pair, p.bounds, p.limits, surrogates=surrogates, dimensions=dims)
    except InputError as e:
        write_csv_table(pd.DataFrame(columns=["alpha1", "alpha2", *pair]), snakemake.output.table, str(e))
        plot_message(snakemake.output.figure, f"Pareto front {pair[0]}–{pair[1]}: not computable\n{e}")
        log.warning("%s", e)
        return
    write_csv_table(
        front,
        snakemake.output.table,
        f"Pareto front of {pair[0]} and {pair[1]} over the design space "
        "from the RBF surrogates (predicted-feasible grid points whose profiles meet the EN 15313 limits "
        "with their own dimensions, Sh_mm, Sd_mm, qR_mm), vcr maximised, others minimised",
    )
    recs = [r for _, r in ver.iterrows() if pair[0] in ver.columns and pair[1] in ver.columns]
    plot_pareto(front, usable_samples(table), recs, pair, snakemake.output.figure)
    log.info("Pareto front %s-%s: %d points", *pair, len(front))


run(snakemake, main)  # noqa: F821
