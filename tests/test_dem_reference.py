"""The DEM scenes' reference law by Chebyshev interpolation over the bridges' geometry
(:mod:`bindercontact.replication.stages.dem.reference`): exact for polynomials, spectrally
accurate for smooth laws, its measured error the direct solves', one node where a variable
does not vary."""

import numpy as np
import pytest

from bindercontact.replication.stages.dem.reference import interpolated_law

RNG = np.random.default_rng(0)
X = RNG.uniform(np.log(0.05), np.log(0.25), 300)
D = RNG.uniform(0.7, 0.9, 300)


def _smooth(x, d):
    """Two positive compliances analytic in (x, d), and an 'error estimate' after them."""
    return np.exp(np.sin(x) + d**2), 1.0 / (1.0 + np.exp(x) * (1.0 + d)), 1e-9 * (1.0 + d)


def test_a_polynomial_in_the_logarithm_is_reproduced_to_rounding():
    r = interpolated_law(lambda x, d: (np.exp(1.0 + 2.0 * x - x**2 * d + 0.5 * d**3),), (X, D), (4, 5), 10, 1)
    np.testing.assert_allclose(r.values[0], np.exp(1.0 + 2.0 * X - X**2 * D + 0.5 * D**3), rtol=1e-13)
    assert r.error < 1e-13


def test_a_smooth_law_converges_and_its_measured_error_is_the_direct_solves():
    coarse, fine = (interpolated_law(_smooth, (X, D), counts, 30, 2, n_compliances=2) for counts in ((4, 3), (14, 8)))
    exact = _smooth(X, D)
    true_error = [max(np.max(np.abs(v / w - 1)) for v, w in zip(r.values, exact[:2])) for r in (coarse, fine)]
    assert true_error[1] < 1e-10 < true_error[0]
    for r in (coarse, fine):
        checked = r.checked
        assert checked.size == 30 and np.all(np.diff(checked) > 0)
        assert r.error == pytest.approx(max(np.max(np.abs(v[checked] / w[checked] - 1))
                                            for v, w in zip(r.values, exact[:2])), rel=1e-12)
        assert r.estimates == pytest.approx((1e-9 * (1.0 + D.max()),), rel=0.05)  # largest over nodes and checks


def test_a_variable_the_bridges_do_not_vary_gets_one_node():
    d = np.full(X.size, 0.9)
    r = interpolated_law(lambda x, dd: _smooth(x, dd)[:2], (X, d), (14, 8), 5, 3)
    np.testing.assert_allclose(r.values[0], _smooth(X, d)[0], rtol=1e-11)


def test_more_checks_than_bridges_checks_every_bridge():
    r = interpolated_law(lambda x: (np.exp(x),), (X[:7],), (6,), 50, 4)
    np.testing.assert_array_equal(r.checked, np.arange(7))


@pytest.mark.parametrize("counts", [(1,), (65,), (2.5,)])
def test_bad_node_counts_are_refused_with_the_allowed_range(counts):
    with pytest.raises(ValueError, match=r"counts=.*allowed: an integer in \[2, 64\]"):
        interpolated_law(lambda x: (np.exp(x),), (X,), counts, 5, 0)
