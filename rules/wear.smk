# Long-term wheel wear (paper Fig. 14): each profile worn over the mileage on the virtual track.


rule wear:
    input:
        profile=f"{RES}/profiles/{{pid}}.csv",
        irregularities=f"{RES}/track/irregularities.h5",
        vehicle_file=DATA["vehicle"],
        rail_files=DATA["rail"],
    output:
        summary=f"{RES}/wear/{{pid}}/summary.json",
        evolution=f"{RES}/wear/{{pid}}/evolution.parquet",
        depth=f"{RES}/wear/{{pid}}/depth.csv",
        worn=f"{RES}/wear/{{pid}}/worn.csv",
        figure=report(
            f"{RES}/wear/{{pid}}.png",
            caption="captions/wear.rst",
            category="Long-term wear",
            subcategory="{pid}",
        ),
    log:
        f"{LOGS}/wear/{{pid}}.log",
    benchmark:
        f"{BENCH}/wear/{{pid}}.tsv"
    threads: 1
    resources:
        mem_mb=2500,
    params:
        **track_run_params(config),
        cci=config["cci"],
        wear=config["wear"],
        seed=config["seeds"]["irregularities"],
        limits=config["profiles"]["en15313_limits"],
    script:
        "../scripts/wear.py"


rule wear_comparison:
    input:
        unpack(wear_inputs),
    output:
        table=f"{RES}/wear/comparison.csv",
        figure=report(
            f"{RES}/wear/comparison.png",
            caption="captions/wear_comparison.rst",
            category="Long-term wear",
        ),
    log:
        f"{LOGS}/wear_comparison.log",
    params:
        total_km=config["wear"]["total_km"],
    script:
        "../scripts/wear_comparison.py"
