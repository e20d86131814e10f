# dem: the contact laws inside a DEM engine (YADE): packing, bridges, loading per law, moduli.
# YADE runs as a subprocess (`make yade` installs it).


FIGURE_TABLE.update(
    {
        "fig_dem": {"stage": "dem", "inputs": ["dem/moduli.nc"],
                    "claims": ["dem-closed-form-5pct", "dem-closed-form-1pct", "dem-law-cost"]},
        "fig_dem_cement": {"stage": "dem", "inputs": ["dem/cement/moduli.nc"],
                           "claims": ["dem-cement-dvorkin-5pct", "dem-cement-dvorkin-1pct", "dem-cement-closed-form",
                                      "dem-cement-effective-medium"]},
    }
)
CLAIMS_TABLE.update(
    {
        "dem": {"stage": "dem", "set": "main", "judge": "stages.dem:judge_dem_claims", "inputs": ["dem/moduli.nc"]},
        "dem_cement": {"stage": "dem", "set": "cement", "judge": "stages.dem:judge_cement_claims",
                       "inputs": ["dem/cement/moduli.nc"]},
    }
)


from bindercontact.replication.stages.dem import CEMENT_LAWS as DEM_CEMENT_LAWS
from bindercontact.replication.stages.dem import LAWS as DEM_LAWS
from bindercontact.replication.stages.dem import YADE_SCENE


rule dem_packing:
    input:
        package_file(*YADE_SCENE),
    output:
        nc=f"{RESULTS}/dem/packing.nc",
    params:
        builder="stages.dem:packing_dataset",
        cfg=section("dem.packing"),
    log:
        f"{LOGS}/dem_packing.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_bridges:
    input:
        rules.dem_packing.output.nc,
    output:
        nc=f"{RESULTS}/dem/bridges.nc",
    params:
        builder="stages.dem:bridges_dataset",
        cfg=section("dem.bridges"),
    log:
        f"{LOGS}/dem_bridges.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_loading:
    input:
        rules.dem_bridges.output.nc,
        package_file(*YADE_SCENE),
    output:
        nc=f"{RESULTS}/dem/loading/{{law}}.nc",
    wildcard_constraints:
        law="|".join(DEM_LAWS),
    params:
        builder="stages.dem:loading_dataset",
        cfg=lambda wildcards: section("dem.loading") | {"law": wildcards.law},
    log:
        f"{LOGS}/dem_loading_{{law}}.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_moduli:
    input:
        rules.dem_bridges.output.nc,
        expand(f"{RESULTS}/dem/loading/{{law}}.nc", law=DEM_LAWS),
    output:
        nc=f"{RESULTS}/dem/moduli.nc",
    params:
        builder="stages.dem:moduli_dataset",
        cfg={},
    log:
        f"{LOGS}/dem_moduli.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


# The cemented-sand scene: the same packing with its grains touching, cement at each
# contact, loaded as the first scene (dem.loading's settings).
rule dem_cement_bridges:
    input:
        rules.dem_packing.output.nc,
    output:
        nc=f"{RESULTS}/dem/cement/bridges.nc",
    params:
        builder="stages.dem:cement_bridges_dataset",
        cfg=section("dem.cement"),
    log:
        f"{LOGS}/dem_cement_bridges.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_cement_loading:
    input:
        rules.dem_cement_bridges.output.nc,
        package_file(*YADE_SCENE),
    output:
        nc=f"{RESULTS}/dem/cement/loading/{{law}}.nc",
    wildcard_constraints:
        law="|".join(DEM_CEMENT_LAWS),
    params:
        builder="stages.dem:loading_dataset",
        cfg=lambda wildcards: section("dem.loading") | {"law": wildcards.law},
    log:
        f"{LOGS}/dem_cement_loading_{{law}}.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_cement_moduli:
    input:
        rules.dem_cement_bridges.output.nc,
        expand(f"{RESULTS}/dem/cement/loading/{{law}}.nc", law=DEM_CEMENT_LAWS),
    output:
        nc=f"{RESULTS}/dem/cement/moduli.nc",
    params:
        builder="stages.dem:cement_moduli_dataset",
        cfg={},
    log:
        f"{LOGS}/dem_cement_moduli.log",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem:
    input:
        rules.dem_moduli.output,
        rules.dem_cement_moduli.output,
        claims_of("dem"),
        figures_of("dem"),
