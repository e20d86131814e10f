# The replication report from every claims set and figure, and the config used.


rule replication_report:
    input:
        claims=[f"{CLAIMS}/claims_{name}.json" for name in CLAIMS_TABLE],
        figures=[f"{FIGURES}/{name}.png" for name in FIGURE_TABLE],
        captions=[f"workflow/captions/{name}.rst" for name in FIGURE_TABLE],
        findings=package_file("data", "report.yaml"),
        templates=[package_file("templates", name) for name in ("report.html.j2", "report.md.j2")],
    output:
        **REPORT,
    params:
        stages=STAGES,
        figures={name: {"stage": f["stage"], "claims": f["claims"]} for name, f in FIGURE_TABLE.items()},
    log:
        f"{LOGS}/replication_report.log",
    benchmark:
        f"{BENCHMARKS}/replication_report.tsv",
    conda:
        ENV
    script:
        "../scripts/report.py"


rule used_config:
    output:
        yaml=f"{RESULTS}/report/config_used.yaml",
    params:
        cfg={name: section(name) for name in sorted(config)},
    log:
        f"{LOGS}/used_config.log",
    benchmark:
        f"{BENCHMARKS}/used_config.tsv",
    conda:
        ENV
    script:
        "../scripts/used_config.py"
