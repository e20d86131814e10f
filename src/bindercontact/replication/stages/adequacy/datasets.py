r"""The adequacy stage's datasets: the reduced model (7) against axisymmetric FEM.

* the **sweep**: over h0/a, nu2, the stiffness ratio E1/M2 and d, the compliance by
  FEM (with its error estimate), by the reduced model (7) with E2 = M2 (the binder's
  constrained modulus) and with E2 = the binder's Young's modulus, and by the closed
  form (42); the relative error of each against FEM;
* the **thin-layer limit**: the rigid particle (binder alone), whose FEM compliance
  over C1z - 1 vanishes like c(nu2) h0/a if and only if E2 = M2; c(nu2) measures the
  edge bulging that (5) ignores;
* the **interface shear**: the bonded over the frictionless rigid punch, exact
  (Mossakovskii over Boussinesq) and by FEM, bounds what the normal-pressure-only
  premise of (6) costs where the particle dominates;
* the **convergence** of the FEM in the mesh grading and the truncation radius L.

Units: the sweep runs at a = 1 and G2 = 1, so compliances are given in units of
1/(a G2); the punch checks at E1 = 1, in units of 1/(a E1). The stiffness ratio is
E1/M2, the paper's E1/E2 with E2 read as the constrained modulus, so at fixed ratio
the reduced model's prediction is independent of nu2 and any nu2-dependence of the
relative error is the physics that (7) leaves out.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact import moduli
from bindercontact.fem import normal as fem
from bindercontact.reduced import normal
from bindercontact.replication.stages.adequacy.common import C_UNITS, COMPARED, ONE, fem_sweep_dataset, sweep_grid


def binder_moduli(G2, nu2):
    """(M2, Y2): the binder's constrained modulus 2 G2 (1 - nu2)/(1 - 2 nu2) and Young's 2 G2 (1 + nu2)."""
    return moduli.constrained_modulus(G2, nu2), moduli.youngs_modulus(G2, nu2)


def _reduced_models(E1, nu1, M2, Y2, h0, d):
    """The three compared models' compliances, stacked along ``COMPARED``."""
    return np.stack([
        normal.compliance(E1, nu1, M2, h0=h0, d=d, a=1.0),
        normal.compliance(E1, nu1, Y2, h0=h0, d=d, a=1.0),
        cf.normal_compliance(E1, nu1, M2, h0=h0, d=d, estimate="best", a=1.0),
    ])


def sweep_dataset(h0_over_a, nu2, stiffness_ratio, d, nu1, grading, L) -> xr.Dataset:
    """FEM against the reduced models over the (h0/a, nu2, E1/M2, d) grid.

    a = 1, G2 = 1; E1 = ratio * M2(nu2). Each FEM point is solved at ``grading`` and
    at ``grading * sqrt(2)``; the relative difference is its error estimate
    (:func:`bindercontact.fem.normal.normal_compliance_with_error`).
    """
    H, N, K, D = sweep_grid(h0_over_a, nu2, stiffness_ratio, d)
    M2, Y2 = binder_moduli(1.0, N)
    E1 = K * M2
    C_fem, C_err = fem.normal_compliance_with_error(E1, nu1, 1.0, N, h0=H, d=D, grading=grading, L=L, a=1.0)
    C_model = _reduced_models(E1, nu1, M2, Y2, H, D)
    C1 = cf.binder_compliance_normal(M2, H, D, a=1.0)
    C2 = cf.particle_compliance_normal(E1, nu1, a=1.0)
    return fem_sweep_dataset(
        {"h0": h0_over_a, "nu2": nu2, "stiffness_ratio": stiffness_ratio, "d": d}, C_fem, C_err, C_model, COMPARED,
        C1, C2,
        names={"fem": "normal compliance delta/P by FEM", "model": "normal compliance by the model",
               "share": "C1z/(C1z + C2z), binder's share",
               "ratio": "E1/M2: particle Young's over binder constrained modulus"},
        attrs={"nu1": nu1, "G2": 1.0, "a": 1.0, "fem_grading": grading, "fem_L": L,
               "title": "Model adequacy: FEM against the reduced model (7) and the closed form (42)"},
        extra={})


def thin_layer_dataset(nu2, thin_h0_over_a, nu1, grading, L) -> xr.Dataset:
    """Rigid particle (binder alone) by FEM: C/C1z - 1 with E2 = M2 and with E2 = Young's.

    ``nu1`` does not matter for a rigid particle; ``grading``, ``L``: the FEM
    resolution. ``thin_error_limit``: what C/C1z - 1 tends to as h0/a -> 0 if the
    binder is in the uniaxial strain of (5), C -> C1z with E2 = M2 (0, and Y2/M2 - 1
    for E2 = Young's).
    """
    nu2 = np.asarray(nu2, float)
    h0_thin = np.asarray(thin_h0_over_a, float)
    N, H = np.meshgrid(nu2, h0_thin, indexing="ij")
    C, err = fem.normal_compliance_with_error(np.inf, nu1, 1.0, N, h0=H, d=0.0, grading=grading, L=L, a=1.0)
    M2, Y2 = binder_moduli(1.0, N)
    dims = ("nu2", "h0_thin")
    return xr.Dataset(
        {
            "C_rigid_particle": (dims, C, {**C_UNITS,
                                           "long_name": "compliance of the binder alone (rigid particle) by FEM"}),
            "C_rigid_particle_error": (dims, err, {**ONE, "long_name": "relative error estimate of C_rigid_particle"}),
            "thin_error": (("modulus",) + dims,
                           np.stack([C / cf.binder_compliance_normal(M2, H, 0.0, a=1.0) - 1.0,
                                     C / cf.binder_compliance_normal(Y2, H, 0.0, a=1.0) - 1.0]),
                           {**ONE, "long_name": "C_rigid_particle/C1z - 1 (d = 0)"}),
            "thin_error_limit": (("modulus", "nu2"), np.stack([np.zeros(nu2.size), (Y2 / M2 - 1.0)[:, 0]]),
                                 {**ONE, "long_name": "limit of thin_error as h0/a -> 0 in uniaxial strain (5)"}),
        },
        coords={
            "nu2": ("nu2", nu2, {**ONE, "long_name": "binder Poisson ratio"}),
            "h0_thin": ("h0_thin", h0_thin, {"units": "a", "long_name": "binder thickness h0/a, thin-layer study"}),
            "modulus": ("modulus", ["M2", "Young's"], {**ONE, "long_name": "binder modulus used as E2 in C1z"}),
        },
    )


def punch_dataset(nu1, grading, L) -> xr.Dataset:
    """The two rigid punches on the particle by FEM (E1 = 1, a = 1) and their exact values."""
    fr, fr_err = fem.punch_compliance_with_error(1.0, nu1, grading=grading, L=L, a=1.0)
    bo, bo_err = fem.punch_compliance_with_error(1.0, nu1, interface="bonded", grading=grading, L=L, a=1.0)
    M1 = moduli.constrained_modulus(moduli.shear_modulus(1.0, nu1), nu1)
    u = {"units": "1/(a E1)"}
    return xr.Dataset({
        "punch_frictionless_fem": ((), float(fr), {**u, "long_name": "frictionless rigid punch by FEM"}),
        "punch_frictionless_error": ((), float(fr_err),
                                     {**ONE, "long_name": "relative error estimate of the FEM frictionless punch"}),
        "punch_frictionless_exact": ((), float(fem.frictionless_punch_compliance(1.0, nu1, a=1.0)),
                                     {**u, "long_name": "(1 - nu1^2)/(2 a E1), E1 Young's modulus"}),
        "punch_with_constrained_E1": ((), float(fem.frictionless_punch_compliance(M1, nu1, a=1.0)),
                                      {**u, "long_name": "(1 - nu1^2)/(2 a E1) with E1 the constrained modulus"}),
        "punch_bonded_fem": ((), float(bo), {**u, "long_name": "bonded rigid punch by FEM"}),
        "punch_bonded_error": ((), float(bo_err),
                               {**ONE, "long_name": "relative error estimate of the FEM bonded punch"}),
        "punch_bonded_exact": ((), float(fem.bonded_punch_compliance(1.0, nu1, a=1.0)),
                               {**u, "long_name": "bonded rigid punch, Mossakovskii"}),
    }, attrs={"punch_nu1": nu1})


def convergence_dataset(point, gradings, radii, L, L_grading) -> xr.Dataset:
    """FEM compliance of one joint over mesh gradings (at radius ``L``) and over L (at ``L_grading``).

    ``point``: dict with ``h0_over_a, nu2, stiffness_ratio, d, nu1`` (a = 1, G2 = 1).
    """
    M2, _ = binder_moduli(1.0, point["nu2"])
    args = (point["stiffness_ratio"] * M2, point["nu1"], 1.0, point["nu2"])
    joint = dict(h0=point["h0_over_a"], d=point["d"], a=1.0)
    by_grading = np.array([fem.normal_compliance(*args, **joint, grading=g, L=L) for g in gradings])
    by_L = np.array([fem.normal_compliance(*args, **joint, grading=L_grading, L=r) for r in radii])
    return xr.Dataset(
        {
            "C_by_grading": ("grading", by_grading, {**C_UNITS, "long_name": f"FEM compliance at L = {L:g} a"}),
            "C_by_L": ("L", by_L, {**C_UNITS, "long_name": f"FEM compliance at grading {L_grading}"}),
        },
        coords={
            "grading": ("grading", np.asarray(gradings, float),
                        {**ONE, "long_name": "element size over distance from the binder's edge"}),
            "L": ("L", np.asarray(radii, float), {"units": "a", "long_name": "radius of the particle domain"}),
        },
        attrs={f"convergence_{k}": v for k, v in point.items()} | {"convergence_L_grading": L_grading},
    )


def adequacy_dataset(h0_over_a, nu2, stiffness_ratio, d, thin_h0_over_a, convergence_point, gradings, radii,
                     convergence_L_grading, nu1, grading, L, check_grading) -> xr.Dataset:
    """The default adequacy stage: sweep, thin-layer limit, punch checks and convergence.

    ``h0_over_a, nu2, stiffness_ratio, d``: the sweep's axes (h0/a, binder Poisson ratio,
    E1/M2, shape parameter), ascending; ``thin_h0_over_a``: the thin-layer study's h0/a (its
    nu2 are the sweep's); ``convergence_point``: dict of ``h0_over_a, nu2, stiffness_ratio,
    d`` for the convergence study over ``gradings`` (at radius ``L``) and ``radii`` L/a
    (at ``convergence_L_grading``);
    ``nu1``: the particle's Poisson ratio. ``grading`` and ``L`` set the FEM
    resolution of the sweep and the thin-layer study, ``check_grading`` (and ``L``)
    that of the punches. Every FEM number carries an error estimate (two mesh levels);
    the convergence study shows how conservative it is.
    """
    parts = [
        sweep_dataset(h0_over_a, nu2, stiffness_ratio, d, nu1, grading, L),
        thin_layer_dataset(nu2, thin_h0_over_a, nu1, grading, L),
        punch_dataset(nu1, check_grading, L),
        convergence_dataset({"nu1": nu1, **convergence_point}, gradings, radii, L, convergence_L_grading),
    ]
    ds = xr.merge(parts, combine_attrs="no_conflicts")
    ds.attrs["title"] = "Model adequacy: the reduced model (7) against axisymmetric elasticity (FEM)"
    return ds
