r"""What a DEM user pays per contact: the fast laws timed vectorized, the solvers per point.

``n`` random contacts (:func:`bindercontact.replication.table_validation.validation_points`, in
units ``E2 = G2 = a = 1``) are evaluated in one vectorized call by the paper's
closed form C1 + C2 (``"best"``), the corrected closed form and the interpolated law;
the per-point cost is the median wall time over ``repeats`` calls divided by ``n``.
The accurate solvers (library defaults: :func:`bindercontact.reduced.normal.compliance`,
:func:`bindercontact.reduced.tangential.compliance` with model ``"vector"``) are timed per
point on the first ``solver_points`` contacts, after one untimed call that builds
what a process builds once (operators, quadrature rules), in the same run, so that
the ratio solver/law is measured on one machine at one load. Errors: every method against a
reference solve (finer resolution,
:func:`~bindercontact.replication.table_validation.reference_compliance`) on that subset, and the
closed forms against the interpolated law on all ``n`` contacts. Timings are
single-threaded only if the process was started so (``OPENBLAS_NUM_THREADS=1``,
recorded in the dataset); they are never used in test assertions, and the dataset
carries ``contains_timings = 1``.
"""

from __future__ import annotations

import os
import time

import numpy as np
import xarray as xr

from bindercontact import closed_form
from bindercontact.fastlaw import corrected, interpolated
from bindercontact.reduced import normal, tangential
from bindercontact.replication import claims
from bindercontact.replication.table_validation import reference_compliance, validation_points
from bindercontact.replication.timing import median_seconds

FAST_METHODS = ("best", "corrected", "interpolated")
METHODS = FAST_METHODS + ("solver",)
PROBLEMS = ("normal", "tangential")
#: Evaluations per second on one core that the fast laws must reach.
THROUGHPUT_TARGET = 1e6
ONE = {"units": "1"}
SECONDS = {"units": "s"}


def _law(problem, method):
    """The fast law ``method`` of ``problem``: the closed form C1 + C2 or a law of :mod:`bindercontact.fastlaw`."""
    module = {"best": closed_form, "corrected": corrected, "interpolated": interpolated}[method]
    return getattr(module, f"{problem}_compliance")


def _solver(problem, pts, i):
    args = (pts["ratio"][i], pts["nu1"][i], 1.0)
    joint = dict(h0=pts["h0"][i], d=pts["d"][i], a=1.0)
    if problem == "normal":
        return float(normal.compliance(*args, **joint))
    return float(tangential.compliance(*args, **joint, model="vector"))


def benchmark_problem(problem: str, pts: dict, repeats: int, solver_points: int, reference: dict) -> dict:
    """Timings and errors of one law at the contacts ``pts`` (see the module docstring)."""
    args = (pts["ratio"], pts["nu1"], 1.0)
    joint = dict(h0=pts["h0"], d=pts["d"], a=1.0)
    n = pts["d"].size
    values, per_point = {}, {}
    for method in FAST_METHODS:
        law = _law(problem, method)
        values[method] = law(*args, **joint)
        per_point[method] = median_seconds(lambda law=law: law(*args, **joint), repeats) / n
    m = min(int(solver_points), n)
    _solver(problem, pts, 0)  # one untimed call: operators and quadrature rules are built once per process
    start = time.perf_counter()
    solved = np.array([_solver(problem, pts, i) for i in range(m)])
    per_point["solver"] = (time.perf_counter() - start) / m
    ref = reference_compliance(problem, {k: v[:m] for k, v in pts.items()}, reference)["C_reference"]
    exact = values["interpolated"]
    return {
        "contacts": n, "solver_points": m,
        "seconds_per_point": per_point,
        "max_error_vs_reference_subset": {
            **{k: float(np.max(np.abs(values[k][:m] / ref - 1.0))) for k in FAST_METHODS},
            "solver": float(np.max(np.abs(solved / ref - 1.0)))},
        "max_error_vs_interpolated_all": {k: float(np.max(np.abs(values[k] / exact - 1.0)))
                                          for k in ("best", "corrected")},
    }


def cost_dataset(contacts: int, seed: int, box: dict, repeats: int, solver_points: dict,
                 reference: dict) -> xr.Dataset:
    """Both laws on ``contacts`` random contacts of ``box`` (seeded), every method.

    ``solver_points`` and ``reference``: per problem (``{"normal": ..., "tangential": ...}``),
    the number of contacts solved one by one and the reference solver's resolution.
    """
    pts = validation_points(contacts, seed, box)
    runs = {p: benchmark_problem(p, pts, repeats, solver_points[p], reference[p]) for p in PROBLEMS}
    per_point = np.array([[runs[p]["seconds_per_point"][m] for m in METHODS] for p in PROBLEMS])
    ratio = per_point[:, -1:] / per_point
    err = np.array([[runs[p]["max_error_vs_reference_subset"][m] for m in METHODS] for p in PROBLEMS])
    err_all = np.array([[runs[p]["max_error_vs_interpolated_all"][m] for m in ("best", "corrected")]
                        for p in PROBLEMS])
    n = np.array([runs[p]["contacts"] for p in PROBLEMS])
    m = np.array([runs[p]["solver_points"] for p in PROBLEMS])
    data = {
        "seconds_per_point": (("problem", "estimate"), per_point,
                              {**SECONDS, "long_name": "wall time per contact (fast laws: one vectorized call / n)"}),
        "evaluations_per_second": (("problem", "estimate"), 1.0 / per_point,
                                   {"units": "1/s", "long_name": "contacts evaluated per second, one core",
                                    "timing_derived": 1}),
        "solver_cost_ratio": (("problem", "estimate"), ratio,
                              {**ONE, "long_name": "solver's time per contact / the method's", "timing_derived": 1}),
        "wall_all_contacts": (("problem", "estimate"), per_point * n[:, None],
                              {**SECONDS, "long_name": "time for every contact: the vectorized call (fast laws), "
                                                       "per-point time times the contacts (solver, extrapolated)"}),
        "max_error": (("problem", "estimate"), err,
                      {**ONE, "long_name": "max |C/C_ref - 1| on the solver subset, reference finer than the solver"}),
        "max_error_vs_interpolated": (("problem", "closed_form"), err_all,
                                      {**ONE, "long_name": "max |C/C_interpolated - 1| over every contact"}),
        "contacts": ("problem", n, {**ONE, "long_name": "random contacts evaluated"}),
        "solver_points": ("problem", m, {**ONE, "long_name": "contacts solved one by one"}),
    }
    coords = {"problem": ("problem", list(PROBLEMS), {**ONE, "long_name": "contact problem"}),
              "estimate": ("estimate", list(METHODS), {**ONE, "long_name": "how C is evaluated"}),
              "closed_form": ("closed_form", ["best", "corrected"], {**ONE, "long_name": "closed form"})}
    attrs = {"title": "DEM-scale cost of the fast laws against the solvers", "contains_timings": 1,
             "openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "unset")}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def judge_cost_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """The throughput of the fast laws (a timing: the verdict may vary by machine)."""
    rate = ds.evaluations_per_second
    laws = ("interpolated", "corrected")
    lowest = float(rate.sel(estimate=list(laws)).min())
    measured = {"min evaluations/s": lowest,
                **{f"{m} {p}": float(rate.sel(problem=p, estimate=m)) for m in laws for p in PROBLEMS},
                **{f"solver/{m} {p}": float(ds.solver_cost_ratio.sel(problem=p, estimate=m))
                   for m in laws for p in PROBLEMS}}
    detail = "; ".join(
        f"{p} ({int(ds.contacts.sel(problem=p))} contacts, solver on {int(ds.solver_points.sel(problem=p))}): "
        + ", ".join(f"{m} {1e9 * float(ds.seconds_per_point.sel(problem=p, estimate=m)):.3g} ns"
                    for m in FAST_METHODS)
        + f" per contact, solver {1e3 * float(ds.seconds_per_point.sel(problem=p, estimate='solver')):.3g} ms; "
        f"all contacts by the solver would take {float(ds.wall_all_contacts.sel(problem=p, estimate='solver')):.3g} s, "
        f"by the interpolated law {float(ds.wall_all_contacts.sel(problem=p, estimate='interpolated')):.3g} s"
        for p in PROBLEMS) + f" (OPENBLAS_NUM_THREADS={ds.attrs['openblas_threads']})"
    return [claims.judge("fastlaw-throughput", measured, claims.holds(lowest >= THROUGHPUT_TARGET), evidence, detail)]
