"""The interpolated exact laws: against the solvers, the limits, the table's provenance, the API."""

import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bindercontact import chebyshev
from bindercontact import closed_form as cf
from bindercontact.fastlaw import corrected as co
from bindercontact.fastlaw import interpolated as ip
from bindercontact.fastlaw import limits
from bindercontact.reduced import normal, tangential
from bindercontact.replication import reproducibility
from bindercontact.replication import table_build as tb
from bindercontact.replication import table_validation as tv

BOX = {"log10_modulus_ratio": (-6, 6), "log10_h0_over_a": (-3, 1), "d": (0, 0.999), "nu1": (0, 0.499),
       "face_fraction": 0.25}
TANGENTIAL_REFERENCE = {"order": 12, "grading": 0.5, "interior": 2, "base_levels": 18, "levels_per_decade": 2,
                        "max_levels": 38}


# ------------------------------------------------------------- the solvers ---
def test_normal_against_solver_at_random_points():
    """Seeded points (not nodes) over the box, a quarter on its faces: within the stated bound."""
    table = ip.load_table("normal")
    result = tv.validate(table, tv.validation_points(40, 2024, BOX), {})
    assert result["error"].max() <= table.error_bound
    assert np.all(result["bound"] == table.error_bound)


def test_tangential_against_solver_at_random_points():
    table = ip.load_table("tangential")
    result = tv.validate(table, tv.validation_points(8, 2025, BOX), TANGENTIAL_REFERENCE)
    assert result["error"].max() <= table.error_bound


@pytest.mark.parametrize("problem", ["normal", "tangential"])
def test_beyond_the_table_against_solver(problem):
    """eps below 1e-9 and above 1e8: the built-in limits, against the solver."""
    table = ip.load_table(problem)
    eps = np.array([3e-11, 4e-10, 3e8, 5e10])
    pts = tv.corner_points(problem, eps, [0.999], [0.3])
    ref = {"levels": 16, "order": 16} if problem == "normal" else TANGENTIAL_REFERENCE
    result = tv.validate(table, pts, ref)
    assert set(result["region"]) == {-1, 1}
    assert result["error"].max() <= table.error_bound


# ------------------------------------------------------------------ limits ---
def test_rigid_particle_constant_of_a_flat_binder():
    """c_inf(0) = 32/(3 pi^2): W 1 = 4 E(x) and ∫ 4 E(x) x dx = 8/3."""
    c = limits.rigid_particle_constant(0.0, normal.accurate_operator(14, 14, 0.5, 1))
    assert abs(c[0] / limits.RIGID_PARTICLE_CONSTANT_FLAT - 1.0) < 1e-13


@pytest.mark.parametrize("problem", ["normal", "tangential"])
def test_rigid_particle_continuation_matches_c_inf(problem):
    """The table's top-edge constant g = c_inf - 1 + O(1/eps_hi), both laws (same c_inf).

    ``g = (e^F - 1)(1 + k eps_hi)`` multiplies F's error by ``k eps_hi`` (~1e8)."""
    table = ip.load_table(problem)
    d = np.array([0.0, 0.5, 0.999])
    gamma = None if problem == "normal" else np.full(3, 0.05)
    hi = table.eps_range[1]
    F_edge = table.interpolate(np.full(3, np.log10(hi)), d, gamma)
    g = np.expm1(F_edge) * (1.0 + limits.fraction_slope(problem, d) * hi)
    c_inf = limits.rigid_particle_constant(d, normal.accurate_operator(14, 14, 0.5, 1))
    tol = 1.0 / hi + limits.fraction_slope(problem, d) * hi * table.error_bound
    assert np.all(np.abs(g - (c_inf - 1.0)) <= tol)


def _normal_ratio_minus_one_over_eps(eps, d):
    Q = normal.load_moment(normal.accurate_operator(14, 14, 0.5, 1), eps, d)
    return (1.0 / (np.pi**2 * Q) - 1.0) / eps


def _tangential_ratio_minus_one_over_eps(eps, d, nu):
    kappa = eps * (2.0 - nu) / 2.0
    res = {"levels": tb.tangential_levels(np.log10(eps), 16, 2, 36), "order": 12}
    C = tangential.compliance(1.0, nu, 1.0, h0=kappa, d=d, a=1.0, model="vector", check=False, **res)
    return (8.0 * C / (2.0 - nu) - 1.0) / eps


@pytest.mark.parametrize("d", [0.0, 0.999])
def test_rigid_binder_log_coefficient_normal(d):
    """(C/C2 - 1)/eps steps by alpha ln 10 per decade, alpha = (1 + d)/(2 pi^2)."""
    r = [_normal_ratio_minus_one_over_eps(e, d) for e in (1e-7, 1e-8, 1e-9)]
    alpha = limits.log_coefficient("normal", d)
    assert np.allclose(np.diff(r) / (alpha * np.log(10.0)), 1.0, rtol=1e-5, atol=0)


@pytest.mark.parametrize("d,nu", [(0.0, 0.0), (0.999, 0.499)])
def test_rigid_binder_log_coefficient_tangential(d, nu):
    """The same with alpha = (1 + d)/pi, independent of nu1."""
    r = [_tangential_ratio_minus_one_over_eps(e, d, nu) for e in (1e-7, 1e-8, 1e-9)]
    alpha = limits.log_coefficient("tangential", d)
    assert np.allclose(np.diff(r) / (alpha * np.log(10.0)), 1.0, rtol=1e-5, atol=0)


@pytest.mark.parametrize("problem", ["normal", "tangential"])
def test_limits_of_the_law(problem):
    """C -> C2 as the binder stiffens, C -> C1 as the particle does (relative error -> 0)."""
    law = cf.normal_compliance if problem == "normal" else cf.tangential_compliance
    ip_law = ip.normal_compliance if problem == "normal" else ip.tangential_compliance
    stiff_binder = ip_law(1.0, 0.3, 1e150, h0=0.1, d=0.4, a=1.0)
    stiff_particle = ip_law(1e150, 0.3, 1.0, h0=0.1, d=0.4, a=1.0)
    assert stiff_binder == pytest.approx(law(1.0, 0.3, 1e150, h0=0.1, d=0.4, a=1.0, estimate="particle"), rel=1e-15)
    assert stiff_particle == pytest.approx(law(1e150, 0.3, 1.0, h0=0.1, d=0.4, a=1.0, estimate="binder"), rel=1e-15)


def test_continuous_at_the_table_ends():
    table = ip.load_table("tangential")
    for edge in table.eps_range:
        eps = edge * np.array([1 - 1e-12, 1 + 1e-12])
        F = table.log_correction(eps, np.full(2, 0.7), np.full(2, 0.1))
        assert abs(F[1] - F[0]) < 1e-15


@settings(max_examples=60, deadline=None)
@given(st.floats(-6, 6), st.floats(-3, 1), st.floats(0, 0.999), st.floats(0, 0.499))
def test_within_the_paper_bounds_and_monotone(log_ratio, log_h0, d, nu1):
    """The paper's bounds (31), (39) hold; C falls as the binder stiffens (E2 doubled)."""
    E1, h0 = 10.0**log_ratio, 10.0**log_h0
    C = ip.normal_compliance(E1, nu1, 1.0, h0=h0, d=d, a=1.0)
    lower = cf.normal_compliance(E1, nu1, 1.0, h0=h0, d=d, estimate="lower", a=1.0)
    upper = cf.normal_compliance(E1, nu1, 1.0, h0=h0, d=d, estimate="upper", a=1.0)
    assert lower * (1 - 1e-14) <= C <= upper * (1 + 1e-14)
    assert ip.normal_compliance(E1, nu1, 2.0, h0=h0, d=d, a=1.0) <= C * (1 + 1e-14)
    Ct = ip.tangential_compliance(E1, nu1, 1.0, h0=h0, d=d, a=1.0)
    assert ip.tangential_compliance(E1, nu1, 2.0, h0=h0, d=d, a=1.0) <= Ct * (1 + 1e-14)


@settings(max_examples=100, deadline=None)
@given(st.floats(-12, 11), st.floats(0, 1, exclude_max=True))
def test_tangential_at_zero_poisson_ratio_is_the_normal_law(log_eps, d):
    """gamma = 0: the vector model is eq. (7) with eps_normal = 2 pi eps (L0 = W/(2 pi)),
    an identity between two tables built by two different solvers."""
    eps = np.array([10.0**log_eps])
    F_t = ip.load_table("tangential").log_correction(eps, np.array([d]), np.zeros(1))
    F_n = ip.load_table("normal").log_correction(2 * np.pi * eps, np.array([d]))
    assert abs(F_t[0] - F_n[0]) < 1e-14


# ------------------------------------------------------- table provenance ---
def _node(table, p, i):
    """The coordinates of node ``i`` (a tuple of indices) of piece ``p``."""
    arrays = table.metadata
    axes = tb.piece_nodes(arrays["edges"], arrays["counts"], p, table.problem == "tangential")
    return [ax[k] for ax, k in zip(axes, i)]


@pytest.mark.parametrize("problem,p,nodes", [
    ("normal", 9, [(0, 0), (7, 3), (19, 16)]),
    ("normal", 0, [(4, 6)]),
    ("tangential", 6, [(0, 0, 0), (7, 8, 8)]),
    ("tangential", 16, [(8, 4, 1)]),
])
@pytest.mark.regeneration
def test_table_reproduces_solver_at_its_nodes(problem, p, nodes):
    """Regenerate a slice of the table with the solver at the recorded resolution: the
    committed coefficients give the same node values to 1e-13 (table and solver cannot drift)."""
    table = ip.load_table(problem)
    res = tb.piece_resolution(table.metadata, p)
    for i in nodes:
        s, d, *gamma = _node(table, p, i)
        if problem == "normal":
            op = normal.accurate_operator(res["levels"], res["order"], res["grading"], res["coarse"])
            fresh = tb.normal_node_values([s], [d], op)[0, 0]
        else:
            fresh = tb.tangential_node_values([s], [d], gamma, res)[0, 0, 0]
        stored = table.interpolate(np.array([s]), np.array([d]), np.array(gamma) if gamma else None)[0]
        assert abs(stored - fresh) < 1e-13


@pytest.mark.regeneration
@pytest.mark.parametrize("problem,p", [("normal", 9), ("tangential", 16)])
def test_rebuilt_piece_reproduces_committed_coefficients(problem, p):
    """One whole piece rebuilt from its recorded layout and resolution: the same coefficients, to
    their spread over BLAS kernels (:mod:`bindercontact.replication.reproducibility`)."""
    table = ip.load_table(problem)
    meta = table.metadata
    edges, counts = meta["edges"][p:p + 2], meta["counts"][p:p + 1]
    if problem == "normal":
        fresh = tb.build_normal_table(edges, counts, **tb.piece_resolution(meta, p))
    else:
        rule = {k: int(meta[k]) for k in ("base_levels", "levels_per_decade", "max_levels")}
        res = tb.piece_resolution(meta, p)
        fresh = tb.build_tangential_table(edges, counts, res["order"], res["grading"], res["interior"], **rule)
        assert int(fresh["levels"][0]) == res["levels"]
    assert np.abs(fresh["coefficients"] - table.pieces[p].ravel()).max() <= reproducibility.FASTLAW_COEFFICIENT


def test_pieces_built_apart_join_to_the_table_built_at_once():
    """join_pieces: the table of the pipeline's per-piece jobs is the table built in one call."""
    edges, counts = [0.0, 1.0, 2.0, 3.0], [(3, 2), (4, 3), (3, 3)]
    whole = tb.build_normal_table(edges, counts, levels=6, order=6, grading=0.5, coarse=1)
    parts = [tb.build_normal_table(edges[p:p + 2], counts[p:p + 1], levels=6, order=6, grading=0.5, coarse=1)
             for p in range(3)]
    joined = tb.join_pieces(parts)
    assert list(joined) == list(whole)
    assert all(np.array_equal(joined[k], whole[k]) for k in whole if k != "build_seconds")
    t_counts = [(2, 2, 2), (3, 2, 2)]
    whole = tb.build_tangential_table(edges[:3], t_counts, 6, 0.5, 2, 4, 1, 8)
    joined = tb.join_pieces([tb.build_tangential_table(edges[p:p + 2], t_counts[p:p + 1], 6, 0.5, 2, 4, 1, 8)
                             for p in range(2)])
    assert all(np.array_equal(joined[k], whole[k]) for k in whole if k != "build_seconds")
    assert joined["levels"].tolist() == [5, 4]
    with pytest.raises(ValueError, match="consecutive pieces"):
        tb.join_pieces([parts[0], parts[2]])
    other = tb.build_normal_table(edges[1:3], counts[1:2], levels=7, order=6, grading=0.5, coarse=1)
    with pytest.raises(ValueError, match="levels"):
        tb.join_pieces([parts[0], other])


def test_table_layout_and_metadata():
    for problem, axes in (("normal", 2), ("tangential", 3)):
        table = ip.load_table(problem)
        meta = table.metadata
        assert meta["counts"].shape == (len(table.pieces), axes)
        assert [c.shape for c in table.pieces] == [tuple(n) for n in meta["counts"]]
        assert table.eps_range == (1e-9, 1e8)
        assert float(meta["validation_max"]) <= table.error_bound
        assert meta["trailing"].max() < 1e-14


def test_docstring_states_the_tables_bounds():
    text = " ".join(ip.__doc__.split())
    for problem in ("normal", "tangential"):
        stated = re.search(rf"{problem} ([0-9.e+-]+) \(largest of (\d+) errors", text)
        table = ip.load_table(problem)
        assert float(stated.group(1)) == table.error_bound
        assert int(stated.group(2)) == int(table.metadata["validation_points"])


def test_chebyshev_interpolation_is_exact_for_polynomials():
    n = 7
    x = chebyshev.points(n)
    values = 3 * x**6 - x**3 + 0.5
    c = chebyshev.coefficients(values)
    y = np.linspace(-1, 1, 11)
    assert np.allclose(c @ chebyshev.basis(n, y), 3 * y**6 - y**3 + 0.5, atol=1e-14, rtol=0)


def test_write_table_is_atomic_and_round_trips(tmp_path):
    table = tb.build_normal_table([0.0, 1.0], [(3, 2)], levels=6, order=6, grading=0.5, coarse=1)
    path = tmp_path / "t.npz"
    tb.write_table(path, table)
    back = ip.table_from_arrays(dict(np.load(path)))
    assert np.array_equal(back.pieces[0].ravel(), table["coefficients"])
    assert [p.name for p in tmp_path.iterdir()] == ["t.npz"]


# ------------------------------------------------------------------- API -----
def test_broadcasting_and_scalars():
    C = ip.normal_compliance(np.array([[1.0], [10.0], [100.0]]), 0.2, 1.0, h0=np.array([0.01, 0.1, 1.0, 5.0]), d=0.3,
                             a=1.0)
    assert C.shape == (3, 4)
    one = ip.normal_compliance(10.0, 0.2, 1.0, h0=0.1, d=0.3, a=1.0)
    assert np.ndim(one) == 0 and one == C[1, 1]
    Ct, bound = ip.tangential_compliance_with_bound(np.ones((2, 1)), [0.0, 0.49], 1.0, h0=0.1, d=0.5, a=1.0)
    assert Ct.shape == bound.shape == (2, 2)
    assert np.all(bound == ip.load_table("tangential").error_bound)


@pytest.mark.parametrize("estimate", ["interpolated", "corrected"])
@pytest.mark.parametrize("law,kwargs,fragments", [
    (cf.normal_compliance, dict(nu1=0.5), ("nu1=", "0.5", "allowed: nu1 in (-1.0, 0.5)")),
    (cf.normal_compliance, dict(d=1.0), ("d=", "1.0", "allowed: d in [0.0, 1.0)")),
    (cf.normal_compliance, dict(E1=np.nan), ("E1=", "nan", "allowed: finite reals")),
    (cf.normal_compliance, dict(E2=0.0), ("E2=", "0.0", "allowed: E2 > 0")),
    (cf.normal_compliance, dict(E1=np.ones(2), d=np.zeros(3)), ("E1(2,)", "d(3,)", "do not broadcast")),
    (cf.normal_compliance, dict(h0=1e300, E2=1e-300), ("not finite", "h0=1e+300", "allowed: inputs")),
    (cf.tangential_compliance, dict(G1=-1.0), ("G1=", "-1.0", "allowed: G1 > 0")),
    (cf.tangential_compliance, dict(nu1=-1.0), ("nu1=", "-1.0", "allowed: nu1 in (-1.0, 0.5)")),
    (cf.tangential_compliance, dict(a=np.inf), ("a=", "inf", "allowed: finite reals")),
    (cf.tangential_compliance, dict(d=[]), ("d ", "empty array", "allowed: a scalar")),
])
def test_bad_input(estimate, law, kwargs, fragments):
    names = ("E1", "E2") if law is cf.normal_compliance else ("G1", "G2")
    base = {names[0]: 10.0, "nu1": 0.2, names[1]: 1.0, "h0": 0.1, "d": 0.3, "a": 1.0}
    fast = getattr({"interpolated": ip, "corrected": co}[estimate], law.__name__)
    with pytest.raises(ValueError) as err:
        fast(**(base | kwargs))
    for f in fragments:
        assert f in str(err.value)


def test_whole_input_domain_gives_finite_values():
    """Every accepted input (d up to 1, nu1 in (-1, 0.5), extreme moduli) gives a finite C."""
    d = np.array([0.0, 0.5, 1 - 1e-16])
    nu = np.array([-1 + 1e-12, 0.0, 0.5 - 1e-16])[:, None]
    ratio = np.array([1e-200, 1e-9, 1.0, 1e9, 1e200])[:, None, None]
    for law in (ip.normal_compliance, ip.tangential_compliance):
        C = law(ratio, nu, 1.0, h0=0.1, d=d, a=1.0)
        assert C.shape == (5, 3, 3) and np.all(np.isfinite(C)) and np.all(C > 0)
