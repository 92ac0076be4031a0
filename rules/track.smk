# The virtual track: design layout and irregularities, shared by every sample's track run.


rule track:
    input:
        irregularities=config["track"]["irregularities"]["file"] or [],
    output:
        layout=f"{RES}/track/layout.csv",
        irregularities=f"{RES}/track/irregularities.h5",
        figure=f"{RES}/track/irregularities.png",
        layout_figure=f"{RES}/track/layout.png",
    log:
        f"{LOGS}/track.log",
    benchmark:
        f"{BENCH}/track.tsv"
    params:
        curves=config["track"]["curves"],
        straight_m=config["track"]["straight_m"],
        transitions=config["track"]["transitions"],
        directions=config["track"]["directions"],
        spectrum=config["track"]["irregularities"]["spectrum"],
        step_m=config["track"]["irregularities"]["step_m"],
        wavelengths_m=config["track"]["irregularities"]["wavelengths_m"],
        seed=config["seeds"]["irregularities"],
    script:
        "../scripts/track.py"
