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
        pid=pid_pattern(kept=True, figured=True),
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
        pid=pid_pattern(kept=False, figured=True),


# and for the profiles without figures (report.profile_figures)
use rule track_run as track_run_nofig with:
    output:
        run=f"{RES}/runs/{{pid}}.h5",
    wildcard_constraints:
        pid=pid_pattern(kept=True, figured=False),


use rule track_run as track_run_temp_nofig with:
    output:
        run=temp(f"{RES}/runs/{{pid}}.h5"),
    wildcard_constraints:
        pid=pid_pattern(kept=False, figured=False),
