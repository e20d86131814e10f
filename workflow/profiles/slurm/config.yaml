# Snakemake profile for running this workflow on a SLURM cluster through
# snakemake-executor-plugin-slurm (pinned in requirements.lock):
#   snakemake --workflow-profile workflow/profiles/slurm
# Every job of a rule that does work becomes one sbatch job (one task, one CPU); target
# rules without an action (all) finish on the submitting host. Account and partition are
# site settings: see the README, "Running on a SLURM cluster".
executor: slurm
jobs: 100
# Outputs are written under a temporary name and renamed, so a job killed mid-write
# (for example at its time limit) leaves nothing half-written: rerunning is safe.
rerun-incomplete: true
# The shared file system may show a job's outputs to the submitting host a little late.
latency-wait: 60
default-resources:
  runtime: 30       # minutes per job
  mem_mb: 2000
  cpus_per_task: 1
# Job states from squeue, which needs no accounting database (slurmdbd): a finished job
# stays visible to squeue for MinJobAge (Slurm's default 300 s). If MinJobAge is below
# 3 x the poll interval below, the plugin goes back to sacct by itself.
slurm-status-command: squeue
# Poll every 10 s while jobs keep finishing (the plugin's default is 40 s); the interval
# grows by 10 s after each poll that finds no job finished, up to 180 s. The jobs here
# are short and each dependent job waits for the poll that sees its inputs finished.
slurm-init-seconds-before-status-checks: 10
