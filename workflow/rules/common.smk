# Shared settings of the rules: result folders and figure style.

RESULTS = "results"
FIGURES = f"{RESULTS}/figures"
CLAIMS = f"{RESULTS}/claims"
LOGS = f"{RESULTS}/logs"

# What the report collects: each stage's claims file and figures.
STAGE_CLAIMS = [
    f"{CLAIMS}/claims_{stage}.json"
    for stage in ("1", "2", "3", "4", "5", "5-coupling", "5-derivation", "adequacy")
]
STAGE_FIGURES = [
    f"{FIGURES}/{name}.png"
    for name in (
        "fig_A1", "fig_H", "fig_2", "fig_normal_convergence", "fig_stability",
        "fig_coupling", "fig_4", "fig_4_tangential", "fig_cost",
        "fig_adequacy", "fig_model_choice",
    )
]


def plot_style():
    """Figure-only settings: changing them reruns figure rules and nothing else."""
    return section("plot")


def section(name):
    """A config section with keys in sorted order, so that reordering keys in a
    config file does not look like a change of parameters to Snakemake."""

    def ordered(value):
        if isinstance(value, dict):
            return {k: ordered(value[k]) for k in sorted(value)}
        if isinstance(value, list):
            return [ordered(v) for v in value]
        return value

    return ordered(config[name])


def normal_sweep_cfg(index):
    """The sweep's settings for one chunk: one value of d of the Fig. 4 scene."""
    cfg = section("normal")
    return {
        "ratios": cfg["ratios"],
        "d_values": [config["scene"]["d"][int(index)]],
        "h0_over_a": config["scene"]["h0_over_a"],
        "nu1": config["scene"]["nu1"],
        "methods_resolution": cfg["methods_resolution"],
        "extreme_ratios": cfg["extreme_ratios"],
    }


def scene_params(name):
    """A stage-4 config section with the scene's h0/a and nu1 added."""
    return section(name) | {
        "h0_over_a": config["scene"]["h0_over_a"],
        "nu1": config["scene"]["nu1"],
    }


def tangential_sweep_cfg(index):
    """The tangential sweep's settings for one chunk: one value of d of the scene."""
    cfg = section("tangential")
    return {
        "ratios": cfg["ratios"],
        "d_values": [config["scene"]["d"][int(index)]],
        "h0_over_a": config["scene"]["h0_over_a"],
        "nu1": config["scene"]["nu1"],
        "extreme_ratios": cfg["extreme_ratios"],
        "resolution": cfg["resolution"],
    }
