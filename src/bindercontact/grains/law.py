r"""The contact law of two spheres bonded by a binder bridge, touching grains included.

Where :mod:`bindercontact.contact_law` takes the paper's profile h(r) = h0 (1 + d r^2/a^2)
(0 <= d < 1), this law takes the geometry of the grains: spheres of radius ``R``
bonded over r <= a, half-gap ``h(r) = h0 + R - sqrt(R^2 - r^2)`` (``gap="sphere"``) or
``h0 + r^2/(2R)`` (``gap="parabolic"``, the paper's profile with d = a^2/(2 R h0)),
so h0 = 0 (touching grains, the geometry of Dvorkin's contact-cement model) and every
d >= 0 are covered. The accurate value is the sphere-gap solver's
(:mod:`bindercontact.reduced.spheres`, relative error estimate against a second resolution,
held to 1e-8); the closed form is ``C1 + C2`` with the binder term integrated over the
actual gap (:func:`bindercontact.reduced.spheres.rigid_particle_compliance`, zero at h0 = 0)
and C2 the rigid-binder term of eq. (24) / (25).

For a touching pair (h0 = 0) the law also gives Dvorkin's variables Λ and α = a/R,
the exact stiffness factor (Ŝn or Ŝτ, :mod:`bindercontact.grains.dvorkin`), Dvorkin's fitted
factor as ``open_petro_elastic`` codes it (an optional dependency: the
``rockphysics`` extra), the compliance that fit stands for, and its relative error.

.. code-block:: python

    from bindercontact.grains import law as grain_law
    law = grain_law.normal_grain_law(E1=96e9, nu1=0.064, E2=20e9, R=1e-4, a=3e-5)
    law.accurate.compliance, law.spring_stiffness.accurate   # m/N, N/m
    law.dvorkin.fit_error                                     # Dvorkin's Ŝn/exact - 1

Conventions as in :mod:`bindercontact.conventions`: ``E2`` the binder's constrained
modulus, ``G1``, ``G2`` shear moduli, a compliance is delta/P with delta one grain's
centroid relative to the mid-plane, and the centre-to-centre spring is k = 1/(2 C).
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass

import numpy as np

from bindercontact import closed_form
from bindercontact._checks import flag, representable_result, scalar
from bindercontact.errors import ToleranceWarning
from bindercontact.grains import dvorkin
from bindercontact.reduced import spheres

__all__ = ["GrainInputs", "GrainClosedForm", "DvorkinComparison", "GrainLaw", "normal_grain_law",
           "tangential_grain_law"]


@dataclass(frozen=True)
class GrainInputs:
    """``M1`` the grain's modulus (E1 normal, G1 tangential), ``nu1`` its Poisson ratio,
    ``M2`` the binder's (E2 constrained, G2 shear), ``R`` grain radius, ``a`` bond
    radius, ``h0`` half-gap on the axis, ``gap`` the profile, ``d`` = a^2/(2 R h0)
    (None for touching grains, where it is infinite)."""

    M1: float
    nu1: float
    M2: float
    R: float
    a: float
    h0: float
    gap: str
    d: float | None


@dataclass(frozen=True)
class GrainAccurate:
    """The sphere-gap solution: ``compliance`` (length/force), its relative
    ``error_estimate`` against a second resolution, the ``tolerance`` it is held to
    and ``converged`` = error_estimate <= tolerance."""

    compliance: float
    error_estimate: float
    tolerance: float
    converged: bool


@dataclass(frozen=True)
class GrainClosedForm:
    """``best`` = ``binder`` + ``particle``: the binder term over the actual gap
    (rigid grains; 0 at h0 = 0) and the rigid-binder term C2 of eq. (24)/(25)
    (length/force)."""

    best: float
    binder: float
    particle: float


@dataclass(frozen=True)
class GrainSprings:
    """k = 1/(2 C) between the grain centres (force/length), C accurate or the closed form."""

    accurate: float
    closed_form_best: float


@dataclass(frozen=True)
class DvorkinComparison:
    """Dvorkin's contact-cement factor against the exact one (touching grains only).

    ``Lambda`` Λn or Λτ, ``alpha`` a/R, ``inside_mapped_box``: (Λ, α) in the box the
    ``dvorkin`` stage maps; ``exact_factor`` Ŝ of the accurate compliance,
    ``fitted_factor`` Dvorkin's fit (open_petro_elastic), ``fitted_compliance`` the
    compliance it stands for (None where the fit is not positive), ``fit_error``
    fitted/exact - 1 (dimensionless).
    """

    Lambda: float
    alpha: float
    inside_mapped_box: bool
    exact_factor: float
    fitted_factor: float
    fitted_compliance: float | None
    fit_error: float


@dataclass(frozen=True)
class GrainLaw:
    """One bonded grain pair's law (:func:`normal_grain_law`, :func:`tangential_grain_law`);
    ``dvorkin`` is None unless h0 = 0."""

    problem: str
    inputs: GrainInputs
    closed_form: GrainClosedForm
    accurate: GrainAccurate
    spring_stiffness: GrainSprings
    dvorkin: DvorkinComparison | None

    def as_dict(self) -> dict:
        """Nested dict of plain values, the fields in order (the CLI's JSON keys)."""
        return asdict(self)


def _dvorkin(problem, M1, nu1, M2, R, a, C) -> DvorkinComparison:
    alpha = a / R
    with np.errstate(all="ignore"):  # a factor outside float64 is refused below
        if problem == "normal":
            lam, exact = float(dvorkin.normal_lambda(M1, nu1, M2)), float(dvorkin.normal_factor(C, R, M2))
            implied = dvorkin.normal_compliance_from_factor
        else:
            lam, exact = float(dvorkin.shear_lambda(M1, M2)), float(dvorkin.shear_factor(C, R, M2))
            implied = dvorkin.shear_compliance_from_factor
        try:  # open_petro_elastic's fit in Python floats: a power of an extreme Lambda overflows
            fitted = dvorkin.fitted_factor(problem, M1, nu1, M2, alpha)
        except (OverflowError, ZeroDivisionError):
            fitted = float("nan")
        fitted_C = float(implied(fitted, R, M2)) if fitted > 0 else None
        error = float(np.float64(fitted) / exact - 1.0)
    if not all(np.isfinite(v) for v in (lam, exact, fitted, error, 1.0 if fitted_C is None else fitted_C)):
        raise ValueError(f"Dvorkin's comparison is not finite at Lambda={lam!r}, alpha=a/R={alpha!r} (exact factor "
                         f"{exact!r}, fitted {fitted!r}; allowed: inputs where Lambda and Dvorkin's fit are finite "
                         "float64, or with_dvorkin=False)")
    lo_l, hi_l = dvorkin.COMPARED_LAMBDA
    lo_a, hi_a = dvorkin.COMPARED_ALPHA
    return DvorkinComparison(
        Lambda=lam, alpha=alpha, inside_mapped_box=bool(lo_l <= lam <= hi_l and lo_a <= alpha <= hi_a),
        exact_factor=exact, fitted_factor=fitted,
        fitted_compliance=fitted_C, fit_error=error)


def _grain_law(problem, solver, particle_term, M1, nu1, M2, R, a, h0, gap, with_dvorkin) -> GrainLaw:
    moduli = ("E1", "E2") if problem == "normal" else ("G1", "G2")
    M1, nu1, M2, R, a, h0 = (scalar(n, v, "the law takes a scalar per input, one grain pair") for n, v in
                             ((moduli[0], M1), ("nu1", nu1), (moduli[1], M2), ("R", R), ("a", a), ("h0", h0)))
    with_dvorkin = flag("with_dvorkin", with_dvorkin)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ToleranceWarning)
        sol = solver(M1, nu1, M2, R=R, a=a, h0=h0, gap=gap)
    C = float(sol.compliance)
    binder = float(spheres.rigid_particle_compliance(M2, R, a, h0, gap))
    names, values = (moduli[0], "nu1", moduli[1], "R", "a", "h0"), (M1, nu1, M2, R, a, h0)
    with np.errstate(all="ignore"):
        particle = float(representable_result(particle_term(M1, nu1, a), names, values, "particle compliance C2"))
        best = binder + particle
        springs = [float(representable_result(0.5 / c, names, values, "spring stiffness")) for c in (C, best)]
    return GrainLaw(
        problem=problem,
        inputs=GrainInputs(M1=M1, nu1=nu1, M2=M2, R=R, a=a, h0=h0, gap=gap,
                           d=float(spheres.shape_parameter(R, a, h0)) if h0 > 0.0 else None),
        closed_form=GrainClosedForm(best=best, binder=binder, particle=particle),
        accurate=GrainAccurate(compliance=C, error_estimate=float(sol.error_estimate),
                               tolerance=float(sol.resolution["tol"]), converged=bool(sol.converged)),
        spring_stiffness=GrainSprings(*springs),
        dvorkin=_dvorkin(problem, M1, nu1, M2, R, a, C) if h0 == 0.0 and with_dvorkin else None)


def normal_grain_law(E1, nu1, E2, R, a, h0=0.0, gap: str = "sphere", with_dvorkin: bool = True) -> GrainLaw:
    """The normal law of two grains of radius ``R`` bonded over r <= ``a`` (module docstring).

    ``E1`` grain Young's modulus, ``nu1`` its Poisson ratio, ``E2`` binder constrained
    modulus, ``h0 >= 0`` the half-gap on the axis, ``gap`` ``"sphere"`` or
    ``"parabolic"``; ``with_dvorkin`` (h0 = 0 only) compares with Dvorkin's Ŝn (needs
    open_petro_elastic). Scalars in any consistent units; raises ValueError on bad input.
    """
    return _grain_law("normal", spheres.solve_normal, closed_form.particle_compliance_normal,
                      E1, nu1, E2, R, a, h0, gap, with_dvorkin)


def tangential_grain_law(G1, nu1, G2, R, a, h0=0.0, gap: str = "sphere", with_dvorkin: bool = True) -> GrainLaw:
    """The tangential (vector model) law of two bonded grains; ``G1``, ``G2`` shear moduli,
    the rest as :func:`normal_grain_law` (Dvorkin's Ŝτ)."""
    return _grain_law("tangential", spheres.solve_tangential, closed_form.particle_compliance_tangential,
                      G1, nu1, G2, R, a, h0, gap, with_dvorkin)
