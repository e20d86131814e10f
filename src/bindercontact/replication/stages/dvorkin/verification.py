"""The dvorkin stage's evidence for the sphere-gap solvers of :mod:`bindercontact.reduced.spheres`.

Scenes are given in Dvorkin's variables: ``alpha = a/R`` and ``Lambda``, with R = 1,
E1 = 1 (normal: E2 = pi Lambda E1/(2 (1 - nu1^2)), so Λn = Lambda) and G1 = 1 (tangential:
G2 = pi Lambda G1, Λτ = Lambda). Checks: eq. (7)'s solvers for h0 > 0, d < 1; the film
thinning to touching; a second discretisation (:mod:`bindercontact.replication.spheres_check`);
convergence against a much finer reference; the rigid-bond and rigid-particle limits;
and the axis layer of the touching pair (q(0)/lam and lam Q - ln lam tend to constants).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.reduced import normal, spheres, tangential
from bindercontact.replication import claims, spheres_check
from bindercontact.replication.sweeps import coords

PROBLEMS = ["normal", "tangential"]


def _moduli(problem, Lambda, nu1):
    """(M1, M2) of a scene: (E1, E2) or (G1, G2) with M1 = 1."""
    return (1.0, np.pi * Lambda / (2.0 * (1.0 - nu1**2))) if problem == "normal" else (1.0, np.pi * Lambda)


def _solver(problem):
    return spheres.solve_normal if problem == "normal" else spheres.solve_tangential


def _compliance(problem, Lambda, alpha, h0, nu1, gap="sphere", resolution=None, check=True):
    M1, M2 = _moduli(problem, Lambda, nu1)
    return _solver(problem)(M1, nu1, M2, R=1.0, a=alpha, h0=h0, gap=gap, resolution=resolution, check=check)


def verification_dataset(
    nu1,
    stiffness_ratio,
    d,
    h0_over_a,
    scene,
    h0_over_R,
    second_points,
    second,
    cases,
    levels,
    orders,
    reference,
    low_stiffness_ratio,
    high_stiffness_ratio,
    axis_lambdas,
) -> xr.Dataset:
    """Every check of the solvers at the configured points (see the module docstring).

    ``stiffness_ratio`` (M1/M2) and ``d``: the grid of the eq. (7) comparison;
    ``low_stiffness_ratio``: M1/M2 as the binder stiffens (touching grains);
    ``high_stiffness_ratio``: M1/M2 as the particle stiffens (d = 10)."""
    ratios, d_values = stiffness_ratio, d
    n_p = len(PROBLEMS)
    eq7 = np.empty((n_p, len(d_values), len(ratios)))
    for j, d in enumerate(d_values):
        R = 1.0 / (2.0 * h0_over_a * d)  # a = 1, h0 = h0_over_a: d = a^2/(2 R h0)
        for k, ratio in enumerate(ratios):
            eq7[0, j, k] = (
                spheres.normal_compliance(ratio, nu1, 1.0, R=R, a=1.0, h0=h0_over_a, gap="parabolic")
                / float(normal.compliance(ratio, nu1, 1.0, h0=h0_over_a, d=d, a=1.0))
                - 1.0
            )
            eq7[1, j, k] = (
                spheres.tangential_compliance(ratio, nu1, 1.0, R=R, a=1.0, h0=h0_over_a, gap="parabolic")
                / float(tangential.compliance(ratio, nu1, 1.0, h0=h0_over_a, d=d, a=1.0))
                - 1.0
            )
    lam, alpha = float(scene["Lambda"]), float(scene["alpha"])
    touch = np.array([_compliance(p, lam, alpha, 0.0, nu1).compliance for p in PROBLEMS])
    thin = np.array([[_compliance(p, lam, alpha, h, nu1).compliance for h in h0_over_R] for p in PROBLEMS])
    second_diff = np.empty((n_p, len(second_points), len(spheres.GAPS)))
    for j, pt in enumerate(second_points):
        for g, gap in enumerate(spheres.GAPS):
            for i, p in enumerate(PROBLEMS):
                M1, M2 = _moduli(p, pt["Lambda"], nu1)
                ours = _compliance(p, pt["Lambda"], pt["alpha"], 0.0, nu1, gap).compliance
                other = (
                    spheres_check.normal_compliance_generic(
                        M1, nu1, M2, 1.0, pt["alpha"], 0.0, gap, second["normal_levels"], second["normal_order"]
                    )
                    if p == "normal"
                    else spheres_check.tangential_compliance_generic(
                        M1,
                        nu1,
                        M2,
                        1.0,
                        pt["alpha"],
                        0.0,
                        gap,
                        second["tangential_levels"],
                        second["tangential_order"],
                        second["tangential_interior"],
                    )
                )
                second_diff[i, j, g] = ours / other - 1.0
    default = spheres.Resolution()
    steps = [{"axis_levels": L, "rim_levels": L + 4, "order": default.order} for L in levels] + [
        {"axis_levels": default.axis_levels, "rim_levels": default.rim_levels, "order": o} for o in orders
    ]
    conv = np.empty((n_p, len(cases), len(steps)))
    dflt = np.empty((n_p, len(cases), 2))
    for i, p in enumerate(PROBLEMS):
        for j, c in enumerate(cases):
            args = (p, c["Lambda"], c["alpha"], c["h0_over_R"], nu1)
            ref = _compliance(*args, resolution=reference, check=False).compliance
            conv[i, j] = [_compliance(*args, resolution=s, check=False).compliance / ref - 1.0 for s in steps]
            sol = _compliance(*args)
            dflt[i, j] = abs(sol.compliance / ref - 1.0), sol.error_estimate
    a = alpha
    C2 = [cf.particle_compliance_normal, cf.particle_compliance_tangential]  # at M1 = M1/M2, M2 = 1
    rigid_bond = np.array(
        [
            [_compliance_ratio(p, r, a, 0.0, nu1) / float(C2[i](r, nu1, a)) - 1.0 for r in low_stiffness_ratio]
            for i, p in enumerate(PROBLEMS)
        ]
    )
    h0 = a * a / (2.0 * 10.0)  # d = a^2/(2 R h0) = 10
    C1 = spheres.rigid_particle_compliance(1.0, 1.0, a, h0)
    rigid_particle = (
        np.array([[_compliance_ratio(p, r, a, h0, nu1) / C1 for r in high_stiffness_ratio] for p in PROBLEMS]) - 1.0
    )
    q0, excess = _axis(axis_lambdas, nu1)
    one = {"units": "1"}
    return xr.Dataset(
        {
            "eq7_rel_diff": (
                ("problem", "d", "ratio"),
                eq7,
                {**one, "long_name": "parabolic sphere-gap solver / eq. (7) solver - 1 (h0 > 0)"},
            ),
            "C_touch": ("problem", touch, {"units": "1/(M1 R)", "long_name": "compliance of the touching scene"}),
            "thinning_rel_diff": (
                ("problem", "h0"),
                thin / touch[:, None] - 1.0,
                {**one, "long_name": "C(h0)/C(h0 = 0) - 1 of the scene"},
            ),
            "second_rel_diff": (
                ("problem", "point", "gap"),
                second_diff,
                {**one, "long_name": "sphere-gap solver / second discretisation - 1"},
            ),
            "conv_rel_diff": (
                ("problem", "case", "step"),
                conv,
                {**one, "long_name": "C at a resolution / C of the reference - 1"},
            ),
            "default_error": (("problem", "case"), dflt[..., 0], {**one, "long_name": "|C(default)/C(reference) - 1|"}),
            "default_estimate": (
                ("problem", "case"),
                dflt[..., 1],
                {**one, "long_name": "the solver's own error estimate at the default"},
            ),
            "rigid_bond_rel_diff": (
                ("problem", "soft_ratio"),
                rigid_bond,
                {**one, "long_name": "C/C2 - 1 (h0 = 0) as the binder stiffens"},
            ),
            "rigid_particle_rel_diff": (
                ("problem", "stiff_ratio"),
                rigid_particle,
                {**one, "long_name": "C/C1 - 1 (d = 10) as the particle stiffens"},
            ),
            "axis_q0": ("axis_lambda", q0, {**one, "long_name": "q(0)/lam, touching pair (parabolic gap)"}),
            "axis_excess": ("axis_lambda", excess, {**one, "long_name": "lam Q - ln(lam), Q = ∫ q x dx"}),
        },
        coords=coords(
            problem=(PROBLEMS, "problem"),
            d=(np.asarray(d_values, float), "shape parameter d"),
            ratio=(np.asarray(ratios, float), "M1/M2 (E1/E2 or G1/G2)"),
            h0=(np.asarray(h0_over_R, float), "h0/R"),
            point=([f"alpha={p['alpha']:g}, Lambda={p['Lambda']:g}" for p in second_points], "scene"),
            gap=(list(spheres.GAPS), "gap profile"),
            case=(
                [f"alpha={c['alpha']:g}, Lambda={c['Lambda']:g}, h0/R={c['h0_over_R']:g}" for c in cases],
                "convergence case",
            ),
            step=([f"levels {s['axis_levels']}/{s['rim_levels']}, order {s['order']}" for s in steps], "resolution"),
            soft_ratio=(np.asarray(low_stiffness_ratio, float), "M1/M2, binder stiffening"),
            stiff_ratio=(np.asarray(high_stiffness_ratio, float), "M1/M2, particle stiffening"),
            axis_lambda=(np.asarray(axis_lambdas, float), "lam = pi E1 a/(2 R (1 - nu1^2) E2)"),
        ),
        attrs={
            "title": "Verification of the sphere-gap solvers",
            "nu1": float(nu1),
            "scene_alpha": alpha,
            "scene_Lambda": lam,
            "levels_steps": len(levels),
            "default": str(default.mesh_key),
        },
    )


def _compliance_ratio(problem, ratio, alpha, h0, nu1):
    """C at M1/M2 = ratio with M2 = 1 (R = 1, a = alpha)."""
    return _solver(problem)(ratio, nu1, 1.0, R=1.0, a=alpha, h0=h0).compliance


def _axis(lambdas, nu1, alpha=0.5):
    """q(0)/lam and lam Q - ln lam of the touching pair, parabolic gap, normal problem."""
    q0, excess = [], []
    for lam in lambdas:
        E1 = lam * 2.0 * (1.0 - nu1**2) / (np.pi * alpha)
        sol = spheres.solve_normal(E1, nu1, 1.0, R=1.0, a=alpha, h0=0.0, gap="parabolic")
        q0.append(float(sol.interpolate(np.array([0.0]))[0, 0]) / lam)
        Q = (1.0 - nu1**2) / (2.0 * np.pi**2 * alpha * E1 * sol.compliance)
        excess.append(lam * Q - np.log(lam))
    return np.array(q0), np.array(excess)


def judge_verification_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """Verdicts on the solvers' evidence (equivalence, continuity, second method, convergence, limits, axis)."""
    eq7 = {p: float(abs(ds.eq7_rel_diff.sel(problem=p)).max()) for p in PROBLEMS}
    thin = ds.thinning_rel_diff
    slope = np.polyfit(np.log(ds.h0.values), np.log(abs(thin.values.T)), 1)[0]
    second = {p: float(abs(ds.second_rel_diff.sel(problem=p)).max()) for p in PROBLEMS}
    err, est = float(ds.default_error.max()), ds.default_estimate
    bounded = bool((ds.default_error <= est + 1e-15).all())
    n_lv = int(ds.attrs["levels_steps"])
    conv_levels = abs(ds.conv_rel_diff.isel(step=slice(0, n_lv))).max(("problem", "case"))
    conv_orders = abs(ds.conv_rel_diff.isel(step=slice(n_lv, None))).max(("problem", "case"))
    soft = np.polyfit(np.log(ds.soft_ratio), np.log(abs(ds.rigid_bond_rel_diff.values.T)), 1)[0]
    stiff = abs(ds.rigid_particle_rel_diff).isel(stiff_ratio=-1).max()
    q0, ex = ds.axis_q0.values, ds.axis_excess.values
    dq, dex = np.abs(np.diff(q0)), np.abs(np.diff(ex))
    return [
        claims.judge(
            "spheres-eq7-equivalence",
            eq7,
            claims.holds(max(eq7.values()) <= 1e-11),
            evidence,
            f"h0 > 0 and the parabolic gap, d = a^2/(2 R h0) in {[float(v) for v in ds.d.values]}, M1/M2 in "
            f"{[float(v) for v in ds.ratio.values]}: the sphere-gap solvers reproduce eq. (7)'s accurate normal solver "
            "and the "
            "vector tangential solver to the measured max relative difference.",
        ),
        claims.judge(
            "spheres-film-continuity",
            {
                "exponent of C(h0)/C(0) - 1 in h0": [float(slope.min()), float(slope.max())],
                f"at h0/R = {float(ds.h0.min()):g}": float(abs(thin).isel(h0=0).max()),
            },
            claims.holds(bool((abs(slope - 1) <= 0.05).all())),
            evidence,
            f"At alpha = {ds.attrs['scene_alpha']:g}, Lambda = {ds.attrs['scene_Lambda']:g} the compliance "
            "approaches its touching value linearly in h0 (the fitted exponents), so h0 -> 0 (d -> inf) "
            "connects continuously, with a finite slope, to the h0 = 0 solve.",
        ),
        claims.judge(
            "spheres-second-method",
            second,
            claims.holds(max(second.values()) <= 1e-8),
            evidence,
            "Against the generic quadrature Nyström (normal: rim-graded panels, adaptive quad near weights) and "
            "the tangential solver's panels and tanh-sinh rules (shear), at touching scenes of moderate lam "
            "(neither grades toward the axis), both gaps.",
        ),
        claims.judge(
            "spheres-convergence",
            {
                "max |default/reference - 1|": err,
                "estimate bounds the error": bounded,
                "by levels": [float(v) for v in conv_levels.values],
                "by order": [float(v) for v in conv_orders.values],
            },
            claims.holds(err <= 1e-8 and bounded),
            evidence,
            f"Cases {[str(v) for v in ds.case.values]}: the default resolution {ds.attrs['default']} is within "
            f"{err:.0e} of a "
            "much finer reference and its own estimate (a coarser second resolution) is larger than its error; "
            "the error falls geometrically with levels and order.",
        ),
        claims.judge(
            "spheres-limits",
            {
                "rate of C/C2 - 1 in M1/M2 (binder stiffening)": [float(v) for v in soft],
                "|C/C1 - 1| at the stiffest particle": float(stiff),
            },
            claims.holds(bool((abs(soft - 1) <= 0.1).all()) and float(stiff) <= 1e-3),
            evidence,
            "As the binder stiffens the touching compliance tends to the rigid bond C2z, C2x (eqs. (24), (25)) "
            "linearly in M1/M2 up to a logarithmic factor (the rim layer; measured rates); as the particle stiffens "
            "(h0 > 0, d = 10) it tends to the sphere-gap binder term "
            "C1 = 1/(2 pi M2 ∫ r dr/h).",
        ),
        claims.judge(
            "spheres-axis-layer",
            {"q(0)/lam": [float(v) for v in q0], "lam Q - ln(lam)": [float(v) for v in ex]},
            claims.holds(bool((dq[1:] < dq[:-1]).all() and (dex[1:] < dex[:-1]).all())),
            evidence,
            f"lam in {[float(v) for v in ds.axis_lambda.values]}: the touching pressure is bounded at the axis, "
            "and the axis "
            f"layer scales as predicted, q(0)/lam -> {q0[-1]:.5f} and lam Q - ln(lam) -> {ex[-1]:.4f} (so "
            "C_z ~ 1/(4 pi R E2 (ln lam + c)) for soft binder).",
        ),
    ]
