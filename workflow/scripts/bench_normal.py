"""Benchmark the normal solvers (stage 4 cost dataset) and log the comparison table."""
from bindercontact import io
from bindercontact.stage_normal import cost_dataset, cost_table
from bindercontact.workflow_support import logged

with logged(snakemake):
    ds = cost_dataset(**snakemake.params.cfg)
    print(cost_table(ds), flush=True)
    io.write_dataset(ds, snakemake.output.nc, config=snakemake.params.cfg)
