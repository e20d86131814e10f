"""The cost per point of each model (wall-clock times)."""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.fem import normal as fem
from bindercontact.reduced import normal
from bindercontact.replication.stages.adequacy.common import ONE, TIMED
from bindercontact.replication.stages.adequacy.datasets import binder_moduli
from bindercontact.replication.timing import median_seconds


def cost_dataset(point, nu1, grading, target_grading, L, repeats_closed, repeats_reduced,
                 repeats_fem) -> xr.Dataset:
    """Seconds per point of each model (median of repeats) at one joint.

    ``point``: dict with ``h0_over_a, nu2, stiffness_ratio, d``; ``repeats_*``: timed repeats
    of the closed form, the reduced model and each FEM variant. FEM is timed with its error
    estimate at the sweep's ``grading`` for a new geometry (mesh, assembly and two
    solves) and for a cached one (two solves: a sweep over moduli on one geometry),
    and once at ``target_grading`` for a new geometry (the accuracy target's
    resolution). Wall-clock times: this Dataset is not reproducible bit for bit and is
    kept apart from the others. Run with OPENBLAS_NUM_THREADS=1 for single-thread numbers.
    ``L``: the FEM's truncation radius (units a); a = 1, G2 = 1.
    """
    M2, _ = binder_moduli(1.0, point["nu2"])
    E1 = point["stiffness_ratio"] * M2
    h0, nu2, d = point["h0_over_a"], point["nu2"], point["d"]
    t0 = time.perf_counter()
    normal.compliance(E1, nu1, M2, h0=h0, d=d, a=1.0)
    first_call = time.perf_counter() - t0

    def fem_cold(g):
        fem.clear_cache()
        return fem.normal_compliance_with_error(E1, nu1, 1.0, nu2, h0=h0, d=d, grading=g, L=L, a=1.0)

    def fem_target():
        fem.clear_cache()
        return fem.normal_compliance(E1, nu1, 1.0, nu2, h0=h0, d=d, grading=target_grading, L=L, a=1.0)

    calls = [
        lambda: cf.normal_compliance(E1, nu1, M2, h0=h0, d=d, estimate="best", a=1.0),
        lambda: normal.compliance(E1, nu1, M2, h0=h0, d=d, a=1.0),
        lambda: fem_cold(grading),
        lambda: fem.normal_compliance_with_error(E1, nu1, 1.0, nu2, h0=h0, d=d, grading=grading, L=L, a=1.0),
        fem_target,
    ]
    n_rep = [repeats_closed, repeats_reduced, repeats_fem, repeats_fem, repeats_fem]
    seconds = np.array([median_seconds(c, n) for c, n in zip(calls, n_rep)])
    return xr.Dataset(
        {
            "seconds_per_point": ("model", seconds, {"units": "s", "long_name": "median wall time per point"}),
            "repeats": ("model", np.array(n_rep), {**ONE, "long_name": "number of timed repeats"}),
            "reduced_first_call": ((), first_call,
                                   {"units": "s", "long_name": "first call of the reduced model "
                                                                "(includes its one-time assembly if not cached)"}),
        },
        coords={"model": ("model", list(TIMED), {**ONE, "long_name": "model timed"})},
        attrs={"title": "Cost per point of each model", "fem_grading": grading, "fem_target_grading": target_grading,
               "nu1": nu1, **{f"cost_{k}": v for k, v in point.items()}},
    )
