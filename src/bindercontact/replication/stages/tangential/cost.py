"""Cost of the tangential solvers: error against wall time, and the time per point (timings)."""

from __future__ import annotations

import json
import os
import time

import numpy as np
import xarray as xr

from bindercontact.reduced import tangential as T
from bindercontact.replication.stages.tangential.common import MODELS, ONE, SECONDS, solve
from bindercontact.replication.stages.tangential.convergence import case_compliance, check_cases
from bindercontact.replication.sweeps import coords as _coords
from bindercontact.replication.sweeps import ratio_grid
from bindercontact.replication.timing import median_seconds


def _clear_caches():
    """Forget every assembled matrix, so the next solve pays the assembly again."""
    T.operator_matrix.cache_clear()
    T._near_rules.cache_clear()
    T.make_mesh.cache_clear()


def cost_dataset(case: dict, resolutions, repeats: int, point_stiffness_ratio, reference: dict) -> xr.Dataset:
    """Error against wall time for both models, and the time per point of a checked solve.

    For each (levels, order): the cold time of the first solve (assembling the
    cached kernel matrices) and the median warm time over ``repeats`` (one solve,
    no error estimate), with the error against ``reference``. ``point_time``: the
    median of ``repeats`` checked solves (default resolution, error estimate
    included) at each G1/G2 of ``point_stiffness_ratio`` — the cost of one point of a sweep.
    Run with OPENBLAS_NUM_THREADS=1 (recorded); the file holds timings and is left
    out of reproducibility comparisons (``contains_timings = 1``). ``case``: stiffness_ratio =
    G1/G2, h0_over_a, d, nu1; units a = 1, G2 = 1.
    """
    c = check_cases([dict(case)])[0]
    ref_res = dict(reference)
    res = np.asarray(resolutions, dtype=int)
    ratios = ratio_grid(point_stiffness_ratio)
    nm, nr = len(MODELS), res.shape[0]
    cold, warm, err, size = (np.empty((nm, nr)) for _ in range(4))
    for a, model in enumerate(MODELS):
        ref = case_compliance(c, model, ref_res)
        for k, (lev, order) in enumerate(res):
            rk = {"levels": int(lev), "order": int(order)}
            _clear_caches()
            start = time.perf_counter()
            sol = solve(c["stiffness_ratio"], c["nu1"], c["h0_over_a"], c["d"], model, rk, check=False)
            cold[a, k] = time.perf_counter() - start
            warm[a, k] = median_seconds(lambda: case_compliance(c, model, rk), repeats)
            err[a, k] = abs(sol.compliance / ref - 1.0)
            size[a, k] = sol.diagnostics.unknowns
    point = np.empty((nm, ratios.size))
    for a, model in enumerate(MODELS):
        solve(1.0, c["nu1"], c["h0_over_a"], c["d"], model, {})  # assemble once
        for j, r in enumerate(ratios):
            point[a, j] = median_seconds(lambda: solve(r, c["nu1"], c["h0_over_a"], c["d"], model, {}), repeats)
    data = {
        "error": (("model", "resolution"), err, {**ONE, "long_name": "|C/C_ref - 1|"}),
        "unknowns": (("model", "resolution"), size, {**ONE, "long_name": "number of unknowns"}),
        "cold_time": (("model", "resolution"), cold, {**SECONDS, "long_name": "first solve incl. assembly"}),
        "solve_time": (("model", "resolution"), warm, {**SECONDS, "long_name": "median warm solve (no estimate)"}),
        "assembly_time": (("model", "resolution"), cold - warm,
                          {**SECONDS, "long_name": "cold minus warm: kernel-matrix assembly"}),
        "point_time": (("model", "point_ratio"), point,
                       {**SECONDS, "long_name": "median checked solve at the default resolution"}),
    }
    coords = {
        **_coords(model=(MODELS, "tangential model"), point_ratio=(ratios, "modulus ratio G1/G2")),
        "resolution": ("resolution", np.arange(nr), {**ONE, "long_name": "resolution index"}),
        "levels": ("resolution", res[:, 0], {**ONE, "long_name": "graded levels"}),
        "order": ("resolution", res[:, 1], {**ONE, "long_name": "Gauss nodes per panel"}),
    }
    attrs = {"title": "Cost of the tangential solvers", "contains_timings": 1,
             "case": json.dumps(c, sort_keys=True), "reference": json.dumps(ref_res, sort_keys=True),
             "repeats": int(repeats), "OPENBLAS_NUM_THREADS": os.environ.get("OPENBLAS_NUM_THREADS", "unset")}
    return xr.Dataset(data, coords=coords, attrs=attrs)
