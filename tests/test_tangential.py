"""The tangential-compliance solvers: exact limits, identities, independent solves, convergence."""

import warnings

import mpmath as mp
import numpy as np
import pytest

from bindercontact import cerruti, kernels
from bindercontact import closed_form as cf
from bindercontact.quadrature import gauss_legendre, graded_rule
from bindercontact.reduced import tangential as T

MODELS = ("vector", "scalar")
KEY = T.make_resolution().mesh_key


# ----------------------------------------------------- product integration ---
def _W_mp(mu, nu, r, rho):
    """Weber–Schafheitlin W_{mu,nu} in mpmath (DLMF 10.22.56), for the reference integrals."""
    r, rho = mp.mpf(r), mp.mpf(rho)
    big, small, mb, ms = (r, rho, mu, nu) if rho < r else (rho, r, nu, mu)
    k = small / big
    z = k * k
    if z >= 1 - mp.mpf(10) ** (2 - mp.mp.dps):  # the integrable log point itself
        return mp.mpf(0)
    a, b = mp.mpf(mb + ms + 1) / 2, mp.mpf(ms - mb + 1) / 2
    return k**ms / big * mp.gamma(a) / (mp.gamma(mp.mpf(mb - ms + 1) / 2) * mp.gamma(ms + 1)) \
        * mp.hyp2f1(a, b, ms + 1, z)


@pytest.mark.parametrize("kind,m,case", [("T", 0, "own"), ("L", 2, "rim-neighbour"),
                                         ("T", -2, "near-edge"), ("L", 0, "first-panel")])
def test_operator_entries_against_mpmath(kind, m, case):
    """Product-integration weights (1/2pi) ∫_panel K(x_i, rho) rho l_k(rho) drho to ~1e-14."""
    mesh = T.make_mesh(*KEY)
    p, n, E = mesh.order, mesh.size, mesh.edges.size
    i, P, k = {"own": (5 * p + 3, 5, 7), "rim-neighbour": (n - p, E - 3, 0),
               "near-edge": (5 * p + p - 1, 6, 11), "first-panel": (0, 0, 0)}[case]
    x0 = gauss_legendre(p)[0]
    mp.mp.dps = 20
    a, b = mp.mpf(mesh.edges[P]), mp.mpf(mesh.edges[P + 1])
    Pi = mesh.panel[i]
    xi = mp.mpf(mesh.edges[Pi]) + (mp.mpf(mesh.edges[Pi + 1]) - mp.mpf(mesh.edges[Pi])) * mp.mpf(x0[i % p])

    def basis(t):
        out = mp.mpf(1)
        for j in range(p):
            if j != k:
                out *= (t - mp.mpf(x0[j])) / (mp.mpf(x0[k]) - mp.mpf(x0[j]))
        return out

    orders = (abs(m), abs(m)) if kind == "L" else (abs(m + 2), abs(m))
    f = lambda rho: 2 * mp.pi * _W_mp(*orders, xi, rho) * rho * basis((rho - a) / (b - a))  # noqa: E731
    ref = mp.quad(f, [a, xi, b] if a < xi < b else [a, b]) / (2 * mp.pi)
    got = T.operator_matrix(KEY, kind, m)[i, P * p + k]
    assert abs(got - float(ref)) <= 2e-14 * abs(float(ref))


def _polynomial_traction(x, y):
    """Q = S + D e^{2 i phi} with S = 1 - rho^2, D = 0.7 rho^2 (1 - rho^2): a polynomial in x, y."""
    r2 = x * x + y * y
    return (1 - r2) + 0.7 * (x + 1j * y) ** 2 * (1 - r2)


def _real_space_displacement(r, theta, nu, M=800, n=8):
    """u_x + i u_y of the polynomial traction by direct 2D quadrature of Johnson's surface tensor.

    Polar coordinates about the field point remove the 1/xi singularity; the radial
    integrand is a polynomial (Gauss exact) and the angular one analytic and periodic.
    """
    x0, y0 = r * np.cos(theta), r * np.sin(theta)
    beta = 2 * np.pi * np.arange(M) / M
    R = -(x0 * np.cos(beta) + y0 * np.sin(beta)) + np.sqrt(1 - (x0 * np.sin(beta) - y0 * np.cos(beta)) ** 2)
    t, w = gauss_legendre(n)
    s, ws = R[:, None] * t, R[:, None] * w
    Q = _polynomial_traction(x0 + s * np.cos(beta)[:, None], y0 + s * np.sin(beta)[:, None])
    ux, uy = cerruti.surface_displacement(-np.cos(beta)[:, None], -np.sin(beta)[:, None], Q.real, Q.imag, 1.0, nu)
    return ((ux + 1j * uy) * ws).sum() * 2 * np.pi / M


def test_mode_operators_reproduce_real_space_cerruti():
    """The two-mode reduction with the four ring kernels = Johnson's tensor in real space."""
    nu = 0.3
    mesh = T.make_mesh(*KEY)
    x = mesh.nodes
    S, D = 1 - x**2, 0.7 * x**2 * (1 - x**2)
    A = {key: T.operator_matrix(KEY, *key) for key in [("L", 0), ("L", 2), ("T", 0), ("T", -2)]}
    U0 = (1 - nu / 2) * A["L", 0] @ S + (nu / 2) * A["T", -2] @ D
    U2 = (1 - nu / 2) * A["L", 2] @ D + (nu / 2) * A["T", 0] @ S
    for i in (0, 30, 100, 150):
        for theta in (0.0, np.pi / 4, 1.0):  # three angles: the closure on two modes
            u = _real_space_displacement(x[i], theta, nu)
            assert abs(u - (U0[i] + U2[i] * np.exp(2j * theta))) < 5e-15 * abs(u)


def test_operators_are_reciprocal():
    """Betti: ∫ D (T_0 * S) rho = ∫ S (T_-2 * D) rho and ∫ g (L_m * f) rho symmetric."""
    mesh = T.make_mesh(*KEY)
    x, wx = mesh.nodes, mesh.weights * mesh.nodes
    f, g = np.cos(2 * x) * (1 - x**2), x**2 * np.exp(x)
    A = lambda kind, m: T.operator_matrix(KEY, kind, m)  # noqa: E731
    assert wx @ (g * (A("T", 0) @ f)) == pytest.approx(wx @ (f * (A("T", -2) @ g)), rel=1e-13)
    for m in (0, 2, 4):
        assert wx @ (g * (A("L", m) @ f)) == pytest.approx(wx @ (f * (A("L", m) @ g)), rel=1e-13)


# ------------------------------------------------------ independent solver ---
def _axisymmetric_compliance(kappa, d, levels=14, ratio=0.3, order=10):
    """a G1 C of kappa (1 + d x^2) s + (1/2pi) ∫ L0 s rho drho = 1, P = 2 pi ∫ s x dx.

    An independent Nyström solve: the Boussinesq kernel of ``kernels`` (elliptic K),
    another mesh, and product weights from composite Gauss rules graded toward the
    (near-)singular point (``quadrature.graded_rule``) instead of tanh-sinh.
    """
    edges = np.concatenate([[0.0, 0.35], 1 - 0.65 * ratio ** np.arange(1, levels + 1), [1.0]])
    g, gw = gauss_legendre(order)
    lo, h = edges[:-1], np.diff(edges)
    x, wx = (lo[:, None] + h[:, None] * g).ravel(), (h[:, None] * gw).ravel()
    P_of, t_of = np.repeat(np.arange(lo.size), order), np.tile(g, lo.size)

    def lagrange(t):
        L = np.ones(t.shape + (order,))
        for k in range(order):
            for j in range(order):
                if j != k:
                    L[..., k] *= (t - g[j]) / (g[k] - g[j])
        return L

    sep = (lo[P_of][:, None] - lo[P_of][None, :]) + (h[P_of] * t_of)[:, None] - (h[P_of] * t_of)[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        A = kernels.ring_kernel(x[:, None], x[None, :], sep) * (x * wx)[None, :]
    tq, wq = graded_rule(1.0, 40, 12)
    for i in range(x.size):
        for P in range(lo.size):
            a, b = edges[P], edges[P + 1]
            if max(a - x[i], x[i] - b, 0.0) >= h[P]:
                continue
            own = (lo[P_of[i]] - a) + h[P_of[i]] * t_of[i]  # x_i - a
            tc, off = (t_of[i], 0.0) if P == P_of[i] else ((0.0, own) if x[i] < a else (1.0, own - h[P]))
            val = np.zeros(order)
            for side, length in ((-1, tc), (1, 1 - tc)):
                if length > 0:
                    tau = tc + side * length * tq
                    rho = a + h[P] * tau
                    K = kernels.ring_kernel(x[i], rho, off - side * h[P] * length * tq)
                    val += (K * rho * h[P] * length * wq) @ lagrange(tau)
            A[i, P * order:(P + 1) * order] = val
    s = np.linalg.solve(np.diag(kappa * (1 + d * x**2)) + A / (2 * np.pi), np.ones(x.size))
    return 1.0 / (2 * np.pi * np.dot(wx * x, s))


@pytest.mark.parametrize("kappa,d", [(0.01, 0.0), (0.25, 0.7)])
def test_nu_zero_matches_an_independent_axisymmetric_solve(kappa, d):
    """nu1 = 0: both models reduce to a Boussinesq-type problem with 1/(2 pi G1)."""
    ref = _axisymmetric_compliance(kappa, d)
    for model in MODELS:
        G1C = kappa * T.compliance(kappa, 0.0, 1.0, h0=1.0, d=d, model=model, a=1.0)  # G1 = kappa, a = h0 = G2 = 1
        assert G1C == pytest.approx(ref, rel=1e-10)


def test_models_coincide_at_nu_zero():
    v = T.solve(0.3, 0.0, 1.0, h0=0.25, d=0.5, model="vector", a=1.0)
    s = T.solve(0.3, 0.0, 1.0, h0=0.25, d=0.5, model="scalar", a=1.0)
    assert v.compliance == pytest.approx(s.compliance, rel=1e-14)
    assert np.abs(v.traction[1]).max() == 0.0
    assert np.abs(s.traction[1:]).max() == 0.0


# --------------------------------------------------------------- limits ------
@pytest.mark.parametrize("model", MODELS)
def test_rigid_binder_limit_is_mindlin(model):
    """G2 -> inf: C -> C2x = (2 - nu1)/(8 a G1) and q -> q2 of eq. (23) (deviation ~ kappa ln kappa)."""
    nu, d, h0 = 0.3, 0.5, 0.25
    ratios = np.array([1e-3, 1e-4, 1e-5])
    r = np.array([0.0, 0.5, 0.9])
    dev_C, dev_q = [], []
    for ratio in ratios:
        sol = T.solve(ratio, nu, 1.0, h0=h0, d=d, model=model, a=1.0)
        dev_C.append(sol.compliance / ((2 - nu) / (8 * ratio)) - 1)
        q2 = 1 / (2 * np.pi * np.sqrt(1 - r**2))
        dev_q.append(np.abs(sol.modal_traction(r)[0] / q2 - 1).max())
        assert sol.diagnostics.converged
    dev_C, dev_q = np.array(dev_C), np.array(dev_q)
    assert (dev_C > 0).all()  # the binder only adds compliance
    assert (dev_C[1:] / dev_C[:-1] < 0.2).all() and dev_C[-1] < 3e-5
    assert (dev_q[1:] / dev_q[:-1] < 0.2).all() and dev_q[-1] < 2e-4


@pytest.mark.parametrize("model", MODELS)
def test_rigid_particle_limit(model):
    """G1 -> inf: C -> C1x = h0/(pi a^2 G2 X) and q -> q1 = P h0/(pi a^2 h X), theta-independent."""
    nu, d, h0 = 0.3, 0.5, 0.25
    C1 = h0 / (np.pi * cf.X(d))
    r = np.linspace(0, 1, 7)
    q1 = h0 / (np.pi * h0 * (1 + d * r**2) * cf.X(d))
    devs = []
    for ratio in (1e3, 1e4, 1e5):
        sol = T.solve(ratio, nu, 1.0, h0=h0, d=d, model=model, a=1.0)
        modes = sol.modal_traction(r)
        devs.append((sol.compliance / C1 - 1, np.abs(modes[0] / q1 - 1).max(), np.abs(modes[1:]).max() / q1.max()))
    devs = np.array(devs)
    assert (devs[:, 0] > 0).all()
    np.testing.assert_allclose(devs[1:] / devs[:-1], 0.1, rtol=2e-3)  # all three fall like 1/kappa
    assert devs[-1, 0] < 3e-5


# ---------------------------------------------------------- convergence ------
def test_hardest_target_point_converges_and_the_estimate_is_honest():
    """kappa = 1e-5 (G1/G2 = 1e-3, h0 = 0.01 a), d = 0.9, nu1 = 0.45: both models."""
    args = (1e-3, 0.45, 1.0)
    joint = dict(h0=0.01, d=0.9, a=1.0)
    ref = {}
    for model in MODELS:
        ref[model] = T.solve(*args, **joint, model=model, check=False, levels=26, order=14, modes=6).compliance
        sol = T.solve(*args, **joint, model=model)
        err = abs(sol.compliance / ref[model] - 1)
        assert sol.diagnostics.converged and err < 1e-10
        assert sol.diagnostics.error_estimate >= err  # the estimate bounds the error
    errs = [abs(T.solve(*args, **joint, check=False, levels=L, order=10).compliance / ref["vector"] - 1)
            for L in (8, 12, 16)]
    assert errs[0] > 30 * errs[1] > 900 * errs[2]  # exponential in the number of graded levels


def test_scalar_modes_converge_geometrically():
    """The scalar problem couples cos(2n theta) to n +- 1 without end; truncation converges fast."""
    Cs = np.array([T.solve(1.0, 0.49, 1.0, h0=0.25, d=0.5, model="scalar", check=False, modes=n, a=1.0).compliance
                   for n in range(1, 6)])
    steps = np.abs(np.diff(Cs))
    assert steps[1] < 1e-3 * steps[0] and steps[2] < 1e-3 * steps[1]
    assert steps[3] < 1e-15 * Cs[-1]  # converged to rounding with 4 modes
    sol = T.solve(1.0, 0.49, 1.0, h0=0.25, d=0.5, model="scalar", modes=5, a=1.0)
    amp = np.abs(sol.traction).max(axis=1)
    assert (amp[1:] < 0.1 * amp[:-1]).all()


# ------------------------------------------------------------- interface -----
def test_tolerance_warning_and_unchecked_solve():
    with pytest.warns(T.ToleranceWarning, match="error estimate"):
        sol = T.solve(1e-3, 0.3, 1.0, h0=0.01, d=0.5, levels=4, order=5, tol=1e-12, a=1.0)
    assert sol.diagnostics.converged is False and sol.diagnostics.error_estimate > 1e-12
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sol = T.solve(1e-3, 0.3, 1.0, h0=0.01, d=0.5, levels=4, order=5, check=False, a=1.0)
    assert sol.diagnostics.converged is None and np.isnan(sol.diagnostics.error_estimate)
    assert sol.diagnostics.condition_number > 1


@pytest.mark.parametrize("kwargs,name", [
    ({"G1": -1.0}, "G1"), ({"G2": 0.0}, "G2"), ({"nu1": 0.5}, "nu1"), ({"d": 1.0}, "d"),
    ({"h0": np.inf}, "h0"), ({"a": -2.0}, "a"), ({"model": "tensor"}, "model"),
    ({"levels": 0}, "levels"), ({"order": 2.5}, "order"), ({"grading": 1.0}, "grading"),
    ({"modes": 0}, "modes"), ({"tol": 0.0}, "tol"), ({"panels": 3}, "panels"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    args = {"G1": 1.0, "nu1": 0.2, "G2": 1.0, "h0": 0.25, "d": 0.5, "a": 1.0, **kwargs}
    with pytest.raises(ValueError, match=name):
        T.compliance(**args)


def test_solve_takes_scalars_and_compliance_broadcasts():
    with pytest.raises(ValueError, match="scalar"):
        T.solve([1.0, 2.0], 0.2, 1.0, h0=0.25, d=0.5, a=1.0)
    C = T.compliance(np.array([0.1, 1.0, 10.0])[:, None], 0.2, 1.0, h0=0.25, d=np.array([0.0, 0.5]), a=1.0)
    assert C.shape == (3, 2)
    assert C[1, 1] == pytest.approx(float(T.compliance(1.0, 0.2, 1.0, h0=0.25, d=0.5, a=1.0)), rel=1e-15)


def test_dimensional_scaling_is_exact():
    """C(lambda a, lambda h0) = C/lambda and C(mu G1, mu G2) = C/mu: one dimensionless kappa."""
    C = float(T.compliance(2.0, 0.3, 1.0, h0=0.25, d=0.5, a=1.0))
    assert float(T.compliance(2.0, 0.3, 1.0, h0=0.75, d=0.5, a=3.0)) == pytest.approx(C / 3, rel=1e-14)
    assert float(T.compliance(8.0, 0.3, 4.0, h0=0.25, d=0.5, a=1.0)) == pytest.approx(C / 4, rel=1e-14)


def test_traction_field_carries_the_force():
    """∫∫ q_x dA = 1 and ∫∫ q_y dA = 0 per unit P_x; vector traction q_x + i q_y = S + D e^{2 i theta}."""
    for model in MODELS:
        sol = T.solve(1.0, 0.4, 1.0, h0=0.25, d=0.5, model=model, a=1.0)
        theta = 2 * np.pi * np.arange(16) / 16
        qx, qy = sol.traction_xy(sol.r[:, None], theta[None, :])
        fx = np.sum(sol.weights * sol.r * qx.mean(axis=1)) * 2 * np.pi
        fy = np.sum(sol.weights * sol.r * qy.mean(axis=1)) * 2 * np.pi
        assert fx == pytest.approx(1.0, rel=1e-13) and abs(fy) < 1e-14
        np.testing.assert_allclose(sol.modal_traction(sol.r), sol.traction, rtol=1e-12, atol=1e-14)


@pytest.mark.slow
def test_target_range_accuracy():
    """G1/G2 in [1e-3, 1e3], h0/a in [0.01, 1], d in [0, 0.9], nu1 in [0, 0.49]: error < 1e-10 and bounded
    by the estimate, against a finer reference (both models, 252 points each)."""
    import itertools

    for model in MODELS:
        for R, h0, d, nu in itertools.product([1e-3, 1e-2, 1e-1, 1, 10, 1e2, 1e3], [0.01, 0.1, 0.25, 1.0],
                                              [0.0, 0.5, 0.9], [0.0, 0.25, 0.49]):
            ref = T.solve(R, nu, 1.0, h0=h0, d=d, model=model, check=False, levels=26, order=14, modes=6,
                          a=1.0).compliance
            sol = T.solve(R, nu, 1.0, h0=h0, d=d, model=model, a=1.0)
            err = abs(sol.compliance / ref - 1)
            assert err < 1e-10 and sol.diagnostics.converged
            assert err <= max(sol.diagnostics.error_estimate, 1e-14)
