"""The layer model's held-out validation dataset, chunked and gathered, and its judge."""

import numpy as np
import pytest

from bindercontact.replication import claims, sweeps
from bindercontact.replication.stages.layer import normal as al

BOX = dict(n_points=3, seed=14, h0_over_a_range=(0.01, 0.25), nu2_range=(0.0, 0.45), log10_ratio_range=(-2.0, 2.0),
           d_range=(0.0, 0.9), nu1_range=(0.0, 0.4), grading=0.5, L=1000.0, modes=4, lens_modes=1,
           mode_study=(2, 4))


def test_chunks_gather_into_the_whole_set_and_are_judged():
    parts = [al.layer_validation_dataset(**BOX, chunk=c, n_chunks=2) for c in range(2)]
    ds = sweeps.gather(*parts, dim="point")
    assert list(ds.point.values) == [0, 1, 2]
    drawn = al.draw_points(3, 14, (0.01, 0.25), (0.0, 0.45), (-2.0, 2.0), (0.0, 0.9), (0.0, 0.4))
    assert np.array_equal(ds.h0.values, drawn["h0"])  # the same points however they are chunked
    for name, var in {**ds.data_vars, **ds.coords}.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    assert np.all(np.abs(ds.rel_error) < np.abs(ds.rel_error_reduced))  # closer to FEM than eq. (7)
    merged = claims.merge("layer", al.judge_layer_claims(ds, "normal.nc"))
    assert {r["id"] for r in merged} == set(claims.ledger("layer"))


def test_a_chunk_out_of_range_is_refused():
    with pytest.raises(ValueError, match="chunk=2 is out of range"):
        al.layer_validation_dataset(**BOX, chunk=2, n_chunks=2)
