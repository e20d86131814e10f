# rotation: the joint against rotation about its axis (twisting): the torsion FEM against
# its exact limits and for convergence, and the closed-form twisting law against it.


FIGURE_TABLE.update(
    {
        "fig_rotation_twisting": {"stage": "rotation", "inputs": ["rotation/twisting.nc"],
                                  "claims": ["twist-closed-form-1pct", "twist-closed-form-5pct"]},
    }
)
CLAIMS_TABLE.update(
    {
        "rotation": {"stage": "rotation", "set": "main", "judge": "stages.rotation:judge_twisting_claims",
                     "inputs": ["rotation/twisting.nc"]},
    }
)


rule rotation_twisting:
    output:
        nc=f"{RESULTS}/rotation/twisting.nc",
    params:
        builder="stages.rotation:twisting_dataset",
        cfg=section("rotation.twisting"),
    log:
        f"{LOGS}/rotation_twisting.log",
    benchmark:
        f"{BENCHMARKS}/rotation_twisting.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule rotation:
    input:
        rules.rotation_twisting.output,
        claims_of("rotation"),
        figures_of("rotation"),
