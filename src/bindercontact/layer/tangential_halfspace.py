r"""The particle as an elastic half-space in the first azimuthal mode, for :mod:`bindercontact.layer.tangential`.

Surface tractions on the half-space z >= 0 (z into the solid; shear modulus G, Poisson
ratio nu) of mode 1, :math:`(t_r, t_\theta, t_z) = (T_r\cos\theta, -T_\theta\sin\theta,
T_z\cos\theta)`, and the displacement amplitudes (U, V, W) of
:mod:`bindercontact.fem.tangential`, written as :math:`A = (U+V)/2`, :math:`B = (U-V)/2`
and :math:`\tau_A = T_r + T_\theta`, :math:`\tau_B = T_r - T_\theta`, :math:`\tau_z = T_z`,
so that the work is :math:`\pi\int(\tau_A A + \tau_B B + \tau_z W)\,r\,dr` and the force
along x is :math:`\pi\int\tau_A\,r\,dr`. In complex form :math:`u_x + iu_y = A + B
e^{2i\theta}` and :math:`t_x + it_y = (\tau_A + \tau_B e^{2i\theta})/2`: orders 0 and 2
of Hankel's transform. The surface Green's tensor in Fourier space (Cerruti's and
Boussinesq's point solutions, Johnson 1985 §3.2),

.. math:: \hat u_\alpha = \frac{1}{Gk}\Big(\delta_{\alpha\beta} - \nu\frac{k_\alpha k_\beta}{k^2}\Big)\hat q_\beta
          + \frac{i(1-2\nu)}{2G}\frac{k_\alpha}{k^2}\hat p, \qquad
          \hat u_z = \frac{1-\nu}{Gk}\hat p - \frac{i(1-2\nu)}{2G}\frac{k_\beta}{k^2}\hat q_\beta,

taken through the transforms of orders 0, 2 (in-plane) and 1 (normal), gives with
:math:`W_{\mu\nu}(r,\rho) = \int_0^\infty J_\mu(kr)J_\nu(k\rho)\,dk`
(:func:`bindercontact.cerruti.weber_schafheitlin`), all integrals over the bond 0..a:

.. math::
   A(r) &= \frac{1}{2G}\int\!\big[(1-\tfrac{\nu}{2})W_{00}\tau_A + \tfrac{\nu}{2}W_{02}\tau_B\big]\rho\,d\rho
           + \frac{1-2\nu}{4G}\int_r^a \tau_z\,d\rho,\\
   B(r) &= \frac{1}{2G}\int\!\big[\tfrac{\nu}{2}W_{20}\tau_A + (1-\tfrac{\nu}{2})W_{22}\tau_B\big]\rho\,d\rho
           - \frac{1-2\nu}{4G\,r^2}\int_0^r \tau_z\,\rho^2 d\rho,\\
   W(r) &= \frac{1-\nu}{G}\int W_{11}\tau_z\,\rho\,d\rho
           + \frac{1-2\nu}{4G}\Big[\frac1r\int_0^r\tau_A\,\rho\,d\rho - r\int_r^a\frac{\tau_B}{\rho}\,d\rho\Big].

(The step kernels are :math:`W_{10}`, :math:`W_{21}` and their transposes:
:math:`\int_0^\infty J_1(k\rho)J_0(kr)dk = 1/\rho` for rho > r, else 0, and so on.) The operator is
symmetric in the work pairing. Checks (tests): Mindlin's traction gives A uniform,
B = 0; the bonded rigid disc's translation, coupling and tilt compliances against
the mode-1 FEM (:func:`disc_compliance`).

Galerkin matrices on the C0 basis (:mod:`bindercontact.layer.basis`, a = 1,
tractions and displacements in the same space; B- and z-type functions without the
node r = 0): the singular parts by the product integration of
:func:`bindercontact.layer.halfspace.ring_integrals`, the step parts exactly
(polynomials). Units: none (a = 1; G scales the compliance).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from bindercontact._checks import frozen
from bindercontact.cerruti import weber_schafheitlin
from bindercontact.kernels import ring_kernel
from bindercontact.layer.basis import lagrange, panel_basis
from bindercontact.layer.halfspace import radial_kernel, ring_integrals
from bindercontact.quadrature import gauss_legendre


def _kernel(mu, nu):
    if (mu, nu) == (0, 0):
        return lambda r, rho, diff: ring_kernel(r, rho, diff=diff) / (2.0 * np.pi)
    if (mu, nu) == (1, 1):
        return lambda r, rho, diff: radial_kernel(r, rho, diff) / (2.0 * np.pi)
    return lambda r, rho, diff: weber_schafheitlin(mu, nu, r, rho, diff)


def _running(basis, power: int) -> np.ndarray:
    """Psi[q, j] = ∫_0^{x_q} phi_j(rho) rho^power drho at every outer quadrature point (exact)."""
    u, wu = gauss_legendre(basis.order + power // 2 + 2)
    phi_u, _ = lagrange(basis.order, u)
    P, Q = basis.x.shape
    Psi = np.zeros((P * Q, basis.size))
    full = np.zeros(basis.size)
    for p in range(P):
        alpha, beta = basis.edges[p], basis.edges[p + 1]
        cols, t = basis.nodes[p], basis.x[p]
        y = alpha + (t[:, None] - alpha) * u[None, :]
        phi, _ = lagrange(basis.order, (y - alpha) / (beta - alpha))
        rows = slice(p * Q, (p + 1) * Q)
        Psi[rows] += full[None, :]
        Psi[rows, cols] += np.einsum("qn,qnj->qj", (t[:, None] - alpha) * wu[None, :] * y**power, phi)
        full[cols] += ((beta - alpha) * wu * (alpha + (beta - alpha) * u) ** power) @ phi_u
    return Psi


@lru_cache(maxsize=16)
def tangential_halfspace_parts(levels: int, ratio: float, rim: float, coarse: int, order: int, quad: int) -> dict:
    """The geometry-only Galerkin parts of the mode-1 half-space compliance (read-only, cached).

    ``"00"``, ``"02"``, ``"22"``, ``"11"``: :math:`\\pi\\int\\phi_i(r)\\int W_{\\mu\\nu}(r,\\rho)
    \\phi_j(\\rho)\\rho\\,d\\rho\\,r\\,dr` on the (A, A), (A, B), (B, B) and (z, z) spaces;
    ``"zA"``: :math:`\\pi\\int\\phi_i\\int_0^r\\phi_j\\rho\\,d\\rho\\,dr`; ``"Bz"``:
    :math:`\\pi\\int\\phi_i r^{-1}\\int_0^r\\phi_j\\rho^2 d\\rho\\,dr`.
    """
    basis = panel_basis(levels, ratio, rim, coarse, order, quad)
    xq, wq = basis.x.ravel(), basis.w.ravel()
    Phi = basis.dense("values")
    outer = Phi * (np.pi * wq * xq)[:, None]
    parts = {}
    for key, (mu, nu), rows, cols in (("00", (0, 0), 0, 0), ("02", (0, 2), 0, 1), ("22", (2, 2), 1, 1),
                                      ("11", (1, 1), 1, 1)):
        parts[key] = (outer.T @ ring_integrals(basis, _kernel(mu, nu), xq))[rows:, cols:]
    parts["zA"] = (np.pi * (Phi * wq[:, None]).T @ _running(basis, 1))[1:, :]
    parts["Bz"] = (np.pi * (Phi * (wq / xq)[:, None]).T @ _running(basis, 2))[1:, 1:]
    frozen(*parts.values())
    return parts


def tangential_compliance_matrix(G, nu, parts) -> np.ndarray:
    """The half-space's mode-1 Galerkin compliance on (A, B, z) traction coefficients, a = 1."""
    c = (1.0 - 2.0 * nu) / (4.0 * G)
    e = (1.0 - 0.5 * nu) / (2.0 * G)
    AB = 0.25 * nu / G * parts["02"]
    Az = c * parts["zA"].T
    Bz = -c * parts["Bz"]
    return np.block([[e * parts["00"], AB, Az], [AB.T, e * parts["22"], Bz],
                     [Az.T, Bz.T, (1.0 - nu) / G * parts["11"]]])


@lru_cache(maxsize=16)
def pairing(resolution: tuple) -> tuple:
    """The work pairing's mass matrix on (A, B, z) coefficients and the surface's rigid
    modes in them: the translation along x (A = 1) and the tilt about the y-axis
    (W = -r), as nodal coefficient vectors."""
    basis = panel_basis(*resolution)
    Phi = basis.dense("values")
    M = (Phi * (np.pi * basis.w.ravel() * basis.x.ravel())[:, None]).T @ Phi
    N = basis.size
    Mb = np.zeros((3 * N - 2, 3 * N - 2))
    Mb[:N, :N] = M
    Mb[N:2 * N - 1, N:2 * N - 1] = M[1:, 1:]
    Mb[2 * N - 1:, 2 * N - 1:] = M[1:, 1:]
    translation = np.concatenate([np.ones(N), np.zeros(2 * N - 2)])
    tilt = np.concatenate([np.zeros(2 * N - 1), -basis.node_x[1:]])
    return frozen(Mb, translation, tilt)


def disc_compliance(nu, **resolution) -> np.ndarray:
    """The bonded rigid disc (radius 1, G = 1) from the Galerkin compliance alone: the 2x2
    compliance in (force along x, moment about y) and (translation, rotation), the
    convention of :func:`bindercontact.fem.tangential.solve_disc`."""
    from bindercontact.layer.normal import _resolution

    res = _resolution(resolution)
    Mb, t, w = pairing(res)
    D = Mb @ np.stack([t, w], axis=1)
    G = tangential_compliance_matrix(1.0, float(nu), tangential_halfspace_parts(*res))
    return np.linalg.inv(D.T @ np.linalg.solve(G, D))
