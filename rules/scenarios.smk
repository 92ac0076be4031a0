# Operating scenarios (config scenarios, issue 46): every profile's simulations once per scenario, by the same
# rules and scripts as the base's, with the scenario's config (wpfts.scenarios.scenario_config) as params and
# the results under {RES}/scenarios/{scn}/. A scenario that changes none of the keys a kind of job reads
# (wpfts.scenarios.DEPENDS: a wet rail has the base's contact tables) takes the base's files of that kind
# (scenario_res); the objective table and the verification join the scenarios (rules/objectives.smk).
# Scenario runs keep no run files and draw no per-profile figures; the long-term wear runs in the base only.

SCN = f"{RES}/scenarios/{{scn}}"
SCN_LOGS = f"{LOGS}/scenarios/{{scn}}"
SCN_BENCH = f"{BENCH}/scenarios/{{scn}}"
SCENARIO_NAMES = "|".join(re.escape(sc.name) for sc in SCENARIOS) or NEVER


use rule track as track_scenario with:
    output:
        layout=f"{SCN}/track/layout.csv",
        irregularities=f"{SCN}/track/irregularities.h5",
        figure=f"{SCN}/track/irregularities.png",
        layout_figure=f"{SCN}/track/layout.png",
    log:
        f"{SCN_LOGS}/track.log",
    benchmark:
        f"{SCN_BENCH}/track.tsv"
    wildcard_constraints:
        scn=SCENARIO_NAMES,
    params:
        **of_scenario(track_rule_params),


use rule contact_table as contact_table_scenario with:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        rail_files=scenario_rail_files,
    output:
        f"{SCN}/geometry/{{pid}}.h5",
    log:
        f"{SCN_LOGS}/contact_table/{{pid}}.log",
    benchmark:
        f"{SCN_BENCH}/contact_table/{{pid}}.tsv"
    wildcard_constraints:
        scn=SCENARIO_NAMES,
    params:
        **of_scenario(contact_table_params),


use rule track_run_objectives as track_run_objectives_scenario with:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        irregularities=scenario_file("track", "track/irregularities.h5"),
        vehicle_file=DATA["vehicle"],
        rail_files=scenario_rail_files,
        table=scenario_file("geometry", "geometry/{pid}.h5"),
    output:
        row=f"{SCN}/objectives/track/{{pid}}.parquet",
        distribution=f"{SCN}/objectives/track/{{pid}}_ydist.csv",
        cci_row=f"{SCN}/objectives/cci/{{pid}}.parquet",
    log:
        f"{SCN_LOGS}/track_run/{{pid}}.log",
    benchmark:
        f"{SCN_BENCH}/track_run/{{pid}}.tsv"
    wildcard_constraints:
        scn=SCENARIO_NAMES,
        pid=pid_pattern(),
    params:
        **of_scenario(track_run_params),
        **of_scenario(track_objectives_params),


use rule critical_speed as critical_speed_scenario with:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        vehicle_file=DATA["vehicle"],
        rail_files=scenario_rail_files,
    output:
        row=f"{SCN}/objectives/stability/{{pid}}.parquet",
    log:
        f"{SCN_LOGS}/critical_speed/{{pid}}.log",
    benchmark:
        f"{SCN_BENCH}/critical_speed/{{pid}}.tsv"
    wildcard_constraints:
        scn=SCENARIO_NAMES,
        pid=pid_pattern(),
    params:
        **of_scenario(critical_speed_params),


use rule rd as rd_scenario with:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        vehicle_file=DATA["vehicle"],
        rail_files=scenario_rail_files,
        wheelset_file=DATA["wheelset"],
        track_file=DATA["flexible_track"],
        oor_file=DATA["oor"],
    output:
        row=f"{SCN}/objectives/rd/{{pid}}.parquet",
        curves=f"{SCN}/objectives/rd/{{pid}}_oor.csv",
    log:
        f"{SCN_LOGS}/rd/{{pid}}.log",
    benchmark:
        f"{SCN_BENCH}/rd/{{pid}}.tsv"
    wildcard_constraints:
        scn=SCENARIO_NAMES,
        pid=pid_pattern(),
    params:
        **of_scenario(rd_params),


# ---- the single-scenario recommendation beside the robust one: each weight case optimised on the reference
# scenario (the first listed) alone; its recommendations (rid <case>__<scenario>-R<k>) are simulated in every
# scenario like the robust ones, so the report shows what robustness costs and buys
REFERENCE = SCENARIOS[0].name if SCENARIOS else None
REF = f"{RES}/optimisation/reference"


rule reference_table:
    input:
        table=f"{RES}/objectives/table.parquet",
    output:
        f"{REF}/table.parquet",
    log:
        f"{LOGS}/reference_table.log",
    params:
        scenario=REFERENCE,
    script:
        "../scripts/reference_table.py"


use rule surrogates as surrogates_reference with:
    input:
        table=f"{REF}/table.parquet",
    output:
        f"{REF}/surrogates.json",
    log:
        f"{LOGS}/reference/surrogates.log",
    benchmark:
        f"{BENCH}/reference/surrogates.tsv"


use rule recommend as recommend_reference with:
    input:
        table=f"{REF}/table.parquet",
        surrogates=f"{REF}/surrogates.json",
        baseline=f"{RES}/profiles/baseline.csv",
    output:
        json=f"{REF}/{{case}}.json",
        figure=f"{REF}/{{case}}.png",
    log:
        f"{LOGS}/reference/recommend/{{case}}.log",
    benchmark:
        f"{BENCH}/reference/recommend/{{case}}.tsv"
    params:
        # keyword params of a `use rule` are merged into the base rule's: the reference table has one scenario
        scenario=REFERENCE,
        scenarios=None,
        weights=None,
