"""The Fig. 4 scene of the tangential compliance: both models, the closed forms, the limits."""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.reduced import tangential as T
from bindercontact.replication.progress import Progress
from bindercontact.replication.stages.tangential.common import (
    C_UNITS,
    H_SOURCES,
    MODELS,
    ONE,
    Q_UNITS,
    SLOPE_PROFILES,
    higher_modes,
    qrho_min_slope,
    solve,
)
from bindercontact.replication.sweeps import coords as _coords
from bindercontact.replication.sweeps import ratio_grid


def sweep_dataset(stiffness_ratio, d, h0_over_a: float, nu1: float, extreme_stiffness_ratio,
                  resolution: dict) -> xr.Dataset:
    """The Fig. 4 scene for the tangential compliance: both models, closed forms, C_norm, limits.

    ``stiffness_ratio``: G1/G2 (a list, or ``{lo, hi, n}`` log-spaced); ``d``: shape
    parameters d of eq. (1); ``h0_over_a``, ``nu1``: the scene; ``resolution``: the
    solver's keywords (empty: its defaults, verified against a second resolution).
    C_norm = C/C_ref with C_ref = (1/a)(1/G1 + 1/G2), the analogue of (46)–(47). At
    each point the premise "q rho increasing" is measured; at ``extreme_stiffness_ratio`` the
    limits of eqs. (18), (21) (rigid particle) and (23), (25) (rigid binder). Units
    a = 1, G2 = 1.
    """
    ratios = ratio_grid(stiffness_ratio)
    d = np.asarray(d, dtype=float)
    ext = np.asarray(extreme_stiffness_ratio, dtype=float)
    res = dict(resolution)
    h0 = float(h0_over_a)

    def grid(rs):
        tick = Progress(len(rs) * len(d) * len(MODELS), "tangential solves")
        return [[[tick.step(solve(r, nu1, h0, dd, model, res)) for r in rs] for dd in d] for model in MODELS]

    sols, ext_sols = grid(ratios), grid(ext)

    def field(get, rows):
        return np.array([[[get(s) for s in row] for row in block] for block in rows])

    C = field(lambda s: s.compliance, sols)
    q0 = field(lambda s: s.traction[0], sols)
    q2 = field(lambda s: s.traction[1] if s.traction.shape[0] > 1 else 0.0 * s.r, sols)
    slopes = np.stack([field(lambda s: qrho_min_slope(s), sols),
                       field(lambda s: qrho_min_slope(s, 0.0), sols),
                       field(lambda s: qrho_min_slope(s, 0.5 * np.pi), sols)], axis=-1)
    R, D = ratios[None, :], d[:, None]
    C1 = cf.binder_compliance_tangential(1.0, h0, d, a=1.0)
    C2 = cf.particle_compliance_tangential(ratios, nu1, a=1.0)
    C_best = cf.tangential_compliance(R, nu1, 1.0, h0=h0, d=D, estimate="best", a=1.0)
    C_up = np.stack([cf.tangential_compliance(R, nu1, 1.0, h0=h0, d=D, estimate="upper", H_source=s, a=1.0)
                     for s in H_SOURCES])
    C_lo = cf.tangential_compliance(R, nu1, 1.0, h0=h0, d=D, estimate="lower", a=1.0)
    C_ref = 1.0 / ratios + 1.0
    lim = field(lambda s: _limit_deviations(s), ext_sols)

    dm, dims, de = ("model", "d", "ratio"), ("d", "ratio"), ("model", "d", "ratio_extreme")
    r_nodes = sols[0][0][0].r
    data = {
        "C": (dm, C, {**C_UNITS, "long_name": "tangential compliance delta_x/P_x"}),
        "C_norm": (dm, C / C_ref, {**ONE, "long_name": "normalized compliance C/C_ref, as eq. (46)"}),
        "error_estimate": (dm, field(lambda s: s.diagnostics.error_estimate, sols),
                           {**ONE, "long_name": "relative error estimate (second resolution)"}),
        "converged": (dm, field(lambda s: s.diagnostics.converged, sols),
                      {**ONE, "long_name": "error estimate within tolerance"}),
        "condition_number": (dm, field(lambda s: s.diagnostics.condition_number, sols),
                             {**ONE, "long_name": "1-norm condition number estimate of the system"}),
        "q_mode0": (dm + ("r",), q0, {**Q_UNITS, "long_name": "traction mode 0: S (vector) or q_0 (scalar)"}),
        "q_mode2": (dm + ("r",), q2, {**Q_UNITS, "long_name":
                    "traction of angular order 2: D of q_x + i q_y = S + D e^{2i theta} (vector), "
                    "q_1 of q_x = sum q_n cos(2n theta) (scalar)"}),
        "qrho_min_slope": (dm + ("profile",), slopes,
                           {**ONE, "long_name": "min slope of q_x rho between nodes, units max(q_x rho)/a"}),
        "C1x": ("d", C1, {**C_UNITS, "long_name": "binder compliance C1x, eq. (21)"}),
        "C2x": ("ratio", C2, {**C_UNITS, "long_name": "particle compliance C2x, eq. (25)"}),
        "C_ref": ("ratio", C_ref, {**C_UNITS, "long_name": "reference compliance (1/a)(1/G1 + 1/G2)"}),
        "C_best": (dims, C_best, {**C_UNITS, "long_name": "best estimate C1x + C2x, eq. (43)"}),
        "C_upper": (("H_source",) + dims, C_up,
                    {**C_UNITS, "long_name": "upper bound C1x + 2 b1/(2 - nu1) C2x, eq. (35)"}),
        "C_lower": (dims, C_lo, {**C_UNITS, "long_name": "lower bound b2 C1x + C2x, eq. (41)"}),
        "C_norm_best": (dims, C_best / C_ref, {**ONE, "long_name": "(C1x + C2x)/C_ref"}),
        "C_norm_upper": (("H_source",) + dims, C_up / C_ref, {**ONE, "long_name": "upper bound / C_ref"}),
        "C_norm_lower": (dims, C_lo / C_ref, {**ONE, "long_name": "lower bound / C_ref"}),
        "best_rel_dev": (dm, C_best[None] / C - 1.0, {**ONE, "long_name": "(C1x + C2x)/C - 1"}),
        "C_extreme": (de, field(lambda s: s.compliance, ext_sols),
                      {**C_UNITS, "long_name": "C at extreme G1/G2"}),
        "converged_extreme": (de, field(lambda s: s.diagnostics.converged, ext_sols),
                              {**ONE, "long_name": "error estimate within tolerance at extreme G1/G2"}),
        "dev_C_rigid_particle": (de, lim[..., 0], {**ONE, "long_name": "|C/C1x - 1|, C1x of eq. (21)"}),
        "dev_q_rigid_particle": (de, lim[..., 1],
                                 {**ONE, "long_name": "max |q_0/q1 - 1| over nodes, q1 of eq. (18)"}),
        "dev_C_rigid_binder": (de, lim[..., 2], {**ONE, "long_name": "|C/C2x - 1|, C2x of eq. (25)"}),
        "dev_q_rigid_binder": (de, lim[..., 3],
                               {**ONE, "long_name": "max |q_0/q2 - 1| over nodes r <= 0.9a, q2 of eq. (23)"}),
        "theta_dependence": (de, lim[..., 4],
                             {**ONE, "long_name": "max |angular order >= 2 traction| / max |q_0|, all nodes"}),
        "theta_dependence_inner": (de, lim[..., 5], {**ONE, "long_name":
                                   "max |angular order >= 2 traction| / max |q_0|, nodes r <= 0.9a"}),
    }
    coords = _coords(
        model=(MODELS, "tangential model (tangential.solve model=)"),
        d=(d, "shape parameter d of eq. (1)"),
        ratio=(ratios, "modulus ratio G1/G2"),
        ratio_extreme=(ext, "extreme modulus ratio G1/G2"),
        H_source=(H_SOURCES, "source of H(d) in b1"),
        profile=(SLOPE_PROFILES, "which q_x rho: theta-average or at a fixed theta"),
        r=(r_nodes, "collocation radius r/a", "a"),
    )
    attrs = {
        "title": "Tangential compliance, the Fig. 4 scene",
        "h0_over_a": h0,
        "nu1": float(nu1),
        "resolution": json.dumps(sols[0][0][0].diagnostics.resolution, sort_keys=True),
        "units_note": "a = 1, G2 = 1",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _limit_deviations(sol: T.TangentialSolution) -> tuple:
    """Deviations from the rigid-particle (18, 21) and rigid-binder (23, 25) limits (a = G2 = 1)."""
    r, q = sol.r, sol.traction[0]
    X = float(cf.X(sol.d))
    q1 = sol.h0 / (np.pi * sol.h0 * (1.0 + sol.d * r**2) * X)
    q2 = 1.0 / (2.0 * np.pi * np.sqrt((1.0 - r) * (1.0 + r)))
    inner = r <= 0.9
    C1 = float(cf.binder_compliance_tangential(1.0, sol.h0, sol.d, a=1.0))
    C2 = float(cf.particle_compliance_tangential(sol.G1, sol.nu1, a=1.0))
    higher = higher_modes(sol)
    return (abs(sol.compliance / C1 - 1.0), float(np.max(np.abs(q / q1 - 1.0))),
            abs(sol.compliance / C2 - 1.0), float(np.max(np.abs(q[inner] / q2[inner] - 1.0))),
            float(higher.max() / np.abs(q).max()), float(higher[inner].max() / np.abs(q[inner]).max()))
