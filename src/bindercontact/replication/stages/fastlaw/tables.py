r"""The package data of the fast laws, rebuilt from the solvers: tables, references, fits.

Three files of ``bindercontact/data/tables`` come from here
(:mod:`bindercontact.fastlaw.interpolated`, :mod:`bindercontact.fastlaw.corrected`):

* ``normal_interpolated.npz``, ``tangential_interpolated.npz``: per piece of
  ``s = log10 eps`` the Chebyshev coefficients of ``F = ln(C/(C1 + C2))``, built one
  job per piece (:func:`piece_dataset`) and joined (:func:`write_table`) with their
  validated bound: ``bound_factor`` times the largest relative error against the
  accurate solver at the seeded held-out points of the validation design, rounded up
  to one digit (:func:`bindercontact.replication.table_validation.with_bound`). The reference
  solves run in chunks of points (:func:`reference_dataset`).
* ``corrected.json``: the five coefficients of each corrected closed form, a minimax
  fit to solver samples at compliance fractions ``t = C1/(C1 + C2)``
  (:func:`samples_dataset`), and its bound from the same held-out references and a
  scan of random points against the rebuilt table (:func:`write_corrected`).

Every layout, resolution and design value is a config value (section
``fastlaw.tables`` and ``fastlaw.corrected``), the same values the files record. The
intermediate files are NetCDF; a table round-trips through :func:`table_dataset`
and :func:`table_arrays`. Compliances of reference datasets are in units of
``1/(a E2)`` (normal) or ``1/(a G2)`` (tangential): the solvers run at
``E2 = G2 = a = 1``.
"""

from __future__ import annotations

import json
from importlib import resources

import numpy as np
import xarray as xr

from bindercontact.fastlaw import corrected as co
from bindercontact.fastlaw import interpolated as ip
from bindercontact.replication import table_build as tb
from bindercontact.replication import table_validation as tv

ONE = {"units": "1"}
C_UNITS = {"normal": {"units": "1/(a E2)"}, "tangential": {"units": "1/(a G2)"}}
MODULUS = {"normal": "E1/E2", "tangential": "G1/G2"}
#: Node-count keys of a piece, per axis of the table (s, d[, gamma]).
AXES = {"normal": ("n_s", "n_d"), "tangential": ("n_s", "n_d", "n_gamma")}
#: Resolution keys of the solver runs, per problem (as the table files record them).
RESOLUTION = {"normal": ("levels", "order", "grading", "coarse"),
              "tangential": ("order", "grading", "interior", "base_levels", "levels_per_decade", "max_levels")}
#: Numeric entries of a table file: (dimensions, long name, units). Text entries become attributes.
TABLE_FIELDS = {
    "edges": (("edge",), "piece edges in s = log10 eps", "1"),
    "counts": (("piece", "axis"), "Chebyshev nodes per piece and axis (s, d[, gamma])", "1"),
    "offsets": (("offset",), "start of each piece's coefficients in the flat array", "1"),
    "coefficients": (("coefficient",), "Chebyshev coefficients of F = ln(C/(C1 + C2)), pieces in order", "1"),
    "trailing": (("piece", "axis"), "largest |coefficient| of the last index on each axis", "1"),
    "d_range": (("end",), "the d interval of the table", "1"),
    "gamma_max": ((), "upper end of gamma = (nu1/(2 - nu1))^2", "1"),
    "build_seconds": ((), "wall time of the solver runs", "s"),
    "levels": ((), "graded levels of the solver", "1"),
    "order": ((), "Gauss order per panel of the solver", "1"),
    "grading": ((), "geometric grading ratio of the panels", "1"),
    "coarse": ((), "coarse panels of the normal operator", "1"),
    "interior": ((), "interior panels of the tangential solver", "1"),
    "base_levels": ((), "graded levels at eps >= 1", "1"),
    "levels_per_decade": ((), "levels added per decade of 1/kappa_min", "1"),
    "max_levels": ((), "cap on the levels", "1"),
}
TEXT_FIELDS = ("problem", "version", "solver")
#: Entries of a table file that are not reproducible by a rebuild (wall times).
TIMINGS = ("build_seconds",)


# ------------------------------------------------------------ round trip ---
def table_dataset(table: dict, **attrs) -> xr.Dataset:
    """A table's arrays (:mod:`bindercontact.replication.table_build`) as a Dataset, ``attrs`` added."""
    data = {}
    for key, value in table.items():
        if key in TEXT_FIELDS:
            continue
        dims, long_name, units = TABLE_FIELDS[key]
        value = np.asarray(value)
        dims = ("piece",) if key == "levels" and value.ndim else dims
        data[key] = (dims, value, {"units": units, "long_name": long_name})
    text = {f"table_{k}": str(np.asarray(table[k])) for k in TEXT_FIELDS}
    return xr.Dataset(data, attrs={**text, "table_keys": " ".join(table), **attrs})


def table_arrays(ds: xr.Dataset) -> dict:
    """The table arrays of a Dataset made by :func:`table_dataset`, in the table's key order."""
    return {k: np.array(ds.attrs[f"table_{k}"]) if k in TEXT_FIELDS else np.asarray(ds[k].values)
            for k in ds.attrs["table_keys"].split()}


def of_kind(datasets, kind: str, problem: str) -> list[xr.Dataset]:
    """The Datasets of one kind (``piece``, ``reference``, ``samples``) and problem, in input order."""
    return [ds for ds in datasets if ds.attrs.get("fastlaw_kind") == kind and ds.attrs["problem"] == problem]


# ---------------------------------------------------------------- pieces ---
def piece_dataset(problem: str, index: int, edges, nodes: dict, resolution: dict) -> xr.Dataset:
    """Piece ``index`` of a table: ``edges = [s_lo, s_hi]``, ``nodes`` its node counts
    (``n_s, n_d[, n_gamma]``), ``resolution`` the solver's (:data:`RESOLUTION`)."""
    counts = [[int(nodes[k]) for k in AXES[problem]]]
    res = {k: resolution[k] for k in RESOLUTION[problem]}
    if problem == "normal":
        table = tb.build_normal_table(edges, counts, **res)
    else:
        table = tb.build_tangential_table(edges, counts, **res)
    return table_dataset(table, title=f"{problem} table, piece {int(index)}", fastlaw_kind="piece",
                         problem=problem, piece=int(index))


def joined_table(pieces) -> dict:
    """The table arrays of piece Datasets 0..P-1 (any order in, ascending out)."""
    pieces = sorted(pieces, key=lambda ds: int(ds.attrs["piece"]))
    found = [int(ds.attrs["piece"]) for ds in pieces]
    if found != list(range(len(pieces))):
        raise ValueError(f"pieces {found} are not allowed (allowed: every piece 0..{len(pieces) - 1} once)")
    return tb.join_pieces(table_arrays(ds) for ds in pieces)


# ------------------------------------------------------------ references ---
def design_points(problem: str, spec: dict) -> dict:
    """The points of one validation set: ``{n, seed, box}`` (random, seeded,
    :func:`~bindercontact.replication.table_validation.validation_points`) or ``{edges, d, nu1}``
    (every combination of eps = 10**edges, d and nu1,
    :func:`~bindercontact.replication.table_validation.corner_points`)."""
    if "edges" in spec:
        return tv.corner_points(problem, 10.0 ** np.asarray(spec["edges"], dtype=float), spec["d"], spec["nu1"])
    return tv.validation_points(spec["n"], spec["seed"], spec["box"])


def reference_dataset(problem: str, name: str, chunk: int, chunk_points: int, points: dict,
                      reference: dict) -> xr.Dataset:
    """The accurate solver at chunk ``chunk`` (``chunk_points`` points a chunk) of the
    validation set ``name`` (points: :func:`design_points`), at resolution ``reference``
    (:func:`bindercontact.replication.table_validation.reference_compliance`)."""
    pts = design_points(problem, points)
    part = slice(int(chunk) * int(chunk_points), (int(chunk) + 1) * int(chunk_points))
    pts = {k: np.asarray(v)[part] for k, v in pts.items()}
    if pts["d"].size == 0:
        raise ValueError(f"chunk={chunk!r} is not allowed (allowed: a chunk holding points of set {name!r})")
    ref = tv.reference_compliance(problem, pts, reference)
    return xr.Dataset(
        {**point_variables(pts, MODULUS[problem]),
         "C_reference": ("point", ref["C_reference"], {**C_UNITS[problem], "long_name": "accurate solver"}),
         "reference_estimate": ("point", ref["reference_estimate"],
                                {**ONE, "long_name": "the reference's relative error estimate"})},
        attrs={"title": f"{problem} references, set {name}, chunk {int(chunk)}", "fastlaw_kind": "reference",
               "problem": problem, "set": name, "chunk": int(chunk)})


def point_variables(pts: dict, modulus: str) -> dict:
    """The inputs of points as Dataset variables along ``point`` (E2 = G2 = a = 1);
    ``modulus`` names the modulus ratio (``"E1/E2"``, ``"G1/G2"``)."""
    return {"ratio": ("point", pts["ratio"], {**ONE, "long_name": f"modulus ratio {modulus}"}),
            "h0": ("point", pts["h0"], {"units": "a", "long_name": "binder thickness on the axis h0/a"}),
            "d": ("point", pts["d"], {**ONE, "long_name": "shape parameter d of eq. (1)"}),
            "nu1": ("point", pts["nu1"], {**ONE, "long_name": "particle Poisson ratio"})}


def references(datasets, problem: str) -> tuple[dict, dict]:
    """(points, reference) joined over every reference Dataset of ``problem``, in input order."""
    parts = of_kind(datasets, "reference", problem)
    if not parts:
        raise ValueError(f"no reference datasets of {problem!r} (allowed: the references of the design)")
    join = {k: np.concatenate([ds[k].values for ds in parts]) for k in
            ("ratio", "h0", "d", "nu1", "C_reference", "reference_estimate")}
    return ({k: join[k] for k in ("ratio", "h0", "d", "nu1")},
            {k: join[k] for k in ("C_reference", "reference_estimate")})


def validation_record(validation: dict) -> dict:
    """The validation design as a table file records it (``validation_design``)."""
    return {"boxes": validation["boxes"], "corners": {**validation["corners"], "eps": "10**edges"},
            "reference": validation["reference"]}


# ---------------------------------------------------------------- tables ---
def write_table(*datasets, path, problem: str, validation: dict) -> dict:
    """Join the pieces of ``problem``'s table, validate it against the references and
    write it to ``path`` (``.npz``) with its bound; returns the table arrays.

    ``validation``: the design (``boxes``, ``corners``, ``reference``, ``bound_factor``);
    the bound is :func:`~bindercontact.replication.table_validation.with_bound` of the errors at
    every reference point. Prints the differences from the package's table.
    """
    table = joined_table(of_kind(datasets, "piece", problem))
    points, ref = references(datasets, problem)
    result = tv.law_errors(ip.table_from_arrays(table), points, ref)
    table = tv.with_bound(table, [result], validation["bound_factor"], validation_record(validation))
    tb.write_table(path, table)
    summary = tv.summary(result)
    print(f"{problem} table: {summary['n']} points, max error {summary['max']:.3g} "
          f"(eps {summary['worst_eps']:.3g}, d {summary['worst_d']:.6g}, nu1 {summary['worst_nu1']:.6g}), "
          f"bound {float(table['error_bound']):g}")
    print("differences from the package's table:", table_differences(table, ip.load_table(problem).metadata)
          or "none")
    return table


def table_differences(a: dict, b: dict) -> list[str]:
    """Entries of two table files that differ (wall times, :data:`TIMINGS`, left out)."""
    keys = sorted((set(a) | set(b)) - set(TIMINGS))
    return [k for k in keys if k not in a or k not in b or not np.array_equal(np.asarray(a[k]), np.asarray(b[k]))]


# ------------------------------------------------------------- corrected ---
def fit_grid(grid: dict) -> tuple[list, list, list]:
    """``(u, d, nu1)`` of :func:`bindercontact.replication.table_build.fraction_grid` from the config's
    ``{u: {lo, hi, n}, d: {lo, hi, n}, nu1: [...]}``."""
    triple = [[float(grid[k]["lo"]), float(grid[k]["hi"]), int(grid[k]["n"])] for k in ("u", "d")]
    return triple[0], triple[1], [float(v) for v in grid["nu1"]]


def samples_dataset(problem: str, grid: dict, resolution: dict, digits: int) -> xr.Dataset:
    """Solver samples of ``F = ln(C/(C1 + C2))`` at the compliance fractions of ``grid``
    (:func:`fit_grid`), and the fit of the corrected form to them (``digits`` digits)."""
    t, d, gamma = tb.fraction_grid(*fit_grid(grid))
    F = tb.fraction_samples(problem, t, d, gamma, resolution)
    coef, err = co.fit_coefficients(t, d, F, digits)
    return xr.Dataset(
        {"t": ("sample", t, {**ONE, "long_name": "compliance fraction C1/(C1 + C2)"}),
         "d": ("sample", d, {**ONE, "long_name": "shape parameter d of eq. (1)"}),
         "gamma": ("sample", gamma, {**ONE, "long_name": "gamma = (nu1/(2 - nu1))^2"}),
         "F": ("sample", F, {**ONE, "long_name": "ln(C/(C1 + C2)), accurate solver"}),
         "coefficients": ("name", np.asarray(coef), {**ONE, "long_name": "fitted p0..p4, rounded"}),
         "max_error_on_samples": ((), err, {**ONE, "long_name": "max relative error of the fit on the samples"})},
        coords={"name": ("name", list(co.NAMES), {**ONE, "long_name": "coefficient of the corrected form"})},
        attrs={"title": f"{problem} corrected-form samples", "fastlaw_kind": "samples", "problem": problem})


def scan_error(correction: co.Correction, table: ip.Table, scan: dict) -> float:
    """Largest |C_corrected/C_interpolated - 1| at the scan's seeded random points."""
    pts = tv.validation_points(scan["n"], scan["seed"], scan["box"])
    args = (pts["ratio"], pts["nu1"], 1.0)
    joint = dict(h0=pts["h0"], d=pts["d"], a=1.0)
    if correction.problem == "normal":
        exact = ip.normal_compliance_with_bound(*args, **joint, table=table)[0]
        C = co.normal_compliance_with_bound(*args, **joint, correction=correction)[0]
    else:
        exact = ip.tangential_compliance_with_bound(*args, **joint, table=table)[0]
        C = co.tangential_compliance_with_bound(*args, **joint, correction=correction)[0]
    return float(np.max(np.abs(C / exact - 1.0)))


def write_corrected(*datasets, path, normal: dict, tangential: dict, bound_factor: float, scan: dict) -> dict:
    """Fit, bound and write both corrected forms to ``path`` (``corrected.json``).

    Per problem: the fit of its samples Dataset; its errors at the held-out reference
    points of the table validation and on the ``scan`` against the table joined from
    its pieces; bound = ``bound_factor`` times the larger, rounded up to one digit.
    ``normal``, ``tangential``: the fit settings (``grid``, ``digits``, ``resolution``).
    Returns the written record.
    """
    corrections, fits = {}, {}
    for problem, setting in (("normal", normal), ("tangential", tangential)):
        samples, = of_kind(datasets, "samples", problem)
        coef = tuple(float(c) for c in samples.coefficients.values)
        corr = co.Correction(problem, coef, float("nan"))
        points, ref = references(datasets, problem)
        held_out = float(np.max(tv.law_errors(corr, points, ref)["error"]))
        table = ip.table_from_arrays(joined_table(of_kind(datasets, "piece", problem)))
        scanned = scan_error(corr, table, scan)
        corrections[problem] = co.Correction(problem, coef, tv.error_bound(max(held_out, scanned), bound_factor))
        u, d, nu1 = fit_grid(setting["grid"])
        fits[problem] = {"grid": {"u": u, "d": d, "nu1": nu1}, "samples": int(samples.sizes["sample"]),
                         "digits": int(setting["digits"]), "resolution": setting["resolution"],
                         "max_error_on_samples": float(samples.max_error_on_samples),
                         "max_error_held_out": held_out, "held_out_points": int(points["d"].size),
                         "max_error_scan": scanned, "scan_points": int(scan["n"]), "scan_seed": int(scan["seed"]),
                         "scan_box": scan["box"], "bound_factor": float(bound_factor)}
        print(f"{problem} corrected: {coef}, held-out max {held_out:.3g}, scan max {scanned:.3g}, "
              f"bound {corrections[problem].error_bound:g}")
    co.write_coefficients(path, corrections, fits)
    record = json.loads(open(path, encoding="utf-8").read())
    print("differences from the package's coefficients:", corrected_differences(record, package_corrected())
          or "none")
    return record


def package_corrected() -> dict:
    """The package's ``corrected.json`` as a dict."""
    return json.loads(resources.files("bindercontact").joinpath("data", "tables", co.COEFFICIENT_FILE).read_text())


def corrected_differences(a: dict, b: dict) -> list[str]:
    """Dotted keys at which two ``corrected.json`` records differ (values compared exactly)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return [f"{k}.{sub}" if sub else str(k) for k in sorted(set(a) | set(b))
                for sub in (corrected_differences(a[k], b[k]) if k in a and k in b else [""])]
    return [] if a == b else [""]
