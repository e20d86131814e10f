"""Accuracy against cost of the normal solvers at one scene point (wall-clock times)."""

from __future__ import annotations

import os

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.reduced import normal as nm
from bindercontact.replication.stages.normal.common import C_UNITS, ONE, SECONDS, reference_compliance
from bindercontact.replication.sweeps import coords as _coords
from bindercontact.replication.sweeps import ratio_grid
from bindercontact.replication.timing import median_seconds


def cost_dataset(stiffness_ratio: float, d: float, h0_over_a: float, nu1: float, repeats: int, cold_repeats: int,
                 accurate_steps, paper_N, paper_M: int, generic_steps, targets, reference: dict,
                 sweep_stiffness_ratio, sweep_d, sweep_repeats: int) -> xr.Dataset:
    """Error against wall time for every method and resolution at one scene point.

    ``time_first``: a cold call (operator assembled, then one solve), median of
    ``cold_repeats``; ``time_per_point``: a call with the operator cached, median of
    ``repeats`` — the cost of each further point of a sweep. Methods: the accurate
    discretization at levels = order = step (no check), the verified accurate
    method at its defaults (two resolutions), the Appendix A scheme with both
    kernels, the generic Nyström-with-quad reference (:func:`normal.nystrom_quad_operator`)
    and the closed forms. Errors are against the accurate discretization at
    ``reference``. ``time_to_target`` is the least time of a family's runs whose error
    is at most the target (NaN: never reached). ``sweep_time_per_point``: the verified
    accurate C over the (``sweep_stiffness_ratio``, ``sweep_d``) grid, median of
    ``sweep_repeats``, per point. Run single-threaded (OPENBLAS_NUM_THREADS=1); the
    file holds timings and is excluded from reproducibility comparisons
    (``contains_timings = 1``). Units a = 1, E2 = 1.
    """
    ratio, h0 = float(stiffness_ratio), float(h0_over_a)
    args = (ratio, nu1, 1.0)
    joint = dict(h0=h0, d=d, a=1.0)
    ref = float(reference_compliance(ratio, nu1, h0, d, reference))
    runs = []  # (family, label, unknowns, C, time_first, time_per_point)

    def operator_run(family, label, build):
        op = build()

        def cold():
            nm.compliance_from_operator(build(), *args, **joint)

        C = float(nm.compliance_from_operator(op, *args, **joint))
        warm = median_seconds(lambda: nm.compliance_from_operator(op, *args, **joint), repeats)
        runs.append((family, label, op.size, C, median_seconds(cold, cold_repeats), warm))

    for s in accurate_steps:
        operator_run("accurate", f"levels=order={s}", lambda s=s: nm.accurate_operator.__wrapped__(s, s))
    base, check = nm.accurate_resolutions()

    def verified_cold():
        for res in (base, check):
            nm.compliance_from_operator(nm.accurate_operator.__wrapped__(**res), *args, **joint)

    C_v = float(nm.compliance(*args, **joint))
    runs.append(("accurate (verified)", f"defaults {base['levels']}/{check['levels']}",
                 nm.accurate_operator(**check).size, C_v, median_seconds(verified_cold, cold_repeats),
                 median_seconds(lambda: nm.compliance(*args, **joint), repeats)))
    for kernel, family in (("approx", "paper"), ("exact", "paper-exact-kernel")):
        for n in paper_N:
            operator_run(family, f"N={n}, M={paper_M}",
                         lambda n=n, k=kernel: nm.paper_operator.__wrapped__(int(n), int(paper_M), k, "exact"))
    for s in generic_steps:
        operator_run("nystrom-quad", f"levels=order={s}", lambda s=s: nm.nystrom_quad_operator.__wrapped__(s, s))
    for est in ("best", "upper", "lower"):
        C = float(cf.normal_compliance(*args, **joint, estimate=est))
        t = median_seconds(lambda est=est: cf.normal_compliance(*args, **joint, estimate=est), repeats)
        runs.append((f"closed form ({est})", est, 0, C, t, t))

    family, label, unknowns, C, t_first, t_point = (np.array(v) for v in zip(*runs))
    err = C / ref - 1.0
    families = list(dict.fromkeys(family))
    tg = np.asarray(targets, dtype=float)

    def best_time(times):
        out = np.full((len(families), tg.size), np.nan)
        for i, f in enumerate(families):
            for j, t in enumerate(tg):
                ok = (family == f) & (np.abs(err) <= t)
                if ok.any():
                    out[i, j] = times[ok].min()
        return out

    to_first, to_point = best_time(t_first), best_time(t_point)
    i_acc, i_gen = families.index("accurate"), families.index("nystrom-quad")
    R = ratio_grid(sweep_stiffness_ratio)
    dgrid = np.asarray(sweep_d, dtype=float)[:, None]
    sweep_t = median_seconds(lambda: nm.compliance(R[None, :], nu1, 1.0, h0=h0, d=dgrid, a=1.0), sweep_repeats)
    sweep_t /= dgrid.size * R.size

    data = {
        "family": ("run", family.astype(str), {**ONE, "long_name": "method family"}),
        "label": ("run", label.astype(str), {**ONE, "long_name": "resolution"}),
        "unknowns": ("run", unknowns.astype(int), {**ONE, "long_name": "number of unknowns (0: closed form)"}),
        "C": ("run", C, {**C_UNITS, "long_name": "normal compliance"}),
        "rel_error": ("run", err, {**ONE, "long_name": "C/C_reference - 1"}),
        "time_first": ("run", t_first, {**SECONDS, "long_name": "cold call: assembly + solve, median"}),
        "time_per_point": ("run", t_point, {**SECONDS, "long_name": "call with cached operator, median"}),
        "time_to_target_first": (("method_family", "target"), to_first,
                                 {**SECONDS, "long_name": "least cold time reaching |error| <= target (NaN: never)"}),
        "time_to_target_per_point": (("method_family", "target"), to_point,
                                     {**SECONDS, "long_name": "least per-point time reaching target (NaN: never)"}),
        "reached": (("method_family", "target"), ~np.isnan(to_point), {**ONE, "long_name": "target reached"}),
        "speedup_first_vs_generic": ("target", to_first[i_gen] / to_first[i_acc],
                                     {**ONE, "long_name": "cold time to target, nystrom-quad / accurate",
                                      "timing_derived": 1}),
        "sweep_time_per_point": ((), sweep_t,
                                 {**SECONDS, "long_name": "verified accurate C per (ratio, d) point in a sweep"}),
        "C_reference": ((), ref, {**C_UNITS, "long_name": "accurate reference compliance"}),
    }
    coords = _coords(
        run=(np.arange(len(runs)), "run index"),
        method_family=(families, "method family"),
        target=(tg, "relative error target"),
    )
    attrs = {"title": "Accuracy against cost of the normal solvers", "contains_timings": 1,
             "ratio": float(ratio), "d": float(d), "h0_over_a": h0, "nu1": float(nu1),
             "openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "unset")}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def cost_table(ds: xr.Dataset) -> str:
    """A plain-text summary of :func:`cost_dataset`: every run, then time to each target."""
    lines = [f"{'family':22s} {'resolution':18s} {'unknowns':>8s} {'rel. error':>11s} "
             f"{'cold [ms]':>10s} {'per point [ms]':>14s}"]
    for i in range(ds.run.size):
        r = ds.isel(run=i)
        lines.append(f"{str(r.family.values):22s} {str(r.label.values):18s} {int(r.unknowns):8d} "
                     f"{float(r.rel_error):+11.2e} {1e3 * float(r.time_first):10.3f} "
                     f"{1e3 * float(r.time_per_point):14.4f}")
    lines.append("")
    lines.append("least per-point / cold time [ms] to reach |error| <= target (never: -)")
    lines.append(f"{'family':22s} " + " ".join(f"{t:>19.0e}" for t in ds.target.values))
    for f in ds.method_family.values:
        row = []
        for t in ds.target.values:
            pp = float(ds.time_to_target_per_point.sel(method_family=f, target=t))
            cold = float(ds.time_to_target_first.sel(method_family=f, target=t))
            row.append(f"{'-':>19s}" if np.isnan(pp) else f"{1e3 * pp:8.3f} / {1e3 * cold:8.2f}")
        lines.append(f"{str(f):22s} " + " ".join(row))
    sp = ", ".join(f"{t:.0e}: {v:.0f}x" if np.isfinite(v) else f"{t:.0e}: generic never"
                   for t, v in zip(ds.target.values, ds.speedup_first_vs_generic.values))
    lines.append("")
    lines.append(f"cold-time speed-up over nystrom-quad at equal target: {sp}")
    lines.append(f"verified accurate C per sweep point: {1e3 * float(ds.sweep_time_per_point):.3f} ms")
    return "\n".join(lines)
