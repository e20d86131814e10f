"""The Fig. 4 scene of the normal compliance: every method, the closed forms, the limits."""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.reduced import normal as nm
from bindercontact.replication import reproducibility
from bindercontact.replication.progress import Progress
from bindercontact.replication.stages.normal.common import C_UNITS, H_SOURCES, ONE, pr_min_slope
from bindercontact.replication.sweeps import coords as _coords
from bindercontact.replication.sweeps import ratio_grid


def sweep_dataset(stiffness_ratio, d, h0_over_a: float, nu1: float, methods_resolution: dict,
                  extreme_stiffness_ratio) -> xr.Dataset:
    """The Fig. 4 scene: C of every method, the closed forms, C_norm (46), errors, premises.

    ``stiffness_ratio``: E1/E2 (a list, or ``{lo, hi, n}`` log-spaced); ``d``: shape
    parameters d of eq. (1); ``h0_over_a``, ``nu1``: the scene; ``methods_resolution``
    maps each method to its resolution keywords (``"accurate"`` is required: it is the
    reference of every relative error). At each point the accurate solution also gives
    the premise check of p(r) r increasing; at ``extreme_stiffness_ratio`` the limits of eqs.
    (17), (20), (22), (24) are measured. Units a = 1, E2 = 1.
    """
    ratios = ratio_grid(stiffness_ratio)
    d = np.asarray(d, dtype=float)
    mres = dict(methods_resolution)
    if "accurate" not in mres:
        raise ValueError(f"methods_resolution={list(mres)!r} (allowed: must include 'accurate')")
    methods = ["accurate"] + [m for m in mres if m != "accurate"]
    h0 = float(h0_over_a)

    def accurate_grid(rs):
        tick = Progress(len(rs) * len(d), "accurate solves (normal)")
        sols = [[tick.step(nm.solve(r, nu1, 1.0, h0=h0, d=dd, **mres["accurate"], a=1.0)) for r in rs] for dd in d]
        return sols, np.array([[s.C for s in row] for row in sols])

    sols, C_acc = accurate_grid(ratios)
    C = np.stack(
        [C_acc]
        + [nm.compliance(ratios[None, :], nu1, 1.0, h0=h0, d=d[:, None], method=m, **mres[m],
                         a=1.0) for m in methods[1:]]
    )
    est = np.array([[s.error_estimate for s in row] for row in sols])
    conv = np.array([[s.converged for s in row] for row in sols])
    princ = np.array([[pr_min_slope(s) for s in row] for row in sols])

    R, D = ratios[None, :], d[:, None]
    C1 = cf.binder_compliance_normal(1.0, h0, d, a=1.0)
    C2 = cf.particle_compliance_normal(ratios, nu1, a=1.0)
    C_best = cf.normal_compliance(R, nu1, 1.0, h0=h0, d=D, estimate="best", a=1.0)
    C_up = np.stack([cf.normal_compliance(R, nu1, 1.0, h0=h0, d=D, estimate="upper", H_source=s,
                                          a=1.0) for s in H_SOURCES])
    C_lo = cf.normal_compliance(R, nu1, 1.0, h0=h0, d=D, estimate="lower", a=1.0)
    C_ref = 1.0 / ratios + 1.0

    ext = np.asarray(extreme_stiffness_ratio, dtype=float)
    ext_sols, C_ext = accurate_grid(ext)
    lim = np.array([[_limit_deviations(s, h0, dd) for s in row] for row, dd in zip(ext_sols, d)])
    eps_ext = nm.binder_parameter(ext, nu1, 1.0, h0, a=1.0)

    dims, dm = ("d", "ratio"), ("scheme", "d", "ratio")
    data = {
        "C": (dm, C, {**C_UNITS, "long_name": "normal compliance delta_z/P_z by method"}),
        "C_norm": (dm, C / C_ref, {**ONE, "long_name": "normalized compliance C/C_ref, eq. (46)"}),
        "rel_dev": (dm, C / C_acc - 1.0, {**ONE, "long_name": "C/C_accurate - 1"}),
        "error_estimate": (dims, est, {**ONE, "long_name": "accurate method's error estimate"}),
        "converged": (dims, conv, {**ONE, "long_name": "accurate method met its tolerance"}),
        "pr_min_slope": (dims, princ, {**ONE, "long_name": "min slope of p r between nodes, units max(p r)/a"}),
        "C1z": ("d", C1, {**C_UNITS, "long_name": "binder compliance C1z, eq. (20)"}),
        "C2z": ("ratio", C2, {**C_UNITS, "long_name": "particle compliance C2z, eq. (24)"}),
        "C_ref": ("ratio", C_ref, {**C_UNITS, "long_name": "reference compliance (1/a)(1/E1 + 1/E2), eq. (47)"}),
        "C_best": (dims, C_best, {**C_UNITS, "long_name": "best estimate C1z + C2z, eq. (42)"}),
        "C_upper": (("H_source",) + dims, C_up, {**C_UNITS, "long_name": "upper bound C1z + b1 C2z, eq. (31)"}),
        "C_lower": (dims, C_lo, {**C_UNITS, "long_name": "lower bound b2 C1z + C2z, eq. (39)"}),
        "C_norm_best": (dims, C_best / C_ref, {**ONE, "long_name": "(C1z + C2z)/C_ref, eq. (46)"}),
        "C_norm_upper": (("H_source",) + dims, C_up / C_ref, {**ONE, "long_name": "upper bound / C_ref"}),
        "C_norm_lower": (dims, C_lo / C_ref, {**ONE, "long_name": "lower bound / C_ref"}),
        "best_rel_dev": (dims, C_best / C_acc - 1.0, {**ONE, "long_name": "(C1z + C2z)/C_accurate - 1"}),
        "C_extreme": (("d", "ratio_extreme"), C_ext, {**C_UNITS, "long_name": "accurate C at extreme E1/E2"}),
        "eps_extreme": ("ratio_extreme", eps_ext, {**ONE, "long_name": "binder parameter eps at extreme E1/E2"}),
        "pr_min_slope_extreme": (("d", "ratio_extreme"), np.array(
            [[pr_min_slope(s) for s in row] for row in ext_sols]),
            {**ONE, "reproducible_atol": reproducibility.FITTED_SLOPE,
             "long_name": "min slope of p r between nodes, units max(p r)/a, extreme E1/E2"}),
        "dev_p_rigid_particle": (("d", "ratio_extreme"), lim[..., 0],
                                 {**ONE, "long_name": "max |p/p1 - 1| over nodes, p1 of eq. (17)"}),
        "dev_C_rigid_particle": (("d", "ratio_extreme"), lim[..., 1],
                                 {**ONE, "long_name": "|C/C1z - 1|, C1z of eq. (20)"}),
        "dev_p_rigid_binder": (("d", "ratio_extreme"), lim[..., 2],
                               {**ONE, "long_name": "max |p/p2 - 1| over nodes r <= 0.9a, p2 of eq. (22) corrected"}),
        "dev_C_rigid_binder": (("d", "ratio_extreme"), lim[..., 3],
                               {**ONE, "long_name": "|C/C2z - 1|, C2z of eq. (24)"}),
    }
    coords = _coords(
        scheme=(methods, "solution method (normal.compliance method=)"),
        d=(d, "shape parameter d of eq. (1)"),
        ratio=(ratios, "modulus ratio E1/E2"),
        H_source=(H_SOURCES, "source of H(d) in b1"),
        ratio_extreme=(ext, "extreme modulus ratio E1/E2"),
    )
    attrs = {
        "title": "Normal compliance, the Fig. 4 scene",
        "h0_over_a": h0,
        "nu1": float(nu1),
        "methods_resolution": json.dumps(mres, sort_keys=True),
        "units_note": "a = 1, E2 = 1",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _limit_deviations(sol: nm.NormalSolution, h0: float, d: float) -> tuple:
    """Deviations from the rigid-particle (17, 20) and rigid-binder (22, 24) limits."""
    r, p, Pz = sol.r, sol.p, sol.P_z
    p1 = Pz * h0 / (np.pi * h0 * (1.0 + d * r**2) * cf.X(d))
    p2 = Pz / (2.0 * np.pi) / np.sqrt((1.0 - r) * (1.0 + r))
    inner = r <= 0.9
    C1 = float(cf.binder_compliance_normal(1.0, h0, d, a=1.0))
    C2 = np.pi * h0 / (2.0 * sol.epsilon)  # C2z = (1 - nu1^2)/(2 E1) = pi h0/(2 eps) for a = E2 = 1
    return (
        float(np.max(np.abs(p / p1 - 1.0))),
        abs(sol.C / C1 - 1.0),
        float(np.max(np.abs(p[inner] / p2[inner] - 1.0))),
        abs(sol.C / C2 - 1.0),
    )
