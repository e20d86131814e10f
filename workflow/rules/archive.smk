# Archived replication artifacts: `snakemake --cores 2 results/archive/NAME.tar.gz`.


rule archive:
    input:
        rules.all.input,
        config=rules.used_config.output.yaml,
        lock="requirements.lock",
    output:
        tar=f"{RESULTS}/archive/{{name}}.tar.gz",
    log:
        f"{LOGS}/archive_{{name}}.log",
    benchmark:
        f"{BENCHMARKS}/archive/{{name}}.tsv",
    conda:
        ENV
    script:
        "../scripts/archive.py"
