r"""The layer stage's set "main": the edge-aware layer model (:mod:`bindercontact.layer.normal`) against FEM.

Held-out validation: ``n_points`` joints drawn at random (seeded) over the box
h0/a, nu2, log10(E1/M2), d, nu1 (uniform in each; E1/M2 the particle's Young's
over the binder's constrained modulus, as in the adequacy sweep). No point of this
set was used to build or tune the model: it has no fitted constant, and its error
estimate is the mode-truncation difference ``|C(n) - C(n - 2)|/C``. Each point is
solved by FEM with its error estimate, by the layer model at the modes of
``mode_study`` (its convergence), and by the reduced model (7) for comparison.

The band: a point is covered when the layer model's error against FEM is at most
its own estimate plus FEM's, ``|C/C_fem - 1| <= estimate + C_fem_error``.

Units: a = 1, G2 = 1, so compliances are in units of 1/(a G2).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import moduli
from bindercontact.fem import normal as fem
from bindercontact.layer import normal as layer
from bindercontact.reduced import normal
from bindercontact.replication import claims

_ONE = {"units": "1"}
_C_UNITS = {"units": "1/(a G2)"}


def draw_points(n_points, seed, h0_over_a_range, nu2_range, log10_ratio_range, d_range, nu1_range) -> dict:
    """``n_points`` joints uniform over the box (log-uniform in E1/M2), from ``seed``."""
    rng = np.random.default_rng(seed)

    def uniform(bounds):
        return rng.uniform(float(bounds[0]), float(bounds[1]), n_points)

    return {"h0": uniform(h0_over_a_range), "nu2": uniform(nu2_range),
            "stiffness_ratio": 10.0 ** uniform(log10_ratio_range), "d": uniform(d_range), "nu1": uniform(nu1_range)}


def layer_validation_dataset(n_points, seed, h0_over_a_range, nu2_range, log10_ratio_range, d_range, nu1_range,
                             grading, L, modes, lens_modes, mode_study, chunk, n_chunks) -> xr.Dataset:
    """The held-out comparison of the layer model with FEM (module docstring).

    The ``n_points`` points are drawn from ``seed`` as one set; this call computes the
    share ``chunk`` of ``n_chunks`` (points ``chunk``, ``chunk + n_chunks``, ...), so
    that chunks computed side by side and gathered along ``point`` give the whole set.

    ``*_range``: (low, high) of each coordinate of the box; ``grading``, ``L``:
    FEM resolution (:class:`bindercontact.fem.mesh.Resolution`); ``modes``,
    ``lens_modes``: the layer model served (its estimate from ``modes - 2``);
    ``mode_study``: the binder modes of the convergence study (ascending).
    """
    if not 0 <= chunk < n_chunks:
        raise ValueError(f"chunk={chunk!r} is out of range (allowed: 0 <= chunk < n_chunks = {n_chunks})")
    p = draw_points(n_points, seed, h0_over_a_range, nu2_range, log10_ratio_range, d_range, nu1_range)
    index = np.arange(n_points)[chunk::n_chunks]
    p = {k: np.asarray(v)[index] for k, v in p.items()}
    M2 = moduli.constrained_modulus(1.0, p["nu2"])
    E1 = p["stiffness_ratio"] * M2
    args = (E1, p["nu1"], 1.0, p["nu2"])
    joint = dict(h0=p["h0"], d=p["d"], a=1.0)
    C_fem, C_fem_err = fem.normal_compliance_with_error(*args, **joint, grading=grading, L=L)
    C, est = layer.normal_compliance_with_error(*args, **joint, modes=modes, lens_modes=lens_modes)
    study = np.stack([layer.normal_compliance(*args, **joint, modes=m, lens_modes=lens_modes) for m in mode_study])
    C_red = normal.compliance(E1, p["nu1"], M2, h0=p["h0"], d=p["d"], a=1.0)
    box = {"h0": p["h0"], "nu2": p["nu2"], "stiffness_ratio": p["stiffness_ratio"], "d": p["d"], "nu1": p["nu1"]}
    return layer_comparison_dataset(
        box, index, mode_study, C_fem, C_fem_err, C, est, study, C_red,
        names={"load": "normal", "compliance": "delta/P", "fem": "FEM", "reduced": "reduced model (7) with E2 = M2",
               "ratio": "E1/M2: particle Young's over binder constrained modulus",
               "title": "Edge-aware layer model against FEM on held-out points"},
        config={"seed": seed, "h0_over_a_range": h0_over_a_range, "nu2_range": nu2_range,
                "log10_ratio_range": log10_ratio_range, "d_range": d_range, "nu1_range": nu1_range,
                "fem_grading": grading, "fem_L": L, "modes": modes, "lens_modes": lens_modes},
        extra={})


def layer_comparison_dataset(box, index, mode_study, C_fem, C_fem_err, C, est, study, C_red, names, config,
                             extra) -> xr.Dataset:
    """The held-out comparison of a layer model with FEM at the points ``box`` (h0, nu2,
    stiffness_ratio, d, nu1 per point; ``index``: their indices in the drawn set).

    ``C_fem, C_fem_err``: FEM and its relative estimate; ``C, est``: the layer model
    and its estimate; ``study``: the layer model at each of ``mode_study`` modes;
    ``C_red``: the reduced model; ``names``: load, compliance (its definition), fem, reduced, ratio (the stiffness
    ratio's meaning) and title, as the attributes name them; ``config``: the set's
    parameters, kept as attributes; ``extra``: more per-point variables (may be empty).
    Compliances in units of 1/(a G2).
    """
    err = C / C_fem - 1.0
    band = est + C_fem_err
    point = ("point",)
    load = names["load"]
    box_names = {"h0": ("a", "binder thickness on the axis h0/a"), "nu2": ("1", "binder Poisson ratio"),
                 "stiffness_ratio": ("1", names["ratio"]), "d": ("1", "shape parameter d of eq. (1)"),
                 "nu1": ("1", "particle Poisson ratio")}
    ranges = ("h0_over_a_range", "nu2_range", "log10_ratio_range", "d_range", "nu1_range")
    return xr.Dataset(
        {
            "C_fem": (point, C_fem, {**_C_UNITS, "long_name": f"{load} compliance {names['compliance']} by "
                                                               f"{names['fem']}"}),
            "C_fem_error": (point, C_fem_err, {**_ONE, "long_name": "relative error estimate of C_fem (two meshes)"}),
            "C_layer": (point, C, {**_C_UNITS, "long_name": f"{load} compliance by the layer model, "
                                                            f"{config['modes']} modes"}),
            "C_layer_estimate": (point, est, {**_ONE, "long_name": "layer model's error estimate |C(n) - C(n-2)|/C"}),
            "rel_error": (point, err, {**_ONE, "long_name": "layer model against FEM, C/C_fem - 1"}),
            "band": (point, band, {**_ONE, "long_name": "error band: layer estimate + FEM estimate"}),
            "covered": (point, np.abs(err) <= band, {**_ONE, "long_name": "|rel_error| <= band"}),
            "rel_error_by_modes": (("modes",) + point, study / C_fem - 1.0,
                                   {**_ONE, "long_name": "layer model against FEM by number of binder modes"}),
            "rel_error_reduced": (point, C_red / C_fem - 1.0,
                                  {**_ONE, "long_name": f"{names['reduced']} against FEM"}),
        } | {k: (point, v, {"units": box_names[k][0], "long_name": box_names[k][1]}) for k, v in box.items()}
          | extra,
        coords={
            "point": ("point", index, {**_ONE, "long_name": "held-out point"}),
            "modes": ("modes", np.asarray(mode_study, int), {**_ONE, "long_name": "binder modes n"}),
        },
        attrs={"title": names["title"], "seed": int(config["seed"]),
               **{k: list(map(float, config[k])) for k in ranges},
               "fem_grading": float(config["fem_grading"]), "fem_L": float(config["fem_L"]),
               "modes": int(config["modes"]), "lens_modes": int(config["lens_modes"]), "G2": 1.0, "a": 1.0}
        | {k: v for k, v in config.items() if k == "n_points"},
    )


def worst_point(ds: xr.Dataset, values) -> dict:
    """The coordinates of the held-out point where ``|values|`` is largest, and its value."""
    i = int(np.argmax(np.abs(values)))
    return {k: float(ds[k][i]) for k in ("h0", "nu2", "stiffness_ratio", "d", "nu1")} | {"error": float(values[i])}


def layer_statistics(ds: xr.Dataset) -> dict:
    """What the layer judges read from a held-out validation set (normal or tangential):
    the largest and median error against FEM, the same with FEM's estimate added, the
    points the band covers, the worst error by number of modes and whether it falls
    with the modes at every point (FEM's estimate allowed)."""
    err = ds.rel_error.values
    by_modes = np.abs(ds.rel_error_by_modes.values)
    return {
        "err": err, "worst": float(np.max(np.abs(err))), "median": float(np.median(np.abs(err))),
        "with_fem": np.abs(err) + ds.C_fem_error.values, "covered": int(ds.covered.sum()), "n": ds.sizes["point"],
        "per_mode": {f"n={int(m)}": float(v) for m, v in zip(ds.modes.values, by_modes.max(axis=1))},
        "falls": bool(np.all(np.diff(by_modes, axis=0) <= ds.C_fem_error.values[None, :])),
        "band_use": float(np.max(np.abs(err) / ds.band.values)), "max_band": float(ds.band.max()),
    }


def layer_accuracy_claims(ds: xr.Dataset, path, load: str, model: str, fem_name: str,
                          reduced_sentence: str) -> list[dict]:
    """Verdicts ``layer-<load>-target``, ``-band`` and ``-modes`` of a layer model against FEM.

    ``ds``: a validation dataset (:func:`layer_statistics` reads it); ``model``,
    ``fem_name``: how the explanations name the model and the FEM; ``reduced_sentence``:
    the reduced model's error on the same points, as a sentence.
    """
    st = layer_statistics(ds)
    err, worst, median, with_fem = st["err"], st["worst"], st["median"], st["with_fem"]
    covered, n, per_mode, falls = st["covered"], st["n"], st["per_mode"], st["falls"]
    target = f"layer-{load}-target"
    return [
        claims.judge(
            target,
            {"max |error|": worst, "median |error|": median, "max |error| + FEM estimate": float(with_fem.max()),
             "worst at": worst_point(ds, err)},
            claims.holds(with_fem.max() <= claims.criterion(target, "tolerance")), path,
            f"{n} held-out points (seed {ds.attrs['seed']}): {model} with {ds.attrs['modes']} modes is "
            f"within {worst:.2%} of {fem_name} (median {median:.2%}; with FEM's estimate {with_fem.max():.2%}); "
            f"target 0.5 %, goal 0.3 %. {reduced_sentence}",
        ),
        claims.judge(
            f"layer-{load}-band", {"covered": covered, "points": n, "max band": st["max_band"],
                                   "max |error|/band": st["band_use"]},
            claims.holds(covered == n), path,
            f"|C/C_fem - 1| <= |C(n) - C(n-2)|/C + FEM's estimate at {covered} of {n} held-out points; "
            f"the band reaches {st['max_band']:.2%} and the error uses at most {st['band_use']:.0%} of it.",
        ),
        claims.judge(
            f"layer-{load}-modes", {"max |error| by modes": per_mode, "falls at every point": falls},
            claims.holds(falls), path,
            f"{model}'s error against FEM by number of binder modes (largest over the "
            "points): " + ", ".join(f"{k}: {v:.2%}" for k, v in per_mode.items())
            + ("; it falls with the modes at every point (FEM's estimate allowed)" if falls
               else "; it does not fall with the modes at every point"),
        ),
    ]


def judge_layer_claims(ds: xr.Dataset, path) -> list[dict]:
    """Verdicts on the layer model's accuracy target, its band and its convergence in modes.

    ``ds``: :func:`layer_validation_dataset`'s output; ``path``: the file it was read from.
    """
    reduced = float(np.max(np.abs(ds.rel_error_reduced.values)))
    return layer_accuracy_claims(ds, path, "normal", "the layer model", "FEM",
                                 f"The reduced model (7) on the same points: up to {reduced:.1%}.")
