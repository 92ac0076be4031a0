# The rigid multibody vehicle on the virtual track: one run per profile at the design speed.


rule track_run:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        irregularities=f"{RES}/track/irregularities.h5",
    output:
        run=f"{RES}/runs/{{pid}}.h5",
        figure=f"{RES}/runs/{{pid}}.png",
    log:
        f"{LOGS}/track_run/{{pid}}.log",
    benchmark:
        f"{BENCH}/track_run/{{pid}}.tsv"
    conda:
        "../envs/wpfts.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        track=TRACK_PARAMS,
        track_cfg=config["track"],
        contact=config["contact"],
        vehicle=config["vehicle"],
        geometry=config["geometry"],
    script:
        "../scripts/track_run.py"
