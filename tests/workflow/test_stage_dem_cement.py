"""The DEM stage's cemented scene without YADE: the bond geometry, the laws of one bond, the judges."""

import importlib

import numpy as np
import pytest
import xarray as xr
from scipy.integrate import quad
from test_stage_dem import _exact_yade_fields

from bindercontact.grains import law as grain_law
from bindercontact.moduli import constrained_modulus, shear_modulus
from bindercontact.replication import claims
from bindercontact.replication.stages import dem

QUARTZ = {"E1": 9.58e10, "nu1": 0.064}
CALCITE = {"G2": 2.9e10, "nu2": 0.318}


@pytest.mark.parametrize("alpha", [0.05, 0.3, 0.8])
def test_lens_volume_of_an_equal_sphere_contact(alpha):
    """V = 2 ∫_0^a 2 pi r (R - sqrt(R^2 - r^2)) dr by quadrature; pi a^4/(2R) as a -> 0; a recovered from V."""
    R = 1.7
    a = alpha * R
    by_quadrature = 2 * quad(lambda r: 2 * np.pi * r * (R - np.sqrt(R**2 - r**2)), 0, a, epsabs=0, epsrel=1e-13)[0]
    assert dem.lens_volume(R, a) == pytest.approx(by_quadrature, rel=1e-12)
    assert dem.cement_radius(R, dem.lens_volume(R, a)) == pytest.approx(a, rel=1e-13)


def test_small_lens_is_dvorkins_scheme_one():
    """a << R: V = pi a^4/(2R) (relative correction a^2/(6 R^2)), so alpha = 2 [S phi/(3 C_n (1 - phi))]^(1/4)."""
    R, alpha = 1.0, 1e-3
    assert dem.lens_volume(R, alpha * R) / (np.pi * alpha**4 * R**3 / 2) - 1 == pytest.approx(alpha**2 / 6, rel=1e-3)
    # cement saturation S of the pore space, C_n contacts per grain sharing it two by two
    S, phi, Cn = 0.02, 0.36, 9.0
    per_contact = S * phi / (1 - phi) * (4 / 3 * np.pi * R**3) / (Cn / 2)
    alpha_dvorkin = 2 * (S * phi / (3 * Cn * (1 - phi))) ** 0.25
    assert dem.cement_radius(R, per_contact) / R == pytest.approx(alpha_dvorkin, rel=alpha_dvorkin**2)


def test_cement_radius_names_the_bad_volume():
    with pytest.raises(ValueError, match=r"V/\(2 pi R\^3\)=.* out of range"):
        dem.cement_radius(1.0, 2.2)  # more than the two hemispheres' lens can hold (2 pi/3)


def test_equivalent_radius_keeps_the_pairs_gap():
    """Equal spheres of 2 R1 R2/(R1 + R2) have the pair's gap r^2/(2 R1) + r^2/(2 R2) near the axis."""
    R1, R2, r = 0.7, 1.3, 1e-4
    R = dem.equivalent_radius(R1, R2)
    pair_gap = (R1 - np.sqrt(R1**2 - r**2)) + (R2 - np.sqrt(R2**2 - r**2))
    assert 2 * (R - np.sqrt(R**2 - r**2)) == pytest.approx(pair_gap, rel=1e-7)
    assert dem.equivalent_radius(1.1, 1.1) == pytest.approx(1.1)


def test_touching_pairs_close_the_nearest_gap():
    """Radii scaled so the closest pair touches; pairs within the threshold (mean radii) are contacts."""
    pos = np.array([[0.1, 0.5, 0.5], [0.3, 0.5, 0.5], [0.55, 0.5, 0.5], [0.9, 0.5, 0.5]])
    radius = np.full(4, 0.09)
    scale, scaled, i, j, g = dem.touching_pairs(pos, radius, np.ones(3), 0.2)
    assert scale == pytest.approx(0.2 / 0.18)  # spheres 0, 1: centres 0.2 apart
    assert list(zip(i, j)) == [(0, 1), (0, 3)]  # 0-3 across the cell, 0.2 apart; 1-2 at 0.25 - 0.2 = 0.05 > 0.02
    assert g == pytest.approx([0.0, 0.0], abs=1e-15)


def _bond():
    E1, nu1, G2, nu2 = QUARTZ["E1"], QUARTZ["nu1"], CALCITE["G2"], CALCITE["nu2"]
    return E1, nu1, float(constrained_modulus(G2, nu2)), G2, np.array([1.2e-3]), np.array([3.0e-4])


def test_dvorkin_law_is_open_petro_elastics_factor():
    """k_n = 1/(2 C_z) = pi R M_c Sn and k_t = pi R G_c St with Sn, St called in open_petro_elastic with the
    cement's own shear modulus and Poisson ratio."""
    fit = importlib.import_module("open_petro_elastic.material.sandstone.contact_cement")
    E1, nu1, M2, G2, R, a = _bond()
    Cz, Cx = dem.dvorkin_compliances(E1, nu1, M2, G2, R, a)
    G1, alpha = float(shear_modulus(E1, nu1)), float(a[0] / R[0])
    Sn = fit.normal_stiffness(nu1, CALCITE["nu2"], G2, G1, alpha)
    St = fit.shear_stiffness(G2, G1, nu1, alpha)
    assert 0.5 / Cz[0] == pytest.approx(np.pi * R[0] * M2 * Sn, rel=1e-12)
    assert 0.5 / Cx[0] == pytest.approx(np.pi * R[0] * G2 * St, rel=1e-12)


def test_grain_laws_of_one_bond_are_the_grain_law():
    """The reference and its closed form, per bridge, are grain_law's accurate value and closed form at h0 = 0."""
    E1, nu1, M2, G2, R, a = _bond()
    G1 = float(shear_modulus(E1, nu1))
    Cz, Cx, err_z, err_x = dem.grain_compliances(E1, nu1, M2, G2, R, a)
    normal = grain_law.normal_grain_law(E1, nu1, M2, R[0], a[0], with_dvorkin=False)
    tangential = grain_law.tangential_grain_law(G1, nu1, G2, R[0], a[0], with_dvorkin=False)
    assert Cz[0] == normal.accurate.compliance and Cx[0] == tangential.accurate.compliance
    assert err_z[0] <= 1e-8 and err_x[0] <= 1e-8
    Cz_cf, Cx_cf = dem.grain_closed_form_compliances(E1, nu1, M2, G2, R, a)
    assert Cz_cf[0] == pytest.approx(normal.closed_form.best, rel=1e-15)
    assert Cx_cf[0] == pytest.approx(tangential.closed_form.best, rel=1e-15)
    assert Cz_cf[0] < Cz[0] and Cx_cf[0] < Cx[0]  # at h0 = 0 the closed form is the rigid bond


def test_bulk_and_shear_of_an_isotropic_solid():
    K, G = dem.bulk_shear(2.5e9, 0.25)
    assert K == pytest.approx(2.5e9 / 1.5) and G == pytest.approx(1e9)


def test_uniform_strain_moduli_of_a_cubic_lattice():
    """A simple cubic lattice of spacing L (a periodic cell of 2 x 2 x 2 sites), kn and ks on the bonds to
    the six neighbours: the isotropic part of its uniform-strain stiffness is K = kn/(3 L),
    G = (kn + 1.5 ks)/(5 L) (three bonds of length L per volume L^3)."""
    L, kn, ks = 2.0, 3.0, 1.0
    sites = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)])
    i, j = zip(*[(a, int(np.flatnonzero((sites == (sites[a] + e) % 2).all(axis=1))[0]))
                 for a in range(8) for e in np.eye(3, dtype=int)])
    ds = xr.Dataset(
        {"position": (("particle", "xyz"), (sites + 0.5) * L), "cell": ("xyz", [2 * L] * 3),
         "id1": ("bridge", list(i)), "id2": ("bridge", list(j)),
         "kn": (("law", "bridge"), [[kn] * 24]), "ks": (("law", "bridge"), [[ks] * 24])},
        coords={"law": ["grain"]})
    K, G = dem.uniform_strain_moduli(ds, "grain")
    assert K == pytest.approx(kn / (3 * L), rel=1e-14) and G == pytest.approx((kn + 1.5 * ks) / (5 * L), rel=1e-14)


def _cement_moduli(E, nu, K_em, G_em):
    laws = list(dem.CEMENT_LAWS)
    return xr.Dataset(
        {"E_rel_diff": ("law", np.array(E) / E[-1] - 1), "nu_rel_diff": ("law", np.array(nu) / nu[-1] - 1),
         "K_em_rel_diff": ("law", np.array(K_em) - 1), "G_em_rel_diff": ("law", np.array(G_em) - 1),
         "K": ("law", [2.0, 1.0, 1.0]), "G": ("law", [1.5, 1.0, 1.0]),
         "K_uniform_strain": ("law", np.array(K_em)), "G_uniform_strain": ("law", np.array(G_em)),
         **_exact_yade_fields(laws, 3e-4)},
        coords={"law": laws, "axis": ["x", "y", "z"]},
        attrs={"particles": 10, "bridges": 20, "reference_law": "grain", "alpha_min": 0.2, "alpha_max": 0.3,
               "Lambda_n": 0.8, "Lambda_t": 0.2, "grain_error_max": 1e-11, "grain_error_tangential_max": 1e-11,
               "gap_over_r_mean_max": 0.15, "coordination": 4.6, "porosity": 0.5,
               "yade_unbalanced_threshold": 1e-5})


def test_cement_judges_cover_the_ledger():
    records = dem.judge_cement_claims(
        _cement_moduli([1.2, 1.03, 1.0], [0.2, 0.201, 0.2], [1.3, 1.05, 1.04], [1.5, 1.3, 1.2]), "moduli.nc")
    assert {r["id"] for r in records} == set(claims.ledger("dem", "cement"))
    verdicts = {r["id"]: r["verdict"] for r in records}
    assert verdicts == {"dem-cement-dvorkin-5pct": "reproduced", "dem-cement-dvorkin-1pct": "not reproduced",
                        "dem-cement-closed-form": "not reproduced", "dem-cement-effective-medium": "not reproduced",
                        "dem-cement-exact-yade": "reproduced"}


def test_cement_judges_need_both_moduli():
    """E within 1 % is not enough when nu is not; the effective medium within 10 % in K and G reproduces."""
    records = dem.judge_cement_claims(
        _cement_moduli([1.04, 1.005, 1.0], [0.2, 0.21, 0.2], [1.1, 1.05, 1.04], [1.2, 1.08, 1.2]), "moduli.nc")
    verdicts = {r["id"]: r["verdict"] for r in records}
    assert verdicts == {"dem-cement-dvorkin-5pct": "reproduced", "dem-cement-dvorkin-1pct": "not reproduced",
                        "dem-cement-closed-form": "reproduced", "dem-cement-effective-medium": "reproduced",
                        "dem-cement-exact-yade": "reproduced"}
