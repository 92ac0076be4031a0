"""Rule verification: every recommended profile simulated by the same per-profile rules as the samples;
predicted (RBF) against simulated objectives, and the simulated feasibility (EN 15313 dimensions, EN 14363
limits)."""

import numpy as np
import pandas as pd
from _helpers import run

from wpfts.objectives import names as objective_names
from wpfts.profiles import check_limits, flange_dimensions, read_profile
from wpfts.tables import read_parquet, write_csv_table, write_parquet
from wpfts.wear.evolution import wear_rows


def _rows(paths):
    return pd.concat([read_parquet(p)[0] for p in paths], ignore_index=True) if paths else pd.DataFrame()


def main(snakemake, log):
    recs = pd.read_csv(snakemake.input.recommendations, comment="#")
    sim = None
    if len(recs):
        sim = _rows(snakemake.input.track)
        for part in (snakemake.input.cci, snakemake.input.stability, snakemake.input.rd):
            sim = sim.merge(_rows(part), on="pid", how="left")
        if snakemake.input.wear:  # wear.profiles: all: the recommendations' simulated long-term wear
            sim = sim.merge(wear_rows(snakemake.input.wear), on="pid", how="left")
    long, wide = [], []
    for _, r in recs.iterrows():
        pid = f"rec-{r.rid}"
        s = sim[sim.pid == pid].iloc[0]
        prof = read_profile(next(p for p in snakemake.input.profiles if p.endswith(f"/{pid}.csv")))
        dims = flange_dimensions(prof)
        ok = check_limits(dims, snakemake.params.limits)
        row = {
            "rid": r.rid,
            "case": r.case,
            "region": r.region,
            "alpha1": r.alpha1,
            "alpha2": r.alpha2,
            "status": s["status"],
            **dims.as_mm(),
            "en15313_ok": all(ok.values()),
            "safety_ok": bool(s.get("safety_ok", False)),
            "vcr_status": s.get("vcr_status", ""),
            "vcr_mode": s.get("vcr_mode", ""),
            "vcr_freq_Hz": s.get("vcr_freq_Hz", np.nan),
            "vcr_confirmed": s.get("vcr_confirmed", None),
        }
        for c in objective_names():
            if c in s.index:
                pred = r.get(f"pred_{c}", np.nan)
                row[c] = s[c]
                row[f"pred_{c}"] = pred
                long.append(
                    {
                        "rid": r.rid,
                        "case": r.case,
                        "objective": c,
                        "predicted": pred,
                        "simulated": s[c],
                        "relative_error": (pred - s[c]) / s[c] if s[c] else np.nan,
                    }
                )
        row["feasible"] = row["en15313_ok"] and row["safety_ok"]
        wide.append(row)
    cols = ["rid", "case", "region", "alpha1", "alpha2", "status", "feasible"]  # kept when nothing was recommended
    write_parquet(pd.DataFrame(wide) if wide else pd.DataFrame(columns=cols), snakemake.output.table, {})
    write_csv_table(
        pd.DataFrame(long, columns=["rid", "case", "objective", "predicted", "simulated", "relative_error"]),
        snakemake.output.long,
        "predicted (RBF surrogate) against simulated objective of every recommended profile",
    )
    log.info("%d recommendations verified", len(wide))


run(snakemake, main)  # noqa: F821
