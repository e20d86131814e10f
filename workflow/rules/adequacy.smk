# adequacy: the reduced models, normal (7) and tangential (10)-(14), against
# axisymmetric FEM; their cost; the larger FEM map.


include: "helpers/adequacy.smk"

FIGURE_TABLE.update(
    {
        "fig_adequacy": {"stage": "adequacy", "inputs": ["adequacy/adequacy.nc"],
                         "claims": ["adequacy-E1-modulus", "adequacy-E2-modulus", "adequacy-thin-layer-h0",
                                    "adequacy-validity-5pct", "adequacy-validity-1pct"]},
        "fig_adequacy_tangential": {"stage": "adequacy", "inputs": ["adequacy/tangential.nc"],
                                    "claims": ["adequacy-tangential-traction-only", "adequacy-tangential-validity-1pct",
                                               "adequacy-tangential-validity-5pct", "adequacy-tangential-closed-form"]},
    }
)
CLAIMS_TABLE.update(
    {
        "adequacy": {"stage": "adequacy", "set": "main", "judge": "stages.adequacy:judge_adequacy_claims",
                     "inputs": ["adequacy/adequacy.nc"]},
        "adequacy_tangential": {"stage": "adequacy", "set": "tangential",
                                "judge": "stages.adequacy:judge_tangential_adequacy_claims",
                                "inputs": ["adequacy/tangential.nc"]},
    }
)


rule adequacy_dataset:
    output:
        nc=f"{RESULTS}/adequacy/adequacy.nc",
    params:
        builder="stages.adequacy:adequacy_dataset",
        cfg=section("adequacy.normal") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_dataset.log",
    benchmark:
        f"{BENCHMARKS}/adequacy_dataset.tsv",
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
    benchmark:
        f"{BENCHMARKS}/adequacy_tangential.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy_cost:
    output:
        nc=f"{RESULTS}/adequacy/cost.nc",
    params:
        builder="stages.adequacy:cost_dataset",
        cfg=section("adequacy.cost") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/adequacy_cost.log",
    benchmark:
        f"{BENCHMARKS}/adequacy_cost.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule adequacy:
    input:
        rules.adequacy_dataset.output,
        rules.adequacy_tangential.output,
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
    benchmark:
        f"{BENCHMARKS}/adequacy_map_chunk/{{index}}.tsv",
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
    benchmark:
        f"{BENCHMARKS}/adequacy_map.tsv",
    conda:
        ENV
    script:
        "../scripts/gather.py"
