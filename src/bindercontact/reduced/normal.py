r"""Normal compliance of the particle–binder system: solvers of eqs. (7) and (9).

The equation
------------
Eq. (7) with the binder law (5) and Boussinesq's half space (6),

.. math:: \delta_z = \frac{h(r)\,p(r)}{E_2} + \frac{1-\nu_1^2}{\pi E_1}
          \int_0^a p(\rho)\,\rho\,\frac{I(k)}{\sqrt{r^2+\rho^2}}\,d\rho,
          \qquad h(r) = h_0\Big(1 + d\frac{r^2}{a^2}\Big),

and the resultant (9), :math:`P_z = 2\pi\int_0^a p\,r\,dr`, define the compliance
:math:`C = \delta_z/P_z`. ``E1`` is the particle's Young's modulus, ``E2`` the
binder's constrained modulus, ``delta_z`` the approach of one particle's centroid
to the mid-plane (see :mod:`bindercontact.conventions`).

Dimensionless form. With ``r = a x``, ``rho = a y`` and
:math:`p = \delta_z\,\pi E_1/((1-\nu_1^2) a)\; q(x)`, eq. (7) becomes

.. math:: \varepsilon\,(1 + d x^2)\,q(x) + \int_0^1 q(y)\,y\,G(x, y)\,dy = 1,
          \qquad G(x, y) = \frac{4K(m)}{x+y},\quad m = \frac{4xy}{(x+y)^2},

with the single physical parameter :math:`\varepsilon = \pi h_0 E_1/((1-\nu_1^2) a E_2)`
(:func:`binder_parameter`; it is also the width, in units of ``a``, of the edge
boundary layer), and

.. math:: C = \frac{1-\nu_1^2}{2\pi^2 a E_1\,Q}, \qquad Q = \int_0^1 q(x)\,x\,dx .

Limits: ``eps -> 0`` (rigid binder) gives the punch, ``q = (1 - x^2)^(-1/2)/pi^2``,
``Q = 1/pi^2`` and ``C = C2z`` (24); ``eps -> inf`` (rigid particle) gives
``q = 1/(eps h)`` and ``C = C1z`` (20).

The operator matrix depends on no physical parameter: ``E1, E2, nu1, h0, d`` enter
only through the scalar ``eps`` and the diagonal ``1 + d x^2``. It is assembled
once per resolution and cached, so a sweep costs one dense solve per point.

Methods
-------
``"accurate"``
    Nyström discretization in the edge variable ``s = sqrt(1 - x)`` on panels
    graded geometrically toward the rim (:func:`~bindercontact.quadrature.sqrt_edge_panels`),
    with the unknown ``psi(s) = s q`` interpolated by polynomials on each panel's
    Gauss nodes. This basis contains both the punch density (exactly singular,
    ``psi`` analytic) and every bounded density, so the rigid-binder limit is
    resolved without a boundary-layer mesh. The log-singular kernel is integrated
    against each basis function by product integration (:func:`~bindercontact.quadrature.log_graded_rule`)
    whenever the target lies within one panel length of the panel; farther pairs
    use the panel's own Gauss rule. The kernel is the exact ``4K(m)/(x+y)`` with
    ``1 - m`` formed from the exact difference ``x - y = (s_y - s_x)(s_y + s_x)``.
    The result is verified against a second resolution; the relative difference
    ``|C - C_check|/|C|`` is the error estimate. If it exceeds ``tol`` a
    :class:`ToleranceWarning` is issued and the result flagged (``strict=True``
    raises instead). Defaults: 10 levels of order 10 (110 unknowns), checked
    at 14/14 (210 unknowns). Accuracy (``tests/test_normal.py``): the operator
    maps p = 1 to 4 E(x) and the punch density to pi^2 to roundoff; C agrees to
    1e-12 with a reference of different panels and order over E1/E2 in
    [1e-4, 1e4], d in [0, 0.9], h0/a in [0.01, 1], nu1 in [0, 0.5); an
    independent Nyström discretization with adaptive quadrature agrees to 1e-11;
    the interpolated solution satisfies (7) at off-node points to 1e-13.
``"paper"``
    Appendix A as published, in its evident intent: the approximate kernel I_a of
    (A4) (:func:`~bindercontact.kernels.ring_integral_approx`, intended J1), ``p``
    piecewise linear on ``N`` uniform intervals (hat functions), a ``2M``-point
    Gauss rule per interval, collocation at the ``N + 1`` nodes (A7)–(A11). The
    kernel's log singularity at a node is left to the Gauss rule, as in the paper.
    ``pz_rule`` chooses (A12): ``"exact"`` (default) integrates the piecewise-linear
    ``p`` times ``r`` exactly — the same assumption about ``p`` the system was built
    on; ``"trapezoid"`` the trapezoid rule; ``"literal"`` the printed weights
    ``4 pi Delta`` on every node, without the half weight at ``r = a``.
``"paper-exact-kernel"``
    The same discretization with the exact ``I(k)``.

Units: inputs in any consistent set; ``C`` in length/force.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass

import numpy as np

from bindercontact._checks import (
    broadcast,
    choice,
    flag,
    in_range,
    integer,
    poisson_ratio,
    positive,
    representable_result,
    shape_parameter,
)
from bindercontact.errors import ToleranceError, ToleranceWarning
from bindercontact.reduced._linalg import condition_number
from bindercontact.reduced.operators import PAPER_KERNELS as PAPER_KERNELS
from bindercontact.reduced.operators import PZ_RULES, DiscreteOperator, accurate_operator, paper_operator
from bindercontact.reduced.operators import appendix_a_matrix as appendix_a_matrix
from bindercontact.reduced.operators import hat_moments as hat_moments
from bindercontact.reduced.operators import nystrom_quad_operator as nystrom_quad_operator

METHODS = ("accurate", "paper", "paper-exact-kernel")

#: Default relative tolerance of the accurate method.
DEFAULT_TOL = 1e-10

#: Default resolution of the accurate method and of its check resolution.
ACCURATE_DEFAULT = {"levels": 10, "order": 10, "grading": 0.5, "coarse": 1}
ACCURATE_CHECK_STEP = {"levels": 4, "order": 4}

#: Default resolution of the paper's scheme (the paper does not state its N, M).
PAPER_DEFAULT = {"N": 40, "M": 4, "pz_rule": "exact"}


# ---------------------------------------------------------------- inputs -------
def binder_parameter(E1, nu1, E2, h0, a) -> np.ndarray:
    """eps = pi h0 E1/((1 - nu1^2) a E2): the one parameter of the dimensionless eq. (7).

    It equals (pi^2 X/2) C1z/C2z, the ratio of binder to particle compliance up to
    the shape factor, and is the width (in units of ``a``) of the boundary layer at
    the rim through which p passes from the binder-controlled value to the punch
    singularity. Dimensionless.
    """
    E1, E2, h0, a = positive("E1", E1), positive("E2", E2), positive("h0", h0), positive("a", a)
    nu1 = poisson_ratio("nu1", nu1)
    with np.errstate(all="ignore"):  # over- and underflow are reported by representable_result
        eps = np.pi * h0 * E1 / ((1.0 - nu1**2) * a * E2)
    return representable_result(eps, ("E1", "nu1", "E2", "h0", "a"), (E1, nu1, E2, h0, a),
                                "binder parameter eps = pi h0 E1/((1 - nu1^2) a E2)")


def _inputs(E1, nu1, E2, h0, d, a):
    E1, E2, h0, a = positive("E1", E1), positive("E2", E2), positive("h0", h0), positive("a", a)
    nu1, d = poisson_ratio("nu1", nu1), shape_parameter(d)
    return broadcast(E1=E1, nu1=nu1, E2=E2, h0=h0, d=d, a=a)


def _resolution(method, resolution) -> dict:
    """Validated resolution of ``method`` with defaults filled in (no tol/strict)."""
    defaults = ACCURATE_DEFAULT if method == "accurate" else PAPER_DEFAULT
    allowed = set(defaults) | ({"tol", "strict"} if method == "accurate" else set())
    unknown = sorted(set(resolution) - allowed)
    if unknown:
        raise ValueError(
            f"resolution={unknown!r} is not allowed for method={method!r} (allowed: {sorted(allowed)})"
        )
    res = {**defaults, **{k: resolution[k] for k in defaults if k in resolution}}
    if method == "accurate":
        res["levels"] = integer("levels", res["levels"], 1)
        res["order"] = integer("order", res["order"], 2)
        res["coarse"] = integer("coarse", res["coarse"], 1)
        res["grading"] = float(in_range("grading", res["grading"], 0.0, 1.0, lo_open=True))
    else:
        res["N"] = integer("N", res["N"], 1)
        res["M"] = integer("M", res["M"], 1)
        choice("pz_rule", res["pz_rule"], PZ_RULES)
    return res


def _accurate_pair(res):
    """The accurate method's base resolution and its finer check resolution."""
    check = {**res, **{k: res[k] + v for k, v in ACCURATE_CHECK_STEP.items()}}
    return res, check


def accurate_resolutions(**resolution) -> tuple[dict, dict]:
    """The accurate method's (base, check) resolutions for the given keywords."""
    return _accurate_pair(_resolution("accurate", resolution))


def _paper_op(method, res, N=None):
    kernel = "approx" if method == "paper" else "exact"
    return paper_operator(N or res["N"], res["M"], kernel, res["pz_rule"])


def operator(method: str = "accurate", **resolution) -> DiscreteOperator:
    """The cached operator of ``method`` at ``resolution`` (the accurate method's base one)."""
    choice("method", method, METHODS)
    res = _resolution(method, resolution)
    return accurate_operator(**res) if method == "accurate" else _paper_op(method, res)


# ---------------------------------------------------------------- solving ------
def system_matrix(op: DiscreteOperator, eps: float, d: float) -> np.ndarray:
    """eps (1 + d x^2) I + W: the dimensionless system of eq. (7) (right-hand side 1)."""
    A = np.array(op.matrix)
    A[np.diag_indices_from(A)] += eps * (1.0 + d * op.x**2)
    return A


def density(op: DiscreteOperator, eps: float, d: float) -> np.ndarray:
    """Nodal values of the dimensionless pressure q for unit right-hand side."""
    return np.linalg.solve(system_matrix(op, eps, d), np.ones(op.size))


def load_moment(op: DiscreteOperator, eps, d) -> np.ndarray:
    """Q = ∫_0^1 q x dx for each (eps, d) pair (broadcast arrays); one dense solve each."""
    eps, d = np.broadcast_arrays(np.asarray(eps, float), np.asarray(d, float))
    out = np.empty(eps.shape)
    for idx in np.ndindex(eps.shape):
        out[idx] = op.moment @ density(op, eps[idx], d[idx])
    return out


def _compliance_from_moment(Q, E1, nu1, a):
    """C = (1 - nu1^2)/(2 pi^2 a E1 Q) from the load moment Q of the dimensionless problem,
    refused where it over- or underflows float64."""
    with np.errstate(all="ignore"):
        C = (1.0 - nu1**2) / (2.0 * np.pi**2 * a * E1 * Q)
    return representable_result(C, ("E1", "nu1", "a"), (E1, nu1, a))


def compliance_from_operator(op: DiscreteOperator, E1, nu1, E2, *, h0, d, a) -> np.ndarray:
    """C = delta_z/P_z from a given discretization (no error control)."""
    E1, nu1, E2, h0, d, a = _inputs(E1, nu1, E2, h0, d, a)
    Q = load_moment(op, binder_parameter(E1, nu1, E2, h0, a), d)
    return _compliance_from_moment(Q, E1, nu1, a)


def _check_tolerance(estimate, tol, strict):
    bad = ~(np.asarray(estimate) <= tol)
    if bad.any():
        worst = float(np.nanmax(np.where(bad, estimate, np.nan)))
        msg = (
            f"accurate normal compliance: error estimate {worst:.2e} exceeds tol={tol:.1e} at "
            f"{int(bad.sum())} point(s); raise levels/order"
        )
        if strict:
            raise ToleranceError(msg)
        warnings.warn(msg, ToleranceWarning, stacklevel=3)
    return ~bad


def compliance_with_error(E1, nu1, E2, *, h0, d, a, method: str = "accurate", **resolution):
    """(C, error_estimate, converged): C of :func:`compliance` with its self-check.

    ``error_estimate`` is the relative estimate ``|C - C_check|/|C|``, C the value
    returned and C_check the same problem at a second resolution (the convention of
    every ``*_with_error`` of the package). For ``"accurate"`` C is at the check
    resolution (levels + 4, order + 4) and C_check at the base one; for the paper
    methods C is at (N, M) and C_check at (2N, M) (their estimate measures
    self-convergence only, not the bias of I_a). ``converged`` is
    ``error_estimate <= tol``; only ``"accurate"`` warns (or raises with
    ``strict=True``) when it fails. Units: C in length/force, the estimate
    dimensionless.
    """
    choice("method", method, METHODS)
    res = _resolution(method, resolution)
    tol = float(positive("tol", resolution.get("tol", DEFAULT_TOL)))
    strict = flag("strict", resolution.get("strict", False))
    E1, nu1, E2, h0, d, a = _inputs(E1, nu1, E2, h0, d, a)
    eps = binder_parameter(E1, nu1, E2, h0, a)
    if method == "accurate":
        base, check = _accurate_pair(res)
        Q_ref = load_moment(accurate_operator(**check), eps, d)
        Q_alt = load_moment(accurate_operator(**base), eps, d)
    else:
        Q_ref = load_moment(_paper_op(method, res), eps, d)
        Q_alt = load_moment(_paper_op(method, res, 2 * res["N"]), eps, d)
    estimate = np.abs(Q_ref / Q_alt - 1.0)
    if method == "accurate":
        converged = _check_tolerance(estimate, tol, strict)
    else:
        converged = estimate <= tol
    return _compliance_from_moment(Q_ref, E1, nu1, a), estimate, converged


def compliance(E1, nu1, E2, *, h0, d, a, method: str = "accurate", **resolution) -> np.ndarray:
    r"""Normal compliance C = delta_z/P_z of eqs. (7), (9), vectorized over broadcast inputs.

    Parameters: ``E1`` particle Young's modulus, ``nu1`` its Poisson ratio
    (-1 < nu1 < 0.5), ``E2`` binder constrained modulus, ``h0`` binder thickness at
    r = 0, ``d`` shape parameter (0 <= d < 1), ``a`` contact radius; any
    consistent units, C in length/force. ``method``: ``"accurate"`` (default),
    ``"paper"``, ``"paper-exact-kernel"`` (module docstring). ``resolution``:
    ``levels, order, grading, coarse, tol, strict`` for ``"accurate"``;
    ``N, M, pz_rule`` for the paper's scheme.

    The accurate method always verifies itself against a finer resolution and
    warns with :class:`ToleranceWarning` (raises with ``strict=True``) where the
    estimate exceeds ``tol`` (default 1e-10). The paper methods return the scheme's
    value at the given resolution with no error control.
    """
    choice("method", method, METHODS)
    if method == "accurate":
        return compliance_with_error(E1, nu1, E2, h0=h0, d=d, a=a, method=method, **resolution)[0]
    return compliance_from_operator(operator(method, **resolution), E1, nu1, E2, h0=h0, d=d, a=a)


@dataclass(frozen=True, eq=False)
class NormalSolution:
    """A solution of eq. (7) with its diagnostics.

    ``r``: collocation nodes (units of a's length); ``p``: the pressure at ``r`` for
    a unit approach delta_z = 1 (in the length unit of ``a``), so ``p`` is in units
    of E1 per length and the pressure of any other approach is ``delta_z * p``;
    ``P_z``: its resultant (9), ``= 1/C``; ``C``: the compliance;
    ``epsilon``: :func:`binder_parameter`; ``error_estimate``, ``converged``: as in
    :func:`compliance_with_error`; ``condition_number``: 1-norm condition number of
    the system matrix (LAPACK estimate); ``wall_time``: seconds for this call,
    including assembly if it was not cached; ``resolution``: the resolution of ``p``.
    """

    method: str
    r: np.ndarray
    p: np.ndarray
    P_z: float
    C: float
    epsilon: float
    resolution: dict
    error_estimate: float
    converged: bool
    condition_number: float
    wall_time: float


def solve(E1, nu1, E2, *, h0, d, a, method: str = "accurate", **resolution) -> NormalSolution:
    """Solve eq. (7) at one parameter point; the pressure profile and diagnostics.

    Scalar inputs only (see :func:`compliance` for the parameters). For
    ``"accurate"`` the profile is that of the finer (check) resolution.
    """
    t0 = time.perf_counter()
    values = _inputs(E1, nu1, E2, h0, d, a)
    if values[0].size != 1:
        raise ValueError(
            f"solve() got arrays of shape {values[0].shape} (allowed: scalars; use compliance() for arrays)"
        )
    E1, nu1, E2, h0, d, a = (float(v) for v in values)
    C, est, conv = compliance_with_error(E1, nu1, E2, h0=h0, d=d, a=a, method=method, **resolution)
    res = _resolution(method, resolution)
    op = accurate_operator(**_accurate_pair(res)[1]) if method == "accurate" else _paper_op(method, res)
    eps = float(binder_parameter(E1, nu1, E2, h0, a))
    A = system_matrix(op, eps, d)
    q = np.linalg.solve(A, np.ones(op.size))
    scale = np.pi * E1 / ((1.0 - nu1**2) * a)
    order = np.argsort(op.x)
    return NormalSolution(
        method=method,
        r=a * op.x[order],
        p=scale * q[order],
        P_z=1.0 / float(C),
        C=float(C),
        epsilon=eps,
        resolution=dict(op.resolution),
        error_estimate=float(est),
        converged=bool(conv),
        condition_number=condition_number(A),
        wall_time=time.perf_counter() - t0,
    )
