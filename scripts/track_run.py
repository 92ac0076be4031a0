"""Rule track_run: one profile's run of the vehicle over the virtual track at the design speed (HDF5)."""

from _helpers import Stages, figure_output, run

from wpfts.profiles import read_profile
from wpfts.track.irregularities import read_irregularities_h5
from wpfts.vehicle.run import prepare_track_run
from wpfts.vehicle.simulate import write_run


def main(snakemake, log):
    p = snakemake.params
    stage = Stages()
    with stage("inputs and tables"):
        wheel = read_profile(snakemake.input.profile)
        irr = read_irregularities_h5(snakemake.input.irregularities)
        sim = prepare_track_run(wheel, p.track, p.track_cfg, irr, p.contact, p.vehicle, p.geometry)
    with stage("run (kernel load and integration)"):
        res = sim.run(chunk_s=10.0, log=lambda t, s: log.info("t = %.0f s, s = %.0f m", t, s))
    with stage("run file"):
        # a run file that is not kept (rule track_run_temp, vehicle.keep_runs) is read once by track_objectives and
        # deleted: stored uncompressed, written in about a fifth of the time (BENCHMARKS.md), same numbers
        write_run(
            res,
            snakemake.output.run,
            attrs={"profile": wheel.name, "pid": snakemake.wildcards.pid},
            compress=not snakemake.rule.startswith("track_run_temp"),
        )
    if (figure := figure_output(snakemake)) is not None:
        with stage("figure"):
            from wpfts.report.vehicle import plot_track_run

            plot_track_run(res, figure, f"{wheel.name} on {p.track['rail']} {p.track['cant']}")
    log.info("stages: %s", stage.summary())
    log.info(
        "%s: %s (%s); %.0f s simulated in %.1f s wall (kernel load %.2f s before it), real-time factor %.1f",
        wheel.name,
        res.status,
        res.reason,
        res.t[-1],
        res.wall_time,
        res.meta["compile_s"],
        res.real_time_factor,
    )


run(snakemake, main)  # noqa: F821
