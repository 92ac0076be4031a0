# Module II: every profile's objectives (the track run's, CCI, critical speed, RD) and the table of them all.


TRACK_OBJECTIVES_OUTPUT = dict(
    row=f"{RES}/objectives/track/{{pid}}.parquet",
    distribution=f"{RES}/objectives/track/{{pid}}_ydist.csv",
    cci_row=f"{RES}/objectives/cci/{{pid}}.parquet",
)
TRACK_OBJECTIVES_FIGURES = dict(
    figure=report(
        f"{RES}/objectives/track/{{pid}}.png",
        caption="captions/track_objectives.rst",
        category="Track-run objectives",
        subcategory="{pid}",
    ),
    cci_figure=report(
        f"{RES}/objectives/cci/{{pid}}.png",
        caption="captions/cci.rst",
        category="CCI",
        subcategory="{pid}",
    ),
)
TRACK_OBJECTIVES_PARAMS = track_objectives_params(config)


# the track run's eight objectives and, from its displacement distribution, the CCI, from a kept run file
# (one job: the CCI is milliseconds of work, a job of its own cost a process start per profile)
rule track_objectives:
    input:
        run=f"{RES}/runs/{{pid}}.h5",
        vehicle_file=DATA["vehicle"],
        table=f"{RES}/geometry/{{pid}}.h5",
    output:
        **TRACK_OBJECTIVES_OUTPUT,
        **TRACK_OBJECTIVES_FIGURES,
    log:
        f"{LOGS}/track_objectives/{{pid}}.log",
    benchmark:
        f"{BENCH}/track_objectives/{{pid}}.tsv"
    wildcard_constraints:
        pid=pid_pattern(kept=True, figured=True),
    threads: 1
    resources:
        mem_mb=2000,
    params:
        **TRACK_OBJECTIVES_PARAMS,
    script:
        "../scripts/track_objectives.py"


# the profiles without figures (report.profile_figures)
use rule track_objectives as track_objectives_nofig with:
    output:
        **TRACK_OBJECTIVES_OUTPUT,
    wildcard_constraints:
        pid=pid_pattern(kept=True, figured=False),


# the track run and its objectives in one job, for the runs whose files are not kept (vehicle.keep_runs): the
# same numbers as track_run + track_objectives (the channels at the file's precision; tested), without the run
# file (190 MB written, read once, deleted) or a second process start per profile. A change of the objectives'
# config re-runs these runs, as it re-ran the deleted temporary run files before
rule track_run_objectives:
    input:
        **TRACK_RUN_INPUT,
        table=f"{RES}/geometry/{{pid}}.h5",
    output:
        **TRACK_OBJECTIVES_OUTPUT,
        **TRACK_OBJECTIVES_FIGURES,
        run_figure=f"{RES}/runs/{{pid}}.png",
    log:
        f"{LOGS}/track_run/{{pid}}.log",
    benchmark:
        f"{BENCH}/track_run/{{pid}}.tsv"
    wildcard_constraints:
        pid=pid_pattern(kept=False, figured=True),
    threads: 1
    resources:
        mem_mb=2000,
    params:
        **TRACK_RUN_PARAMS,
        **TRACK_OBJECTIVES_PARAMS,
    script:
        "../scripts/track_run.py"


use rule track_run_objectives as track_run_objectives_nofig with:
    output:
        **TRACK_OBJECTIVES_OUTPUT,
    wildcard_constraints:
        pid=pid_pattern(kept=False, figured=False),


rule critical_speed:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        vehicle_file=DATA["vehicle"],
        rail_files=DATA["rail"],
    output:
        row=f"{RES}/objectives/stability/{{pid}}.parquet",
        figure=report(
            f"{RES}/objectives/stability/{{pid}}.png",
            caption="captions/stability.rst",
            category="Critical speed",
            subcategory="{pid}",
        ),
    log:
        f"{LOGS}/critical_speed/{{pid}}.log",
    benchmark:
        f"{BENCH}/critical_speed/{{pid}}.tsv"
    wildcard_constraints:
        pid=pid_pattern(figured=True),
    threads: 1
    resources:
        mem_mb=1000,
    params:
        **critical_speed_params(config),
    script:
        "../scripts/critical_speed.py"


use rule critical_speed as critical_speed_nofig with:
    output:
        row=f"{RES}/objectives/stability/{{pid}}.parquet",
    wildcard_constraints:
        pid=pid_pattern(figured=False),


rule rd:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        vehicle_file=DATA["vehicle"],
        rail_files=DATA["rail"],
        wheelset_file=DATA["wheelset"],
        track_file=DATA["flexible_track"],
        oor_file=DATA["oor"],
    output:
        row=f"{RES}/objectives/rd/{{pid}}.parquet",
        curves=f"{RES}/objectives/rd/{{pid}}_oor.csv",
        figure=report(
            f"{RES}/objectives/rd/{{pid}}.png",
            caption="captions/rd.rst",
            category="RD (rigid–flexible run)",
            subcategory="{pid}",
        ),
    log:
        f"{LOGS}/rd/{{pid}}.log",
    benchmark:
        f"{BENCH}/rd/{{pid}}.tsv"
    wildcard_constraints:
        pid=pid_pattern(figured=True),
    threads: 1
    resources:
        mem_mb=1500,
    params:
        **rd_params(config),
    script:
        "../scripts/rd.py"


use rule rd as rd_nofig with:
    output:
        row=f"{RES}/objectives/rd/{{pid}}.parquet",
        curves=f"{RES}/objectives/rd/{{pid}}_oor.csv",
    wildcard_constraints:
        pid=pid_pattern(figured=False),


rule objective_table:
    input:
        **per_scenario_inputs(PIDS, wear=ALL_WORN),
        profiles=f"{RES}/profiles/summary.csv",
    output:
        parquet=f"{RES}/objectives/table.parquet",
        csv=f"{RES}/objectives/table.csv",
    log:
        f"{LOGS}/objective_table.log",
    benchmark:
        f"{BENCH}/objective_table.tsv"
    params:
        **SCENARIO_PARAMS,
        **STABILITY_PARAMS,
    script:
        "../scripts/objective_table.py"
