# Shared settings of the rules: result folders and figure style.

RESULTS = "results"
FIGURES = f"{RESULTS}/figures"
CLAIMS = f"{RESULTS}/claims"
LOGS = f"{RESULTS}/logs"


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
