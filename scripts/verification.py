"""Rule verification: every recommended profile simulated by the same per-profile rules as the samples;
predicted (RBF) against simulated objectives, and the simulated feasibility (EN 15313 dimensions, EN 14363
limits)."""

import numpy as np
import pandas as pd
from _helpers import run, stability_limit

from wpfts.assess.table import with_stability_limit
from wpfts.objectives import names as objective_names
from wpfts.profiles import check_limits, flange_dimensions, read_profile
from wpfts.scenarios import Scenario, blend, scenario_columns, scenario_table
from wpfts.tables import read_parquet, write_csv_table, write_parquet
from wpfts.wear.evolution import wear_rows


def _rows(paths):
    return pd.concat([read_parquet(p)[0] for p in paths], ignore_index=True) if paths else pd.DataFrame()


def _simulated(snakemake, suffix=""):
    """One scenario's simulated rows of the recommendations (its inputs named ``<part><suffix>``)."""
    sim = _rows(snakemake.input["track" + suffix])
    for part in ("cci", "stability", "rd"):
        sim = sim.merge(_rows(snakemake.input[part + suffix]), on="pid", how="left")
    if snakemake.input.wear:  # wear.profiles: all: the recommendations' simulated long-term wear (the base's)
        sim = sim.merge(wear_rows(snakemake.input.wear), on="pid", how="left")
    return with_stability_limit(sim, stability_limit(snakemake, suffix[1:]))


def main(snakemake, log):
    recs = pd.read_csv(snakemake.input.recommendations, comment="#")
    sim = None
    if len(recs) and getattr(snakemake.params, "scenarios", None) is None:
        sim = _simulated(snakemake)
    elif len(recs):  # simulated in every scenario: the aggregate (weights.aggregate) is what was predicted
        scenarios = [Scenario(s["name"], s["weight"], {}) for s in snakemake.params.scenarios]
        per = {sc.name: _simulated(snakemake, f"@{sc.name}") for sc in scenarios}
        sim = scenario_table(per, scenarios, blend(snakemake.params.aggregate), "pid", objective_names())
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
        # a case optimised on one scenario alone is held against its simulation in that scenario
        own = r.get("optimised_for", "all scenarios")
        if own != "all scenarios":
            row["optimised_for"] = own
        for c in objective_names():
            if c in s.index:
                pred = r.get(f"pred_{c}", np.nan)
                simulated = s[c] if own == "all scenarios" else s[f"{c}@{own}"]
                row[c] = simulated
                row[f"pred_{c}"] = pred
                long.append(
                    {
                        "rid": r.rid,
                        "case": r.case,
                        "objective": c,
                        "predicted": pred,
                        "simulated": simulated,
                        "relative_error": (pred - simulated) / simulated if simulated else np.nan,
                    }
                )
        row.update({k: s[k] for k in scenario_columns(sim, objective_names())})
        if "stability_ok" in s.index:  # profiles.vcr_margin: v_cr held to its limit (in every scenario)
            row.update(stability_ok=bool(s["stability_ok"]), vcr_reserve=s["vcr_reserve"])
        row["feasible"] = row["en15313_ok"] and row["safety_ok"] and row.get("stability_ok", True)
        wide.append(row)
    cols = ["rid", "case", "region", "alpha1", "alpha2", "status", "feasible"]  # kept when nothing was recommended
    write_parquet(pd.DataFrame(wide) if wide else pd.DataFrame(columns=cols), snakemake.output.table, {})
    write_csv_table(
        pd.DataFrame(long, columns=["rid", "case", "objective", "predicted", "simulated", "relative_error"]),
        snakemake.output.long,
        "predicted (RBF surrogate) against simulated objective of every recommended profile (with scenarios: the "
        "aggregate weights.aggregate names, or for a case optimised on one scenario alone its value there)",
    )
    log.info("%d recommendations verified", len(wide))


run(snakemake, main)  # noqa: F821
