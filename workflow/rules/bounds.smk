# Stage 3: b1 and b2 (Fig. 2), the bound-gap claim, Appendix B.


rule bounds:
    output:
        nc=f"{RESULTS}/bounds/b_curves.nc",
    params:
        builder="stage_bounds:bounds_dataset",
        cfg=section("bounds"),
    log:
        f"{LOGS}/bounds.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule bounds_claims:
    input:
        nc=rules.bounds.output.nc,
    output:
        json=f"{CLAIMS}/claims_3.json",
    params:
        stage="3",
        judge="stage_bounds:judge_bounds_claims",
    log:
        f"{LOGS}/bounds_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule fig_2:
    input:
        nc=rules.bounds.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_2.png",
            caption="../report/fig_2.rst",
            category="Stage 3: bounds",
        ),
    params:
        draw="plotting:fig_2",
        style=plot_style(),
    log:
        f"{LOGS}/fig_2.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule stage3:
    input:
        rules.bounds.output,
        rules.bounds_claims.output,
        rules.fig_2.output,
