# bindercontact: executable replication of Zhu, Chang & Rish (1996).
# `snakemake --cores 2` rebuilds everything; `snakemake --cores 2 hfunc` one stage.
import sys
from pathlib import Path

from bindercontact.replication.config import ConfigError, check_config


configfile: "config/config.yaml"


try:
    check_config(config, Path(workflow.basedir) / "workflow" / "schemas")
except ConfigError as err:
    sys.exit(f"bindercontact: {err}")


include: "workflow/rules/common.smk"
include: "workflow/rules/kernel.smk"
include: "workflow/rules/hfunc.smk"
include: "workflow/rules/bounds.smk"
include: "workflow/rules/normal.smk"
include: "workflow/rules/tangential.smk"
include: "workflow/rules/adequacy.smk"
include: "workflow/rules/layer.smk"
include: "workflow/rules/law.smk"
include: "workflow/rules/fastlaw.smk"
include: "workflow/rules/dvorkin.smk"
include: "workflow/rules/rotation.smk"
include: "workflow/rules/dem.smk"
include: "workflow/rules/compare.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        [getattr(rules, stage).input for stage in STAGES],
        rules.replication_report.output,
        rules.used_config.output,


include: "workflow/rules/archive.smk"
include: "workflow/rules/timing.smk"
