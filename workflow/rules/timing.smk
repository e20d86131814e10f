# Where the build's time goes: every job's benchmark file (results/benchmarks, written by each
# rule's benchmark:) tabulated after a full build. Not part of `all`; after any part of the
# build, workflow/scripts/rule_times.py tabulates what has run so far.


rule rule_times:
    input:
        rules.all.input,
    output:
        jobs=f"{BENCHMARKS}/rule_times.csv",
        rules=f"{BENCHMARKS}/rule_times_by_rule.csv",
    log:
        f"{LOGS}/rule_times.log",
    benchmark:
        f"{BENCHMARKS}/rule_times.tsv",
    conda:
        ENV
    script:
        "../scripts/rule_times.py"
