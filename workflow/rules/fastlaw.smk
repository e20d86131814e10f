# fastlaw: the interpolated and corrected laws (package data) rebuilt from the solvers,
# validated at held-out points and timed at DEM scale.
#
# By default (target `fastlaw`, part of `all`): a slice of the tables (config
# fastlaw.slice) rebuilt and compared with the package data, the held-out validation,
# the benchmark, their claims and figure.
#
# The full rebuild of the package data is its own target, not part of `all`: one job
# per table piece and per chunk of reference points, meant for the SLURM profile, then
# `make tables` copies the result into src/bindercontact/data/tables:
#   snakemake --workflow-profile workflow/profiles/slurm fastlaw_tables


include: "helpers/fastlaw.smk"

FIGURE_TABLE.update(
    {
        "fig_fastlaw_validation": {"stage": "fastlaw", "inputs": ["fastlaw/validation.nc"],
                                   "claims": ["fastlaw-interpolated-accuracy", "fastlaw-interpolated-bound",
                                              "fastlaw-corrected-accuracy", "fastlaw-corrected-bound"]},
    }
)
CLAIMS_TABLE.update(
    {
        "fastlaw": {"stage": "fastlaw", "set": "main", "judge": "stages.fastlaw:judge_fastlaw_claims",
                    "inputs": ["fastlaw/validation.nc", "fastlaw/slice.nc"]},
        "fastlaw_cost": {"stage": "fastlaw", "set": "cost", "judge": "stages.fastlaw:judge_cost_claims",
                         "inputs": ["fastlaw/cost.nc"]},
    }
)


rule fastlaw_piece:
    wildcard_constraints:
        problem="normal|tangential",
        index=r"\d+",
    output:
        nc=f"{FASTLAW_TABLES}/pieces/{{problem}}_{{index}}.nc",
    params:
        builder="stages.fastlaw:piece_dataset",
        cfg=lambda wildcards: fastlaw_piece_cfg(wildcards.problem, wildcards.index),
    log:
        f"{LOGS}/fastlaw_piece_{{problem}}_{{index}}.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_piece/{{problem}}_{{index}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule fastlaw_samples:
    wildcard_constraints:
        problem="normal|tangential",
    output:
        nc=f"{FASTLAW_TABLES}/samples_{{problem}}.nc",
    params:
        builder="stages.fastlaw:samples_dataset",
        cfg=lambda wildcards: fastlaw_samples_cfg(wildcards.problem),
    log:
        f"{LOGS}/fastlaw_samples_{{problem}}.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_samples/{{problem}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule fastlaw_slice:
    input:
        [fastlaw_pieces(p, config["fastlaw"]["slice"][p]) for p in FASTLAW_PROBLEMS],
        [f"{FASTLAW_TABLES}/samples_{p}.nc" for p in config["fastlaw"]["slice"]["refit"]],
    output:
        nc=f"{FASTLAW}/slice.nc",
    params:
        builder="stages.fastlaw:slice_dataset",
        cfg={"tables": section("fastlaw")["tables"], "corrected": section("fastlaw")["corrected"]},
    log:
        f"{LOGS}/fastlaw_slice.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_slice.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule fastlaw_validation:
    output:
        nc=f"{FASTLAW}/validation.nc",
    params:
        builder="stages.fastlaw:validation_dataset",
        cfg=section("fastlaw")["validation"],
    log:
        f"{LOGS}/fastlaw_validation.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_validation.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule fastlaw_cost:
    output:
        nc=f"{FASTLAW}/cost.nc",
    params:
        builder="stages.fastlaw:cost_dataset",
        cfg=section("fastlaw")["cost"],
    log:
        f"{LOGS}/fastlaw_cost.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_cost.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule fastlaw:
    input:
        rules.fastlaw_slice.output,
        rules.fastlaw_validation.output,
        rules.fastlaw_cost.output,
        claims_of("fastlaw"),
        figures_of("fastlaw"),


# ------------------------------------------------ the full rebuild (not in `all`) ---


rule fastlaw_reference:
    wildcard_constraints:
        problem="normal|tangential",
        vset="[a-z]+",
        chunk=r"\d+",
    output:
        nc=f"{FASTLAW_TABLES}/reference/{{problem}}_{{vset}}_{{chunk}}.nc",
    params:
        builder="stages.fastlaw:reference_dataset",
        cfg=lambda wildcards: fastlaw_reference_cfg(wildcards.problem, wildcards.vset, wildcards.chunk),
    log:
        f"{LOGS}/fastlaw_reference_{{problem}}_{{vset}}_{{chunk}}.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_reference/{{problem}}_{{vset}}_{{chunk}}.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule fastlaw_table:
    wildcard_constraints:
        problem="normal|tangential",
    input:
        lambda wildcards: fastlaw_pieces(wildcards.problem),
        lambda wildcards: fastlaw_references(wildcards.problem),
    output:
        npz=f"{FASTLAW_TABLES}/{{problem}}_interpolated.npz",
    params:
        writer="stages.fastlaw:write_table",
        cfg=lambda wildcards: {"problem": wildcards.problem,
                               "validation": fastlaw_table_cfg(wildcards.problem)["validation"]},
    log:
        f"{LOGS}/fastlaw_table_{{problem}}.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_table/{{problem}}.tsv",
    conda:
        ENV
    script:
        "../scripts/package_data.py"


rule fastlaw_corrected:
    input:
        [f"{FASTLAW_TABLES}/samples_{p}.nc" for p in FASTLAW_PROBLEMS],
        [fastlaw_references(p) for p in FASTLAW_PROBLEMS],
        [fastlaw_pieces(p) for p in FASTLAW_PROBLEMS],
    output:
        json=f"{FASTLAW_TABLES}/corrected.json",
    params:
        writer="stages.fastlaw:write_corrected",
        cfg=section("fastlaw")["corrected"],
    log:
        f"{LOGS}/fastlaw_corrected.log",
    benchmark:
        f"{BENCHMARKS}/fastlaw_corrected.tsv",
    conda:
        ENV
    script:
        "../scripts/package_data.py"


rule fastlaw_tables:
    input:
        expand(f"{FASTLAW_TABLES}/{{problem}}_interpolated.npz", problem=FASTLAW_PROBLEMS),
        rules.fastlaw_corrected.output,
