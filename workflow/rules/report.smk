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
