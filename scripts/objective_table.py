"""Rule objective_table: all profiles × all computed objectives in one table (Parquet with units, CSV)."""

import pandas as pd
from _helpers import run, stability_limit

from wpfts.assess.table import missing_objectives, objective_table, table_units
from wpfts.assess.track_run import UNITS as TRACK_UNITS
from wpfts.flexible.coupled import UNITS as RD_UNITS
from wpfts.objectives import names as objective_names
from wpfts.scenarios import Scenario, blend, scenario_table, scenario_units
from wpfts.tables import read_parquet, write_csv_table, write_parquet
from wpfts.wear.evolution import wear_rows


def _rows(paths):
    return pd.concat([read_parquet(p)[0] for p in paths], ignore_index=True)


PARTS = ("track", "cci", "stability", "rd")


def _table(snakemake, profiles, suffix=""):
    """The objective table of one scenario (its inputs named ``<part><suffix>``)."""
    parts = {part: _rows(snakemake.input[part + suffix]) for part in PARTS}
    if snakemake.input.wear:  # wear.profiles: all, every sample's long-term wear (the base scenario's)
        parts["wear"] = wear_rows(snakemake.input.wear)
    return objective_table(profiles, parts, stability_limit(snakemake, suffix[1:]))


def main(snakemake, log):
    profiles = pd.read_csv(snakemake.input.profiles, comment="#")
    units_of = {**TRACK_UNITS, **RD_UNITS}
    if getattr(snakemake.params, "scenarios", None) is None:
        t = _table(snakemake, profiles)
    else:  # every objective's aggregate (weights.aggregate) beside its value in each scenario
        scenarios = [Scenario(s["name"], s["weight"], {}) for s in snakemake.params.scenarios]
        tables = {sc.name: _table(snakemake, profiles, f"@{sc.name}") for sc in scenarios}
        objs = objective_names()
        t = scenario_table(tables, scenarios, blend(snakemake.params.aggregate), "sid", objs)
        units_of.update(scenario_units(t, objs))
    units = table_units(t, units_of)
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
