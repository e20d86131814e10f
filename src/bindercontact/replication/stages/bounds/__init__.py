"""The bounds stage: b1(d), b2(d) (Fig. 2), the bound-gap claim, and Appendix B.

The relative gap between the upper bound U = C1 + b1 C2 and the lower bound
L = b2 C1 + C2 depends on the split t = C1/(C1 + C2) in [0, 1]. It is reported
under several definitions; the primary one is (U - L)/(C1 + C2), the gap relative
to the best estimate, because that is the number a user of the best estimate needs
(how far the truth can be from it). Since U - L is linear in t, its maximum over t
is max(1 - b2, b1 - 1).
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy.integrate import quad

from bindercontact import closed_form as cf
from bindercontact.kernels import ring_integral
from bindercontact.replication import claims

GAP_DEFINITIONS = ["(U-L)/(C1+C2)", "(U-L)/U", "(U-L)/L", "2(U-L)/(U+L)"]


def relative_gaps(b1, b2, t) -> np.ndarray:
    """The four relative gaps of the bounds for C1 + C2 = 1, C1 = t; shape (4, ...)."""
    U = t + b1 * (1.0 - t)
    L = b2 * t + (1.0 - t)
    return np.stack([U - L, (U - L) / U, (U - L) / L, 2.0 * (U - L) / (U + L)])


def f_definition(rho: float, d: float) -> float:
    """f(rho) in units of a/h0 straight from its definition (27), by adaptive quadrature.

    f = ∫_0^1 I(k) x dx/((1 + d x^2) sqrt(x^2 + rho^2)), split at the log singularity
    x = rho. An independent check of the (B1) route of :func:`closed_form.f_profile`.
    """
    def integrand(x):
        s = x * x + rho * rho
        omk = (x - rho) ** 2 / s
        return float(ring_integral(None, one_minus_k=max(omk, 1e-300))) * x / ((1 + d * x * x) * np.sqrt(s))

    pts = [rho] if 0 < rho < 1 else None
    return quad(integrand, 0.0, 1.0, points=pts, limit=400, epsabs=1e-13, epsrel=1e-12)[0]


def bounds_dataset(n_d: int, d_max: float, n_rho: int, n_t: int, definition_points, punch_radius: float,
                   eq38_d, summary_nu1) -> xr.Dataset:
    """b1 (both H), b2, the gap definitions over (source, d, t), f(rho, d) and its bounds,
    and the numbers of the Appendix B and text checks.

    ``n_d`` points d on [0, ``d_max``], ``n_rho`` on rho in [0, a], ``n_t`` on the
    split t = C1/(C1 + C2) in [0, 1]. Checks: (B1) against the definition (27) at
    ``definition_points`` (dicts of rho, d); the printed p2 of (22) integrated over the
    disk at contact radius ``punch_radius``; the identity (38) at each d of ``eq38_d``;
    the factor 2/(2 - nu1) of (35) at each nu1 of ``summary_nu1``. Lengths in units a
    (the punch check: of ``punch_radius``'s unit), f in a/h0.
    """
    d = np.linspace(0.0, d_max, n_d)
    sources = list(cf.H_SOURCES)
    b1 = np.stack([cf.b1(d, s) for s in sources])
    b2 = cf.b2(d)
    t = np.linspace(0.0, 1.0, n_t)
    gaps = relative_gaps(b1[:, :, None], b2[None, :, None], t[None, None, :])
    rho = np.linspace(0.0, 1.0, n_rho)
    f = cf.f_profile(rho[None, :], d[:, None])
    f_lo, f_hi = cf.f_bounds(d)
    check_rho = np.array([float(p["rho"]) for p in definition_points])
    check_d = np.array([float(p["d"]) for p in definition_points])
    definition_dev = np.array([abs(float(cf.f_profile(r, dd)) / f_definition(r, dd) - 1.0)
                               for r, dd in zip(check_rho, check_d)])
    d38 = np.asarray(eq38_d, dtype=float)
    nu1 = np.asarray(summary_nu1, dtype=float)
    one = {"units": "1"}
    return xr.Dataset(
        {
            "b1": (("source", "d"), b1, {**one, "long_name": "upper-bound factor b1 = 2H/(pi^2 X), eq. (32)"}),
            "b2": ("d", b2, {**one, "long_name": "lower-bound factor b2 = (pi/4)(1 + d/2) X, eq. (40)"}),
            "b2_at_one": ((), 3.0 * np.pi * np.log(2.0) / 8.0,
                          {**one, "long_name": "b2 at d = 1, 3 pi ln2/8, eq. (40)"}),
            "X": ("d", cf.X(d), {**one, "long_name": "X = ln(1+d)/d, eq. (19)"}),
            "gap": (("definition", "source", "d", "t"), gaps,
                    {**one, "long_name": "relative gap between the bounds (31) and (39)"}),
            "f": (("d", "rho"), f, {"units": "a/h0", "long_name": "f(rho) of eq. (27) via (B1)"}),
            "f_lower": ("d", f_lo, {"units": "a/h0", "long_name": "lower bound of f, (B6)"}),
            "f_upper": ("d", f_hi, {"units": "a/h0", "long_name": "upper bound of f, (B6)"}),
            "punch_moment": ("d", cf.punch_moment_of_f(d),
                             {**one, "long_name": "coefficient of C2 from p2 in (26); (42) says 1"}),
            "f_definition_dev": ("check_point", definition_dev, {**one, "long_name":
                                 "|f via (B1) / f by adaptive quadrature of its definition (27) - 1|"}),
            "p2_printed_resultant": ((), _printed_p2_resultant(float(punch_radius)), {**one, "long_name":
                                     "2 pi ∫_0^a p2 r dr / P_z with p2 as printed in (22)"}),
            "eq38_rel_dev": ("d_eq38", np.array([_eq38_identity(dd) for dd in d38]), {**one, "long_name":
                             "|right-hand side of (38) / quadrature of (1/a) ∫ p r dr ∫ p2 h dr - 1|"}),
            "tangential_factor": ("nu1", 2.0 / (2.0 - nu1), {**one, "long_name": "factor 2/(2 - nu1) of (35)"}),
        },
        coords={
            "d": ("d", d, {**one, "long_name": "shape parameter d of eq. (1)"}),
            "source": ("source", sources, {**one, "long_name": "source of H in b1"}),
            "definition": ("definition", GAP_DEFINITIONS, {**one, "long_name": "definition of the relative gap"}),
            "t": ("t", t, {**one, "long_name": "share of the binder, C1/(C1 + C2)"}),
            "rho": ("rho", rho, {"units": "a", "long_name": "radius rho/a"}),
            "check_point": ("check_point", np.arange(check_rho.size), {**one, "long_name": "check point index"}),
            "check_rho": ("check_point", check_rho, {"units": "a", "long_name": "rho/a of the check point"}),
            "check_d": ("check_point", check_d, {**one, "long_name": "d of the check point"}),
            "d_eq38": ("d_eq38", d38, {**one, "long_name": "shape parameter d of the (38) check"}),
            "nu1": ("nu1", nu1, {**one, "long_name": "particle Poisson ratio nu1"}),
        },
        attrs={"title": "b1, b2 (Fig. 2), bound gap, Appendix B", "punch_radius": float(punch_radius)},
    )


def _printed_p2_resultant(a: float) -> float:
    """2 pi ∫_0^a p2 r dr / P_z for p2 as transcribed, P_z/(2 pi a^3)(a^2 - r^2)^(-1/2)."""
    # ∫_0^a r (a^2 - r^2)^(-1/2) dr = a exactly, so the ratio is a/a^3.
    return 2.0 * np.pi * a / (2.0 * np.pi * a**3)


def _eq38_identity(d: float) -> float:
    """Relative error of the closed form in (38) against direct quadrature of ∫ p2 h dr."""
    # (1/a) ∫ p r dr ∫ p2 h dr with a = h0 = Pz = 1: (1/(2 pi)) ∫ h/(2 pi sqrt(1-r^2)) dr
    val = quad(lambda th: (1.0 + d * np.sin(th) ** 2) / (2.0 * np.pi), 0.0, np.pi / 2)[0] / (2.0 * np.pi)
    paper = 0.25 * (1.0 + 0.5 * d) / (2.0 * np.pi)
    return abs(val / paper - 1.0)


def judge_bounds_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """Verdicts on Fig. 2, (40), the 18–20 % gap sentence, (38), (42) and Appendix B."""
    evidence = str(evidence)
    b1i, b1p, b2 = ds.b1.sel(source="integral"), ds.b1.sel(source="paper"), ds.b2
    definitions = [str(v) for v in ds.definition.values]
    gap_max = ds.gap.max("t")  # (definition, source, d)
    prim = gap_max.sel(definition=definitions[0], source="integral")
    lo, hi = float(prim.min()), float(prim.max())
    ranges = {
        defn: [float(gap_max.sel(definition=defn, source="integral").min()),
               float(gap_max.sel(definition=defn, source="integral").max())]
        for defn in definitions
    }
    df = ds.f.diff("rho")
    roundoff = claims.criterion("B5-B6-bounds", "roundoff")
    f_ok_lo = bool((ds.f >= ds.f_lower - roundoff).all())
    f_ok_hi = bool((ds.f <= ds.f_upper + roundoff).all())
    f_at0 = float(abs(ds.f.isel(rho=0) / ds.f_upper - 1).max())
    f_end_d0 = float(ds.f.sel(d=0.0).isel(rho=-1))
    b1_target, b2_target = (claims.definition(c)["paper_value"] for c in ("Fig2-b1-extreme", "Fig2-b2-extreme"))
    b1_ok = abs(float(b1i.max()) - b1_target) <= claims.criterion("Fig2-b1-extreme", "max_abs_dev")
    b2_tol = claims.criterion("Fig2-b2-extreme", "max_abs_dev")
    pm = float(abs(ds.punch_moment - 1.0).max())
    points = [(float(r), float(d)) for r, d in zip(ds.check_rho.values, ds.check_d.values)]
    eq38 = float(ds.eq38_rel_dev.max())
    factor = {f"2/(2 - nu1) at nu1 = {float(n):g}": float(v)
              for n, v in zip(ds.nu1.values, ds.tangential_factor.values)}
    return [
        claims.judge(
            "Fig2-b1-extreme", {"max b1 (integral H)": float(b1i.max()), "max b1 (paper H)": float(b1p.max()),
                                "min b1 (integral H)": float(b1i.min())},
            "reproduced" if b1_ok else "not reproduced", evidence,
            f"b1 from {float(b1i.min()):.4f} at d = 0 to {float(b1i.max()):.4f} at d = {float(ds.d.max()):.3f} "
            f"(paper's H: {float(b1p.min()):.4f} to {float(b1p.max()):.4f}).",
        ),
        claims.judge(
            "Fig2-b2-extreme", {"min b2": float(b2.min()), "max b2": float(b2.max())},
            claims.holds(abs(float(b2.min()) - b2_target) <= b2_tol and abs(float(b2.max()) - b2_target) <= b2_tol),
            evidence,
            f"b2 from pi/4 = {float(b2.min()):.4f} at d = 0 to {float(b2.max()):.4f} at d = {float(ds.d.max()):.3f}.",
        ),
        claims.judge(
            "eq40-b2-below-one", float(b2.max()), claims.holds(float(b2.max()) < 1), evidence,
            f"max b2 on [0, {float(ds.d.max()):.3f}] is {float(b2.max()):.4f}; b2(1) = 3 pi ln2/8 = "
            f"{float(ds.b2_at_one):.4f}.",
        ),
        claims.judge(
            "conclusions-b1-above-one", float(b1i.min()), claims.holds(float(b1i.min()) > 1), evidence,
            f"min b1 = {float(b1i.min()):.4f} (integral H), {float(b1p.min()):.4f} (paper's H).",
        ),
        claims.judge(
            "bound-gap-18-20", ranges,
            claims.holds(claims.criterion("bound-gap-18-20", "lo") <= lo
                         and hi <= claims.criterion("bound-gap-18-20", "hi")), evidence,
            "max over C1/(C1+C2) of the relative gap, range over d, by definition: "
            + "; ".join(f"{k}: {v[0]:.1%} to {v[1]:.1%}" for k, v in ranges.items()) + ".",
        ),
        claims.judge(
            "B-f-decreasing", float(df.max()), claims.holds(float(df.max()) < 0), evidence,
            f"largest forward difference of f in rho over the (d, rho) grid: {float(df.max()):.3g} (a/h0).",
        ),
        claims.judge(
            "B5-B6-bounds", {"f >= 4/(1+d)": f_ok_lo, "f <= f(0)": f_ok_hi,
                             "f(0)/upper - 1": f_at0, "f(1, d=0)": f_end_d0},
            claims.holds(f_ok_lo and f_ok_hi and f_at0 < roundoff and abs(f_end_d0 - 4) < roundoff), evidence,
            f"both bounds hold on the grid: {f_ok_lo and f_ok_hi}; f(0) equals 2 pi arctan(sqrt d)/sqrt d to "
            f"{f_at0:.1g}; f(1, d = 0) = {f_end_d0:.15f}.",
        ),
        claims.judge(
            "B1-prefactor", float(ds.f_definition_dev.max()), "erratum", evidence,
            f"largest relative difference of (B1), corrected, from the definition (27) by adaptive quadrature at "
            f"(rho, d) in {points}: {float(ds.f_definition_dev.max()):.1e}.",
        ),
        claims.judge(
            "B3-B4-derivative", float(df.max()), "erratum", evidence,
            f"largest forward difference of f in rho: {float(df.max()):.3g} (a/h0).",
        ),
        claims.judge(
            "eq22-dimensions", float(ds.p2_printed_resultant), "erratum", evidence,
            f"total of the printed p2 over the disk / Pz for a = {ds.attrs['punch_radius']:g}: "
            f"{float(ds.p2_printed_resultant):g}.",
        ),
        claims.judge(
            "eq38-identity", eq38, claims.holds(eq38 < claims.criterion("eq38-identity", "max_rel_dev")), evidence,
            f"largest relative difference at d = {[float(v) for v in ds.d_eq38.values]}: {eq38:.1g}.",
        ),
        claims.judge("eq38-monotone-wording", "text", "erratum", evidence),
        claims.judge(
            "eq42-first-estimate", pm, claims.holds(pm < claims.criterion("eq42-first-estimate", "max_dev")), evidence,
            f"max |c - 1| over the d-grid = {pm:.1g}.",
        ),
        claims.judge("text-figure2-equation-refs", "text", "erratum", evidence),
        claims.judge("text-symbol-slips", "text", "erratum", evidence),
        claims.judge(
            "text-tangential-bounds-summary", factor, "erratum", evidence,
            "; ".join(f"{k}: {v:.3f}" for k, v in factor.items()) + ".",
        ),
    ]
