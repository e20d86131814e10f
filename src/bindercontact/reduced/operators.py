r"""Discretizations of the dimensionless operator of eq. (7), for :mod:`bindercontact.reduced.normal`.

``(W q)_i ≈ ∫_0^1 q(y) y G(x_i, y) dy`` with ``G(x, y) = 4K(m)/(x + y)``,
``m = 4xy/(x + y)^2``, and the moment ``∫_0^1 q x dx`` (the resultant (9)), for the
methods of :mod:`bindercontact.reduced.normal`: the accurate product-integrated Nyström
scheme in ``s = sqrt(1 - x)`` (:func:`accurate_operator`), Appendix A's
collocation scheme (A7)–(A12) (:func:`appendix_a_matrix`, :func:`hat_moments`,
:func:`paper_operator`) and a generic reference for benchmarks
(:func:`nystrom_quad_operator`). The operators depend on no physical parameter;
they are cached per resolution and returned read-only. Units: none (a = 1).
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.integrate import IntegrationWarning, quad
from scipy.special import ellipkm1

from bindercontact._checks import choice, frozen, integer
from bindercontact.kernels import ring_integral_approx, ring_kernel
from bindercontact.quadrature import (
    barycentric_weights,
    gauss_legendre,
    lagrange_matrix,
    log_graded_rule,
    sqrt_edge_panels,
)

PZ_RULES = ("exact", "trapezoid", "literal")
PAPER_KERNELS = ("approx", "exact")

#: Product integration is used when the target lies within NEAR_FACTOR panel lengths.
NEAR_FACTOR = 1.0


@dataclass(frozen=True, eq=False)
class DiscreteOperator:
    r"""The dimensionless integral operator of eq. (7) on the unit disk, discretized.

    ``(matrix @ q)_i ≈ ∫_0^1 q(y) y G(x_i, y) dy`` for a density given by its nodal
    values ``q`` in the method's basis, and ``moment @ q ≈ ∫_0^1 q(x) x dx``
    (the resultant (9) in units of ``2 pi a^2`` times the pressure scale).

    ``x``: collocation nodes r/a, in panel order (descending in x for the
    ``"sqrt-edge"`` basis, whose panels run along s = sqrt(1 - x)); ``coordinate``:
    the same nodes in the basis variable (s or x), exact; ``edges``: panel edges in
    that variable; ``basis``: ``"sqrt-edge"`` (s q polynomial in s on each panel),
    ``"lagrange"`` (q polynomial in x), ``"hat"`` (piecewise linear in x).
    """

    method: str
    resolution: dict
    x: np.ndarray
    matrix: np.ndarray
    moment: np.ndarray
    basis: str
    coordinate: np.ndarray
    edges: np.ndarray
    assembly_time: float

    @property
    def size(self) -> int:
        return self.x.size

    def interpolate(self, values, x, one_minus_x=None) -> np.ndarray:
        """The density with nodal ``values`` at points ``x`` (r/a in [0, 1)), in the basis.

        For the ``"sqrt-edge"`` basis pass ``one_minus_x`` when 1 - x is known more
        accurately than from ``x`` (near the rim the edge variable sqrt(1 - x) has
        relative error ~1e-16/(1 - x) otherwise).
        """
        x = np.asarray(x, dtype=float)
        values = np.asarray(values, dtype=float)
        if self.basis == "hat":
            return np.interp(x, self.coordinate, values)
        if self.basis == "sqrt-edge":
            var = np.sqrt(1.0 - x if one_minus_x is None else np.asarray(one_minus_x, dtype=float))
        else:
            var = x
        order = self.size // (self.edges.size - 1)
        panel = np.clip(np.searchsorted(self.edges, var, side="right") - 1, 0, self.edges.size - 2)
        lo, hi = self.edges[panel], self.edges[panel + 1]
        basis = lagrange_matrix(order, (var - lo) / (hi - lo))
        nodal = values.reshape(-1, order)
        if self.basis == "sqrt-edge":
            psi = (self.coordinate * values).reshape(-1, order)
            return np.einsum("...j,...j->...", basis, psi[panel]) / var
        return np.einsum("...j,...j->...", basis, nodal[panel])


def _frozen_operator(method, resolution, x, matrix, moment, basis, coordinate, edges, t0):
    frozen(x, matrix, moment, coordinate, edges)
    return DiscreteOperator(
        method, dict(resolution), x, matrix, moment, basis, coordinate, edges, time.perf_counter() - t0
    )


def _sqrt_nodes(levels, order, grading, coarse):
    """Panels in s, Gauss nodes in s and their weights."""
    edges = sqrt_edge_panels(levels, grading, coarse)
    u, w = gauss_legendre(order)
    lo, length = edges[:-1], np.diff(edges)
    s = (lo[:, None] + length[:, None] * u[None, :]).ravel()
    ws = (length[:, None] * w[None, :]).ravel()
    return edges, s, ws


def _x_of_s(s):
    """x = 1 - s^2, formed as (1 - s)(1 + s) so that it is accurate near x = 0."""
    return (1.0 - s) * (1.0 + s)


@lru_cache(maxsize=16)
def accurate_operator(levels: int = 10, order: int = 10, grading: float = 0.5, coarse: int = 1):
    r"""The accurate method's operator (product-integrated Nyström in s = sqrt(1 - x)).

    Basis: on each panel of :func:`sqrt_edge_panels`, ``q(y) = sum_j q_j
    l_j(s) s_j/s`` with ``l_j`` the Lagrange polynomials on the panel's
    ``order`` Gauss nodes ``s_j`` (so ``s q`` is a polynomial in s). With
    ``dy = 2 s ds`` the matrix is

    .. math:: W_{ij} = 2 s_j \int_{\text{panel}(j)} G(x_i, y(s))\, y(s)\, l_j(s)\, ds,

    computed with the panel's Gauss rule when ``x_i`` is farther than one panel
    length (in s) from the panel, and by the composite rule
    :func:`log_graded_rule`, split at and graded toward the target, otherwise.
    The moment weights are ``2 s_j w_j x_j`` (exact for the basis). Units: none.
    """
    t0 = time.perf_counter()
    edges, s, ws = _sqrt_nodes(levels, order, grading, coarse)
    x = _x_of_s(s)
    # far field: the panel's own Gauss rule
    diff = (s[None, :] - s[:, None]) * (s[None, :] + s[:, None])
    W = ring_kernel(x[:, None], x[None, :], diff=diff) * (2.0 * s * ws * x)[None, :]
    u, wu = log_graded_rule()
    for p in range(edges.size - 1):
        alpha, beta = edges[p], edges[p + 1]
        length = beta - alpha
        cols = slice(p * order, (p + 1) * order)
        dist = np.maximum(alpha - s, s - beta)
        near = np.flatnonzero(dist < NEAR_FACTOR * length)
        si = s[near][:, None, None]
        c = np.clip(si, alpha, beta)
        # two pieces per target: [alpha, c] graded toward c, and [c, beta] graded toward c
        piece_len = np.concatenate([c - alpha, beta - c], axis=1)  # (T, 2, 1)
        sign = np.array([-1.0, 1.0])[None, :, None]
        offset = (c - si) + sign * piece_len * u[None, None, :]  # sigma - s_i, (T, 2, P)
        sigma = si + offset
        weight = piece_len * wu[None, None, :]
        y = _x_of_s(sigma)
        g = ring_kernel(x[near][:, None, None], y, diff=offset * (sigma + si)) * y * weight
        basis = lagrange_matrix(order, (sigma - alpha) / length)  # (T, 2, P, order)
        block = np.einsum("tkp,tkpj->tj", g, basis)
        W[near, cols] = block * (2.0 * s[cols])[None, :]
    moment = 2.0 * s * ws * x
    res = {"levels": levels, "order": order, "grading": grading, "coarse": coarse}
    return _frozen_operator("accurate", res, x, W, moment, "sqrt-edge", s, edges, t0)


def appendix_a_matrix(N: int, M: int, kernel: str = "approx", rho_factor: bool = True, delta_scale: float = 1.0):
    r"""The integral part of (A9), dimensionless (a = 1), with hat-function weights.

    .. math:: L_{ij} = \Delta \sum_{\text{intervals } l \ni j}\sum_{m=1}^{2M}
              \eta_m\, G(x_i, \rho_{lm})\,\rho_{lm}\,\phi_j(\rho_{lm}),
              \qquad \rho_{lm} = \bar\rho_l + \Delta\,\xi_m,

    nodes ``x_i = i/N`` (i = 0..N, (A10)), ``Delta = 1/(2N)`` the half interval,
    ``phi_j`` the hat function of node j, ``G = I(k)/sqrt(x^2 + rho^2)`` with the
    exact ``I`` (``kernel="exact"``) or ``I_a`` of (A4) (``"approx"``) and
    ``1 - k = (x - rho)^2/(x^2 + rho^2)`` from the exact difference. Two switches
    reproduce printed forms for the errata: ``rho_factor=False`` drops ``rho`` (as
    (A9) prints it); ``delta_scale = 1/a`` uses (A10)'s ``Delta = 1/(2N)`` literally
    for a contact radius ``a`` (Gauss points and weight shrink by ``1/a`` in units
    of a). Shape (N+1, N+1).
    """
    choice("kernel", kernel, PAPER_KERNELS)
    xi, eta = np.polynomial.legendre.leggauss(2 * M)
    xi = delta_scale * xi
    i = np.arange(N + 1)
    j = np.arange(N)
    rho = ((j[:, None] + 0.5) + 0.5 * xi[None, :]) / N
    diff = ((i[:, None, None] - j[None, :, None]) - 0.5 - 0.5 * xi[None, None, :]) / N
    xr = (i / N)[:, None, None]
    if kernel == "exact":
        G = ring_kernel(xr, rho[None], diff=diff)
    else:
        r2 = xr**2 + rho[None] ** 2
        G = ring_integral_approx(2.0 * xr * rho[None] / r2, one_minus_k=diff**2 / r2) / np.sqrt(r2)
    base = G * (delta_scale * 0.5 / N * eta * (rho if rho_factor else 1.0))[None]  # (N+1, N, 2M)
    L = np.zeros((N + 1, N + 1))
    L[:, :-1] += np.einsum("ijm,m->ij", base, 0.5 * (1.0 - xi))
    L[:, 1:] += np.einsum("ijm,m->ij", base, 0.5 * (1.0 + xi))
    return L


def hat_moments(N: int, pz_rule: str = "exact") -> np.ndarray:
    r"""Weights ``omega`` with ``∫_0^1 q x dx ≈ omega @ q`` for nodal values at x_i = i/N.

    ``"exact"``: the integral of the piecewise-linear interpolant times x,
    ``omega_i = x_i/N`` inside, ``1/(6N^2)`` at x = 0, ``1/(2N) - 1/(6N^2)`` at x = 1.
    ``"trapezoid"``: ``x_i/N`` with half weight at x = 1. ``"literal"``: (A12) as
    printed, ``4 pi Delta r_i`` -> ``x_i/N`` at every node (Delta = a/(2N)).
    """
    choice("pz_rule", pz_rule, PZ_RULES)
    x = np.arange(N + 1) / N
    w = x / N
    if pz_rule == "exact":
        w[0] = 1.0 / (6.0 * N**2)
        w[-1] = 0.5 / N - 1.0 / (6.0 * N**2)
    elif pz_rule == "trapezoid":
        w[-1] = 0.5 / N
    return w


@lru_cache(maxsize=32)
def paper_operator(N: int = 40, M: int = 4, kernel: str = "approx", pz_rule: str = "exact"):
    """Appendix A's operator in its evident intent: :func:`appendix_a_matrix` and (A12).

    The printed (A9) omits ``rho`` and the hat weights ``phi_j``, and (A10) gives
    ``Delta = 1/(2N)`` for ``a/(2N)``; see the stage-4 claims. Moments by
    :func:`hat_moments` with ``pz_rule``.
    """
    integer("N", N, 1)
    integer("M", M, 1)
    t0 = time.perf_counter()
    x = np.arange(N + 1) / N
    L = appendix_a_matrix(N, M, kernel)
    method = "paper" if kernel == "approx" else "paper-exact-kernel"
    res = {"N": N, "M": M, "pz_rule": pz_rule}
    return _frozen_operator(method, res, x, L, hat_moments(N, pz_rule), "hat", x.copy(), x.copy(), t0)


@lru_cache(maxsize=8)
def nystrom_quad_operator(levels: int = 12, order: int = 12, grading: float = 0.5, epsabs: float = 1e-14):
    r"""A generic reference discretization, for benchmarks: Nyström with quad near weights.

    Gauss–Legendre panels in x graded geometrically toward x = 1 (edges ``0``,
    ``1 - grading^k``, ``1``), polynomial basis in x, product weights
    ``∫ G(x_i, y) y l_j(y) dy`` by :func:`scipy.integrate.quad` (one call per
    basis function and side of the target) for targets within one panel length,
    the Gauss rule otherwise. No change of variable at the rim, no precomputed
    singular rule. Units: none.
    """
    t0 = time.perf_counter()
    edges = np.concatenate([[0.0], 1.0 - grading ** np.arange(1, levels + 1), [1.0]])
    u, w = gauss_legendre(order)
    lo, length = edges[:-1], np.diff(edges)
    x = (lo[:, None] + length[:, None] * u[None, :]).ravel()
    wx = (length[:, None] * w[None, :]).ravel()
    W = ring_kernel(x[:, None], x[None, :]) * (x * wx)[None, :]
    nodes, _ = gauss_legendre(order)
    lam = barycentric_weights(order)
    for p in range(edges.size - 1):
        alpha, beta = edges[p], edges[p + 1]
        dist = np.maximum(alpha - x, x - beta)
        for i in np.flatnonzero(dist < NEAR_FACTOR * (beta - alpha)):
            split = [alpha, min(max(x[i], alpha), beta), beta]
            for j in range(order):

                def f(y, xi_=x[i], j=j):
                    gap = (y - alpha) / (beta - alpha) - nodes
                    if not gap.all():
                        basis = float(gap[j] == 0.0)
                    else:
                        terms = lam / gap
                        basis = terms[j] / terms.sum()
                    return 4.0 * ellipkm1(((xi_ - y) / (xi_ + y)) ** 2) / (xi_ + y) * y * basis

                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", IntegrationWarning)
                    W[i, p * order + j] = sum(
                        quad(f, lo_, hi_, epsabs=epsabs, epsrel=1e-13, limit=200)[0]
                        for lo_, hi_ in zip(split[:-1], split[1:])
                        if hi_ > lo_
                    )
    res = {"levels": levels, "order": order, "grading": grading}
    return _frozen_operator("nystrom-quad", res, x, W, x * wx, "lagrange", x.copy(), edges, t0)
