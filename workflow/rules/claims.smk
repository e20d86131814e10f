# One rule per claims set of CLAIMS_TABLE (common.smk): NetCDF in, verdicts (JSON) out.

for claims_name, claims_set in CLAIMS_TABLE.items():

    rule:
        name:
            f"claims_{claims_name}"
        input:
            results(*claims_set["inputs"]),
            package_file("data", "claims", f"{claims_set['stage']}.yaml"),
        output:
            json=f"{CLAIMS}/claims_{claims_name}.json",
        params:
            stage=claims_set["stage"],
            claims_set=claims_set["set"],
            judge=claims_set["judge"],
        log:
            f"{LOGS}/claims_{claims_name}.log",
        benchmark:
            f"{BENCHMARKS}/claims_{claims_name}.tsv",
        conda:
            ENV
        script:
            "../scripts/judge_claims.py"
