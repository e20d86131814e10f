# bindercontact: executable replication of Zhu, Chang & Rish (1996).
# `snakemake --cores 2` rebuilds everything; `snakemake --cores 2 stage2` one stage.
import sys

from bindercontact.config import ConfigError, check_config


configfile: "config/config.yaml"


try:
    check_config(config, workflow.source_path("workflow/schemas/config.schema.yaml"))
except ConfigError as err:
    sys.exit(f"bindercontact: {err}")


include: "workflow/rules/common.smk"
include: "workflow/rules/kernel.smk"
include: "workflow/rules/hfunc.smk"
include: "workflow/rules/bounds.smk"
include: "workflow/rules/normal.smk"
include: "workflow/rules/tangential.smk"
include: "workflow/rules/adequacy.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/compare.smk"


rule all:
    default_target: True
    input:
        rules.stage1.input,
        rules.stage2.input,
        rules.stage3.input,
        rules.stage4.input,
        rules.stage5.input,
        rules.stage6.input,
        rules.adequacy_stage.input,
        rules.report.output,
        rules.used_config.output,


include: "workflow/rules/archive.smk"
