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


def _moduli(E):
    laws = list(dem.LAWS)
    return xr.Dataset(
        {"E_rel_diff": ("law", np.array(E) / E[-1] - 1),
         "seconds_per_bridge": ("law", [1e-7, 2e-7, 5e-7, 2e-6, 1e-2]),
         "law_seconds": ("law", [1e-4, 2e-4, 5e-4, 2e-3, 10.0]), "yade_seconds": ("law", [20.0] * 5)},
        coords={"law": laws}, attrs={"particles": 10, "bridges": 20, "reference_law": "layer",
                                     "bridges_outside_box": 0, "h0_over_a_max": 0.2, "layer_error_max": 1e-4,
                                     "layer_error_tangential_max": 2e-4})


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
                        "dem-law-cost": "reproduced"}
