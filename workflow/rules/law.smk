# law: the contact law that chooses its model: the modelling-error envelopes of the reduced
# models from the layer model (package data: `envelope_package_data` writes the .npz that
# belongs in src/bindercontact/data/envelope/, `envelope_validation` checks that file
# against the rebuild), their validation, the law on the held-out FEM points, its map.


FIGURE_TABLE.update(
    {
        "fig_model_choice": {"stage": "law", "inputs": ["law/model_choice.nc"],
                             "claims": ["law-rtol-1pct", "law-rtol-5pct"]},
    }
)
CLAIMS_TABLE.update(
    {
        "law_envelope": {"stage": "law", "set": "envelope", "judge": "stages.law:judge_envelope_claims",
                         "inputs": ["law/envelope_validation.nc"]},
        "law": {"stage": "law", "set": "main", "judge": "stages.law:judge_contact_law_claims",
                "inputs": ["law/heldout.nc", "law/model_choice.nc"]},
    }
)


rule envelope:
    wildcard_constraints:
        problem="normal|tangential",
    output:
        nc=f"{LAW}/envelope_{{problem}}.nc",
    params:
        builder="stages.law:envelope_dataset",
        cfg=lambda wildcards: {"problem": wildcards.problem}
        | {k: v for k, v in section("law.envelope").items() if k in ("h0_over_a", "nu2", "log10_ratio", "d", "nu1")},
    log:
        f"{LOGS}/envelope_{{problem}}.log",
    benchmark:
        f"{BENCHMARKS}/envelope/{{problem}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule envelope_package_data:
    wildcard_constraints:
        problem="normal|tangential",
    input:
        f"{LAW}/envelope_{{problem}}.nc",
    output:
        npz=f"{LAW}/envelope/{{problem}}.npz",
    params:
        writer="stages.law:write_envelope",
        cfg={"margin": config["law"]["envelope"]["margin"]},
    log:
        f"{LOGS}/envelope_package_data_{{problem}}.log",
    benchmark:
        f"{BENCHMARKS}/envelope_package_data/{{problem}}.tsv",
    conda:
        ENV
    script:
        "../scripts/package_data.py"


rule envelope_tables:
    input:
        expand(rules.envelope_package_data.output.npz, problem=("normal", "tangential")),


rule envelope_validation:
    input:
        f"{LAW}/envelope_normal.nc",
        f"{LAW}/envelope_tangential.nc",
        rules.adequacy_layer.output.nc,
        rules.adequacy_layer_tangential.output.nc,
    output:
        nc=f"{LAW}/envelope_validation.nc",
    params:
        builder="stages.law:envelope_validation_dataset",
        cfg={k: config["law"]["envelope"][k] for k in ("n_points", "seed")},
    log:
        f"{LOGS}/envelope_validation.log",
    benchmark:
        f"{BENCHMARKS}/envelope_validation.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule law_heldout:
    input:
        rules.adequacy_layer.output.nc,
        rules.adequacy_layer_tangential.output.nc,
    output:
        nc=f"{LAW}/heldout.nc",
    params:
        builder="stages.law:law_heldout_dataset",
        cfg={"tolerances": config["law"]["model_choice"]["tolerances"]},
    log:
        f"{LOGS}/law_heldout.log",
    benchmark:
        f"{BENCHMARKS}/law_heldout.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule model_choice:
    output:
        nc=f"{LAW}/model_choice.nc",
    params:
        builder="stages.law:model_choice_dataset",
        cfg=section("law.model_choice"),
    log:
        f"{LOGS}/model_choice.log",
    benchmark:
        f"{BENCHMARKS}/model_choice.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule law:
    input:
        claims_of("law"),
        figures_of("law"),
