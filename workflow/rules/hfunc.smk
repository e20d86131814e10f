# Stage 2: H(d) from its defining integral, the fit of eq. (30) and its origin.


rule hfunc:
    output:
        nc=f"{RESULTS}/hfunc/H.nc",
    params:
        builder="stage_hfunc:hfunc_dataset",
        cfg=section("hfunc"),
    log:
        f"{LOGS}/hfunc.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule hfunc_claims:
    input:
        nc=rules.hfunc.output.nc,
    output:
        json=f"{CLAIMS}/claims_2.json",
    params:
        stage="2",
        judge="stage_hfunc:judge_hfunc_claims",
    log:
        f"{LOGS}/hfunc_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule fig_H:
    input:
        nc=rules.hfunc.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_H.png",
            caption="../report/fig_H.rst",
            category="Stage 2: H(d)",
        ),
    params:
        draw="plotting:fig_H",
        style=plot_style(),
    log:
        f"{LOGS}/fig_H.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule stage2:
    input:
        rules.hfunc.output,
        rules.hfunc_claims.output,
        rules.fig_H.output,
