r"""The rotation stage's twisting dataset: the torsion FEM against its exact limits, and the
closed-form twisting law against the FEM.

The twisting compliance C_t = phi/T is the rotation phi about the joint's axis of one
particle's far field against the binder's mid-plane, per torque T about that axis
(:mod:`bindercontact.fem.torsion`). The closed form (:func:`bindercontact.closed_form.twisting_compliance`)
puts the binder and the particle in series,

.. math:: C_t \approx C_{1t} + C_{2t} = \frac{2 h_0}{\pi G_2 a^4 Y(d)} + \frac{3}{16 G_1 a^3},

C1t the layer in pure shear between rigid particles, C2t the rigid disc bonded to a
half-space (Reissner–Sagoci). Four parts, each from the FEM with its two-mesh error
estimate (grading and grading * sqrt(2)):

* stiff binder (G2 >> G1): the FEM against C1t + C2t, where C2t dominates and both are exact at d = 0;
* rigid particle (G1 = inf): the flat layer (d = 0), whose simple shear u = phi r z/h0 is exact
  and lies in the FEM's space, and a curved layer (d > 0), where C1t neglects tau_rtheta and
  its error vanishes as h0/a -> 0;
* one joint at several mesh gradings (the FEM's convergence);
* the box of joints h0/a x d x G1/G2 (the closed form against the FEM).

Units: a = 1, G2 = 1 and G1 = G2 x the stiffness ratio, so compliances are in units of
1/(G2 a^3) (rad per unit torque); errors and estimates are dimensionless.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.fem import torsion as ft
from bindercontact.replication.progress import Progress

ONE = {"units": "1"}
C_UNITS = {"units": "1/(G2 a^3)"}
RATIO = "G1/G2: particle over binder shear modulus"


def _fem(G1, h0, d, grading, L):
    """FEM twisting compliance and its relative two-mesh error estimate, a = G2 = 1 (arrays broadcast)."""
    return ft.twisting_compliance_with_error(G1, 1.0, h0=h0, d=d, a=1.0, grading=grading, L=L)


def box_variables(h0_over_a, d, stiffness_ratio, grading, L) -> dict:
    """The closed form against the FEM on the grid h0/a x d x G1/G2 (dims h0, d, stiffness_ratio).

    One FEM call per geometry (h0/a, d), so that its mesh serves every G1/G2. Returns the
    Dataset variables: C_fem, C_fem_error, C1t, C2t, C_closed_form = C1t + C2t, rel_error =
    C_closed_form/C_fem - 1 and binder_share = C1t/(C1t + C2t).
    """
    h0, d, ratio = (np.asarray(x, float) for x in (h0_over_a, d, stiffness_ratio))
    C = np.empty((h0.size, d.size, ratio.size))
    err = np.empty_like(C)
    progress = Progress(h0.size * d.size, "geometries (h0/a, d)")
    for i, h in enumerate(h0):
        for j, s in enumerate(d):
            C[i, j], err[i, j] = progress.step(_fem(ratio, h, s, grading, L))
    H, D, K = np.broadcast_arrays(h0[:, None, None], d[None, :, None], ratio[None, None, :])
    C1 = cf.binder_compliance_twisting(1.0, H, D, 1.0)
    C2 = cf.particle_compliance_twisting(K, 1.0)
    closed = cf.twisting_compliance(K, 1.0, h0=H, d=D, a=1.0)
    dims = ("h0", "d", "stiffness_ratio")
    return {
        "C_fem": (dims, C, {**C_UNITS, "long_name": "twisting compliance phi/T by the torsion FEM"}),
        "C_fem_error": (dims, err, {**ONE, "long_name": "relative error estimate of C_fem (two mesh gradings)"}),
        "C1t": (dims, C1, {**C_UNITS, "long_name": "C1t = 2 h0/(pi G2 a^4 Y(d)), the layer between rigid particles"}),
        "C2t": (dims, C2, {**C_UNITS, "long_name": "C2t = 3/(16 G1 a^3), the rigid disc on the half-space"}),
        "C_closed_form": (dims, closed, {**C_UNITS, "long_name": "closed-form twisting compliance C1t + C2t"}),
        "rel_error": (dims, closed / C - 1.0, {**ONE, "long_name": "(C1t + C2t)/C_fem - 1"}),
        "binder_share": (dims, C1 / (C1 + C2), {**ONE, "long_name": "C1t/(C1t + C2t), the binder's share"}),
    }


def stiff_binder_variables(h0_over_a, d, stiffness_ratio, grading, L) -> dict:
    """The FEM at a binder much stiffer than the particle (G1/G2 = ``stiffness_ratio`` << 1)
    against its limit C2t + C1t = 3/(16 G1 a^3) + 2 h0/(pi G2 a^4 Y(d)) (Reissner–Sagoci plus
    the layer's shear; exact at d = 0). Scalar variables."""
    C, err = _fem(stiffness_ratio, h0_over_a, d, grading, L)
    particle = float(ft.rigid_disc_twisting_compliance(stiffness_ratio, 1.0))
    binder = float(cf.binder_compliance_twisting(1.0, h0_over_a, d, 1.0))
    return {
        "C_stiff_fem": ((), float(C), {**C_UNITS, "long_name": "stiff binder: twisting compliance by FEM"}),
        "C_stiff_fem_error": ((), float(err), {**ONE, "long_name": "stiff binder: relative error estimate of FEM"}),
        "C_stiff_particle": ((), particle, {**C_UNITS, "long_name": "stiff binder: Reissner-Sagoci 3/(16 G1 a^3)"}),
        "C_stiff_binder": ((), binder, {**C_UNITS, "long_name": "stiff binder: the layer's 2 h0/(pi G2 a^4 Y(d))"}),
        "C_stiff_limit": ((), particle + binder, {**C_UNITS, "long_name": "stiff binder: the limit C2t + C1t"}),
    }


def rigid_particle_variables(h0_over_a, d, grading, L) -> tuple[dict, dict]:
    """The binder alone (G1 = inf) at each h0/a of ``h0_over_a``, flat (d = 0, where C1t =
    2 h0/(pi G2 a^4) is exact) and curved (d = ``d`` > 0): the variables FEM, its estimate
    and C1t (dims h0_rigid, d_rigid), and the two axes' values."""
    h0 = np.asarray(h0_over_a, float)
    shapes = np.array([0.0, float(d)])
    H, D = np.broadcast_arrays(h0[:, None], shapes[None, :])
    C, err = _fem(np.inf, H, D, grading, L)
    dims = ("h0_rigid", "d_rigid")
    return {
        "C_rigid_fem": (dims, C, {**C_UNITS, "long_name": "rigid particle: twisting compliance by FEM"}),
        "C_rigid_fem_error": (dims, err, {**ONE, "long_name": "rigid particle: relative error estimate of FEM"}),
        "C_rigid_closed_form": (dims, cf.binder_compliance_twisting(1.0, H, D, 1.0),
                                {**C_UNITS, "long_name": "rigid particle: C1t = 2 h0/(pi G2 a^4 Y(d))"}),
    }, {"h0_rigid": h0, "d_rigid": shapes}


def convergence_variables(h0_over_a, d, stiffness_ratio, gradings, L) -> dict:
    """One joint (G1/G2 = ``stiffness_ratio``) by FEM at each mesh grading of ``gradings``
    (element size over distance from the binder's edge: smaller is finer), each with its
    two-mesh estimate (dim grading)."""
    gradings = np.asarray(gradings, float)
    C, err = np.empty(gradings.size), np.empty(gradings.size)
    for k, g in enumerate(gradings):
        C[k], err[k] = _fem(stiffness_ratio, h0_over_a, d, float(g), L)
    return {
        "C_convergence": ("grading", C, {**C_UNITS, "long_name": "convergence joint: twisting compliance by FEM"}),
        "C_convergence_error": ("grading", err,
                                {**ONE, "long_name": "convergence joint: relative error estimate of FEM"}),
    }


def _coords(h0_over_a, d, stiffness_ratio, rigid: dict, gradings) -> dict:
    """The dataset's coordinates with their units and long names."""
    return {
        "h0": ("h0", np.asarray(h0_over_a, float), {"units": "a", "long_name": "binder thickness on the axis h0/a"}),
        "d": ("d", np.asarray(d, float), {**ONE, "long_name": "shape parameter d of eq. (1)"}),
        "stiffness_ratio": ("stiffness_ratio", np.asarray(stiffness_ratio, float), {**ONE, "long_name": RATIO}),
        "h0_rigid": ("h0_rigid", rigid["h0_rigid"],
                     {"units": "a", "long_name": "rigid particle: binder thickness on the axis h0/a"}),
        "d_rigid": ("d_rigid", rigid["d_rigid"], {**ONE, "long_name": "rigid particle: shape parameter d"}),
        "grading": ("grading", np.asarray(gradings, float),
                    {**ONE, "long_name": "mesh grading: element size over distance from the binder's edge"}),
    }


def twisting_dataset(h0_over_a, d, stiffness_ratio, grading, L, stiff_binder: dict, rigid_particle: dict,
                     convergence: dict) -> xr.Dataset:
    """The torsion FEM against its limits, its convergence, and the closed form against it.

    ``h0_over_a``, ``d``, ``stiffness_ratio`` (G1/G2): the box's axes, ascending;
    ``grading``, ``L``: the FEM's mesh grading and truncation radius L/a (every part but
    the convergence study, which sets its own gradings); ``stiff_binder``: the joint
    ``{h0_over_a, d, stiffness_ratio}`` (G1/G2 << 1); ``rigid_particle``: ``{h0_over_a,
    d}``, the binder thicknesses (ascending) and the curved layer's d (> 0; the flat layer
    d = 0 is solved beside it); ``convergence``: the joint ``{h0_over_a, d,
    stiffness_ratio}`` and its ``gradings`` (ascending). a = 1, G2 = 1: compliances in
    units of 1/(G2 a^3).
    """
    stiff = {k: float(stiff_binder[k]) for k in ("h0_over_a", "d", "stiffness_ratio")}
    joint = {k: float(convergence[k]) for k in ("h0_over_a", "d", "stiffness_ratio")}
    rigid_vars, rigid_axes = rigid_particle_variables(rigid_particle["h0_over_a"], rigid_particle["d"], grading, L)
    variables = (stiff_binder_variables(stiff["h0_over_a"], stiff["d"], stiff["stiffness_ratio"], grading, L)
                 | rigid_vars
                 | convergence_variables(joint["h0_over_a"], joint["d"], joint["stiffness_ratio"],
                                         convergence["gradings"], L)
                 | box_variables(h0_over_a, d, stiffness_ratio, grading, L))
    return xr.Dataset(
        variables,
        coords=_coords(h0_over_a, d, stiffness_ratio, rigid_axes, convergence["gradings"]),
        attrs={"a": 1.0, "G2": 1.0, "fem_grading": float(grading), "fem_L": float(L),
               **{f"stiff_{k}": v for k, v in stiff.items()},
               **{f"convergence_{k}": v for k, v in joint.items()},
               "title": "Twisting of the joint: the torsion FEM against its limits, and the closed form "
                        "C1t + C2t against the FEM"},
    )
