"""Convergence of the tangential solvers: error against a fine reference as the resolution grows."""

from __future__ import annotations

import json
from dataclasses import asdict

import numpy as np
import xarray as xr

from bindercontact.reduced import tangential as T
from bindercontact.replication import reproducibility
from bindercontact.replication.stages.tangential.common import C_UNITS, MODELS, ONE, solve
from bindercontact.replication.sweeps import coords as _coords

#: A slope fitted to errors that reach rounding: reproducible across machines only to this.
SLOPE = {"reproducible_atol": reproducibility.FITTED_SLOPE}


def check_cases(cases) -> list[dict]:
    """The parameter cases of a study, each with keys stiffness_ratio, h0_over_a, d, nu1."""
    cases = list(cases)
    for c in cases:
        if set(c) != {"stiffness_ratio", "h0_over_a", "d", "nu1"}:
            raise ValueError(f"case {c!r} (allowed keys: stiffness_ratio, h0_over_a, d, nu1)")
    return cases


def _case_coords(cases):
    return {
        "case": ("case", np.arange(len(cases)), {**ONE, "long_name": "parameter case index"}),
        **{coord: ("case", np.array([float(c[k]) for c in cases]), {**ONE, "long_name": name})
           for coord, k, name in (
            ("ratio", "stiffness_ratio", "modulus ratio G1/G2"), ("h0_over_a", "h0_over_a", "binder thickness h0/a"),
            ("d", "d", "shape parameter d"), ("nu1", "nu1", "particle Poisson ratio nu1"))},
    }


def case_compliance(case, model, res, check=False) -> float:
    """C of one parameter case (a = G2 = 1, units 1/(a G2))."""
    return solve(case["stiffness_ratio"], case["nu1"], case["h0_over_a"], case["d"], model, res, check).compliance


def _observed_order(err, unknowns):
    """Pairwise observed algebraic order log(e_k/e_k+1)/log(N_k+1/N_k); NaN first (and at zero error)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.log(err[..., :-1] / err[..., 1:]) / np.log(unknowns[..., 1:] / unknowns[..., :-1])
    return np.concatenate([np.full(err.shape[:-1] + (1,), np.nan), np.where(np.isfinite(p), p, np.nan)], axis=-1)


def convergence_dataset(cases, levels, orders, fixed_order: int, fixed_levels: int, modes, mesh_modes: int,
                        modes_reference: int, reference: dict) -> xr.Dataset:
    """Error against a fine reference as the resolution grows, both models.

    Three studies: ``levels`` at ``order = fixed_order``; ``orders`` at ``levels =
    fixed_levels``; the scalar model's ``modes`` at the default mesh, against
    ``modes_reference`` modes. The mesh studies run the scalar model with
    ``mesh_modes`` modes against the ``reference`` mesh with the same modes (so they
    isolate the mesh error); the default resolution's error and error estimate are
    measured against the reference mesh with the default modes. ``cases``: dicts of
    stiffness_ratio = G1/G2, h0_over_a, d, nu1. Units a = 1, G2 = 1.
    """
    cases = check_cases(cases)
    ref_res = dict(reference)
    default = T.make_resolution()
    levels, orders, modes = (np.asarray(v, dtype=int) for v in (levels, orders, modes))
    ref_modes = int(modes_reference)
    if ref_modes <= int(modes.max()):
        raise ValueError(f"modes_reference={modes_reference!r} (allowed: above every value of modes {modes.tolist()})")
    nm, nc = len(MODELS), len(cases)
    ref_mesh = np.array([[case_compliance(c, m, {**ref_res, "modes": mesh_modes}) for c in cases]
                         for m in MODELS])
    ref_def = np.array([[case_compliance(c, m, {**ref_res, "modes": default.modes}) for c in cases]
                        for m in MODELS])

    def study(key, values, fixed):
        err = np.empty((nm, nc, values.size))
        size = np.empty((nm, values.size))
        for a, model in enumerate(MODELS):
            for k, v in enumerate(values):
                res = {key: int(v), **fixed, "modes": mesh_modes}
                for b, c in enumerate(cases):
                    sol = solve(c["stiffness_ratio"], c["nu1"], c["h0_over_a"], c["d"], model, res, check=False)
                    err[a, b, k] = abs(sol.compliance / ref_mesh[a, b] - 1.0)
                size[a, k] = sol.diagnostics.unknowns
        return err, size

    err_L, n_L = study("levels", levels, {"order": int(fixed_order)})
    err_p, n_p = study("order", orders, {"levels": int(fixed_levels)})
    err_m = np.array([[abs(case_compliance(c, "scalar", {"modes": int(n)})
                           / case_compliance(c, "scalar", {"modes": ref_modes}) - 1.0) for n in modes] for c in cases])
    checked = [[solve(c["stiffness_ratio"], c["nu1"], c["h0_over_a"], c["d"], m, {}) for c in cases] for m in MODELS]
    err_def = np.array([[abs(s.compliance / ref_def[a, b] - 1.0) for b, s in enumerate(row)]
                        for a, row in enumerate(checked)])
    est_def = np.array([[s.diagnostics.error_estimate for s in row] for row in checked])
    with np.errstate(divide="ignore"):
        rate_L = np.concatenate([np.full((nm, nc, 1), np.nan),
                                 -np.diff(np.log10(err_L), axis=-1) / np.diff(levels)], axis=-1)
    data = {
        "err_levels": (("model", "case", "levels"), err_L, {**ONE, "long_name": "|C/C_ref - 1|, order fixed"}),
        "unknowns_levels": (("model", "levels"), n_L, {**ONE, "long_name": "number of unknowns"}),
        "observed_order_levels": (("model", "case", "levels"), _observed_order(err_L, n_L[:, None, :]),
                                  {**ONE, **SLOPE, "long_name": "observed algebraic order in the number of unknowns"}),
        "decades_per_level": (("model", "case", "levels"), rate_L,
                              {**ONE, **SLOPE, "long_name": "error decades gained per added graded level"}),
        "err_order": (("model", "case", "order"), err_p, {**ONE, "long_name": "|C/C_ref - 1|, levels fixed"}),
        "unknowns_order": (("model", "order"), n_p, {**ONE, "long_name": "number of unknowns"}),
        "observed_order_order": (("model", "case", "order"), _observed_order(err_p, n_p[:, None, :]),
                                 {**ONE, **SLOPE, "long_name": "observed algebraic order in the number of unknowns"}),
        "err_modes": (("case", "modes"), err_m,
                      {**ONE, "long_name": f"scalar model |C(modes)/C({ref_modes} modes) - 1|, default mesh"}),
        "err_default": (("model", "case"), err_def,
                        {**ONE, "long_name": "default resolution |C/C_ref - 1| (reference mesh, default modes)"}),
        "estimate_default": (("model", "case"), est_def,
                             {**ONE, "long_name": "default resolution's own error estimate"}),
        "C_reference": (("model", "case"), ref_def, {**C_UNITS, "long_name": "reference compliance"}),
    }
    coords = {
        **_coords(model=(MODELS, "tangential model"), levels=(levels, "graded levels"),
                  order=(orders, "Gauss nodes per panel"), modes=(modes, "scalar-model modes")),
        **_case_coords(cases),
    }
    attrs = {"title": "Convergence of the tangential solvers", "fixed_order": int(fixed_order),
             "fixed_levels": int(fixed_levels), "mesh_modes": int(mesh_modes),
             "reference": json.dumps(ref_res, sort_keys=True),
             "default_resolution": json.dumps(asdict(default), sort_keys=True)}
    return xr.Dataset(data, coords=coords, attrs=attrs)
