# normal: normal compliance, eq. (7): the Appendix A scheme and the accurate solver.


FIGURE_TABLE.update(
    {
        "fig_4": {"stage": "normal", "inputs": ["normal/sweep.nc"],
                  "claims": ["Fig4-agreement", "eq31-upper-bound", "eq39-lower-bound", "eq44-best-between-bounds"]},
        "fig_normal_convergence": {"stage": "normal", "inputs": ["normal/convergence.nc"],
                                   "claims": ["FigA-numerics-exact", "A-stability", "conclusions-singularity-care"]},
        "fig_stability": {"stage": "normal", "inputs": ["normal/stability.nc"], "claims": []},
    }
)
CLAIMS_TABLE.update(
    {
        "normal": {"stage": "normal", "set": "main", "judge": "stages.normal:judge_sweep_claims",
                   "inputs": ["normal/sweep.nc"]},
        "normal_scheme": {"stage": "normal", "set": "scheme", "judge": "stages.normal:judge_scheme_claims",
                          "inputs": ["normal/sweep.nc", "normal/convergence.nc"]},
        "normal_errata": {"stage": "normal", "set": "errata", "judge": "stages.normal:judge_errata_claims",
                          "inputs": ["normal/errata.nc"]},
    }
)


rule normal_sweep_chunk:
    output:
        nc=f"{RESULTS}/normal/chunks/sweep_d{{index}}.nc",
    params:
        builder="stages.normal:sweep_dataset",
        cfg=lambda wildcards: sweep_chunk_cfg("normal.sweep", wildcards.index),
    log:
        f"{LOGS}/normal_sweep_chunk_{{index}}.log",
    benchmark:
        f"{BENCHMARKS}/normal_sweep_chunk/{{index}}.tsv",
    conda:
        ENV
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
        cfg={"scene": section("scene"), "sweep": section("normal.sweep")},
    log:
        f"{LOGS}/normal_sweep.log",
    benchmark:
        f"{BENCHMARKS}/normal_sweep.tsv",
    conda:
        ENV
    script:
        "../scripts/gather.py"


rule normal_convergence:
    output:
        nc=f"{RESULTS}/normal/convergence.nc",
    params:
        builder="stages.normal:convergence_dataset",
        cfg=scene_params("normal.convergence"),
    log:
        f"{LOGS}/normal_convergence.log",
    benchmark:
        f"{BENCHMARKS}/normal_convergence.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule normal_stability:
    output:
        nc=f"{RESULTS}/normal/stability.nc",
    params:
        builder="stages.normal:stability_dataset",
        cfg=section("normal.stability") | {"nu1": config["scene"]["nu1"]},
    log:
        f"{LOGS}/normal_stability.log",
    benchmark:
        f"{BENCHMARKS}/normal_stability.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


# The printed forms of Appendix A against the intended scheme (the errata claims).
rule normal_errata:
    output:
        nc=f"{RESULTS}/normal/errata.nc",
    params:
        builder="stages.normal:errata_dataset",
        cfg=scene_params("normal.errata"),
    log:
        f"{LOGS}/normal_errata.log",
    benchmark:
        f"{BENCHMARKS}/normal_errata.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


# The benchmark also times a sweep over the Fig. 4 grid (normal.sweep.stiffness_ratio, scene.d).
rule normal_cost:
    output:
        nc=f"{RESULTS}/normal/cost.nc",
    params:
        cfg=scene_params("normal.cost") | {
            "sweep_stiffness_ratio": section("normal.sweep")["stiffness_ratio"],
            "sweep_d": config["scene"]["d"],
        },
    log:
        f"{LOGS}/normal_cost.log",
    benchmark:
        f"{BENCHMARKS}/normal_cost.tsv",
    conda:
        ENV
    script:
        "../scripts/bench_normal.py"


rule normal:
    input:
        rules.normal_sweep.output,
        rules.normal_convergence.output,
        rules.normal_stability.output,
        rules.normal_errata.output,
        rules.normal_cost.output,
        claims_of("normal"),
        figures_of("normal"),
