# dem: the contact laws inside a DEM engine (YADE): packing, bridges, every law's stiffness by
# the exact static solve, the reference law loaded in YADE beside it, moduli.
# YADE runs as a subprocess (`make yade` installs it).


FIGURE_TABLE.update(
    {
        "fig_dem": {"stage": "dem", "inputs": ["dem/moduli.nc"],
                    "claims": ["dem-closed-form-5pct", "dem-closed-form-1pct", "dem-law-cost", "dem-exact-yade"]},
        "fig_dem_cement": {"stage": "dem", "inputs": ["dem/cement/moduli.nc"],
                           "claims": ["dem-cement-dvorkin-5pct", "dem-cement-dvorkin-1pct", "dem-cement-closed-form",
                                      "dem-cement-effective-medium", "dem-cement-exact-yade"]},
    }
)
CLAIMS_TABLE.update(
    {
        "dem": {"stage": "dem", "set": "main", "judge": "stages.dem:judge_dem_claims", "inputs": ["dem/moduli.nc"]},
        "dem_cement": {"stage": "dem", "set": "cement", "judge": "stages.dem:judge_cement_claims",
                       "inputs": ["dem/cement/moduli.nc"]},
    }
)


from bindercontact.replication.stages.dem import CEMENT_REFERENCE as DEM_CEMENT_REFERENCE
from bindercontact.replication.stages.dem import REFERENCE as DEM_REFERENCE
from bindercontact.replication.stages.dem import YADE_SCENE

# The YADE chain (packing, bridges, loading) is the build's longest path: its jobs go first.
DEM_PRIORITY = 10


rule dem_packing:
    priority: DEM_PRIORITY
    input:
        package_file(*YADE_SCENE),
    output:
        nc=f"{RESULTS}/dem/packing.nc",
    params:
        builder="stages.dem:packing_dataset",
        cfg=section("dem.packing"),
    log:
        f"{LOGS}/dem_packing.log",
    benchmark:
        f"{BENCHMARKS}/dem_packing.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_bridges:
    priority: DEM_PRIORITY
    input:
        rules.dem_packing.output.nc,
    output:
        nc=f"{RESULTS}/dem/bridges.nc",
    params:
        builder="stages.dem:bridges_dataset",
        cfg=section("dem.bridges"),
    log:
        f"{LOGS}/dem_bridges.log",
    benchmark:
        f"{BENCHMARKS}/dem_bridges.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


# The exact static solve's settings (dem.loading.solver_tol) and YADE's loading settings (the
# rest of dem.loading), shared by both scenes.
DEM_EXACT_SOLVE = {"tol": config["dem"]["loading"]["solver_tol"]}
DEM_YADE_LOADING = {k: v for k, v in section("dem.loading").items() if k != "solver_tol"}


# Every law's stiffness from the exact static solve of the bonded network; YADE loads the
# reference law only, as the solve's cross-check.
rule dem_stiffness:
    input:
        rules.dem_bridges.output.nc,
    output:
        nc=f"{RESULTS}/dem/stiffness.nc",
    params:
        builder="stages.dem:stiffness_dataset",
        cfg=DEM_EXACT_SOLVE,
    log:
        f"{LOGS}/dem_stiffness.log",
    benchmark:
        f"{BENCHMARKS}/dem_stiffness.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_loading:
    priority: DEM_PRIORITY
    input:
        rules.dem_bridges.output.nc,
        package_file(*YADE_SCENE),
    output:
        nc=f"{RESULTS}/dem/loading.nc",
    params:
        builder="stages.dem:loading_dataset",
        cfg=DEM_YADE_LOADING | {"law": DEM_REFERENCE},
    log:
        f"{LOGS}/dem_loading.log",
    benchmark:
        f"{BENCHMARKS}/dem_loading.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_moduli:
    input:
        rules.dem_bridges.output.nc,
        rules.dem_stiffness.output.nc,
        rules.dem_loading.output.nc,
    output:
        nc=f"{RESULTS}/dem/moduli.nc",
    params:
        builder="stages.dem:moduli_dataset",
        cfg={},
    log:
        f"{LOGS}/dem_moduli.log",
    benchmark:
        f"{BENCHMARKS}/dem_moduli.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


# The cemented-sand scene: the same packing with its grains touching, cement at each
# contact, solved and loaded as the first scene (dem.loading's settings).
rule dem_cement_bridges:
    priority: DEM_PRIORITY
    input:
        rules.dem_packing.output.nc,
    output:
        nc=f"{RESULTS}/dem/cement/bridges.nc",
    params:
        builder="stages.dem:cement_bridges_dataset",
        cfg=section("dem.cement"),
    log:
        f"{LOGS}/dem_cement_bridges.log",
    benchmark:
        f"{BENCHMARKS}/dem_cement_bridges.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_cement_stiffness:
    input:
        rules.dem_cement_bridges.output.nc,
    output:
        nc=f"{RESULTS}/dem/cement/stiffness.nc",
    params:
        builder="stages.dem:stiffness_dataset",
        cfg=DEM_EXACT_SOLVE,
    log:
        f"{LOGS}/dem_cement_stiffness.log",
    benchmark:
        f"{BENCHMARKS}/dem_cement_stiffness.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_cement_loading:
    priority: DEM_PRIORITY
    input:
        rules.dem_cement_bridges.output.nc,
        package_file(*YADE_SCENE),
    output:
        nc=f"{RESULTS}/dem/cement/loading.nc",
    params:
        builder="stages.dem:loading_dataset",
        cfg=DEM_YADE_LOADING | {"law": DEM_CEMENT_REFERENCE},
    log:
        f"{LOGS}/dem_cement_loading.log",
    benchmark:
        f"{BENCHMARKS}/dem_cement_loading.tsv",
    conda:
        ENV
    script:
        "../scripts/dataset.py"


rule dem_cement_moduli:
    input:
        rules.dem_cement_bridges.output.nc,
        rules.dem_cement_stiffness.output.nc,
        rules.dem_cement_loading.output.nc,
    output:
        nc=f"{RESULTS}/dem/cement/moduli.nc",
    params:
        builder="stages.dem:cement_moduli_dataset",
        cfg={},
    log:
        f"{LOGS}/dem_cement_moduli.log",
    benchmark:
        f"{BENCHMARKS}/dem_cement_moduli.tsv",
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
