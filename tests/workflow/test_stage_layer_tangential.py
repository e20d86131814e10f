"""The tangential layer model's held-out validation chunks, their gathering and judge, at a coarse mesh."""

import numpy as np
import pytest

from bindercontact.replication import claims, sweeps
from bindercontact.replication.stages.layer import tangential as lt

BOX = dict(n_points=3, seed=5, h0_over_a_range=(0.01, 0.25), nu2_range=(0.0, 0.45), log10_ratio_range=(-2.0, 2.0),
           d_range=(0.0, 0.9), nu1_range=(0.0, 0.4), grading=0.35, L=1000.0, modes=4, lens_modes=1,
           mode_study=(2, 4))


def test_chunks_gather_into_the_held_out_set_and_are_judged():
    parts = [lt.layer_tangential_validation_dataset(**BOX, chunk=c, n_chunks=2) for c in (1, 0)]
    ds = sweeps.gather(*parts, dim="point")
    assert list(ds.point.values) == [0, 1, 2]
    drawn = lt.draw_points(3, 5, BOX["h0_over_a_range"], BOX["nu2_range"], BOX["log10_ratio_range"], BOX["d_range"],
                           BOX["nu1_range"])
    assert np.array_equal(ds.h0.values, drawn["h0"])
    for name, var in {**ds.data_vars, **ds.coords}.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    assert np.all(np.abs(ds.rel_error) < 0.005)
    assert np.all(ds.rel_error_reduced < 0)  # the reduced model is too stiff
    records = lt.judge_layer_tangential_claims(ds, "adequacy_layer_tangential.nc")
    merged = claims.merge("layer", records, "tangential")
    assert {r["id"] for r in merged} == set(claims.ledger("layer", "tangential"))


def test_chunk_out_of_range_is_refused():
    with pytest.raises(ValueError, match="chunk"):
        lt.layer_tangential_validation_dataset(**BOX, chunk=2, n_chunks=2)
