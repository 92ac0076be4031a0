# The rigid multibody vehicle on the virtual track: one run per profile at the design speed.


rule track_run:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        irregularities=f"{RES}/track/irregularities.h5",
        vehicle_file=DATA["vehicle"],
        rail_files=DATA["rail"],
    output:
        run=f"{RES}/runs/{{pid}}.h5",
        figure=f"{RES}/runs/{{pid}}.png",
    log:
        f"{LOGS}/track_run/{{pid}}.log",
    benchmark:
        f"{BENCH}/track_run/{{pid}}.tsv"
    wildcard_constraints:
        pid=KEPT_RUNS,
    threads: 1
    resources:
        mem_mb=2000,
    params:
        track=TRACK_PARAMS,
        track_cfg=config["track"],
        contact=config["contact"],
        vehicle=VEHICLE_RUN,
        geometry=config["geometry"],
    script:
        "../scripts/track_run.py"


# the same run for the profiles whose run files are not kept (vehicle.keep_runs): deleted once processed
use rule track_run as track_run_temp with:
    output:
        run=temp(f"{RES}/runs/{{pid}}.h5"),
        figure=f"{RES}/runs/{{pid}}.png",
    wildcard_constraints:
        pid=TEMP_RUNS,


rule track_objectives:
    input:
        run=f"{RES}/runs/{{pid}}.h5",
        vehicle_file=DATA["vehicle"],
    output:
        row=f"{RES}/objectives/track/{{pid}}.parquet",
        distribution=f"{RES}/objectives/track/{{pid}}_ydist.csv",
        figure=report(
            f"{RES}/objectives/track/{{pid}}.png",
            caption="captions/track_objectives.rst",
            category="Track-run objectives",
            subcategory="{pid}",
        ),
    log:
        f"{LOGS}/track_objectives/{{pid}}.log",
    benchmark:
        f"{BENCH}/track_objectives/{{pid}}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        vehicle_file=config["vehicle"]["parameters"],
        include_spin=config["objectives"]["wear_include_spin"],
    script:
        "../scripts/track_objectives.py"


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
    threads: 1
    resources:
        mem_mb=1000,
    params:
        track=TRACK_PARAMS,
        contact=config["contact"],
        vehicle=VEHICLE_MODEL,
        geometry=config["geometry"],
        critical_speed=config["critical_speed"],
    script:
        "../scripts/critical_speed.py"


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
    threads: 1
    resources:
        mem_mb=1500,
    params:
        track=TRACK_PARAMS,
        contact=config["contact"],
        vehicle={**VEHICLE_MODEL, "speed_kmh": config["vehicle"]["speed_kmh"]},
        geometry=config["geometry"],
        rd=config["rd"],
    script:
        "../scripts/rd.py"
