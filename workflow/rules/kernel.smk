# Stage 1: I(k) versus I_a(k), Fig. A1.


rule kernel_grid:
    output:
        nc=f"{RESULTS}/kernel/kernel.nc",
    params:
        builder="stage_kernel:kernel_dataset",
        cfg=section("kernel"),
    log:
        f"{LOGS}/kernel_grid.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule kernel_claims:
    input:
        nc=rules.kernel_grid.output.nc,
    output:
        json=f"{CLAIMS}/claims_1.json",
    params:
        stage="1",
        judge="stage_kernel:judge_kernel_claims",
    log:
        f"{LOGS}/kernel_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule fig_A1:
    input:
        nc=rules.kernel_grid.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_A1.png",
            caption="../report/fig_A1.rst",
            category="Stage 1: ring kernel",
        ),
    params:
        draw="plotting:fig_A1",
        style=plot_style(),
    log:
        f"{LOGS}/fig_A1.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule stage1:
    input:
        rules.kernel_grid.output,
        rules.kernel_claims.output,
        rules.fig_A1.output,
