r"""Cemented sand: touching grains cemented at their contacts, the stiffness of each bond by law.

The second scene of the DEM stage. It takes the packing of :func:`.bridges.packing_dataset`
and loads it exactly as the first scene (:mod:`.loading`: every law by the exact static
solve, the reference law also in YADE), with cement bonds in Dvorkin's geometry (h0 = 0)
instead of binder films.

Bridge rule (stated once, applied to every pair)
------------------------------------------------
* **Touching pairs.** The radii are scaled by one common factor so that the closest
  pair of the packing touches (surface gap 0, no overlap). Every pair whose surface
  gap is below ``contact_threshold`` (units: the mean radius) counts as a contact and
  is treated as touching, h0 = 0: the law ignores its gap (the loading keeps the
  geometric centres, and the bond carries no force in the initial state).
* **Equal-sphere geometry.** The grain law takes two equal spheres. A pair of radii
  R1, R2 maps onto equal spheres of the equivalent radius

  .. math:: R = 2R^* = \frac{2 R_1 R_2}{R_1 + R_2},

  so that the half-gap near the axis, r^2/(2R), is the pair's own: its gap is
  r^2/(2R1) + r^2/(2R2) = r^2/R to leading order in r.
* **Cement radius from a cement amount.** Each contact holds the cement volume
  V = ``cement_volume`` times the mean particle volume (4/3) pi <R_i^3>. The cement
  fills the lens between the two equivalent spheres out to the bond radius a:

  .. math:: V = 2\int_0^a 2\pi r\,\bigl(R - \sqrt{R^2 - r^2}\bigr)\,dr
            = 2\pi\Bigl[R a^2 - \tfrac23\bigl(R^3 - (R^2 - a^2)^{3/2}\bigr)\Bigr]
            = 2\pi R^3\,\frac{\alpha^4 (1 + 2c)}{3 (1 + c)^2}
            \;\approx\; \frac{\pi a^4}{2R}\quad (a \ll R),

  with alpha = a/R and c = sqrt(1 - alpha^2) (the last form free of cancellation),

  the approximation being Dvorkin's scheme 1 (cement at the contacts), which with
  C_n contacts per grain and cement filling a fraction S of the pore space gives
  alpha = 2 [S phi/(3 C_n (1 - phi))]^{1/4}. In t = c and v = V/(2 pi R^3) the exact
  lens is the cubic 2 t^3 - 3 t^2 + 1 - 3 v = 0, whose root in [0, 1) for
  0 < v <= 1/3 is t = 1/2 + cos[(pi + 2 beta)/3], beta = arcsin sqrt(3 v), so that

  .. math:: 1 - t = 2\sin\bigl(\tfrac{\pi + \beta}{3}\bigr)\sin\tfrac{\beta}{3},\qquad
            \alpha = \sqrt{(1 - t)(1 + t)}

  (:func:`cement_radius`; no cancellation as alpha -> 0).

Stiffness by law (:data:`~bindercontact.replication.stages.dem.CEMENT_LAWS`), each as
the centre-to-centre spring k = 1/(2 C) (N/m), C = delta/P of one grain's centroid
against the mid-plane; E1, nu1 the grain's Young's modulus and Poisson ratio, G1 its
shear modulus, M2 the cement's constrained modulus 2 G2 (1 - nu2)/(1 - 2 nu2), G2 its
shear modulus (Pa):

* ``grain``, the reference: the exact reduced model for touching grains, the accurate
  values of :func:`bindercontact.grains.law.normal_grain_law` and
  :func:`~bindercontact.grains.law.tangential_grain_law` (sphere gap, h0 = 0; the
  sphere-gap solver's relative error estimate, held to 1e-8, kept per bridge), solved at
  the Chebyshev nodes of the bonds' span in alpha and interpolated to every bond (C R G2
  depends on alpha alone; :mod:`.reference`), the interpolation's measured error added to
  the estimate;
* ``grain_closed_form``: the closed form C1 + C2 with the binder term over the actual
  gap, the one :mod:`bindercontact.grains.law` returns; at h0 = 0 the binder term is
  zero and C = C2 = (1 - nu1^2)/(2 a E1) (normal), (2 - nu1)/(8 a G1) (tangential);
* ``dvorkin``: Dvorkin's fitted factors Ŝn(Λn, alpha), Ŝτ(Λτ, alpha, nu1) as
  open_petro_elastic codes them (:func:`bindercontact.grains.dvorkin.fitted_factor`),
  converted by C_z = 1/(2 pi R M2 Ŝn), C_x = 1/(2 pi R G2 Ŝτ)
  (:func:`~bindercontact.grains.dvorkin.normal_compliance_from_factor`,
  :func:`~bindercontact.grains.dvorkin.shear_compliance_from_factor`).

Cost: the wall time of computing every bridge's kn and ks, per bridge (s); the median
of ``repeats`` calls for ``grain_closed_form`` and ``dvorkin``, one call for the solver.

Effective medium (:func:`cement_moduli_dataset`): Dvorkin's K_dry, G_dry
(:func:`bindercontact.grains.dvorkin.pack_moduli`, uniform strain over a random pack of
identical grains) with the packing's own coordination number C_n = 2 N_bonds/N_grains
and porosity, the grains of the mean radius and the contact of each law's mean
stiffness (C_z = 1/(2 <kn>), C_x = 1/(2 <ks>)), against the DEM packing's
K = E/(3 (1 - 2 nu)), G = E/(2 (1 + nu)) with the same law. Beside them, the same
uniform strain over the packing's own bonds (branch vectors l_c n_c, cell volume V),
the isotropic part of the stiffness sum_c l_c^2 [kn n n n n + ks (sym(delta n n) - n n n n)]/V:

.. math:: K_u = \frac{1}{9V}\sum_c k_{n,c}\,l_c^2,\qquad
          G_u = \frac{1}{15V}\sum_c l_c^2\,\bigl(k_{n,c} + \tfrac32 k_{s,c}\bigr),

which separates what the identical-grain averaging costs from what the grains'
relaxation (the motion the uniform strain leaves out) takes away.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from bindercontact import closed_form
from bindercontact._checks import in_range, positive
from bindercontact.geometry import equivalent_radius
from bindercontact.grains import dvorkin
from bindercontact.grains import law as grain_law
from bindercontact.moduli import constrained_modulus, shear_modulus
from bindercontact.reduced import spheres
from bindercontact.replication.stages.dem import CEMENT_LAWS, CEMENT_REFERENCE
from bindercontact.replication.stages.dem.bridges import pairs_within
from bindercontact.replication.stages.dem.loading import law_moduli
from bindercontact.replication.stages.dem.reference import SceneReference, interpolated_law, record_variables
from bindercontact.replication.timing import median_seconds

ONE = {"units": "1"}
GAP = "sphere"


def lens_volume(R, a) -> np.ndarray:
    """Cement volume between two equal touching spheres of radius R out to a <= R (module docstring).

    V = 2 pi [R a^2 - (2/3) (R^3 - (R^2 - a^2)^(3/2))] = 2 pi R^3 alpha^4 (1 + 2c)/(3 (1 + c)^2),
    alpha = a/R, c = sqrt(1 - alpha^2); units: length^3.
    """
    R = positive("R", R)
    alpha = in_range("a/R", positive("a", a) / R, 0.0, 1.0, lo_open=True, hi_open=False)
    c = np.sqrt(1.0 - alpha**2)
    return 2.0 * np.pi * R**3 * alpha**4 * (1.0 + 2.0 * c) / (3.0 * (1.0 + c) ** 2)


def cement_radius(R, volume) -> np.ndarray:
    """The bond radius a at which the lens between equal spheres R holds ``volume`` (module docstring).

    v = V/(2 pi R^3) in (0, 1/3], beta = arcsin sqrt(3 v), 1 - t = 2 sin((pi + beta)/3) sin(beta/3),
    a = R sqrt((1 - t)(1 + t)).
    """
    R = positive("R", R)
    v = in_range("V/(2 pi R^3)", positive("volume", volume) / (2.0 * np.pi * R**3), 0.0, 1.0 / 3.0,
                 lo_open=True, hi_open=False)
    beta = np.arcsin(np.sqrt(np.minimum(3.0 * v, 1.0)))  # 3 v = 1 + round-off at a = R
    one_minus_t = 2.0 * np.sin((np.pi + beta) / 3.0) * np.sin(beta / 3.0)
    return R * np.sqrt(one_minus_t * (2.0 - one_minus_t))


def touching_pairs(position, radius, cell, contact_threshold):
    """(scale, radii, i, j, gaps): radii scaled so the closest pair touches, the pairs closer than
    ``contact_threshold`` mean radii (module docstring). Units: those of the packing."""
    threshold = in_range("contact_threshold", contact_threshold, 0.0, 1.0, lo_open=True, hi_open=False)
    i, j, g = pairs_within(position, radius, cell, 2 * radius.max())
    scale = float(np.min((g + radius[i] + radius[j]) / (radius[i] + radius[j])))
    scaled = scale * radius
    i, j, g = pairs_within(position, scaled, cell, float(threshold) * float(scaled.mean()))
    return scale, scaled, i, j, np.maximum(g, 0.0)  # the closest pair's gap: 0 up to round-off


def grain_compliances(E1, nu1, M2, G2, R, a):
    """The ``grain`` law: (C_z, C_x, error_z, error_x) per bridge from the sphere-gap solver (m/N, 1)."""
    G1 = shear_modulus(E1, nu1)
    out = np.empty((4, len(a)))
    for k, (Rk, ak) in enumerate(zip(R, a)):
        n = grain_law.normal_grain_law(E1, nu1, M2, Rk, ak, 0.0, GAP, with_dvorkin=False).accurate
        t = grain_law.tangential_grain_law(G1, nu1, G2, Rk, ak, 0.0, GAP, with_dvorkin=False).accurate
        out[:, k] = n.compliance, t.compliance, n.error_estimate, t.error_estimate
    return tuple(out)


def grain_reference(E1, nu1, M2, G2, R, a, counts, n_check, seed) -> SceneReference:
    """The ``grain`` law at every bond by interpolation in alpha = a/R (:mod:`.reference`). The
    estimates are the solver's largest over the nodes and checked bonds plus the interpolation's
    measured error."""
    def solve(alpha):  # R = 1 m: C R G2 depends on alpha only, so C = C(R = 1)/R
        return grain_compliances(E1, nu1, M2, G2, np.ones_like(alpha), alpha)
    r = interpolated_law(solve, (a / R,), (counts["alpha"],), n_check, seed, n_compliances=2)
    one = np.ones_like(a)
    return SceneReference(r.values[0] / R, r.values[1] / R, (r.estimates[0] + r.error) * one,
                          (r.estimates[1] + r.error) * one, r.error, r.checked, r.seconds_per_bridge)


def grain_closed_form_compliances(E1, nu1, M2, G2, R, a):
    """The ``grain_closed_form`` law: (C_z, C_x) = C1 + C2 with C1 over the actual gap (0 at h0 = 0), m/N."""
    G1 = shear_modulus(E1, nu1)
    return (spheres.rigid_particle_compliance(M2, R, a, 0.0, GAP) + closed_form.particle_compliance_normal(E1, nu1, a),
            spheres.rigid_particle_compliance(G2, R, a, 0.0, GAP)
            + closed_form.particle_compliance_tangential(G1, nu1, a))


def dvorkin_compliances(E1, nu1, M2, G2, R, a):
    """The ``dvorkin`` law: C_z = 1/(2 pi R M2 Ŝn), C_x = 1/(2 pi R G2 Ŝτ) from open_petro_elastic's fit (m/N)."""
    G1 = shear_modulus(E1, nu1)
    alpha = a / R
    Sn = np.array([dvorkin.fitted_factor("normal", E1, nu1, M2, x) for x in alpha])
    St = np.array([dvorkin.fitted_factor("tangential", G1, nu1, G2, x) for x in alpha])
    return (dvorkin.normal_compliance_from_factor(Sn, R, M2), dvorkin.shear_compliance_from_factor(St, R, G2))


def _cheap_law(law):
    return {"grain_closed_form": grain_closed_form_compliances, "dvorkin": dvorkin_compliances}[law]


def cement_bridges_dataset(packing: xr.Dataset, contact_threshold, cement_volume, E1, nu1, G2, nu2,
                           repeats, reference) -> xr.Dataset:
    """The cement bonds of the packing (module docstring) with each law's kn, ks and cost.

    ``contact_threshold``: gap below which a pair touches (mean radii); ``cement_volume``:
    cement per contact (mean particle volumes); ``E1`` (Pa), ``nu1``: the grain;
    ``G2`` (Pa), ``nu2``: the cement; ``repeats``: timed repeats of the cheap laws;
    ``reference``: the reference law's interpolation (``counts``: nodes in alpha by the key ``alpha``; ``n_check``
    checked bonds and their ``seed``; :func:`grain_reference`), its cost the direct solve's.
    """
    pos, cell = packing.position.values, packing.cell.values
    scale, radius, i, j, g = touching_pairs(pos, packing.radius.values, cell, contact_threshold)
    volume = cement_volume * 4.0 / 3.0 * np.pi * float(np.mean(radius**3))
    R = equivalent_radius(radius[i], radius[j])
    a = cement_radius(R, volume)
    M2 = float(constrained_modulus(G2, nu2))
    args = (E1, nu1, M2, G2, R, a)
    kn, ks, cost = {}, {}, {}
    t0 = time.perf_counter()
    ref = grain_reference(*args, **reference)
    t_ref = time.perf_counter() - t0
    cost["grain"] = ref.seconds_per_bridge
    kn["grain"], ks["grain"] = 0.5 / ref.C_normal, 0.5 / ref.C_tangential
    for law in CEMENT_LAWS:
        if law != CEMENT_REFERENCE:
            Cz, Cx = _cheap_law(law)(*args)
            kn[law], ks[law] = 0.5 / Cz, 0.5 / Cx
            cost[law] = median_seconds(lambda law=law: _cheap_law(law)(*args), repeats) / len(a)
    bridge = "bridge"
    k_attrs = {"units": "N/m"}
    return xr.Dataset(
        {
            "radius": ("particle", radius, {"units": "m", "long_name": "sphere radius of the cemented packing"}),
            "position": packing.position,
            "cell": packing.cell,
            "id1": (bridge, i, {**ONE, "long_name": "first sphere of the bond"}),
            "id2": (bridge, j, {**ONE, "long_name": "second sphere of the bond"}),
            "gap": (bridge, g, {"units": "m", "long_name": "surface gap between the spheres (treated as closed)"}),
            "R_eq": (bridge, R, {"units": "m", "long_name": "equivalent radius 2 R1 R2/(R1 + R2)"}),
            "a": (bridge, a, {"units": "m", "long_name": "cement radius a"}),
            "alpha": (bridge, a / R, {**ONE, "long_name": "Dvorkin's alpha = a/R_eq"}),
            "kn": (("law", bridge), np.array([kn[law] for law in CEMENT_LAWS]),
                   {**k_attrs, "long_name": "normal spring stiffness 1/(2 C_z)"}),
            "ks": (("law", bridge), np.array([ks[law] for law in CEMENT_LAWS]),
                   {**k_attrs, "long_name": "tangential spring stiffness 1/(2 C_x)"}),
            "grain_error": (bridge, ref.error_normal,
                            {**ONE, "long_name": "error estimate of the grain law's normal compliance"}),
            "grain_error_tangential": (bridge, ref.error_tangential,
                                       {**ONE, "long_name": "error estimate of the grain law's tangential compliance"}),
            "seconds_per_bridge": ("law", np.array([cost[law] for law in CEMENT_LAWS]),
                                   {"units": "s", "long_name": "wall time per bridge of computing kn and ks"}),
            **record_variables(ref, t_ref, "bond"),
        },
        coords={"law": ("law", list(CEMENT_LAWS), {**ONE, "long_name": "contact law"}),
                "particle": packing.particle, "xyz": packing.xyz},
        attrs={"title": "Cement bonds of the packing (touching grains), their geometry and stiffness by law",
               "radius_scale": scale, "r_mean": float(radius.mean()), "cement_volume_m3": volume,
               "contact_threshold": float(contact_threshold), "E1": E1, "nu1": nu1, "G2": G2, "nu2": nu2, "M2": M2,
               "Lambda_n": float(dvorkin.normal_lambda(E1, nu1, M2)),
               "Lambda_t": float(dvorkin.shear_lambda(shear_modulus(E1, nu1), G2)),
               "reference_law": CEMENT_REFERENCE,
               "solid_fraction": float((4 / 3 * np.pi * radius**3).sum() / cell.prod())},
    )


def bulk_shear(E, nu):
    """(K, G) of an isotropic solid from Young's modulus E and Poisson ratio nu: E/(3 (1 - 2 nu)), E/(2 (1 + nu))."""
    E, nu = np.asarray(E, dtype=float), np.asarray(nu, dtype=float)
    return E / (3.0 * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))


def uniform_strain_moduli(bridges: xr.Dataset, law) -> tuple[float, float]:
    """(K_u, G_u) of the bonds under a uniform strain (module docstring), Pa."""
    pos, cell = bridges.position.values, bridges.cell.values
    branch = pos[bridges.id2.values] - pos[bridges.id1.values]
    branch -= cell * np.round(branch / cell)
    l2 = np.sum(branch**2, axis=1)
    kn, ks = bridges.kn.sel(law=law).values, bridges.ks.sel(law=law).values
    volume = float(cell.prod())
    return float(np.sum(kn * l2) / (9.0 * volume)), float(np.sum(l2 * (kn + 1.5 * ks)) / (15.0 * volume))


def cement_moduli_dataset(bridges: xr.Dataset, stiffness: xr.Dataset, loading: xr.Dataset) -> xr.Dataset:
    """The cemented packing's moduli by law (:func:`.loading.law_moduli`: the exact solve, YADE's
    loading of the reference law beside it), Dvorkin's effective medium beside them (module docstring)."""
    ds = law_moduli(bridges, stiffness, loading)
    laws = list(ds.law.values)
    n_bridges, n_particles = bridges.sizes["bridge"], bridges.sizes["particle"]
    coordination = 2.0 * n_bridges / n_particles
    porosity = 1.0 - bridges.attrs["solid_fraction"]
    kn = bridges.kn.sel(law=laws).mean("bridge").values
    ks = bridges.ks.sel(law=laws).mean("bridge").values
    K_em, G_em = dvorkin.pack_moduli(0.5 / kn, 0.5 / ks, bridges.attrs["r_mean"], coordination, porosity)
    K, G = bulk_shear(ds.E.values, ds.nu.values)
    K_u, G_u = np.array([uniform_strain_moduli(bridges, law) for law in laws]).T
    law = "law"
    ds = ds.assign(
        K=(law, K, {"units": "Pa", "long_name": "bulk modulus of the DEM packing, E/(3 (1 - 2 nu))"}),
        G=(law, G, {"units": "Pa", "long_name": "shear modulus of the DEM packing, E/(2 (1 + nu))"}),
        K_effective_medium=(law, K_em, {"units": "Pa", "long_name": "Dvorkin's K_dry (pack_moduli) with the law"}),
        G_effective_medium=(law, G_em, {"units": "Pa", "long_name": "Dvorkin's G_dry (pack_moduli) with the law"}),
        K_em_rel_diff=(law, K_em / K - 1, {**ONE, "long_name": "K_dry/K_DEM - 1"}),
        G_em_rel_diff=(law, G_em / G - 1, {**ONE, "long_name": "G_dry/G_DEM - 1"}),
        K_uniform_strain=(law, K_u, {"units": "Pa", "long_name": "K of the packing's own bonds under uniform strain"}),
        G_uniform_strain=(law, G_u, {"units": "Pa", "long_name": "G of the packing's own bonds under uniform strain"}),
        nu_rel_diff=(law, ds.nu.values / ds.nu.sel(law=ds.attrs["reference_law"]).values - 1,
                     {**ONE, "long_name": "nu relative to the reference law"}),
    )
    ds.attrs.update({
        "title": "Effective moduli of the cemented packing (touching grains) by contact law",
        "coordination": coordination, "porosity": porosity,
        "grain_error_max": float(bridges.grain_error.max()),
        "grain_error_tangential_max": float(bridges.grain_error_tangential.max()),
        "alpha_min": float(bridges.alpha.min()), "alpha_max": float(bridges.alpha.max()),
        "gap_over_r_mean_max": float(bridges.gap.max() / bridges.attrs["r_mean"]),
        "gap_over_r_mean_median": float(bridges.gap.median() / bridges.attrs["r_mean"]),
        "Lambda_n": bridges.attrs["Lambda_n"], "Lambda_t": bridges.attrs["Lambda_t"],
    })
    return ds
