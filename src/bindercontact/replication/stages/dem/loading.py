r"""The bonded packing loaded: its exact relaxed stiffness per law, YADE's loading of the
reference law beside it, and the effective moduli.

Every law's stiffness comes from the exact static equilibrium of the bonded network
(:func:`bindercontact.dem.network.effective_stiffness`: the spheres, the cell, the bonds
and that law's kn, ks; free rotations, lever arms R - delta/2 as YADE's, rattlers left
out; conjugate gradients to ``tol``): the relaxed 6x6 stiffness D in Voigt order. The
bonds are linear and never break, so the packing's response is linear and D is all of it.
Its normal block D_kl (k, l = x, y, z: the stress sigma_kk of a uniaxial strain along l)
and that block's inverse S give the effective Young's moduli E_l = 1/S_ll and Poisson
ratios nu_kl = -S_kl/S_ll. E and nu are their averages over the axes (the packing is
isotropic up to its finite size; the spread is kept).

YADE (the engine that made the packing) loads the reference law only, as a cross-check:
a uniaxial strain eps along x, then y, then z (the other strains held at zero), ramped
over ``ramp_steps`` and held while the particles relax under local damping until YADE's
unbalanced force is below ``unbalanced``; its three stress states give the same normal
block, D_kl = sigma_kk / eps_l, which the exact solve must match (:func:`law_moduli`:
``yade_agreement``, the largest |D_ll(exact)/D_ll(YADE) - 1|).
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from bindercontact.dem.network import VOIGT, effective_stiffness
from bindercontact.replication.stages.dem.yade_run import run_scene

ONE = {"units": "1"}
VOIGT_NAMES = ["".join("xyz"[k] for k in pair) for pair in VOIGT]
#: How many of YADE's stopping checks (one every ``check_interval`` steps) a run's end may
#: move by on another machine: it stops at the first check below the unbalanced-force
#: threshold, and the springs' rounding (8e-10 relative under OPENBLAS_CORETYPE=Prescott)
#: moved that check by one (100 steps, the tiny scene's z loading); two are allowed.
STOP_CHECKS_SPREAD = 2


def load_job(bridges: xr.Dataset, law, strain, ramp_steps, check_interval, unbalanced, max_steps, damping,
             dt_safety, density) -> dict:
    """The YADE job of one law: spheres, bonds with that law's kn, ks, and the loading."""
    gap_max = float(bridges.gap.max())
    r_min = float(bridges.radius.min())
    return {
        "mode": "load", "cell": bridges.cell.values.tolist(), "pos": bridges.position.values.tolist(),
        "radius": bridges.radius.values.tolist(), "i": bridges.id1.values.tolist(), "j": bridges.id2.values.tolist(),
        "kn": bridges.kn.sel(law=law).values.tolist(), "ks": bridges.ks.sel(law=law).values.tolist(),
        "detection_factor": 1.0 + 1.01 * gap_max / (2.0 * r_min), "strain": strain, "ramp_steps": ramp_steps,
        "check_interval": check_interval, "unbalanced": unbalanced, "max_steps": max_steps, "damping": damping,
        "dt_safety": dt_safety, "density": density,
    }


def moduli(stress, strain):
    """(E per axis, nu matrix, D) from three uniaxial-strain states: stress[m] (3x3) at strain[m] (3x3).

    D[k, m] = stress[m]_kk / strain[m]_mm; nu[k, m] = -S[k, m]/S[m, m] with S = D^-1.
    """
    D = np.array([[stress[m][k][k] / strain[m][m][m] for m in range(3)] for k in range(3)])
    return (*normal_moduli(D), D)


def normal_moduli(D):
    """(E per axis, nu matrix) from the normal block D (3x3, D[k, l] = sigma_kk / eps_l):
    S = D^-1, E_l = 1/S_ll, nu[k, l] = -S[k, l]/S[l, l]."""
    S = np.linalg.inv(np.asarray(D, dtype=float))
    return 1.0 / np.diag(S), -S / np.diag(S)[None, :]


def stiffness_dataset(bridges: xr.Dataset, tol) -> xr.Dataset:
    """Every law's relaxed 6x6 stiffness of the bonded packing, from the exact static solve
    (module docstring), its affine part, the solver's record and wall time per law.

    ``tol``: conjugate gradients' tolerance on |K q + G e| / |G e| of each unit strain.
    """
    laws = [str(x) for x in bridges.law.values]
    args = (bridges.position.values, bridges.radius.values, bridges.cell.values, bridges.id1.values,
            bridges.id2.values)
    fields = {k: [] for k in ("D", "D_affine", "iterations", "residual", "asymmetry", "rattlers", "null_dofs",
                              "seconds")}
    for law in laws:
        t0 = time.perf_counter()
        r = effective_stiffness(*args, bridges.kn.sel(law=law).values, bridges.ks.sel(law=law).values,
                                method="cg", tol=tol)
        fields["seconds"].append(time.perf_counter() - t0)
        for key, value in (("D", r.stiffness), ("D_affine", r.affine_stiffness), ("iterations", r.iterations),
                           ("residual", r.residual), ("asymmetry", r.stress_asymmetry), ("rattlers", r.rattlers),
                           ("null_dofs", r.null_dofs)):
            fields[key].append(value)
    f = {k: np.array(v) for k, v in fields.items()}
    pa = {"units": "Pa"}
    return xr.Dataset(
        {
            "D": (("law", "voigt", "voigt_strain"), f["D"],
                  {**pa, "long_name": "relaxed stiffness, stress of each unit strain (Voigt, engineering shear)"}),
            "D_affine": (("law", "voigt", "voigt_strain"), f["D_affine"],
                         {**pa, "long_name": "affine (uniform-strain) stiffness, no fluctuation"}),
            "iterations": (("law", "voigt_strain"), f["iterations"],
                           {**ONE, "long_name": "conjugate-gradient iterations of each unit strain"}),
            "residual": (("law", "voigt_strain"), f["residual"],
                         {**ONE, "long_name": "|K q + G e| / |G e| of each unit strain's solve"}),
            "stress_asymmetry": (("law", "voigt_strain"), f["asymmetry"],
                                 {**ONE, "long_name": "|sigma - sigma^T| / |sigma| (zero at equilibrium)"}),
            "rattlers": ("law", f["rattlers"], {**ONE, "long_name": "spheres outside every cell-spanning cluster"}),
            "null_dofs": ("law", f["null_dofs"], {**ONE, "long_name": "zero-energy directions of single spheres"}),
            "solve_seconds": ("law", f["seconds"], {"units": "s", "long_name": "wall time of the exact solve"}),
        },
        coords={"law": ("law", laws, {**ONE, "long_name": "contact law"}),
                "voigt": ("voigt", VOIGT_NAMES, {**ONE, "long_name": "stress component (Voigt)"}),
                "voigt_strain": ("voigt_strain", VOIGT_NAMES, {**ONE, "long_name": "unit strain (Voigt)"})},
        attrs={"title": "Relaxed stiffness of the bonded packing by contact law (exact static solve)",
               "method": "cg", "tol": float(tol), "bonds": bridges.sizes["bridge"],
               "particles": bridges.sizes["particle"], "reference_law": bridges.attrs["reference_law"]},
    )


def loading_dataset(bridges: xr.Dataset, law, strain, ramp_steps, check_interval, unbalanced, max_steps, damping,
                    dt_safety, density) -> xr.Dataset:
    """The loading of one law in YADE: stresses, effective moduli, steps and run times.

    ``strain``: the imposed uniaxial strain (negative: compression); ``damping``:
    YADE's local damping; ``dt_safety``: fraction of the bonds' critical time step;
    ``density``: particle density (kg/m^3; quasi-static, it sets only the time scale).
    """
    out = run_scene(load_job(bridges, law, strain, ramp_steps, check_interval, unbalanced, max_steps, damping,
                             dt_safety, density))
    E, nu, D = moduli(out["stress"], out["strain"])
    off = ~np.eye(3, dtype=bool)
    axis = {"dims": "axis"}
    return xr.Dataset(
        {
            "E_axis": (axis["dims"], E, {"units": "Pa", "long_name": "effective Young's modulus along the axis"}),
            "E": ((), E.mean(), {"units": "Pa", "long_name": "effective Young's modulus (mean over axes)"}),
            "nu": ((), nu[off].mean(), {**ONE, "long_name": "effective Poisson ratio (mean of nu_kl, k != l)"}),
            "nu_spread": ((), np.ptp(nu[off]), {**ONE, "long_name": "spread of nu_kl over the axes"}),
            "D": (("axis_k", "axis"), D, {"units": "Pa", "long_name": "normal stiffness block sigma_kk/eps_l"}),
            "steps": (axis["dims"], np.array(out["steps"]),
                      {**ONE, "long_name": "DEM steps of the run",
                       "reproducible_atol": float(STOP_CHECKS_SPREAD * check_interval)}),
            "run_seconds": (axis["dims"], np.array(out["seconds"]), {"units": "s",
                                                                     "long_name": "YADE run time (steps only)"}),
            "unbalanced": (axis["dims"], np.array(out["unbalanced"]), {**ONE, "long_name": "final unbalanced force"}),
            "bonds_end": (axis["dims"], np.array(out["bonds_end"]), {**ONE, "long_name": "interactions at the end"}),
            "wall_seconds": ((), float(out["wall_seconds"]), {"units": "s", "long_name": "YADE subprocess wall time"}),
        },
        coords={"axis": ("axis", ["x", "y", "z"], {**ONE, "long_name": "loaded axis"}),
                "axis_k": ("axis_k", ["x", "y", "z"], {**ONE, "long_name": "stress component"})},
        attrs={"title": f"Quasi-static uniaxial-strain loading in YADE, law {law}", "law": law,
               "bonds": int(out["bonds"]), "dt": float(out["dt"]), "strain": strain, "unbalanced": unbalanced},
    )


def law_moduli(bridges: xr.Dataset, stiffness: xr.Dataset, loading: xr.Dataset) -> xr.Dataset:
    """The effective moduli of every law from the exact solve (``stiffness``), their differences
    from the reference law, the costs, and YADE's loading of the reference law (``loading``)
    against the exact solve (either scene: ``bridges`` names its reference law and each law's
    cost per bridge)."""
    laws = [str(x) for x in stiffness.law.values]
    reference = bridges.attrs["reference_law"]
    if loading.attrs["law"] != reference:
        raise ValueError(f"YADE's loading is of law {loading.attrs['law']!r} (allowed: the reference law "
                         f"{reference!r})")
    ref = laws.index(reference)
    normal = stiffness.D.values[:, :3, :3]
    E_axis, nu_kl = zip(*(normal_moduli(D) for D in normal))
    E_axis, nu_kl = np.array(E_axis), np.array(nu_kl)
    off = ~np.eye(3, dtype=bool)
    E, nu = E_axis.mean(axis=1), nu_kl[:, off].mean(axis=1)
    n_bridges = bridges.sizes["bridge"]
    yade_D = loading.D.values
    yade_E, yade_nu = normal_moduli(yade_D)
    diag_rel = np.diag(normal[ref]) / np.diag(yade_D) - 1
    yade_run = float(loading.run_seconds.sum())
    yade_steps = int(loading.steps.sum())
    cost = bridges.seconds_per_bridge.sel(law=laws).values
    law = {"dims": "law"}
    axis = {"dims": "axis"}
    return xr.Dataset(
        {
            "E": (law["dims"], E, {"units": "Pa", "long_name": "effective Young's modulus (mean over axes)"}),
            "nu": (law["dims"], nu, {**ONE, "long_name": "effective Poisson ratio (mean of nu_kl, k != l)"}),
            "E_rel_diff": (law["dims"], E / E[ref] - 1, {**ONE, "long_name": "E relative to the reference law"}),
            "nu_diff": (law["dims"], nu - nu[ref], {**ONE, "long_name": "nu minus the reference law's"}),
            "E_axis": (("law", "axis"), E_axis,
                       {"units": "Pa", "long_name": "effective Young's modulus along the axis"}),
            "E_axis_spread": (law["dims"], np.ptp(E_axis, axis=1) / E, {**ONE, "long_name": "spread of E over the "
                                                                                           "axes, relative"}),
            "nu_spread": (law["dims"], np.ptp(nu_kl[:, off], axis=1), {**ONE, "long_name": "spread of nu_kl over "
                                                                                          "the axes"}),
            "D_normal": (("law", "axis_k", "axis"), normal,
                         {"units": "Pa", "long_name": "normal stiffness block sigma_kk/eps_l (exact solve)"}),
            "affine_over_relaxed": (law["dims"], np.diagonal(stiffness.D_affine.values[:, :3, :3], axis1=1, axis2=2)
                                    .mean(axis=1) / np.diagonal(normal, axis1=1, axis2=2).mean(axis=1),
                                    {**ONE, "long_name": "affine over relaxed normal stiffness (diagonal mean)"}),
            "seconds_per_bridge": (law["dims"], cost, {"units": "s", "long_name": "cost of the law per bridge"}),
            "law_seconds": (law["dims"], cost * n_bridges,
                            {"units": "s", "long_name": "cost of the law for all bridges"}),
            "solve_seconds": (law["dims"], stiffness.solve_seconds.sel(law=laws).values,
                              {"units": "s", "long_name": "wall time of the exact solve (six unit strains)"}),
            "solver_residual": (law["dims"], stiffness.residual.sel(law=laws).max("voigt_strain").values,
                                {**ONE, "long_name": "largest residual of the exact solve"}),
            "rattlers": (law["dims"], stiffness.rattlers.sel(law=laws).values,
                         {**ONE, "long_name": "rattlers of the exact solve"}),
            "D_yade": (("axis_k", "axis"), yade_D,
                       {"units": "Pa", "long_name": "normal stiffness block sigma_kk/eps_l, YADE, reference law"}),
            "D_exact_over_yade": (axis["dims"], diag_rel,
                                  {**ONE, "long_name": "D_ll exact / D_ll YADE - 1, reference law"}),
            "yade_agreement": ((), float(np.max(np.abs(diag_rel))),
                               {**ONE, "long_name": "largest |D_ll exact / D_ll YADE - 1|, reference law"}),
            "E_yade": ((), float(yade_E.mean()), {"units": "Pa", "long_name": "E of YADE's loading, reference law"}),
            "nu_yade": ((), float(yade_nu[off].mean()), {**ONE, "long_name": "nu of YADE's loading, reference law"}),
            "yade_seconds": ((), yade_run, {"units": "s", "long_name": "YADE run time of the three loadings "
                                                                      "(reference law)"}),
            "yade_seconds_per_bond_step": ((), yade_run / (yade_steps * n_bridges),
                                           {"units": "s", "long_name": "YADE run time per bond and step"}),
            "yade_steps": ((), yade_steps, {**ONE, "long_name": "DEM steps of the three loadings",
                                            "reproducible_atol": float(loading.steps.attrs.get("reproducible_atol", 0.0)
                                                                       * loading.sizes["axis"])}),
            "yade_max_unbalanced": ((), float(loading.unbalanced.max()),
                                    {**ONE, "long_name": "largest final unbalanced force of YADE's loadings"}),
        },
        coords={"law": ("law", laws, {**ONE, "long_name": "contact law"}),
                "axis": ("axis", ["x", "y", "z"], {**ONE, "long_name": "loaded axis"}),
                "axis_k": ("axis_k", ["x", "y", "z"], {**ONE, "long_name": "stress component"})},
        attrs={"title": "Effective moduli of the packing by contact law", "reference_law": reference,
               "bridges": n_bridges, "particles": bridges.sizes["particle"],
               "yade_unbalanced_threshold": float(loading.attrs["unbalanced"])},
    )


def moduli_dataset(bridges: xr.Dataset, stiffness: xr.Dataset, loading: xr.Dataset) -> xr.Dataset:
    """The bonded packing's moduli by law (:func:`law_moduli`) with the reference law's error
    estimates and the bridges' place in its validated box."""
    ds = law_moduli(bridges, stiffness, loading)
    n_bridges = bridges.sizes["bridge"]
    ds.attrs.update({"title": "Effective moduli of the bonded packing by contact law",
                     "layer_error_max": float(bridges.layer_error.max()),
                     "layer_error_tangential_max": float(bridges.layer_error_tangential.max()),
                     "bridges_outside_box": int(n_bridges - int(bridges.in_validated_box.sum())),
                     "h0_over_a_max": float((bridges.h0 / bridges.a).max())})
    return ds
