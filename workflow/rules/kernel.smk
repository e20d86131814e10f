# kernel: I(k) versus I_a(k), Fig. A1.


FIGURE_TABLE.update(
    {
        "fig_A1": {"stage": "kernel", "inputs": ["kernel/kernel.nc"],
                   "claims": ["FigA1-approximation", "A1-bounds", "A4-endpoints"]},
    }
)
CLAIMS_TABLE.update(
    {
        "kernel": {"stage": "kernel", "set": "main", "judge": "stages.kernel:judge_kernel_claims",
                   "inputs": ["kernel/kernel.nc"]},
    }
)


rule kernel_dataset:
    output:
        nc=f"{RESULTS}/kernel/kernel.nc",
    params:
        builder="stages.kernel:kernel_dataset",
        cfg=section("kernel"),
    log:
        f"{LOGS}/kernel_dataset.log",
    benchmark:
        f"{BENCHMARKS}/kernel_dataset.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule kernel:
    input:
        rules.kernel_dataset.output,
        claims_of("kernel"),
        figures_of("kernel"),
