"""The sphere-gap solvers: eq. (7) equivalence, limits, the axis, a second method, convergence, bad input."""

import warnings

import numpy as np
import pytest
from scipy.special import ellipe

from bindercontact import closed_form as cf
from bindercontact.reduced import normal, spheres, tangential
from bindercontact.replication import spheres_check

NU = 0.2


def test_half_gap_profiles():
    r = np.array([0.0, 0.1, 0.5, 1.0])
    np.testing.assert_allclose(spheres.half_gap(r, 1.0, 0.01), 0.01 + 1.0 - np.sqrt(1.0 - r**2), rtol=1e-15)
    np.testing.assert_allclose(spheres.half_gap(r, 2.0, 0.0, "parabolic"), r**2 / 4.0, rtol=1e-15)
    # the stable form keeps full relative accuracy where R - sqrt(R^2 - r^2) cancels
    assert float(spheres.half_gap(1e-9, 1.0)) == pytest.approx(0.5e-18, rel=1e-15)
    assert float(spheres.shape_parameter(2.0, 1.0, 0.25)) == 1.0


def test_kernel_matrix_maps_unit_density_to_4E():
    """∫_0^1 G(x, y) y dy = 4 E(x^2): the product integration on the two-sided graded mesh."""
    key = spheres.Resolution().mesh_key
    mesh = spheres.make_mesh(*key)
    values = spheres.kernel_matrix(key, "L0") @ np.ones(mesh.size)
    np.testing.assert_allclose(values, 4.0 * ellipe(mesh.nodes**2), rtol=1e-13)


@pytest.mark.parametrize("ratio", [1e-3, 1.0, 1e3])
@pytest.mark.parametrize("d", [0.01, 0.5, 0.9])
def test_parabolic_gap_with_film_is_eq7(ratio, d):
    """h0 > 0, gap = parabolic: the paper's profile with d = a^2/(2 R h0); eq. (7)'s solvers agree."""
    a, h0 = 1.0, 0.25
    R = a * a / (2.0 * h0 * d)
    Cz, err = spheres.normal_compliance_with_error(ratio, NU, 1.0, R=R, a=a, h0=h0, gap="parabolic")
    assert float(Cz) == pytest.approx(float(normal.compliance(ratio, NU, 1.0, h0=h0, d=d, a=a)), rel=1e-12)
    assert err < 1e-9
    Cx = spheres.tangential_compliance(ratio, NU, 1.0, R=R, a=a, h0=h0, gap="parabolic")
    assert float(Cx) == pytest.approx(float(tangential.compliance(ratio, NU, 1.0, h0=h0, d=d, a=a)), rel=1e-11)


def test_film_thinning_connects_linearly_to_touching():
    """C(h0) -> C(0) as h0 -> 0 with a difference linear in h0 (dC/dh0 finite)."""
    R, a, E1, E2 = 1.0, 0.3, 50.0, 1.0
    C0 = spheres.normal_compliance(E1, NU, E2, R=R, a=a, h0=0.0)
    T0 = spheres.tangential_compliance(E1, NU, E2, R=R, a=a, h0=0.0)
    h0 = np.array([1e-5, 1e-6, 1e-7])
    dn = spheres.normal_compliance(E1, NU, E2, R=R, a=a, h0=h0) / C0 - 1.0
    dt = spheres.tangential_compliance(E1, NU, E2, R=R, a=a, h0=h0) / T0 - 1.0
    for dev in (dn, dt):
        assert (dev > 0).all()
        ratios = dev[:-1] / dev[1:]
        assert abs(ratios[1] - 10.0) < abs(ratios[0] - 10.0) < 0.1


def test_rigid_bond_and_rigid_particle_limits():
    R, a = 1.0, 0.2
    # binder infinitely stiff: the rigid bonded punch C2z, C2x, for any gap, deviation ~ E1/E2
    for ratio in (1e-3, 1e-5):
        Cz = spheres.normal_compliance(ratio, NU, 1.0, R=R, a=a, h0=0.0)
        Cx = spheres.tangential_compliance(ratio, NU, 1.0, R=R, a=a, h0=0.0)
        assert float(Cz / cf.particle_compliance_normal(ratio, NU, a)) - 1 == pytest.approx(0.0, abs=30 * ratio)
        assert float(Cx / cf.particle_compliance_tangential(ratio, NU, a)) - 1 == pytest.approx(0.0, abs=30 * ratio)
    # particle infinitely stiff (h0 > 0): the sphere gap's binder term ∫ r dr/h in closed form
    h0 = 0.01
    C1 = spheres.rigid_particle_compliance(1.0, R, a, h0)
    prev = np.inf
    for ratio in (1e3, 1e5, 1e7):
        dev = abs(float(spheres.normal_compliance(ratio, NU, 1.0, R=R, a=a, h0=h0) / C1) - 1.0)
        assert dev < prev
        prev = dev
    assert prev < 1e-4
    # the closed form extends eq. (20): parabolic C1 = h0 d/(pi a^2 E2 ln(1 + d))
    d = float(spheres.shape_parameter(R, a, h0))
    assert float(spheres.rigid_particle_compliance(2.0, R, a, h0, "parabolic")) == pytest.approx(
        h0 * d / (np.pi * a * a * 2.0 * np.log1p(d)), rel=1e-14)
    assert float(spheres.rigid_particle_compliance(1.0, R, a, 0.0)) == 0.0


def test_touching_pressure_is_bounded_with_an_axis_layer():
    """h0 = 0: q is bounded and even at the axis; q(0)/lam and lam Q - ln(lam) tend to constants."""
    R, a = 1.0, 0.5
    q0, excess = [], []
    for lam in (1e2, 1e3, 1e4):
        E1 = lam * 2 * R * (1 - NU**2) / (np.pi * a)  # lam = pi E1 a/(2 R (1 - nu^2) E2), E2 = 1
        sol = spheres.solve_normal(E1, NU, 1.0, R=R, a=a, h0=0.0, gap="parabolic")
        assert sol.converged
        q_axis = sol.interpolate(np.array([0.0, 1e-3 / lam]))[0]
        assert np.isfinite(q_axis).all() and q_axis[1] == pytest.approx(q_axis[0], rel=1e-5)
        q0.append(q_axis[0] / lam)
        Q = (1 - NU**2) / (2 * np.pi**2 * a * E1 * sol.compliance)
        excess.append(lam * Q - np.log(lam))
    assert abs(q0[2] - q0[1]) < 0.2 * abs(q0[1] - q0[0])
    assert abs(excess[2] - excess[1]) < abs(excess[1] - excess[0])


@pytest.mark.parametrize("alpha,lam", [(0.1, 1.0), (0.3, 0.3)])
def test_second_method_agrees(alpha, lam):
    nu = 0.064
    G1 = 45.0
    E1 = 2 * G1 * (1 + nu)
    E2, G2 = lam * np.pi * E1 / (2 * (1 - nu**2)), lam * np.pi * G1
    for gap in spheres.GAPS:
        Cz = spheres.normal_compliance(E1, nu, E2, R=1.0, a=alpha, h0=0.0, gap=gap)
        assert Cz / spheres_check.normal_compliance_generic(E1, nu, E2, 1.0, alpha, 0.0, gap) - 1 == pytest.approx(
            0.0, abs=1e-8)
        Cx = spheres.tangential_compliance(G1, nu, G2, R=1.0, a=alpha, h0=0.0, gap=gap)
        assert Cx / spheres_check.tangential_compliance_generic(G1, nu, G2, 1.0, alpha, 0.0, gap) - 1 == (
            pytest.approx(0.0, abs=1e-12))


@pytest.mark.slow
def test_second_method_agrees_finely():
    """The generic quadrature Nyström at 16 levels, order 12 (about 40 s of assembly)."""
    E1, E2 = 95.8, 0.02 * np.pi * 95.8 / 2
    Cz = spheres.normal_compliance(E1, 0.0, E2, R=1.0, a=0.02, h0=0.0)
    assert Cz / spheres_check.normal_compliance_generic(E1, 0.0, E2, 1.0, 0.02, 0.0, levels=16, order=12) - 1 == (
        pytest.approx(0.0, abs=1e-11))


@pytest.mark.parametrize("case", [(0.6, 0.01, 0.0), (0.02, 10.0, 0.0), (0.3, 0.1, 0.09 / 2e8)])
def test_default_resolution_converged(case):
    """Against a much finer reference: the error is far below 1e-8 and below its estimate."""
    alpha, lam, h0 = case
    E1, E2 = 1.0, lam * np.pi / 2
    fine = {"axis_levels": 24, "rim_levels": 26, "order": 12}
    ref = spheres.solve_normal(E1, 0.0, E2, R=1.0, a=alpha, h0=h0, resolution=fine, check=False).compliance
    sol = spheres.solve_normal(E1, 0.0, E2, R=1.0, a=alpha, h0=h0)
    assert abs(sol.compliance / ref - 1) < min(1e-10, sol.error_estimate + 1e-15)
    ref_t = spheres.solve_tangential(1.0, NU, lam * np.pi, R=1.0, a=alpha, h0=h0, resolution=fine,
                                     check=False).compliance
    sol_t = spheres.solve_tangential(1.0, NU, lam * np.pi, R=1.0, a=alpha, h0=h0)
    assert abs(sol_t.compliance / ref_t - 1) < min(1e-10, sol_t.error_estimate + 1e-15)


def test_broadcast_and_warning():
    C = spheres.normal_compliance(50.0, NU, 1.0, R=1.0, a=0.3, h0=np.array([0.0, 1e-3]))
    assert C.shape == (2,) and C[0] < C[1]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        spheres.solve_normal(1e-6, NU, 1.0, R=1.0, a=0.02, h0=0.0, resolution={"axis_levels": 3, "rim_levels": 3,
                                                                               "order": 4})
    assert any(issubclass(w.category, normal.ToleranceWarning) for w in caught)


BAD = [
    (spheres.normal_compliance, dict(a=1.5), ["a=1.5", "allowed: 0 < a <= R = 1.0"]),
    (spheres.normal_compliance, dict(h0=-0.1), ["h0=", "-0.1", "allowed: h0 >= 0"]),
    (spheres.normal_compliance, dict(gap="cone"), ["gap='cone'", "allowed: 'sphere', 'parabolic'"]),
    (spheres.normal_compliance, dict(nu1=0.5), ["nu1=", "0.5", "allowed: nu1 in (-1.0, 0.5)"]),
    (spheres.normal_compliance, dict(E1=0.0), ["E1=", "0.0", "allowed: E1 > 0"]),
    (spheres.normal_compliance, dict(R=np.nan), ["R=", "nan", "allowed: finite reals"]),
    (spheres.tangential_compliance, dict(E1=-1.0), ["G1=", "-1.0", "allowed: G1 > 0"]),
    (spheres.tangential_compliance, dict(E2=np.inf), ["G2=", "inf", "allowed: finite reals"]),
    (spheres.tangential_compliance, dict(a=np.ones(2), h0=np.zeros(3)), ["a(2,)", "h0(3,)", "do not broadcast"]),
]


@pytest.mark.parametrize("func,change,fragments", BAD, ids=[f"bad{i}" for i in range(len(BAD))])
def test_bad_input_names_value_and_range(func, change, fragments):
    args = dict(E1=50.0, nu1=NU, E2=1.0, R=1.0, a=0.3, h0=0.0, gap="sphere") | change
    with pytest.raises(ValueError) as err:
        func(*(args[k] for k in ("E1", "nu1", "E2")), R=args["R"], a=args["a"], h0=args["h0"], gap=args["gap"])
    for frag in fragments:
        assert frag in str(err.value), (frag, str(err.value))


@pytest.mark.parametrize("options,fragments", [
    ({"levels": 3}, ["resolution=['levels']", "allowed keys"]),
    ({"order": 1}, ["order=1", "allowed: an integer in [2, 30]"]),
    ({"grading": 0.9}, ["grading=0.9", "allowed: grading in [0.05, 0.7]"]),
    ({"tol": 0.0}, ["tol=", "0.0", "allowed: tol > 0"]),
])
def test_bad_resolution(options, fragments):
    with pytest.raises(ValueError) as err:
        spheres.solve_normal(50.0, NU, 1.0, R=1.0, a=0.3, resolution=options)
    for frag in fragments:
        assert frag in str(err.value), (frag, str(err.value))


def test_the_reduced_face_serves_the_sphere_solvers():
    from bindercontact import reduced

    assert reduced.sphere_normal_compliance(70.0, 0.2, 2.0, R=1.0, a=0.3) == \
        spheres.normal_compliance(70.0, 0.2, 2.0, R=1.0, a=0.3)
    assert reduced.sphere_tangential_compliance(29.0, 0.2, 0.8, R=1.0, a=0.3, h0=0.01, gap="parabolic") == \
        spheres.tangential_compliance(29.0, 0.2, 0.8, R=1.0, a=0.3, h0=0.01, gap="parabolic")
