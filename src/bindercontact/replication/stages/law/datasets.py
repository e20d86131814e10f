r"""The contact law that chooses its model (:mod:`bindercontact.chooser`): its envelope, validation and map.

* :func:`envelope_dataset`: the modelling-error envelope of a reduced model
  (:mod:`bindercontact.fastlaw.envelope`) at its nodes, from the layer model; :func:`write_envelope`
  writes it as the package data file.
* :func:`envelope_validation_dataset`: the package envelope against the reduced model's
  error at random points of the box (layer model as reference, a seed not used to build
  it) and at the layer model's held-out FEM points; the layer bound against FEM there;
  the package data against the rebuild at the rebuild's nodes.
* :func:`law_heldout_dataset`: the law at each tolerance on the held-out FEM points.
* :func:`model_choice_dataset`: which model serves at each tolerance over a dense
  (h0/a, E1/M2 or G1/G2) grid per nu2, and the wall time a contact costs.

Units: a = 1, G2 = 1 (compliances in 1/(a G2)); errors dimensionless.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from bindercontact import chooser, moduli
from bindercontact.fastlaw import envelope
from bindercontact.replication import claims, reproducibility

_ONE = {"units": "1"}
_AXES = ("h0", "nu2", "log10_ratio")
_TOL = {**_ONE, "long_name": "relative tolerance rtol asked of the law"}
_MODEL = {**_ONE, "long_name": "model, cheapest first"}


def envelope_dataset(problem, h0_over_a, nu2, log10_ratio, d, nu1) -> xr.Dataset:
    """Node values of ``problem``'s envelope (:func:`bindercontact.fastlaw.envelope.node_values`) over
    the nodes ``h0_over_a``, ``nu2``, ``log10_ratio``, maximized over the grids ``d`` and ``nu1``."""
    v = envelope.node_values(problem, h0_over_a, nu2, log10_ratio, d, nu1)
    return xr.Dataset(
        {"values": (_AXES, v, {**_ONE, "long_name": "max |C_reduced/C_layer - 1| + layer bound"})},
        coords={"h0": ("h0", np.asarray(h0_over_a, float), {"units": "a", "long_name": "h0/a"}),
                "nu2": ("nu2", np.asarray(nu2, float), {**_ONE, "long_name": "binder Poisson ratio"}),
                "log10_ratio": ("log10_ratio", np.asarray(log10_ratio, float),
                                {**_ONE, "long_name": "log10 E1/M2 (normal) or G1/G2 (tangential)"})},
        attrs={"title": f"Modelling-error envelope of the reduced {problem} model", "problem": problem,
               "grid_d": list(map(float, d)), "grid_nu1": list(map(float, nu1)),
               "layer_factor": envelope.LAYER_FACTOR, "layer_floor": envelope.LAYER_FLOOR},
    )


def write_envelope(ds: xr.Dataset, path, margin) -> None:
    """Write ``ds`` (:func:`envelope_dataset`) with the relative ``margin`` as package data (.npz)."""
    envelope.write_table(path, ds.attrs["problem"], {k: ds[k].values for k in _AXES}, ds["values"].values,
                         margin, {"d": ds.attrs["grid_d"], "nu1": ds.attrs["grid_nu1"]})


def _package_difference(problem: str, rebuilt: xr.Dataset) -> float:
    """Largest absolute difference of the package envelope from ``rebuilt`` at the rebuilt nodes
    (inf if a rebuilt node or grid is not the package's). An envelope value is a relative
    error, so its rounding spread is absolute (:mod:`bindercontact.replication.reproducibility`)."""
    packaged = envelope.load_table(problem)
    index = []
    for k in _AXES:
        nodes = packaged[k]
        i = np.searchsorted(nodes, rebuilt[k].values)
        if np.any(i >= nodes.size) or not np.array_equal(nodes[np.minimum(i, nodes.size - 1)], rebuilt[k].values):
            return np.inf
        index.append(i)
    grids = all(np.array_equal(packaged[f"grid_{g}"], rebuilt.attrs[f"grid_{g}"]) for g in ("d", "nu1"))
    v = packaged["values"][np.ix_(*index)]
    return float(np.max(np.abs(v - rebuilt["values"].values))) if grids else np.inf


def envelope_validation_dataset(env_normal, env_tangential, held_normal, held_tangential, n_points,
                                seed) -> xr.Dataset:
    """The package envelopes against random layer points and held-out FEM points, and against
    the rebuild (module docstring).

    ``env_*``: :func:`envelope_dataset` outputs (the rebuild, at the package's nodes or a
    subset); ``held_*``: the layer validation sets (``layer/normal.nc``,
    ``layer/tangential.nc``); ``n_points`` random points per problem from ``seed``,
    uniform over the box (log-uniform ratio).
    """
    out = {}
    for problem, env, held in (("normal", env_normal, held_normal), ("tangential", env_tangential, held_tangential)):
        rng = np.random.default_rng(seed)
        box = envelope.BOX
        h, nu2, d, nu1 = (rng.uniform(*box[k], n_points) for k in ("h0", "nu2", "d", "nu1"))
        r = 10.0 ** rng.uniform(np.log10(box["ratio"][0]), np.log10(box["ratio"][1]), n_points)
        C_red, C, est = envelope.reduced_and_layer(problem, h, nu2, r, d, nu1)
        e = np.abs(C_red / C - 1.0) + envelope.layer_bound(est)
        b = envelope.modelling_bound(problem, h, nu2, r, d, nu1)
        p = {k: held[k].values for k in ("h0", "nu2", "stiffness_ratio", "d", "nu1")}
        e_fem = np.abs(held.rel_error_reduced.values) + held.C_fem_error.values
        b_fem = envelope.modelling_bound(problem, p["h0"], p["nu2"], p["stiffness_ratio"], p["d"], p["nu1"])
        layer_b = envelope.layer_bound(held.C_layer_estimate.values)
        rnd, hld = f"{problem}_random", f"{problem}_held"
        out |= {
            f"{problem}_random_error": (rnd, e, {**_ONE, "long_name": "|C_red/C_layer - 1| + layer bound, random"}),
            f"{problem}_random_bound": (rnd, b, {**_ONE, "long_name": "package envelope there"}),
            f"{problem}_fem_error": (hld, e_fem, {**_ONE, "long_name": "|C_red/C_fem - 1| + FEM estimate, held out"}),
            f"{problem}_fem_bound": (hld, b_fem, {**_ONE, "long_name": "package envelope there"}),
            f"{problem}_layer_error": (hld, np.abs(held.rel_error.values),
                                       {**_ONE, "long_name": "|C_layer/C_fem - 1| at held-out points"}),
            f"{problem}_layer_bound": (hld, layer_b, {**_ONE, "long_name": "layer bound there"}),
            f"{problem}_package_difference": ((), _package_difference(problem, env),
                                              {**_ONE, "long_name": "max |difference| of the package envelope "
                                                                    "from the rebuild at its nodes"}),
        }
    return xr.Dataset(out, attrs={"title": "Validation of the modelling-error envelopes", "seed": int(seed),
                                  "n_points": int(n_points)})


def _held_args(problem, held):
    """(law, first modulus, second modulus) of the held-out points, G2 = 1."""
    r = held.stiffness_ratio.values
    if problem == "normal":
        M2 = moduli.constrained_modulus(1.0, held.nu2.values)
        return chooser.normal, r * M2, M2
    return chooser.tangential, r, np.ones_like(r)


def law_heldout_dataset(held_normal, held_tangential, tolerances) -> xr.Dataset:
    """The chosen law at each of ``tolerances`` on the layer validation sets' held-out FEM points."""
    tol = np.asarray(tolerances, float)
    out = {}
    for problem, held in (("normal", held_normal), ("tangential", held_tangential)):
        law, m1, m2 = _held_args(problem, held)
        dim = (f"{problem}_point",)
        err, model, bound = [], [], []
        for t in tol:
            res = law(m1, held.nu1.values, m2, h0=held.h0.values, d=held.d.values, a=1.0, nu2=held.nu2.values,
                      rtol=float(t), allow_fem=True)
            err.append(res.compliance / held.C_fem.values - 1.0)
            model.append([chooser.MODELS.index(m) for m in res.model])
            bound.append(res.error)
        out |= {
            f"{problem}_rel_error": (("tol",) + dim, np.array(err),
                                     {**_ONE, "long_name": "law against FEM, C/C_fem - 1"}),
            f"{problem}_bound": (("tol",) + dim, np.array(bound), {**_ONE, "long_name": "the law's bound"}),
            f"{problem}_model": (("tol",) + dim, np.array(model), {**_ONE, "long_name": "index into model"}),
            f"{problem}_fem_error": (dim, held.C_fem_error.values, {**_ONE, "long_name": "FEM's error estimate"}),
            f"{problem}_h0": (dim, held.h0.values, {"units": "a", "long_name": "h0/a"}),
        }
    return xr.Dataset(out, coords={"tol": ("tol", tol, _TOL), "model": ("model", list(chooser.MODELS), _MODEL)},
                      attrs={"title": "The chosen contact law on held-out FEM points"})


def model_choice_dataset(tolerances, nu2, h0_over_a_range, n_h0_over_a, log10_ratio_range, n_log10_ratio, d,
                         nu1) -> xr.Dataset:
    """The model that serves each point of a dense grid, its bound, and the cost a contact.

    Grid: ``n_h0_over_a`` log-spaced h0/a over ``h0_over_a_range``, ``n_log10_ratio`` log-spaced E1/M2
    (normal) or G1/G2 (tangential) over ``10**log10_ratio_range``, each of ``nu2``, at
    ``d`` and ``nu1``; G2 = 1, a = 1. ``seconds_per_contact``: wall time of the law's
    call over the grid divided by its size (single thread; not reproducible bit for bit).
    """
    tol = np.asarray(tolerances, float)
    h0 = np.geomspace(*h0_over_a_range, int(n_h0_over_a))
    ratio = np.logspace(*log10_ratio_range, int(n_log10_ratio))
    N, H, R = np.meshgrid(np.asarray(nu2, float), h0, ratio, indexing="ij")
    dims = ("problem", "tol", "nu2", "h0", "ratio")
    model = np.zeros((2, tol.size) + N.shape, int)
    bound = np.zeros(model.shape)
    seconds = np.zeros((2, tol.size))
    for i, problem in enumerate(("normal", "tangential")):
        M2 = moduli.constrained_modulus(1.0, N)
        law, m1, m2 = (chooser.normal, R * M2, M2) if problem == "normal" else (chooser.tangential, R, 1.0)
        for j, t in enumerate(tol):
            t0 = time.perf_counter()
            res = law(m1, nu1, m2, h0=H, d=d, a=1.0, nu2=N, rtol=float(t), allow_fem=True)
            seconds[i, j] = (time.perf_counter() - t0) / N.size
            model[i, j] = np.vectorize(chooser.MODELS.index)(res.model)
            bound[i, j] = res.error
    return xr.Dataset(
        {"model_index": (dims, model, {**_ONE, "long_name": "index into model of the model served"}),
         "bound": (dims, bound, {**_ONE, "long_name": "the served model's relative error bound"}),
         "seconds_per_contact": (("problem", "tol"), seconds, {"units": "s", "long_name": "wall time per contact"})},
        coords={"problem": ("problem", ["normal", "tangential"], {**_ONE, "long_name": "load"}),
                "tol": ("tol", tol, _TOL),
                "nu2": ("nu2", np.asarray(nu2, float), {**_ONE, "long_name": "binder Poisson ratio"}),
                "h0": ("h0", h0, {"units": "a", "long_name": "h0/a"}),
                "ratio": ("ratio", ratio, {**_ONE, "long_name": "E1/M2 (normal), G1/G2 (tangential)"}),
                "model": ("model", list(chooser.MODELS), _MODEL)},
        attrs={"title": "Model served by the chosen contact law", "d": float(d), "nu1": float(nu1)},
    )


def judge_envelope_claims(ds: xr.Dataset, path) -> list[dict]:
    """Verdicts on the envelopes and the layer bound (``ds``: :func:`envelope_validation_dataset`)."""
    records = []
    for problem in ("normal", "tangential"):
        q = {k: ds[f"{problem}_{k}"].values for k in ("random_error", "random_bound", "fem_error", "fem_bound",
                                                      "layer_error", "layer_bound")}
        use_r, use_f = q["random_error"] / q["random_bound"], q["fem_error"] / q["fem_bound"]
        use_l = q["layer_error"] / q["layer_bound"]
        diff = float(ds[f"{problem}_package_difference"])
        ok = bool(np.all(use_r <= 1) and np.all(use_f <= 1) and diff <= reproducibility.ENVELOPE_VALUE)
        records.append(claims.judge(
            f"envelope-{problem}",
            {"random points": int(use_r.size), "max error/envelope, random": float(use_r.max()),
             "held-out FEM points": int(use_f.size), "max error/envelope, FEM": float(use_f.max()),
             "package vs rebuild": diff},
            claims.holds(ok), path,
            f"{problem}: the reduced model's error is below the envelope at all {use_r.size} random points (at "
            f"most {use_r.max():.0%} of it) and all {use_f.size} held-out FEM points (at most {use_f.max():.0%}); "
            f"package data equal to the rebuild to {diff:.1e} (absolute; tolerance "
            f"{reproducibility.ENVELOPE_VALUE:.0e}, the spread over BLAS kernels times {reproducibility.SAFETY:g})."))
        records.append(claims.judge(
            f"layer-bound-{problem}", {"points": int(use_l.size), "max error/bound": float(use_l.max())},
            claims.holds(bool(np.all(use_l <= 1))), path,
            f"{problem}: |C_layer/C_fem - 1| <= {envelope.LAYER_FACTOR:g} x estimate + {envelope.LAYER_FLOOR:g} at "
            f"all {use_l.size} held-out points (at most {use_l.max():.0%} of it)."))
    return records


def judge_contact_law_claims(held: xr.Dataset, grid: xr.Dataset, held_path, grid_path) -> list[dict]:
    """Verdicts on the law at 1 % and 5 % (``held``: :func:`law_heldout_dataset`; ``grid``:
    :func:`model_choice_dataset`)."""
    fem = chooser.MODELS.index("fem")
    worst, served = {}, {}
    for problem in ("normal", "tangential"):
        e = np.abs(held[f"{problem}_rel_error"].sel(tol=0.01).values) + held[f"{problem}_fem_error"].values
        worst[problem] = float(e.max())
        m = held[f"{problem}_model"].sel(tol=0.01).values
        served[problem] = {str(held.model.values[k]): int(np.sum(m == k)) for k in np.unique(m)}
    one = claims.judge(
        "law-rtol-1pct", {"max |C/C_fem - 1| + FEM estimate": worst, "models served": served},
        claims.holds(max(worst.values()) <= 0.01), held_path,
        "rtol = 0.01 on the held-out FEM points: within " + ", ".join(f"{v:.2%} ({k})" for k, v in worst.items())
        + " of FEM, FEM's estimate included; served: " + "; ".join(f"{k} {v}" for k, v in served.items()))
    fem_calls = sum(int(np.sum(held[f"{p}_model"].sel(tol=0.05).values == fem)) for p in ("normal", "tangential"))
    fem_calls += int(np.sum(grid.model_index.sel(tol=0.05).values == fem))
    e5 = max(float((np.abs(held[f"{p}_rel_error"].sel(tol=0.05)) + held[f"{p}_fem_error"]).max())
             for p in ("normal", "tangential"))
    cost = {f"{p}": float(grid.seconds_per_contact.sel(problem=p, tol=0.05)) for p in ("normal", "tangential")}
    five = claims.judge(
        "law-rtol-5pct", {"FEM calls": fem_calls, "max |C/C_fem - 1| + FEM estimate": e5,
                          "seconds per contact on the map": cost},
        claims.holds(fem_calls == 0 and e5 <= 0.05), [held_path, grid_path],
        f"rtol = 0.05: no FEM call on the held-out points or the map grid (h0/a 0.01-0.25), within {e5:.2%} of "
        "FEM; " + ", ".join(f"{k} {v * 1e3:.2f} ms a contact" for k, v in cost.items()) + " on the map.")
    return [one, five]
