"""Draw one figure from a NetCDF file with a library plotting function."""
from bindercontact import io
from bindercontact.workflow_support import logged, resolve

with logged(snakemake):
    draw = resolve(snakemake.params.draw)
    draw(io.read_dataset(snakemake.input.nc), snakemake.output.fig, **snakemake.params.style)
