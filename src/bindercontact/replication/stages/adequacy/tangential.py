r"""The adequacy stage's tangential set: the reduced tangential model against mode-1 elasticity.

The reduced tangential model, eqs. (10)–(14) with the full Cerruti tensor
(:mod:`bindercontact.reduced.tangential`, ``model="vector"``), idealises the joint under a
tangential force T: the binder is in simple shear, u2 = h(r) q/G2 (11), and the
particle is a half-space loaded by the tangential traction q alone. The binder
transmits T at a lever arm h(a) from the mid-plane, which carries no moment (the
antisymmetry of the joint makes its normal traction zero), so the interface must carry
a moment h(a) T and the particle tilts; (10)–(14) leave the moment, the tilt, the
binder's free edge and its normal stresses out. The finite-element reference
(:func:`bindercontact.fem.normal.tangential_compliance`, mode 1 of the axisymmetric body)
makes none of these choices.

The sweep: over h0/a, nu2, the stiffness ratio G1/G2 and d, the compliance by FEM
(with its error estimate from two mesh levels), by the reduced vector model and by the
closed form (43), C1x + C2x; the relative error of each against FEM.

Units: a = 1 and G2 = 1 (the binder's shear modulus), G1 = ratio * G2, so
compliances are in units of 1/(a G2). The reduced model and (43) do not depend on
nu2: any nu2-dependence of their error is physics they leave out.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.fem import normal as fem
from bindercontact.reduced import tangential
from bindercontact.replication import claims
from bindercontact.replication.stages.adequacy.common import fem_sweep_dataset, sweep_grid, thickest_within, within
from bindercontact.replication.stages.adequacy.common import listing as _listing

#: Models compared with FEM in the sweep.
COMPARED = ("reduced vector model (10)-(14)", "closed form (43)")


def tangential_adequacy_dataset(h0_over_a, nu2, stiffness_ratio, d, nu1, grading, L) -> xr.Dataset:
    """FEM against the reduced tangential models over the (h0/a, nu2, G1/G2, d) grid.

    ``h0_over_a``, ``nu2``, ``stiffness_ratio`` (G1/G2), ``d``: the sweep's axes, ascending;
    ``nu1``: the particle's Poisson ratio; ``grading``, ``L``: the FEM's mesh grading and
    truncation radius (units of a). a = 1, G2 = 1. Each FEM point is solved at
    ``grading`` and at ``grading * sqrt(2)``; the relative difference is its error
    estimate (:func:`bindercontact.fem.normal.tangential_compliance_with_error`).
    """
    H, N, K, D = sweep_grid(h0_over_a, nu2, stiffness_ratio, d)
    C_fem, C_err = fem.tangential_compliance_with_error(K, nu1, 1.0, N, h0=H, d=D, a=1.0, grading=grading, L=L)
    C_model = np.stack([
        np.broadcast_to(tangential.compliance(K[:, :1], nu1, 1.0, h0=H[:, :1], d=D[:, :1], a=1.0), H.shape),
        np.broadcast_to(cf.tangential_compliance(K, nu1, 1.0, h0=H, d=D, estimate="best", a=1.0), H.shape),
    ])
    C1 = cf.binder_compliance_tangential(1.0, H, D, a=1.0)
    C2 = cf.particle_compliance_tangential(K, nu1, a=1.0)
    return fem_sweep_dataset(
        {"h0": h0_over_a, "nu2": nu2, "stiffness_ratio": stiffness_ratio, "d": d}, C_fem, C_err, C_model, COMPARED,
        C1, C2,
        names={"fem": "tangential compliance delta_x/T by mode-1 FEM", "model": "tangential compliance by the model",
               "share": "C1x/(C1x + C2x), binder's share", "ratio": "G1/G2: particle over binder shear modulus"},
        attrs={"nu1": nu1, "G2": 1.0, "a": 1.0, "fem_grading": grading, "fem_L": L,
               "title": "Tangential model adequacy: mode-1 FEM against the reduced model (10)-(14) "
                        "and the closed form (43)"},
        extra={"lever_arm": (("h0", "nu2", "stiffness_ratio", "d"), H * (1.0 + D),
                             {"units": "a", "long_name": "h(a)/a, height of the binder's edge"})})


# ---------------------------------------------------------------- claims ------
def validity_domain(ds: xr.Dataset, tolerance: float) -> dict:
    """Per nu2: the largest h0/a up to which the reduced model is within ``tolerance`` at every
    G1/G2 and d (0 if not even the thinnest binder is)."""
    ok = within(ds, tolerance).sel(model=COMPARED[0]).all(("stiffness_ratio", "d"))
    return thickest_within(ok, ds.h0.values, ds.nu2.values)





def judge_tangential_adequacy_claims(ds: xr.Dataset, path) -> list[dict]:
    """Verdicts on the tangential premises (10)–(14) and on (43) against mode-1 elasticity.

    ``ds``: :func:`tangential_adequacy_dataset`'s output (axes ascending: index 0 is the
    thinnest binder); ``path``: the file it was read from. Reads the dataset only.
    """
    red = ds.rel_error.sel(model=COMPARED[0])
    fem_err = float(ds.C_fem_error.max())
    too_stiff = float((red < -ds.C_fem_error).mean())
    lo, hi = float(red.min()), float(red.max())
    arm = ds.lever_arm.values.ravel()
    corr = float(np.corrcoef(arm, red.values.ravel())[0, 1])
    by_arm = {f"h(a)/a={x:.3g}": float(red.values.ravel()[arm == x].mean()) for x in np.unique(arm)}
    worst = red.where(np.abs(red) == np.abs(red).max(), drop=True)
    worst_at = {k: float(worst[k].values[0]) for k in ("h0", "nu2", "stiffness_ratio", "d")}
    moment_ok = bool(within(ds, 0.01).sel(model=COMPARED[0]).all())

    domains = {t: validity_domain(ds, t) for t in (0.01, 0.05)}
    share = {t: float(within(ds, t).sel(model=COMPARED[0]).mean()) for t in (0.01, 0.05)}
    thin_ok = {t: bool(within(ds, t).sel(model=COMPARED[0]).isel(h0=0).all()) for t in (0.01, 0.05)}

    ok5 = within(ds, 0.05)
    reduced5, closed5 = ok5.sel(model=COMPARED[0]), ok5.sel(model=COMPARED[1])
    closed_follows = bool((closed5 | ~reduced5).all())
    closed_err = np.abs(ds.rel_error.sel(model=COMPARED[1])).where(reduced5)
    closed_err_max = float(closed_err.max()) if bool(reduced5.any()) else float("nan")
    return [
        claims.judge(
            "adequacy-tangential-traction-only",
            {"min rel error": lo, "max rel error": hi, "share too stiff": too_stiff,
             "mean rel error by h(a)/a": by_arm, "correlation with h(a)/a": corr, "worst at": worst_at,
             "max FEM error estimate": fem_err},
            claims.holds(moment_ok), path,
            "reduced tangential vector model (10)-(14) against mode-1 FEM over the sweep: relative error "
            f"from {lo:.1%} to {hi:.1%} (largest |error| at {_listing(worst_at)}); it is too stiff (C below "
            f"FEM beyond FEM's error estimate) at {too_stiff:.0%} of the points; mean error by h(a)/a: "
            f"{_listing(by_arm)} (correlation {corr:.2f}). The binder passes T to the particle at the lever "
            "arm h(a): the interface carries the moment h(a) T and the particle tilts, which (10)-(14) leave "
            "out. Tolerance 1 % at every point.",
        ),
        claims.judge(
            "adequacy-tangential-validity-1pct",
            {"largest h0/a within 1 %": domains[0.01], "share of sweep within": share[0.01]},
            claims.holds(thin_ok[0.01]), path,
            "reduced tangential model against FEM (FEM error included): per nu2, the largest h0/a up to which "
            f"every G1/G2 and d of the sweep is within 1 %: {_listing(domains[0.01])} (0: not even the "
            f"thinnest); {share[0.01]:.0%} of the sweep is within 1 %.",
        ),
        claims.judge(
            "adequacy-tangential-validity-5pct",
            {"largest h0/a within 5 %": domains[0.05], "share of sweep within": share[0.05]},
            claims.holds(thin_ok[0.05]), path,
            f"as adequacy-tangential-validity-1pct at 5 %: {_listing(domains[0.05])}; {share[0.05]:.0%} of the "
            "sweep is within 5 %.",
        ),
        claims.judge(
            "adequacy-tangential-closed-form",
            {"max |error| where the reduced model is within 5 %": closed_err_max,
             "share of sweep within 5 %": float(closed5.mean())},
            claims.holds(closed_follows), path,
            "the best estimate (43), C1x + C2x, against FEM: wherever the reduced model is within 5 % of FEM, "
            f"(43) is {'also' if closed_follows else 'not always'} within 5 % (largest error there "
            f"{closed_err_max:.1%}); (43) is within 5 % at {float(closed5.mean()):.0%} of the sweep.",
        ),
    ]
