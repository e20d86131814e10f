# hfunc: H(d) from its defining integral, the fit of eq. (30) and its origin.


FIGURE_TABLE.update(
    {
        "fig_H": {"stage": "hfunc", "inputs": ["hfunc/H.nc"],
                  "claims": ["eq30-H0", "eq30-fit-accuracy", "eq30-upper-direction", "eq30-origin"]},
    }
)
CLAIMS_TABLE.update(
    {
        "hfunc": {"stage": "hfunc", "set": "main", "judge": "stages.hfunc:judge_hfunc_claims",
                  "inputs": ["hfunc/H.nc"]},
    }
)


rule hfunc_dataset:
    output:
        nc=f"{RESULTS}/hfunc/H.nc",
    params:
        builder="stages.hfunc:hfunc_dataset",
        cfg=section("hfunc"),
    log:
        f"{LOGS}/hfunc_dataset.log",
    benchmark:
        f"{BENCHMARKS}/hfunc_dataset.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule hfunc:
    input:
        rules.hfunc_dataset.output,
        claims_of("hfunc"),
        figures_of("hfunc"),
