"""The DEM stage: the contact laws inside a discrete-element engine (YADE), and which law a scene needs.

A seeded periodic packing of polydisperse spheres (:mod:`.bridges`, a YADE run), a
binder bridge at every pair closer than a gap threshold, each bridge's geometry
(a, h0, d) from the two spheres and a binder volume, its kn and ks by every law
and their cost (:mod:`.bridges`); the packing's relaxed stiffness by every law from the
exact static solve of the bonded network (:mod:`bindercontact.dem.network`), giving the
effective Young's modulus and Poisson ratio, and the reference law loaded quasi-statically
in YADE as a cross-check of that solve (:mod:`.loading`); the figures (:mod:`.figures`) and
the verdicts (:mod:`.judges`). A second scene, cemented sand (:mod:`.cement`), takes the
same packing with its grains touching, cement at each contact (Dvorkin's geometry,
h0 = 0), loads it the same way and compares the exact grain law, its closed form and
Dvorkin's fit.
YADE runs as a subprocess (:mod:`.yade_run`; the scene is package data,
``data/yade/dem_scene.py``). SI units.
"""

import importlib

#: The laws, cheapest first: the closed-form estimates of :mod:`bindercontact.closed_form`
#: (normal and tangential), ``layer_interpolated``, the edge-aware model at closed-form cost
#: (:mod:`bindercontact.fastlaw.layer_interpolated`), and ``layer``, the edge-aware binder model
#: (:mod:`bindercontact.layer.normal`, :mod:`bindercontact.layer.tangential`), the reference.
#: Defined here, not in :mod:`.bridges`, so that the workflow reads them without
#: importing the stage's numerics (every cluster job parses the workflow twice).
#: The YADE scene script (package data of :mod:`bindercontact.replication`) that
#: :mod:`.yade_run` runs; the workflow gives it as an input of the rules that run YADE.
YADE_SCENE = ("data", "yade", "dem_scene.py")
LAWS = ("best", "corrected", "interpolated", "layer_interpolated", "layer")
REFERENCE = "layer"

#: The cemented-sand scene's laws (:mod:`.cement`), cheapest first: ``grain_closed_form``
#: (C1 + C2 over the actual gap, :mod:`bindercontact.grains.law`), ``dvorkin`` (Dvorkin's
#: fitted factors, open_petro_elastic) and ``grain``, the sphere-gap solver, the reference.
CEMENT_LAWS = ("grain_closed_form", "dvorkin", "grain")
CEMENT_REFERENCE = "grain"

#: Each public name and the submodule that defines it, imported on first use (PEP 562).
_EXPORTS = {
    "bridges_dataset": "bridges", "packing_dataset": "bridges",
    "pairs_within": "bridges", "fig_dem": "figures", "cheapest_law": "judges", "judge_dem_claims": "judges",
    "load_job": "loading", "loading_dataset": "loading", "moduli": "loading", "moduli_dataset": "loading",
    "law_moduli": "loading", "normal_moduli": "loading", "stiffness_dataset": "loading",
    "bulk_shear": "cement", "cement_bridges_dataset": "cement",
    "cement_moduli_dataset": "cement", "cement_radius": "cement", "dvorkin_compliances": "cement",
    "equivalent_radius": "cement", "grain_closed_form_compliances": "cement", "grain_compliances": "cement",
    "lens_volume": "cement", "touching_pairs": "cement", "uniform_strain_moduli": "cement", "fig_dem_cement": "figures",
    "judge_cement_claims": "judges",
    "YadeError": "yade_run", "run_scene": "yade_run", "yade_executable": "yade_run",
}

__all__ = ["CEMENT_LAWS", "CEMENT_REFERENCE", "LAWS", "REFERENCE", "YADE_SCENE", *sorted(_EXPORTS)]


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
