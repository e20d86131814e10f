r"""The bonded packing: the spheres (a YADE run), the bridges, their geometry and stiffness by law.

Bridge rule (applied to every pair). After compaction the radii are scaled by one
common factor so that the smallest surface gap of the packing is ``min_gap`` (units:
the mean radius): every grain is coated, and the film at the closest pair keeps
h0 > 0. A bridge joins every pair whose surface gap g is below ``gap_threshold``
(same unit). Its geometry is the library's :func:`bindercontact.geometry.bridge`
(conventions there, eqs. (G1)-(G3)): h0 = g/2, d = a^2/(4 R* h0) with
R* = R1 R2/(R1 + R2), a from the binder volume of one bridge, ``binder_volume``
(units: the mean particle volume), capped at d = ``d_max`` (< 1, the paper's range;
flag ``capped``).

Stiffness by law: C = delta/P of one particle (its centroid against the mid-plane),
so the spring between the centres is k = 1/(2 C) (N/m), normal and tangential. The laws
(:data:`~bindercontact.replication.stages.dem.LAWS`): the closed-form estimates,
``layer_interpolated`` (the edge-aware model tabulated, :mod:`bindercontact.fastlaw.layer_interpolated`)
and the reference ``layer``.
E1 is the particle's Young's modulus, E2 the binder's constrained modulus (3). Cost:
the median wall time of one vectorised call for all bridges, per bridge (s). The
reference law ``layer`` (the edge-aware binder model, normal and tangential) is
validated against FEM in the box :data:`bindercontact.fastlaw.envelope.BOX`; each bridge is
flagged inside or outside it, and each layer compliance carries its error estimate
(modes n against n - 2). The reference law is solved at the Chebyshev nodes of the
bridges' span in (ln(h0/a), d) and interpolated to every bridge, with its measured
interpolation error added to the estimate (:mod:`.reference`); its cost is that of the
direct solves at the checked bridges.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr
from scipy.spatial import cKDTree

from bindercontact import closed_form as cf
from bindercontact import geometry
from bindercontact.fastlaw import corrected, envelope, interpolated, layer_interpolated
from bindercontact.layer import normal as layer
from bindercontact.layer import tangential as layer_tangential
from bindercontact.moduli import constrained_modulus, shear_modulus
from bindercontact.replication.stages.dem import LAWS, REFERENCE
from bindercontact.replication.stages.dem.reference import SceneReference, interpolated_law, record_variables
from bindercontact.replication.stages.dem.yade_run import run_scene
from bindercontact.replication.timing import median_seconds

ONE = {"units": "1"}


def packing_dataset(n, rel_fuzz, seed, r_mean, cloud_porosity, young, density, stress, unbalanced,
                    max_steps) -> xr.Dataset:
    """A seeded periodic packing of ``n`` polydisperse spheres (a YADE run).

    Radii uniform in r_mean (1 +- rel_fuzz), first placed at ``cloud_porosity`` in a
    cubic cell, then compressed frictionless (Young's ``young``, Pa; ``density``,
    kg/m^3) to the isotropic ``stress`` (Pa) until the unbalanced force is below
    ``unbalanced`` (or ``max_steps``).
    """
    solid = n * 4.0 / 3.0 * np.pi * r_mean**3 * (1.0 + rel_fuzz**2)
    side = (solid / (1.0 - cloud_porosity)) ** (1.0 / 3.0)
    job = {"mode": "pack", "n": n, "rel_fuzz": rel_fuzz, "seed": seed, "cloud_side": side,
           "cloud_porosity": cloud_porosity, "young": young, "density": density, "r_mean": r_mean,
           "stress": stress, "unbalanced": unbalanced, "max_steps": max_steps}
    out = run_scene(job)
    cell = np.asarray(out["cell"])
    pos = np.mod(np.asarray(out["pos"]), cell)
    radius = np.asarray(out["radius"])
    return xr.Dataset(
        {
            "position": (("particle", "xyz"), pos,
                         {"units": "m", "long_name": "sphere centre (wrapped into the cell)"}),
            "radius": ("particle", radius, {"units": "m", "long_name": "sphere radius after compaction"}),
            "cell": ("xyz", cell, {"units": "m", "long_name": "side of the periodic cell"}),
        },
        coords={"particle": ("particle", np.arange(len(radius)), {**ONE, "long_name": "sphere id"}),
                "xyz": ("xyz", ["x", "y", "z"], {**ONE, "long_name": "axis"})},
        attrs={"title": "Periodic sphere packing (YADE)", "steps": int(out["steps"]),
               "converged": int(out["converged"]), "solid_fraction": float((4 / 3 * np.pi * radius**3).sum()
                                                                           / cell.prod())},
    )


def pairs_within(pos, radius, cell, gap):
    """Pairs (i < j) of spheres in a cubic periodic cell with surface gap below ``gap``: (i, j, gaps)."""
    tree = cKDTree(pos, boxsize=cell)
    pairs = tree.query_pairs(2 * radius.max() + gap, output_type="ndarray")
    delta = pos[pairs[:, 1]] - pos[pairs[:, 0]]
    delta -= cell * np.round(delta / cell)
    g = np.linalg.norm(delta, axis=1) - radius[pairs[:, 0]] - radius[pairs[:, 1]]
    keep = g < gap
    return pairs[keep, 0], pairs[keep, 1], g[keep]


def _law_compliances(law, E1, nu1, G2, nu2, h0, d, a, modes_less=0):
    """(C_normal, C_tangential) of one law for all bridges (m/N); ``modes_less``: the
    layer law with that many fewer binder modes (its error estimate)."""
    G1, M2 = shear_modulus(E1, nu1), constrained_modulus(G2, nu2)
    if law == "layer":
        return (layer.normal_compliance(E1, nu1, G2, nu2, h0=h0, d=d, a=a, modes=layer.DEFAULT_MODES - modes_less),
                layer_tangential.tangential_compliance(G1, nu1, G2, nu2, h0=h0, d=d, a=a,
                                                       modes=layer_tangential.DEFAULT_MODES - modes_less))
    if law == "layer_interpolated":
        return (layer_interpolated.normal_compliance(E1, nu1, M2, h0=h0, d=d, a=a, nu2=nu2),
                layer_interpolated.tangential_compliance(G1, nu1, G2, h0=h0, d=d, a=a, nu2=nu2))
    if law in ("corrected", "interpolated"):
        fast = corrected if law == "corrected" else interpolated
        return (fast.normal_compliance(E1, nu1, M2, h0=h0, d=d, a=a),
                fast.tangential_compliance(G1, nu1, G2, h0=h0, d=d, a=a))
    return (cf.normal_compliance(E1, nu1, M2, h0=h0, d=d, a=a, estimate=law),
            cf.tangential_compliance(G1, nu1, G2, h0=h0, d=d, a=a, estimate=law))


def layer_reference(E1, nu1, G2, nu2, h0, d, a, counts, n_check, seed) -> SceneReference:
    """The reference law ``layer`` at every bridge by interpolation (:mod:`.reference`), its
    estimates |C(n) - C(n - 2)|/C plus twice the interpolation's measured error."""
    def at_modes(modes_less):
        def solve(x, d):  # a = 1 m: C a G2 depends on (h0/a, d) only, so C = C(a = 1)/a
            return _law_compliances("layer", E1, nu1, G2, nu2, np.exp(x), d, 1.0, modes_less=modes_less)
        return interpolated_law(solve, (np.log(h0 / a), d), (counts["h0_over_a"], counts["d"]), n_check, seed)
    full, check = at_modes(0), at_modes(2)
    error = max(full.error, check.error)
    (Cn, Ct), (Cn2, Ct2) = ([C / a for C in r.values] for r in (full, check))
    return SceneReference(Cn, Ct, np.abs(Cn - Cn2) / Cn + 2.0 * error, np.abs(Ct - Ct2) / Ct + 2.0 * error, error,
                          full.checked, full.seconds_per_bridge)


def in_validated_box(E1, nu1, G2, nu2, h0, d, a) -> np.ndarray:
    """True for bridges inside :data:`bindercontact.fastlaw.envelope.BOX` for both loads
    (normal ratio E1/M2, tangential G1/G2)."""
    G1, M2 = shear_modulus(E1, nu1), constrained_modulus(G2, nu2)
    return (envelope.in_box(h0 / a, nu2, E1 / M2, d, nu1) & envelope.in_box(h0 / a, nu2, G1 / G2, d, nu1))


def bridges_dataset(packing: xr.Dataset, min_gap, gap_threshold, binder_volume, d_max, E1, nu1, G2, nu2,
                    repeats, reference) -> xr.Dataset:
    """The bridges of the packing (module docstring) with each law's kn, ks and cost.

    ``E1, G2`` (Pa), ``nu1, nu2``: particle and binder; ``repeats``: timed repeats of
    each law's call; ``reference``: the reference law's interpolation (``counts``, nodes in
    ln(h0/a) and d by the keys ``h0_over_a``, ``d``; ``n_check`` checked bridges and their
    ``seed``; :func:`layer_reference`),
    its cost the direct solve's. The layer law's error estimates (modes n against n - 2,
    plus twice the interpolation's measured error) and whether each bridge lies in its
    validated box are kept per bridge.
    """
    pos, cell = packing.position.values, packing.cell.values
    r0 = packing.radius.values
    r_mean = float(r0.mean())
    i, j, g = pairs_within(pos, r0, cell, 2 * r0.max())
    # One scale s for all radii: min over pairs of (dist - s (Ri + Rj)) = min_gap r_mean.
    dist = g + r0[i] + r0[j]
    scale = float(np.min((dist - min_gap * r_mean) / (r0[i] + r0[j])))
    radius = scale * r0
    r_mean = float(radius.mean())
    i, j, g = pairs_within(pos, radius, cell, gap_threshold * r_mean)
    volume = binder_volume * 4.0 / 3.0 * np.pi * np.mean(radius**3)
    b = geometry.bridge(radius[i], radius[j], g, volume=volume, d_max=d_max)
    a, h0, d, capped = b.a, b.h0, b.d, b.capped
    t0 = time.perf_counter()
    ref = layer_reference(E1, nu1, G2, nu2, h0, d, a, **reference)
    t_ref = time.perf_counter() - t0
    kn, ks, cost = [], [], []
    for law in LAWS:
        if law == REFERENCE:
            Cn, Ct, seconds = ref.C_normal, ref.C_tangential, ref.seconds_per_bridge
        else:
            Cn, Ct = _law_compliances(law, E1, nu1, G2, nu2, h0, d, a)
            seconds = median_seconds(lambda law=law: _law_compliances(law, E1, nu1, G2, nu2, h0, d, a),
                                     repeats) / len(a)
        cost.append(seconds)
        kn.append(1.0 / (2.0 * Cn))
        ks.append(1.0 / (2.0 * Ct))
    inside = in_validated_box(E1, nu1, G2, nu2, h0, d, a)
    bridge = {"dims": "bridge"}
    k_attrs = {"units": "N/m"}
    return xr.Dataset(
        {
            "radius": ("particle", radius, {"units": "m", "long_name": "sphere radius of the bonded packing"}),
            "position": packing.position,
            "cell": packing.cell,
            "id1": (bridge["dims"], i, {**ONE, "long_name": "first sphere of the bridge"}),
            "id2": (bridge["dims"], j, {**ONE, "long_name": "second sphere of the bridge"}),
            "gap": (bridge["dims"], g, {"units": "m", "long_name": "surface gap between the spheres"}),
            "a": (bridge["dims"], a, {"units": "m", "long_name": "bonded radius a"}),
            "h0": (bridge["dims"], h0, {"units": "m", "long_name": "half-gap at the axis h0"}),
            "d": (bridge["dims"], d, {**ONE, "long_name": "shape parameter d of h(r) = h0 (1 + d r^2/a^2)"}),
            "capped": (bridge["dims"], capped.astype("i1"), {**ONE, "long_name": "a capped at d = d_max (1 = yes)"}),
            "kn": (("law", "bridge"), np.array(kn), {**k_attrs, "long_name": "normal spring stiffness 1/(2 C_z)"}),
            "ks": (("law", "bridge"), np.array(ks), {**k_attrs, "long_name": "tangential spring stiffness 1/(2 C_x)"}),
            "layer_error": (bridge["dims"], ref.error_normal,
                            {**ONE, "long_name": "error estimate of the layer law's normal compliance"}),
            "layer_error_tangential": (bridge["dims"], ref.error_tangential,
                                       {**ONE, "long_name": "error estimate of the layer law's tangential "
                                                            "compliance"}),
            "in_validated_box": (bridge["dims"], inside.astype("i1"),
                                 {**ONE, "long_name": "bridge inside the layer law's validated box (1 = yes)"}),
            "seconds_per_bridge": ("law", np.array(cost), {"units": "s", "long_name": "wall time per bridge "
                                                           "(median of a vectorised call for all bridges)"}),
            **record_variables(ref, t_ref, "bridge"),
        },
        coords={"law": ("law", list(LAWS), {**ONE, "long_name": "contact law"}),
                "particle": packing.particle, "xyz": packing.xyz},
        attrs={"title": "Binder bridges of the packing, their geometry and stiffness by law",
               "radius_scale": scale, "r_mean": r_mean, "binder_volume_m3": volume, "E1": E1, "nu1": nu1,
               "G2": G2, "nu2": nu2, "M2": float(constrained_modulus(G2, nu2)), "reference_law": REFERENCE,
               "solid_fraction": float((4 / 3 * np.pi * radius**3).sum() / cell.prod())},
    )
