# Model adequacy: the reduced model (7) against axisymmetric FEM; the model-choice map.


rule adequacy:
    output:
        nc=f"{RESULTS}/adequacy/adequacy.nc",
    params:
        builder="stage_adequacy:adequacy_dataset",
        cfg=section("adequacy") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule adequacy_cost:
    output:
        nc=f"{RESULTS}/adequacy/cost.nc",
    params:
        builder="stage_adequacy:cost_dataset",
        cfg=section("adequacy_cost") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_cost.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule model_choice:
    input:
        rules.adequacy.output.nc,
        rules.adequacy_cost.output.nc,
    output:
        nc=f"{RESULTS}/adequacy/model_choice.nc",
    params:
        builder="stage_adequacy:model_choice_dataset",
        cfg=section("model_choice"),
    log:
        f"{LOGS}/model_choice.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"


rule adequacy_claims:
    input:
        nc=rules.adequacy.output.nc,
    output:
        json=f"{CLAIMS}/claims_adequacy.json",
    params:
        stage="adequacy",
        judge="stage_adequacy:judge_adequacy_claims",
    log:
        f"{LOGS}/adequacy_claims.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/judge_claims.py"


rule fig_adequacy:
    input:
        nc=rules.adequacy.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_adequacy.png",
            caption="../report/fig_adequacy.rst",
            category="Model adequacy",
        ),
    params:
        draw="plotting:fig_adequacy",
        style=plot_style(),
    log:
        f"{LOGS}/fig_adequacy.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule fig_model_choice:
    input:
        nc=rules.model_choice.output.nc,
    output:
        fig=report(
            f"{FIGURES}/fig_model_choice.png",
            caption="../report/fig_model_choice.rst",
            category="Model adequacy",
        ),
    params:
        draw="plotting:fig_model_choice",
        style=plot_style(),
    log:
        f"{LOGS}/fig_model_choice.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/figure.py"


rule adequacy_stage:
    input:
        rules.adequacy.output,
        rules.adequacy_claims.output,
        rules.fig_adequacy.output,
        rules.fig_model_choice.output,


rule adequacy_map:
    # A larger FEM map (its own target, not part of `all`; meant for the SLURM profile):
    # snakemake --workflow-profile workflow/profiles/slurm adequacy_map
    output:
        nc=f"{RESULTS}/adequacy/map.nc",
    params:
        builder="stage_adequacy:sweep_dataset",
        cfg=section("adequacy_map") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_map.log",
    conda:
        "../envs/bindercontact.yaml"
    script:
        "../scripts/dataset.py"
