"""Judge one stage's claims from its NetCDF file and write the verdicts as JSON."""
from bindercontact import claims, io
from bindercontact.workflow_support import logged, resolve

with logged(snakemake):
    judge = resolve(snakemake.params.judge)
    records = judge(io.read_dataset(snakemake.input.nc), snakemake.input.nc)
    claims.write_claims(snakemake.params.stage, records, snakemake.output.json)
    for r in records:
        print(f"{r['id']}: {r['verdict']}")
