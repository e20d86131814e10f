# Stage 6 (report part): the replication report from every stage's claims and figures.


rule report:
    input:
        claims=STAGE_CLAIMS,
        figures=STAGE_FIGURES,
    output:
        md=f"{RESULTS}/report/replication.md",
        html=f"{RESULTS}/report/replication.html",
        ledger=f"{RESULTS}/report/claims.json",
    log:
        f"{LOGS}/report.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/report.py"


rule used_config:
    output:
        yaml=f"{RESULTS}/report/config_used.yaml",
    params:
        cfg={name: section(name) for name in sorted(config)},
    log:
        f"{LOGS}/used_config.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/used_config.py"
