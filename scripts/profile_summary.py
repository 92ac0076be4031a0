"""Rule profile_summary: EN 15313 dimensions of the baseline and every candidate; the overlay figure."""

import pandas as pd
from _helpers import run

from wpfts.profiles import check_limits, flange_dimensions, read_profile
from wpfts.report.profiles import plot_profile_overlay
from wpfts.tables import write_csv_table, write_parquet

UNITS = {"Sh_mm": "mm", "Sd_mm": "mm", "qR_mm": "mm", "y_tip_mm": "mm", "alpha1": "1", "alpha2": "1"}


def main(snakemake, log):
    limits = snakemake.params.limits
    base = read_profile(snakemake.input.baseline)
    design = pd.read_csv(snakemake.input.design, comment="#").set_index("sid")
    rows, cands = [], []
    for path in snakemake.input.profiles:
        prof = read_profile(path)
        sid = int(prof.name.lstrip("s"))
        dims = flange_dimensions(prof)
        rows.append(
            {
                "sid": sid,
                "alpha1": design.at[sid, "alpha1"],
                "alpha2": design.at[sid, "alpha2"],
                **dims.as_mm(),
                **check_limits(dims, limits),
            }
        )
        cands.append(prof)
    bdims = flange_dimensions(base)
    rows.insert(
        0, {"sid": -1, "alpha1": float("nan"), "alpha2": float("nan"), **bdims.as_mm(), **check_limits(bdims, limits)}
    )
    table = pd.DataFrame(rows)
    table["en15313_ok"] = table[["Sh_ok", "Sd_ok", "qR_ok"]].all(axis=1)
    n_bad = int((~table["en15313_ok"]).sum())
    log.info("%d profiles, %d outside the EN 15313 limits %s", len(table), n_bad, limits)
    header = (
        f"EN 15313 dimensions of the baseline (sid = -1) and the RSFT candidates; limits (mm): {limits}\n"
        "Sh flange height, Sd flange thickness, qR flange slope measure; *_ok: within the limits"
    )
    write_csv_table(table, snakemake.output.table, header=header)
    write_parquet(table, snakemake.output.parquet, UNITS)
    plot_profile_overlay(base, cands, snakemake.output.overlay, labels=[p.name for p in cands])


run(snakemake, main)  # noqa: F821
