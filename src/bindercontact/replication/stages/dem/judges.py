"""Verdicts on the DEM stage's claims and the cheapest law per tolerance, read from the moduli datasets."""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact.replication import claims


def cheapest_law(ds: xr.Dataset, tolerance: float) -> str:
    """The cheapest law (cost per bridge) whose effective E is within ``tolerance`` of the reference law's."""
    ok = np.abs(ds.E_rel_diff.values) <= tolerance
    cost = np.where(ok, ds.seconds_per_bridge.values, np.inf)
    return str(ds.law.values[int(np.argmin(cost))])


def _exact_against_yade(claim_id: str, ds: xr.Dataset, evidence: str, scene: str) -> dict:
    """Do the exact static solve and YADE's relaxed loading agree on the reference law's stiffness diagonal?"""
    tol = claims.criterion(claim_id, "tolerance")
    agreement = float(ds.yade_agreement)
    ref = ds.attrs["reference_law"]
    E_rel = float(ds.E.sel(law=ref)) / float(ds.E_yade) - 1
    return claims.judge(
        claim_id,
        {"max |D_exact/D_YADE - 1| (diagonal)": agreement,
         "D_exact/D_YADE - 1 by axis": dict(zip(map(str, ds.axis.values), ds.D_exact_over_yade.values)),
         "E_exact/E_YADE - 1": E_rel, "nu_exact - nu_YADE": float(ds.nu.sel(law=ref)) - float(ds.nu_yade),
         "YADE's unbalanced-force threshold": ds.attrs["yade_unbalanced_threshold"],
         "YADE's largest final unbalanced force": float(ds.yade_max_unbalanced),
         "exact solve's largest residual": float(ds.solver_residual.sel(law=ref))},
        "reproduced" if agreement <= tol else "not reproduced", evidence,
        f"{scene}, law {ref}: the exact static solve's normal stiffness diagonal is within {agreement:.2e} of "
        f"YADE's relaxed state (unbalanced force below {ds.attrs['yade_unbalanced_threshold']:.0e}); "
        f"E differs by {E_rel:+.2e}.",
    )


def judge_dem_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """The paper's closed form (42)-(43) as a DEM law: is the packing's E within 5 % and 1 %? Does a law
    cost little beside YADE, and does the exact solve agree with YADE on the reference law?"""
    evidence = str(evidence)
    out = []
    rel = dict(zip(map(str, ds.law.values), ds.E_rel_diff.values))
    for claim_id in ("dem-closed-form-5pct", "dem-closed-form-1pct"):
        tol = claims.criterion(claim_id, "tolerance")
        verdict = "reproduced" if abs(rel["best"]) <= tol else "not reproduced"
        out.append(claims.judge(
            claim_id, {"E_best/E_ref - 1": rel["best"], "cheapest law": cheapest_law(ds, tol),
                       "E/E_ref - 1 by law": rel, "bridges outside the reference's validated box":
                       ds.attrs["bridges_outside_box"], "largest h0/a": ds.attrs["h0_over_a_max"],
                       "reference's largest error estimate (normal, tangential)":
                       [ds.attrs["layer_error_max"], ds.attrs["layer_error_tangential_max"]]},
            verdict, evidence,
            f"{ds.attrs['particles']} spheres, {ds.attrs['bridges']} bridges "
            f"({ds.attrs['bridges_outside_box']} outside the box where the reference law "
            f"{ds.attrs['reference_law']} was validated against FEM); the paper's closed form gives E "
            f"{rel['best']:+.2%} from it; the cheapest law within {tol:.0%} is {cheapest_law(ds, tol)}.",
        ))
    cost = ds.law_seconds.values / float(ds.yade_seconds)
    out.append(claims.judge(
        "dem-law-cost", {"law time / YADE time": dict(zip(map(str, ds.law.values), cost)),
                         "seconds per bridge": dict(zip(map(str, ds.law.values), ds.seconds_per_bridge.values)),
                         "law time / exact solve time": dict(zip(map(str, ds.law.values),
                                                                 ds.law_seconds.values / ds.solve_seconds.values))},
        "reproduced" if cost[list(ds.law.values).index("interpolated")] <= claims.criterion("dem-law-cost", "max_ratio")
        else "not reproduced", evidence,
        f"time to compute every bridge's kn, ks by each law against YADE's time for the three loadings "
        f"({ds.attrs['reference_law']}, {float(ds.yade_seconds):.3g} s).",
    ))
    out.append(_exact_against_yade("dem-exact-yade", ds, evidence,
                                   f"{ds.attrs['particles']} spheres, {ds.attrs['bridges']} bridges"))
    return out


def judge_cement_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """The cemented scene (touching grains): Dvorkin's fit and the closed form as DEM laws against the
    exact grain law, and Dvorkin's effective medium against the DEM packing, read from its moduli dataset."""
    evidence = str(evidence)
    laws = list(map(str, ds.law.values))
    rel = dict(zip(laws, ds.E_rel_diff.values))
    nu_rel = dict(zip(laws, ds.nu_rel_diff.values))
    ref = ds.attrs["reference_law"]
    scene = (f"{ds.attrs['particles']} touching grains, {ds.attrs['bridges']} cement bonds "
             f"(alpha {ds.attrs['alpha_min']:.3f}-{ds.attrs['alpha_max']:.3f}, Λn = {ds.attrs['Lambda_n']:.3g}, "
             f"Λτ = {ds.attrs['Lambda_t']:.3g})")
    context = {"reference's largest error estimate (normal, tangential)":
               [ds.attrs["grain_error_max"], ds.attrs["grain_error_tangential_max"]],
               "largest gap treated as closed / mean radius": ds.attrs["gap_over_r_mean_max"]}
    out = []
    for claim_id in ("dem-cement-dvorkin-5pct", "dem-cement-dvorkin-1pct"):
        tol = claims.criterion(claim_id, "tolerance")
        ok = abs(rel["dvorkin"]) <= tol and abs(nu_rel["dvorkin"]) <= tol
        out.append(claims.judge(
            claim_id, {"E_dvorkin/E_ref - 1": rel["dvorkin"], "nu_dvorkin/nu_ref - 1": nu_rel["dvorkin"],
                       "E/E_ref - 1 by law": rel, "nu/nu_ref - 1 by law": nu_rel, **context},
            "reproduced" if ok else "not reproduced", evidence,
            f"{scene}; with Dvorkin's fitted factors E is {rel['dvorkin']:+.2%} and nu {nu_rel['dvorkin']:+.2%} "
            f"from the exact grain law ({ref}).",
        ))
    tol = claims.criterion("dem-cement-closed-form", "tolerance")
    out.append(claims.judge(
        "dem-cement-closed-form", {"E_closed_form/E_ref - 1": rel["grain_closed_form"],
                                   "nu_closed_form/nu_ref - 1": nu_rel["grain_closed_form"], **context},
        "reproduced" if abs(rel["grain_closed_form"]) <= tol else "not reproduced", evidence,
        f"{scene}; the closed form C1 + C2 (C1 = 0 at h0 = 0: the rigid bond) gives E "
        f"{rel['grain_closed_form']:+.2%} from the exact grain law.",
    ))
    tol = claims.criterion("dem-cement-effective-medium", "tolerance")
    K_rel, G_rel = float(ds.K_em_rel_diff.sel(law="dvorkin")), float(ds.G_em_rel_diff.sel(law="dvorkin"))
    out.append(claims.judge(
        "dem-cement-effective-medium",
        {"K_dry/K_DEM - 1": K_rel, "G_dry/G_DEM - 1": G_rel,
         "K_dry/K_DEM - 1 by law": dict(zip(laws, ds.K_em_rel_diff.values)),
         "G_dry/G_DEM - 1 by law": dict(zip(laws, ds.G_em_rel_diff.values)),
         "coordination number": ds.attrs["coordination"], "porosity": ds.attrs["porosity"],
         "K, G under uniform strain over the packing's own bonds / DEM - 1":
         [float(ds.K_uniform_strain.sel(law="dvorkin") / ds.K.sel(law="dvorkin")) - 1,
          float(ds.G_uniform_strain.sel(law="dvorkin") / ds.G.sel(law="dvorkin")) - 1]},
        "reproduced" if max(abs(K_rel), abs(G_rel)) <= tol else "not reproduced", evidence,
        f"{scene}; Dvorkin's K_dry, G_dry at C_n = {ds.attrs['coordination']:.2f}, "
        f"porosity {ds.attrs['porosity']:.3f} are {K_rel:+.1%} and {G_rel:+.1%} from the DEM packing's, "
        f"both with Dvorkin's contact law.",
    ))
    out.append(_exact_against_yade("dem-cement-exact-yade", ds, evidence, scene))
    return out
