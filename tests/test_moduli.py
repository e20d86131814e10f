"""The moduli conversions: identities between E, G, lambda and the constrained modulus M."""

import numpy as np
import pytest

from bindercontact import moduli
from bindercontact.fem import normal as fem

NU = np.array([-0.9, -0.3, 0.0, 0.2, 0.3, 0.45, 0.499])


def test_identities():
    G = 1.7
    E = moduli.youngs_modulus(G, NU)
    np.testing.assert_allclose(moduli.shear_modulus(E, NU), G, rtol=1e-15)
    M = moduli.constrained_modulus(G, NU)
    np.testing.assert_allclose(M, moduli.lame_lambda(G, NU) + 2 * G, rtol=1e-13)  # M = lambda + 2 G
    np.testing.assert_allclose(moduli.shear_from_constrained(M, NU), G, rtol=1e-15)
    # E = G (3 lambda + 2 G)/(lambda + G)
    lam = moduli.lame_lambda(G, NU)
    np.testing.assert_allclose(E, G * (3 * lam + 2 * G) / (lam + G), rtol=1e-12)


def test_nu_zero_makes_all_but_G_equal():
    assert moduli.constrained_modulus(1.0, 0.0) == moduli.youngs_modulus(1.0, 0.0) == 2.0
    assert moduli.lame_lambda(1.0, 0.0) == 0.0


def test_fem_exposes_the_same_functions():
    assert fem.shear_modulus is moduli.shear_modulus
    assert fem.youngs_modulus is moduli.youngs_modulus
    assert fem.constrained_modulus is moduli.constrained_modulus


@pytest.mark.parametrize("func,args,fragment", [
    (moduli.shear_modulus, (0.0, 0.2), "(allowed: E > 0)"),
    (moduli.youngs_modulus, (1.0, 0.5), "(allowed: nu in (-1.0, 0.5))"),
    (moduli.shear_from_constrained, (-1.0, 0.2), "(allowed: M > 0)"),
    (moduli.lame_lambda, (1.0, -1.0), "(allowed: nu in (-1.0, 0.5))"),
])
def test_bad_input_is_named(func, args, fragment):
    with pytest.raises(ValueError) as info:
        func(*args)
    assert fragment in str(info.value)
