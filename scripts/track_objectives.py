"""Rule track_objectives: the track-run objectives and the CCI of one profile from its kept run file
(``_track_objectives.py``; the runs not kept are processed in their own job, rule track_run_objectives)."""

from _helpers import run
from _track_objectives import REQUIRED, write_track_objectives

from wpfts.vehicle.simulate import read_run


def main(snakemake, log):
    path = snakemake.input.run
    write_track_objectives(snakemake, read_run(path, only=REQUIRED), path, log)


run(snakemake, main)  # noqa: F821
