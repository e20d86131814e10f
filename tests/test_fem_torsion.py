"""The torsion FEM and the closed-form twisting law against exact limits: the point torque's
field, Reissner–Sagoci's bonded disc, the twisted thin layer, convergence, truncation, and
the closed form against the FEM. Every tolerance is a measured value with its margin (in
the comments); grading 0.35 where the assertion allows (error ~1e-4, default 0.18)."""

import numpy as np
import pytest
from scipy.integrate import quad

from bindercontact import closed_form as cf
from bindercontact.fem import torsion as ft

COARSE = 0.35  # mesh grading of the fast tests


# ------------------------------------------------------- exact references -----
def test_rigid_disc_is_reissner_sagoci():
    assert ft.rigid_disc_twisting_compliance(2.0, 0.5) == pytest.approx(3.0 / (16.0 * 2.0 * 0.125), rel=1e-15)
    assert cf.particle_compliance_twisting(2.0, 0.5) == ft.rigid_disc_twisting_compliance(2.0, 0.5)


def test_point_torque_field_is_an_equilibrium_with_free_surface_and_carries_its_torque():
    """Eq. (3): stresses are G (du/dr - u/r), G du/dz; equilibrium d(tau_rt)/dr + 2 tau_rt/r
    + d(tau_tz)/dz = 0; tau_tz = 0 on the surface; the outer material's traction on a
    hemisphere balances the torque M applied at the origin (moment -M)."""
    M, G, e = 2.5, 3.0, 1e-5
    rng = np.random.default_rng(4)
    r, zeta = rng.uniform(0.3, 3.0, 20), rng.uniform(0.3, 3.0, 20)

    def field(r_, z_):
        return ft.point_torque_field(r_, z_, M, G)

    u, t_rt, t_tz = field(r, zeta)
    du_dr = (field(r + e, zeta)[0] - field(r - e, zeta)[0]) / (2 * e)
    du_dz = (field(r, zeta + e)[0] - field(r, zeta - e)[0]) / (2 * e)
    assert np.allclose(t_rt, G * (du_dr - u / r), rtol=1e-8, atol=0)  # central differences: ~1e-10
    assert np.allclose(t_tz, G * du_dz, rtol=1e-8, atol=0)
    div = ((field(r + e, zeta)[1] - field(r - e, zeta)[1]) / (2 * e) + 2 * t_rt / r
           + (field(r, zeta + e)[2] - field(r, zeta - e)[2]) / (2 * e))
    assert np.all(np.abs(div) < 1e-7 * np.abs(t_rt / r))
    assert np.all(field(r, 0.0)[2] == 0.0)
    R = 7.0

    def moment_density(psi):  # t_theta r dA on the hemisphere, n = (sin psi, cos psi)
        rr, zz = R * np.sin(psi), R * np.cos(psi)
        _, a, b = field(rr, zz)
        return (a * np.sin(psi) + b * np.cos(psi)) * rr * 2 * np.pi * rr * R

    assert quad(moment_density, 0, np.pi / 2)[0] == pytest.approx(-M, rel=1e-12)


def test_far_field_of_the_fem_is_the_point_torque_of_minus_t():
    """In the particle, u - phi r is u_far of eq. (3) with M = -T: measured max deviation
    8.8e-3 at 10 a < R < 30 a (the next multipole, (a/R)^2, plus the coarse mesh)."""
    s = ft.solve(1.0, 1.0, h0=0.1, d=0.5, a=1.0, grading=0.25)
    r, z = s.points
    zs = 0.1 * 1.5
    R = np.hypot(r, z - zs)
    band = (R > 10) & (R < 30) & (r > 0.3 * R)
    u_far = ft.point_torque_field(r[band], z[band] - zs, -1.0, 1.0)[0]
    assert band.sum() > 50
    assert np.abs((s.displacement[band] - s.rotation * r[band]) / u_far - 1).max() < 1.5e-2


# ---------------------------------------------------------------- (a) --------
@pytest.mark.parametrize("G2", [1e6, 1e9])
def test_rigid_binder_is_reissner_sagoci_within_the_estimate(G2):
    """G2/G1 = 1e6, 1e9, d = 0: C -> 3/(16 G1 a^3) + 2 h0/(pi G2 a^4). Measured at grading 0.35:
    -9.07e-5 (from below) with the estimate 2.3e-4; the same at 1e9 (no round-off drift)."""
    h0 = 0.1
    s = ft.solve(1.0, G2, h0=h0, d=0.0, a=1.0, grading=COARSE)
    limit = float(ft.rigid_disc_twisting_compliance(1.0, 1.0) + cf.binder_compliance_twisting(G2, h0, 0.0, 1.0))
    assert s.compliance < limit
    assert limit - s.compliance < s.error_estimate * limit
    assert s.compliance / limit - 1 == pytest.approx(-9.07e-5, rel=0.05)


# ---------------------------------------------------------------- (b) --------
@pytest.mark.parametrize("h0", [0.02, 0.2])
def test_rigid_particle_flat_layer_is_exact_simple_shear(h0):
    """G1 = inf, d = 0: the simple shear u = phi r z/h0 has tau_rtheta = 0, so the free edge is
    traction-free and there is no edge effect; quadratic elements contain the field. Measured
    |FEM/(2 h0/(pi G2 a^4)) - 1| = 1.3e-15 (h0 = 0.02), 3.1e-15 (0.2)."""
    G2, a = 3.0, 2.0
    C = float(ft.twisting_compliance(np.inf, G2, h0=h0 * a, d=0.0, a=a, grading=COARSE))
    assert C == pytest.approx(2 * h0 * a / (np.pi * G2 * a**4), rel=1e-12)


def test_rigid_particle_curved_layer_tends_to_the_thin_layer_law_quadratically():
    """d = 0.9: closed form C1t over FEM - 1 = 6.67e-5, 2.61e-4, 9.96e-4 at h0/a = 0.01, 0.02,
    0.04 (measured): positive and vanishing as (h0/a)^2 (ratios 3.91, 3.82)."""
    h = np.array([0.01, 0.02, 0.04])
    C = ft.twisting_compliance(np.inf, 1.0, h0=h, d=0.9, a=1.0, grading=COARSE)
    e = cf.binder_compliance_twisting(1.0, h, 0.9, 1.0) / C - 1
    assert np.all(e > 0)
    assert e[0] == pytest.approx(6.67e-5, rel=0.02)
    assert np.all((e[1:] / e[:-1] > 3.6) & (e[1:] / e[:-1] < 4.1))


# ---------------------------------------------------------------- (c) --------
def test_convergence_from_below_with_falling_estimate():
    """G1 = G2, h0 = 0.1 a, d = 0.5, gradings 0.35, 0.247, 0.175: C = 0.2976294, 0.2976412,
    0.2976445 and estimates 1.0e-4, 4.0e-5, 1.1e-5 (measured); successive changes fall
    3.5-fold (2.6 to 4.3 over the joints of the module docstring)."""
    sols = [ft.solve(1.0, 1.0, h0=0.1, d=0.5, a=1.0, grading=g) for g in (0.35, 0.35 / np.sqrt(2), 0.175)]
    C = np.array([s.compliance for s in sols])
    est = np.array([s.error_estimate for s in sols])
    assert np.all(np.diff(C) > 0)  # from below
    assert np.all(np.diff(est) < 0) and est[-1] < 2e-5
    steps = np.diff(C)
    assert steps[0] / steps[1] > 2.5
    assert C[-1] == pytest.approx(0.2976445, rel=2e-7)


# ---------------------------------------------------------------- (d) --------
def test_truncation_radius():
    """L = 30 a against 1000 a at grading 0.18: measured 5.8e-9 relative; the far field's own
    torque M_B that eq. (4) removes is -9.9e-6 at L = 30 a ((a/L)^3), so without it the
    compliance would move 1700 times more."""
    c30, c1000 = (ft.solve(1.0, 1.0, h0=0.1, d=0.5, a=1.0, grading=0.18, L=L) for L in (30.0, 1000.0))
    assert abs(c30.compliance / c1000.compliance - 1) < 1.1e-8
    assert c30.far_field_torque == pytest.approx(-9.9e-6, rel=0.01)
    assert c1000.far_field_torque / c30.far_field_torque == pytest.approx((30 / 1000) ** 3, rel=0.01)


# ---------------------------------------------------------------- (e) --------
JOINTS = [  # h0/a, d, G1/G2, measured closed form over FEM - 1 (grading 0.35; the FEM's error ~2e-4)
    (0.01, 0.0, 1.0, -0.02159),
    (0.01, 0.9, 100.0, -0.03409),
    (0.05, 0.5, 0.01, -0.01304),
    (0.25, 0.0, 100.0, -0.00176),
    (0.25, 0.9, 1.0, -0.13624),
    (0.25, 0.9, 0.01, -0.08763),
    (0.1, 0.3, 1.0, -0.07324),
]


def test_closed_form_against_fem():
    """C1t + C2t against the FEM (cf/FEM - 1, measured): -2.2 % (h0/a = 0.01, d = 0, G1 = G2),
    -3.4 % (0.01, 0.9, 100), -1.3 % (0.05, 0.5, 0.01), -0.18 % (0.25, 0, 100), -13.6 %
    (0.25, 0.9, 1), -8.8 % (0.25, 0.9, 0.01), -7.3 % (0.1, 0.3, 1). The series sum is exact
    in both limits at d = 0 and underestimates in between; on a 3 x 3 x 3 grid of h0/a in
    {0.01, 0.05, 0.25}, d in {0, 0.5, 0.9}, G1/G2 in {0.01, 1, 100} the difference ran from
    -13.6 % to +1.9 % (h0/a = 0.25, d = 0.9, G1 = 100 G2), largest at G1 = G2 and thick,
    curved layers. Asserted: the maximum |difference| <= 1.2 x the measured 13.6 %, and each
    value within 1e-3 of its measurement (the FEM's error at grading 0.35 is < 3e-4)."""
    h, d, g, measured = (np.array(c) for c in zip(*JOINTS))
    C = ft.twisting_compliance(g, 1.0, h0=h, d=d, a=1.0, grading=COARSE)
    rel = cf.twisting_compliance(g, 1.0, h0=h, d=d, a=1.0) / C - 1
    assert np.abs(rel).max() < 1.2 * 0.13624
    assert np.allclose(rel, measured, rtol=0, atol=1e-3)


# ---------------------------------------------------------------- (f) --------
def test_closed_form_integral_and_its_small_d_series():
    """Y(d) = 2 ∫_0^1 s/(1 + d s) ds against quad (measured <= 1.3e-15 relative, at the switch
    d = 0.05 to the closed form), continuous through d = 0 and the switch."""
    d = np.array([0.0, 1e-14, 1e-8, 1e-4, 0.01, 0.05 - 1e-12, 0.05, 0.05 + 1e-12, 0.3, 0.9, 0.999])
    ref = np.array([2 * quad(lambda s, dd=dd: s / (1 + dd * s), 0, 1, epsabs=0, epsrel=1e-13)[0] for dd in d])
    assert np.allclose(cf.twisting_shape_factor(d), ref, rtol=4e-15, atol=0)
    assert cf.twisting_shape_factor(0.0) == 1.0
    assert cf.twisting_shape_factor(1e-9) == pytest.approx(1 - 2e-9 / 3, rel=1e-16)
    C = cf.twisting_compliance(1.0, 2.0, h0=0.1, d=np.array([0.0, 1e-12]), a=1.5)
    assert C[1] == pytest.approx(C[0], rel=1e-11)
    G2, h0, a = 2.0, 0.1, 1.5  # the polar integral itself, d = 0.6
    torque = quad(lambda r: 2 * np.pi * G2 * r**3 / (h0 * (1 + 0.6 * r**2 / a**2)), 0, a, epsrel=1e-13)[0]
    assert cf.binder_compliance_twisting(G2, h0, 0.6, a) == pytest.approx(1 / torque, rel=1e-13)
    assert cf.twisting_compliance(3.0, G2, h0=h0, d=0.6, a=a) == pytest.approx(
        1 / torque + 3 / (16 * 3.0 * a**3), rel=1e-13)


# ---------------------------------------------------------------- (g) --------
BAD = [
    (dict(G1=-1.0), "G1=-1.0", "allowed: G1 > 0, or inf"),
    (dict(G1=np.nan), "G1=nan", "allowed: G1 > 0, or inf"),
    (dict(G2=0.0), "G2=0.0", "allowed: G2 > 0"),
    (dict(h0=-0.1), "h0=-0.1", "allowed: h0 > 0"),
    (dict(d=1.0), "d=1.0", "allowed: d in [0.0, 1.0)"),
    (dict(a=0.0), "a=0.0", "allowed: a > 0"),
    (dict(h0=10.0), "h0/a=10.0", "allowed: h0/a in"),
    (dict(G1=1e7), "G1/G2=10000000.0", "allowed: G1/G2 in"),
    (dict(grading=0.0), "grading=0.0", "allowed: grading in (0.0, 1.0]"),
    (dict(mesh="fine"), "'mesh'", "allowed: grading, h_min, n_layer, L"),
]


@pytest.mark.parametrize("face", [ft.twisting_compliance, ft.twisting_compliance_with_error, ft.solve])
@pytest.mark.parametrize("change, named, allowed", BAD)
def test_bad_inputs_name_the_argument(face, change, named, allowed):
    args = dict(G1=1.0, G2=1.0, h0=0.1, d=0.0, a=1.0) | change
    with pytest.raises(ValueError, match="allowed") as exc:
        face(args.pop("G1"), args.pop("G2"), **args)
    assert named in str(exc.value) and allowed in str(exc.value)


@pytest.mark.parametrize("face", [ft.twisting_compliance, ft.twisting_compliance_with_error])
def test_shapes_that_do_not_broadcast_are_named(face):
    with pytest.raises(ValueError, match=r"h0\(2,\), d\(3,\), a\(\)"):
        face(1.0, 1.0, h0=np.full(2, 0.1), d=np.zeros(3), a=1.0)


def test_solve_takes_scalars_and_a_is_required():
    with pytest.raises(ValueError, match=r"h0 has shape \(2,\) \(allowed: scalars"):
        ft.solve(1.0, 1.0, h0=[0.1, 0.2], d=0.0, a=1.0)
    with pytest.raises(TypeError, match="'a'"):
        ft.twisting_compliance(1.0, 1.0, h0=0.1, d=0.0)
    with pytest.raises(TypeError, match="'a'"):
        cf.twisting_compliance(1.0, 1.0, h0=0.1, d=0.0)


@pytest.mark.parametrize("change, named, allowed", [
    (dict(G1=np.inf), "G1=inf", "allowed: finite reals"),
    (dict(G2=-2.0), "G2=-2.0", "allowed: G2 > 0"),
    (dict(d=-0.1), "d=-0.1", "allowed: d in [0.0, 1.0)"),
    (dict(h0=[0.1, 0.2], a=[1.0, 2.0, 3.0]), "h0(2,)", "do not broadcast"),
    (dict(a=1e-120), "a=1e-120", "normal positive float64"),
])
def test_closed_form_bad_inputs(change, named, allowed):
    args = dict(G1=1.0, G2=1.0, h0=0.1, d=0.0, a=1.0) | change
    with pytest.raises(ValueError) as exc:
        cf.twisting_compliance(args.pop("G1"), args.pop("G2"), **args)
    assert named in str(exc.value) and allowed in str(exc.value)


def test_public_faces_broadcast_and_scale():
    """Arrays broadcast; C scales as 1/(G2 a^3) at fixed h0/a and G1/G2 (rel. 1e-12: same mesh)."""
    C, err = ft.twisting_compliance_with_error([1.0, np.inf], 2.0, h0=[[0.2], [0.4]], d=0.5, a=2.0, grading=COARSE)
    assert C.shape == err.shape == (2, 2) and np.all(err < 2.4e-4)  # measured <= 1.2e-4
    C1 = ft.twisting_compliance([0.5, np.inf], 1.0, h0=0.1, d=0.5, a=1.0, grading=COARSE)
    assert np.allclose(C[0], C1 / 16.0, rtol=1e-12, atol=0)
    from bindercontact import fem

    assert fem.twisting_compliance is ft.twisting_compliance
