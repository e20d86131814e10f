"""The FEM reference against exact results: Boussinesq, the two rigid punches, uniaxial strain."""

import numpy as np
import pytest
from scipy.integrate import quad

from bindercontact.fem import normal as fem


# ------------------------------------------------------------ far field -------
def _hooke(r, z, nu, G, h=1e-6):
    """Stresses from the Boussinesq displacement by central differences and Hooke's law."""
    ur = lambda r_, z_: fem.boussinesq_field(r_, z_, nu, G)[0]  # noqa: E731
    uz = lambda r_, z_: fem.boussinesq_field(r_, z_, nu, G)[1]  # noqa: E731
    e_rr = (ur(r + h, z) - ur(r - h, z)) / (2 * h)
    e_zz = (uz(r, z + h) - uz(r, z - h)) / (2 * h)
    e_tt = ur(r, z) / r
    g_rz = (ur(r, z + h) - ur(r, z - h)) / (2 * h) + (uz(r + h, z) - uz(r - h, z)) / (2 * h)
    lam = 2 * G * nu / (1 - 2 * nu)
    tr = e_rr + e_zz + e_tt
    return lam * tr + 2 * G * e_rr, lam * tr + 2 * G * e_tt, lam * tr + 2 * G * e_zz, G * g_rz


@pytest.mark.parametrize("nu", [0.0, 0.2, 0.45])
def test_boussinesq_stresses_follow_from_its_displacements(nu):
    rng = np.random.default_rng(1)
    r, z = rng.uniform(0.2, 3.0, 20), rng.uniform(0.2, 3.0, 20)
    G = 1.7
    *_, s_rr, s_tt, s_zz, s_rz = fem.boussinesq_field(r, z, nu, G)
    for formula, numeric in zip((s_rr, s_tt, s_zz, s_rz), _hooke(r, z, nu, G)):
        assert np.allclose(formula, numeric, rtol=1e-6, atol=1e-8 * np.abs(s_zz).max())


def test_boussinesq_surface_is_traction_free_and_carries_unit_force():
    r = np.linspace(0.1, 5, 9)
    _, uz, _, _, s_zz, s_rz = fem.boussinesq_field(r, 0.0 * r, 0.3, 1.0)
    assert np.all(s_zz == 0) and np.all(s_rz == 0)
    assert np.allclose(uz, (1 - 0.3) / (2 * np.pi * r))  # (1 - nu^2)/(pi E rho) with E = 2 G (1 + nu)

    def down_traction(theta, R=2.0):  # hemisphere of radius R, theta from the axis
        r_, z_ = R * np.sin(theta), R * np.cos(theta)
        _, _, _, _, s_zz, s_rz = fem.boussinesq_field(r_, z_, 0.3, 1.0)
        return -(s_rz * np.sin(theta) + s_zz * np.cos(theta)) * 2 * np.pi * r_ * R

    assert quad(down_traction, 0, np.pi / 2)[0] == pytest.approx(1.0, rel=1e-12)


# ------------------------------------------------------------ rigid punches ---
@pytest.mark.parametrize("nu1", [0.0, 0.3])
def test_frictionless_punch_matches_boussinesq_from_below(nu1):
    exact = fem.frictionless_punch_compliance(2.0, nu1, 1.5)
    C = fem.punch_compliance(2.0, nu1, 1.5)
    assert C < exact  # the discrete half-space is stiffer
    assert C == pytest.approx(exact, rel=1e-4)


@pytest.mark.parametrize("nu1", [0.0, 0.3])
def test_bonded_punch_matches_mossakovskii_from_below(nu1):
    exact = fem.bonded_punch_compliance(2.0, nu1, 0.5)
    C = fem.punch_compliance(2.0, nu1, 0.5, interface="bonded")
    assert C < exact
    assert C == pytest.approx(exact, rel=1e-4)


def test_bonded_over_frictionless_stiffness_ratio():
    nu = np.array([0.0, 0.2, 0.3, 0.4999999])
    ratio = fem.frictionless_punch_compliance(1.0, nu, a=1.0) / fem.bonded_punch_compliance(1.0, nu, a=1.0)
    assert ratio[0] == pytest.approx(np.log(3.0), rel=1e-15)
    assert np.allclose(ratio, (1 - nu) * np.log(3 - 4 * nu) / (1 - 2 * nu), rtol=1e-12)
    assert ratio[-1] == pytest.approx(1.0, abs=1e-6)


def test_punch_converges_monotonically_in_the_grading():
    exact = fem.frictionless_punch_compliance(1.0, 0.2, a=1.0)
    err = [fem.punch_compliance(1.0, 0.2, grading=g, a=1.0) / exact - 1 for g in (0.5, 0.35, 0.25)]
    assert err[0] < err[1] < err[2] < 0
    assert err[0] / err[1] > 2 and err[1] / err[2] > 2  # ~ grading^4: a factor ~4 per step


def test_error_estimate_bounds_the_true_error():
    exact = fem.bonded_punch_compliance(1.0, 0.2, a=1.0)
    C, err = fem.punch_compliance_with_error(1.0, 0.2, interface="bonded", grading=0.25, a=1.0)
    assert abs(C - exact) <= err * C  # err is relative, |C - C_check|/|C|
    assert err < 1e-3


# ------------------------------------------------------------ the binder ------
@pytest.mark.parametrize("h0, a, G2", [(0.25, 1.0, 1.0), (0.04, 2.0, 3.0)])
def test_rigid_particle_flat_binder_nu2_zero_is_exactly_C1z(h0, a, G2):
    # nu2 = 0, d = 0: the layer is in uniaxial strain, a linear field that P2 represents exactly
    C = fem.normal_compliance(np.inf, 0.2, G2, 0.0, h0=h0, d=0.0, a=a)
    assert C == pytest.approx(h0 / (np.pi * a**2 * 2 * G2), rel=1e-12)


def test_rigid_particle_curved_binder_nu2_zero_tends_to_C1z():
    d = 0.5
    X = np.log1p(d) / d
    h0 = np.array([0.1, 0.05, 0.02])
    C = fem.normal_compliance(np.inf, 0.2, 1.0, 0.0, h0=h0, d=d, a=1.0)
    err = np.abs(C / (h0 / (np.pi * 2.0 * X)) - 1)
    assert err[0] > err[1] > err[2]
    assert err[2] < 1e-6


def test_stiff_binder_joint_is_the_bonded_punch():
    E1, nu1 = 1.0, 0.2
    G2 = 1e4 * E1
    C = fem.normal_compliance(E1, nu1, G2, 0.3, h0=0.05, d=0.0, a=1.0)
    binder = 0.05 / (np.pi * fem.constrained_modulus(G2, 0.3))
    assert binder < 1e-5 * C
    assert C == pytest.approx(fem.bonded_punch_compliance(E1, nu1, a=1.0), rel=1e-4)


def test_truncation_radius_converges():
    args = (3.0, 0.2, 1.0, 0.3)
    joint = dict(h0=0.25, d=0.25, a=1.0)
    C30, C1000 = (fem.normal_compliance(*args, **joint, L=L) for L in (30.0, 1000.0))
    assert C30 == pytest.approx(C1000, rel=1e-4)


def test_joint_solution_fields_and_force_balance():
    sol = fem.solve(3.0, 0.2, 1.0, 0.3, h0=0.25, d=0.25, a=1.0)
    assert abs(sol.force_balance) < 1e-8
    base = sol.points[1] == 0.0
    axis = sol.points[0] == 0.0
    assert base.sum() > 10 and np.all(sol.displacement[1, base] == 0)
    assert axis.sum() > 10 and np.all(sol.displacement[0, axis] == 0)
    assert sol.compliance == pytest.approx(sol.approach / sol.force, rel=1e-15)
    assert set(np.unique(sol.material)) == {"binder", "particle"}


def test_rigid_particle_fields():
    sol = fem.solve(np.inf, 0.2, 1.0, 0.3, h0=0.1, d=0.0, a=1.0)
    top = sol.points[1] == 0.1  # gmsh places the nodes of the straight bond exactly
    assert np.all(sol.displacement[1, top] == -1.0) and np.all(sol.displacement[0, top] == 0.0)
    assert set(np.unique(sol.material)) == {"binder"}


def test_dimensional_scaling_is_exact():
    C1 = fem.normal_compliance(3.0, 0.2, 1.0, 0.3, h0=0.1, d=0.2, a=1.0, grading=0.35)
    C2 = fem.normal_compliance(3.0 * 7.0, 0.2, 7.0, 0.3, h0=0.1 * 2.0, d=0.2, a=2.0, grading=0.35)
    assert C2 == pytest.approx(C1 / 14.0, rel=1e-12)


def test_vectorized_broadcast_matches_scalar_calls():
    h0 = np.array([[0.05], [0.1]])
    nu2 = np.array([0.0, 0.3])
    C = fem.normal_compliance(np.inf, 0.2, 1.0, nu2, h0=h0, d=0.0, grading=0.35, a=1.0)
    assert C.shape == (2, 2)
    assert C[1, 1] == fem.normal_compliance(np.inf, 0.2, 1.0, 0.3, h0=0.1, d=0.0, grading=0.35, a=1.0)


def test_moduli_helpers():
    assert fem.constrained_modulus(1.0, 0.0) == 2.0
    assert fem.constrained_modulus(1.0, 0.25) == pytest.approx(3.0)
    assert fem.youngs_modulus(1.0, 0.3) == pytest.approx(2.6)
    assert fem.shear_modulus(2.6, 0.3) == pytest.approx(1.0)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(nu2=0.5), "nu2"),
        (dict(h0=0.0), "h0"),
        (dict(d=1.0), "d"),
        (dict(E1=np.nan), "E1"),
        (dict(E1=-np.inf), "E1"),
        (dict(G2=-1.0), "G2"),
        (dict(grading=0.0), "grading"),
        (dict(L=5.0), "L"),
        (dict(n_layer=0), "n_layer"),
        (dict(levels=3), "unknown resolution"),
    ],
)
def test_bad_inputs_name_the_parameter(kwargs, message):
    args = dict(E1=1.0, nu1=0.2, G2=1.0, nu2=0.3, h0=0.1, d=0.0, a=1.0)
    res = {k: kwargs.pop(k) for k in list(kwargs) if k not in args}
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        fem.normal_compliance(**args, **res)


def test_bad_punch_interface():
    with pytest.raises(ValueError, match="interface"):
        fem.punch_compliance(1.0, 0.2, interface="glued", a=1.0)
