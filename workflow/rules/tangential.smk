# Stage 5: tangential compliance, eq. (12) as posed (scalar) and the full Cerruti (vector) model.


rule tangential_sweep_chunk:
    output:
        nc=f"{RESULTS}/tangential/chunks/sweep_d{{index}}.nc",
    params:
        builder="stage_tangential:sweep_dataset",
        cfg=lambda wildcards: tangential_sweep_cfg(wildcards.index),
    log:
        f"{LOGS}/tangential_sweep_chunk_{{index}}.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule tangential_sweep:
    input:
        expand(
            f"{RESULTS}/tangential/chunks/sweep_d{{index}}.nc",
            index=range(len(config["scene"]["d"])),
        ),
    output:
        nc=f"{RESULTS}/tangential/sweep.nc",
    params:
        dim="d",
        cfg={"scene": section("scene"), "tangential": section("tangential")},
    log:
        f"{LOGS}/tangential_sweep.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/gather.py"


rule tangential_claims:
    input:
        nc=rules.tangential_sweep.output.nc,
    output:
        json=f"{CLAIMS}/claims_5.json",
    params:
        stage="5",
        judge="stage_tangential:judge_sweep_claims",
    log:
        f"{LOGS}/tangential_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule tangential_coupling:
    output:
        nc=f"{RESULTS}/tangential/coupling.nc",
    params:
        builder="stage_tangential:coupling_dataset",
        cfg=section("tangential_coupling") | {"h0_over_a": config["scene"]["h0_over_a"]},
    log:
        f"{LOGS}/tangential_coupling.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule tangential_coupling_claims:
    input:
        nc=rules.tangential_coupling.output.nc,
    output:
        json=f"{CLAIMS}/claims_5-coupling.json",
    params:
        stage="5-coupling",
        judge="stage_tangential:judge_coupling_claims",
    log:
        f"{LOGS}/tangential_coupling_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule tangential_derivation:
    output:
        nc=f"{RESULTS}/tangential/derivation.nc",
    params:
        builder="stage_tangential:derivation_dataset",
        cfg=scene_params("tangential_derivation"),
    log:
        f"{LOGS}/tangential_derivation.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule tangential_derivation_claims:
    input:
        nc=rules.tangential_derivation.output.nc,
    output:
        json=f"{CLAIMS}/claims_5-derivation.json",
    params:
        stage="5-derivation",
        judge="stage_tangential:judge_derivation_claims",
    log:
        f"{LOGS}/tangential_derivation_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule tangential_convergence:
    output:
        nc=f"{RESULTS}/tangential/convergence.nc",
    params:
        builder="stage_tangential:convergence_dataset",
        cfg=section("tangential_convergence"),
    log:
        f"{LOGS}/tangential_convergence.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule tangential_cost:
    output:
        nc=f"{RESULTS}/tangential/cost.nc",
    params:
        builder="stage_tangential:cost_dataset",
        cfg=section("tangential_cost"),
    log:
        f"{LOGS}/tangential_cost.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule fig_coupling:
    input:
        nc=rules.tangential_coupling.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_coupling.png",
            caption="../report/fig_coupling.rst",
            category="Stage 5: tangential compliance",
        ),
    params:
        draw="plotting:fig_coupling",
        style=plot_style(),
    log:
        f"{LOGS}/fig_coupling.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule stage5:
    input:
        rules.tangential_sweep.output,
        rules.tangential_claims.output,
        rules.tangential_coupling_claims.output,
        rules.tangential_derivation_claims.output,
        rules.tangential_convergence.output,
        rules.tangential_cost.output,
        rules.fig_coupling.output,
