r"""The springs of bonded particles for a DEM code: kn and ks between the centres, with their error bounds.

:func:`bond_springs` takes what a DEM user knows: the particle's Young's modulus
``E1`` and Poisson ratio ``nu1``, the binder's shear modulus ``G2`` and Poisson ratio
``nu2``, and the bond's geometry, either the paper's profile (``d``) or the grains'
radius (``R``). It derives the moduli the contact law takes (:mod:`bindercontact.moduli`),

.. math:: G_1 = \frac{E_1}{2 (1 + \nu_1)}, \qquad
          M_2 = \frac{2 G_2 (1 - \nu_2)}{1 - 2 \nu_2}\ \text{(eq. (3), the binder's constrained modulus)},

and returns the spring stiffnesses between the particle centres,

.. math:: k_n = \frac{1}{2 C_z}, \qquad k_s = \frac{1}{2 C_x}

(C = delta/P with delta one particle's centroid against the mid-plane, so the centres
approach by 2 delta; :mod:`bindercontact.conventions`), in force/length (N/m from Pa
and m).

Geometry (exactly one of):

* ``d``: the half-gap h(r) = h0 (1 + d r^2/a^2) of eq. (1), h0 > 0, 0 <= d < 1. The
  law is the chooser's (:func:`bindercontact.chooser.normal`,
  :func:`~bindercontact.chooser.tangential`): with ``rtol`` (default 0.01) each spring
  gets the cheapest model whose relative error bound against full elasticity is <=
  rtol (the chooser is held to rtol/(1 + rtol) on C, so that k = 1/(2C) meets rtol).
  Inside the validated box (:data:`bindercontact.fastlaw.envelope.BOX`: h0/a in [0.01, 0.25],
  nu2 in [0, 0.45], E1/M2 and G1/G2 in [0.01, 100], d in [0, 0.9], nu1 in [0, 0.4]) the
  tabulated edge-aware law (``layer_interpolated``) meets 1 % at the cost of a table
  look-up nearly everywhere (not at the corner of thick, nearly incompressible binder).
  Contacts only FEM can serve raise
  :class:`~bindercontact.errors.FEMRequired` (how many, which bound of the box, the
  cost) unless ``allow_fem=True``. ``rtol=None``: the model of smallest bound at table
  cost, bound NaN outside the box.
* ``R``: two spheres of radius R bonded over r <= a <= R, half-gap h(r) = h0 + R -
  sqrt(R^2 - r^2), h0 >= 0 (touching grains included; every d). The law is the
  sphere-gap reduced model (:mod:`bindercontact.reduced.spheres`, numerical error estimate held
  to 1e-8), whose modelling error against full elasticity is not tabulated: the bound
  is NaN and ``rtol`` must be None. It has no vector path: one normal and one
  tangential solve per distinct contact (rows equal in all inputs are solved once),
  tens of milliseconds each (README). For spheres of radii R1, R2 use the equivalent
  radius of :func:`bindercontact.geometry.bridge`.

Arguments broadcast; any consistent units. Bad input raises ValueError naming the
parameter, the bad value (with its index in an array) and the allowed range.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from bindercontact import chooser, moduli
from bindercontact._checks import as_float_array, broadcast, poisson_ratio, positive, tolerance
from bindercontact.errors import FEMRequired, ToleranceWarning
from bindercontact.reduced import spheres

__all__ = ["BondSprings", "bond_springs"]


@dataclass(frozen=True)
class BondSprings:
    """The springs of :func:`bond_springs`, arrays of the broadcast shape.

    ``kn``, ``ks``: normal and tangential stiffness between the particle centres,
    1/(2 C) (force/length); ``kn_error``, ``ks_error``: their relative error bounds
    against full elasticity (NaN: unknown), e/(1 - e) from the bound e of C
    (:func:`spring_bound`); ``kn_model``, ``ks_model``: the model that served each contact
    (:data:`bindercontact.chooser.MODELS`, or ``"sphere_gap"``); ``rtol`` the
    tolerance asked (None: none); ``note`` what the bounds cover.
    """

    kn: np.ndarray
    ks: np.ndarray
    kn_error: np.ndarray
    ks_error: np.ndarray
    kn_model: np.ndarray
    ks_model: np.ndarray
    rtol: float | None
    note: str


def spring_bound(compliance_bound) -> np.ndarray:
    """The relative bound of k = 1/(2C) from that of C: |C/C_e - 1| <= e gives |k/k_e - 1| <= e/(1 - e)."""
    e = np.asarray(compliance_bound, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(e < 1.0, e / (1.0 - e), np.where(np.isnan(e), np.nan, np.inf))


def _profile_springs(E1, nu1, G1, G2, M2, nu2, a, h0, d, rtol, allow_fem) -> BondSprings:
    """Both loads by the chooser, held to rtol/(1 + rtol) on C so that k meets rtol; FEM needed by either
    load is reported once, for both."""
    rtol_c = None if rtol is None else rtol / (1.0 + rtol)
    laws, needs = {}, []
    for problem, law, first, second in (("normal", chooser.normal, E1, M2), ("tangential", chooser.tangential, G1, G2)):
        try:
            laws[problem] = law(first, nu1, second, h0=h0, d=d, a=a, nu2=nu2, rtol=rtol_c, allow_fem=allow_fem)
        except FEMRequired as exc:
            needs.append(exc)
    if needs:
        outside = {}
        for exc in needs:
            for k, v in exc.outside.items():
                outside[k] = outside.get(k, 0) + v
        raise FEMRequired(f"for rtol={rtol:g} on kn, ks (rtol/(1 + rtol) on the compliances): "
                                  + " And: ".join(str(e) for e in needs), sum(e.count for e in needs),
                                  sum(e.seconds for e in needs), outside)
    n, t = laws["normal"], laws["tangential"]
    if rtol is None:
        note = ("no rtol: each spring by the model of smallest bound at table cost; bounds of k = 1/(2C) against "
                "full elasticity, NaN outside the validated box")
    else:
        note = (f"each spring by the cheapest model whose bound of k = 1/(2C) against full elasticity is <= "
                f"rtol = {rtol:g}")
    return BondSprings(kn=n.stiffness, ks=t.stiffness, kn_error=spring_bound(n.error), ks_error=spring_bound(t.error),
                       kn_model=n.model, ks_model=t.model, rtol=rtol, note=note)


def _sphere_gap_springs(E1, nu1, G1, G2, M2, R, a, h0) -> BondSprings:
    """The sphere-gap reduced model, solved once per distinct contact (no vector path exists)."""
    R, a, h0 = spheres.checked_geometry(R, a, h0, "sphere")  # a <= R, h0 >= 0, named errors
    columns = broadcast(E1=E1, nu1=nu1, G1=G1, G2=G2, M2=M2, R=R, a=a, h0=h0)
    shape = columns[0].shape
    rows, inverse = np.unique(np.stack([c.ravel() for c in columns], axis=1), axis=0, return_inverse=True)
    kn, ks = np.empty(len(rows)), np.empty(len(rows))
    with warnings.catch_warnings():
        warnings.simplefilter("error", ToleranceWarning)  # a missed 1e-8 tolerance is an error, not a value
        for k, (e1, n1, g1, g2, m2, r, aa, hh) in enumerate(rows):
            kn[k] = 0.5 / spheres.solve_normal(e1, n1, m2, R=r, a=aa, h0=hh).compliance
            ks[k] = 0.5 / spheres.solve_tangential(g1, n1, g2, R=r, a=aa, h0=hh).compliance
    inverse = inverse.ravel()
    nan = np.full(shape, np.nan)
    model = np.full(shape, "sphere_gap", dtype=object)
    note = ("sphere gap (R given): the reduced model with the exact gap, numerical error below 1e-8; its modelling "
            "error against full elasticity is not tabulated (bounds NaN)")
    return BondSprings(kn=kn[inverse].reshape(shape), ks=ks[inverse].reshape(shape), kn_error=nan, ks_error=nan.copy(),
                       kn_model=model, ks_model=model.copy(), rtol=None, note=note)


def bond_springs(E1, nu1, *, G2, nu2, a, h0, d=None, R=None, rtol=0.01, allow_fem=False) -> BondSprings:
    """kn, ks between the centres of particles bonded by a binder, with error bounds (module docstring).

    ``E1`` particle Young's modulus, ``nu1`` its Poisson ratio; keyword-only: ``G2``
    binder shear modulus, ``nu2`` its Poisson ratio, ``a`` bonded radius, ``h0``
    binder thickness on the axis (particle to mid-plane, half the gap), and exactly one
    of ``d`` (eq. (1)) or ``R`` (grain radius, sphere gap). ``rtol``: relative
    tolerance of each spring against full elasticity (profile only; None: the most
    accurate model at table cost; with ``R`` it must be None); ``allow_fem``: let FEM
    (seconds a contact) serve contacts no cheaper model can. Arrays broadcast.
    """
    if (d is None) == (R is None):
        raise ValueError("give exactly one of d= (the paper's profile h0 (1 + d r^2/a^2), 0 <= d < 1) or R= (the "
                         f"grains' radius: the sphere gap, h0 >= 0); got d={d!r}, R={R!r}")
    E1, nu1 = positive("E1", E1), poisson_ratio("nu1", nu1)
    G2, nu2 = positive("G2", G2), poisson_ratio("nu2", nu2)
    shape = {"d": d} if R is None else {"R": R}  # the names of the inputs, in any shape clash
    broadcast(E1=E1, nu1=nu1, G2=G2, nu2=nu2, **{k: as_float_array(k, v) for k, v in (("a", a), ("h0", h0),
                                                                                      *shape.items())})
    G1, M2 = moduli.shear_modulus(E1, nu1), moduli.constrained_modulus(G2, nu2)
    if d is not None:
        rtol = None if rtol is None else tolerance("rtol", rtol)
        return _profile_springs(E1, nu1, G1, G2, M2, nu2, a, h0, d, rtol, allow_fem)
    if rtol is not None:
        raise ValueError(f"rtol={rtol!r} is not allowed with R= (allowed: rtol=None): the sphere-gap model's error "
                         "against full elasticity is not tabulated, so no tolerance can be guaranteed; pass "
                         "rtol=None for the sphere-gap reduced model (bounds NaN), or d= for the validated law")
    return _sphere_gap_springs(E1, nu1, G1, G2, M2, R, a, h0)
