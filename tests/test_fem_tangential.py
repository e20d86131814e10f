"""The mode-1 (tangential) FEM against exact results: Cerruti's far field, Mindlin's punch,
the bonded disc, the binder alone, the stiff-binder limit, and convergence."""

import numpy as np
import pytest

from bindercontact import cerruti
from bindercontact import closed_form as cf
from bindercontact.fem import normal as fem
from bindercontact.fem import tangential as ft
from bindercontact.fem.mesh import resolution_from

COARSE = 0.35  # mesh grading of the fast tests (error ~3e-4); the default is 0.18


# ------------------------------------------------------------ far field -------
@pytest.mark.parametrize("nu", [0.0, 0.2, 0.45])
def test_cerruti_field_is_johnsons(nu):
    rng = np.random.default_rng(2)
    x, y, z = rng.uniform(-3, 3, 30), rng.uniform(-3, 3, 30), rng.uniform(0.1, 3, 30)
    ours = ft.cerruti_displacement(x, y, z, nu)
    ref = cerruti.point_force_displacement(x, y, z, 1.0, 0.0, 1.0, nu)
    assert np.allclose(ours, ref, rtol=1e-13, atol=0)


@pytest.mark.parametrize("nu", [0.0, 0.3])
def test_couple_field_is_the_x_derivative_of_boussinesq(nu):
    rng = np.random.default_rng(3)
    x, y, z = rng.uniform(0.2, 3, 20), rng.uniform(-3, 3, 20), rng.uniform(0.1, 3, 20)

    def u_b(x_):  # Cartesian Boussinesq displacement (unit force into the solid)
        r = np.hypot(x_, y)
        u_r, u_z, *_ = fem.boussinesq_field(r, z, nu, 1.0)
        return np.array([u_r * x_ / r, u_r * y / r, u_z])

    h = 1e-4
    numeric = (8 * (u_b(x + h) - u_b(x - h)) - (u_b(x + 2 * h) - u_b(x - 2 * h))) / (12 * h)
    assert np.allclose(ft.couple_displacement(x, y, z, nu), numeric, rtol=1e-8, atol=1e-12)


@pytest.mark.parametrize("d", [0.0, 0.5])
def test_arc_load_carries_unit_force_and_the_couple_h_a_balances_it(d):
    """Discrete load vector of -Cerruti + s couple: T_h = 1, zero moment about the origin
    exactly at s = h(a)/a to quadrature accuracy, and the moment about (0, h(a)) is -s."""
    h0 = 0.1
    system = ft._system(h0, d, resolution_from(grading=COARSE), True, True)
    sol = ft.solve(1.0, 0.2, 1.0, 0.3, h0=h0, d=d, grading=COARSE, a=1.0)
    assert sol.force == pytest.approx(1.0, abs=1e-8)
    assert sol.couple == pytest.approx(h0 * (1 + d), rel=1e-9)
    zs = system.mesh.z_surface
    _, F, M, _ = ft.arc_loads(system.mesh, system.element, ft.couple_displacement, 0.2, zs)
    assert abs(F) < 1e-12 and M == pytest.approx(-1.0, rel=1e-8)  # source couple +1 -> arc moment -1


# ------------------------------------------------------------ rigid discs -----
@pytest.mark.parametrize("nu", [0.0, 0.2, 0.45])
def test_mindlin_tangential_punch(nu):
    """sigma_zz = 0 and u_x = delta, u_y = 0 under the disc: C = (2 - nu)/(8 G a), from below."""
    C = ft.solve_disc(nu, "frictionless", grading=COARSE)[0, 0]
    exact = (2 - nu) / 8
    assert C < exact
    assert C == pytest.approx(exact, rel=6e-4)  # measured -2.5e-4 (nu <= 0.2), -4.9e-4 (0.45)


def test_bonded_disc_translation_tilt_and_coupling():
    """nu = 0.2, units G a: stiffness 4.5429 with tilt prevented, 4.4534 free to tilt, and the
    moment that prevents the tilt |M| = eps T a, eps = ln(3 - 4 nu)/(2 pi) (independent mode-1 solution)."""
    C = ft.solve_disc(0.2, "bonded", grading=0.25)
    assert C[0, 1] == pytest.approx(C[1, 0], rel=1e-7)  # reciprocity (measured 3e-10)
    k_free = 1 / C[0, 0]
    k_fixed = 1 / (C[0, 0] - C[0, 1] ** 2 / C[1, 1])
    eps = np.log(3 - 4 * 0.2) / (2 * np.pi)
    assert k_fixed == pytest.approx(4.5429, rel=3e-4)
    assert k_free == pytest.approx(4.4534, rel=3e-4)
    assert k_fixed / (8 / 1.8) - 1 == pytest.approx(0.0222, abs=3e-4)  # over Mindlin
    assert -C[0, 1] / C[1, 1] == pytest.approx(eps, rel=3e-4)  # M = -(C12/C22) T, here +eps T a


# ------------------------------------------------------------ joint limits ----
def test_rigid_particle_tends_to_simple_shear_c1x():
    """Binder alone: C/C1x - 1 vanishes linearly as h0/a -> 0 (the free edge's correction)."""
    e = {h: ft.solve(np.inf, 0.2, 1.0, 0.3, h0=h, d=0.0, grading=COARSE, a=1.0).compliance
         / float(cf.binder_compliance_tangential(1.0, h, 0.0, a=1.0)) - 1 for h in (0.02, 0.04)}
    assert 0 < e[0.02] < e[0.04] < 0.02
    assert abs(2 * e[0.02] - e[0.04]) < 1e-3  # linear extrapolation to h0 = 0


def test_rigid_particle_scales_with_the_inputs():
    C = ft.tangential_compliance(np.inf, 0.2, 3.0, 0.3, h0=0.08, d=0.2, a=2.0, grading=COARSE)
    C1 = ft.tangential_compliance(np.inf, 0.2, 1.0, 0.3, h0=0.04, d=0.2, grading=COARSE, a=1.0)
    assert C == pytest.approx(C1 / 6.0, rel=1e-12)


def test_stiff_binder_is_a_free_to_tilt_bonded_disc_loaded_at_h():
    """G2/G1 -> inf, d = 0: C -> C11 - 2 h C12 + h^2 C22 of the bonded disc, h = h0."""
    h, nu1 = 0.25, 0.2
    C = ft.solve_disc(nu1, "bonded", grading=COARSE)
    limit = C[0, 0] - 2 * h * C[0, 1] + h * h * C[1, 1]
    joint = float(ft.tangential_compliance(1.0, nu1, 1e5, 0.3, h0=h, d=0.0, grading=COARSE, a=1.0))
    assert joint == pytest.approx(limit, rel=5e-5)
    assert limit / C[0, 0] - 1 > 0.15  # the tilt matters: 16 % over the disc at the interface


def test_public_names_and_error_estimate():
    C, err = fem.tangential_compliance_with_error(2.0, 0.2, 1.0, 0.3, h0=[0.1, 0.2], d=0.5, a=1.0, grading=COARSE)
    assert C.shape == err.shape == (2,)
    assert np.all(err < 2e-3) and np.all(err > 0)


# ------------------------------------------------------------ convergence -----
@pytest.mark.slow
def test_mesh_and_truncation_convergence():
    """Observed: the change per grading / sqrt(2) falls 4.0, 2.9-fold (C from below); the
    truncation radius moves C by < 1e-6 relative from L = 30 a on (below the mesh's noise)."""
    args = (1.0, 0.2, 1.0, 0.3)
    joint = dict(h0=0.1, d=0.5, a=1.0)
    C = [float(ft.tangential_compliance(*args, **joint, grading=g)) for g in (0.35, 0.25, 0.18, 0.125)]
    d = np.abs(np.diff(C))
    assert np.all(np.diff(C) > 0)  # from below
    assert np.all(d[:-1] / d[1:] > 2.5)
    CL = [float(ft.tangential_compliance(*args, **joint, grading=0.18, L=L)) for L in (30.0, 100.0, 300.0, 3000.0)]
    assert np.all(np.abs(np.array(CL) / C[2] - 1) < 2e-6)  # C[2] at the default L = 1000
