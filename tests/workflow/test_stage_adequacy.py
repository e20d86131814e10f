"""The adequacy stage on a tiny grid: structure, physics it must show, the claims, the map."""

import numpy as np
import pytest
import xarray as xr

from bindercontact.replication import claims, io
from bindercontact.replication.stages import adequacy as sa

TINY = dict(
    h0_over_a=[0.05, 0.2], nu2=[0.0, 0.4], stiffness_ratio=[0.1, 10.0], d=[0.0],
    thin_h0_over_a=[0.01, 0.02, 0.04], convergence_point=dict(h0_over_a=0.1, nu2=0.3, stiffness_ratio=1.0, d=0.25),
    gradings=[0.35, 0.5], radii=[30.0, 100.0], grading=0.5, check_grading=0.35,
    nu1=0.2, L=1000.0, convergence_L_grading=0.25,
)


@pytest.fixture(scope="module")
def ds():
    return sa.adequacy_dataset(**TINY)


def test_every_variable_is_described(ds, tmp_path):
    io.check_metadata(ds)
    path = io.write_dataset(ds, tmp_path / "adequacy.nc", config=TINY)
    back = io.read_dataset(path)
    assert set(back.data_vars) == set(ds.data_vars)
    assert back.C_fem.dims == ("h0", "nu2", "stiffness_ratio", "d")


def test_relative_errors_are_against_fem(ds):
    assert np.allclose(ds.rel_error, ds.C_model / ds.C_fem - 1, rtol=0, atol=1e-15)
    rel = ds.C_fem_error  # relative, as every *_with_error reports it
    assert (rel > 0).all() and (rel < 0.01).all()  # below the smallest tolerance the stage judges at


def test_at_nu2_zero_both_binder_moduli_agree(ds):
    # nu2 = 0: constrained modulus = Young's modulus = 2 G2, so the two reduced models coincide
    at0 = ds.C_model.sel(nu2=0.0)
    assert np.allclose(at0.sel(model=sa.COMPARED[0]), at0.sel(model=sa.COMPARED[1]), rtol=1e-12)
    assert np.abs(ds.thin_error.sel(nu2=0.0)).max() < 1e-12  # uniaxial strain is exact there


def test_thin_layer_limit_picks_the_constrained_modulus(ds):
    M2, Y2 = sa.binder_moduli(1.0, 0.4)
    h = ds.h0_thin.values
    e_M = ds.thin_error.sel(modulus="M2", nu2=0.4).values
    e_Y = ds.thin_error.sel(modulus="Young's", nu2=0.4).values
    assert abs(sa.extrapolate_to_zero(h, e_M)) < 1e-3
    assert sa.extrapolate_to_zero(h, e_Y) == pytest.approx(Y2 / M2 - 1, abs=1e-3)
    assert np.all(np.diff(e_M) > 0)  # grows with h0


def test_punch_checks(ds):
    assert float(ds.punch_frictionless_fem) == pytest.approx(float(ds.punch_frictionless_exact), rel=1e-3)
    assert float(ds.punch_bonded_fem) == pytest.approx(float(ds.punch_bonded_exact), rel=1e-3)
    assert float(ds.punch_with_constrained_E1) < float(ds.punch_frictionless_exact)


def test_judged_claims_cover_the_ledger(ds):
    records = sa.judge_adequacy_claims(ds, "adequacy.nc")
    merged = claims.merge("adequacy", records)
    verdicts = {r["id"]: r["verdict"] for r in merged}
    assert verdicts["adequacy-E1-modulus"] == "erratum"
    assert verdicts["adequacy-E2-modulus"] == "reproduced"
    assert verdicts["adequacy-thin-layer-h0"] == "reproduced"
    assert verdicts["adequacy-nu2-through-E2"] == "not reproduced"
    assert verdicts["adequacy-normal-pressure-only"] == "not reproduced"  # 5.1 % at nu1 = 0.2
    by_id = {r["id"]: r for r in merged}
    assert by_id["adequacy-E1-modulus"]["explanation"].startswith("In (6), E1 must be Young's modulus")


def test_thin_layer_limit_of_uniaxial_strain(ds):
    M2, Y2 = sa.binder_moduli(1.0, ds.nu2.values)
    np.testing.assert_array_equal(ds.thin_error_limit.sel(modulus="M2"), 0.0)
    np.testing.assert_allclose(ds.thin_error_limit.sel(modulus="Young's"), Y2 / M2 - 1, rtol=1e-15)


def _synthetic_sweep(errors, fem_rel_error):
    """A one-axis sweep with prescribed relative errors of the three compared models."""
    n = len(errors)
    C = np.ones((n, 1, 1, 1))
    err = np.asarray(errors, float).T.reshape(3, n, 1, 1, 1)
    return xr.Dataset(
        {"C_fem": (("h0", "nu2", "stiffness_ratio", "d"), C),
         "C_fem_error": (("h0", "nu2", "stiffness_ratio", "d"), np.full(C.shape, fem_rel_error)),
         "rel_error": (("model", "h0", "nu2", "stiffness_ratio", "d"), err),
         "C_model": (("model", "h0", "nu2", "stiffness_ratio", "d"), 1 + err)},
        coords={"h0": np.arange(1, n + 1) / 10, "nu2": [0.3], "stiffness_ratio": [1.0], "d": [0.0],
                "model": list(sa.COMPARED)},
    )


def test_validity_domain_stops_at_the_first_failure():
    sweep = _synthetic_sweep([(0.001, 0, 0), (0.02, 0, 0), (0.001, 0, 0)], fem_rel_error=0.0)
    assert sa.validity_domain(sweep, 0.01) == {"nu2=0.3": 0.1}
    assert sa.validity_domain(sweep, 0.05) == {"nu2=0.3": 0.3}
    assert sa.validity_domain(sweep, 0.0001) == {"nu2=0.3": 0.0}


def test_cost_dataset_orders_the_models():
    cost = sa.cost_dataset(dict(h0_over_a=0.1, nu2=0.3, stiffness_ratio=1.0, d=0.0), nu1=0.2, grading=0.5,
                           target_grading=0.5, L=1000.0, repeats_closed=5, repeats_reduced=2, repeats_fem=1)
    io.check_metadata(cost)
    s = cost.seconds_per_point.values
    assert np.all(s > 0)
    assert s[0] < s[1] < s[2]  # closed form, reduced model, FEM (new geometry)
    assert s[3] < s[2]  # a cached geometry skips meshing and assembly
