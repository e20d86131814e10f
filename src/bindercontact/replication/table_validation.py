r"""Held-out validation of the interpolated laws against the accurate solvers.

Points are drawn at random (seeded) in a box of physical inputs, never on the
table's nodes: ``log10`` of the modulus ratio (``E1/E2`` normal, ``G1/G2``
tangential) and of ``h0/a`` uniform, ``d`` and ``nu1`` uniform, with a fraction of
the points put on a face of the box (one coordinate at its end), so that the edges
``d -> d_max``, ``nu1 -> nu1_max`` and the modulus and thickness extremes are always
sampled. The unit system is ``E2 = G2 = a = 1``: a compliance in units of
``1/(a E2)``. Boxes whose eps lie beyond the table's ends test the built-in limits.

The reference is the accurate solver with its own error estimate:
:func:`bindercontact.reduced.normal.compliance_with_error` (method ``"accurate"``, which
reports its check resolution), and :func:`bindercontact.reduced.tangential.solve` (model
``"vector"``, with its coarser check) at levels chosen per point by
:func:`bindercontact.replication.table_build.tangential_levels` from the point's own eps, so
finer than the table's pieces when the reference parameters are.
"""

from __future__ import annotations

import json

import numpy as np

from bindercontact._checks import choice, in_range, integer
from bindercontact.fastlaw import corrected, interpolated
from bindercontact.reduced import normal, tangential
from bindercontact.replication.table_build import tangential_levels

BOX_KEYS = ("log10_modulus_ratio", "log10_h0_over_a", "d", "nu1")


def _box(box) -> dict:
    keys = set(BOX_KEYS) | {"face_fraction"}
    if set(box) != keys:
        raise ValueError(f"box keys {sorted(box)} are not allowed (allowed: exactly {sorted(keys)})")
    out = {k: tuple(float(v) for v in box[k]) for k in BOX_KEYS}
    for k, (lo, hi) in out.items():
        if not lo <= hi:
            raise ValueError(f"box[{k!r}]={box[k]!r} is not allowed (allowed: (lo, hi) with lo <= hi)")
    in_range("d", out["d"], 0.0, 1.0)
    in_range("nu1", out["nu1"], -1.0, 0.5, lo_open=True)
    out["face_fraction"] = float(in_range("face_fraction", box["face_fraction"], 0.0, 1.0, hi_open=False))
    return out


def validation_points(n: int, seed: int, box: dict) -> dict:
    """``n`` seeded random points in ``box``; returns arrays ``ratio, h0, d, nu1``.

    ``box``: ``(lo, hi)`` for each of :data:`BOX_KEYS` and ``face_fraction``, the
    share of points moved onto a face (a random coordinate set to a random end).
    """
    n = integer("n", n, 1, 10**8)
    box = _box(box)
    rng = np.random.default_rng(integer("seed", seed, 0, 2**63 - 1))
    u = rng.uniform(size=(len(BOX_KEYS), n))
    on_face = rng.uniform(size=n) < box["face_fraction"]
    axis = rng.integers(len(BOX_KEYS), size=n)
    end = rng.integers(2, size=n).astype(float)
    u[axis[on_face], np.flatnonzero(on_face)] = end[on_face]
    lo = np.array([box[k][0] for k in BOX_KEYS])[:, None]
    hi = np.array([box[k][1] for k in BOX_KEYS])[:, None]
    v = lo + (hi - lo) * u
    return {"ratio": 10.0 ** v[0], "h0": 10.0 ** v[1], "d": v[2], "nu1": v[3]}


def corner_points(problem: str, eps, d, nu1) -> dict:
    """Points (``ratio, h0, d, nu1``) at every combination of the given eps, d and nu1.

    For the places random points seldom reach: the table's piece edges (pass
    ``eps = 10**edges``), ``d`` and ``nu1`` at the ends of their ranges. ``h0 = a = 1``
    and the modulus ratio set to give each eps: ``E1/E2 = eps (1 - nu1^2)/pi`` (normal),
    ``G1/G2 = eps (2 - nu1)/2`` (tangential).
    """
    choice("problem", problem, interpolated.PROBLEMS)
    e, dd, nu = (v.ravel() for v in np.meshgrid(np.asarray(eps, float), np.asarray(d, float),
                                                np.asarray(nu1, float), indexing="ij"))
    ratio = e * (1.0 - nu**2) / np.pi if problem == "normal" else e * (2.0 - nu) / 2.0
    return {"ratio": ratio, "h0": np.ones_like(e), "d": dd, "nu1": nu}


def _normal_reference(points, resolution):
    C = np.empty(points["d"].shape)
    est = np.empty(C.shape)
    for i in range(C.size):
        c, e, _ = normal.compliance_with_error(points["ratio"][i], points["nu1"][i], 1.0, h0=points["h0"][i],
                                               d=points["d"][i], a=1.0, method="accurate", **resolution)
        C[i], est[i] = float(c), float(e)
    return C, est


def _tangential_reference(points, eps, resolution):
    rule = {k: resolution[k] for k in ("base_levels", "levels_per_decade", "max_levels")}
    res = {k: resolution[k] for k in ("order", "grading", "interior")}
    C = np.empty(eps.shape)
    est = np.empty(C.shape)
    for i in range(C.size):
        sol = tangential.solve(points["ratio"][i], points["nu1"][i], 1.0, h0=points["h0"][i], d=points["d"][i], a=1.0,
                               model="vector", check=True,
                               levels=tangential_levels(np.log10(eps[i]), **rule), **res)
        C[i], est[i] = sol.compliance, sol.diagnostics.error_estimate
    return C, est


def reference_compliance(problem: str, points: dict, reference: dict) -> dict:
    """The accurate solver at ``points``: ``C_reference`` and its ``reference_estimate``.

    ``reference``: the solver's resolution, keywords of
    :func:`bindercontact.reduced.normal.compliance_with_error` (normal) or ``order, grading,
    interior, base_levels, levels_per_decade, max_levels`` (tangential, levels per
    point by :func:`~bindercontact.replication.table_build.tangential_levels`).
    """
    choice("problem", problem, interpolated.PROBLEMS)
    if problem == "normal":
        C, est = _normal_reference(points, reference)
    else:
        eps = interpolated.tangential_variables(points["ratio"], points["nu1"], 1.0, points["h0"], points["d"], 1.0)[0]
        C, est = _tangential_reference(points, eps, reference)
    return {"C_reference": C, "reference_estimate": est}


def law_errors(law, points: dict, ref: dict) -> dict:
    """Relative errors of ``law`` (a :class:`~bindercontact.fastlaw.interpolated.Table` or a
    :class:`~bindercontact.fastlaw.corrected.Correction`) against ``ref`` (from
    :func:`reference_compliance`) at ``points``.

    Returns arrays: ``eps``, ``d``, ``nu1``, ``region`` (-1 below the interpolation
    table's eps range, 0 inside, +1 above), ``C`` (the law), ``C_reference``,
    ``error`` = |C/C_reference - 1|, the law's stated ``bound`` and the reference's
    own ``reference_estimate``.
    """
    if isinstance(law, interpolated.Table):
        module, option, (lo, hi) = interpolated, {"table": law}, law.eps_range
    elif isinstance(law, corrected.Correction):
        module, option, (lo, hi) = corrected, {"correction": law}, interpolated.load_table(law.problem).eps_range
    else:
        raise TypeError(f"law={law!r} is not allowed (allowed: an interpolated.Table or a corrected.Correction)")
    args = (points["ratio"], points["nu1"], 1.0, points["h0"], points["d"], 1.0)
    if law.problem == "normal":
        eps = interpolated.normal_variables(*args)[0]
        C, bound = module.normal_compliance_with_bound(*args[:3], h0=args[3], d=args[4], a=args[5], **option)
    else:
        eps = interpolated.tangential_variables(*args)[0]
        C, bound = module.tangential_compliance_with_bound(*args[:3], h0=args[3], d=args[4], a=args[5], **option)
    return {
        "eps": eps, "d": np.asarray(points["d"]), "nu1": np.asarray(points["nu1"]),
        "region": np.where(eps < lo, -1, np.where(eps > hi, 1, 0)),
        "C": C, "error": np.abs(C / ref["C_reference"] - 1.0), "bound": bound, **ref,
    }


def validate(table, points: dict, reference: dict) -> dict:
    """:func:`law_errors` of ``table`` at ``points`` against the accurate solver at
    resolution ``reference`` (see :func:`reference_compliance`)."""
    return law_errors(table, points, reference_compliance(table.problem, points, reference))


def summary(result: dict) -> dict:
    """Count, max, median, 99th percentile of the errors and where the worst lies."""
    err = result["error"]
    worst = int(np.argmax(err))
    return {"n": int(err.size), "max": float(err[worst]), "median": float(np.median(err)),
            "p99": float(np.quantile(err, 0.99)), "worst_eps": float(result["eps"][worst]),
            "worst_d": float(result["d"][worst]), "worst_nu1": float(result["nu1"][worst]),
            "max_reference_estimate": float(np.max(result["reference_estimate"]))}


def error_bound(max_error: float, factor: float) -> float:
    """``factor * max_error`` rounded up to one significant digit (the stated bound)."""
    x = float(factor) * float(max_error)
    if not x > 0.0:
        raise ValueError(f"factor * max_error = {x!r} is not allowed (allowed: > 0)")
    exponent = int(np.floor(np.log10(x)))
    bound = float(f"{int(np.ceil(x / 10.0**exponent))}e{exponent}")
    return bound if bound >= x else float(f"{int(np.ceil(x / 10.0**exponent)) + 1}e{exponent}")


def with_bound(table: dict, results: list, factor: float, design: dict) -> dict:
    """The table arrays with the validated bound added.

    ``error_bound`` = :func:`error_bound` of the largest error over ``results``
    (outputs of :func:`validate`), with ``validation_points`` (their count),
    ``validation_max``, ``validation_factor`` and ``validation_design`` (``design``, how
    the points and the reference were chosen, as JSON text).
    """
    errors = np.concatenate([np.ravel(r["error"]) for r in results])
    worst = float(errors.max())
    return {**table, "error_bound": np.array(error_bound(worst, factor)), "validation_points": np.array(errors.size),
            "validation_max": np.array(worst), "validation_factor": np.array(float(factor)),
            "validation_design": np.array(json.dumps(design, sort_keys=True))}
