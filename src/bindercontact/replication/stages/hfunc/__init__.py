"""The hfunc stage: H(d) from its defining integral, the fit of eq. (30), and its provenance.

H(d) = (h0/a^2) ∫_0^a f(rho) drho is computed by :func:`closed_form.H_integral` (a
1D reduction of the double integral, ~1e-15). The paper's functional form is
fitted to it, and candidate explanations of the paper's coefficients are measured:
H with I_a in place of I, and H by a coarse midpoint or Gauss rule in rho.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import closed_form as cf
from bindercontact.quadrature import gauss_legendre
from bindercontact.replication import claims

COEFFICIENT_NAMES = ["d^0", "d^1", "d^2", "d^3", "d^4", "d^5/(1+d)"]


def d_grid(n: int, d_max: float) -> np.ndarray:
    """Chebyshev–Lobatto points on [0, d_max] (dense at both ends, good for fitting)."""
    return 0.5 * d_max * (1.0 - np.cos(np.pi * np.arange(n) / (n - 1)))


def coarse_rule_H(d, n: int, rule: str) -> np.ndarray:
    """(h0/a^2) ∫_0^a f drho by an n-point midpoint or Gauss–Legendre rule in rho."""
    if rule == "midpoint":
        y, w = (np.arange(n) + 0.5) / n, np.full(n, 1.0 / n)
    else:
        y, w = gauss_legendre(n)
    return cf.f_profile(y[None, :], np.asarray(d)[:, None]) @ w


def hfunc_dataset(n_d: int, d_max: float, coarse_n, check_resolution: dict) -> xr.Dataset:
    """H(d) by every route on a d-grid, the fitted coefficients and the paper's.

    ``n_d`` Chebyshev–Lobatto points on [0, ``d_max``]; H's error estimate against
    :func:`closed_form.H_integral` at ``check_resolution`` (levels, n); the coarse
    rules with the point counts ``coarse_n``.
    """
    d = d_grid(n_d, d_max)
    H = cf.H_integral(d)
    H_check = cf.H_integral(d, **check_resolution)
    kernels = ["approx", "approx-transcribed"]
    H_kern = np.stack([cf.H_integral(d, kernel=k) for k in kernels])
    rules = ["midpoint", "gauss"]
    H_coarse = np.stack([np.stack([coarse_rule_H(d, n, r) for n in coarse_n]) for r in rules])
    coef = cf.fit_H(d, H)
    H_fit = cf.fit_form(d) @ coef
    H_p = cf.H_paper(d)
    one = {"units": "1"}
    return xr.Dataset(
        {
            "H": ("d", H, {**one, "long_name": "H(d) from its definition (26)-(27), exact kernel"}),
            "H_error_estimate": ("d", np.abs(H - H_check),
                                 {**one, "long_name": "|H - H at a finer resolution|"}),
            "H_paper": ("d", H_p, {**one, "long_name": "H(d), the paper's fit (30)"}),
            "H_fit": ("d", H_fit, {**one, "long_name": "H(d), our fit of the form (30)"}),
            "H_kernel": (("kernel", "d"), H_kern,
                         {**one, "long_name": "H(d) with I_a of (A4) in place of I"}),
            "H_coarse": (("rule", "n_rule", "d"), H_coarse,
                         {**one, "long_name": "H(d) by a coarse rule in rho (exact f)"}),
            "rel_err_paper": ("d", H_p / H - 1.0, {**one, "long_name": "H_paper/H - 1"}),
            "rel_err_fit": ("d", H_fit / H - 1.0, {**one, "long_name": "H_fit/H - 1"}),
            "coef_fit": ("coefficient", coef, {**one, "long_name": "fitted coefficients of (30)"}),
            "coef_paper": ("coefficient", np.asarray(cf.PAPER_H_COEFFICIENTS),
                           {**one, "long_name": "the paper's coefficients of (30)"}),
        },
        coords={
            "d": ("d", d, {**one, "long_name": "shape parameter d of eq. (1)"}),
            "kernel": ("kernel", kernels, {**one, "long_name": "kernel used in place of I"}),
            "rule": ("rule", rules, {**one, "long_name": "coarse quadrature rule in rho"}),
            "n_rule": ("n_rule", np.asarray(coarse_n), {**one, "long_name": "points of the coarse rule"}),
            "coefficient": ("coefficient", COEFFICIENT_NAMES, {**one, "long_name": "term of (30)"}),
        },
        attrs={"title": "H(d)", "H0_closed_form": cf.H_zero_closed_form()},
    )


def provenance_hypotheses(ds: xr.Dataset) -> dict[str, float]:
    """Max |H_hypothesis/H_paper - 1| over d for each candidate origin of the paper's fit."""
    out = {"exact integral": float(abs(ds.H / ds.H_paper - 1).max())}
    for k in ds.kernel.values:
        out[f"kernel {k}"] = float(abs(ds.H_kernel.sel(kernel=k) / ds.H_paper - 1).max())
    for r in ds.rule.values:
        for n in ds.n_rule.values:
            v = ds.H_coarse.sel(rule=r, n_rule=n)
            out[f"{r} rule, {int(n)} points"] = float(abs(v / ds.H_paper - 1).max())
    return out


def judge_hfunc_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """Verdicts on eq. (30): the value H(0), the coefficients, the fit's accuracy, its origin."""
    evidence = str(evidence)
    H0 = float(ds.H.isel(d=0))
    H0_exact = float(ds.attrs["H0_closed_form"])
    H0_paper = float(claims.definition("eq30-H0")["paper_value"])
    err = ds.rel_err_paper
    worst = float(abs(err).max())
    d_worst = float(abs(err).idxmax("d"))
    coef = ds.coef_fit.values
    paper = ds.coef_paper.values
    within_rounding = np.all(np.abs(coef - paper) <= claims.criterion("eq30-coefficients", "max_abs_dev"))
    hyp = provenance_hypotheses(ds)
    best = min(hyp, key=hyp.get)
    d_low = claims.criterion("eq30-origin", "low_d_max")
    low = (ds.H_paper / ds.H).where(ds.d <= d_low, drop=True)
    fit_err = float(abs(ds.rel_err_fit).max())
    return [
        claims.judge(
            "eq30-H0", H0, claims.agrees(H0_paper, H0, claims.criterion("eq30-H0", "rel_tol")), evidence,
            f"H(0) = 2 + 4G = {H0_exact:.12f} (G Catalan's constant), the integral gives "
            f"{H0:.12f} (difference {abs(H0 - H0_exact):.1g}); the paper's {H0_paper:g} is "
            f"{H0_paper / H0 - 1:+.3%} off.",
        ),
        claims.judge(
            "eq30-coefficients", dict(zip(ds.coefficient.values.tolist(), coef.tolist())),
            "reproduced" if within_rounding else "not reproduced", evidence,
            "least-squares fit of the form (30) to the integral (relative error, "
            f"{ds.sizes['d']} Chebyshev points on [0, {float(ds.d.max()):.2f}]): "
            + ", ".join(f"{n}: {c:.4f} (paper {p})" for n, c, p in zip(ds.coefficient.values, coef, paper))
            + f"; our fit's max relative error {fit_err:.1g}.",
        ),
        claims.judge(
            "eq30-fit-accuracy", worst,
            "reproduced" if worst <= claims.criterion("eq30-fit-accuracy", "max_rel_err") else "not reproduced",
            evidence,
            f"max |H_paper/H - 1| = {worst:.4%} at d = {d_worst:.3f}; min H_paper/H - 1 = {float(err.min()):+.4%}.",
        ),
        claims.judge(
            "eq30-upper-direction", float(err.min()), claims.holds(float(err.min()) > 0), evidence,
            f"min H_paper/H - 1 on the d-grid: {float(err.min()):+.4%}.",
        ),
        claims.judge(
            "eq30-origin", {"best hypothesis": best, "max deviation": hyp[best]},
            "cannot be checked", evidence,
            "max |H_hyp/H_paper - 1| over d for each hypothesis: "
            + "; ".join(f"{k}: {v:.3%}" for k, v in sorted(hyp.items(), key=lambda kv: kv[1]))
            + f"; on d <= {d_low:g} the paper's H is the integral times {float(low.mean()):.5f} "
            f"(spread {float(low.max() - low.min()):.1g}).",
        ),
    ]
