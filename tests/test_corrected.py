"""The corrected closed form: against the solvers, its limits, its printed formula, its fit."""

import json
import re
from importlib import resources

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bindercontact import closed_form as cf
from bindercontact.fastlaw import corrected as co
from bindercontact.fastlaw import interpolated as ip
from bindercontact.fastlaw import limits
from bindercontact.replication import table_build as tb
from bindercontact.replication import table_validation as tv

BOX = {"log10_modulus_ratio": (-6, 6), "log10_h0_over_a": (-3, 1), "d": (0, 0.999), "nu1": (0, 0.499),
       "face_fraction": 0.25}
TANGENTIAL_REFERENCE = {"order": 12, "grading": 0.5, "interior": 2, "base_levels": 18, "levels_per_decade": 2,
                        "max_levels": 38}


def _fit_record(problem):
    text = resources.files("bindercontact").joinpath("data", "tables", co.COEFFICIENT_FILE).read_text()
    return json.loads(text)[problem]


def test_normal_against_solver_at_random_points():
    corr = co.load_correction("normal")
    pts = tv.validation_points(40, 7, BOX)
    result = tv.law_errors(corr, pts, tv.reference_compliance("normal", pts, {}))
    assert result["error"].max() <= corr.error_bound
    assert corr.error_bound <= 3e-3


def test_tangential_against_solver_at_random_points():
    corr = co.load_correction("tangential")
    pts = tv.validation_points(8, 8, BOX)
    result = tv.law_errors(corr, pts, tv.reference_compliance("tangential", pts, TANGENTIAL_REFERENCE))
    assert result["error"].max() <= corr.error_bound
    assert corr.error_bound <= 3e-3


@pytest.mark.parametrize("problem", ["normal", "tangential"])
def test_against_the_interpolated_law_on_a_dense_scan(problem):
    """10^5 random points of the whole input domain against the table (the solver to 1e-14)."""
    rng = np.random.default_rng(3)
    n = 10**5
    ratio, h0 = 10.0 ** rng.uniform(-6, 6, n), 10.0 ** rng.uniform(-3, 1, n)
    nu, d = rng.uniform(-0.99, 0.4999, n), rng.uniform(0, 0.99999, n)
    ip_law = ip.normal_compliance if problem == "normal" else ip.tangential_compliance
    co_law = co.normal_compliance if problem == "normal" else co.tangential_compliance
    exact = ip_law(ratio, nu, 1.0, h0=h0, d=d, a=1.0)
    assert np.abs(co_law(ratio, nu, 1.0, h0=h0, d=d, a=1.0) / exact - 1).max() <= co.load_correction(
        problem).error_bound


@pytest.mark.parametrize("problem", ["normal", "tangential"])
def test_exact_in_both_limits(problem):
    corr = co.load_correction(problem)
    d = np.linspace(0, 0.999, 5)
    assert np.all(corr.factor(np.zeros(5), d) == 1.0) and np.all(corr.factor(np.ones(5), d) == 1.0)
    law = cf.normal_compliance if problem == "normal" else cf.tangential_compliance
    co_law = co.normal_compliance if problem == "normal" else co.tangential_compliance
    assert co_law(1.0, 0.3, 1e150, h0=0.1, d=0.4, a=1.0) == pytest.approx(
        law(1.0, 0.3, 1e150, h0=0.1, d=0.4, a=1.0, estimate="particle"), rel=1e-15)
    assert co_law(1e150, 0.3, 1.0, h0=0.1, d=0.4, a=1.0) == pytest.approx(
        law(1e150, 0.3, 1.0, h0=0.1, d=0.4, a=1.0, estimate="binder"), rel=1e-15)


@settings(max_examples=50, deadline=None)
@given(st.floats(1e-300, 1e-30), st.floats(0, 0.999))
def test_rigid_binder_slope(t, d):
    """(C/(C1 + C2) - 1)/(t ln(1/t)) -> L = (1 + d) X/4, the exact slope of both laws."""
    corr = co.load_correction("normal")
    ratio = corr.correction(t, d) / (t * np.log(1.0 / t))
    p = corr.coefficients
    assert abs(ratio - co.rigid_binder_slope(d)) <= (abs(p[0]) + abs(p[1])) / np.log(1.0 / t) * 1.001
    assert co.rigid_binder_slope(d) == pytest.approx(
        limits.log_coefficient("normal", d) / limits.fraction_slope("normal", d), rel=1e-14)


@pytest.mark.parametrize("problem", ["normal", "tangential"])
def test_printed_formula_is_the_law(problem):
    """Re-implement the formula from its printed text and digits: it is the library's law."""
    text = co.formula(problem)
    p = {k: float(v) for k, v in re.findall(r"(p\d) = ([+-][0-9.e+-]+)", text)}
    assert tuple(p[k] for k in co.NAMES) == co.load_correction(problem).coefficients
    E1, nu1, E2, h0, d, a = 7.0, 0.25, 1.5, 0.2, 0.3, 1.1
    X = np.log1p(d) / d
    C1 = h0 / (np.pi * a**2 * E2 * X)
    C2 = (1 - nu1**2) / (2 * a * E1) if problem == "normal" else (2 - nu1) / (8 * a * E1)
    t, L = C1 / (C1 + C2), (1 + d) * X / 4
    C = (C1 + C2) * (1 + t * (1 - t) * (L * np.log(1 / t) + p["p0"] + p["p1"] * d + p["p2"] * np.sqrt(t)
                                        + (p["p3"] + p["p4"] * d) * t))
    co_law = co.normal_compliance if problem == "normal" else co.tangential_compliance
    assert co_law(E1, nu1, E2, h0=h0, d=d, a=a) == pytest.approx(C, rel=1e-14)
    assert f"{co.load_correction(problem).error_bound:.2g}" in text


def test_fit_recovers_known_coefficients():
    """Samples made by a known correction are fitted back to it (minimax, rounded digits)."""
    truth = co.Correction("normal", (-0.4, -0.02, 0.66, -0.17, 0.09), 0.0)
    t, d, _ = tb.fraction_grid([-15, 15, 61], [0, 0.999, 5], [0.0])
    coef, err = co.fit_coefficients(t, d, np.log(truth.factor(t, d)), 6)
    assert np.allclose(coef, truth.coefficients, rtol=0, atol=1e-9) and err < 1e-9


@pytest.mark.regeneration
@pytest.mark.slow
def test_fit_from_the_solver_reproduces_the_committed_digits():
    """The normal law's fit regenerated from solver runs with its recorded design."""
    rec = _fit_record("normal")
    fit = rec["fit"]
    t, d, gamma = tb.fraction_grid(fit["grid"]["u"], fit["grid"]["d"], fit["grid"]["nu1"])
    F = tb.fraction_samples("normal", t, d, gamma, fit["resolution"])
    coef, _ = co.fit_coefficients(t, d, F, fit["digits"])
    assert coef == tuple(rec["coefficients"][k] for k in co.NAMES)


def test_bound_is_validated_and_returned():
    for problem in ("normal", "tangential"):
        rec = _fit_record(problem)
        fit = rec["fit"]
        assert max(fit["max_error_held_out"], fit["max_error_scan"]) <= rec["error_bound"]
    C, bound = co.normal_compliance_with_bound([1.0, 10.0], 0.2, 1.0, h0=0.1, d=np.zeros((3, 1)), a=1.0)
    assert C.shape == bound.shape == (3, 2) and np.all(bound == co.load_correction("normal").error_bound)
    Ct, bt = co.tangential_compliance_with_bound(1.0, 0.2, 1.0, h0=0.1, d=0.5, a=1.0)
    assert np.ndim(Ct) == 0 and bt == co.load_correction("tangential").error_bound


def test_matches_the_interpolated_law_more_closely_than_the_paper():
    """At the worst point of the paper's C1 + C2 (about 5 % low) the correction is within its bound."""
    E1 = np.logspace(-3, 3, 301)
    exact = ip.normal_compliance(E1, 0.2, 1.0, h0=0.25, d=0.999, a=1.0)
    best = cf.normal_compliance(E1, 0.2, 1.0, h0=0.25, d=0.999, estimate="best", a=1.0)
    corrected = co.normal_compliance(E1, 0.2, 1.0, h0=0.25, d=0.999, a=1.0)
    assert (1 - best / exact).max() > 0.04
    assert np.abs(corrected / exact - 1).max() <= co.load_correction("normal").error_bound
    assert ip.load_table("normal").error_bound < 1e-12
