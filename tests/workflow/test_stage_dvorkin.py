"""The dvorkin stage's builders and judges on tiny settings: metadata, claims coverage, verdict logic."""

import numpy as np
import pytest

from bindercontact.replication import claims, io
from bindercontact.replication.stages import dvorkin as S
from bindercontact.replication.stages.dvorkin import verification as V

GRAIN = {"K": 36.6, "G": 45.0}
CEMENTS = {"clay": {"K": 21.0, "G": 7.0}, "quartz": {"K": 36.6, "G": 45.0}}
FACTORS = dict(grain=GRAIN, cements=CEMENTS, critical_porosity=0.4, coordination=9.0,
               lambdas={"lo": 0.01, "hi": 10.0, "n": 3}, alphas=[0.05, 0.3], sweep_cement_nu=0.25, pressures=[10.0])


def _roundtrip(ds, tmp_path, name):
    io.check_metadata(ds)
    path = io.write_dataset(ds, tmp_path / f"{name}.nc", config={"test": name})
    return io.read_dataset(path), path


@pytest.fixture(scope="module")
def factors(tmp_path_factory):
    return _roundtrip(S.factors_dataset(**FACTORS), tmp_path_factory.mktemp("factors"), "factors")


def test_factors_dataset_and_claims(factors):
    ds, path = factors
    assert "contains_timings" not in ds.attrs
    verdict = {r["id"]: r for r in claims.merge("dvorkin", S.judge_factors_claims(ds, path))}
    for cid in ("dvorkin-conversion", "dvorkin-libraries", "dvorkin-same-model"):
        assert verdict[cid]["verdict"] == "reproduced", (cid, verdict[cid]["measured"])
    # the exact factors respect the rigid-bond bound; the fit leaves it at the box's edges
    assert float((ds.Sn_exact / ds.Sn_rigid).max()) < 1 and float((ds.St_exact / ds.St_rigid).max()) < 1
    assert verdict["dvorkin-rigid-bond-bound"]["verdict"] == "not reproduced"
    err = S.relative_error(ds, "Sn")
    expected = "reproduced" if float(abs(err).max()) <= S.TOLERANCES[1] else "not reproduced"
    assert verdict["dvorkin-Sn-accuracy"]["verdict"] == expected
    # the scene moduli: ours/library = exact/fit factor (the conversion is exact)
    ratio = ds.K_exact / ds.K_open_petro
    np.testing.assert_allclose(ratio, ds.scene_Sn_exact / ds.scene_Sn_fit, rtol=1e-12)


def test_accuracy_table_and_band():
    import xarray as xr

    err = xr.DataArray([[0.2, 0.2, 0.0], [0.0, 0.02, 0.0], [0.2, 0.0, 0.3], [0.0, 0.0, 0.0]],
                       dims=("Lambda", "alpha"), coords={"Lambda": [0.1, 1.0, 3.0, 10.0], "alpha": [0.02, 0.1, 0.3]})
    assert S.accuracy_table(err, 0.05) == {"0.1": [[0.3, 0.3]], "1": [[0.02, 0.3]], "3": [[0.1, 0.1]],
                                           "10": [[0.02, 0.3]]}
    assert S.accuracy_table(err, 0.01)["1"] == [[0.02, 0.02], [0.3, 0.3]]  # runs, not a hull
    assert S.lambda_band(err, 0.05, 0.05) == [[1.0, 1.0], [10.0, 10.0]]
    assert S.lambda_band(err, 0.001, 0.0) == [[10.0, 10.0]]


def test_touching_dataset_and_claims(tmp_path):
    ds = S.touching_dataset(GRAIN, CEMENTS, 0.2, {"lo": 0.1, "hi": 1e6, "n": 5})
    ds, path = _roundtrip(ds, tmp_path, "touching")
    film = ds.d < 1
    assert bool(np.isnan(ds.C_eq7.where(~film)).all()) and not bool(np.isnan(ds.C_eq7.where(film, 0)).any())
    verdict = {r["id"]: r["verdict"] for r in claims.merge("dvorkin", S.judge_touching_claims(ds, path), "touching")}
    assert verdict["touching-connects"] == "reproduced"
    assert verdict["touching-closed-form-log-decay"] == "reproduced"
    assert verdict["touching-binder-term-vanishes"] == "not reproduced"  # touching keeps a binder share
    assert (ds.C_touch > 1).all() and (ds.C_sphere >= ds.C_touch - 1e-12).all()


def test_verification_dataset_and_claims(tmp_path):
    ds = V.verification_dataset(
        nu1=0.2, stiffness_ratio=[1.0], d=[0.5], h0_over_a=0.25, scene={"alpha": 0.2, "Lambda": 0.2},
        h0_over_R=[1e-8, 1e-7], second_points=[{"alpha": 0.3, "Lambda": 0.3}],
        second={"normal_levels": 6, "normal_order": 8, "tangential_levels": 12, "tangential_order": 8,
                "tangential_interior": 4},
        cases=[{"alpha": 0.3, "Lambda": 0.3, "h0_over_R": 0.0}], levels=[16], orders=[10],
        reference={"axis_levels": 18, "rim_levels": 22, "order": 10}, low_stiffness_ratio=[1e-4, 1e-3],
        high_stiffness_ratio=[1e6], axis_lambdas=[10.0, 100.0, 1000.0])
    ds, path = _roundtrip(ds, tmp_path, "verification")
    verdict = {r["id"]: r["verdict"]
               for r in claims.merge("dvorkin", V.judge_verification_claims(ds, path), "verification")}
    for cid in ("spheres-eq7-equivalence", "spheres-film-continuity", "spheres-convergence", "spheres-limits",
                "spheres-axis-layer"):
        assert verdict[cid] == "reproduced", cid
    assert float(abs(ds.second_rel_diff.sel(problem="tangential")).max()) < 1e-10


def test_bad_settings_are_rejected():
    with pytest.raises(ValueError, match=r"alphas: alpha=0.7 .*allowed: alpha <= sqrt"):
        S.factors_dataset(**(FACTORS | {"alphas": [0.1, 0.7]}))
