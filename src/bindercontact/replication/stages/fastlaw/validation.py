r"""Held-out validation of the fast laws against the accurate solvers, and its judges.

:func:`validation_dataset` draws seeded random points per validation set (config
``fastlaw.validation``; seeds other than the tables' own validation, so none of these
points was used to set a bound), solves each with the accurate solver
(:func:`bindercontact.replication.table_validation.reference_compliance`) and evaluates the
package's interpolated law (:mod:`bindercontact.fastlaw.interpolated`) and corrected closed
form (:mod:`bindercontact.fastlaw.corrected`) there:

.. math:: e = |C_{law}/C_{reference} - 1|,

with the law's stated bound beside it. The sets cover the box of the library's
targets (E1/E2 or G1/G2 in [1e-6, 1e6], h0/a in [1e-3, 10], d in [0, 0.999], nu1 in
[0, 0.499], a share on its faces), eps below and above the table's ends (the built-in
limits) and the whole input domain. Units: E2 = G2 = a = 1.

:func:`judge_fastlaw_claims` judges the laws' accuracy, their stated bounds point by
point, and the slice rebuild (:mod:`~bindercontact.replication.stages.fastlaw.rebuild`).
"""

from __future__ import annotations

import json
from importlib import resources

import numpy as np
import xarray as xr

from bindercontact.fastlaw import corrected as co
from bindercontact.fastlaw import interpolated as ip
from bindercontact.replication import claims, reproducibility
from bindercontact.replication import table_validation as tv
from bindercontact.replication.stages.fastlaw.tables import ONE, design_points, point_variables

LAWS = ("interpolated", "corrected")
#: The interpolated law's target against the accurate solver, everywhere in the box.
INTERPOLATED_TARGET = 1e-10
#: The corrected closed form's target.
CORRECTED_TARGET = 3e-3
REGIONS = {-1: "below the table", 0: "inside the table", 1: "above the table"}


def _problem_points(problem: str, boxes: dict, reference: dict) -> dict:
    """Points of every set of ``boxes``, the reference there, and both laws' errors."""
    parts = {name: design_points(problem, spec) for name, spec in boxes.items()}
    pts = {k: np.concatenate([p[k] for p in parts.values()]) for k in ("ratio", "h0", "d", "nu1")}
    names = np.concatenate([[name] * p["d"].size for name, p in parts.items()])
    ref = tv.reference_compliance(problem, pts, reference)
    laws = {"interpolated": ip.load_table(problem), "corrected": co.load_correction(problem)}
    res = {law: tv.law_errors(obj, pts, ref) for law, obj in laws.items()}
    return {"points": pts, "set": names, "ref": ref, "results": res,
            "bounds": {law: obj.error_bound for law, obj in laws.items()}}


def validation_dataset(normal: dict, tangential: dict) -> xr.Dataset:
    """Both laws of both problems at held-out points; ``normal``, ``tangential``: each
    ``{boxes: {name: {n, seed, box}}, reference: {...}}`` (the reference solver's
    resolution, :func:`bindercontact.replication.table_validation.reference_compliance`)."""
    runs = {"normal": _problem_points("normal", **normal), "tangential": _problem_points("tangential", **tangential)}

    def joined(get):
        return np.concatenate([get(r) for r in runs.values()])

    inside = {p: r["results"]["interpolated"] for p, r in runs.items()}
    pts = {k: joined(lambda r, k=k: r["points"][k]) for k in ("ratio", "h0", "d", "nu1")}
    data = {
        **point_variables(pts, "E1/E2 (normal points) or G1/G2 (tangential points)"),
        "problem_of_point": ("point", np.concatenate([[p] * r["set"].size for p, r in runs.items()]),
                             {**ONE, "long_name": "law of the point"}),
        "set": ("point", joined(lambda r: r["set"]), {**ONE, "long_name": "validation set of the point"}),
        "eps": ("point", np.concatenate([inside[p]["eps"] for p in runs]),
                {**ONE, "long_name": "binder parameter eps of the law"}),
        "region": ("point", np.concatenate([inside[p]["region"] for p in runs]).astype(np.int8),
                   {**ONE, "long_name": "-1 below the table's eps range, 0 inside, +1 above"}),
        "C_reference": ("point", joined(lambda r: r["ref"]["C_reference"]),
                        {"units": "1/(a E2) at normal points, 1/(a G2) at tangential points",
                         "long_name": "accurate solver"}),
        "reference_estimate": ("point", joined(lambda r: r["ref"]["reference_estimate"]),
                               {**ONE, "long_name": "the reference's own relative error estimate"}),
        "error": (("law", "point"), np.stack([joined(lambda r, law=law: r["results"][law]["error"]) for law in LAWS]),
                  {**ONE, "long_name": "|C_law/C_reference - 1|"}),
        "stated_bound": (("law", "problem"), np.array([[runs[p]["bounds"][law] for p in runs] for law in LAWS]),
                         {**ONE, "long_name": "the law's stated relative error bound (package data)"}),
        "corrected_coefficients": (("problem", "name"),
                                   np.array([co.load_correction(p).coefficients for p in runs]),
                                   {**ONE, "long_name": "p0..p4 of the corrected form (package data)"}),
        **table_facts(),
    }
    coords = {"law": ("law", list(LAWS), {**ONE, "long_name": "fast law"}),
              "problem": ("problem", list(runs), {**ONE, "long_name": "contact problem"}),
              "name": ("name", list(co.NAMES), {**ONE, "long_name": "coefficient of the corrected form"}),
              "point": ("point", np.arange(data["eps"][1].size), {**ONE, "long_name": "validation point"})}
    attrs = {"title": "Held-out validation of the interpolated and corrected laws",
             "reference": json.dumps({"normal": normal["reference"], "tangential": tangential["reference"]},
                                     sort_keys=True)}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def table_facts() -> dict:
    """Size and provenance of the package's tables, per problem, as Dataset variables."""
    tables = [ip.load_table(p) for p in ip.PROBLEMS]
    folder = resources.files("bindercontact").joinpath("data", "tables")
    size = [len(folder.joinpath(ip.TABLE_FILES[p]).read_bytes()) for p in ip.PROBLEMS]
    return {
        "table_coefficients": ("problem", [sum(c.size for c in t.pieces) for t in tables],
                               {**ONE, "long_name": "Chebyshev coefficients (= nodes) of the table"}),
        "table_pieces": ("problem", [len(t.pieces) for t in tables], {**ONE, "long_name": "pieces in log10 eps"}),
        "table_log10_eps_range": (("problem", "end"), [[t.edges[0], t.edges[-1]] for t in tables],
                                  {**ONE, "long_name": "log10 eps at the table's ends (the limits beyond)"}),
        "table_file_bytes": ("problem", size, {"units": "byte", "long_name": "size of the table file"}),
        "table_build_seconds": ("problem", [float(t.metadata["build_seconds"]) for t in tables],
                                {"units": "s", "long_name": "solver time of the table's build (recorded)"}),
        "table_validation_points": ("problem", [int(t.metadata["validation_points"]) for t in tables],
                                    {**ONE, "long_name": "points of the table's own validation (recorded)"}),
        "table_validation_max": ("problem", [float(t.metadata["validation_max"]) for t in tables],
                                 {**ONE, "long_name": "largest error of the table's own validation (recorded)"}),
    }


# --------------------------------------------------------------- judges ---
def _of_problem(ds: xr.Dataset, problem: str) -> xr.Dataset:
    return ds.isel(point=np.flatnonzero(ds.problem_of_point.values == problem))


def _worst(ds: xr.Dataset, law: str, problem: str) -> dict:
    sel = _of_problem(ds, problem)
    err = sel.error.sel(law=law)
    i = int(np.argmax(err.values))
    return {"max": float(err[i]), "points": int(err.size), "eps": float(sel.eps[i]), "d": float(sel.d[i]),
            "nu1": float(sel.nu1[i]), "set": str(sel.set.values[i]),
            "by region": {REGIONS[int(r)]: float(err.where(sel.region == r).max())
                          for r in np.unique(sel.region.values)}}


def _misses(ds: xr.Dataset, law: str, problem: str) -> dict:
    sel = _of_problem(ds, problem)
    err = sel.error.sel(law=law)
    bound = float(ds.stated_bound.sel(law=law, problem=problem))
    over = err > bound
    return {"points over the bound": int(over.sum()), "stated bound": bound, "max error": float(err.max()),
            "max reference estimate": float(sel.reference_estimate.max())}


def _accuracy_claim(ds, law, target, claim_id, evidence, extra=""):
    worst = {p: _worst(ds, law, p) for p in ip.PROBLEMS}
    overall = max(w["max"] for w in worst.values())
    detail = "; ".join(
        f"{p}: max {w['max']:.2g} over {w['points']} points at eps = {w['eps']:.3g}, d = {w['d']:.4g}, "
        f"nu1 = {w['nu1']:.4g} (set {w['set']}); by region "
        + ", ".join(f"{k} {v:.2g}" for k, v in w["by region"].items()) for p, w in worst.items())
    measured = {"max |C/C_ref - 1|": overall, **{p: w["max"] for p, w in worst.items()},
                "points": sum(w["points"] for w in worst.values())}
    return claims.judge(claim_id, measured, claims.holds(overall <= target), evidence, detail + extra)


def _bound_claim(ds, law, claim_id, evidence):
    miss = {p: _misses(ds, law, p) for p in ip.PROBLEMS}
    total = sum(m["points over the bound"] for m in miss.values())
    detail = "; ".join(f"{p}: {m['points over the bound']} of the points above the stated bound "
                       f"{m['stated bound']:.1g} (max error {m['max error']:.2g}, the reference's own "
                       f"estimate up to {m['max reference estimate']:.1g})" for p, m in miss.items())
    measured = {"points over the bound": total,
                **{f"{p} max/bound": m["max error"] / m["stated bound"] for p, m in miss.items()}}
    return claims.judge(claim_id, measured, claims.holds(total == 0), evidence, detail)


def _formulas(ds: xr.Dataset) -> str:
    out = []
    for p in ip.PROBLEMS:
        corr = co.Correction(p, tuple(float(c) for c in ds.corrected_coefficients.sel(problem=p).values),
                             float(ds.stated_bound.sel(law="corrected", problem=p)))
        out.append(co.formula(p, correction=corr))
    return ". The formulas, with the fitted digits the library evaluates:\n" + "\n".join(out)


def _rebuild_claim(sl: xr.Dataset, evidence: str) -> dict:
    diff = float(sl.max_coefficient_difference.max())
    pieces = {p: [int(i) for i in sl.piece.values[sl.piece_problem.values == p]] for p in ip.PROBLEMS}
    settings = bool(sl.settings_agree.all()) and bool(sl.fit_settings_agree.all())
    refit_same = bool(np.array_equal(sl.refit_coefficients, sl.package_coefficients)) if "refit" in sl.dims else True
    refits = [str(p) for p in sl.fit_problem.values] if "refit" in sl.dims else []
    measured = {"max |coefficient difference|": diff,
                "pieces rebuilt": int(sl.sizes["rebuilt"]), "settings agree": settings,
                "refits with the package's digits": refits if refit_same else []}
    ok = diff <= reproducibility.FASTLAW_COEFFICIENT and settings and refit_same
    detail = (f"pieces rebuilt from the solver at the recorded resolution: {pieces}; largest coefficient "
              f"difference {diff:.2g} (tolerance {reproducibility.FASTLAW_COEFFICIENT:.0e}, the spread over BLAS "
              f"kernels times {reproducibility.SAFETY:g}); "
              f"corrected forms refitted: {refits or 'none'} ({'same digits' if refit_same else 'digits differ'}); "
              f"settings differing from the config: tables {sl.attrs['settings_mismatch']}, "
              f"fits {sl.attrs['fit_settings_mismatch']}")
    return claims.judge("fastlaw-table-reproducible", measured, claims.holds(ok), evidence, detail)


def judge_fastlaw_claims(ds: xr.Dataset, sl: xr.Dataset, evidence: str, slice_evidence: str) -> list[dict]:
    """Verdicts on the fast laws: accuracy and stated bounds at held-out points, and the
    slice rebuild (``sl``) against the package data."""
    return [
        _accuracy_claim(ds, "interpolated", INTERPOLATED_TARGET, "fastlaw-interpolated-accuracy", evidence),
        _bound_claim(ds, "interpolated", "fastlaw-interpolated-bound", evidence),
        _accuracy_claim(ds, "corrected", CORRECTED_TARGET, "fastlaw-corrected-accuracy", evidence, _formulas(ds)),
        _bound_claim(ds, "corrected", "fastlaw-corrected-bound", evidence),
        _rebuild_claim(sl, slice_evidence),
    ]
