"""The tangential stage's datasets and claims on tiny configurations: metadata, claims coverage, verdict logic."""

import numpy as np
import pytest

from bindercontact.replication import claims, io
from bindercontact.replication.stages import tangential as S
from bindercontact.replication.sweeps import ratio_grid


def _timed_variables(ds):
    return [n for n, v in ds.data_vars.items() if v.attrs.get("units") == "s"]


def _roundtrip(ds, tmp_path, name):
    io.check_metadata(ds)
    path = io.write_dataset(ds, tmp_path / f"{name}.nc", config={"test": name})
    return io.read_dataset(path), path


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    ds = S.sweep_dataset(stiffness_ratio=[1e-2, 1.0, 1e2], d=(0.0, 0.5), h0_over_a=0.25, nu1=0.2,
                         extreme_stiffness_ratio=(1e-5, 1e-4, 1e4, 1e5), resolution={})
    return _roundtrip(ds, tmp_path_factory.mktemp("sweep"), "sweep")


def test_sweep_dataset_and_claims(sweep):
    ds, path = sweep
    assert not _timed_variables(ds)
    assert bool(ds.converged.all()) and float(ds.error_estimate.max()) < 1e-8
    records = S.judge_sweep_claims(ds, path)
    merged = claims.merge("tangential", records)  # every claim of the main set exactly once
    verdict = {r["id"]: r["verdict"] for r in merged}
    for cid in ("eq35-upper-bound", "eq41-lower-bound", "eq45-best-between-bounds", "premise-qrho-increasing",
                "eq18-rigid-particle-limit", "eq23-rigid-binder-limit"):
        assert verdict[cid] == "reproduced", cid
    worst = float(abs(ds.best_rel_dev).max())
    tol = claims.criterion("Fig4-tangential-agreement", "max_rel_dev")
    assert verdict["Fig4-tangential-agreement"] == ("reproduced" if worst <= tol else "not reproduced")
    # the closed forms in the file are the paper's formulas
    C1, C2 = ds.C1x.values[:, None], ds.C2x.values[None, :]
    np.testing.assert_allclose(ds.C_best, C1 + C2, rtol=1e-14)
    np.testing.assert_allclose(ds.C_ref, 1 / ds.ratio + 1, rtol=1e-14)


def test_coupling_dataset_and_claim(tmp_path):
    ds = S.coupling_dataset(nu1=(0.0, 0.02, 0.05, 0.3), stiffness_ratio=(1.0,), d=(0.5,), h0_over_a=0.25,
                            fit_max_nu=0.05, resolution={})
    ds, path = _roundtrip(ds, tmp_path, "coupling")
    assert float(abs(ds.rel_diff.sel(nu1=0.0)).max()) < 1e-14  # the models coincide at nu1 = 0
    (record,) = claims.merge("tangential", S.judge_coupling_claims(ds, path), "coupling")
    assert record["verdict"] == ("reproduced" if abs(float(ds.exponent.max()) - 2) <= 0.1 else "not reproduced")
    with pytest.raises(ValueError, match="fit_max_nu"):
        S.coupling_dataset(nu1=(0.0, 0.2), stiffness_ratio=(1.0,), d=(0.0,), h0_over_a=0.25, fit_max_nu=0.1,
                           resolution={})


def test_derivation_dataset_and_claims(tmp_path):
    ds = S.derivation_dataset(stiffness_ratio=1.0, h0_over_a=0.25, d=(0.5,), nu1=0.2, rho_points=(0.3, 0.9),
                              phi_points=(0.0, 0.5 * np.pi), nu_points=(0.0, 0.3), resolution={},
                              hemisphere_radii=(0.5, 2.0), mindlin_r=(0.0, 0.5, 0.999), n_angle=512)
    ds, path = _roundtrip(ds, tmp_path, "derivation")
    judged = claims.merge("tangential", S.judge_derivation_claims(ds, path), "derivation")
    verdict = {r["id"]: r["verdict"] for r in judged}
    assert verdict == {
        "eq12-13-cerruti-prefactor": "reproduced", "eq25-mindlin-exact": "reproduced",
        "eq29-missing-weight": "erratum", "eq33-two-pi": "erratum", "eq33-inequality": "reproduced",
        "eq34-coefficient": "erratum", "eq37-Pz": "erratum",
    }


def test_fx_direct_limits():
    """f_x at rho = 0, d = 0 is 2 pi (the disk's potential at its centre, a/h0 units)."""
    assert float(S.fx_direct(0.0, 0.0, 0.0, 0.0, 64)) == pytest.approx(2 * np.pi, rel=1e-14)
    # nu mixes in cos^2 beta: at rho = 0 the angular average of (1 - nu) + nu cos^2 is 1 - nu/2
    assert float(S.fx_direct(0.0, 0.3, 0.4, 0.0, 64)) == pytest.approx(2 * np.pi * (1 - 0.2), rel=1e-14)


def test_convergence_and_cost_datasets(tmp_path):
    case = {"stiffness_ratio": 1.0, "h0_over_a": 0.25, "d": 0.5, "nu1": 0.2}
    ref = {"levels": 12, "order": 10}
    conv = S.convergence_dataset(cases=[case], levels=(4, 8), orders=(5, 8), fixed_order=8, fixed_levels=10,
                                 modes=(1, 2), mesh_modes=2, modes_reference=4, reference=ref)
    conv, _ = _roundtrip(conv, tmp_path, "convergence")
    assert not _timed_variables(conv)
    assert (conv.err_levels.isel(levels=1) < conv.err_levels.isel(levels=0)).all()
    assert (conv.err_modes.isel(modes=1) < conv.err_modes.isel(modes=0)).all()
    cost = S.cost_dataset(case=case, resolutions=((4, 6), (6, 8)), repeats=1, point_stiffness_ratio=[1.0],
                          reference=ref)
    cost, _ = _roundtrip(cost, tmp_path, "cost")
    assert cost.attrs["contains_timings"] == 1
    assert set(_timed_variables(cost)) == {"cold_time", "solve_time", "assembly_time", "point_time"}
    assert (cost.error.isel(resolution=1) < cost.error.isel(resolution=0)).all()


def test_grids_and_cases_are_validated():
    with pytest.raises(ValueError, match="ratios"):
        ratio_grid({"lo": 1.0, "hi": 0.1, "n": 3})
    with pytest.raises(ValueError, match="ratios"):
        ratio_grid([1.0, -2.0])
    conv = dict(levels=(4, 8), orders=(5, 8), fixed_order=8, fixed_levels=10, modes=(1, 2), mesh_modes=2,
                modes_reference=4, reference={"levels": 12, "order": 10})
    with pytest.raises(ValueError, match="allowed keys"):
        S.convergence_dataset(cases=[{"stiffness_ratio": 1.0}], **conv)
    with pytest.raises(ValueError, match="modes_reference"):
        S.convergence_dataset(cases=[{"stiffness_ratio": 1.0, "h0_over_a": 0.25, "d": 0.5, "nu1": 0.2}],
                              **(conv | {"modes_reference": 2}))
