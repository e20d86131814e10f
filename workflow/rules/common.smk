# Shared settings of the rules: result folders, the stages, the two registries (figures,
# claims sets) from which figures.smk and claims.smk generate their rules, and the config
# access that several stages share (section, the Fig. 4 scene). A helper that serves one
# stage lives in that stage's rule file.

from importlib import resources

RESULTS = "results"
FIGURES = f"{RESULTS}/figures"
CLAIMS = f"{RESULTS}/claims"
LOGS = f"{RESULTS}/logs"
BENCHMARKS = f"{RESULTS}/benchmarks"  # each job's wall time and memory (Snakemake's benchmark:)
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
    "rotation": "the joint's twisting: the torsion FEM and the closed-form twisting law",
    "dem": "the laws in a DEM packing (YADE)",
}

# Figures: name -> the stage it belongs to, its NetCDF inputs (under results/) and
# the claims it supports (the report shows it beside them). A figure is drawn by
# bindercontact.replication.stages.<stage>.figures.<name> and captioned by
# workflow/captions/<name>.rst. Each stage's rule file registers its own figures at
# its top; figures.smk generates their rules. Adding a figure: a function in the
# stage's figures module, a caption and one entry in the stage's rule file.
FIGURE_TABLE = {}

# Claims sets: file name (results/claims/claims_<name>.json) -> the stage, the set
# within the stage's ledger (data/claims/<stage>.yaml), the judging function
# (bindercontact.replication.<module>:<function>) and the NetCDF inputs it reads; the
# function gets the Datasets in this order, then their paths. Each stage's rule file
# registers its own claims sets at its top; claims.smk generates their rules.
CLAIMS_TABLE = {}


# The replication report's files (report.smk; the compare stage's target names them).
REPORT = {
    "md": f"{RESULTS}/report/replication.md",
    "html": f"{RESULTS}/report/replication.html",
    "ledger": f"{RESULTS}/report/claims.json",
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
