# Shared settings of the rules: result folders, the stages, the two registries (figures,
# claims sets) from which figures.smk and claims.smk generate their rules, and the config
# access that several stages share (section, the Fig. 4 scene). A helper that serves one
# stage lives in that stage's rule file.

from importlib import resources

RESULTS = "results"
FIGURES = f"{RESULTS}/figures"
CLAIMS = f"{RESULTS}/claims"
LOGS = f"{RESULTS}/logs"
ENV = "../envs/bindercontact.yaml"

# The stages, by topic, in the order the report shows them. The topic is the stage's
# one name: its library module (bindercontact.replication.stages.<topic>), its rule
# file, its target rule, its results folder and its claims file.
STAGES = {
    "kernel": "ring kernel I(k) and I_a(k)",
    "hfunc": "H(d)",
    "bounds": "bounds b1, b2",
    "normal": "normal compliance",
    "tangential": "tangential compliance",
    "compare": "accuracy against cost",
    "adequacy": "the reduced models against FEM",
    "layer": "the edge-aware layer model against FEM, and its tables",
    "law": "the contact law that chooses its model: envelopes and model choice",
    "fastlaw": "fast contact laws: the interpolated law and the corrected closed form",
    "dvorkin": "touching grains and Dvorkin's contact-cement law",
    "dem": "the laws in a DEM packing (YADE)",
}

# Figures: name -> the stage it belongs to, its NetCDF inputs (under results/) and
# the claims it supports (the report shows it beside them). A figure is drawn by
# bindercontact.replication.stages.<stage>.figures.<name> and captioned by
# workflow/captions/<name>.rst. Adding a figure: a function in the stage's figures
# module, a caption and one line here.
FIGURE_TABLE = {
    "fig_A1": {"stage": "kernel", "inputs": ["kernel/kernel.nc"],
               "claims": ["FigA1-approximation", "A1-bounds", "A4-endpoints"]},
    "fig_H": {"stage": "hfunc", "inputs": ["hfunc/H.nc"],
              "claims": ["eq30-H0", "eq30-fit-accuracy", "eq30-upper-direction", "eq30-origin"]},
    "fig_2": {"stage": "bounds", "inputs": ["bounds/b_curves.nc"],
              "claims": ["Fig2-b1-extreme", "Fig2-b2-extreme", "bound-gap-18-20"]},
    "fig_4": {"stage": "normal", "inputs": ["normal/sweep.nc"],
              "claims": ["Fig4-agreement", "eq31-upper-bound", "eq39-lower-bound", "eq44-best-between-bounds"]},
    "fig_normal_convergence": {"stage": "normal", "inputs": ["normal/convergence.nc"],
                               "claims": ["FigA-numerics-exact", "A-stability", "conclusions-singularity-care"]},
    "fig_stability": {"stage": "normal", "inputs": ["normal/stability.nc"], "claims": []},
    "fig_4_tangential": {"stage": "tangential", "inputs": ["tangential/sweep.nc"],
                         "claims": ["Fig4-tangential-agreement", "eq35-upper-bound", "eq41-lower-bound",
                                    "eq45-best-between-bounds"]},
    "fig_coupling": {"stage": "tangential", "inputs": ["tangential/coupling.nc"], "claims": ["eq12-nu-squared"]},
    "fig_cost": {"stage": "compare", "inputs": ["normal/cost.nc", "tangential/cost.nc", "fastlaw/cost.nc"],
                 "claims": ["fastlaw-throughput"]},
    "fig_adequacy": {"stage": "adequacy", "inputs": ["adequacy/adequacy.nc"],
                     "claims": ["adequacy-E1-modulus", "adequacy-E2-modulus", "adequacy-thin-layer-h0",
                                "adequacy-validity-5pct", "adequacy-validity-1pct"]},
    "fig_adequacy_tangential": {"stage": "adequacy", "inputs": ["adequacy/tangential.nc"],
                                "claims": ["adequacy-tangential-traction-only", "adequacy-tangential-validity-1pct",
                                           "adequacy-tangential-validity-5pct", "adequacy-tangential-closed-form"]},
    "fig_adequacy_layer": {"stage": "layer", "inputs": ["layer/normal.nc"],
                           "claims": ["layer-normal-target", "layer-normal-band", "layer-normal-modes"]},
    "fig_adequacy_layer_tangential": {"stage": "layer", "inputs": ["layer/tangential.nc"],
                                      "claims": ["layer-tangential-target", "layer-tangential-band",
                                                 "layer-tangential-modes"]},
    "fig_model_choice": {"stage": "law", "inputs": ["law/model_choice.nc"],
                         "claims": ["law-rtol-1pct", "law-rtol-5pct"]},
    "fig_fastlaw_validation": {"stage": "fastlaw", "inputs": ["fastlaw/validation.nc"],
                               "claims": ["fastlaw-interpolated-accuracy", "fastlaw-interpolated-bound",
                                          "fastlaw-corrected-accuracy", "fastlaw-corrected-bound"]},
    "fig_dvorkin_error": {"stage": "dvorkin", "inputs": ["dvorkin/factors.nc"],
                          "claims": ["dvorkin-Sn-accuracy", "dvorkin-St-accuracy", "dvorkin-rigid-bond-bound",
                                     "dvorkin-same-model"]},
    "fig_dvorkin_touching": {"stage": "dvorkin", "inputs": ["dvorkin/touching.nc"],
                             "claims": ["touching-connects", "touching-closed-form-log-decay",
                                        "touching-binder-term-vanishes", "touching-dvorkin-value"]},
    "fig_dvorkin_verification": {"stage": "dvorkin", "inputs": ["dvorkin/verification.nc"],
                                 "claims": ["spheres-convergence", "spheres-film-continuity", "spheres-axis-layer"]},
    "fig_dem": {"stage": "dem", "inputs": ["dem/moduli.nc"],
                "claims": ["dem-closed-form-5pct", "dem-closed-form-1pct", "dem-law-cost"]},
    "fig_dem_cement": {"stage": "dem", "inputs": ["dem/cement/moduli.nc"],
                       "claims": ["dem-cement-dvorkin-5pct", "dem-cement-dvorkin-1pct", "dem-cement-closed-form",
                                  "dem-cement-effective-medium"]},
}

# Claims sets: file name (results/claims/claims_<name>.json) -> the stage, the set
# within the stage's ledger (data/claims/<stage>.yaml), the judging function
# (bindercontact.replication.<module>:<function>) and the NetCDF inputs it reads; the
# function gets the Datasets in this order, then their paths.
CLAIMS_TABLE = {
    "kernel": {"stage": "kernel", "set": "main", "judge": "stages.kernel:judge_kernel_claims",
               "inputs": ["kernel/kernel.nc"]},
    "hfunc": {"stage": "hfunc", "set": "main", "judge": "stages.hfunc:judge_hfunc_claims",
              "inputs": ["hfunc/H.nc"]},
    "bounds": {"stage": "bounds", "set": "main", "judge": "stages.bounds:judge_bounds_claims",
               "inputs": ["bounds/b_curves.nc"]},
    "normal": {"stage": "normal", "set": "main", "judge": "stages.normal:judge_sweep_claims",
               "inputs": ["normal/sweep.nc"]},
    "normal_scheme": {"stage": "normal", "set": "scheme", "judge": "stages.normal:judge_scheme_claims",
                      "inputs": ["normal/sweep.nc", "normal/convergence.nc"]},
    "normal_errata": {"stage": "normal", "set": "errata", "judge": "stages.normal:judge_errata_claims",
                      "inputs": ["normal/errata.nc"]},
    "tangential": {"stage": "tangential", "set": "main", "judge": "stages.tangential:judge_sweep_claims",
                   "inputs": ["tangential/sweep.nc"]},
    "tangential_coupling": {"stage": "tangential", "set": "coupling",
                            "judge": "stages.tangential:judge_coupling_claims",
                            "inputs": ["tangential/coupling.nc"]},
    "tangential_derivation": {"stage": "tangential", "set": "derivation",
                              "judge": "stages.tangential:judge_derivation_claims",
                              "inputs": ["tangential/derivation.nc"]},
    "adequacy": {"stage": "adequacy", "set": "main", "judge": "stages.adequacy:judge_adequacy_claims",
                 "inputs": ["adequacy/adequacy.nc"]},
    "adequacy_tangential": {"stage": "adequacy", "set": "tangential",
                            "judge": "stages.adequacy:judge_tangential_adequacy_claims",
                            "inputs": ["adequacy/tangential.nc"]},
    "layer": {"stage": "layer", "set": "main", "judge": "stages.layer:judge_layer_claims",
              "inputs": ["layer/normal.nc"]},
    "layer_tangential": {"stage": "layer", "set": "tangential", "judge": "stages.layer:judge_layer_tangential_claims",
                         "inputs": ["layer/tangential.nc"]},
    "layer_table": {"stage": "layer", "set": "table", "judge": "stages.layer:judge_layer_table_claims",
                    "inputs": ["layer/table_validation.nc"]},
    "law_envelope": {"stage": "law", "set": "envelope", "judge": "stages.law:judge_envelope_claims",
                     "inputs": ["law/envelope_validation.nc"]},
    "law": {"stage": "law", "set": "main", "judge": "stages.law:judge_contact_law_claims",
            "inputs": ["law/heldout.nc", "law/model_choice.nc"]},
    "fastlaw": {"stage": "fastlaw", "set": "main", "judge": "stages.fastlaw:judge_fastlaw_claims",
                "inputs": ["fastlaw/validation.nc", "fastlaw/slice.nc"]},
    "fastlaw_cost": {"stage": "fastlaw", "set": "cost", "judge": "stages.fastlaw:judge_cost_claims",
                     "inputs": ["fastlaw/cost.nc"]},
    "dvorkin": {"stage": "dvorkin", "set": "main", "judge": "stages.dvorkin:judge_factors_claims",
                "inputs": ["dvorkin/factors.nc"]},
    "dvorkin_touching": {"stage": "dvorkin", "set": "touching", "judge": "stages.dvorkin:judge_touching_claims",
                         "inputs": ["dvorkin/touching.nc"]},
    "dvorkin_verification": {"stage": "dvorkin", "set": "verification",
                             "judge": "stages.dvorkin:judge_verification_claims",
                             "inputs": ["dvorkin/verification.nc"]},
    "dem": {"stage": "dem", "set": "main", "judge": "stages.dem:judge_dem_claims", "inputs": ["dem/moduli.nc"]},
    "dem_cement": {"stage": "dem", "set": "cement", "judge": "stages.dem:judge_cement_claims",
                   "inputs": ["dem/cement/moduli.nc"]},
}


# The stages' result folders that their rule files name.
LAYER = f"{RESULTS}/layer"
LAYER_TABLE = f"{LAYER}/table"
LAW = f"{RESULTS}/law"
FASTLAW = f"{RESULTS}/fastlaw"
FASTLAW_TABLES = f"{FASTLAW}/tables"


def package_file(*parts):
    """A file of the replication package (a claims ledger, the report's findings and
    templates, the YADE scene): given as an input of the rules that read it, so that
    editing it reruns them."""
    return str(resources.files("bindercontact.replication").joinpath(*parts))


def results(*paths):
    """Paths under the results folder."""
    return [f"{RESULTS}/{p}" for p in paths]


def figures_of(stage):
    """The figure files of one stage (from FIGURE_TABLE)."""
    return [f"{FIGURES}/{name}.png" for name, fig in FIGURE_TABLE.items() if fig["stage"] == stage]


def claims_of(stage):
    """The claims files of one stage (from CLAIMS_TABLE)."""
    return [f"{CLAIMS}/claims_{name}.json" for name, c in CLAIMS_TABLE.items() if c["stage"] == stage]


def plot_style():
    """Figure-only settings: changing them reruns figure rules and nothing else."""
    return section("plot")


def section(name):
    """A config section, named by its dotted path (``"adequacy.map"``), with keys in
    sorted order, so that reordering keys in a config file does not look like a change
    of parameters to Snakemake."""

    def ordered(value):
        if isinstance(value, dict):
            return {k: ordered(value[k]) for k in sorted(value)}
        if isinstance(value, list):
            return [ordered(v) for v in value]
        return value

    node = config
    for key in name.split("."):
        node = node[key]
    return ordered(node)


def scene():
    """The Fig. 4 scene's h0/a and nu1, which normal, tangential and adequacy share."""
    return {"h0_over_a": config["scene"]["h0_over_a"], "nu1": config["scene"]["nu1"]}


def scene_params(name):
    """A config section with the scene's h0/a and nu1 added."""
    return section(name) | scene()


def sweep_chunk_cfg(name, index):
    """One chunk of a stage's Fig. 4 sweep: the stage's sweep settings at one value of d."""
    return section(name) | scene() | {"d": [config["scene"]["d"][int(index)]]}
