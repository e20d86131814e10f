r"""Closed-form compliances of the paper: extreme cases, bounds and best estimate.

Geometry (eq. 1): the binder thickness is h(r) = h0 (1 + d r^2/a^2), 0 <= d < 1.

Symbols and conventions are those of :mod:`bindercontact.conventions`: E1 the
particle's Young's modulus, E2 the binder's constrained modulus, G1, G2 shear
moduli, every compliance delta/P with delta one particle's centroid relative to the
mid-plane.

Units: any consistent set (e.g. N, m, Pa -> m/N).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from bindercontact._checks import broadcast, choice, poisson_ratio, positive, representable_result, shape_parameter
from bindercontact.kernels import ring_integral, ring_integral_approx
from bindercontact.quadrature import graded_rule

#: Coefficients of the paper's fit (30): c0..c4 of d^0..d^4 and c5 of d^5/(1+d).
PAPER_H_COEFFICIENTS = (5.699, -2.404, 1.495, -1.079, 0.841, -0.689)

H_SOURCES = ("integral", "paper")
H_KERNELS = ("exact", "approx", "approx-transcribed")
NORMAL_ESTIMATES = ("best", "upper", "lower", "binder", "particle")
#: Estimates that were served here and are now laws of their own (:mod:`bindercontact.fastlaw`).
MOVED_ESTIMATES = {"interpolated": "bindercontact.fastlaw.interpolated", "corrected": "bindercontact.fastlaw.corrected"}
CATALAN = 0.915965594177219015054603514932384110774


# ---------------------------------------------------------------- geometry ----
def X(d) -> np.ndarray:
    """X(d) = ln(1 + d)/d of eq. (19), with X(0) = 1; dimensionless."""
    d = shape_parameter(d)
    safe = np.where(d == 0.0, 1.0, d)
    return np.where(d == 0.0, 1.0, np.log1p(safe) / safe)


def _log1p_over(c, d):
    """ln(1 + d c)/d for c >= 0, continuous at d = 0 (value c).

    Where d c < 1e-17 the value is c to double precision (ln(1 + x) = x - x^2/2 + ...),
    and it is returned as such: the quotient would lose every digit once d c
    underflows to a subnormal number (d of order 1e-300 and below).
    """
    safe = np.where(d == 0.0, 1.0, d)
    x = safe * c
    return np.where((d == 0.0) | (x < 1e-17), c, np.log1p(x) / safe)


# -------------------------------------------------------------------- H(d) ----
def H_paper(d) -> np.ndarray:
    """The paper's fit (30): 5.699 - 2.404 d + 1.495 d^2 - 1.079 d^3 + 0.841 d^4 - 0.689 d^5/(1+d)."""
    d = shape_parameter(d)
    return fit_form(d) @ np.asarray(PAPER_H_COEFFICIENTS)


def fit_form(d) -> np.ndarray:
    """The basis of the paper's fit (30): columns 1, d, d^2, d^3, d^4, d^5/(1+d)."""
    d = np.asarray(d, dtype=float)
    return np.stack([d**0, d, d**2, d**3, d**4, d**5 / (1.0 + d)], axis=-1)


@lru_cache(maxsize=8)
def _H_rule(levels: int, n: int):
    """Graded rule in beta on (0, pi/4], nodes exact distances from the log singularity."""
    return graded_rule(np.pi / 4.0, levels, n)


def _ring_in_beta(beta, kernel: str) -> np.ndarray:
    """I(k) with k = cos 2 beta, from the exact complement 1 - k = 2 sin^2 beta."""
    omk = 2.0 * np.sin(beta) ** 2
    if kernel == "exact":
        return ring_integral(None, one_minus_k=omk)
    form = "intended" if kernel == "approx" else "transcribed"
    return ring_integral_approx(None, form=form, one_minus_k=omk)


def _H_weight(beta, d) -> np.ndarray:
    """The radial weight of H after the analytic R-integral (see :func:`H_integral`)."""
    alpha_lo = np.pi / 4.0 - beta
    alpha_hi = np.pi / 4.0 + beta
    cot2 = 1.0 / np.tan(alpha_hi) ** 2
    return X(d)[..., None] / (2.0 * np.cos(alpha_lo)) + _log1p_over(cot2, d[..., None]) / (
        2.0 * np.cos(alpha_hi)
    )


def H_integral(d, kernel: str = "exact", levels: int = 26, n: int = 16) -> np.ndarray:
    r"""H(d) from its definition, H = (h0/a^2) \int_0^a f(rho) drho, eqs. (26), (27), (30).

    In units r = a x, rho = a y the definition is the double integral

    .. math:: H(d) = \int_0^1\!\!\int_0^1 \frac{I(k)\,x}{(1 + d x^2)\sqrt{x^2+y^2}}\,dx\,dy,

    k = 2xy/(x^2+y^2). In polar coordinates x = R cos(alpha), y = R sin(alpha), k =
    sin 2 alpha depends on alpha only, and the R-integral is elementary,
    ∫_0^{R_max} R dR/(1 + d R^2 cos^2 alpha). With beta = |alpha - pi/4| this leaves

    .. math:: H(d) = \int_0^{\pi/4} I(\cos 2\beta)\Big[\frac{X(d)}{2\cos(\pi/4-\beta)}
              + \frac{\ln(1 + d\cot^2(\pi/4+\beta))}{2 d \cos(\pi/4+\beta)}\Big]\,d\beta,

    a one-dimensional integral whose only singularity is the logarithmic one of I at
    beta = 0, integrated on Gauss panels graded geometrically toward it. Error
    below 1e-14 relative at the default resolution (tested against H(0) = 2 + 4G,
    G Catalan's constant, and against an adaptive double quadrature).

    ``kernel="approx"`` uses I_a of (A4) (intended form) in place of I,
    ``"approx-transcribed"`` the transcribed I_a: hypotheses for how the paper's
    fit was obtained.
    """
    d = shape_parameter(d)
    choice("kernel", kernel, H_KERNELS)
    beta, w = _H_rule(levels, n)
    return (_H_weight(beta, np.atleast_1d(d)) * _ring_in_beta(beta, kernel)) @ w if d.ndim else (
        (_H_weight(beta, d[None]) * _ring_in_beta(beta, kernel)) @ w
    )[0]


def H_zero_closed_form() -> float:
    """H(0) = 4 ∫_0^1 E(k) dk = 2 + 4 G exactly (f(rho) = (4a/h0) E(rho/a) at d = 0)."""
    return 2.0 + 4.0 * CATALAN


def H(d, source: str = "integral") -> np.ndarray:
    """H(d) of eq. (30): ``"integral"`` from its definition, ``"paper"`` the paper's fit."""
    choice("source", source, H_SOURCES)
    return H_integral(d) if source == "integral" else H_paper(d)


def fit_H(d_nodes, H_values) -> np.ndarray:
    """Least-squares coefficients of the paper's form (30), minimising relative error."""
    A = fit_form(d_nodes) / np.asarray(H_values)[:, None]
    coef, *_ = np.linalg.lstsq(A, np.ones(len(H_values)), rcond=None)
    return coef


# --------------------------------------------------------------- f(rho) -------
def f_profile(rho, d, levels: int = 24, n: int = 12) -> np.ndarray:
    r"""f(rho) of eq. (27) in units of a/h0, from the corrected Appendix B form (B1).

    Polar coordinates (s, phi) about the field point give (B1) with the prefactor
    2 a^2/(d h0) (the transcription's "2a/(b h0)" has an undefined b):

    .. math:: f = \frac{4}{d}\int_0^{\pi/2}\frac{\arctan(X_1/X_2)}{X_2}\,d\varphi,\quad
              X_1 = \sqrt{1-\rho^2\sin^2\varphi},\ X_2 = \sqrt{\rho^2\sin^2\varphi + 1/d}

    (a = 1), evaluated in the form arctan(sqrt(d) X1/S)/(sqrt(d) S), S = sqrt(1 + d
    rho^2 sin^2 phi), which is regular at d = 0, where f = 4 E(rho) exactly. The
    integrand's near-singularity at phi = pi/2 when rho -> 1 is met by panels graded
    toward pi/2. ``rho`` in units of a, 0 <= rho <= 1.
    """
    from bindercontact._checks import in_range

    rho = in_range("rho", rho, 0.0, 1.0, hi_open=False)
    d = shape_parameter(d)
    rho, d = broadcast(rho=rho, d=d)
    t, w = graded_rule(np.pi / 2.0, levels, n)
    s2 = (rho[..., None] * np.cos(t)) ** 2  # sin^2(pi/2 - t) = cos^2 t
    S = np.sqrt(1.0 + d[..., None] * s2)
    X1 = np.sqrt(np.maximum(1.0 - s2, 0.0))
    sd = np.sqrt(d)[..., None]
    ratio = X1 / S
    safe = np.where(sd == 0.0, 1.0, sd)
    atan_scaled = np.where(sd == 0.0, ratio, np.arctan(safe * ratio) / safe)
    return 4.0 * (atan_scaled / S) @ w


def f_bounds(d) -> tuple[np.ndarray, np.ndarray]:
    """The bounds (B6) on f in units of a/h0: 4/(1+d) <= f <= 2 pi arctan(sqrt d)/sqrt d."""
    d = shape_parameter(d)
    sd = np.sqrt(np.where(d == 0.0, 1.0, d))
    upper = np.where(d == 0.0, 2.0 * np.pi, 2.0 * np.pi * np.arctan(sd) / sd)
    return 4.0 / (1.0 + d), upper


def punch_moment_of_f(d, levels: int = 20, n: int = 16) -> np.ndarray:
    r"""(4/(pi X)) ∫_0^1 f(y) p2(y) y dy with p2 = (1 - y^2)^(-1/2)/(2 pi) (unit load).

    This is the coefficient of C2z that the first best estimate (42) gets by putting
    the punch pressure p2 into (26); the paper says it gives exactly C1z + C2z, i.e.
    the value 1. With y = cos t the edge singularity disappears, y dy/sqrt(1-y^2) =
    cos t dt, and the remaining (1-y) ln(1-y) behaviour of f at y = 1 is met by
    panels graded toward t = 0.
    """
    d = shape_parameter(d)
    t, w = graded_rule(np.pi / 2.0, levels, n)
    y = np.cos(t)
    vals = f_profile(y[None, :], np.atleast_1d(d)[:, None]) * y[None, :] / (2.0 * np.pi)
    out = 4.0 / (np.pi * X(np.atleast_1d(d))) * (vals @ w)
    return out if d.ndim else out[0]


# ----------------------------------------------------------- b1, b2 -----------
def b1(d, source: str = "integral") -> np.ndarray:
    """b1 = 2 H(d)/(pi^2 X(d)) of eq. (32): the upper-bound factor on C2."""
    return 2.0 * H(d, source) / (np.pi**2 * X(d))


def b2(d) -> np.ndarray:
    """b2 = (pi/4)(1 + d/2) X(d) of eq. (40): the lower-bound factor on C1."""
    return 0.25 * np.pi * (1.0 + 0.5 * np.asarray(shape_parameter(d))) * X(d)


# ------------------------------------------------------------ compliances -----
def _common(nu1, h0, d, a):
    return poisson_ratio("nu1", nu1), positive("h0", h0), shape_parameter(d), positive("a", a)


def binder_compliance_normal(E2, h0, d, a) -> np.ndarray:
    """C1z = h0/(pi a^2 E2 X) of eq. (20): rigid particles, E2 the constrained modulus."""
    E2, h0, a = positive("E2", E2), positive("h0", h0), positive("a", a)
    return h0 / (np.pi * a**2 * E2 * X(d))


def particle_compliance_normal(E1, nu1, a) -> np.ndarray:
    """C2z = (1 - nu1^2)/(2 a E1) of eq. (24): rigid punch (binder), E1 Young's modulus."""
    E1, nu1, a = positive("E1", E1), poisson_ratio("nu1", nu1), positive("a", a)
    return (1.0 - nu1**2) / (2.0 * a * E1)


def binder_compliance_tangential(G2, h0, d, a) -> np.ndarray:
    """C1x = h0/(pi a^2 G2 X) of eq. (21): rigid particles, G2 the binder's shear modulus."""
    G2, h0, a = positive("G2", G2), positive("h0", h0), positive("a", a)
    return h0 / (np.pi * a**2 * G2 * X(d))


def particle_compliance_tangential(G1, nu1, a) -> np.ndarray:
    """C2x = (2 - nu1)/(8 a G1) of eq. (25): Mindlin's bonded-punch shear, G1 shear modulus."""
    G1, nu1, a = positive("G1", G1), poisson_ratio("nu1", nu1), positive("a", a)
    return (2.0 - nu1) / (8.0 * a * G1)


def normal_compliance(E1, nu1, E2, *, h0, d, a, estimate: str = "best", H_source="integral"):
    """Normal compliance delta_z/P_z in closed form.

    ``estimate``: ``"best"`` C1z + C2z (42); ``"upper"`` C1z + b1 C2z (31);
    ``"lower"`` b2 C1z + C2z (39); ``"binder"`` C1z (20, rigid particle);
    ``"particle"`` C2z (24, rigid binder); eq. (7) itself at closed-form cost is
    :mod:`bindercontact.fastlaw.interpolated`, C1z + C2z with a fitted correction
    :mod:`bindercontact.fastlaw.corrected`. ``H_source`` selects H in b1
    (integral or the paper's fit). E1: particle Young's modulus; E2: binder
    constrained modulus.
    """
    _moved(estimate, "normal")
    choice("estimate", estimate, NORMAL_ESTIMATES)
    choice("H_source", H_source, H_SOURCES)
    nu1, h0, d, a = _common(nu1, h0, d, a)
    E1, E2 = positive("E1", E1), positive("E2", E2)
    broadcast(E1=E1, nu1=nu1, E2=E2, h0=h0, d=d, a=a)
    with np.errstate(all="ignore"):  # over- and underflow are reported by representable_result
        C1 = binder_compliance_normal(E2, h0, d, a)
        C2 = particle_compliance_normal(E1, nu1, a)
        C = _combine(C1, C2, d, estimate, H_source, upper_factor=1.0)
    return representable_result(C, ("E1", "nu1", "E2", "h0", "d", "a"), (E1, nu1, E2, h0, d, a))


def tangential_compliance(G1, nu1, G2, *, h0, d, a, estimate: str = "best", H_source="integral"):
    """Tangential compliance delta_x/P_x in closed form.

    ``"best"`` C1x + C2x (43); ``"upper"`` C1x + 2 b1/(2 - nu1) C2x (35);
    ``"lower"`` b2 C1x + C2x (41); ``"binder"`` C1x (21); ``"particle"`` C2x (25); the
    vector model of :mod:`bindercontact.reduced.tangential` at closed-form cost is
    :mod:`bindercontact.fastlaw.interpolated` and :mod:`bindercontact.fastlaw.corrected`.
    G1, G2: shear moduli.
    """
    _moved(estimate, "tangential")
    choice("estimate", estimate, NORMAL_ESTIMATES)
    choice("H_source", H_source, H_SOURCES)
    nu1, h0, d, a = _common(nu1, h0, d, a)
    G1, G2 = positive("G1", G1), positive("G2", G2)
    broadcast(G1=G1, nu1=nu1, G2=G2, h0=h0, d=d, a=a)
    with np.errstate(all="ignore"):  # over- and underflow are reported by representable_result
        C1 = binder_compliance_tangential(G2, h0, d, a)
        C2 = particle_compliance_tangential(G1, nu1, a)
        C = _combine(C1, C2, d, estimate, H_source, upper_factor=2.0 / (2.0 - nu1))
    return representable_result(C, ("G1", "nu1", "G2", "h0", "d", "a"), (G1, nu1, G2, h0, d, a))


def _moved(estimate, problem: str) -> None:
    """Refuse an estimate that is now a law of :mod:`bindercontact.fastlaw`, naming where it went."""
    if isinstance(estimate, str) and estimate in MOVED_ESTIMATES:
        raise ValueError(f"estimate={estimate!r} is not a closed form (allowed: {', '.join(NORMAL_ESTIMATES)}); "
                         f"the law is {MOVED_ESTIMATES[estimate]}.{problem}_compliance")


def _combine(C1, C2, d, estimate, H_source, upper_factor):
    if estimate == "best":
        return C1 + C2
    if estimate == "upper":
        return C1 + upper_factor * b1(d, H_source) * C2
    if estimate == "lower":
        return b2(d) * C1 + C2
    return C1 if estimate == "binder" else C2


# ---------------------------------------------------------------- twisting ----
#: Below this d the shape factor of the twisted layer is summed as its series (the closed
#: form's d - ln(1 + d) loses digits as d^2/2 falls under d: 2e-16/d relative).
_TWIST_SERIES_BELOW = 0.05


def twisting_shape_factor(d) -> np.ndarray:
    """Y(d) = 2 (d - ln(1 + d))/d^2 = 2 ∫_0^1 s/(1 + d s) ds, with Y(0) = 1; dimensionless.

    The polar integral ∫_0^a r^3/h(r) dr of the layer of eq. (1) over its value h0 = h for
    d = 0 (the twisting analogue of X(d) of eq. 19). For d < 0.05 the series
    2 sum_{k>=2} (-d)^(k-2)/k = 1 - 2d/3 + d^2/2 - 2d^3/5 + ... is summed (14 terms: the
    first omitted is below 1e-18), which avoids the cancellation of d - ln(1 + d).
    """
    d = shape_parameter(d)
    series = 2.0 * sum((-d) ** (k - 2) / k for k in range(2, 16))
    safe = np.where(d < _TWIST_SERIES_BELOW, 1.0, d)
    closed = 2.0 * (safe - np.log1p(safe)) / safe**2
    return np.where(d < _TWIST_SERIES_BELOW, series, closed)


def binder_compliance_twisting(G2, h0, d, a) -> np.ndarray:
    """C1t = 2 h0/(pi G2 a^4 Y(d)): rigid particles twisted by phi against the mid-plane.

    The layer in pure shear under a rigid twist, u_theta = phi r z/h(r), tau_thetaz =
    G2 phi r/h(r), carries T = phi ∫_0^a G2 r^2/h(r) 2 pi r dr = phi pi G2 a^4/(h0 d^2)
    (d - ln(1 + d)) (= phi pi G2 a^4/(2 h0) at d = 0; see :func:`twisting_shape_factor`).
    Exact for d = 0 (the field is then elastic equilibrium with a free edge); for d > 0
    it neglects tau_rtheta. Units: rad/(N m) for Pa and m.
    """
    G2, h0, a = positive("G2", G2), positive("h0", h0), positive("a", a)
    return 2.0 * h0 / (np.pi * G2 * a**4 * twisting_shape_factor(d))


def particle_compliance_twisting(G1, a) -> np.ndarray:
    """C2t = 3/(16 G1 a^3): a rigid disc of radius a bonded to the half-space, twisted
    (Reissner–Sagoci, T = 16 G1 a^3 phi/3); G1 the particle's shear modulus. Units: rad/(N m)."""
    G1, a = positive("G1", G1), positive("a", a)
    return 3.0 / (16.0 * G1 * a**3)


def twisting_compliance(G1, G2, *, h0, d, a) -> np.ndarray:
    """Twisting compliance C_t = phi/T = C1t + C2t in closed form (binder and particle in series).

    phi: rotation about the joint's axis of one particle's far field (its centroid, for a
    large particle) relative to the mid-plane, per torque T about that axis; the
    centre-to-centre torsional spring is 1/(2 C_t). C1t = 2 h0/(pi G2 a^4 Y(d))
    (:func:`binder_compliance_twisting`, rigid particles), C2t = 3/(16 G1 a^3)
    (:func:`particle_compliance_twisting`, rigid binder), the paper's "best" combination
    (42, 43) for the twist. Torsion of isotropic bodies involves the shear moduli only:
    G1, G2 of particle and binder; h0, d, a as eq. (1). Units: rad/(N m) for Pa and m
    (1/(modulus length^3) in general).
    """
    G1, G2, h0, a = positive("G1", G1), positive("G2", G2), positive("h0", h0), positive("a", a)
    d = shape_parameter(d)
    broadcast(G1=G1, G2=G2, h0=h0, d=d, a=a)
    with np.errstate(all="ignore"):  # over- and underflow are reported by representable_result
        C = binder_compliance_twisting(G2, h0, d, a) + particle_compliance_twisting(G1, a)
    return representable_result(C, ("G1", "G2", "h0", "d", "a"), (G1, G2, h0, d, a))
