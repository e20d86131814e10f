"""The normal-compliance solvers against exact results, independent methods and each other."""

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import IntegrationWarning, quad
from scipy.special import ellipe

from bindercontact import closed_form as cf
from bindercontact.kernels import ring_kernel
from bindercontact.reduced import normal as nm

# A reference resolution different from the default pair in every parameter
# (more levels, higher order, a split interior panel): errors of the default are
# measured against it.
REF = dict(levels=16, order=16, grading=0.5, coarse=2)


def ref_moment(eps, d):
    return nm.load_moment(nm.accurate_operator(**REF), eps, d)


def punch_density(op):
    """(1 - x^2)^(-1/2) at the nodes, from the exact edge variable s = sqrt(1 - x)."""
    return 1.0 / (op.coordinate * np.sqrt(1.0 + op.x))


# ----------------------------------------------------------- exact identities --
@pytest.mark.parametrize("res", [dict(), dict(levels=6, order=8), dict(levels=14, order=14, coarse=2)])
def test_operator_maps_uniform_pressure_to_4E(res):
    """p = 1 on the unit disk gives the displacement 4 E(x) (modulus x): exact in the basis."""
    op = nm.operator("accurate", **res)
    np.testing.assert_allclose(op.matrix.sum(axis=1), 4.0 * ellipe(op.x**2), rtol=2e-15, atol=0)


def test_operator_maps_punch_pressure_to_pi_squared():
    """(1 - rho^2)^(-1/2) gives the uniform displacement pi^2 at every node.

    Sharp: the density is infinite at the rim; the s = sqrt(1 - x) basis carries it
    exactly and the product weights must integrate the log singularity at every node.
    """
    op = nm.accurate_operator(10, 14, 0.5, 2)
    np.testing.assert_allclose(op.matrix @ punch_density(op), np.pi**2, rtol=2e-15, atol=0)


def test_plain_gauss_on_the_log_singularity_is_first_order():
    """The Appendix A rule on p = 1: error ~ 1/(N M^2), nowhere near machine precision."""
    def err(N, M):
        op = nm.paper_operator(N, M, "exact")
        return np.max(np.abs(op.matrix.sum(axis=1) / (4.0 * ellipe(op.x**2)) - 1.0))

    rate_N = np.log2(err(20, 4) / err(80, 4)) / 2
    rate_M = np.log2(err(40, 2) / err(40, 8)) / 2
    assert 0.85 < rate_N < 1.15
    assert 1.7 < rate_M < 2.1
    assert err(160, 8) > 1e-5


def test_moments_are_exact():
    op = nm.accurate_operator()
    assert abs(op.moment.sum() - 0.5) < 1e-15  # ∫ x dx
    assert abs(op.moment @ punch_density(op) - 1.0) < 1e-15  # ∫ x (1-x^2)^(-1/2) dx
    # ∫ x (K 1)(x) dx = ∫ 4 x E(x) dx = 8/3
    assert abs(op.moment @ op.matrix.sum(axis=1) - 8.0 / 3.0) < 2e-15
    for N in (3, 10):
        np.testing.assert_allclose(nm.hat_moments(N).sum(), 0.5, rtol=1e-15)
        x = np.arange(N + 1) / N
        np.testing.assert_allclose(nm.hat_moments(N) @ x, 1.0 / 3.0, rtol=1e-14)  # exact for linear q


# ---------------------------------------------------------------- the limits --
def test_rigid_binder_limit_eps_zero_is_the_punch():
    for res, tol in ((nm.accurate_resolutions()[0], 5e-13), (nm.accurate_resolutions()[1], 2e-15)):
        for d in (0.0, 0.5, 0.9):
            assert abs(nm.load_moment(nm.accurate_operator(**res), 0.0, d) * np.pi**2 - 1.0) < tol


@pytest.mark.parametrize("d", [0.0, 0.6])
def test_rigid_binder_limit_compliance_and_pressure(d):
    """E1/E2 -> 0: C -> C2z (24) and p -> p2 = Pz/(2 pi a)(a^2 - r^2)^(-1/2) (corrected 22)."""
    a, h0, nu1 = 2.0, 0.3, 0.25
    for ratio in (1e-7, 1e-9):
        sol = nm.solve(ratio, nu1, 1.0, h0=h0, d=d, a=a)
        eps = sol.epsilon
        C2 = (1 - nu1**2) / (2 * a * ratio)
        assert 0 < sol.C / C2 - 1.0 < 3.0 * eps
        p2 = sol.P_z / (2 * np.pi * a) / np.sqrt((a - sol.r) * (a + sol.r))
        inner = sol.r <= 0.9 * a
        assert np.max(np.abs(sol.p[inner] / p2[inner] - 1.0)) < 20.0 * eps


@pytest.mark.parametrize("d", [0.0, 0.3, 0.9])
def test_rigid_particle_limit_compliance_and_pressure(d):
    """E1/E2 -> inf: C -> C1z (20), p -> p1 = Pz h0/(pi a^2 h X) (17); correction O(1/eps)."""
    a, h0, nu1 = 1.5, 0.2, 0.1
    sol = nm.solve(1e7, nu1, 1.0, h0=h0, d=d, a=a)
    C1 = h0 / (np.pi * a**2 * cf.X(d))
    assert 0 < sol.C / C1 - 1.0 < 10.0 / sol.epsilon
    p1 = sol.P_z * h0 / (np.pi * a**2 * h0 * (1 + d * (sol.r / a) ** 2) * cf.X(d))
    assert np.max(np.abs(sol.p / p1 - 1.0)) < 10.0 / sol.epsilon


def test_large_eps_expansion_second_term():
    """Q = 1/(2 eps) - (8/3)/eps^2 + O(eps^-3) at d = 0 (the 8/3 = ∫ 4 x E(x) dx)."""
    for eps in (1e3, 1e4):
        Q = nm.load_moment(nm.accurate_operator(), eps, 0.0)
        c2 = (0.5 / eps - Q) * eps**2
        assert abs(c2 / (8.0 / 3.0) - 1.0) < 30.0 / eps


# ------------------------------------------------------ accuracy of accurate --
CORNERS = [(r, d, h, nu) for r in (1e-4, 1e4) for d in (0.0, 0.9) for h in (0.01, 1.0) for nu in (0.0, 0.4999)]


@pytest.mark.parametrize("ratio,d,h0,nu1", CORNERS + [(1.0, 0.45, 0.1, 0.25), (0.03, 0.2, 0.25, 0.2)])
def test_accurate_meets_1e10_over_the_required_range(ratio, d, h0, nu1):
    C, est, ok = nm.compliance_with_error(ratio, nu1, 1.0, h0=h0, d=d, a=1.0)
    eps = nm.binder_parameter(ratio, nu1, 1.0, h0, a=1.0)
    C_ref = (1 - nu1**2) / (2 * np.pi**2 * ratio * ref_moment(eps, d))
    assert abs(C / C_ref - 1.0) < 1e-12
    assert est < 1e-10 and bool(ok)


def test_accurate_meets_1e10_on_a_dense_grid_of_the_two_dimensionless_parameters():
    """All inputs enter through (eps, d); the required range maps to eps in [pi 1e-6, 4 pi 1e4/3]."""
    eps = np.logspace(np.log10(np.pi * 1e-6), np.log10(4 * np.pi * 1e4 / 3), 25)
    d = np.array([0.0, 0.3, 0.6, 0.9])[:, None]
    base, check = (nm.accurate_operator(**r) for r in nm.accurate_resolutions())
    ref = nm.load_moment(nm.accurate_operator(20, 18, 0.5, 2), eps, d)
    Q_check, Q_base = nm.load_moment(check, eps, d), nm.load_moment(base, eps, d)
    assert np.max(np.abs(Q_check / ref - 1.0)) < 1e-13  # the reported value
    assert np.max(np.abs(Q_base / Q_check - 1.0)) < 1e-11  # the estimate stays below tol


def test_accurate_converges_exponentially():
    eps, d = 0.8, 0.25
    Q_ref = ref_moment(eps, d)
    steps = np.arange(4, 11)
    err = np.array([abs(nm.load_moment(nm.accurate_operator(s, s), eps, d) / Q_ref - 1.0) for s in steps])
    decades_per_step = -np.polyfit(steps, np.log10(err), 1)[0]
    assert decades_per_step > 0.6
    assert err[-1] < 1e-12


def test_independent_nystrom_with_adaptive_quadrature_agrees():
    """Different basis (polynomials in x), panels, and singular integration (QUADPACK)."""
    eps, d = 100.0, 0.3
    Q_ref = ref_moment(eps, d)
    errs = [abs(nm.load_moment(nm.nystrom_quad_operator(s, s), eps, d) / Q_ref - 1.0) for s in (4, 6)]
    assert errs[1] < errs[0] / 10 and errs[1] < 1e-8


@pytest.mark.slow
def test_independent_nystrom_agrees_to_1e11():
    eps, d = 100.0, 0.3
    Q = nm.load_moment(nm.nystrom_quad_operator(10, 10), eps, d)
    assert abs(Q / ref_moment(eps, d) - 1.0) < 1e-11


@pytest.mark.parametrize("eps,d", [(0.01, 0.5), (2.0, 0.0)])
def test_solution_satisfies_the_continuous_equation(eps, d):
    """A posteriori: the interpolated density solves (7) at off-node points, the integral by quad.

    (The polynomial interpolant between nodes is less accurate than the nodal values;
    a split interior panel makes it accurate to roundoff.)
    """
    op = nm.accurate_operator(10, 14, 0.5, 2)
    q = nm.density(op, eps, d)
    breaks = np.sort(1.0 - op.edges**2)

    def residual(x):
        pts = np.unique(np.concatenate([breaks, [x]]))

        def f(y):
            return float(op.interpolate(q, y)) * y * float(ring_kernel(x, y))

        integral = sum(quad(f, lo, hi, epsabs=1e-15, epsrel=1e-14, limit=200)[0] for lo, hi in zip(pts[:-1], pts[1:]))
        return eps * (1 + d * x * x) * float(op.interpolate(q, x)) + integral - 1.0

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IntegrationWarning)  # quad at roundoff level
        for x in (0.05, 0.37, 0.81, 0.97, 0.9993):
            assert abs(residual(x)) < 1e-13


# ----------------------------------------------------------- paper's schemes --
def test_paper_exact_kernel_converges_at_order_between_one_and_two():
    """Linear collocation is O(h^2) on smooth p; Gauss points only near the log singularity
    leave an O(h) consistency error: the observed order must lie between."""
    eps, d = nm.binder_parameter(1.0, 0.2, 1.0, 0.25, a=1.0), 0.25
    Q_ref = ref_moment(eps, d)
    err = [nm.load_moment(nm.paper_operator(N, 4, "exact"), eps, d) / Q_ref - 1.0 for N in (40, 80, 160)]
    orders = np.log2(np.abs(np.array(err[:-1]) / np.array(err[1:])))
    assert np.all((orders > 1.0) & (orders < 2.0))


def test_paper_scheme_converges_to_the_Ia_bias():
    """With I_a the scheme converges (self-convergence order ~1) to a value 2-5 % off."""
    eps, d = nm.binder_parameter(1.0, 0.2, 1.0, 0.25, a=1.0), 0.25
    Q = [nm.load_moment(nm.paper_operator(N, 4, "approx"), eps, d) for N in (40, 80, 160)]
    order = np.log2(abs(Q[0] - Q[1]) / abs(Q[1] - Q[2]))
    assert 0.7 < order < 2.0
    bias = ref_moment(eps, d) / Q[-1] - 1.0  # C ∝ 1/Q
    assert 0.02 < bias < 0.05


def test_literal_pz_weights_are_first_order():
    args = (1.0, 0.2, 1.0)
    joint = dict(h0=0.25, d=0.25, a=1.0)
    dev = [nm.compliance(*args, **joint, method="paper", N=N, M=4, pz_rule="literal")
           / nm.compliance(*args, **joint, method="paper", N=N, M=4) - 1.0 for N in (20, 80)]
    assert dev[0] < 0 and dev[1] < 0
    assert 3.0 < dev[0] / dev[1] < 5.0


def test_trapezoid_and_exact_pz_rules_agree_to_second_order():
    args = (1.0, 0.2, 1.0)
    joint = dict(h0=0.25, d=0.25, a=1.0)
    dev = [abs(nm.compliance(*args, **joint, method="paper-exact-kernel", N=N, M=4, pz_rule="trapezoid")
               / nm.compliance(*args, **joint, method="paper-exact-kernel", N=N, M=4) - 1.0) for N in (20, 80)]
    assert 12.0 < dev[0] / dev[1] < 20.0


def test_appendix_a_matrix_switches():
    base = nm.appendix_a_matrix(8, 2, "exact")
    np.testing.assert_array_equal(base, nm.paper_operator(8, 2, "exact").matrix)
    assert not np.allclose(nm.appendix_a_matrix(8, 2, "exact", rho_factor=False), base)
    assert not np.allclose(nm.appendix_a_matrix(8, 2, "exact", delta_scale=0.5), base)


# ---------------------------------------------------------------------- API ---
def test_compliance_broadcasts_and_matches_solve():
    ratios = np.logspace(-2, 2, 5)
    d = np.array([[0.0], [0.5]])
    C = nm.compliance(ratios, 0.2, 1.0, h0=0.25, d=d, a=1.0)
    assert C.shape == (2, 5)
    sol = nm.solve(ratios[2], 0.2, 1.0, h0=0.25, d=0.5, a=1.0)
    assert sol.C == pytest.approx(C[1, 2], rel=1e-15)
    assert sol.P_z == pytest.approx(1.0 / sol.C, rel=1e-15)
    assert sol.converged and sol.error_estimate < 1e-10
    assert sol.condition_number > 1 and sol.wall_time > 0
    assert np.all(np.diff(sol.r) > 0) and sol.r.max() < 1.0
    assert set(sol.resolution) == {"levels", "order", "grading", "coarse"}


def test_pressure_integrates_to_the_resultant():
    sol = nm.solve(0.5, 0.3, 2.0, h0=0.1, d=0.4, a=3.0)
    op = nm.accurate_operator(**nm.accurate_resolutions()[1])
    scale = np.pi * 0.5 / ((1 - 0.3**2) * 3.0)
    q = nm.density(op, sol.epsilon, 0.4)
    assert 2 * np.pi * 9.0 * scale * (op.moment @ q) == pytest.approx(sol.P_z, rel=1e-14)
    assert np.sort(scale * q) == pytest.approx(np.sort(sol.p), rel=1e-14)


@given(
    ratio=st.floats(1e-3, 1e3), d=st.floats(0.0, 0.95), h0=st.floats(0.01, 1.0),
    nu1=st.floats(0.0, 0.49), lam=st.floats(0.1, 10.0),
)
@settings(max_examples=25, deadline=None)
def test_scaling_and_bounds(ratio, d, h0, nu1, lam):
    """C(lam E1, lam E2) = C/lam; C(lam a, lam h0) = C/lam; the bounds (31), (39) hold."""
    C = float(nm.compliance(ratio, nu1, 1.0, h0=h0, d=d, a=1.0))
    assert float(nm.compliance(lam * ratio, nu1, lam, h0=h0, d=d, a=1.0)) == pytest.approx(C / lam, rel=1e-12)
    assert float(nm.compliance(ratio, nu1, 1.0, h0=lam * h0, d=d, a=lam)) == pytest.approx(C / lam, rel=1e-12)
    assert cf.normal_compliance(ratio, nu1, 1.0, h0=h0, d=d, estimate="lower", a=1.0) <= C
    assert C <= cf.normal_compliance(ratio, nu1, 1.0, h0=h0, d=d, estimate="upper", a=1.0)


def test_operator_is_assembled_once_per_resolution():
    op = nm.operator("accurate", levels=5, order=6)
    assert nm.operator("accurate", levels=5.0, order=6) is op
    info = nm.accurate_operator.cache_info()
    nm.compliance(np.logspace(-1, 1, 4), 0.2, 1.0, h0=0.25, d=0.3, levels=5, order=6, tol=1e-6, a=1.0)
    assert nm.accurate_operator.cache_info().misses <= info.misses + 1  # only the check resolution


def test_tolerance_warning_and_strict():
    with pytest.warns(nm.ToleranceWarning, match="exceeds tol"):
        C, est, ok = nm.compliance_with_error(1.0, 0.2, 1.0, h0=0.25, d=0.25, levels=3, order=3, a=1.0)
    assert est > 1e-10 and not ok
    with pytest.raises(nm.ToleranceError):
        nm.compliance(1.0, 0.2, 1.0, h0=0.25, d=0.25, levels=3, order=3, strict=True, a=1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sol = nm.solve(1.0, 0.2, 1.0, h0=0.25, d=0.25, levels=3, order=3, tol=1e-3, a=1.0)
    assert sol.converged
    assert issubclass(nm.ToleranceWarning, UserWarning)


def test_paper_methods_report_self_convergence_without_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sol = nm.solve(1.0, 0.2, 1.0, h0=0.25, d=0.25, method="paper", N=20, M=2, a=1.0)
    assert not sol.converged and 1e-5 < sol.error_estimate < 1e-1
    assert sol.r[0] == 0.0 and sol.r[-1] == 1.0 and sol.p.size == 21


@pytest.mark.parametrize(
    "kwargs,match",
    [
        (dict(E1=-1.0), "E1"),
        (dict(E2=0.0), "E2"),
        (dict(h0=-0.1), "h0"),
        (dict(d=1.0), "d"),
        (dict(nu1=0.5), "nu1"),
        (dict(a=0.0), "a"),
        (dict(method="galerkin"), "method"),
        (dict(levels=0), "levels"),
        (dict(order=2.5), "order"),
        (dict(grading=1.5), "grading"),
        (dict(tol=-1.0), "tol"),
        (dict(N=10), "N"),
        (dict(method="paper", levels=3), "levels"),
        (dict(method="paper", pz_rule="simpson"), "pz_rule"),
        (dict(method="paper", M=0), "M"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, match):
    args = dict(E1=1.0, nu1=0.2, E2=1.0, h0=0.25, d=0.3, a=1.0) | kwargs
    with pytest.raises(ValueError, match=match):
        nm.compliance(**args)


def test_solve_rejects_arrays():
    with pytest.raises(ValueError, match="scalars"):
        nm.solve([1.0, 2.0], 0.2, 1.0, h0=0.25, d=0.3, a=1.0)


def test_interpolate_reproduces_nodal_values():
    for op in (nm.paper_operator(10, 2), nm.nystrom_quad_operator(2, 3)):
        q = np.cos(3 * op.x) + op.x**2
        np.testing.assert_allclose(op.interpolate(q, op.x), q, rtol=1e-14)
    op = nm.accurate_operator()
    q = np.cos(3 * op.x) + op.x**2
    np.testing.assert_allclose(op.interpolate(q, op.x, one_minus_x=op.coordinate**2), q, rtol=1e-14, atol=1e-15)
