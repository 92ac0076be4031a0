"""Rule surrogates: the RBF network of every objective and constrained dimension of the objective table
(width and regularisation by leave-one-out), fitted once for all weight cases and the Pareto front."""

from _helpers import run

from wpfts.optimise.rbf import write_networks
from wpfts.optimise.recommend import fit_surrogates
from wpfts.tables import read_parquet


def main(snakemake, log):
    table, _ = read_parquet(snakemake.input.table)
    nets = fit_surrogates(table, snakemake.params.bounds)
    write_networks(
        nets,
        snakemake.output[0],
        "RBF networks (paper Eqs. 19-20) over (alpha1, alpha2) of the "
        "objective table's usable samples; centres scaled to [0, 1] by lower/upper",
    )
    for c, n in nets.items():
        log.info("%s: k %g, p %d, lambda %g, LOO RMSE %.6g", c, n.k, n.p, n.lam, n.loo_rmse)


run(snakemake, main)  # noqa: F821
