r"""The default run's check that the package data are what the solvers give: a slice rebuilt.

A few pieces of each table (config ``fastlaw.slice``) are rebuilt from the solvers
(:func:`~bindercontact.replication.stages.fastlaw.tables.piece_dataset`), and the
corrected form of the problems listed is refitted to fresh solver samples
(:func:`~bindercontact.replication.stages.fastlaw.tables.samples_dataset`).
:func:`slice_dataset` compares them with the package's files, coefficient by
coefficient (``|c_rebuilt - c_package|``, absolute: F's coefficients are
dimensionless and an error in F is a relative error of C), and compares the settings
the files record (layout, solver resolution, validation and fit design) with the
config: the table and the solver cannot drift apart unnoticed.
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from bindercontact.fastlaw import corrected as co
from bindercontact.fastlaw import interpolated as ip
from bindercontact.replication import table_build as tb
from bindercontact.replication.stages.fastlaw.tables import (
    AXES,
    ONE,
    RESOLUTION,
    fit_grid,
    of_kind,
    package_corrected,
    table_arrays,
    validation_record,
)


def table_settings(problem: str, setting: dict) -> dict:
    """What a table file records of its settings, from the config's ``fastlaw.tables.<problem>``."""
    counts = np.array([[int(p[k]) for k in AXES[problem]] for p in setting["pieces"]], dtype=np.int64)
    edges = np.asarray(setting["edges"], dtype=float)
    res = setting["resolution"]
    out = {"edges": edges, "counts": counts,
           "validation_design": np.array(json.dumps(validation_record(setting["validation"]), sort_keys=True)),
           "validation_factor": np.array(float(setting["validation"]["bound_factor"]))}
    if problem == "normal":
        return out | {k: np.array(res[k]) for k in RESOLUTION[problem]}
    levels = [tb.tangential_levels(s, res["base_levels"], res["levels_per_decade"], res["max_levels"])
              for s in edges[:-1]]
    return out | {"levels": np.array(levels)} | {k: np.array(res[k]) for k in RESOLUTION[problem]}


def settings_mismatch(problem: str, setting: dict) -> list[str]:
    """The recorded settings of the package's ``problem`` table that differ from the config."""
    meta = ip.load_table(problem).metadata
    want = table_settings(problem, setting)
    return sorted(k for k, v in want.items() if k not in meta or not np.array_equal(np.asarray(meta[k]), v))


def fit_settings_mismatch(problem: str, setting: dict, scan: dict, bound_factor: float) -> list[str]:
    """The recorded fit settings of the package's corrected form that differ from the config."""
    fit = package_corrected()[problem]["fit"]
    u, d, nu1 = fit_grid(setting["grid"])
    want = {"grid": {"u": u, "d": d, "nu1": nu1}, "digits": int(setting["digits"]),
            "resolution": setting["resolution"], "scan_points": int(scan["n"]), "scan_seed": int(scan["seed"]),
            "scan_box": scan["box"], "bound_factor": float(bound_factor)}
    return sorted(k for k, v in want.items() if fit.get(k) != v)


def slice_dataset(*datasets, tables: dict, corrected: dict) -> xr.Dataset:
    """Rebuilt pieces and refits (input Datasets) against the package's files.

    ``tables``, ``corrected``: the config sections the package data must have been
    built with (``fastlaw.tables``, ``fastlaw.corrected``).
    """
    rows = []
    for problem in ip.PROBLEMS:
        table = ip.load_table(problem)
        for ds in sorted(of_kind(datasets, "piece", problem), key=lambda ds: int(ds.attrs["piece"])):
            p = int(ds.attrs["piece"])
            fresh = table_arrays(ds)["coefficients"]
            stored = table.pieces[p].ravel()
            same_shape = fresh.shape == stored.shape
            diff = float(np.max(np.abs(fresh - stored))) if same_shape else float("inf")
            rows.append((problem, p, fresh.size, diff))
    if not rows:
        raise ValueError("no rebuilt pieces (allowed: at least one piece Dataset)")
    fits = []
    package = {p: co.load_correction(p) for p in ip.PROBLEMS}
    for problem in ip.PROBLEMS:
        for ds in of_kind(datasets, "samples", problem):
            rec = package_corrected()[problem]["fit"]
            fits.append((problem, ds.coefficients.values, np.asarray(package[problem].coefficients),
                         float(ds.max_error_on_samples), float(rec["max_error_on_samples"])))
    mismatch = {p: settings_mismatch(p, tables[p]) for p in ip.PROBLEMS}
    fit_mismatch = {p: fit_settings_mismatch(p, corrected[p], corrected["scan"], corrected["bound_factor"])
                    for p in ip.PROBLEMS}
    problem, piece, size, diff = (np.array(v) for v in zip(*rows))
    data = {
        "piece_problem": ("rebuilt", problem.astype(str), {**ONE, "long_name": "table of the rebuilt piece"}),
        "piece": ("rebuilt", piece.astype(int), {**ONE, "long_name": "index of the rebuilt piece"}),
        "piece_coefficients": ("rebuilt", size.astype(int), {**ONE, "long_name": "coefficients of the piece"}),
        "max_coefficient_difference": ("rebuilt", diff,
                                       {**ONE, "long_name": "max |rebuilt - package| over the piece's coefficients"}),
        "settings_agree": ("problem", np.array([not mismatch[p] for p in ip.PROBLEMS]),
                           {**ONE, "long_name": "the table file records the config's layout, resolution and design"}),
        "fit_settings_agree": ("problem", np.array([not fit_mismatch[p] for p in ip.PROBLEMS]),
                               {**ONE, "long_name": "the corrected record holds the config's fit and scan design"}),
    }
    coords = {"problem": ("problem", list(ip.PROBLEMS), {**ONE, "long_name": "law"}),
              "rebuilt": ("rebuilt", np.arange(len(rows)), {**ONE, "long_name": "rebuilt piece"})}
    if fits:
        fp, fresh, stored, err, err_stored = (np.array(v) for v in zip(*fits))
        data |= {
            "fit_problem": ("refit", fp.astype(str), {**ONE, "long_name": "law refitted"}),
            "refit_coefficients": (("refit", "name"), fresh, {**ONE, "long_name": "p0..p4 refitted to fresh samples"}),
            "package_coefficients": (("refit", "name"), stored, {**ONE, "long_name": "p0..p4 of the package"}),
            "refit_max_error": ("refit", err, {**ONE, "long_name": "refit's max relative error on its samples"}),
            "package_max_error": ("refit", err_stored,
                                  {**ONE, "long_name": "recorded max relative error on the samples"}),
        }
        coords |= {"refit": ("refit", np.arange(len(fits)), {**ONE, "long_name": "refit"}),
                   "name": ("name", list(co.NAMES), {**ONE, "long_name": "coefficient of the corrected form"})}
    attrs = {"title": "Slice of the package data rebuilt from the solvers",
             "settings_mismatch": json.dumps(mismatch, sort_keys=True),
             "fit_settings_mismatch": json.dumps(fit_mismatch, sort_keys=True)}
    return xr.Dataset(data, coords=coords, attrs=attrs)
