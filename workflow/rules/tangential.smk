# tangential: eq. (12) as posed (scalar) and the full Cerruti (vector) model.


FIGURE_TABLE.update(
    {
        "fig_4_tangential": {"stage": "tangential", "inputs": ["tangential/sweep.nc"],
                             "claims": ["Fig4-tangential-agreement", "eq35-upper-bound", "eq41-lower-bound",
                                        "eq45-best-between-bounds"]},
        "fig_coupling": {"stage": "tangential", "inputs": ["tangential/coupling.nc"], "claims": ["eq12-nu-squared"]},
    }
)
CLAIMS_TABLE.update(
    {
        "tangential": {"stage": "tangential", "set": "main", "judge": "stages.tangential:judge_sweep_claims",
                       "inputs": ["tangential/sweep.nc"]},
        "tangential_coupling": {"stage": "tangential", "set": "coupling",
                                "judge": "stages.tangential:judge_coupling_claims",
                                "inputs": ["tangential/coupling.nc"]},
        "tangential_derivation": {"stage": "tangential", "set": "derivation",
                                  "judge": "stages.tangential:judge_derivation_claims",
                                  "inputs": ["tangential/derivation.nc"]},
    }
)


rule tangential_sweep_chunk:
    output:
        nc=f"{RESULTS}/tangential/chunks/sweep_d{{index}}.nc",
    params:
        builder="stages.tangential:sweep_dataset",
        cfg=lambda wildcards: sweep_chunk_cfg("tangential.sweep", wildcards.index),
    log:
        f"{LOGS}/tangential_sweep_chunk_{{index}}.log",
    benchmark:
        f"{BENCHMARKS}/tangential_sweep_chunk/{{index}}.tsv",
    conda:
        ENV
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
        cfg={"scene": section("scene"), "sweep": section("tangential.sweep")},
    log:
        f"{LOGS}/tangential_sweep.log",
    benchmark:
        f"{BENCHMARKS}/tangential_sweep.tsv",
    conda:
        ENV
    script:
        "../scripts/gather.py"


rule tangential_coupling:
    output:
        nc=f"{RESULTS}/tangential/coupling.nc",
    params:
        builder="stages.tangential:coupling_dataset",
        cfg=section("tangential.coupling") | {"h0_over_a": config["scene"]["h0_over_a"]},
    log:
        f"{LOGS}/tangential_coupling.log",
    benchmark:
        f"{BENCHMARKS}/tangential_coupling.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule tangential_derivation:
    output:
        nc=f"{RESULTS}/tangential/derivation.nc",
    params:
        builder="stages.tangential:derivation_dataset",
        cfg=scene_params("tangential.derivation"),
    log:
        f"{LOGS}/tangential_derivation.log",
    benchmark:
        f"{BENCHMARKS}/tangential_derivation.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule tangential_convergence:
    output:
        nc=f"{RESULTS}/tangential/convergence.nc",
    params:
        builder="stages.tangential:convergence_dataset",
        cfg=section("tangential.convergence"),
    log:
        f"{LOGS}/tangential_convergence.log",
    benchmark:
        f"{BENCHMARKS}/tangential_convergence.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule tangential_cost:
    output:
        nc=f"{RESULTS}/tangential/cost.nc",
    params:
        builder="stages.tangential:cost_dataset",
        cfg=section("tangential.cost"),
    log:
        f"{LOGS}/tangential_cost.log",
    benchmark:
        f"{BENCHMARKS}/tangential_cost.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule tangential:
    input:
        rules.tangential_sweep.output,
        rules.tangential_derivation.output,
        rules.tangential_convergence.output,
        rules.tangential_cost.output,
        claims_of("tangential"),
        figures_of("tangential"),
