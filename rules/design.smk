# Module I, step 1: the design of experiments over (alpha1, alpha2).


rule design:
    input:
        table=config["design"]["file"] or [],
    output:
        f"{RES}/design.csv",
    log:
        f"{LOGS}/design.log",
    benchmark:
        f"{BENCH}/design.tsv"
    params:
        samples=config["design"]["samples"],
        bounds=config["design"]["bounds"],
        seed=config["seeds"]["design"],
    script:
        "../scripts/design.py"
