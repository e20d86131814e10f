"""The conversion between Dvorkin's stiffness factors and the contact compliance, against both libraries."""

import importlib

import numpy as np
import pytest
from open_petro_elastic.material import Material
from open_petro_elastic.material.sandstone import contact_cement, hertz_mindlin
from rockphypy import GM

from bindercontact import closed_form as cf
from bindercontact.grains import dvorkin as D
from bindercontact.reduced import spheres

FIT = importlib.import_module("open_petro_elastic.material.sandstone.contact_cement")
K0, G0 = 36.6, 45.0  # quartz, GPa
NU0 = (3 * K0 - 2 * G0) / (2 * (3 * K0 + G0))
PHIC, CN = 0.4, 9.0


@pytest.mark.parametrize("reduction", [1.0, 0.5])
def test_pack_averaging_reproduces_hertz_mindlin_of_both_libraries(reduction):
    """K, G of a Hertz pack from the one-grain compliances C2z, C2x at the Hertz radius."""
    P = 0.02  # GPa
    a = D.hertz_contact_radius(P, 1.0, G0, NU0, CN, PHIC)
    Cz = cf.particle_compliance_normal(2 * G0 * (1 + NU0), NU0, a)
    Cx = cf.particle_compliance_tangential(G0, NU0, a)
    K, G = D.pack_moduli(Cz, Cx, 1.0, CN, PHIC, reduction)
    K_r, G_r = GM.hertzmindlin(K0, G0, PHIC, CN, 1000 * P, reduction)  # rockphypy takes MPa
    m = hertz_mindlin(Material(bulk_modulus=K0, shear_modulus=G0, density=2.65), PHIC, P, reduction, CN)
    for ours, theirs in ((K, K_r), (G, G_r), (K, m.bulk_modulus), (G, m.shear_modulus)):
        assert float(ours) == pytest.approx(float(theirs), rel=1e-13)


@pytest.mark.parametrize("cement", [(21.0, 7.0), (76.8, 32.0), (36.6, 45.0)])
@pytest.mark.parametrize("alpha", [0.05, 0.3])
def test_libraries_moduli_from_the_converted_per_contact_compliance(cement, alpha):
    """Their K_dry, G_dry from our per-contact compliances 1/(2 pi R M_c Sn), 1/(2 pi R G_c St)."""
    Kc, Gc = cement
    nuc = (3 * Kc - 2 * Gc) / (2 * (3 * Kc + Gc))
    Mc, R = Kc + 4 * Gc / 3, 2.5e-4
    phi = PHIC - 1.5 * alpha**2 * (1 - PHIC)  # scheme 2: alpha = sqrt(2 (phic - phi)/(3 (1 - phic)))
    Sn = FIT.normal_stiffness(NU0, nuc, Gc, G0, alpha)
    St = FIT.shear_stiffness(Gc, G0, NU0, alpha)
    K, G = D.pack_moduli(D.normal_compliance_from_factor(Sn, R, Mc), D.shear_compliance_from_factor(St, R, Gc),
                         R, CN, PHIC)
    K_r, G_r = GM.contactcement(K0, G0, Kc, Gc, phi, PHIC, CN, 2)
    m = contact_cement(Material(bulk_modulus=Kc, shear_modulus=Gc, density=2.6),
                       Material(bulk_modulus=K0, shear_modulus=G0, density=2.65), phi, PHIC, 1.0, CN)
    for ours, theirs in ((K, K_r), (G, G_r), (K, m.bulk_modulus), (G, m.shear_modulus)):
        assert float(ours) == pytest.approx(float(theirs), rel=1e-12)
    # their Lambda_n is ours with E1 the grain's Young's and E2 the cement's constrained modulus
    lam = 2 * Gc * (1 - NU0) * (1 - nuc) / (np.pi * G0 * (1 - 2 * nuc))
    assert float(D.normal_lambda(2 * G0 * (1 + NU0), NU0, Mc)) == pytest.approx(lam, rel=1e-14)


def test_conversions_are_inverse_and_scale_free():
    C = 0.37
    assert float(D.normal_compliance_from_factor(D.normal_factor(C, 2.0, 5.0), 2.0, 5.0)) == pytest.approx(C)
    assert float(D.shear_compliance_from_factor(D.shear_factor(C, 2.0, 5.0), 2.0, 5.0)) == pytest.approx(C)
    # Sn of the touching pair depends on (Lambda_n, alpha) only, not on E1, nu1, E2 separately
    lam, alpha, R = 0.3, 0.2, 3.0
    for E1, nu1 in ((96.0, 0.064), (10.0, 0.35)):
        E2 = lam * np.pi * E1 / (2 * (1 - nu1**2))
        Sn = D.normal_factor(spheres.normal_compliance(E1, nu1, E2, R=R, a=alpha * R), R, E2)
        assert float(Sn) == pytest.approx(float(D.exact_normal_factor(lam, alpha)[0]), rel=1e-12)


def test_exact_factors_below_the_rigid_bond_and_tending_to_it():
    alpha = np.array([0.05, 0.3])
    for lam in (0.1, 10.0, 1e4):
        Sn, err = D.exact_normal_factor(lam, alpha)
        St, _ = D.exact_shear_factor(lam, alpha, NU0)
        rn, rt = D.rigid_bond_normal_factor(lam, alpha), D.rigid_bond_shear_factor(lam, alpha, NU0)
        assert (Sn < rn).all() and (St < rt).all() and (err < 1e-8).all()
    np.testing.assert_allclose(Sn / rn, 1.0, atol=1e-3)
    np.testing.assert_allclose(St / rt, 1.0, atol=1e-3)


@pytest.mark.parametrize("call,fragments", [
    (lambda: D.exact_normal_factor(0.1, 1.2), ["alpha=", "1.2", "allowed: alpha in (0.0, 1.0]"]),
    (lambda: D.exact_shear_factor(-0.1, 0.2, 0.1), ["Lambda_t=", "-0.1", "allowed: Lambda_t > 0"]),
    (lambda: D.pack_moduli(1.0, 1.0, 1.0, 9, 1.0), ["porosity=", "1.0", "allowed: porosity in [0.0, 1.0)"]),
    (lambda: D.pack_moduli(1.0, 1.0, 1.0, 9, 0.4, 2.0), ["shear_reduction=", "2.0", "[0.0, 1.0]"]),
    (lambda: D.normal_factor(0.0, 1.0, 1.0), ["C=", "0.0", "allowed: C > 0"]),
])
def test_bad_input(call, fragments):
    with pytest.raises(ValueError) as err:
        call()
    for frag in fragments:
        assert frag in str(err.value), (frag, str(err.value))
