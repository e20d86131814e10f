# adequacy: the reduced model (7) against axisymmetric FEM; the model-choice map.


rule adequacy_dataset:
    output:
        nc=f"{RESULTS}/adequacy/adequacy.nc",
    params:
        builder="stages.adequacy:adequacy_dataset",
        cfg=section("adequacy.normal") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_dataset.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_tangential:
    output:
        nc=f"{RESULTS}/adequacy/tangential.nc",
    params:
        builder="stages.adequacy:tangential_adequacy_dataset",
        cfg=section("adequacy.tangential") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_tangential.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_layer_chunk:
    output:
        nc=f"{RESULTS}/adequacy/layer_chunks/layer_{{index}}.nc",
    params:
        builder="stages.adequacy:layer_validation_dataset",
        cfg=lambda wildcards: section("layer.validation.normal") | {"chunk": int(wildcards.index)},
    log:
        f"{LOGS}/adequacy_layer_chunk_{{index}}.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_layer:
    input:
        expand(
            f"{RESULTS}/adequacy/layer_chunks/layer_{{index}}.nc",
            index=range(config["layer"]["validation"]["normal"]["n_chunks"]),
        ),
    output:
        nc=f"{RESULTS}/adequacy/layer.nc",
    params:
        dim="point",
        cfg=section("layer.validation.normal"),
    log:
        f"{LOGS}/adequacy_layer.log",
    conda:
        ENV
    script:
        "../scripts/gather.py"


rule adequacy_layer_tangential_chunk:
    output:
        nc=f"{RESULTS}/adequacy/layer_tangential_chunks/layer_{{index}}.nc",
    params:
        builder="stages.adequacy:layer_tangential_validation_dataset",
        cfg=lambda wildcards: section("layer.validation.tangential") | {"chunk": int(wildcards.index)},
    log:
        f"{LOGS}/adequacy_layer_tangential_chunk_{{index}}.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_layer_tangential:
    input:
        expand(
            f"{RESULTS}/adequacy/layer_tangential_chunks/layer_{{index}}.nc",
            index=range(config["layer"]["validation"]["tangential"]["n_chunks"]),
        ),
    output:
        nc=f"{RESULTS}/adequacy/layer_tangential.nc",
    params:
        dim="point",
        cfg=section("layer.validation.tangential"),
    log:
        f"{LOGS}/adequacy_layer_tangential.log",
    conda:
        ENV
    script:
        "../scripts/gather.py"


rule adequacy_cost:
    output:
        nc=f"{RESULTS}/adequacy/cost.nc",
    params:
        builder="stages.adequacy:cost_dataset",
        cfg=section("adequacy.cost") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_cost.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


# The contact law that chooses its model: the modelling-error envelopes of the reduced
# models from the layer model (package data: `envelope_package_data` writes the .npz that
# belongs in src/bindercontact/data/envelope/, `envelope_validation` checks that file
# against the rebuild), their validation, the law on the held-out FEM points, its map.


rule envelope:
    wildcard_constraints:
        problem="normal|tangential",
    output:
        nc=f"{RESULTS}/adequacy/envelope_{{problem}}.nc",
    params:
        builder="stages.adequacy:envelope_dataset",
        cfg=lambda wildcards: {"problem": wildcards.problem}
        | {k: v for k, v in section("law.envelope").items() if k in ("h0_over_a", "nu2", "log10_ratio", "d", "nu1")},
    log:
        f"{LOGS}/envelope_{{problem}}.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule envelope_package_data:
    wildcard_constraints:
        problem="normal|tangential",
    input:
        f"{RESULTS}/adequacy/envelope_{{problem}}.nc",
    output:
        npz=f"{RESULTS}/adequacy/envelope/{{problem}}.npz",
    params:
        writer="stages.adequacy:write_envelope",
        cfg={"margin": config["law"]["envelope"]["margin"]},
    log:
        f"{LOGS}/envelope_package_data_{{problem}}.log",
    conda:
        ENV
    script:
        "../scripts/package_data.py"


rule envelope_tables:
    input:
        expand(rules.envelope_package_data.output.npz, problem=("normal", "tangential")),


rule envelope_validation:
    input:
        f"{RESULTS}/adequacy/envelope_normal.nc",
        f"{RESULTS}/adequacy/envelope_tangential.nc",
        rules.adequacy_layer.output.nc,
        rules.adequacy_layer_tangential.output.nc,
    output:
        nc=f"{RESULTS}/adequacy/envelope_validation.nc",
    params:
        builder="stages.adequacy:envelope_validation_dataset",
        cfg={k: config["law"]["envelope"][k] for k in ("n_points", "seed")},
    log:
        f"{LOGS}/envelope_validation.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule law_heldout:
    input:
        rules.adequacy_layer.output.nc,
        rules.adequacy_layer_tangential.output.nc,
    output:
        nc=f"{RESULTS}/adequacy/law_heldout.nc",
    params:
        builder="stages.adequacy:law_heldout_dataset",
        cfg={"tolerances": config["law"]["model_choice"]["tolerances"]},
    log:
        f"{LOGS}/law_heldout.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule model_choice:
    output:
        nc=f"{RESULTS}/adequacy/model_choice.nc",
    params:
        builder="stages.adequacy:model_choice_dataset",
        cfg=section("law.model_choice"),
    log:
        f"{LOGS}/model_choice.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy:
    input:
        rules.adequacy_dataset.output,
        rules.adequacy_tangential.output,
        rules.adequacy_layer.output,
        rules.adequacy_layer_tangential.output,
        rules.adequacy_cost.output,
        claims_of("adequacy"),
        figures_of("adequacy"),


# The larger FEM map: its own target, not part of `all`, one job per value of h0/a,
# meant for the SLURM profile:
#   snakemake --workflow-profile workflow/profiles/slurm adequacy_map


rule adequacy_map_chunk:
    output:
        nc=f"{RESULTS}/adequacy/map_chunks/map_h{{index}}.nc",
    params:
        builder="stages.adequacy:sweep_dataset",
        cfg=lambda wildcards: map_chunk_cfg(wildcards.index),
    log:
        f"{LOGS}/adequacy_map_chunk_{{index}}.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_map:
    input:
        expand(
            f"{RESULTS}/adequacy/map_chunks/map_h{{index}}.nc",
            index=range(len(config["adequacy"]["map"]["h0_over_a"])),
        ),
    output:
        nc=f"{RESULTS}/adequacy/map.nc",
    params:
        dim="h0",
        cfg=section("adequacy.map") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_map.log",
    conda:
        ENV
    script:
        "../scripts/gather.py"
