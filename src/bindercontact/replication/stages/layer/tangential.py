r"""The layer stage's set "tangential": the edge-aware tangential layer model against mode-1 FEM.

Held-out validation of :mod:`bindercontact.layer.tangential`: ``n_points`` joints
drawn at random (seeded) over the box h0/a, nu2, log10(G1/G2), d, nu1 (uniform in
each). No point of this set was used to build or tune the model: it has no fitted
constant, and its error estimate is the mode-truncation difference
``|C(n) - C(n - 2)|/C``. Each point is solved by mode-1 FEM with its error estimate
(:func:`bindercontact.fem.normal.tangential_compliance_with_error`), by the layer model at the
modes of ``mode_study`` (its convergence), and by the reduced vector model
(10)–(14) for comparison. The points are computed in ``n_chunks`` chunks (one job
each), joined along ``point`` by :func:`bindercontact.replication.sweeps.gather`;
all chunks draw the same points from ``seed`` and keep their share
(``numpy.array_split`` of the point indices).

The band: a point is covered when the layer model's error against FEM is at most its
own estimate plus FEM's, ``|C/C_fem - 1| <= estimate + C_fem_error``.

Units: a = 1, G2 = 1, G1 = ratio * G2, so compliances are in units of 1/(a G2).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact.fem import normal as fem
from bindercontact.layer import tangential as layer_tangential
from bindercontact.reduced import tangential
from bindercontact.replication.stages.layer.normal import draw_points, layer_accuracy_claims, layer_comparison_dataset

_ONE = {"units": "1"}
_C_UNITS = {"units": "1/(a G2)"}
_BOX = ("h0", "nu2", "stiffness_ratio", "d", "nu1")


def layer_tangential_validation_dataset(n_points, seed, h0_over_a_range, nu2_range, log10_ratio_range, d_range,
                                        nu1_range, grading, L, modes, lens_modes, mode_study, chunk,
                                        n_chunks) -> xr.Dataset:
    """One chunk of the held-out comparison of the tangential layer model with FEM (module docstring).

    ``*_range``: (low, high) of each coordinate of the box (``log10_ratio_range`` of
    log10(G1/G2)); ``grading``, ``L``: FEM resolution
    (:class:`bindercontact.fem.mesh.Resolution`); ``modes``, ``lens_modes``: the layer
    model served (its estimate from ``modes - 2``); ``mode_study``: the binder modes of
    the convergence study (ascending); ``chunk`` of ``n_chunks`` (0-based): which share
    of the points this call computes.
    """
    if not 0 <= int(chunk) < int(n_chunks):
        raise ValueError(f"chunk={chunk!r} is out of range (allowed: 0 <= chunk < n_chunks = {n_chunks!r})")
    p = draw_points(n_points, seed, h0_over_a_range, nu2_range, log10_ratio_range, d_range, nu1_range)
    idx = np.array_split(np.arange(n_points), int(n_chunks))[int(chunk)]
    p = {k: v[idx] for k, v in p.items()}
    args = (p["stiffness_ratio"], p["nu1"], 1.0, p["nu2"])
    joint = dict(h0=p["h0"], d=p["d"], a=1.0)
    C_fem, C_fem_err = fem.tangential_compliance_with_error(*args, **joint, grading=grading, L=L)
    C, est = layer_tangential.tangential_compliance_with_error(*args, **joint, modes=modes, lens_modes=lens_modes)
    study = np.stack([layer_tangential.tangential_compliance(*args, **joint, modes=m, lens_modes=lens_modes)
                      for m in mode_study]).reshape(len(mode_study), idx.size)
    C_red = np.atleast_1d(tangential.compliance(p["stiffness_ratio"], p["nu1"], 1.0, h0=p["h0"], d=p["d"], a=1.0))
    return layer_comparison_dataset(
        {k: p[k] for k in _BOX}, idx, mode_study, C_fem, C_fem_err, C, est, study, C_red,
        names={"load": "tangential", "compliance": "delta_x/T", "fem": "mode-1 FEM",
               "reduced": "reduced vector model (10)-(14)",
               "ratio": "G1/G2: particle over binder shear modulus",
               "title": "Edge-aware tangential layer model against mode-1 FEM on held-out points"},
        config={"seed": seed, "n_points": int(n_points), "h0_over_a_range": h0_over_a_range, "nu2_range": nu2_range,
                "log10_ratio_range": log10_ratio_range, "d_range": d_range, "nu1_range": nu1_range,
                "fem_grading": grading, "fem_L": L, "modes": modes, "lens_modes": lens_modes},
        extra={"lever_arm": (("point",), p["h0"] * (1.0 + p["d"]), {"units": "a", "long_name": "h(a)/a"})})


def judge_layer_tangential_claims(ds: xr.Dataset, path) -> list[dict]:
    """Verdicts on the tangential layer model's target, its band and its convergence in modes.

    ``ds``: the gathered :func:`layer_tangential_validation_dataset` chunks; ``path``:
    the file it was read from.
    """
    reduced = np.abs(ds.rel_error_reduced.values)
    return layer_accuracy_claims(ds, path, "tangential", "the tangential layer model", "mode-1 FEM",
                                 f"The reduced vector model (10)-(14) on the same points: {reduced.min():.1%} "
                                 f"to {reduced.max():.1%}.")
