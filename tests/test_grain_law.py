"""The law of two bonded grains (``bindercontact.grains.law``) against independent routes.

With a parabolic gap and a film (h0 > 0, d = a^2/(2 R h0) < 1) the grain law is the
paper's joint: its accurate value must equal the eq. (7) / eqs. (10)-(14) solvers and its
closed form eqs. (42) / (43). For touching grains the exact factor must equal the one
computed in Dvorkin's dimensionless units (R = 1, E1 = 1, nu1 = 0), and the fitted
factor what open_petro_elastic returns.
"""

import importlib

import numpy as np
import pytest

from bindercontact import closed_form as cf
from bindercontact.grains import dvorkin
from bindercontact.grains import law as grain_law
from bindercontact.reduced import normal, tangential

FIT = importlib.import_module("open_petro_elastic.material.sandstone.contact_cement")
E1, NU1, E2, G1, G2 = 96.0, 0.064, 20.0, 45.0, 8.0   # quartz grain, a calcite-like cement (GPa)


@pytest.mark.parametrize("d", [0.1, 0.6])
def test_parabolic_gap_with_film_is_the_papers_joint(d):
    R, a = 1.0, 0.2
    h0 = a * a / (2.0 * R * d)
    law = grain_law.normal_grain_law(E1, NU1, E2, R, a, h0, gap="parabolic")
    assert law.inputs.d == pytest.approx(d, rel=1e-15)
    assert law.accurate.compliance == pytest.approx(float(normal.compliance(E1, NU1, E2, h0=h0, d=d, a=a)), rel=1e-8)
    assert law.closed_form.best == pytest.approx(float(cf.normal_compliance(E1, NU1, E2, h0=h0, d=d, a=a)), rel=1e-12)
    assert law.dvorkin is None and law.accurate.converged
    law = grain_law.tangential_grain_law(G1, NU1, G2, R, a, h0, gap="parabolic")
    C_vector = float(tangential.solve(G1, NU1, G2, h0=h0, d=d, a=a, model="vector").compliance)
    assert law.accurate.compliance == pytest.approx(C_vector, rel=1e-8)
    assert law.closed_form.best == pytest.approx(float(cf.tangential_compliance(G1, NU1, G2, h0=h0, d=d, a=a)),
                                                 rel=1e-12)


@pytest.mark.parametrize("alpha", [0.05, 0.3])
def test_touching_grains_factor_in_dvorkins_units(alpha):
    R = 2.5e-4
    law = grain_law.normal_grain_law(E1, NU1, E2, R, alpha * R)
    dv = law.dvorkin
    lam = 2 * E2 * (1 - NU1**2) / (np.pi * E1)
    assert dv.Lambda == pytest.approx(lam, rel=1e-15) and dv.alpha == pytest.approx(alpha, rel=1e-15)
    exact, _ = dvorkin.exact_normal_factor(lam, alpha)
    assert dv.exact_factor == pytest.approx(float(exact), rel=1e-9)
    assert dv.fitted_factor == float(FIT.normal_stiffness(NU1, 0.0, E2 / 2, E1 / (2 * (1 + NU1)), alpha))
    assert dv.fit_error == pytest.approx(dv.fitted_factor / dv.exact_factor - 1, rel=1e-15)
    # the compliance the fit stands for, turned back into a factor, is the fit
    assert float(dvorkin.normal_factor(dv.fitted_compliance, R, E2)) == pytest.approx(dv.fitted_factor, rel=1e-13)
    assert law.inputs.d is None and law.closed_form.binder == 0.0
    assert law.spring_stiffness.accurate == pytest.approx(0.5 / law.accurate.compliance, rel=1e-15)


def test_touching_grains_shear_factor():
    R, alpha = 1e-3, 0.2
    law = grain_law.tangential_grain_law(G1, NU1, G2, R, alpha * R)
    exact, _ = dvorkin.exact_shear_factor(G2 / (np.pi * G1), alpha, NU1)
    assert law.dvorkin.exact_factor == pytest.approx(float(exact), rel=1e-9)
    assert law.dvorkin.fitted_factor == float(FIT.shear_stiffness(G2, G1, NU1, alpha))
    assert law.dvorkin.inside_mapped_box


def test_outside_the_mapped_box_and_without_dvorkin():
    law = grain_law.tangential_grain_law(1.0, 0.2, 1e4, 1.0, 0.2)
    assert not law.dvorkin.inside_mapped_box            # Lambda_t = 1e4/pi > 10
    assert grain_law.normal_grain_law(E1, NU1, E2, 1.0, 0.2, with_dvorkin=False).dvorkin is None
    assert grain_law.normal_grain_law(E1, NU1, E2, 1.0, 0.2, h0=1e-3).dvorkin is None


def test_as_dict_is_plain_values():
    d = grain_law.normal_grain_law(E1, NU1, E2, 1.0, 0.2).as_dict()
    assert d["problem"] == "normal" and d["inputs"]["gap"] == "sphere"
    assert set(d) == {"problem", "inputs", "closed_form", "accurate", "spring_stiffness", "dvorkin"}


@pytest.mark.parametrize("call,fragments", [
    (lambda: grain_law.normal_grain_law(E1, NU1, E2, 1.0, 1.5), ["a=1.5", "allowed: 0 < a <= R = 1.0"]),
    (lambda: grain_law.normal_grain_law(E1, NU1, E2, 1.0, 0.2, h0=-1.0), ["h0=", "-1.0"]),
    (lambda: grain_law.normal_grain_law(E1, NU1, E2, [1.0, 2.0], 0.2), ["R has shape (2,)", "a scalar"]),
    (lambda: grain_law.tangential_grain_law(G1, 0.5, G2, 1.0, 0.2), ["nu1=", "0.5"]),
    (lambda: grain_law.normal_grain_law(E1, NU1, E2, 1.0, 0.2, gap="cone"), ["gap='cone'", "sphere"]),
    (lambda: dvorkin.fitted_factor("bending", E1, NU1, E2, 0.2), ["problem='bending'", "normal"]),
    (lambda: dvorkin.fitted_factor("normal", E1, NU1, E2, 1.2), ["alpha=", "1.2"]),
])
def test_bad_input_names_value_and_range(call, fragments):
    with pytest.raises(ValueError) as err:
        call()
    for fragment in fragments:
        assert fragment in str(err.value)
