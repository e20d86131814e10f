"""Cerruti's point-force solution and the ring kernels of the tangential problem."""

import mpmath as mp
import numpy as np
import pytest

from bindercontact import cerruti, kernels

RNG = np.random.default_rng(20260512)


# ------------------------------------------------------------- point force ---
def _gradient(f, pts, h):
    """d f_i / d x_j by 4th-order central differences; f returns a 3-vector of arrays."""
    out = []
    for j in range(3):
        e = np.zeros((3,) + (1,) * (pts.ndim - 1))
        e[j] = h
        u = [np.array(f(*(pts + k * e))) for k in (-2, -1, 1, 2)]
        out.append((u[0] - 8 * u[1] + 8 * u[2] - u[3]) / (12 * h))
    return np.stack(out, axis=1)


@pytest.mark.parametrize("nu", [0.0, 0.25, 0.45])
def test_point_force_satisfies_navier(nu):
    """(1 - 2nu) lap u + grad div u = 0 inside the half-space (nested differences)."""
    pts = np.stack([RNG.uniform(-1, 1, 8), RNG.uniform(-1, 1, 8), RNG.uniform(0.3, 1.0, 8)])
    h = 2e-3

    def f(x, y, z):
        return cerruti.point_force_displacement(x, y, z, 0.7, -0.4, 1.3, nu)

    def grad(x, y, z):
        return tuple(_gradient(f, np.stack([x, y, z]), h).reshape(9, *np.shape(x)))

    hess = _gradient(grad, pts, h).reshape(3, 3, 3, -1)  # d^2 u_i / dx_j dx_k
    lap = np.einsum("ijj...->i...", hess)
    grad_div = np.einsum("jji...->i...", hess)
    residual = (1 - 2 * nu) * lap + grad_div
    scale = np.abs(lap).max()
    assert np.abs(residual).max() < 1e-7 * scale


@pytest.mark.parametrize("nu", [0.0, 0.2, 0.45])
def test_point_force_surface_is_free_off_the_origin(nu):
    """sigma_zj = 0 on z = 0 away from the load (one-sided 4th-order differences)."""
    G = 0.8
    x, y = RNG.uniform(-1, 1, 6), RNG.uniform(-1, 1, 6)
    h = 1e-3

    def u_at(dx, dy, dz):
        return np.array(cerruti.point_force_displacement(x + dx, y + dy, dz + 0 * x, 1.0, 0.5, G, nu))

    dz = (-25 * u_at(0, 0, 0) + 48 * u_at(0, 0, h) - 36 * u_at(0, 0, 2 * h)
          + 16 * u_at(0, 0, 3 * h) - 3 * u_at(0, 0, 4 * h)) / (12 * h)
    dx = (u_at(-2 * h, 0, 0) - 8 * u_at(-h, 0, 0) + 8 * u_at(h, 0, 0) - u_at(2 * h, 0, 0)) / (12 * h)
    dy = (u_at(0, -2 * h, 0) - 8 * u_at(0, -h, 0) + 8 * u_at(0, h, 0) - u_at(0, 2 * h, 0)) / (12 * h)
    lam = 2 * G * nu / (1 - 2 * nu)
    s_xz = G * (dz[0] + dx[2])
    s_yz = G * (dz[1] + dy[2])
    s_zz = lam * (dx[0] + dy[1] + dz[2]) + 2 * G * dz[2]
    scale = G * np.abs(dx).max()
    assert max(np.abs(s_xz).max(), np.abs(s_yz).max(), np.abs(s_zz).max()) < 1e-7 * scale


@pytest.mark.parametrize("nu", [0.0, 0.3, 0.45])
@pytest.mark.parametrize("radius", [0.4, 3.0])
def test_point_force_balances_on_hemispheres(nu, radius):
    """The traction on any hemisphere balances the point force.

    The stresses are G times strains of a displacement proportional to 1/(4 pi G),
    so the balance fixes the numerical factor 1/(4 pi): with 1/(2 pi) the residual
    would equal the force.
    """
    residual = cerruti.hemisphere_resultant(radius, 2.5, nu, Qx=0.6, Qy=-1.2)
    assert np.abs(residual).max() < 1e-11 * np.hypot(0.6, 1.2)


def test_surface_limit_is_eq13_with_prefactor_one_over_2_pi_G():
    """z -> 0 of Johnson (3.86) = [(1 - nu)/xi + nu x^2/xi^3]/(2 pi G): the kernel F of (13)."""
    G, nu = 1.7, 0.31
    dx, dy = RNG.uniform(-2, 2, 50), RNG.uniform(-2, 2, 50)
    ux, uy, _ = cerruti.point_force_displacement(dx, dy, 0.0 * dx, 1.0, 0.0, G, nu)
    xi = np.hypot(dx, dy)
    F = (1 - nu) / xi + nu * dx**2 / xi**3
    np.testing.assert_allclose(ux, F / (2 * np.pi * G), rtol=1e-14)
    np.testing.assert_allclose(uy, nu * dx * dy / xi**3 / (2 * np.pi * G), rtol=1e-13)
    sx, sy = cerruti.surface_displacement(dx, dy, 0.4, -0.9, G, nu)
    px, py, _ = cerruti.point_force_displacement(dx, dy, 0.0 * dx, 0.4, -0.9, G, nu)
    np.testing.assert_allclose(sx, px, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(sy, py, rtol=1e-13, atol=1e-15)


def test_complex_form_equals_real_tensor():
    G, nu = 0.9, 0.42
    dx, dy = RNG.uniform(-1, 1, 40), RNG.uniform(-1, 1, 40)
    Q = RNG.normal(size=40) + 1j * RNG.normal(size=40)
    ux, uy = cerruti.surface_displacement(dx, dy, Q.real, Q.imag, G, nu)
    u = cerruti.surface_displacement_complex(dx, dy, Q, G, nu)
    np.testing.assert_allclose(u.real, ux, rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(u.imag, uy, rtol=1e-13, atol=1e-14)


def test_point_force_rejects_bad_input():
    with pytest.raises(ValueError, match="G"):
        cerruti.point_force_displacement(1.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.3)
    with pytest.raises(ValueError, match="nu"):
        cerruti.surface_displacement(1.0, 0.0, 1.0, 0.0, 1.0, 0.5)
    with pytest.raises(ValueError, match="z"):
        cerruti.point_force_displacement(1.0, 0.0, -0.1, 1.0, 0.0, 1.0, 0.3)


# ------------------------------------------------------------ ring kernels ---
@pytest.mark.parametrize("a,b", [(0.5, 0.5), (1.5, -0.5), (1.5, 1.5), (2.5, 0.5), (4.5, 1.5), (8.5, 0.5), (10.5, -0.5)])
def test_hyp2f1_balanced_against_mpmath(a, b):
    w = np.concatenate([np.linspace(0.02, 1.0, 25), np.logspace(-2, -14, 13)])
    got = cerruti.hyp2f1_balanced(a, b, 1 - w, w)
    mp.mp.dps = 30
    ref = np.array([float(mp.hyp2f1(a, b, a + b, 1 - mp.mpf(x))) for x in w])
    # relative to max(|F|, 1): F(3/2, -1/2; 1; z) has a zero
    assert np.max(np.abs(got - ref) / np.maximum(np.abs(ref), 1.0)) < 5e-14


def _angular(kind, m, r, rho):
    """The definitions as angular integrals (field point at theta = 0), by mpmath."""
    mp.mp.dps = 25

    def f(p):
        z = r - rho * mp.expj(p)
        xi = abs(z)
        if kind == "L":
            return mp.cos(m * p) / xi
        return (z**2 * mp.expj(m * p) / xi**3).real

    return float(mp.quad(f, [0, mp.pi, 2 * mp.pi]))


@pytest.mark.parametrize("r,rho", [(0.3, 0.7), (0.7, 0.3), (0.9, 0.1), (0.5, 0.53), (0.02, 0.8)])
def test_ring_kernels_are_the_angular_integrals(r, rho):
    for m in (0, 2, 4):
        assert cerruti.ring_kernel_L(m, r, rho) == pytest.approx(_angular("L", m, r, rho), rel=1e-13, abs=1e-15)
    for m in (0, -2, 2, -4):
        assert cerruti.ring_kernel_T(m, r, rho) == pytest.approx(_angular("T", m, r, rho), rel=1e-12, abs=1e-15)


def test_elliptic_and_hypergeometric_forms_agree():
    """Two independent evaluations of the four kernels of the vector model."""
    r, rho = RNG.random(4000), RNG.random(4000)
    r = np.concatenate([r, [0.5, 0.5, 0.9]])
    rho = np.concatenate([rho, [0.5 + 1e-9, 0.5 - 1e-13, 0.9 * (1 - 1e-15)]])
    scale = kernels.ring_kernel(r, rho)
    for kern, m in ((cerruti.ring_kernel_L, 0), (cerruti.ring_kernel_L, 2),
                    (cerruti.ring_kernel_T, 0), (cerruti.ring_kernel_T, -2)):
        a = kern(m, r, rho)
        b = kern(m, r, rho, method="hypergeometric")
        assert np.max(np.abs(a - b) / scale) < 1e-14


def test_L0_is_the_boussinesq_ring_kernel_near_the_diagonal():
    r = np.full(6, 0.6)
    diff = np.array([1e-3, 1e-7, 1e-12, -1e-12, -1e-7, -1e-3])
    got = cerruti.ring_kernel_L(0, r, r - diff, diff)
    np.testing.assert_allclose(got, kernels.ring_kernel(r, r - diff, diff), rtol=1e-14)


def test_T_swap_identity():
    """T_{-m-2}(r, rho) = T_m(rho, r): the reciprocity of the e^{2 i alpha}/xi part."""
    r, rho = RNG.random(200), RNG.random(200)
    for m in (0, 2, 4):
        np.testing.assert_allclose(cerruti.ring_kernel_T(-m - 2, r, rho), cerruti.ring_kernel_T(m, rho, r),
                                   rtol=1e-13, atol=1e-14)


def test_kernels_are_only_log_singular():
    """L_0 ~ -(2/r) ln|r - rho| and T_0 ~ +(2/r) ln|r - rho|: their sum stays bounded."""
    r = 0.4
    gaps = np.array([1e-6, 1e-9, 1e-12])
    for sign in (1, -1):
        rho = r - sign * gaps
        L = cerruti.ring_kernel_L(0, r, rho, sign * gaps)
        T = cerruti.ring_kernel_T(0, r, rho, sign * gaps)
        slope = np.diff(L) / np.diff(np.log(gaps))
        assert slope == pytest.approx(-2 / r, rel=1e-5)
        total = L + T
        assert abs(total[2] - total[1]) < 1e-8 * abs(L[2])


def test_kernel_argument_checks():
    with pytest.raises(ValueError, match="even"):
        cerruti.weber_schafheitlin(1, 0, 0.5, 0.3)
    with pytest.raises(ValueError, match="mu"):
        cerruti.weber_schafheitlin(-2, 0, 0.5, 0.3)
    with pytest.raises(ValueError, match="m="):
        cerruti.ring_kernel_T(1, 0.5, 0.3)
    with pytest.raises(ValueError, match="method"):
        cerruti.ring_kernel_L(0, 0.5, 0.3, method="bessel")


# ------------------------------------------------------------------ Mindlin ---
@pytest.mark.parametrize("nu", [0.0, 0.3, 0.49])
def test_mindlin_traction_gives_uniform_x_and_zero_y_displacement(nu):
    """Eqs. (23), (25): q2 = P/(2 pi a)(a^2 - r^2)^(-1/2) -> u = ((2 - nu) P/(8 a G), 0) on the disk."""
    r = np.array([0.0, 0.01, 0.3, 0.7, 0.95, 0.9999]) * 1.5
    U0, U2 = cerruti.mindlin_displacement_modes(r, nu, G=2.0, P=3.0, a=1.5)
    np.testing.assert_allclose(U0, (2 - nu) * 3.0 / (8 * 1.5 * 2.0), rtol=1e-14)
    assert np.abs(U2).max() < 1e-15 * U0[0]
