r"""Tangential compliance of the particle–binder contact, eqs. (10)–(14), solved numerically.

The problem
-----------
A rigid translation ``delta_x`` of the particle's interface relative to the
mid-plane is carried by the sheared binder, ``u2 = h(r) q/G2`` (11), with
``h = h0 (1 + d r^2/a^2)`` (1), and by the particle as a half-space loaded by the
interfacial traction ``q`` (Cerruti, see :mod:`bindercontact.cerruti`):
``delta_x = u1 + u2`` on the disk ``r < a`` (10), ``P_x = ∫∫ q_x dA`` (14), and the
compliance is ``C = delta_x/P_x`` (units length/force; ``delta_x`` is one particle's
centroid relative to z = 0, so the centre-to-centre shear is ``2 delta_x``).

Two models
----------
``"vector"`` — both traction components and the full Cerruti tensor, the interface
displaced by ``(delta_x, 0)``. With ``Q = q_x + i q_y`` the traction
``Q = S(r) + D(r) e^{2 i theta}`` (polar components ``q_r = (S + D) cos theta``,
``q_theta = -(S - D) sin theta``) closes the problem exactly on two Fourier modes:

.. math::
    \kappa\,\tilde h\,S + \frac{1}{2\pi}\int_0^1\big[(1-\tfrac{\nu}{2})L_0 S
        + \tfrac{\nu}{2}T_{-2} D\big]\rho\,d\rho = 1,\qquad
    \kappa\,\tilde h\,D + \frac{1}{2\pi}\int_0^1\big[(1-\tfrac{\nu}{2})L_2 D
        + \tfrac{\nu}{2}T_0 S\big]\rho\,d\rho = 0,

in units ``r = a x``, ``S = (G1 delta_x/a) s``, with the one binder parameter
``kappa = G1 h0/(G2 a)``, ``h~ = 1 + d x^2``, ``nu = nu1`` and the ring kernels
``L_m``, ``T_m`` of :mod:`bindercontact.cerruti`. Then ``C = 1/(2 pi a G1 ∫ s x dx)``.

``"scalar"`` — eq. (12) as posed: a scalar x-traction ``q(r, theta)`` with the kernel
``F`` of (13), the x-displacement alone made uniform. Its ``nu1`` term couples the
modes ``q = sum_n q_n(r) cos(2 n theta)`` to their neighbours ``n +- 1``, without end:
the scalar problem does not close on any finite set of modes. The coupling is
``O(nu1)`` per step, so truncating at ``modes`` terms is a controlled approximation
(its effect on C falls like ``(c nu1)^(2 modes)``); the error estimate includes it.

Both systems are block tridiagonal in the modes (the vector one has two blocks) and
are solved by block elimination. As in the paper, the normal displacement that a
tangential traction causes (Cerruti's u_z) and the coupling to the normal problem
are not part of either model.

Discretisation
--------------
Nyström collocation at Gauss–Legendre nodes on panels: ``interior`` equal panels on
``[0, 1 - grading]`` and ``levels`` panels graded geometrically toward the rim,
edges ``1 - grading^k`` — they resolve the ``(a - r) ln(a - r)`` edge terms and the
boundary layer of width ``~ kappa a`` that forms as the binder stiffens. Each kernel
is log-singular at ``rho = r``; its matrix ``(1/2pi) ∫ K(x_i, rho) rho l_j(rho) drho``
(``l_j`` the Lagrange basis of a panel) is built by product integration: on the
panel containing ``x_i`` and on every panel closer to ``x_i`` than its own length,
by tanh-sinh rules clustered at the (near-)singular point with the separation
``x_i - rho`` passed exactly; elsewhere by the panel's Gauss rule. The matrices
depend on no physical parameter and are cached per resolution: a solve costs the
block elimination alone. The error estimate is the relative difference
``|C - C'|/|C|`` from a second, coarser resolution (fewer levels, lower order and,
for ``scalar``, one mode fewer).
"""

from __future__ import annotations

import time
import warnings
from dataclasses import asdict, dataclass, field
from functools import lru_cache

import numpy as np

from bindercontact._checks import (
    as_float_array,
    broadcast,
    choice,
    flag,
    frozen,
    in_range,
    integer,
    poisson_ratio,
    positive,
    representable_result,
    shape_parameter,
)
from bindercontact.cerruti import ring_kernel_L, ring_kernel_T
from bindercontact.errors import ToleranceWarning
from bindercontact.quadrature import gauss_legendre, lagrange_matrix, tanh_sinh
from bindercontact.reduced._linalg import BlockTridiagonal

MODELS = ("vector", "scalar")

#: Tanh-sinh step and half-width used for the near-singular panel integrals.
_TS_STEP = 0.1
_TS_REACH = 3.3
#: A panel is "near" a target closer to it than this many panel lengths.
_NEAR = 1.0


# ------------------------------------------------------------- resolution ---
@dataclass(frozen=True)
class Resolution:
    """Discretisation parameters (dimensionless).

    ``levels`` panels graded toward r = a by the factor ``grading`` (smallest panel
    ``grading^levels a``), ``interior`` equal panels on [0, (1 - grading) a], ``order``
    Gauss nodes per panel, ``modes`` Fourier modes of the scalar model (ignored by
    ``vector``), ``tol`` the relative tolerance the error estimate is held to.
    """

    levels: int = 20
    order: int = 12
    grading: float = 0.5
    interior: int = 2
    modes: int = 5
    tol: float = 1e-8

    def second(self) -> "Resolution":
        """The coarser resolution whose difference is the error estimate."""
        return Resolution(
            levels=max(self.levels - 3, 1), order=max(self.order - 3, 2), grading=self.grading,
            interior=self.interior, modes=max(self.modes - 1, 1), tol=self.tol,
        )

    @property
    def mesh_key(self) -> tuple:
        return (self.levels, self.order, self.grading, self.interior)


def make_resolution(**options) -> Resolution:
    """A validated :class:`Resolution`; unknown keys or bad values raise ValueError."""
    allowed = tuple(Resolution.__dataclass_fields__)
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ValueError(f"unknown resolution option(s) {unknown} (allowed: {', '.join(allowed)})")
    res = Resolution(**options)
    return Resolution(
        levels=integer("levels", res.levels, 1, 60),
        order=integer("order", res.order, 2, 40),
        grading=float(in_range("grading", res.grading, 0.0, 1.0, lo_open=True)),
        interior=integer("interior", res.interior, 1, 50),
        modes=integer("modes", res.modes, 1, 24),
        tol=float(positive("tol", res.tol)),
    )


# ------------------------------------------------------------------ mesh ----
@dataclass(frozen=True)
class Mesh:
    """Gauss–Legendre panels on [0, 1] (units of a).

    ``edges`` the panel edges; per node its ``panel`` index and ``local`` coordinate
    in [0, 1] (the exact Gauss abscissa), its position ``nodes`` and weight
    ``weights`` (for ∫ f dx). Separations between points are formed from edge
    differences and local offsets (:meth:`separation`), never from rounded positions:
    a panel at the rim is ~1e-6 long, and positions ~1 carry ~1e-16 absolute error.
    """

    edges: np.ndarray
    order: int
    nodes: np.ndarray = field(repr=False)
    weights: np.ndarray = field(repr=False)
    panel: np.ndarray = field(repr=False)
    local: np.ndarray = field(repr=False)

    @classmethod
    def from_edges(cls, edges, order: int) -> Mesh:
        """``order`` Gauss–Legendre nodes on each panel between ``edges`` (read-only arrays)."""
        edges = np.asarray(edges, dtype=float)
        u, w = gauss_legendre(order)
        h = np.diff(edges)
        nodes = (edges[:-1, None] + h[:, None] * u).ravel()
        weights = (h[:, None] * w).ravel()
        panel = np.repeat(np.arange(h.size), order)
        local = np.tile(u, h.size)
        return cls(*frozen(edges), order, *frozen(nodes, weights, panel, local))

    @property
    def size(self) -> int:
        return self.nodes.size

    def separation(self, node, panel, tau) -> np.ndarray:
        """x_node - rho for rho at local coordinate ``tau`` of ``panel``, formed accurately."""
        lo, h = self.edges[:-1], np.diff(self.edges)
        pi = self.panel[node]
        return (lo[pi] - lo[panel]) + (h[pi] * self.local[node] - h[panel] * tau)

    def interpolate(self, values, x) -> np.ndarray:
        """Panel-wise Lagrange interpolation of nodal ``values`` (..., size) to points ``x``."""
        x = in_range("x", x, 0.0, 1.0, hi_open=False)
        panel = np.clip(np.searchsorted(self.edges, x, side="right") - 1, 0, self.edges.size - 2)
        lo, hi = self.edges[panel], self.edges[panel + 1]
        basis = lagrange_matrix(self.order, (x - lo) / (hi - lo))  # x.shape + (order,)
        v = np.asarray(values, dtype=float)
        idx = panel[..., None] * self.order + np.arange(self.order)
        return np.sum(v[..., idx] * basis, axis=-1)


@lru_cache(maxsize=16)
def make_mesh(levels: int, order: int, grading: float, interior: int) -> Mesh:
    """The panel mesh of a resolution (cached, read-only arrays)."""
    inner = (1.0 - grading) * np.arange(interior + 1) / interior
    graded = 1.0 - grading ** np.arange(2, levels + 1)
    return Mesh.from_edges(np.concatenate([inner, graded, [1.0]]), order)


@lru_cache(maxsize=16)
def _near_rules(mesh_key: tuple):
    """Product-integration points for every (node, near panel) pair of a mesh.

    For the pair (node i, panel P) the panel is split at the point c of P nearest
    to x_i and each part gets a tanh-sinh rule clustered at c. Returns the pair
    indices (node, panel) and, per pair, the points rho, the separations x_i - rho,
    the weights and the panel's Lagrange basis at the points (pairs x points x order).
    All are formed from local coordinates, so the separations are exact to rounding
    of their own size.
    """
    mesh = make_mesh(*mesh_key)
    lo, h = mesh.edges[:-1], np.diff(mesh.edges)
    gap = np.maximum(mesh.edges[:-1] - mesh.nodes[:, None], mesh.nodes[:, None] - mesh.edges[1:]).clip(min=0.0)
    tgt, pan = np.nonzero(gap < _NEAR * h)
    inside = mesh.panel[tgt] == pan
    before = ~inside & (mesh.nodes[tgt] < lo[pan])  # target left of the panel: c = left edge
    tc = np.where(inside, mesh.local[tgt], np.where(before, 0.0, 1.0))[:, None]  # local coordinate of c
    u, v, w = tanh_sinh(_TS_STEP, _TS_REACH)
    # left part [0, tc] clustered at tc: tau = tc (1 - u); right part [tc, 1]: tau = tc + (1 - tc) u
    tau = np.concatenate([tc * v, tc + (1.0 - tc) * u], axis=1)
    wt = h[pan][:, None] * np.concatenate([tc * w, (1.0 - tc) * w], axis=1)
    rho = lo[pan][:, None] + h[pan][:, None] * tau
    off = mesh.separation(tgt, pan, tc[:, 0])[:, None]  # x_i - c, zero inside the panel
    sep = off + h[pan][:, None] * np.concatenate([tc * u, -(1.0 - tc) * u], axis=1)
    basis = lagrange_matrix(mesh.order, tau)
    return tgt, pan, rho, sep, wt, basis


@lru_cache(maxsize=256)
def operator_matrix(mesh_key: tuple, kind: str, m: int) -> np.ndarray:
    r"""Nyström matrix of ``(1/2pi) ∫_0^1 K(x_i, rho) f(rho) rho drho`` on a mesh (cached).

    ``kind`` ``"L"`` or ``"T"``: the kernel ``ring_kernel_L(m)`` or ``ring_kernel_T(m)``
    of :mod:`bindercontact.cerruti`, in units a = 1. Row i is the target node x_i,
    column j the nodal value f_j. Read-only.
    """
    kernel = {"L": ring_kernel_L, "T": ring_kernel_T}[kind]
    mesh = make_mesh(*mesh_key)
    x = mesh.nodes
    idx = np.arange(mesh.size)
    sep = mesh.separation(idx[:, None], mesh.panel[None, :], mesh.local[None, :])
    with np.errstate(divide="ignore", invalid="ignore"):
        A = kernel(m, x[:, None], x[None, :], sep) * (x * mesh.weights)[None, :]
    tgt, pan, rho, sep, wt, basis = _near_rules(mesh_key)
    K = kernel(m, x[tgt][:, None], rho, sep)
    block = np.einsum("pq,pqk->pk", K * rho * wt, basis)
    cols = pan[:, None] * mesh.order + np.arange(mesh.order)
    A[tgt[:, None], cols] = block
    A /= 2.0 * np.pi
    (A,) = frozen(A)
    return A


# --------------------------------------------------------------- systems ----
def _mode_blocks(model: str, res: Resolution, nu: float):
    """The block-tridiagonal operator (without the binder term) of a model.

    Returns (diagonal, upper, lower): lists of matrices; ``upper[n]`` couples row
    block n to unknown block n+1, ``lower[n]`` row n+1 to unknown n.
    """
    key = res.mesh_key
    if model == "vector":
        diag = [(1 - nu / 2) * operator_matrix(key, "L", 0), (1 - nu / 2) * operator_matrix(key, "L", 2)]
        return diag, [(nu / 2) * operator_matrix(key, "T", -2)], [(nu / 2) * operator_matrix(key, "T", 0)]
    N = res.modes
    diag = [(1 - nu / 2) * operator_matrix(key, "L", 2 * n) for n in range(N)]
    upper = [(nu / 4) * operator_matrix(key, "T", -2 * n - 2) for n in range(N - 1)]
    lower = [(nu / 2 if n == 0 else nu / 4) * operator_matrix(key, "T", 2 * n) for n in range(N - 1)]
    return diag, upper, lower


def _solve_modes(model, res, kappa, d, nu, want_condition):
    """Dimensionless modal traction (blocks, nodes) and the mesh, for one resolution."""
    mesh = make_mesh(*res.mesh_key)
    diag, upper, lower = _mode_blocks(model, res, nu)
    binder = kappa * (1.0 + d * mesh.nodes**2)
    diag = [blk + np.diag(binder) for blk in diag]
    system = BlockTridiagonal(diag, upper, lower)
    rhs = np.zeros((len(diag), mesh.size))
    rhs[0] = 1.0
    s = system.solve(rhs)
    return s, mesh, (system.condition() if want_condition else float("nan"))


# ---------------------------------------------------------------- results ---
@dataclass(frozen=True)
class Diagnostics:
    """How a solve went.

    ``resolution``/``second_resolution``: the options used (the second empty without
    a check); ``error_estimate``: the relative estimate |C - C'|/|C| with C' from the
    second resolution (NaN without a check); ``condition_number``: 1-norm estimate (Hager) of the system
    matrix; ``time``: wall seconds of the solve(s), assembly included when not
    cached; ``converged``: estimate <= tol (None without a check); ``unknowns``:
    size of the system.
    """

    resolution: dict
    second_resolution: dict
    error_estimate: float
    condition_number: float
    time: float
    converged: bool | None
    unknowns: int


@dataclass(frozen=True)
class TangentialSolution:
    """A solved tangential problem.

    ``compliance`` C = delta_x/P_x (length/force). ``r`` the collocation radii
    (length) and ``weights`` their quadrature weights for ∫_0^a f dr (length);
    ``traction`` the modal functions per unit force (1/length^2), shape
    (modes, nodes): for ``vector`` the rows S, D of q_x + i q_y = S + D e^{2 i theta};
    for ``scalar`` the rows q_n of q_x = sum_n q_n cos(2 n theta) (q_y = 0).
    ``wavenumbers`` gives the angular order of each row.
    """

    model: str
    G1: float
    nu1: float
    G2: float
    h0: float
    d: float
    a: float
    compliance: float
    r: np.ndarray = field(repr=False)
    weights: np.ndarray = field(repr=False)
    traction: np.ndarray = field(repr=False)
    wavenumbers: tuple
    diagnostics: Diagnostics
    mesh: Mesh = field(repr=False)

    def modal_traction(self, r) -> np.ndarray:
        """The modal functions interpolated to radii ``r`` (length, 0 <= r <= a); per unit force."""
        r = in_range("r", r, 0.0, self.a, hi_open=False)
        return self.mesh.interpolate(self.traction, np.minimum(r / self.a, 1.0))

    def traction_xy(self, r, theta) -> tuple[np.ndarray, np.ndarray]:
        """Traction components (q_x, q_y) per unit force at (r, theta), broadcast together."""
        r, theta = broadcast(r=as_float_array("r", r), theta=as_float_array("theta", theta))
        modes = self.modal_traction(r)
        if self.model == "vector":
            Q = modes[0] + modes[1] * np.exp(2j * theta)
            return Q.real, Q.imag
        qx = sum(modes[n] * np.cos(2 * n * theta) for n in range(modes.shape[0]))
        return qx, np.zeros_like(qx)


def _physical(G1, nu1, G2, h0, d, a):
    return (positive("G1", G1), poisson_ratio("nu1", nu1), positive("G2", G2), positive("h0", h0),
            shape_parameter(d), positive("a", a))


def solve(G1, nu1, G2, *, h0, d, a, model: str = "vector", check: bool = True,
          **resolution) -> TangentialSolution:
    """Solve the tangential problem for one parameter set (scalars).

    ``G1``, ``nu1``: particle shear modulus and Poisson ratio; ``G2``: binder shear
    modulus; ``h0``: binder thickness h(0) of eq. (1); ``d``: shape parameter;
    ``a``: contact radius. ``model``: ``"vector"`` or ``"scalar"`` (module docstring).
    ``resolution``: options of :class:`Resolution`. With ``check`` (default) a second,
    coarser resolution C' gives the relative error estimate |C - C'|/|C| (the
    convention of every ``*_with_error`` of the package), and
    :class:`ToleranceWarning` is issued when it exceeds ``tol``; without it the
    estimate is NaN and ``converged`` is None.
    """
    choice("model", model, MODELS)
    flag("check", check)
    vals = _physical(G1, nu1, G2, h0, d, a)
    if any(v.ndim for v in vals):
        raise ValueError("solve takes scalar parameters (use compliance() for arrays)")
    G1, nu1, G2, h0, d, a = (float(v) for v in vals)
    res = make_resolution(**resolution)
    start = time.perf_counter()
    names, values = ("G1", "nu1", "G2", "h0", "d", "a"), (G1, nu1, G2, h0, d, a)
    with np.errstate(all="ignore"):  # over- and underflow are reported by representable_result
        kappa = G1 * h0 / (G2 * a)
    kappa = float(representable_result(kappa, names, values, "binder parameter kappa = G1 h0/(G2 a)"))
    s, mesh, cond = _solve_modes(model, res, kappa, d, nu1, want_condition=True)
    force = 2.0 * np.pi * np.dot(mesh.weights * mesh.nodes, s[0])
    with np.errstate(all="ignore"):
        C = float(representable_result(1.0 / (a * G1 * force), names, values))
    err, converged, coarse = float("nan"), None, None
    if check:
        coarse = res.second()
        s2, mesh2, _ = _solve_modes(model, coarse, kappa, d, nu1, want_condition=False)
        force2 = 2.0 * np.pi * np.dot(mesh2.weights * mesh2.nodes, s2[0])
        err = abs(force / force2 - 1.0)  # |C - C'|/|C|, C proportional to 1/force
        converged = bool(err <= res.tol)
        if not converged:
            warnings.warn(
                f"tangential {model} solve: error estimate {err:.2e} exceeds tol={res.tol:.1e} "
                f"(kappa = G1 h0/(G2 a) = {kappa:.3g}, d = {d}, nu1 = {nu1}); refine the resolution",
                ToleranceWarning, stacklevel=2,
            )
    elapsed = time.perf_counter() - start
    waves = (0, 2) if model == "vector" else tuple(2 * n for n in range(res.modes))
    diag = Diagnostics(asdict(res), asdict(coarse) if coarse else {}, err, cond, elapsed, converged, s.size)
    return TangentialSolution(
        model, G1, nu1, G2, h0, d, a, C, *frozen(mesh.nodes * a, mesh.weights * a),
        *frozen(s * C * G1 / a), waves, diag, mesh,
    )


def compliance(G1, nu1, G2, *, h0, d, a, model: str = "vector", check: bool = True,
               **resolution) -> np.ndarray:
    """Tangential compliance C = delta_x/P_x (length/force), numpy-broadcast over the inputs.

    Arguments as in :func:`solve`; one solve per broadcast element.
    """
    choice("model", model, MODELS)
    flag("check", check)
    arrays = broadcast(**dict(zip(("G1", "nu1", "G2", "h0", "d", "a"), _physical(G1, nu1, G2, h0, d, a))))
    out = np.empty(arrays[0].shape)
    for idx in np.ndindex(out.shape):
        G1_i, nu1_i, G2_i, h0_i, d_i, a_i = (float(v[idx]) for v in arrays)
        out[idx] = solve(G1_i, nu1_i, G2_i, h0=h0_i, d=d_i, a=a_i, model=model, check=check, **resolution).compliance
    return out if out.ndim else out[()]
