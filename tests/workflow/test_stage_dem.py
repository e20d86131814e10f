"""The DEM stage without YADE: the bridge rule, the moduli from three strain states, the judges."""

import numpy as np
import pytest
import xarray as xr

from bindercontact.replication import claims
from bindercontact.replication.stages import dem


def test_bridge_geometry_holds_the_volume_and_the_profile():
    """The stage's bridges are the library's (bindercontact.geometry.bridge)."""
    from bindercontact.geometry import bridge

    R1, R2, gap = np.array([1.0, 1.3]), np.array([0.8, 1.0]), np.array([0.1, 0.02])
    vol = np.array([1e-3, 5e-3])
    b = bridge(R1, R2, gap, volume=vol, d_max=0.9)
    a, h0, d, capped = b.a, b.h0, b.d, b.capped
    R_star = R1 * R2 / (R1 + R2)
    assert np.allclose(h0, gap / 2)
    assert np.allclose(d, a**2 / (4 * R_star * h0))  # parabolic gap g + r^2/(2 R*), halved
    held = 2 * np.pi * h0 * a**2 * (1 + d / 2)
    assert np.allclose(held[~capped], vol[~capped])
    assert capped.tolist() == [False, True]  # the thin film cannot hold the volume below d_max
    assert np.all(held[capped] < vol[capped]) and np.allclose(d[capped], 0.9)


def test_periodic_pairs_cross_the_cell():
    pos = np.array([[0.05, 0.5, 0.5], [0.95, 0.5, 0.5], [0.5, 0.5, 0.5]])
    i, j, g = dem.pairs_within(pos, np.full(3, 0.04), np.ones(3), 0.05)
    assert list(zip(i, j)) == [(0, 1)] and g[0] == pytest.approx(0.1 - 0.08)


def test_moduli_of_an_isotropic_solid():
    E, nu = 2.0e9, 0.25
    lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
    eps = -1e-4
    stress = [np.diag([lam * eps + 2 * mu * eps * (k == m) for k in range(3)]).tolist() for m in range(3)]
    strain = [np.diag([eps * (k == m) for k in range(3)]).tolist() for m in range(3)]
    E_axis, nu_kl, _ = dem.moduli(stress, strain)
    assert np.allclose(E_axis, E) and np.allclose(nu_kl[~np.eye(3, dtype=bool)], nu)


def _exact_yade_fields(laws, agreement):
    """What the exact-against-YADE judge reads: YADE's loading of the reference law beside the exact solve."""
    return {"yade_seconds": 20.0, "solve_seconds": ("law", [2.0] * len(laws)),
            "yade_agreement": agreement, "D_exact_over_yade": ("axis", [agreement, -agreement / 2, 0.0]),
            "E": ("law", [1e9] * len(laws)), "nu": ("law", [0.2] * len(laws)), "E_yade": 1e9 * (1 - agreement),
            "nu_yade": 0.2, "yade_max_unbalanced": 9e-6, "solver_residual": ("law", [1e-10] * len(laws))}


def _moduli(E, agreement=2e-4):
    laws = list(dem.LAWS)
    return xr.Dataset(
        {"E_rel_diff": ("law", np.array(E) / E[-1] - 1),
         "seconds_per_bridge": ("law", [1e-7, 2e-7, 5e-7, 2e-6, 1e-2]),
         "law_seconds": ("law", [1e-4, 2e-4, 5e-4, 2e-3, 10.0]), **_exact_yade_fields(laws, agreement)},
        coords={"law": laws, "axis": ["x", "y", "z"]},
        attrs={"particles": 10, "bridges": 20, "reference_law": "layer", "bridges_outside_box": 0,
               "h0_over_a_max": 0.2, "layer_error_max": 1e-4, "layer_error_tangential_max": 2e-4,
               "yade_unbalanced_threshold": 1e-5})


def test_validated_box_of_the_reference_law():
    """Inside at h0/a = 0.1, d = 0.9; outside at h0/a = 0.5 or d = 0.95 (envelope.BOX)."""
    from bindercontact.replication.stages.dem.bridges import in_validated_box

    inside = in_validated_box(7e10, 0.2, 4e9, 0.25, np.array([0.1, 0.5, 0.1]), np.array([0.9, 0.9, 0.95]), 1.0)
    assert inside.tolist() == [True, False, False]


def test_cheapest_law_per_tolerance():
    ds = _moduli([1.06, 1.03, 1.008, 1.0005, 1.0])
    assert dem.cheapest_law(ds, 0.05) == "corrected"
    assert dem.cheapest_law(ds, 0.01) == "interpolated"
    assert dem.cheapest_law(ds, 0.001) == "layer_interpolated"
    assert dem.cheapest_law(ds, 0.1) == "best"


def test_judges_cover_the_ledger():
    records = dem.judge_dem_claims(_moduli([1.03, 1.02, 1.02, 1.001, 1.0]), "moduli.nc")
    assert {r["id"] for r in records} == set(claims.ledger("dem"))
    verdicts = {r["id"]: r["verdict"] for r in records}
    assert verdicts == {"dem-closed-form-5pct": "reproduced", "dem-closed-form-1pct": "not reproduced",
                        "dem-law-cost": "reproduced", "dem-exact-yade": "reproduced"}


def test_exact_solve_and_yade_must_agree_to_1e3():
    records = dem.judge_dem_claims(_moduli([1.03, 1.02, 1.02, 1.001, 1.0], agreement=2e-3), "moduli.nc")
    verdict = {r["id"]: r["verdict"] for r in records}["dem-exact-yade"]
    assert verdict == "not reproduced"


def _cubic_lattice(n, L, kn, ks):
    """A simple cubic lattice of n^3 sites, spacing L, in its periodic cell, bonds to the six neighbours
    with each law's kn, ks (laws "soft" and "stiff", the latter twice as stiff)."""
    sites = np.array([[x, y, z] for x in range(n) for y in range(n) for z in range(n)])
    index = {tuple(p): k for k, p in enumerate(sites)}
    i, j = zip(*[(k, index[tuple((p + e) % n)]) for k, p in enumerate(sites) for e in np.eye(3, dtype=int)])
    nb = len(i)
    return xr.Dataset(
        {"position": (("particle", "xyz"), (sites + 0.5) * L), "radius": ("particle", np.full(len(sites), 0.45 * L)),
         "cell": ("xyz", [n * L] * 3), "id1": ("bridge", np.array(i)), "id2": ("bridge", np.array(j)),
         "kn": (("law", "bridge"), [[kn] * nb, [2 * kn] * nb]), "ks": (("law", "bridge"), [[ks] * nb, [2 * ks] * nb]),
         "seconds_per_bridge": ("law", [1e-6, 1e-6])},
        coords={"law": ["soft", "stiff"]}, attrs={"reference_law": "soft"})


def test_moduli_of_a_cubic_lattice_from_the_exact_solve():
    """Uniaxial strain along x stretches the x bonds only: D_xx = kn/L, D_xy = 0, so E = kn/L and nu = 0
    (no relaxation); the shear block is ks/(2 L) (engineering shear: each of the two bond directions in
    the plane slides by L/2). YADE's loading (here a stand-in 1e-4 softer on the
    diagonal) is compared on the diagonal."""
    L, kn, ks = 2e-3, 3e6, 1e6
    bridges = _cubic_lattice(3, L, kn, ks)
    stiffness = dem.stiffness_dataset(bridges, 1e-12)
    expected = np.diag([kn / L] * 3 + [ks / (2 * L)] * 3)
    assert np.allclose(stiffness.D.sel(law="soft").values, expected, atol=1e-6 * kn / L)
    assert int(stiffness.rattlers.sel(law="soft")) == 0
    D_yade = np.diag([kn / L] * 3) / (1 + 1e-4)
    loading = xr.Dataset({"D": (("axis_k", "axis"), D_yade), "run_seconds": ("axis", [1.0] * 3),
                          "steps": ("axis", [100] * 3), "unbalanced": ("axis", [9e-6] * 3)},
                         attrs={"law": "soft", "unbalanced": 1e-5})
    ds = dem.law_moduli(bridges, stiffness, loading)
    assert np.allclose(ds.E.values, [kn / L, 2 * kn / L], rtol=1e-9)
    assert np.allclose(ds.nu.values, 0.0, atol=1e-9)
    assert np.allclose(ds.E_rel_diff.values, [0.0, 1.0], atol=1e-9)
    assert float(ds.yade_agreement) == pytest.approx(1e-4, rel=1e-6)
    with pytest.raises(ValueError, match="allowed: the reference law 'soft'"):
        dem.law_moduli(bridges, stiffness, loading.assign_attrs(law="stiff"))
