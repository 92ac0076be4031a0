# Module II's output: every profile's objectives in one table.


rule objective_table:
    input:
        profiles=f"{RES}/profiles/summary.csv",
        track=expand(f"{RES}/objectives/track/{{pid}}.parquet", pid=PIDS),
        cci=expand(f"{RES}/objectives/cci/{{pid}}.parquet", pid=PIDS),
        stability=expand(f"{RES}/objectives/stability/{{pid}}.parquet", pid=PIDS),
        rd=expand(f"{RES}/objectives/rd/{{pid}}.parquet", pid=PIDS),
    output:
        parquet=f"{RES}/objectives/table.parquet",
        csv=f"{RES}/objectives/table.csv",
    log:
        f"{LOGS}/objective_table.log",
    benchmark:
        f"{BENCH}/objective_table.tsv"
    script:
        "../scripts/objective_table.py"
