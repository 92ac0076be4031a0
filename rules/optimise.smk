# Modules III and IV: weights, RBF surrogate and PSO per weight case; the recommended profiles simulated by
# the same per-profile rules as the samples (verification); the report.


rule surrogates:
    input:
        table=objective_table_for_surrogates,
    output:
        f"{RES}/optimisation/surrogates.json",
    log:
        f"{LOGS}/surrogates.log",
    benchmark:
        f"{BENCH}/surrogates.tsv"
    params:
        bounds=config["design"]["bounds"],
    script:
        "../scripts/surrogates.py"


rule recommend:
    input:
        table=f"{RES}/objectives/table.parquet",
        surrogates=f"{RES}/optimisation/surrogates.json",
        baseline=f"{RES}/profiles/baseline.csv",
    output:
        json=f"{RES}/optimisation/{{case}}.json",
        figure=report(
            f"{RES}/optimisation/{{case}}.png",
            caption="captions/recommend.rst",
            category="Optimisation",
            subcategory="{case}",
        ),
    log:
        f"{LOGS}/recommend/{{case}}.log",
    benchmark:
        f"{BENCH}/recommend/{{case}}.tsv"
    params:
        **OBJECTIVE_PARAMS,
        case=lambda wc: config["weights"]["cases"][wc.case],
        bounds=config["design"]["bounds"],
        seed=config["seeds"]["pso"],
        limits=config["profiles"]["en15313_limits"],
        step_mm=config["baseline"]["step_mm"],
    script:
        "../scripts/recommend.py"


checkpoint recommendations:
    input:
        expand(f"{RES}/optimisation/{{case}}.json", case=CASES),
        # with scenarios, each case optimised on the reference scenario alone too (rules/scenarios.smk)
        expand(f"{RES}/optimisation/reference/{{case}}.json", case=CASES if SCENARIOS else []),
    output:
        f"{RES}/optimisation/recommendations.csv",
    log:
        f"{LOGS}/recommendations.log",
    script:
        "../scripts/recommendations.py"


rule recommended_profile:
    input:
        baseline=f"{RES}/profiles/baseline.csv",
    output:
        f"{RES}/profiles/rec-{{rid}}.csv",
    log:
        f"{LOGS}/profile/rec-{{rid}}.log",
    params:
        alpha1=recommended_alpha("alpha1"),
        alpha2=recommended_alpha("alpha2"),
        step_mm=config["baseline"]["step_mm"],
    script:
        "../scripts/recommended_profile.py"


rule verification:
    input:
        unpack(verification_inputs),
    output:
        table=f"{RES}/optimisation/verification.parquet",
        long=f"{RES}/optimisation/verification.csv",
    log:
        f"{LOGS}/verification.log",
    params:
        **SCENARIO_PARAMS,
        **STABILITY_PARAMS,
        limits=config["profiles"]["en15313_limits"],
    script:
        "../scripts/verification.py"


rule run_config:
    output:
        f"{RES}/config.yaml",
    log:
        f"{LOGS}/run_config.log",
    localrule: True
    params:
        config=config,
    script:
        "../scripts/run_config.py"


rule pareto:
    input:
        table=f"{RES}/objectives/table.parquet",
        surrogates=f"{RES}/optimisation/surrogates.json",
        verification=f"{RES}/optimisation/verification.parquet",
        baseline=f"{RES}/profiles/baseline.csv",
    output:
        table=f"{RES}/optimisation/pareto.csv",
        figure=report(
            f"{RES}/optimisation/pareto.png",
            caption="captions/pareto.rst",
            category="Optimisation",
        ),
    log:
        f"{LOGS}/pareto.log",
    params:
        pair=config["weights"]["pareto"],
        bounds=config["design"]["bounds"],
        limits=config["profiles"]["en15313_limits"],
        step_mm=config["baseline"]["step_mm"],
    script:
        "../scripts/pareto.py"
