# layer: the edge-aware layer model against FEM on held-out points (normal, tangential:
# `adequacy_layer*_chunk` jobs gathered by `adequacy_layer*`), and its tables.


include: "helpers/layer.smk"

FIGURE_TABLE.update(
    {
        "fig_adequacy_layer": {"stage": "layer", "inputs": ["layer/normal.nc"],
                               "claims": ["layer-normal-target", "layer-normal-band", "layer-normal-modes"]},
        "fig_adequacy_layer_tangential": {"stage": "layer", "inputs": ["layer/tangential.nc"],
                                          "claims": ["layer-tangential-target", "layer-tangential-band",
                                                     "layer-tangential-modes"]},
    }
)
CLAIMS_TABLE.update(
    {
        "layer": {"stage": "layer", "set": "main", "judge": "stages.layer:judge_layer_claims",
                  "inputs": ["layer/normal.nc"]},
        "layer_tangential": {"stage": "layer", "set": "tangential", "judge": "stages.layer:judge_layer_tangential_claims",
                             "inputs": ["layer/tangential.nc"]},
        "layer_table": {"stage": "layer", "set": "table", "judge": "stages.layer:judge_layer_table_claims",
                        "inputs": ["layer/table_validation.nc"]},
    }
)


rule adequacy_layer_chunk:
    output:
        nc=f"{LAYER}/chunks/normal_{{index}}.nc",
    params:
        builder="stages.layer:layer_validation_dataset",
        cfg=lambda wildcards: section("layer.validation.normal") | {"chunk": int(wildcards.index)},
    log:
        f"{LOGS}/adequacy_layer_chunk_{{index}}.log",
    benchmark:
        f"{BENCHMARKS}/adequacy_layer_chunk/{{index}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_layer:
    input:
        expand(
            f"{LAYER}/chunks/normal_{{index}}.nc",
            index=range(config["layer"]["validation"]["normal"]["n_chunks"]),
        ),
    output:
        nc=f"{LAYER}/normal.nc",
    params:
        dim="point",
        cfg=section("layer.validation.normal"),
    log:
        f"{LOGS}/adequacy_layer.log",
    benchmark:
        f"{BENCHMARKS}/adequacy_layer.tsv",
    conda:
        ENV
    script:
        "../scripts/gather.py"


rule adequacy_layer_tangential_chunk:
    output:
        nc=f"{LAYER}/chunks/tangential_{{index}}.nc",
    params:
        builder="stages.layer:layer_tangential_validation_dataset",
        cfg=lambda wildcards: section("layer.validation.tangential") | {"chunk": int(wildcards.index)},
    log:
        f"{LOGS}/adequacy_layer_tangential_chunk_{{index}}.log",
    benchmark:
        f"{BENCHMARKS}/adequacy_layer_tangential_chunk/{{index}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_layer_tangential:
    input:
        expand(
            f"{LAYER}/chunks/tangential_{{index}}.nc",
            index=range(config["layer"]["validation"]["tangential"]["n_chunks"]),
        ),
    output:
        nc=f"{LAYER}/tangential.nc",
    params:
        dim="point",
        cfg=section("layer.validation.tangential"),
    log:
        f"{LOGS}/adequacy_layer_tangential.log",
    benchmark:
        f"{BENCHMARKS}/adequacy_layer_tangential.tsv",
    conda:
        ENV
    script:
        "../scripts/gather.py"


# The layer model at closed-form cost (bindercontact.fastlaw.layer_interpolated): its table built
# from the layer model's node solves (`layer_table_chunk`, n_chunks jobs per problem),
# written by `layer_table_file` to results/ (never into the package: `make layer-tables`
# copies it to src/bindercontact/data/layer_table/); the full rebuild is the target
# `layer_tables`, not part of `all`. By default a seeded slice of the nodes is rebuilt
# (`layer_table_slice`) and, with held-out points, validates the package tables
# (`layer_table_validation`).


rule layer_table_chunk:
    wildcard_constraints:
        problem="normal|tangential",
        chunk=r"\d+",
    output:
        nc=f"{LAYER_TABLE}/nodes/{{problem}}_{{chunk}}.nc",
    params:
        builder="stages.layer:layer_table_chunk_dataset",
        cfg=lambda wildcards: {"problem": wildcards.problem, "counts": layer_table_counts(wildcards.problem),
                               "chunk": int(wildcards.chunk), "n_chunks": config["layer"]["table"]["n_chunks"]},
    log:
        f"{LOGS}/layer_table_chunk_{{problem}}_{{chunk}}.log",
    benchmark:
        f"{BENCHMARKS}/layer_table_chunk/{{problem}}_{{chunk}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule layer_table_file:
    wildcard_constraints:
        problem="normal|tangential",
    input:
        lambda wildcards: expand(f"{LAYER_TABLE}/nodes/{wildcards.problem}_{{chunk}}.nc",
                                 chunk=range(config["layer"]["table"]["n_chunks"])),
    output:
        npz=f"{LAYER_TABLE}/{{problem}}.npz",
    params:
        writer="stages.layer:write_layer_table",
        cfg={k: config["layer"]["table"][k] for k in ("calibration_points", "calibration_seed", "factor", "layer_margin")},
    log:
        f"{LOGS}/layer_table_file_{{problem}}.log",
    benchmark:
        f"{BENCHMARKS}/layer_table_file/{{problem}}.tsv",
    conda:
        ENV
    script:
        "../scripts/package_data.py"


rule layer_tables:
    input:
        expand(f"{LAYER_TABLE}/{{problem}}.npz", problem=("normal", "tangential")),


rule layer_table_slice:
    wildcard_constraints:
        problem="normal|tangential",
    output:
        nc=f"{LAYER_TABLE}/slice_{{problem}}.nc",
    params:
        builder="stages.layer:layer_table_slice_dataset",
        cfg=lambda wildcards: {"problem": wildcards.problem, "counts": layer_table_counts(wildcards.problem),
                               **section("layer.table.slice")},
    log:
        f"{LOGS}/layer_table_slice_{{problem}}.log",
    benchmark:
        f"{BENCHMARKS}/layer_table_slice/{{problem}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule layer_table_validation:
    input:
        expand(f"{LAYER_TABLE}/slice_{{problem}}.nc", problem=("normal", "tangential")),
    output:
        nc=f"{LAYER}/table_validation.nc",
    params:
        builder="stages.layer:layer_table_validation_dataset",
        cfg={k: config["layer"]["table"][k] for k in ("n_points", "seed", "timed_contacts", "timed_repeats")},
    log:
        f"{LOGS}/layer_table_validation.log",
    benchmark:
        f"{BENCHMARKS}/layer_table_validation.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule layer:
    input:
        rules.adequacy_layer.output,
        rules.adequacy_layer_tangential.output,
        claims_of("layer"),
        figures_of("layer"),
