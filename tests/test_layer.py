"""The edge-aware layer model: its half-space kernels, its limits, convergence and FEM."""

import numpy as np
import pytest
from scipy.integrate import quad

from bindercontact import closed_form as cf
from bindercontact import moduli
from bindercontact.fem import normal as fem
from bindercontact.layer import normal as layer
from bindercontact.layer import tangential as layer_tangential
from bindercontact.layer.halfspace import compliance_matrix, halfspace_parts, radial_kernel
from bindercontact.reduced import normal


# ------------------------------------------------------------ half-space ------
@pytest.mark.parametrize("r, rho", [(0.3, 0.7), (0.5, 0.52), (0.01, 0.9), (0.8, 0.8001), (0.2, 0.21)])
def test_radial_kernel_is_the_azimuthal_integral_of_cos_over_distance(r, rho):
    def f(t):
        return np.cos(t) / np.sqrt(r * r + rho * rho - 2 * r * rho * np.cos(t))

    exact = quad(f, 0.0, np.pi, limit=400, epsabs=1e-12, epsrel=1e-11)[0] * 2.0
    assert radial_kernel(r, rho) == pytest.approx(exact, rel=1e-8)


def _punch(nu1, bonded, res):
    """Rigid flat punch from the half-space's Galerkin compliance alone (E1 = 1, a = 1)."""
    B, c = layer._pairing(res)
    G = compliance_matrix(1.0, nu1, halfspace_parts(*res))
    n = (c.size + 1) // 2
    if not bonded:
        G, c = G[n - 1:, n - 1:], c[n - 1:]
    return 1.0 / (c @ np.linalg.solve(G, c))


@pytest.mark.parametrize("nu1", [0.0, 0.2, 0.4])
def test_halfspace_gives_the_frictionless_and_the_bonded_punch(nu1):
    res = layer._resolution({})
    assert _punch(nu1, False, res) == pytest.approx(float(fem.frictionless_punch_compliance(1.0, nu1, a=1.0)), rel=2e-5)
    assert _punch(nu1, True, res) == pytest.approx(float(fem.bonded_punch_compliance(1.0, nu1, a=1.0)), rel=2e-5)


# ------------------------------------------------------------ limits ----------
@pytest.mark.parametrize("modes", [0, 1, 4])
@pytest.mark.parametrize("h0", [0.02, 0.25])
def test_rigid_particle_with_nu2_zero_is_the_uniaxial_layer_exactly(modes, h0):
    # nu2 = 0, d = 0: u_z = -delta z/h, u_r = 0 is the exact solution and lies in the kinematics
    C = layer.normal_compliance(np.inf, 0.2, 1.0, 0.0, h0=h0, d=0.0, modes=modes, a=1.0)
    assert C == pytest.approx(float(cf.binder_compliance_normal(2.0, h0, 0.0, a=1.0)), rel=1e-10)


@pytest.mark.parametrize("nu1", [0.0, 0.2, 0.4])
def test_stiff_binder_gives_the_bonded_punch(nu1):
    C = layer.normal_compliance(1.0, nu1, 1e7, 0.3, h0=0.01, d=0.0, a=1.0)
    assert C == pytest.approx(float(fem.bonded_punch_compliance(1.0, nu1, a=1.0)), rel=1e-5)


def test_thin_binder_at_fixed_eps_tends_to_eq7():
    nu1, nu2 = 0.2, 0.3
    M2 = float(moduli.constrained_modulus(1.0, nu2))
    gaps = []
    for h0 in (1e-2, 1e-3, 1e-4):
        E1 = 0.3 * (1 - nu1**2) * M2 / (np.pi * h0)  # eps = 0.3
        C7 = normal.compliance(E1, nu1, M2, h0=h0, d=0.0, a=1.0)
        gaps.append(abs(layer.normal_compliance(E1, nu1, 1.0, nu2, h0=h0, d=0.0, a=1.0) / C7 - 1))
    assert gaps[2] < 5e-5 and gaps[0] / gaps[1] > 8 and gaps[1] / gaps[2] > 8  # vanishes like h0


def test_units_scale_and_broadcast():
    C1 = layer.normal_compliance(3.0, 0.2, 1.0, 0.3, h0=0.1, d=0.5, a=1.0)
    C2 = layer.normal_compliance(3e9, 0.2, 1e9, 0.3, h0=0.1 * 2e-3, d=0.5, a=2e-3)
    assert C2 * 2e-3 * 1e9 == pytest.approx(float(C1), rel=1e-10)
    out = layer.normal_compliance([1.0, 3.0], 0.2, 1.0, [[0.1], [0.3]], h0=0.1, d=0.0, a=1.0)
    one = float(layer.normal_compliance(3.0, 0.2, 1.0, 0.1, h0=0.1, d=0.0, a=1.0))
    assert out.shape == (2, 2) and out[0, 1] == pytest.approx(one)


# ------------------------------------------------------------ convergence -----
@pytest.mark.parametrize("point", [(1.0, 0.45, 0.25, 0.0), (100.0, 0.45, 0.01, 0.9), (0.01, 0.3, 0.25, 0.5)])
def test_default_resolution_is_converged(point):
    ratio, nu2, h0, d = point
    E1 = ratio * float(moduli.constrained_modulus(1.0, nu2))
    C = layer.normal_compliance(E1, 0.2, 1.0, nu2, h0=h0, d=d, a=1.0)
    fine = layer.normal_compliance(E1, 0.2, 1.0, nu2, h0=h0, d=d, levels=12, ratio=0.3, coarse=3, order=6, quad=10,
                                   a=1.0)
    assert abs(C / fine - 1) < 3e-5


def test_compliance_rises_with_modes_and_the_estimate_is_their_difference():
    E1 = float(moduli.constrained_modulus(1.0, 0.45))
    C = [float(layer.normal_compliance(E1, 0.2, 1.0, 0.45, h0=0.2, d=0.5, modes=m, a=1.0)) for m in (0, 1, 2, 4, 6)]
    assert np.all(np.diff(C) > 0)
    C4, est = layer.normal_compliance_with_error(E1, 0.2, 1.0, 0.45, h0=0.2, d=0.5, a=1.0)
    assert float(C4) == C[3] and float(est) == pytest.approx(abs(C[3] - C[2]) / C[3])


# ------------------------------------------------------------ bad input -------
@pytest.mark.parametrize("kwargs, word", [
    ({"E1": -1.0}, "E1"), ({"E1": "x"}, "E1"), ({"nu1": 0.5}, "nu1"), ({"nu2": -1.0}, "nu2"),
    ({"G2": 0.0}, "G2"), ({"h0": 0.0}, "h0"), ({"d": 1.0}, "d"), ({"a": -2.0}, "a"),
    ({"modes": 1.5}, "modes"), ({"lens_modes": -1}, "lens_modes"), ({"levels": 0}, "levels"),
    ({"grading": 0.2}, "grading"),
])
def test_bad_input_names_the_parameter(kwargs, word):
    args = {"E1": 1.0, "nu1": 0.2, "G2": 1.0, "nu2": 0.3, "h0": 0.1, "d": 0.0, "a": 1.0} | kwargs
    with pytest.raises(ValueError, match=word):
        layer.normal_compliance(**args)


def test_estimate_needs_two_modes():
    with pytest.raises(ValueError, match="modes"):
        layer.normal_compliance_with_error(1.0, 0.2, 1.0, 0.3, h0=0.1, d=0.0, modes=1, a=1.0)


# ------------------------------------------------------------ against FEM -----
def test_rigid_particle_matches_fem_within_its_estimate():
    C, est = layer.normal_compliance_with_error(np.inf, 0.2, 1.0, 0.45, h0=0.2, d=0.0, a=1.0)
    C_fem = fem.normal_compliance(np.inf, 0.2, 1.0, 0.45, h0=0.2, d=0.0, a=1.0)
    assert -float(est) <= C / C_fem - 1 < 0  # Ritz: stiffer than elasticity, by less than the estimate


def test_joint_matches_fem_within_its_estimate():
    E1 = 10.0 * float(moduli.constrained_modulus(1.0, 0.45))
    C, est = layer.normal_compliance_with_error(E1, 0.2, 1.0, 0.45, h0=0.25, d=0.9, a=1.0)
    C_fem, fem_err = fem.normal_compliance_with_error(E1, 0.2, 1.0, 0.45, h0=0.25, d=0.9, a=1.0)
    assert abs(C / C_fem - 1) <= est + fem_err and abs(C / C_fem - 1) < 3e-3


@pytest.mark.slow
@pytest.mark.parametrize("point", [(0.01, 0.3, 0.1, 0.0, 0.2), (100.0, 0.45, 0.1, 0.0, 0.0), (1.0, 0.3, 0.1, 0.5, 0.4),
                                   (0.1, 0.2, 0.2, 0.9, 0.1), (1.0, 0.45, 0.25, 0.0, 0.3), (3.0, 0.0, 0.05, 0.3, 0.2)])
def test_joint_matches_fem_over_the_box(point):
    ratio, nu2, h0, d, nu1 = point
    E1 = ratio * float(moduli.constrained_modulus(1.0, nu2))
    C, est = layer.normal_compliance_with_error(E1, nu1, 1.0, nu2, h0=h0, d=d, a=1.0)
    C_fem, fem_err = fem.normal_compliance_with_error(E1, nu1, 1.0, nu2, h0=h0, d=d, a=1.0)
    assert abs(C / C_fem - 1) <= est + fem_err and abs(C / C_fem - 1) < 3e-3


@pytest.mark.parametrize("solver", [layer.normal_compliance_with_error,
                                    layer_tangential.tangential_compliance_with_error])
@pytest.mark.parametrize("d", [1e-300, 1e-14, 1e-12, 1e-10, 1e-8])
def test_a_vanishing_lens_tends_continuously_to_the_flat_joint(solver, d):
    """The lens's stiffness grows as 1/(h0 d): written in the jump across the lens the system
    stays well conditioned, so C(d) -> C(0) with C(d)/C(0) - 1 = O(d) (measured slope 0.4-0.5
    at h0 = 0.1 a, E1 = 117 G2) and the mode estimate does not move (the formulation in the
    surface displacement failed at d = 1e-12 and lost digits at 1e-10). Round-off: 1e-11."""
    args = (70e9, 0.2, 6e8, 0.3, 1e-4)
    C0, e0 = solver(*args[:4], h0=args[4], d=0.0, a=1e-3)
    C, e = solver(*args[:4], h0=args[4], d=d, a=1e-3)
    assert abs(C / C0 - 1.0) <= d + 1e-11
    assert abs(e - e0) <= 1e-9
