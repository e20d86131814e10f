"""The rotation stage's twisting dataset and its judge on the tiny config (coarse mesh): metadata,
claims coverage, the verdicts on the FEM's known limits, and the verdict logic on altered data."""

import numpy as np
import pytest

from bindercontact.replication import claims, io
from bindercontact.replication.stages import rotation as R

from pipeline import tiny_config


@pytest.fixture(scope="module")
def twisting(tmp_path_factory):
    cfg = tiny_config()["rotation"]["twisting"]
    ds = R.twisting_dataset(**cfg)
    io.check_metadata(ds)
    path = io.write_dataset(ds, tmp_path_factory.mktemp("rotation") / "twisting.nc", config=cfg)
    return io.read_dataset(path), str(path)


def verdicts(ds, path="twisting.nc") -> dict:
    return {r["id"]: r for r in claims.merge("rotation", R.judge_twisting_claims(ds, path))}


def test_dataset_has_every_part_with_units(twisting):
    ds, _ = twisting
    for name, var in {**ds.data_vars, **ds.coords}.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    assert ds.C_fem.dims == ("h0", "d", "stiffness_ratio") and ds.C_fem.size == 8
    assert list(ds.d_rigid.values) == [0.0, 0.9]
    np.testing.assert_allclose(ds.C_closed_form, ds.C1t + ds.C2t, rtol=1e-14)
    assert float(ds.C_fem_error.max()) < 1e-3  # grading 0.35: about 2e-4 (fem.torsion's docstring)


def test_every_claim_is_judged_with_its_evidence(twisting):
    ds, path = twisting
    judged = verdicts(ds, path)
    assert set(judged) == set(claims.ledger("rotation"))
    assert all(r["evidence"] == path for r in judged.values())


def test_the_fem_meets_its_limits_and_the_closed_form_misses_5pct(twisting):
    """The FEM's limits and convergence hold at the coarse mesh; the closed form is off by
    8.8 % at h0/a = 0.25, d = 0.9, G1/G2 = 0.01 (fem.torsion's tests), beyond 1 % and 5 %."""
    ds, _ = twisting
    judged = verdicts(ds)
    for cid in ("twist-fem-reissner-sagoci", "twist-fem-thin-layer", "twist-fem-convergence"):
        assert judged[cid]["verdict"] == "reproduced", (cid, judged[cid]["measured"])
    for cid in ("twist-closed-form-1pct", "twist-closed-form-5pct"):
        assert judged[cid]["verdict"] == "not reproduced", (cid, judged[cid]["measured"])
    worst = judged["twist-closed-form-5pct"]["measured"]
    assert worst["max |error|"] == pytest.approx(0.0876, abs=2e-3)
    assert {k: worst["at"][k] for k in ("h0/a", "d", "G1/G2")} == {"h0/a": 0.25, "d": 0.9, "G1/G2": 0.01}
    assert judged["twist-fem-thin-layer"]["measured"]["max |FEM/C1t - 1|, d = 0"] < 1e-12
    order, = judged["twist-fem-thin-layer"]["measured"]["observed order"].values()
    assert order == pytest.approx(2.0, abs=0.1)


def test_verdicts_follow_the_numbers(twisting):
    """Altered datasets: the stiff binder off its limit, the flat layer off the exact shear,
    a refinement that lowers the compliance, and a closed form within 1 % everywhere."""
    ds, _ = twisting
    off = ds.copy(deep=True)
    off["C_stiff_fem"] = ds.C_stiff_limit * (1 + 3 * float(ds.C_stiff_fem_error))
    off["C_rigid_fem"] = ds.C_rigid_fem * (1 + 1e-8)
    finest = off.grading.values.argmin()
    off["C_convergence"] = ds.C_convergence.copy(data=np.where(np.arange(off.sizes["grading"]) == finest,
                                                               float(ds.C_convergence.min()) * (1 - 1e-6),
                                                               ds.C_convergence.values))
    off["rel_error"] = ds.rel_error * 0 + 1e-3
    judged = verdicts(off)
    for cid in ("twist-fem-reissner-sagoci", "twist-fem-thin-layer", "twist-fem-convergence"):
        assert judged[cid]["verdict"] == "not reproduced", cid
    assert judged["twist-fem-convergence"]["measured"]["from below"] is False
    for cid in ("twist-closed-form-1pct", "twist-closed-form-5pct"):
        assert judged[cid]["verdict"] == "reproduced", cid


def test_observed_orders_and_change_ratios():
    assert R.observed_orders([0.01, 0.02, 0.04], [1e-4, 4e-4, 1.6e-3]) == pytest.approx(
        {"h0/a=0.01 to 0.02": 2.0, "h0/a=0.02 to 0.04": 2.0})
    steps, ratios = R.successive_change_ratios([1.0, 1.4, 1.5, 1.525])
    np.testing.assert_allclose(steps, [0.4, 0.1, 0.025])
    np.testing.assert_allclose(ratios, [4.0, 4.0])
