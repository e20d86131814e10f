r"""The contact law of a particle-binder joint, for discrete-element codes.

Two particles bonded over a disk of radius ``a`` by a thin elastic binder of
thickness h(r) = h0 (1 + d r^2/a^2) (eq. 1) between each particle and the mid-plane.
:func:`normal_law` and :func:`tangential_law` return, for one joint, the paper's
closed forms with their bounds, the accurate numerical solution with its relative
error estimate, the fast laws (the interpolated law, equal to the accurate solution
to its stated bound, and the corrected closed form) with their validated error
bounds, the stiffness of the spring between the particle centres,
k = 1/(2 C), and (normal) indications of the modelling error of eq. (7):

.. code-block:: python

    from bindercontact import contact_law
    law = contact_law.normal_law(E1=70e9, nu1=0.2, E2=2e9, a=1e-3, h0=2.5e-4, d=0.25)
    law.spring_stiffness.accurate     # N/m, between the particle centres
    law.accurate.converged            # the error estimate met its tolerance
    law.interpolated.compliance, law.interpolated.error_bound   # closed-form cost

Conventions (:mod:`bindercontact.conventions`): E1 is the particle's Young's
modulus, E2 the binder's constrained modulus 2 G2 (1 - nu2)/(1 - 2 nu2), G1, G2
shear moduli; a compliance is delta/P with delta the displacement of one particle's
centroid relative to the mid-plane, so the centre-to-centre displacement is
2 delta. Inputs in any consistent units (SI: Pa, m; compliances then in m/N,
stiffnesses in N/m). Results are frozen dataclasses of Python floats;
``as_dict()`` gives the nested dict that ``bindercontact normal --json`` prints.

:func:`normal` and :func:`tangential` (from :mod:`bindercontact.chooser`) are the
vectorized law that picks, per contact, the cheapest model whose error bound against
full elasticity meets a tolerance ``rtol`` (FEM only with ``allow_fem=True``). Geometry
(``a``, ``h0``, ``d``) is keyword-only everywhere here, with no default length.

This module imports numpy and scipy only (and, for ``with_fem`` or a tolerance only
FEM meets, the FEM packages).
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass, replace

from bindercontact._checks import flag, poisson_ratio, positive, representable_result, scalar
from bindercontact.chooser import MODELS, ChosenLaw, normal, tangential
from bindercontact.errors import FEMRequired, ToleranceNotMet, ToleranceWarning

__all__ = ["MODELS", "ChosenLaw", "FEMRequired", "ToleranceNotMet", "normal", "tangential", "normal_law",
           "tangential_law"]


# ---------------------------------------------------------------- results ---
@dataclass(frozen=True)
class ClosedForms:
    """The paper's closed-form compliances of one joint (length/force).

    Normal (tangential): ``best`` C1 + C2, eq. (42) ((43)); ``lower`` b2 C1 + C2,
    eq. (39) ((41)); ``upper`` C1 + b1 C2, eq. (31) (C1 + 2 b1/(2 - nu1) C2, (35));
    ``binder`` C1, the rigid-particle limit, eq. (20) ((21)); ``particle`` C2, the
    rigid-binder limit, eq. (24) ((25)).
    """

    best: float
    lower: float
    upper: float
    binder: float
    particle: float


@dataclass(frozen=True)
class Accurate:
    """The accurate numerical solution: ``compliance`` (length/force), its relative
    ``error_estimate`` |C - C_check|/|C|, the ``tolerance`` it is held to and
    ``converged`` = error_estimate <= tolerance (False: the value is unreliable)."""

    compliance: float
    error_estimate: float
    tolerance: float
    converged: bool


@dataclass(frozen=True)
class FastLaw:
    """A fast law's value (:mod:`bindercontact.fastlaw.interpolated`, :mod:`bindercontact.fastlaw.corrected`):
    ``compliance`` (length/force) and ``error_bound``, the law's validated relative
    error bound against the accurate solver at the tables' reference resolution
    (package data, dimensionless; against ``accurate``, at the solver's default
    resolution, add ``accurate.error_estimate``)."""

    compliance: float
    error_bound: float


@dataclass(frozen=True)
class SpringStiffness:
    """k = 1/(2 C) of the spring between the particle centres (force/length), with C
    the ``accurate`` solution or the ``closed_form_best`` estimate."""

    accurate: float
    closed_form_best: float


@dataclass(frozen=True)
class InterfaceShear:
    """The interface shear that eq. (6) leaves out, from the rigid-binder limit.

    ``bonded_over_frictionless``: stiffness of a rigid punch bonded to the particle
    over that of a frictionless one, (1 - nu1) ln(3 - 4 nu1)/(1 - 2 nu1), exact
    (Mossakovskii over Boussinesq); ``particle_part_change``: the relative change of
    C = C1z + C2z if the particle part stiffened by that factor. An indication of
    scale, not a bound; dimensionless.
    """

    bonded_over_frictionless: float
    particle_part_change: float


@dataclass(frozen=True)
class BinderModuli:
    """The binder's ``shear`` modulus G2 and ``youngs`` modulus 2 G2 (1 + nu2), from
    its constrained modulus E2 and Poisson ratio (units of E2)."""

    shear: float
    youngs: float


@dataclass(frozen=True)
class FEMCheck:
    """The joint as full axisymmetric elasticity (:mod:`bindercontact.fem.normal`).

    ``compliance`` C_FEM (length/force) with its relative ``error_estimate``;
    ``error_of_accurate`` and ``error_of_best``: C/C_FEM - 1 with C of eq. (7) and of
    eq. (42); ``spring_stiffness`` 1/(2 C_FEM).
    """

    compliance: float
    error_estimate: float
    error_of_accurate: float
    error_of_best: float
    spring_stiffness: float


@dataclass(frozen=True)
class NormalInputs:
    """E1 particle Young's modulus, nu1 its Poisson ratio, E2 binder constrained
    modulus, a bond radius, h0 binder thickness on the axis, d shape parameter of
    eq. (1), nu2 the binder's Poisson ratio or None."""

    E1: float
    nu1: float
    E2: float
    a: float
    h0: float
    d: float
    nu2: float | None


@dataclass(frozen=True)
class TangentialInputs:
    """G1 particle shear modulus, nu1 its Poisson ratio, G2 binder shear modulus, a bond
    radius, h0 binder thickness on the axis, d shape parameter, model of the solution."""

    G1: float
    nu1: float
    G2: float
    a: float
    h0: float
    d: float
    model: str


@dataclass(frozen=True)
class NormalLaw:
    """The normal contact law of one joint (:func:`normal_law`).

    ``binder_moduli`` is None without nu2, ``fem`` None unless requested.
    """

    inputs: NormalInputs
    closed_form: ClosedForms
    accurate: Accurate
    interpolated: FastLaw
    corrected: FastLaw
    spring_stiffness: SpringStiffness
    interface_shear: InterfaceShear
    binder_moduli: BinderModuli | None
    fem: FEMCheck | None

    def as_dict(self) -> dict:
        """Nested dict of plain values, the fields in order (the CLI's JSON keys)."""
        return asdict(self)


@dataclass(frozen=True)
class TangentialLaw:
    """The tangential contact law of one joint (:func:`tangential_law`); ``interpolated``
    and ``corrected`` are of the vector model whatever the ``model`` of ``accurate``."""

    inputs: TangentialInputs
    closed_form: ClosedForms
    accurate: Accurate
    interpolated: FastLaw
    corrected: FastLaw
    spring_stiffness: SpringStiffness

    def as_dict(self) -> dict:
        """Nested dict of plain values, the fields in order (the CLI's JSON keys)."""
        return asdict(self)


# --------------------------------------------------------------- the laws ---
def _closed_forms(law, moduli3, h0, d, a) -> ClosedForms:
    """Every closed form of ``law`` at the joint: ``moduli3`` the particle's modulus, its
    Poisson ratio and the binder's modulus, then the geometry."""
    return ClosedForms(**{e: float(law(*moduli3, h0=h0, d=d, a=a, estimate=e))
                          for e in ("best", "lower", "upper", "binder", "particle")})


def _fast_laws(problem: str, moduli3, h0, d, a) -> dict[str, FastLaw]:
    """The interpolated and corrected laws of ``problem`` at the joint (as :func:`_closed_forms`)."""
    from bindercontact.fastlaw import corrected, interpolated

    out = {}
    for name, module in (("interpolated", interpolated), ("corrected", corrected)):
        law = module.normal_compliance_with_bound if problem == "normal" else module.tangential_compliance_with_bound
        C, bound = law(*moduli3, h0=h0, d=d, a=a)
        out[name] = FastLaw(compliance=float(C), error_bound=float(bound))
    return out


#: The end of the scalar laws' array messages: where arrays go.
_ARRAYS = {"normal": "the law takes one joint; use contact_law.normal() for arrays",
           "tangential": "the law takes one joint; use contact_law.tangential() for arrays"}


def _scalars(problem: str, **inputs) -> list[float]:
    """The inputs of one joint as Python floats (ValueError naming an array, a bool or a string)."""
    return [scalar(name, value, _ARRAYS[problem]) for name, value in inputs.items()]


def _springs(C: float, best: float, names, values) -> SpringStiffness:
    """k = 1/(2 C), refused where it overflows or underflows (:func:`representable_result`)."""
    k, k_best = (float(representable_result(0.5 / c, names, values, "spring stiffness")) for c in (C, best))
    return SpringStiffness(accurate=k, closed_form_best=k_best)


def interface_shear_indication(nu1, C1z, C2z) -> InterfaceShear:
    """The interface shear indication (:class:`InterfaceShear`) for the particle's
    Poisson ratio nu1 and the closed-form parts C1z (20), C2z (24) (length/force)."""
    from bindercontact.fem import normal as fem

    ratio = float(fem.frictionless_punch_compliance(1.0, nu1, a=1.0) / fem.bonded_punch_compliance(1.0, nu1, a=1.0))
    return InterfaceShear(bonded_over_frictionless=ratio, particle_part_change=-(1.0 - 1.0 / ratio) * C2z / (C1z + C2z))


def binder_moduli_from_constrained(E2, nu2) -> BinderModuli:
    """The binder's shear and Young's moduli from its constrained modulus E2 and nu2.

    G2 = E2 (1 - 2 nu2)/(2 (1 - nu2)) inverts E2 = 2 G2 (1 - nu2)/(1 - 2 nu2) of
    eq. (3) (:func:`bindercontact.moduli.shear_from_constrained`); Young's modulus is
    2 G2 (1 + nu2). Units of E2; raises ValueError on bad input.
    """
    from bindercontact import moduli

    E2, nu2 = positive("E2", E2), poisson_ratio("nu2", nu2)
    G2 = float(moduli.shear_from_constrained(E2, nu2))
    return BinderModuli(shear=G2, youngs=float(moduli.youngs_modulus(G2, nu2)))


def normal_law(E1, nu1, E2, *, a, h0, d, nu2=None, with_fem=False) -> NormalLaw:
    """The normal contact law of one joint: closed forms, eq. (7), spring, modelling error.

    E1 particle Young's modulus, nu1 its Poisson ratio, E2 binder constrained modulus;
    keyword-only, no default: a bond radius, h0 binder thickness on the axis, d shape
    parameter of eq. (1); ``nu2`` the binder's Poisson ratio (optional: gives :class:`BinderModuli`);
    ``with_fem`` (needs nu2) also solves the joint by
    :func:`bindercontact.fem.normal.normal_compliance_with_error` at its default resolution
    (a second or two). The accurate solution is that of
    :func:`bindercontact.reduced.normal.compliance_with_error` at its defaults; a missed
    tolerance is reported in ``accurate.converged``, not warned. ``interpolated`` and
    ``corrected``: :func:`bindercontact.fastlaw.interpolated.normal_compliance_with_bound` and
    :func:`bindercontact.fastlaw.corrected.normal_compliance_with_bound`. Scalars in any
    consistent units; raises ValueError on bad input.
    """
    from bindercontact import closed_form as cf
    from bindercontact.reduced import normal

    E1, nu1, E2, a, h0, d = _scalars("normal", E1=E1, nu1=nu1, E2=E2, a=a, h0=h0, d=d)
    nu2 = None if nu2 is None else _scalars("normal", nu2=nu2)[0]
    with_fem = flag("with_fem", with_fem)
    names, values = ("E1", "nu1", "E2", "a", "h0", "d"), (E1, nu1, E2, a, h0, d)
    closed = _closed_forms(cf.normal_compliance, (E1, nu1, E2), h0, d, a)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ToleranceWarning)
        C, estimate, converged = normal.compliance_with_error(E1, nu1, E2, h0=h0, d=d, a=a)
    C = float(representable_result(C, names, values))
    binder = None if nu2 is None else binder_moduli_from_constrained(E2, nu2)
    law = NormalLaw(
        inputs=NormalInputs(E1=float(E1), nu1=float(nu1), E2=float(E2), a=float(a), h0=float(h0), d=float(d),
                            nu2=None if nu2 is None else float(nu2)),
        closed_form=closed,
        accurate=Accurate(compliance=C, error_estimate=float(estimate), tolerance=normal.DEFAULT_TOL,
                          converged=bool(converged)),
        **_fast_laws("normal", (E1, nu1, E2), h0, d, a),
        spring_stiffness=_springs(C, closed.best, names, values),
        interface_shear=interface_shear_indication(nu1, closed.binder, closed.particle),
        binder_moduli=binder,
        fem=None,
    )
    if not with_fem:
        return law
    if binder is None:
        raise ValueError("fem needs nu2, the binder's Poisson ratio (allowed: -1 < nu2 < 0.5)")
    from bindercontact.fem import normal as fem

    C_fem, err = fem.normal_compliance_with_error(E1, nu1, binder.shear, nu2, h0=h0, d=d, a=a)
    C_fem = float(C_fem)
    check = FEMCheck(compliance=C_fem, error_estimate=float(err), error_of_accurate=C / C_fem - 1.0,
                     error_of_best=closed.best / C_fem - 1.0, spring_stiffness=1.0 / (2.0 * C_fem))
    return replace(law, fem=check)


def tangential_law(G1, nu1, G2, *, a, h0, d, model="vector") -> TangentialLaw:
    """The tangential contact law of one joint: closed forms, eqs. (10)-(14), spring.

    G1 particle shear modulus, nu1 its Poisson ratio, G2 binder shear modulus;
    keyword-only, no default: a bond radius, h0 binder thickness on the axis, d shape
    parameter; ``model`` of
    :func:`bindercontact.reduced.tangential.solve` (``"vector"``: both traction components,
    the full Cerruti tensor; ``"scalar"``: eq. (12) as posed), solved at its default
    resolution; a missed tolerance is reported in ``accurate.converged``, not warned.
    ``interpolated`` and ``corrected``: the vector model's fast laws
    (:func:`bindercontact.fastlaw.interpolated.tangential_compliance_with_bound`,
    :func:`bindercontact.fastlaw.corrected.tangential_compliance_with_bound`).
    Scalars in any consistent units; raises ValueError on bad input.
    """
    from bindercontact import closed_form as cf
    from bindercontact.reduced import tangential

    G1, nu1, G2, a, h0, d = _scalars("tangential", G1=G1, nu1=nu1, G2=G2, a=a, h0=h0, d=d)
    names, values = ("G1", "nu1", "G2", "a", "h0", "d"), (G1, nu1, G2, a, h0, d)
    closed = _closed_forms(cf.tangential_compliance, (G1, nu1, G2), h0, d, a)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ToleranceWarning)
        sol = tangential.solve(G1, nu1, G2, h0=h0, d=d, a=a, model=model)
    C = float(representable_result(sol.compliance, names, values))
    diag = sol.diagnostics
    return TangentialLaw(
        inputs=TangentialInputs(G1=float(G1), nu1=float(nu1), G2=float(G2), a=float(a), h0=float(h0),
                                d=float(d), model=model),
        closed_form=closed,
        accurate=Accurate(compliance=C, error_estimate=float(diag.error_estimate),
                          tolerance=float(diag.resolution["tol"]), converged=bool(diag.converged)),
        **_fast_laws("tangential", (G1, nu1, G2), h0, d, a),
        spring_stiffness=_springs(C, closed.best, names, values),
    )
