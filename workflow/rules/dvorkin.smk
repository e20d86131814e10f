# dvorkin: Dvorkin's contact-cement law (rockphypy, open_petro_elastic) against the exact
# touching-grain model; the film-to-touching sweep; the sphere-gap solvers' evidence.


FIGURE_TABLE.update(
    {
        "fig_dvorkin_error": {"stage": "dvorkin", "inputs": ["dvorkin/factors.nc"],
                              "claims": ["dvorkin-Sn-accuracy", "dvorkin-St-accuracy", "dvorkin-rigid-bond-bound",
                                         "dvorkin-same-model"]},
        "fig_dvorkin_touching": {"stage": "dvorkin", "inputs": ["dvorkin/touching.nc"],
                                 "claims": ["touching-connects", "touching-closed-form-log-decay",
                                            "touching-binder-term-vanishes", "touching-dvorkin-value"]},
        "fig_dvorkin_verification": {"stage": "dvorkin", "inputs": ["dvorkin/verification.nc"],
                                     "claims": ["spheres-convergence", "spheres-film-continuity", "spheres-axis-layer"]},
    }
)
CLAIMS_TABLE.update(
    {
        "dvorkin": {"stage": "dvorkin", "set": "main", "judge": "stages.dvorkin:judge_factors_claims",
                    "inputs": ["dvorkin/factors.nc"]},
        "dvorkin_touching": {"stage": "dvorkin", "set": "touching", "judge": "stages.dvorkin:judge_touching_claims",
                             "inputs": ["dvorkin/touching.nc"]},
        "dvorkin_verification": {"stage": "dvorkin", "set": "verification",
                                 "judge": "stages.dvorkin:judge_verification_claims",
                                 "inputs": ["dvorkin/verification.nc"]},
    }
)


rule dvorkin_factors:
    output:
        nc=f"{RESULTS}/dvorkin/factors.nc",
    params:
        builder="stages.dvorkin:factors_dataset",
        cfg=section("dvorkin.factors"),
    log:
        f"{LOGS}/dvorkin_factors.log",
    benchmark:
        f"{BENCHMARKS}/dvorkin_factors.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dvorkin_touching:
    output:
        nc=f"{RESULTS}/dvorkin/touching.nc",
    params:
        builder="stages.dvorkin:touching_dataset",
        cfg=section("dvorkin.touching") | {k: section("dvorkin.factors")[k] for k in ("grain", "cements")},
    log:
        f"{LOGS}/dvorkin_touching.log",
    benchmark:
        f"{BENCHMARKS}/dvorkin_touching.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dvorkin_verification:
    output:
        nc=f"{RESULTS}/dvorkin/verification.nc",
    params:
        builder="stages.dvorkin:verification_dataset",
        cfg=section("dvorkin.verification"),
    log:
        f"{LOGS}/dvorkin_verification.log",
    benchmark:
        f"{BENCHMARKS}/dvorkin_verification.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dvorkin:
    input:
        rules.dvorkin_factors.output,
        rules.dvorkin_touching.output,
        rules.dvorkin_verification.output,
        claims_of("dvorkin"),
        figures_of("dvorkin"),
