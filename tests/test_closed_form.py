"""Closed forms: H(d) against closed forms and an independent quadrature; limits."""

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from bindercontact import closed_form as cf
from bindercontact.replication.stages.bounds import f_definition


def test_H0_closed_form_against_mpmath():
    with mp.workdps(30):
        ref = 4 * mp.quad(lambda k: mp.ellipe(k**2), [0, 1])
    assert cf.H_zero_closed_form() == pytest.approx(float(ref), rel=1e-15)
    assert cf.H_integral(0.0) == pytest.approx(float(ref), rel=1e-14)


@pytest.mark.parametrize("d", [0.3, 0.8])
def test_H_integral_against_nested_adaptive_quadrature(d):
    # independent route: f from its definition (27) by adaptive quadrature, then ∫ f drho
    ref = quad(lambda r: f_definition(r, d), 0, 1, epsabs=1e-12, epsrel=1e-11, limit=100)[0]
    assert cf.H_integral(d) == pytest.approx(ref, rel=1e-10)


@pytest.mark.parametrize("d", [5e-324, 1e-300, 1e-20])
def test_H_integral_is_continuous_at_d0_down_to_subnormal_d(d):
    """ln(1 + d c)/d must not lose its digits when d c underflows (found by hypothesis)."""
    assert cf.H_integral(d) == pytest.approx(cf.H_zero_closed_form(), rel=1e-14)


def test_H_integral_resolution_independent():
    d = np.linspace(0, 0.99, 7)
    assert np.allclose(cf.H_integral(d), cf.H_integral(d, levels=40, n=24), rtol=1e-14, atol=0)


def test_H_paper_values():
    assert cf.H_paper(0.0) == 5.699
    assert cf.H(0.5, source="paper") == pytest.approx(5.699 - 2.404 / 2 + 1.495 / 4 - 1.079 / 8 + 0.841 / 16
                                                      - 0.689 / 32 / 1.5, rel=1e-15)


def test_fit_recovers_known_coefficients():
    d = np.linspace(0, 1, 30)
    coef = np.array(cf.PAPER_H_COEFFICIENTS)
    assert np.allclose(cf.fit_H(d, cf.fit_form(d) @ coef), coef, rtol=1e-9)


def test_f_profile_at_d0_is_4E():
    for rho in (0.0, 0.2, 0.6, 0.95, 1.0):
        assert cf.f_profile(rho, 0.0) == pytest.approx(4 * float(mp.ellipe(rho**2)), rel=1e-14)


@pytest.mark.parametrize("d", [0.1, 0.5, 0.9])
def test_f_at_centre_is_B6_upper_bound(d):
    assert cf.f_profile(0.0, d) == pytest.approx(2 * np.pi * np.arctan(np.sqrt(d)) / np.sqrt(d), rel=1e-14)


@pytest.mark.parametrize("rho,d", [(0.3, 0.25), (0.9, 0.5), (1.0, 0.75)])
def test_f_profile_matches_definition(rho, d):
    assert cf.f_profile(rho, d) == pytest.approx(f_definition(rho, d), rel=1e-11)


def test_X_series_near_zero_and_value():
    assert cf.X(0.0) == 1.0
    assert cf.X(1e-9) == pytest.approx(1 - 0.5e-9, rel=1e-15)
    assert cf.X(0.5) == pytest.approx(np.log(1.5) / 0.5, rel=1e-15)


def test_b2_closed_values():
    assert cf.b2(0.0) == pytest.approx(np.pi / 4, rel=1e-16)
    assert cf.b2(0.999999) == pytest.approx(3 * np.pi * np.log(2) / 8, rel=1e-5)


def test_punch_substitution_gives_best_estimate():
    assert np.allclose(cf.punch_moment_of_f(np.array([0.0, 0.4, 0.9])), 1.0, rtol=0, atol=1e-13)


def test_extreme_cases_of_the_estimates():
    E1, nu1, h0, a, d = 70e9, 0.2, 2.5e-4, 1e-3, 0.25
    C2 = (1 - nu1**2) / (2 * a * E1)
    # rigid binder: every estimate tends to the punch compliance C2z
    for est in ("best", "lower"):
        assert cf.normal_compliance(E1, nu1, 1e30, h0=h0, d=d, a=a, estimate=est) == pytest.approx(C2, rel=1e-12)
    # rigid particle: best and upper tend to C1z
    E2 = 2e9
    C1 = h0 / (np.pi * a**2 * E2 * np.log1p(d) / d)
    for est in ("best", "upper"):
        assert cf.normal_compliance(1e40, nu1, E2, h0=h0, d=d, a=a, estimate=est) == pytest.approx(C1, rel=1e-12)
    assert cf.tangential_compliance(1.0, 0.3, 1e30, h0=h0, d=d, a=a, estimate="particle") == pytest.approx(
        (2 - 0.3) / (8 * a))


@settings(max_examples=200, deadline=None)
@given(
    ratio=st.floats(min_value=1e-6, max_value=1e6),
    d=st.floats(min_value=0.0, max_value=0.999),
    nu1=st.floats(min_value=0.0, max_value=0.49),
)
def test_best_estimate_lies_between_bounds(ratio, d, nu1):
    # (44) and (45): b2 < 1 < b1 puts C1 + C2 strictly between the bounds
    args = dict(nu1=nu1, h0=0.25, d=d, a=1.0)
    lo = cf.normal_compliance(ratio, E2=1.0, estimate="lower", **args)
    best = cf.normal_compliance(ratio, E2=1.0, estimate="best", **args)
    up = cf.normal_compliance(ratio, E2=1.0, estimate="upper", **args)
    assert lo < best < up
    lo = cf.tangential_compliance(ratio, G2=1.0, estimate="lower", **args)
    best = cf.tangential_compliance(ratio, G2=1.0, estimate="best", **args)
    up = cf.tangential_compliance(ratio, G2=1.0, estimate="upper", **args)
    assert lo < best < up


def test_vectorized_over_arrays():
    E1 = np.logspace(-2, 2, 5)
    C = cf.normal_compliance(E1, 0.2, 1.0, h0=0.25, d=np.array([[0.0], [0.5]]), a=1.0)
    assert C.shape == (2, 5)


@pytest.mark.parametrize(
    "kwargs,name",
    [
        (dict(d=1.0), "d"), (dict(d=-0.1), "d"), (dict(nu1=0.5), "nu1"), (dict(nu1=-1.0), "nu1"),
        (dict(E1=0.0), "E1"), (dict(E2=-1.0), "E2"), (dict(h0=0.0), "h0"), (dict(a=np.nan), "a"),
        (dict(E1=np.inf), "E1"), (dict(estimate="mean"), "estimate"), (dict(E1=np.array([])), "E1"),
    ],
)
def test_bad_input_names_parameter_and_range(kwargs, name):
    args = dict(E1=1.0, nu1=0.2, E2=1.0, h0=0.25, d=0.25, a=1.0) | kwargs
    with pytest.raises(ValueError, match=rf"{name}.*allowed"):
        cf.normal_compliance(**args)


def test_mismatched_shapes_are_named():
    with pytest.raises(ValueError, match="broadcast"):
        cf.f_profile(np.zeros(3), np.zeros(2))


@pytest.mark.parametrize("estimate, module", [("interpolated", "interpolated"), ("corrected", "corrected")])
@pytest.mark.parametrize("problem", ["normal", "tangential"])
def test_the_fast_laws_are_not_closed_forms_and_the_error_names_them(estimate, module, problem):
    law = getattr(cf, f"{problem}_compliance")
    with pytest.raises(ValueError, match=rf"estimate='{estimate}' is not a closed form .*allowed: best, upper, lower, "
                                         rf"binder, particle.* bindercontact\.fastlaw\.{module}\.{problem}_compliance"):
        law(1.0, 0.2, 1.0, h0=0.1, d=0.2, a=1.0, estimate=estimate)
