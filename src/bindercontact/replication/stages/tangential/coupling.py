"""Scalar eq. (12) against the vector Cerruti problem as a function of nu1 (the "order nu1^2")."""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact.replication.stages.tangential.common import C_UNITS, MODELS, ONE, higher_modes, solve
from bindercontact.replication.sweeps import coords as _coords
from bindercontact.replication.sweeps import ratio_grid


def coupling_dataset(nu1, stiffness_ratio, d, h0_over_a: float, fit_max_nu: float,
                     resolution: dict) -> xr.Dataset:
    """Scalar (12) against vector Cerruti as a function of nu1, and the theta-independent approximation.

    ``axisymmetric`` is the scalar model truncated to q = q_0(r) (one mode: only the
    theta-average of u_x enforced). The exponent p of |C_scalar/C_vector - 1| ~ c nu1^p
    is fitted on 0 < nu1 <= ``fit_max_nu``. ``nu1``, ``stiffness_ratio`` (G1/G2), ``d``:
    the grid; ``resolution``: the solver's keywords (empty: its defaults). Units a = 1, G2 = 1.
    """
    nu = np.asarray(nu1, dtype=float)
    R = ratio_grid(stiffness_ratio)
    d = np.asarray(d, dtype=float)
    res = dict(resolution)
    h0 = float(h0_over_a)
    shape = (d.size, R.size, nu.size)
    C = np.empty((2,) + shape)
    C_axi = np.empty(shape)
    second = np.empty((2,) + shape)
    for idx in np.ndindex(shape):
        i, j, k = idx
        for m, model in enumerate(MODELS):
            s = solve(R[j], nu[k], h0, d[i], model, res)
            C[(m,) + idx] = s.compliance
            second[(m,) + idx] = higher_modes(s).max() / np.abs(s.traction[0]).max()
        C_axi[idx] = solve(R[j], nu[k], h0, d[i], "scalar", {**res, "modes": 1}, check=False).compliance
    rel = C[1] / C[0] - 1.0
    rel_axi = C_axi / C[0] - 1.0
    fit = (nu > 0) & (nu <= fit_max_nu)
    if fit.sum() < 2:
        raise ValueError(f"fit_max_nu={fit_max_nu!r} leaves fewer than two nu1 > 0 (allowed: >= 2)")
    expo = np.empty(shape[:2])
    coef = np.empty(shape[:2])
    for i, j in np.ndindex(shape[:2]):
        p, c = np.polyfit(np.log(nu[fit]), np.log(np.abs(rel[i, j, fit])), 1)
        expo[i, j], coef[i, j] = p, np.exp(c)
    dm = ("model", "d", "ratio", "nu1")
    data = {
        "C": (dm, C, {**C_UNITS, "long_name": "tangential compliance delta_x/P_x"}),
        "C_axisymmetric": (dm[1:], C_axi, {**C_UNITS, "long_name": "scalar model with q = q_0(r) only"}),
        "rel_diff": (dm[1:], rel, {**ONE, "long_name": "C_scalar/C_vector - 1"}),
        "rel_diff_axisymmetric": (dm[1:], rel_axi, {**ONE, "long_name": "C_axisymmetric/C_vector - 1"}),
        "second_mode": (dm, second, {**ONE, "long_name": "max |angular order >= 2 traction| / max |q_0|"}),
        "exponent": (("d", "ratio"), expo, {**ONE, "long_name": "fitted p in |C_scalar/C_vector - 1| ~ c nu1^p"}),
        "coefficient": (("d", "ratio"), coef, {**ONE, "long_name": "fitted c in |C_scalar/C_vector - 1| ~ c nu1^p"}),
    }
    coords = _coords(model=(MODELS, "tangential model"), d=(d, "shape parameter d of eq. (1)"),
                     ratio=(R, "modulus ratio G1/G2"), nu1=(nu, "particle Poisson ratio nu1"))
    attrs = {"title": "Scalar eq. (12) against the vector Cerruti problem", "h0_over_a": h0,
             "fit_max_nu": float(fit_max_nu), "units_note": "a = 1, G2 = 1"}
    return xr.Dataset(data, coords=coords, attrs=attrs)
