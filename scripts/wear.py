"""Rule wear: one profile worn over the configured mileage (summary, evolution table, worn profiles, figure)."""

from pathlib import Path

from _helpers import run

from wpfts.profiles import read_profile
from wpfts.report.wear import plot_wear
from wpfts.tables import read_parquet
from wpfts.track.irregularities import read_irregularities_h5
from wpfts.wear.run import configured_wear


def main(snakemake, log):
    p = snakemake.params
    wheel = read_profile(snakemake.input.profile)
    irr = read_irregularities_h5(snakemake.input.irregularities)
    out = Path(snakemake.output.summary).parent
    summary = configured_wear(
        wheel,
        out,
        track_params=p.track,
        track_cfg=p.track_cfg,
        irregularities=irr,
        irregularity_seed=p.seed,
        contact=p.contact,
        vehicle=p.vehicle,
        geometry=p.geometry,
        cci=p.cci,
        wear=p.wear,
        limits=p.limits,
        log=log.info,
    )
    evo, _ = read_parquet(snakemake.output.evolution)
    plot_wear(
        wheel,
        read_profile(snakemake.output.worn),
        snakemake.output.depth,
        evo,
        summary,
        snakemake.output.figure,
        f"{snakemake.wildcards.pid} ({wheel.name})",
    )
    log.info(
        "%s: %s, %.0f km in %d steps, max depth %.3f mm, reprofiling %s (%s), %.0f s",
        wheel.name,
        summary["status"],
        summary["km"][-1],
        summary["steps"],
        summary["max_depth_mm"][-1],
        summary["reprofiling_km"],
        summary["reprofiling_reason"],
        summary["wall_time_s"],
    )


run(snakemake, main)  # noqa: F821
