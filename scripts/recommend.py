"""Rule recommend: one weight case on the objective table — adaptive × manual weights, RBF surrogate with
its leave-one-out error, PSO with the dense-grid check inside the feasible region; JSON and the response
figure. The EN 15313 limits hold for each recommended profile's own dimensions (computed on its RSFT profile of
the baseline), not only for their surrogates'."""

import json

from _helpers import run

from wpfts.errors import InputError
from wpfts.files import atomic_path
from wpfts.optimise.rbf import read_networks
from wpfts.optimise.recommend import exact_dimensions, recommend_profiles, usable_samples
from wpfts.profiles import read_profile
from wpfts.report.optimise import plot_message, plot_response
from wpfts.scenarios import Scenario, objective_kwargs
from wpfts.tables import read_parquet


def _robust(p) -> dict:
    """With scenarios, the objective over them (``weights.scenario_objective``)."""
    if getattr(p, "scenarios", None) is None:
        return {}
    return objective_kwargs([Scenario(s["name"], s["weight"], {}) for s in p.scenarios], p.weights)


def main(snakemake, log):
    p = snakemake.params
    case_name = snakemake.wildcards.case
    table, _ = read_parquet(snakemake.input.table)
    surrogates = read_networks(snakemake.input.surrogates)
    dims = exact_dimensions(read_profile(snakemake.input.baseline), p.step_mm * 1e-3)
    out = {"case": case_name, "weights": p.case}
    if (scenario := getattr(p, "scenario", None)) is not None:  # optimised on this scenario alone
        out["scenario"] = scenario
    try:
        res = recommend_profiles(
            table, p.case, p.bounds, p.seed, p.limits, surrogates=surrogates, dimensions=dims, **_robust(p)
        )
    except InputError as e:  # e.g. the case weighs an objective not computed yet: said, not fatal
        out.update(status="not computable", reason=str(e), recommendations=[])
        plot_message(snakemake.output.figure, f"weight case {case_name}: not computable\n{e}")
        log.warning("case %s: not computable: %s", case_name, e)
    else:
        out.update(
            status="ok" if res["recommendations"] else "no feasible recommendation",
            reason="",
            **{k: v for k, v in res.items() if not k.startswith("_")},
        )
        t = usable_samples(table)
        plot_response(
            res["_surrogate"],
            res["_feasible"],
            t[["alpha1", "alpha2"]].to_numpy(float),
            res["recommendations"],
            p.bounds,
            snakemake.output.figure,
            f"case {case_name}: {p.case}; LOO RMSE {res['loo_rmse']:.3g}",
        )
        for r in res["recommendations"]:
            log.info(
                "case %s, region %d: alpha1 %.5f, alpha2 %.5f, o %.4g",
                case_name,
                r["region"],
                r["alpha1"],
                r["alpha2"],
                r["predicted_o"],
            )
    with atomic_path(snakemake.output.json) as tmp:
        tmp.write_text(json.dumps(out, indent=1))


run(snakemake, main)  # noqa: F821
