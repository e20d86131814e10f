"""Build one stage's Dataset with a library function and write it as NetCDF."""
from bindercontact import io
from bindercontact.workflow_support import logged, resolve

with logged(snakemake):
    build = resolve(snakemake.params.builder)
    ds = build(**snakemake.params.cfg)
    io.write_dataset(ds, snakemake.output.nc, config=snakemake.params.cfg)
