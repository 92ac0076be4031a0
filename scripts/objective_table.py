"""Rule objective_table: all profiles × all computed objectives in one table (Parquet with units, CSV)."""

import pandas as pd
from _helpers import run

from wpfts.assess.table import missing_objectives, objective_table, table_units
from wpfts.assess.track_run import UNITS as TRACK_UNITS
from wpfts.flexible.coupled import UNITS as RD_UNITS
from wpfts.tables import read_parquet, write_csv_table, write_parquet
from wpfts.wear.evolution import wear_rows


def _rows(paths):
    return pd.concat([read_parquet(p)[0] for p in paths], ignore_index=True)


def main(snakemake, log):
    profiles = pd.read_csv(snakemake.input.profiles, comment="#")
    parts = {
        "track": _rows(snakemake.input.track),
        "cci": _rows(snakemake.input.cci),
        "stability": _rows(snakemake.input.stability),
        "rd": _rows(snakemake.input.rd),
    }
    if snakemake.input.wear:  # wear.profiles: all, every sample's long-term wear
        parts["wear"] = wear_rows(snakemake.input.wear)
    t = objective_table(profiles, parts)
    units = table_units(t, {**TRACK_UNITS, **RD_UNITS})
    write_parquet(t, snakemake.output.parquet, units)
    missing = missing_objectives(t)
    write_csv_table(
        t,
        snakemake.output.csv,
        "objective table: one row per profile (sid -1 = the baseline); units: "
        + ", ".join(f"{k} [{v}]" for k, v in units.items())
        + (f"\nnot computed yet (not in the table): {', '.join(missing)}" if missing else ""),
    )
    log.info(
        "%d profiles, %d ok, %d feasible; objectives not computed yet: %s",
        len(t),
        int((t.status == "ok").sum()),
        int(t.feasible.sum()),
        missing or "none",
    )


run(snakemake, main)  # noqa: F821
