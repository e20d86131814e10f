r"""The particle as an elastic half-space, in the Galerkin form that :mod:`bindercontact.layer.normal` needs.

Surface displacements of a half-space (Young's modulus E, Poisson ratio nu) under
axisymmetric surface tractions: normal ``t_z`` (into the solid) and radial ``t_r``
(outward), displacements ``u_z`` (into the solid) and ``u_r`` (outward), all on the
bond ``r <= a`` (the surface outside it is free). With ``c1 = (1 - nu^2)/(pi E)`` and
``c2 = (1 - 2 nu)(1 + nu)/E`` (Johnson, *Contact Mechanics*, §3.2 and §3.6; the
second pair by Betti's reciprocity from the first):

.. math::
   u_z(r) &= c_1\int_0^a t_z(\rho)\,\rho\,\frac{4K(m)}{r+\rho}\,d\rho
             \;-\; c_2\int_r^a t_r(\rho)\,d\rho, \\
   u_r(r) &= c_1\int_0^a t_r(\rho)\,\rho\,\frac{4[(2-m)K(m) - 2E(m)]}{m\,(r+\rho)}\,d\rho
             \;-\; \frac{c_2}{r}\int_0^r t_z(\rho)\,\rho\,d\rho,

``m = 4 r rho/(r + rho)^2``. The first kernel is the ring integral of 1/s over the
azimuth (Boussinesq, eq. (6)), the second that of cos(theta)/s: the radial part of
Cerruti's point force, :math:`\int_0^{2\pi}\cos\theta\,d\theta/s`, since
:math:`2(1-\nu^2)/E\int_0^\infty J_1(\xi r)J_1(\xi\rho)\,d\xi` is the axisymmetric
radial response. Both are log-singular at ``rho = r``. The cross terms are
symmetric: the work of ``t_z`` on the ``u_z`` that ``t_r`` makes equals that of
``t_r`` on the ``u_r`` that ``t_z`` makes.

Galerkin matrices on the C0 basis :mod:`bindercontact.layer.basis` (tractions and
displacements in the same space, a = 1, inner product ``2 pi ∫ f g r dr``):
``G = c1 (Z ⊕ R) + c2 X`` with the geometry-only parts

* ``Z_ij = 2 pi ∫ phi_i(r) ∫ phi_j(rho) rho 4K/(r + rho) drho r dr``,
* ``R_ij`` the same with the radial kernel (radial functions: node r = 0 removed),
* ``X``: ``-2 pi ∫ phi^r_i(r) ∫_0^r phi^z_j(rho) rho drho dr`` and its transpose.

The inner integrals are computed by product integration at the outer Gauss points:
the panel's own Gauss rule when the target lies farther than one panel length,
otherwise :func:`~bindercontact.quadrature.log_graded_rule` split at (and graded
toward) the target. The step kernel of ``X`` is integrated exactly. Units: none.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.special import ellipe, ellipkm1

from bindercontact._checks import frozen
from bindercontact.kernels import ring_kernel
from bindercontact.layer.basis import PanelBasis, lagrange, panel_basis
from bindercontact.quadrature import gauss_legendre, log_graded_rule

#: Below this m the radial kernel uses its power series (the elliptic form cancels).
SERIES_M = 0.05


def _series_coefficients(n_terms: int = 30) -> np.ndarray:
    """Coefficients a_n of ((2 - m) K - 2 E)/m = (pi/2) sum_n a_n m^n."""
    n = np.arange(n_terms + 2)
    c = np.cumprod(np.concatenate([[1.0], (2.0 * n[1:] - 1.0) / (2.0 * n[1:])]))  # binom(2n, n)/4^n
    return c[:-1] * (2.0 * c[1:] - c[:-1])  # from sin^2n expansion: ∫ sin^2n = (pi/2) c_n


_SERIES = _series_coefficients()


def radial_kernel(r, rho, diff=None) -> np.ndarray:
    r"""∫_0^{2π} cos(θ) dθ / s = 4[(2 - m)K(m) - 2E(m)]/(m (r + rho)), s the distance of the two rings' points.

    ``diff = r - rho`` when known exactly. Power series below m = SERIES_M (the
    elliptic form loses ~1e-16/m^2 there). Units: 1/length.
    """
    r, rho = np.broadcast_arrays(np.asarray(r, float), np.asarray(rho, float))
    d = (r - rho) if diff is None else np.broadcast_to(np.asarray(diff, float), r.shape)
    s = r + rho
    one_minus_m = (d / s) ** 2
    m = 1.0 - one_minus_m
    out = np.empty(r.shape)
    small = m < SERIES_M
    ms = m[small]
    out[small] = 0.5 * np.pi * np.polynomial.polynomial.polyval(ms, _SERIES[1:]) * ms  # a_0 = 0
    big = ~small
    mb = m[big]
    with np.errstate(divide="ignore", invalid="ignore"):
        out[big] = ((2.0 - mb) * ellipkm1(one_minus_m[big]) - 2.0 * ellipe(mb)) / mb
    return 4.0 * out / s


def ring_integrals(basis: PanelBasis, kernel, targets: np.ndarray) -> np.ndarray:
    """A[t, node] = ∫_0^1 kernel(x_t, y) phi_node(y) y dy for targets x_t (product integration)."""
    order = basis.order
    u, wu = log_graded_rule()
    uf, wf = gauss_legendre(2 * order + 4)
    A = np.zeros((targets.size, basis.size))
    for p in range(basis.edges.size - 1):
        alpha, beta = basis.edges[p], basis.edges[p + 1]
        length = beta - alpha
        cols = basis.nodes[p]
        dist = np.maximum(alpha - targets, targets - beta)
        near = dist < length
        far = ~near
        # far targets: the panel's Gauss rule
        y = alpha + length * uf
        phi, _ = lagrange(order, uf)
        xt = targets[far][:, None]
        g = kernel(xt, y[None, :], xt - y[None, :]) * (y * length * wf)[None, :]
        A[np.ix_(far, cols)] += g @ phi
        # near targets: two pieces split at the target's projection c, graded toward c
        xi = targets[near][:, None, None]
        c = np.clip(xi, alpha, beta)
        piece = np.concatenate([c - alpha, beta - c], axis=1)  # (T, 2, 1)
        sign = np.array([-1.0, 1.0])[None, :, None]
        offset = (c - xi) + sign * piece * u[None, None, :]  # y - x_t
        y = xi + offset
        weight = piece * wu[None, None, :]
        g = kernel(np.broadcast_to(xi, y.shape), y, -offset) * y * weight
        phi, _ = lagrange(order, (y - alpha) / length)
        A[np.ix_(near, cols)] += np.einsum("tkp,tkpj->tj", g, phi)
    return A


def _zz_kernel(r, rho, diff):
    return ring_kernel(r, rho, diff=diff)


@lru_cache(maxsize=16)
def halfspace_parts(levels: int, ratio: float, rim: float, coarse: int, order: int, quad: int):
    """(Z, R, X): the geometry-only Galerkin parts of the half-space compliance (module docstring).

    Z acts on the axial space (all nodes), R on the radial space (node x = 0 removed),
    X (radial rows, axial columns) is the cross part; the full matrix on (radial,
    axial) coefficients is ``[[c1 R, c2 X], [c2 X^T, c1 Z]]``. Read-only, cached.
    """
    basis = panel_basis(levels, ratio, rim, coarse, order, quad)
    xq, wq = basis.x.ravel(), basis.w.ravel()
    Phi = basis.dense("values")
    outer = Phi * (2.0 * np.pi * wq * xq)[:, None]
    Z = outer.T @ ring_integrals(basis, _zz_kernel, xq)
    R = (outer.T @ ring_integrals(basis, radial_kernel, xq))[1:, 1:]
    # X: -2 pi ∫ phi^r_i(r) Psi_j(r) dr with Psi_j(r) = ∫_0^r phi_j rho drho (exact Gauss per piece)
    u, wu = gauss_legendre(basis.order + 2)
    Psi = np.zeros((xq.size, basis.size))
    full = np.zeros(basis.size)  # ∫ over every whole panel, accumulated left to right
    phi_u, _ = lagrange(basis.order, u)
    P, Q = basis.x.shape
    for p in range(P):
        alpha, beta = basis.edges[p], basis.edges[p + 1]
        cols = basis.nodes[p]
        t = basis.x[p]  # this panel's outer points
        y = alpha + (t[:, None] - alpha) * u[None, :]  # (Q, n)
        phi, _ = lagrange(basis.order, (y - alpha) / (beta - alpha))
        part = np.einsum("qn,qnj->qj", (t[:, None] - alpha) * wu[None, :] * y, phi)
        rows = slice(p * Q, (p + 1) * Q)
        Psi[rows] += full[None, :]
        Psi[rows, cols] += part
        yy = alpha + (beta - alpha) * u
        full[cols] += ((beta - alpha) * wu * yy) @ phi_u
    X = -2.0 * np.pi * (Phi * wq[:, None]).T @ Psi
    X = X[1:, :]
    return frozen(Z, R, X)


def compliance_matrix(E, nu, parts) -> np.ndarray:
    """The half-space's Galerkin compliance on (radial, axial) coefficients, a = 1."""
    Z, R, X = parts
    c1 = (1.0 - nu**2) / (np.pi * E)
    c2 = (1.0 - 2.0 * nu) * (1.0 + nu) / E
    return np.block([[c1 * R, c2 * X], [c2 * X.T, c1 * Z]])
