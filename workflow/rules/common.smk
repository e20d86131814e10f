# Shared settings of the rules: result folders and figure style.

RESULTS = "results"
FIGURES = f"{RESULTS}/figures"
CLAIMS = f"{RESULTS}/claims"
LOGS = f"{RESULTS}/logs"

# What the report collects: each stage's claims file and figures.
STAGE_CLAIMS = [f"{CLAIMS}/claims_{stage}.json" for stage in ("1", "2", "3")]
STAGE_FIGURES = [f"{FIGURES}/{name}.png" for name in ("fig_A1", "fig_H", "fig_2")]


def plot_style():
    """Figure-only settings: changing them reruns figure rules and nothing else."""
    return section("plot")


def section(name):
    """A config section with keys in sorted order, so that reordering keys in a
    config file does not look like a change of parameters to Snakemake."""

    def ordered(value):
        if isinstance(value, dict):
            return {k: ordered(value[k]) for k in sorted(value)}
        return value

    return ordered(config[name])
