# bounds: b1 and b2 (Fig. 2), the bound-gap claim, Appendix B.


FIGURE_TABLE.update(
    {
        "fig_2": {"stage": "bounds", "inputs": ["bounds/b_curves.nc"],
                  "claims": ["Fig2-b1-extreme", "Fig2-b2-extreme", "bound-gap-18-20"]},
    }
)
CLAIMS_TABLE.update(
    {
        "bounds": {"stage": "bounds", "set": "main", "judge": "stages.bounds:judge_bounds_claims",
                   "inputs": ["bounds/b_curves.nc"]},
    }
)


rule bounds_dataset:
    output:
        nc=f"{RESULTS}/bounds/b_curves.nc",
    params:
        builder="stages.bounds:bounds_dataset",
        cfg=section("bounds"),
    log:
        f"{LOGS}/bounds_dataset.log",
    benchmark:
        f"{BENCHMARKS}/bounds_dataset.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule bounds:
    input:
        rules.bounds_dataset.output,
        claims_of("bounds"),
        figures_of("bounds"),
