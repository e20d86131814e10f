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
# What each heavy rule's cluster job asks for, beyond default-resources: runtime in
# minutes, memory in MB (measured here: each such job takes 2-40 s and under 1 GB; FEM
# jobs about 1 GB; the fastlaw tangential reference solves, up to 48 levels, peak near
# 2.7 GB, its benchmark of 10^6 contacts near 1.5 GB; the longest jobs took 2 minutes
# here, under load). Rules not listed get default-resources.
set-resources:
  normal_sweep_chunk: {runtime: 10, mem_mb: 1000}
  normal_convergence: {runtime: 10, mem_mb: 1000}
  normal_stability: {runtime: 10, mem_mb: 1000}
  normal_cost: {runtime: 15, mem_mb: 1000}
  tangential_sweep_chunk: {runtime: 15, mem_mb: 1500}
  tangential_coupling: {runtime: 15, mem_mb: 1500}
  tangential_convergence: {runtime: 15, mem_mb: 1500}
  tangential_cost: {runtime: 15, mem_mb: 1500}
  adequacy_dataset: {runtime: 20, mem_mb: 2000}
  adequacy_cost: {runtime: 10, mem_mb: 2000}
  envelope: {runtime: 10, mem_mb: 2000}
  model_choice: {runtime: 10, mem_mb: 2000}
  layer_table_chunk: {runtime: 10, mem_mb: 2000}
  layer_table_file: {runtime: 10, mem_mb: 2000}
  layer_table_slice: {runtime: 10, mem_mb: 2000}
  layer_table_validation: {runtime: 10, mem_mb: 2000}
  adequacy_map_chunk: {runtime: 30, mem_mb: 2000}
  adequacy_tangential: {runtime: 30, mem_mb: 3000}
  adequacy_layer_chunk: {runtime: 20, mem_mb: 2000}
  adequacy_layer_tangential_chunk: {runtime: 30, mem_mb: 3000}
  fastlaw_piece: {runtime: 15, mem_mb: 2000}
  fastlaw_reference: {runtime: 30, mem_mb: 4000}
  fastlaw_samples: {runtime: 15, mem_mb: 2000}
  fastlaw_corrected: {runtime: 10, mem_mb: 2000}
  fastlaw_validation: {runtime: 15, mem_mb: 4000}
  fastlaw_cost: {runtime: 15, mem_mb: 2000}
  rotation_twisting: {runtime: 10, mem_mb: 1000}
  dem_packing: {runtime: 10, mem_mb: 1000}
  dem_bridges: {runtime: 20, mem_mb: 1000}
  dem_loading: {runtime: 20, mem_mb: 1000}
  dem_cement_bridges: {runtime: 20, mem_mb: 1000}
  dem_cement_loading: {runtime: 20, mem_mb: 1000}
