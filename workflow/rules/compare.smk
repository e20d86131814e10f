# Stage 6: the Fig. 4 comparison (normal and tangential) and the accuracy-versus-cost chart.


rule fig_4:
    input:
        nc=rules.normal_sweep.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_4.png",
            caption="../report/fig_4.rst",
            category="Stage 6: comparison",
        ),
    params:
        draw="plotting:fig_4",
        style=plot_style(),
    log:
        f"{LOGS}/fig_4.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule fig_4_tangential:
    input:
        nc=rules.tangential_sweep.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_4_tangential.png",
            caption="../report/fig_4_tangential.rst",
            category="Stage 6: comparison",
        ),
    params:
        draw="plotting:fig_4_tangential",
        style=plot_style(),
    log:
        f"{LOGS}/fig_4_tangential.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule fig_cost:
    input:
        rules.normal_cost.output.nc,
        rules.tangential_cost.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_cost.png",
            caption="../report/fig_cost.rst",
            category="Stage 6: comparison",
        ),
    params:
        draw="plotting:fig_cost",
        style=plot_style(),
    log:
        f"{LOGS}/fig_cost.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule stage6:
    input:
        rules.fig_4.output,
        rules.fig_4_tangential.output,
        rules.fig_cost.output,
        rules.report.output,
