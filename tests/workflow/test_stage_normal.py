"""The normal stage's datasets and claims on tiny configurations."""

import numpy as np
import pytest

from bindercontact import closed_form as cf
from bindercontact.reduced import normal as nm
from bindercontact.replication import claims, io
from bindercontact.replication.stages import normal as sn
from bindercontact.replication.sweeps import ratio_grid

TINY_METHODS = {"accurate": {}, "paper": {"N": 10, "M": 2}, "paper-exact-kernel": {"N": 10, "M": 2}}
SCENE = {"h0_over_a": 0.25, "nu1": 0.2}
REFERENCE = {"levels": 20, "order": 18, "coarse": 2}


@pytest.fixture(scope="module")
def sweep():
    return sn.sweep_dataset(stiffness_ratio=[0.1, 1.0, 10.0], d=(0.0, 0.5), methods_resolution=TINY_METHODS,
                            extreme_stiffness_ratio=(1e-7, 1e-5, 1e5, 1e7), **SCENE)


@pytest.fixture(scope="module")
def convergence():
    """The convergence study with the points the scheme claims read (data/claims/normal.yaml)."""
    return sn.convergence_dataset(stiffness_ratio=[0.01, 1.0], d=0.25, N_values=(10, 20, 40, 80, 160, 320),
                                  M_values=(4,), pz_M=4, accurate_steps=(3, 5, 7), reference=REFERENCE, **SCENE)


def _no_timings(ds):
    assert not [n for n, v in ds.variables.items() if v.attrs.get("units") == "s"]
    assert "contains_timings" not in ds.attrs


def test_sweep_dataset_is_self_describing_and_consistent(sweep):
    io.check_metadata(sweep)
    _no_timings(sweep)
    assert sweep.C.dims == ("scheme", "d", "ratio") and list(sweep.scheme.values) == list(TINY_METHODS)
    np.testing.assert_allclose(sweep.C_norm, sweep.C / sweep.C_ref, rtol=1e-15)
    np.testing.assert_array_equal(sweep.rel_dev.sel(scheme="accurate"), 0.0)
    np.testing.assert_allclose(sweep.C_ref, 1.0 / sweep.ratio + 1.0, rtol=1e-15)
    np.testing.assert_allclose(sweep.C_best, sweep.C1z + sweep.C2z, rtol=1e-15)
    C = nm.compliance(sweep.ratio.values[None, :], 0.2, 1.0, h0=0.25, d=sweep.d.values[:, None], a=1.0)
    np.testing.assert_allclose(sweep.C.sel(scheme="accurate"), C, rtol=1e-13)
    assert bool(sweep.converged.all()) and float(sweep.error_estimate.max()) < 1e-10
    up = cf.normal_compliance(1.0, 0.2, 1.0, h0=0.25, d=0.5, estimate="upper", H_source="paper", a=1.0)
    assert float(sweep.C_upper.sel(H_source="paper", d=0.5, ratio=1.0)) == pytest.approx(float(up), rel=1e-14)


def test_sweep_limits_shrink_with_the_small_parameter(sweep):
    small = sweep.dev_C_rigid_binder.sel(ratio_extreme=[1e-7, 1e-5])
    big = sweep.dev_C_rigid_particle.sel(ratio_extreme=[1e7, 1e5])
    assert bool((small.isel(ratio_extreme=0) < small.isel(ratio_extreme=1) / 50).all())
    assert bool((big.isel(ratio_extreme=0) < big.isel(ratio_extreme=1) / 50).all())


def test_sweep_judge_covers_the_main_set(sweep, tmp_path):
    records = sn.judge_sweep_claims(sweep, "results/normal/sweep.nc")
    by_id = {r["id"]: r for r in claims.merge("normal", records)}
    assert set(by_id) == set(claims.ledger("normal"))
    for cid in ("premise-pr-increasing", "eq31-upper-bound", "eq39-lower-bound", "eq44-best-between-bounds",
                "eq17-rigid-particle-limit", "eq22-rigid-binder-limit"):
        assert by_id[cid]["verdict"] == "reproduced", (cid, by_id[cid]["detail"])
    assert by_id["Fig4-agreement"]["measured"]["max |best/C - 1|"] > 0.01
    assert by_id["eq31-upper-bound"]["explanation"]  # the fixed text comes from the ledger
    assert {r["evidence"] for r in by_id.values()} == {"results/normal/sweep.nc"}
    claims.write_claims("normal", records, tmp_path / "claims_normal.json")


def test_scheme_judge_reads_the_convergence_study(sweep, convergence):
    records = sn.judge_scheme_claims(sweep, convergence, "sweep.nc", "convergence.nc")
    by_id = {r["id"]: r for r in claims.merge("normal", records, "scheme")}
    assert by_id["A-stability"]["verdict"] == "reproduced"
    assert by_id["A-stability"]["explanation"].startswith("The changes shrink steadily")
    orders = by_id["conclusions-singularity-care"]["measured"]
    assert by_id["conclusions-singularity-care"]["verdict"] == "reproduced"
    assert all(1.0 < o < 2.0 for v in orders.values() for o in v)
    bias = by_id["FigA-numerics-exact"]
    assert bias["verdict"] == "not reproduced" and bias["evidence"] == "sweep.nc, convergence.nc"
    assert 0.03 < bias["measured"]["N -> inf limit at E1/E2 = 0.01"] < 0.05  # the I_a bias, not a discretization error
    # the Richardson limit is built from the file's numbers
    c = convergence.C_paper.sel(kernel="approx", M=4, ratio=0.01, N=[160, 320]).values
    ref = float(convergence.C_reference.sel(ratio=0.01))
    assert bias["measured"]["N -> inf limit at E1/E2 = 0.01"] == pytest.approx((2 * c[1] - c[0]) / ref - 1, rel=1e-11)


def test_scheme_judge_without_the_points_it_reads(sweep):
    small = sn.convergence_dataset(stiffness_ratio=[1.0], d=0.25, N_values=(10, 20), M_values=(1,), pz_M=1,
                                   accurate_steps=(3, 5), reference=REFERENCE, **SCENE)
    records = claims.merge("normal", sn.judge_scheme_claims(sweep, small, "s.nc", "c.nc"), "scheme")
    assert {r["verdict"] for r in records} == {"cannot be checked"}


def test_errata_dataset_and_claims(tmp_path):
    ds = sn.errata_dataset(stiffness_ratio=1.0, d=0.25, N=10, M=2, a=2.0, pz_N=(10, 20), **SCENE)
    io.check_metadata(ds)
    _no_timings(ds)
    assert (abs(ds.rel_change) > 1e-3).all() and (ds.rel_change_pz < 0).all()
    base = float(nm.compliance(1.0, 0.2, 1.0, h0=0.25, d=0.25, method="paper", N=10, M=2, a=1.0))
    assert float(ds.C_intended.sel(variant="no-rho")) == pytest.approx(base, rel=1e-13)
    path = io.write_dataset(ds, tmp_path / "errata.nc", config={"test": 1})
    records = claims.merge("normal", sn.judge_errata_claims(io.read_dataset(path), path), "errata")
    assert {r["verdict"] for r in records} == {"erratum"}
    assert {r["evidence"] for r in records} == {str(path)}


def test_errata_variants_change_the_compliance():
    def C(variant, h0=0.25, a=1.0):
        return sn.appendix_a_variant(1.0, 0.2, h0, 0.25, 10, 2, variant, a)

    base = C("intended")
    # Delta = a/(2N) makes the intended scheme independent of a at fixed h0/a, E1/E2
    assert 2.0 * C("intended", h0=0.5, a=2.0) == pytest.approx(base, rel=1e-13)
    for variant in ("no-rho", "literal-delta", "column-sums", "literal-pz"):
        a = 2.0 if variant == "literal-delta" else 1.0
        assert abs(C(variant, a=a) / C("intended", a=a) - 1) > 1e-3


def test_convergence_dataset_tiny():
    ds = sn.convergence_dataset(stiffness_ratio=[1.0], d=0.25, N_values=(10, 20, 40), M_values=(1, 4), pz_M=4,
                                accurate_steps=(3, 5, 7), reference=REFERENCE, **SCENE)
    io.check_metadata(ds)
    _no_timings(ds)
    err = np.abs(ds.rel_error_accurate.sel(ratio=1.0).values)
    assert np.all(np.diff(err) < 0) and err[-1] < 1e-9
    order = ds.order_vs_reference.sel(kernel="exact", M=4, ratio=1.0).values
    assert np.isnan(order[-1]) and np.all((order[:-1] > 1.0) & (order[:-1] < 2.0))
    assert bool(np.isnan(ds.order_self.isel(N=slice(-2, None))).all())
    bias = ds.rel_error_paper.sel(kernel="approx", M=4, ratio=1.0, N=40)
    assert 0.02 < float(bias) < 0.05


def test_stability_dataset_tiny():
    ds = sn.stability_dataset(stiffness_ratio=[1e-6, 1.0, 1e6], h0_over_a=(0.01,), d=(0.0, 0.999), nu1=0.2,
                              paper_N=10, paper_M=2, gauss_N=(10, 40), gauss_M=(1, 2),
                              coarse_resolution={"levels": 4, "order": 4}, reference=REFERENCE)
    io.check_metadata(ds)
    _no_timings(ds)
    assert bool(ds.converged_accurate.all()) and float(abs(ds.rel_error_accurate).max()) < 1e-12
    assert not bool(ds.converged_coarse.all())
    assert bool((ds.error_estimate_coarse >= abs(ds.rel_error_coarse)).all())
    g = ds.gauss_identity_error
    assert float(g.sel(gauss_M=1, gauss_N=10)) > float(g.sel(gauss_M=2, gauss_N=40)) > 1e-5
    assert float(ds.accurate_identity_error) < 1e-14
    assert float(ds.layer_cells.sel(ratio=1e-6).max()) < 1e-3


def test_cost_dataset_tiny():
    ds = sn.cost_dataset(stiffness_ratio=1.0, d=0.25, repeats=1, cold_repeats=1, accurate_steps=(3, 6), paper_N=(10,),
                         paper_M=4, generic_steps=(3,), targets=(1e-6, 1e-4), reference=REFERENCE,
                         sweep_stiffness_ratio=[0.1, 1.0, 10.0], sweep_d=[0.0, 0.5], sweep_repeats=1, **SCENE)
    io.check_metadata(ds)
    assert ds.attrs["contains_timings"] == 1
    assert set(ds.family.values) >= {"accurate", "accurate (verified)", "paper", "paper-exact-kernel",
                                     "nystrom-quad", "closed form (best)"}
    assert bool((ds.time_first > 0).all() and (ds.time_per_point > 0).all())
    reached = ds.reached.sel(method_family="accurate")
    assert bool(reached.all())
    assert not bool(ds.reached.sel(method_family="paper").any())  # the I_a bias: never 1e-4
    assert np.isnan(ds.time_to_target_first.sel(method_family="paper")).all()


@pytest.mark.parametrize("bad", [{"lo": 1.0, "hi": 0.1, "n": 3}, {"lo": 0.1, "hi": 1.0, "n": 1}, [], [1.0, -1.0]])
def test_ratio_grid_rejects_bad_grids(bad):
    with pytest.raises(ValueError, match="ratios"):
        ratio_grid(bad)


def test_ratio_grid_log_spacing():
    np.testing.assert_allclose(ratio_grid({"lo": 1e-2, "hi": 1e2, "n": 5}), [1e-2, 1e-1, 1, 10, 100])


def test_sweep_requires_accurate():
    with pytest.raises(ValueError, match="accurate"):
        sn.sweep_dataset(stiffness_ratio=[1.0], d=[0.0], methods_resolution={"paper": {}},
                         extreme_stiffness_ratio=[1e6], **SCENE)
