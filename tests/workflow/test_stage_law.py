"""The law stage: the contact law that chooses its model, on its model-choice map."""

import numpy as np

from bindercontact.replication.stages import law


def test_model_choice_serves_within_each_tolerance_and_costlier_for_tighter_ones():
    ds = law.model_choice_dataset(tolerances=(0.3, 0.01), nu2=[0.0, 0.45], h0_over_a_range=(0.01, 0.1), n_h0_over_a=2,
                                  log10_ratio_range=(1.0, 2.0), n_log10_ratio=2, d=0.25, nu1=0.2)
    assert ds.model_index.dims == ("problem", "tol", "nu2", "h0", "ratio")
    assert bool((ds.bound <= ds.tol).all())
    assert bool((ds.model_index.sel(tol=0.01) >= ds.model_index.sel(tol=0.3)).all())
    assert "fem" not in ds.model.values[np.unique(ds.model_index.values)]  # thin binders: the layer model suffices
