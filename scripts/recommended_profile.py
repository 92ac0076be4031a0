"""Rule recommended_profile: the RSFT profile of one recommendation (verified by the per-profile rules)."""

from _helpers import run

from wpfts.profiles import read_profile, rsft, write_profile


def main(snakemake, log):
    p = snakemake.params
    base = read_profile(snakemake.input.baseline)
    name = f"rec-{snakemake.wildcards.rid}"
    cand = rsft(base, p.alpha1, p.alpha2, step=p.step_mm * 1e-3, name=name)
    log.info("%s: alpha1=%r alpha2=%r", name, p.alpha1, p.alpha2)
    write_profile(cand, snakemake.output[0])


run(snakemake, main)  # noqa: F821
