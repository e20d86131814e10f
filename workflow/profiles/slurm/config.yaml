# Snakemake profile for running this workflow on a SLURM cluster through
# snakemake-executor-plugin-slurm (pinned in requirements.lock):
#   snakemake --workflow-profile workflow/profiles/slurm
# Every job of a rule that does work is one sbatch job (one task, one CPU); the light
# target rules (all, stage1, ...) run on the submitting host.
executor: slurm
jobs: 100
# The shared file system may show a job's outputs to the submitting host a little late.
latency-wait: 60
default-resources:
  runtime: 30       # minutes per job
  mem_mb: 2000
  cpus_per_task: 1
# Job status from squeue, which needs no accounting database (slurmdbd): finished jobs
# stay visible to squeue for MinJobAge (Slurm's default 300 s). When MinJobAge is below
# 3 x the first poll interval the plugin itself goes back to sacct.
slurm-status-command: squeue
# First status poll 10 s after a submission (the plugin's default is 40 s): these jobs
# are short, and every dependent job waits for the poll that sees its input finished.
slurm-init-seconds-before-status-checks: 10
