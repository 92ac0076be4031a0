# Module I, step 2: the baseline profile and its RSFT candidates, one job per sample, and their summary.


rule baseline_profile:
    input:
        profile=config["baseline"]["profile"] if baseline_is_file() else [],
    output:
        f"{RES}/profiles/baseline.csv",
    log:
        f"{LOGS}/baseline_profile.log",
    benchmark:
        f"{BENCH}/baseline_profile.tsv"
    params:
        spec=config["baseline"]["profile"],
        step_mm=config["baseline"]["step_mm"],
    script:
        "../scripts/baseline_profile.py"


rule profile:
    input:
        baseline=f"{RES}/profiles/baseline.csv",
    output:
        f"{RES}/profiles/s{{sid}}.csv",
    log:
        f"{LOGS}/profile/s{{sid}}.log",
    benchmark:
        f"{BENCH}/profile/s{{sid}}.tsv"
    params:
        alpha1=design_value("alpha1"),
        alpha2=design_value("alpha2"),
        step_mm=config["baseline"]["step_mm"],
    script:
        "../scripts/profile.py"


rule profile_summary:
    input:
        baseline=f"{RES}/profiles/baseline.csv",
        design=f"{RES}/design.csv",
        profiles=expand(f"{RES}/profiles/s{{sid}}.csv", sid=SIDS),
    output:
        table=f"{RES}/profiles/summary.csv",
        parquet=f"{RES}/profiles/summary.parquet",
        overlay=report(
            f"{RES}/profiles/overlay.png",
            caption="captions/overlay.rst",
            category="Profiles and contact geometry",
        ),
    log:
        f"{LOGS}/profile_summary.log",
    benchmark:
        f"{BENCH}/profile_summary.tsv"
    params:
        limits=config["profiles"]["en15313_limits"],
    script:
        "../scripts/profile_summary.py"


rule rsft_figure:
    input:
        baseline=f"{RES}/profiles/baseline.csv",
    output:
        report(
            f"{RES}/profiles/rsft_steps.png",
            caption="captions/rsft_steps.rst",
            category="Profiles and contact geometry",
        ),
    log:
        f"{LOGS}/rsft_figure.log",
    benchmark:
        f"{BENCH}/rsft_figure.tsv"
    params:
        alpha1=config["profiles"]["rsft_figure_alpha1"],
    script:
        "../scripts/rsft_figure.py"
