# Stage 4: normal compliance, eq. (7): the Appendix A scheme and the accurate solver.


rule normal_sweep_chunk:
    output:
        nc=f"{RESULTS}/normal/chunks/sweep_d{{index}}.nc",
    params:
        builder="stage_normal:sweep_dataset",
        cfg=lambda wildcards: normal_sweep_cfg(wildcards.index),
    log:
        f"{LOGS}/normal_sweep_chunk_{{index}}.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule normal_sweep:
    input:
        expand(
            f"{RESULTS}/normal/chunks/sweep_d{{index}}.nc",
            index=range(len(config["scene"]["d"])),
        ),
    output:
        nc=f"{RESULTS}/normal/sweep.nc",
    params:
        dim="d",
        cfg={"scene": section("scene"), "normal": section("normal")},
    log:
        f"{LOGS}/normal_sweep.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/gather.py"


rule normal_claims:
    input:
        nc=rules.normal_sweep.output.nc,
    output:
        json=f"{CLAIMS}/claims_4.json",
    params:
        stage="4",
        judge="stage_normal:judge_sweep_claims",
    log:
        f"{LOGS}/normal_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule normal_convergence:
    output:
        nc=f"{RESULTS}/normal/convergence.nc",
    params:
        builder="stage_normal:convergence_dataset",
        cfg=scene_params("normal_convergence"),
    log:
        f"{LOGS}/normal_convergence.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule normal_stability:
    output:
        nc=f"{RESULTS}/normal/stability.nc",
    params:
        builder="stage_normal:stability_dataset",
        cfg=section("normal_stability") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/normal_stability.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule normal_cost:
    output:
        nc=f"{RESULTS}/normal/cost.nc",
    params:
        cfg=scene_params("normal_cost"),
    log:
        f"{LOGS}/normal_cost.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/bench_normal.py"


rule fig_normal_convergence:
    input:
        nc=rules.normal_convergence.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_normal_convergence.png",
            caption="../report/fig_normal_convergence.rst",
            category="Stage 4: normal compliance",
        ),
    params:
        draw="plotting:fig_normal_convergence",
        style=plot_style(),
    log:
        f"{LOGS}/fig_normal_convergence.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule fig_stability:
    input:
        nc=rules.normal_stability.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_stability.png",
            caption="../report/fig_stability.rst",
            category="Stage 4: normal compliance",
        ),
    params:
        draw="plotting:fig_stability",
        style=plot_style(),
    log:
        f"{LOGS}/fig_stability.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule stage4:
    input:
        rules.normal_sweep.output,
        rules.normal_claims.output,
        rules.normal_convergence.output,
        rules.normal_stability.output,
        rules.normal_cost.output,
        rules.fig_normal_convergence.output,
        rules.fig_stability.output,
