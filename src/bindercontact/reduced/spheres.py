r"""Two spheres bonded by a binder that fills the gap between them: any h0 >= 0, touching grains.

Geometry
--------
Two equal spheres of radius ``R`` face each other across the mid-plane z = 0; the
binder fills the gap out to the radius ``a`` (``a <= R``). The half-gap (binder
thickness from one particle's surface to the mid-plane) is

* ``gap="sphere"``:    :math:`h(r) = h_0 + R - \sqrt{R^2 - r^2} = h_0 + r^2/(R + \sqrt{R^2 - r^2})`,
* ``gap="parabolic"``: :math:`h(r) = h_0 + r^2/(2R)`,

with ``h0 >= 0`` the half-gap on the axis. For h0 > 0 the parabolic profile is the
paper's eq. (1), ``h = h0 (1 + d r^2/a^2)`` with :math:`d = a^2/(2 R h_0)`; h0 = 0
is the touching pair of Dvorkin's contact-cement model, d = infinity.

The equations (the paper's reduced model, eqs. (5)–(7) and (10)–(11))
-------------------------------------------------------------------
Normal: with ``r = a x``, :math:`p = \delta_z\,\pi E_1/((1-\nu_1^2)a)\,q(x)`,

.. math:: \beta(x)\,q(x) + \int_0^1 q(y)\,y\,G(x,y)\,dy = 1,\qquad
          \beta(x) = \frac{\pi E_1\,h(a x)}{(1-\nu_1^2)\,a\,E_2},\qquad
          C_z = \frac{1-\nu_1^2}{2\pi^2 a E_1 \int_0^1 q x\,dx},

``G = 4K(m)/(x + y)`` the Boussinesq ring kernel. With h(r) = h0 (1 + d x^2) this
is eq. (7) exactly (``beta = eps (1 + d x^2)`` of :func:`bindercontact.reduced.normal.binder_parameter`).

Tangential (the vector model of :mod:`bindercontact.reduced.tangential`): traction
``q_x + i q_y = (G1 delta_x/a)(S + D e^{2 i theta})`` with

.. math:: \kappa(x) S + \tfrac{1}{2\pi}\!\int_0^1\![(1-\tfrac{\nu}{2})L_0 S
          + \tfrac{\nu}{2}T_{-2}D]\rho\,d\rho = 1,\quad
          \kappa(x) D + \tfrac{1}{2\pi}\!\int_0^1\![(1-\tfrac{\nu}{2})L_2 D
          + \tfrac{\nu}{2}T_0 S]\rho\,d\rho = 0,

:math:`\kappa(x) = G_1 h(a x)/(G_2 a)`, and :math:`C_x = 1/(2\pi a G_1\int_0^1 S x\,dx)`.

``E1``/``G1``: the particle's Young's/shear modulus; ``E2``: the binder's constrained
modulus; ``G2``: its shear modulus. ``C = delta/P`` with ``delta`` the displacement of
ONE particle's centroid relative to the mid-plane: a centre-to-centre spring is
``1/(2C)``. Units: any consistent set, ``C`` in length/force.

The touching limit h0 = 0: the solution at the axis
--------------------------------------------------
The binder coefficient vanishes on the axis, ``beta ~ lam x^2`` with
:math:`\lambda = \pi E_1 a/(2R(1-\nu_1^2)E_2)` (parabolic; the sphere adds
``O(alpha^2)``), so the equation is of the second kind everywhere except at the axis,
where it degenerates to the first kind: the particle alone carries the approach
there, ``(particle displacement)(0) = delta``, and the binder strain there is finite.
``beta`` is a smooth function of the Cartesian coordinates (a polynomial in
``|x|^2``) and the half-space operator is elliptic of order -1, so the pressure
is bounded and smooth in ``x^2`` at the axis (a local expansion ``q = q0 + q1 x^2 + ...``
balances order by order; any singular term ``x^s`` would make the operator
produce an ``x^(s+1)`` term that nothing else can cancel). What the axis does carry
is a boundary layer: where the binder term dominates (``lam x >> 1``) the pressure is
the rigid-particle one, ``q ~ 1/(lam x^2)`` — non-integrable, which is why the
rigid-particle compliance C1 of the closed forms vanishes at h0 = 0 — and it is cut
off in an axis layer of width ``x ~ 1/lam``. Scaling ``x = xi/lam``, ``q = lam Phi(xi)``
removes ``lam`` from the equation (``G`` is homogeneous of degree -1), so
``q(0)/lam`` tends to a constant and ``∫ q x dx ~ (ln lam + c)/lam`` as ``lam -> inf``.
For ``h0 > 0`` and large d the layer is at ``x ~ 1/sqrt(d)`` (where ``h0 = r^2/(2R)``).

Discretisation
--------------
Nyström collocation on Gauss–Legendre panels graded geometrically toward the axis
(``axis_levels`` panels, edges ``0.5 g^k``) and toward the rim (``rim_levels``, edges
``1 - 0.5 g^k``), polynomial density on each panel. The axis panels resolve the
layer above down to widths ``~0.5 g^axis_levels``; the rim panels the
``(1 - x) ln(1 - x)`` edge terms and the rim layer of width ``~beta(1)`` that
tends to the punch singularity as the binder stiffens. The kernels are
log-singular at ``rho = x``; every (target, panel) pair closer than one panel length
is integrated against the panel's Lagrange basis by product integration, split at
the point nearest the target and graded toward it
(:func:`~bindercontact.quadrature.log_graded_rule`), separations formed from local
coordinates (:meth:`~bindercontact.reduced.tangential.Mesh.separation`); other pairs use the
panel's Gauss rule. The kernel matrices (:func:`kernel_matrix`) depend on no physical
parameter: a solve is one dense solve. The error estimate is the relative difference
from a second, coarser resolution (:meth:`Resolution.second`); the finer value is
returned. Accuracy: ``tests/test_spheres.py`` and the ``dvorkin`` stage.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import asdict, dataclass, field
from functools import lru_cache

import numpy as np

from bindercontact._checks import (
    HUGE,
    TINY,
    as_float_array,
    broadcast,
    choice,
    frozen,
    integer,
    nonnegative,
    poisson_ratio,
    positive,
    representable_result,
    scalar,
)
from bindercontact.cerruti import ring_kernel_L, ring_kernel_T
from bindercontact.errors import ToleranceWarning
from bindercontact.quadrature import gauss_legendre, lagrange_matrix, log_graded_rule
from bindercontact.reduced.tangential import Mesh

GAPS = ("sphere", "parabolic")
#: The kernels of the two problems: name -> (family, order m) of :mod:`bindercontact.cerruti`.
KERNELS = {"L0": ("L", 0), "L2": ("L", 2), "T-2": ("T", -2), "T0": ("T", 0)}
#: A panel is "near" a target closer to it than this many panel lengths.
NEAR = 1.0


# ------------------------------------------------------------- resolution ---
@dataclass(frozen=True)
class Resolution:
    """Discretisation parameters (dimensionless).

    ``axis_levels`` panels graded toward the axis (smallest ``0.5 grading^axis_levels a``),
    ``rim_levels`` toward the rim (smallest ``0.5 grading^rim_levels a``), ``order``
    Gauss nodes per panel, ``tol`` the relative tolerance the error estimate is held to.
    """

    axis_levels: int = 16
    rim_levels: int = 20
    order: int = 10
    grading: float = 0.5
    tol: float = 1e-8

    def second(self) -> Resolution:
        """The coarser resolution whose difference is the error estimate."""
        return Resolution(max(self.axis_levels - 4, 1), max(self.rim_levels - 4, 1),
                          max(self.order - 3, 2), self.grading, self.tol)

    @property
    def mesh_key(self) -> tuple:
        return (self.axis_levels, self.rim_levels, self.order, self.grading)


def make_resolution(resolution=None) -> Resolution:
    """A validated :class:`Resolution` from a dict of options (None: the defaults)."""
    options = dict(resolution or {})
    allowed = tuple(Resolution.__dataclass_fields__)
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ValueError(f"resolution={unknown!r} is not allowed (allowed keys: {', '.join(allowed)})")
    res = Resolution(**options)
    grading = float(as_float_array("grading", res.grading))
    if not 0.05 <= grading <= 0.7:
        raise ValueError(f"grading={grading!r} is out of range (allowed: grading in [0.05, 0.7])")
    tol = float(positive("tol", res.tol))
    return Resolution(integer("axis_levels", res.axis_levels, 1, 60), integer("rim_levels", res.rim_levels, 1, 60),
                      integer("order", res.order, 2, 30), grading, tol)


# ------------------------------------------------------------------ mesh ----
@lru_cache(maxsize=16)
def make_mesh(axis_levels: int, rim_levels: int, order: int, grading: float) -> Mesh:
    """Panels on [0, 1] (units of a) graded toward both ends; read-only, cached.

    Edges ``0, 0.5 g^axis_levels, ..., 0.5 g, 0.5, 1 - 0.5 g, ..., 1 - 0.5 g^rim_levels, 1``.
    """
    axis = 0.5 * grading ** np.arange(axis_levels, 0, -1, dtype=float)
    rim = 1.0 - 0.5 * grading ** np.arange(1, rim_levels + 1, dtype=float)
    return Mesh.from_edges(np.concatenate([[0.0], axis, [0.5], rim, [1.0]]), order)


def _kernel(name):
    family, m = KERNELS[choice("kernel", name, tuple(KERNELS))]
    function = ring_kernel_L if family == "L" else ring_kernel_T
    return lambda r, rho, sep: function(m, r, rho, sep)


@lru_cache(maxsize=64)
def kernel_matrix(mesh_key: tuple, name: str) -> np.ndarray:
    r"""``M_ij = ∫_0^1 K(x_i, rho) rho l_j(rho) drho`` for the kernel ``name`` on a mesh (cached).

    ``name`` one of :data:`KERNELS` (``"L0"`` is the Boussinesq kernel ``4K(m)/(x + rho)``
    of eq. (7)); ``l_j`` the Lagrange basis of node j's panel; a = 1. Read-only.
    """
    kernel = _kernel(name)
    mesh = make_mesh(*mesh_key)
    x, order = mesh.nodes, mesh.order
    idx = np.arange(mesh.size)
    sep = mesh.separation(idx[:, None], mesh.panel[None, :], mesh.local[None, :])
    with np.errstate(divide="ignore", invalid="ignore"):
        M = kernel(x[:, None], x[None, :], sep) * (x * mesh.weights)[None, :]
    # The split point c of a (target, panel) pair sits, in the panel's local coordinate, at
    # 0 or 1 (target outside) or at the target's own Gauss abscissa (inside): order + 2
    # patterns shared by every panel, so the Lagrange basis is evaluated once per pattern.
    u, wu = log_graded_rule()
    split = np.concatenate([[0.0, 1.0], gauss_legendre(order)[0]])[:, None]
    tau_of = np.concatenate([split * (1.0 - u), split + (1.0 - split) * u], axis=1)
    basis_of = lagrange_matrix(order, tau_of)  # (patterns, points, order)
    lo, h = mesh.edges[:-1], np.diff(mesh.edges)
    for p in range(h.size):
        gap = np.maximum(lo[p] - x, x - mesh.edges[p + 1]).clip(min=0.0)
        near = np.flatnonzero(gap < NEAR * h[p])
        inside = mesh.panel[near] == p
        pattern = np.where(inside, 2 + near % order, np.where(x[near] < lo[p], 0, 1))
        tc = split[pattern]
        weight = h[p] * np.concatenate([tc * wu, (1.0 - tc) * wu], axis=1)
        offset = mesh.separation(near, p, tc[:, 0])[:, None]  # x_i - c (zero inside the panel)
        sep = offset + h[p] * np.concatenate([tc * u, -(1.0 - tc) * u], axis=1)
        rho = lo[p] + h[p] * tau_of[pattern]
        values = kernel(x[near][:, None], rho, sep) * rho * weight
        block = np.empty((near.size, order))
        for k in np.unique(pattern):
            rows = pattern == k
            block[rows] = values[rows] @ basis_of[k]
        M[near, p * order:(p + 1) * order] = block
    (M,) = frozen(M)
    return M


# ---------------------------------------------------------------- inputs ----
def half_gap(r, R, h0=0.0, gap: str = "sphere") -> np.ndarray:
    """The half-gap h(r) (length): ``h0 + r^2/(R + sqrt(R^2 - r^2))`` or ``h0 + r^2/(2R)``; 0 <= r <= R."""
    choice("gap", gap, GAPS)
    r, R, h0 = broadcast(r=nonnegative("r", r), R=positive("R", R), h0=nonnegative("h0", h0))
    beyond = r > R
    if beyond.any():
        raise ValueError(f"r={_beyond(r, beyond)} is out of range "
                         f"(allowed: 0 <= r <= R = {float(R[beyond].flat[0])!r})")
    return h0 + _gap_rise(r, R, gap)


def _gap_rise(r, R, gap):
    """h(r) - h0 = r^2/(R + sqrt(R^2 - r^2)) (sphere; the root as R sqrt((1 - r/R)(1 + r/R)),
    which does not overflow for large R) or r^2/(2R) (parabolic)."""
    if gap == "parabolic":
        return r * r / (2.0 * R)
    q = r / R
    return r * q / (1.0 + np.sqrt((1.0 - q) * (1.0 + q)))


def _log1p_minus(x):
    """ln(1 + x) - x for x >= 0, without cancellation for small x (series below 1e-3)."""
    x = np.asarray(x, dtype=float)
    small = x < 1e-3
    series = x * x * (-1.0 / 2.0 + x * (1.0 / 3.0 + x * (-1.0 / 4.0 + x * (1.0 / 5.0 - x / 6.0))))
    return np.where(small, series, np.log1p(np.where(small, 0.0, x)) - x)


def checked_geometry(R, a, h0, gap):
    """(R, a, h0) of a sphere-gap bond, checked and broadcast: R, a > 0, h0 >= 0, a <= R,
    ``gap`` one of :data:`GAPS`; the first bad value is named with its index."""
    choice("gap", gap, GAPS)
    R, a, h0 = positive("R", R), positive("a", a), nonnegative("h0", h0)
    R, a, h0 = broadcast(R=R, a=a, h0=h0)
    beyond = a > R
    if beyond.any():
        raise ValueError(f"a={_beyond(a, beyond)} is out of range (allowed: 0 < a <= R = {float(R[beyond].flat[0])!r})")
    return R, a, h0


def _beyond(x, bad) -> str:
    """The first element of ``x`` where ``bad``, with its index in an array of more than one element."""
    value = repr(float(x[bad].flat[0]))
    if x.size == 1:
        return value
    index = np.unravel_index(np.flatnonzero(bad)[0], x.shape)
    return f"{value} at index {int(index[0]) if x.ndim == 1 else tuple(int(i) for i in index)}"


def shape_parameter(R, a, h0) -> np.ndarray:
    """d = a^2/(2 R h0) of the parabolic gap (dimensionless); infinite at h0 = 0."""
    R, a, h0 = checked_geometry(R, a, h0, "parabolic")
    with np.errstate(divide="ignore"):
        return a * a / (2.0 * R * h0)


def _profile(x, R, a, h0, gap):
    """h(a x)/a at the nodes x (dimensionless)."""
    return half_gap(a * x, R, h0, gap) / a


# ---------------------------------------------------------------- solving ---
@dataclass(frozen=True)
class SphereSolution:
    """A solved sphere-gap problem (normal or tangential).

    ``compliance`` C (length/force). ``x`` the collocation nodes r/a; ``density`` the
    dimensionless nodal unknowns per unit approach: for ``normal`` one row q (pressure
    ``delta_z pi E1/((1 - nu1^2) a) q``); for ``tangential`` the rows S, D (traction
    ``(G1 delta_x/a)(S + D e^{2 i theta})``). ``binder`` the coefficient beta(x) or
    kappa(x) at the nodes. ``error_estimate`` |C/C' - 1| against the second resolution
    (NaN without a check), ``converged`` estimate <= tol (None without a check),
    ``time`` wall seconds (assembly included when not cached), ``unknowns`` system size.
    """

    problem: str
    compliance: float
    x: np.ndarray = field(repr=False)
    density: np.ndarray = field(repr=False)
    binder: np.ndarray = field(repr=False)
    resolution: dict
    error_estimate: float
    converged: bool | None
    time: float
    unknowns: int
    mesh: Mesh = field(repr=False)

    def interpolate(self, x) -> np.ndarray:
        """The density rows at points ``x`` (r/a in [0, 1])."""
        return self.mesh.interpolate(self.density, x)


def _system(problem, res, coefficient, nu):
    """The dimensionless system matrix (binder term included) and the mesh."""
    key = res.mesh_key
    mesh = make_mesh(*key)
    binder = np.diag(coefficient(mesh.nodes))
    if problem == "normal":
        return kernel_matrix(key, "L0") + binder, mesh
    c0, c2 = (1.0 - 0.5 * nu) / (2.0 * np.pi), 0.5 * nu / (2.0 * np.pi)
    A = np.block([[c0 * kernel_matrix(key, "L0") + binder, c2 * kernel_matrix(key, "T-2")],
                  [c2 * kernel_matrix(key, "T0"), c0 * kernel_matrix(key, "L2") + binder]])
    return A, mesh


def _moment(problem, res, coefficient, nu):
    """(∫ q x dx or ∫ S x dx, nodal unknowns, mesh) at one resolution."""
    A, mesh = _system(problem, res, coefficient, nu)
    rhs = np.zeros(A.shape[0])
    rhs[: mesh.size] = 1.0
    sol = np.linalg.solve(A, rhs)
    return float((mesh.weights * mesh.nodes) @ sol[: mesh.size]), sol.reshape(-1, mesh.size), mesh


def _solve(problem, coefficient, nu, scale, resolution, check, label):
    """Solve one problem; ``C = scale / moment``."""
    res = make_resolution(resolution)
    start = time.perf_counter()
    with np.errstate(all="ignore"):
        finite = np.all(np.isfinite(coefficient(make_mesh(*res.mesh_key).nodes)))
    if not finite:
        raise ValueError(f"the sphere-gap {problem} binder coefficient overflows at {label} (allowed: inputs whose "
                         "stiffness ratio times h/a is a finite float64)")
    moment, density, mesh = _moment(problem, res, coefficient, nu)
    if not (np.isfinite(moment) and moment > 0.0):
        raise ValueError(f"the sphere-gap {problem} system has no usable solution at {label} (load moment "
                         f"{moment!r}; allowed: inputs whose binder coefficient is a finite float64)")
    err, converged, second = float("nan"), None, None
    if check:
        second = res.second()
        err = abs(_moment(problem, second, coefficient, nu)[0] / moment - 1.0)
        converged = bool(err <= res.tol)
        if not converged:
            category = ToleranceWarning
            warnings.warn(f"sphere-gap {problem} solve: error estimate {err:.2e} exceeds tol={res.tol:.1e} "
                          f"({label}); refine the resolution", category, stacklevel=3)
    coeff = coefficient(mesh.nodes)
    with np.errstate(all="ignore"):
        C = scale / moment
    if not (TINY <= C <= HUGE):
        raise ValueError(f"compliance {C!r} is not a normal positive float64 at {label} (allowed: inputs whose "
                         "compliance is a normal positive float64; rescale the units)")
    return SphereSolution(problem, C, *frozen(mesh.nodes.copy(), density, coeff), asdict(res), err,
                          converged, time.perf_counter() - start, density.size, mesh)


def _scalars(**values):
    return {name: scalar(name, value, "use the *_compliance functions") for name, value in values.items()}


def solve_normal(E1, nu1, E2, *, R, a, h0=0.0, gap: str = "sphere", resolution=None,
                 check: bool = True) -> SphereSolution:
    """Solve the normal sphere-gap problem at one point (scalars); see the module docstring."""
    v = _scalars(E1=positive("E1", E1), nu1=poisson_ratio("nu1", nu1), E2=positive("E2", E2))
    R, a, h0 = (float(t) for t in checked_geometry(*_scalars(R=R, a=a, h0=h0).values(), gap))
    E1, nu1, E2 = v["E1"], v["nu1"], v["E2"]
    with np.errstate(all="ignore"):  # an overflow is refused by _solve
        factor = np.pi * E1 / ((1.0 - nu1**2) * E2)
        scale = (1.0 - nu1**2) / (2.0 * np.pi**2 * a * E1)
    return _solve("normal", lambda x: factor * _profile(x, R, a, h0, gap), nu1, scale, resolution, check,
                  f"E1/E2 = {E1 / E2:.3g}, a/R = {a / R:.3g}, h0/a = {h0 / a:.3g}, gap = {gap}")


def solve_tangential(G1, nu1, G2, *, R, a, h0=0.0, gap: str = "sphere", resolution=None,
                     check: bool = True) -> SphereSolution:
    """Solve the tangential (vector) sphere-gap problem at one point (scalars)."""
    v = _scalars(G1=positive("G1", G1), nu1=poisson_ratio("nu1", nu1), G2=positive("G2", G2))
    R, a, h0 = (float(t) for t in checked_geometry(*_scalars(R=R, a=a, h0=h0).values(), gap))
    G1, nu1, G2 = v["G1"], v["nu1"], v["G2"]
    with np.errstate(all="ignore"):  # an overflow is refused by _solve
        scale = 1.0 / (2.0 * np.pi * a * G1)
    return _solve("tangential", lambda x: (G1 / G2) * _profile(x, R, a, h0, gap), nu1, scale, resolution, check,
                  f"G1/G2 = {G1 / G2:.3g}, a/R = {a / R:.3g}, h0/a = {h0 / a:.3g}, gap = {gap}")


def _broadcast_solve(solver, names, values, gap):
    checked = dict(zip(names, values))
    arrays = broadcast(**{k: as_float_array(k, v) for k, v in checked.items()})
    C, err = np.empty(arrays[0].shape), np.empty(arrays[0].shape)
    for idx in np.ndindex(C.shape):
        E1_i, nu1_i, E2_i, R_i, a_i, h0_i = (float(arr[idx]) for arr in arrays)
        sol = solver(E1_i, nu1_i, E2_i, R=R_i, a=a_i, h0=h0_i, gap=gap)
        C[idx], err[idx] = sol.compliance, sol.error_estimate
    return (C, err) if C.ndim else (C[()], err[()])


def normal_compliance_with_error(E1, nu1, E2, *, R, a, h0=0.0, gap: str = "sphere"):
    """(C_z, relative error estimate) of the sphere-gap normal problem, broadcast over the inputs.

    ``E1`` particle Young's modulus, ``nu1`` its Poisson ratio, ``E2`` binder constrained
    modulus, ``R`` particle radius, ``a`` binder radius (0 < a <= R), ``h0 >= 0`` the
    half-gap on the axis, ``gap`` ``"sphere"`` or ``"parabolic"``. ``C_z = delta_z/P_z``
    (length/force), delta_z one particle's centroid relative to the mid-plane. Warns
    (:class:`bindercontact.reduced.normal.ToleranceWarning`) where the estimate exceeds 1e-8.
    """
    return _broadcast_solve(solve_normal, ("E1", "nu1", "E2", "R", "a", "h0"), (E1, nu1, E2, R, a, h0), gap)


def normal_compliance(E1, nu1, E2, *, R, a, h0=0.0, gap: str = "sphere"):
    """Normal compliance C_z = delta_z/P_z of two spheres bonded across a gap (see the _with_error form)."""
    return normal_compliance_with_error(E1, nu1, E2, R=R, a=a, h0=h0, gap=gap)[0]


def tangential_compliance_with_error(G1, nu1, G2, *, R, a, h0=0.0, gap: str = "sphere"):
    """(C_x, relative error estimate) of the sphere-gap tangential (vector) problem, broadcast.

    ``G1`` particle shear modulus, ``nu1`` its Poisson ratio, ``G2`` binder shear modulus;
    geometry as in :func:`normal_compliance_with_error`. ``C_x = delta_x/P_x`` (length/force).
    Warns (:class:`bindercontact.reduced.tangential.ToleranceWarning`) where the estimate exceeds 1e-8.
    """
    return _broadcast_solve(solve_tangential, ("G1", "nu1", "G2", "R", "a", "h0"), (G1, nu1, G2, R, a, h0), gap)


def tangential_compliance(G1, nu1, G2, *, R, a, h0=0.0, gap: str = "sphere"):
    """Tangential compliance C_x = delta_x/P_x of two spheres bonded across a gap."""
    return tangential_compliance_with_error(G1, nu1, G2, R=R, a=a, h0=h0, gap=gap)[0]


# ------------------------------------------------------------ closed forms ---
def rigid_particle_compliance(E2, R, a, h0, gap: str = "sphere") -> np.ndarray:
    r"""The binder term C1 = 1/(2 pi E2 ∫_0^a r dr/h(r)) (rigid particles; E2 -> G2 for shear).

    Sphere: :math:`\int_0^a r\,dr/h = (h_0 + R)\ln(h(a)/h_0) - (R - \sqrt{R^2 - a^2})`;
    parabolic: :math:`R\ln(1 + d)`, so C1 = h0 d/(pi a^2 E2 ln(1 + d)), eq. (20)
    extended to every d, which falls like 1/ln(1 + d) as d -> inf. Zero at h0 = 0.
    """
    E2 = positive("E2", E2)
    R, a, h0 = checked_geometry(R, a, h0, gap)
    with np.errstate(all="ignore"):  # h0 = 0 gives 0 below; a bad result is refused
        x = _gap_rise(a, R, gap) / h0  # h(a)/h0 - 1
        # (h0 + R) ln(1 + x) - (h(a) - h0) = R ln(1 + x) + h0 (ln(1 + x) - x): no cancellation
        integral = R * np.log1p(x) + (0.0 if gap == "parabolic" else h0 * _log1p_minus(x))
        C1 = 1.0 / (2.0 * np.pi * E2 * integral)
    touching = h0 == 0.0
    if not touching.all():
        representable_result(np.where(touching, 1.0, C1), ("E2", "R", "a", "h0"), (E2, R, a, h0),
                             "binder compliance C1")
    return np.where(touching, 0.0, C1)
