"""Figures of the dvorkin stage, each drawn from the stage's Dataset only (style of :mod:`plotting`)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.ticker import NullFormatter

from bindercontact.replication.plotting import STYLE, save

#: Colour classes of the error map, in percent: blues below -1 %, white within 1 %, reds above.
ERROR_LEVELS = [-10, -5, -1, 1, 5, 10, 30, 100, 300, 1000]
ERROR_COLOURS = ListedColormap([*plt.get_cmap("Blues")([0.85, 0.6, 0.35]), (1.0, 1.0, 1.0, 1.0),
                                *plt.get_cmap("Reds")(np.linspace(0.15, 0.95, 7))][1:-1])
ERROR_COLOURS.set_under(plt.get_cmap("Blues")(0.95))
ERROR_COLOURS.set_over(plt.get_cmap("Reds")(1.0))
ALPHA_TICKS = [0.02, 0.05, 0.1, 0.2, 0.3, 0.6]


def _error_panel(ax, ds, factor, title):
    err = 100 * (ds[f"{factor}_fit"].sel(library="open_petro_elastic") / ds[f"{factor}_exact"] - 1)
    lam, alpha = ds.Lambda.values, ds.alpha.values
    norm = BoundaryNorm(ERROR_LEVELS, ncolors=ERROR_COLOURS.N)
    mesh = ax.pcolormesh(alpha, lam, err.values, norm=norm, cmap=ERROR_COLOURS, shading="nearest")
    ax.contour(alpha, lam, abs(err.values), levels=[1, 5], colors=["k", "k"], linestyles=[":", "-"], linewidths=1)
    above = (ds[f"{factor}_fit"].sel(library="open_petro_elastic") / ds[f"{factor}_rigid"]).values
    ax.contourf(alpha, lam, above, levels=[1, np.inf], colors="none", hatches=["//"])
    ax.contour(alpha, lam, above, levels=[1], colors="0.3", linewidths=0.8)
    var = "Lambda_n" if factor == "Sn" else "Lambda_t"
    for cement, value in zip(ds.cement.values, ds[var].values):
        ax.axhline(value, color="0.2", lw=0.6, ls="--")
        ax.annotate(str(cement), (alpha[0], value), xytext=(2, 2), textcoords="offset points", fontsize=7)
    ax.set(xscale="log", yscale="log", xlabel="alpha = a/R", ylabel=var, title=title)
    ax.set_xticks(ALPHA_TICKS, [f"{t:g}" for t in ALPHA_TICKS])
    ax.xaxis.set_minor_formatter(NullFormatter())
    return mesh


def fig_dvorkin_error(ds: xr.Dataset, path, dpi: int = 150):
    """Dvorkin's Sn and St against the exact touching-grain model over (Lambda, alpha): fit/exact - 1
    in percent; solid and dotted contours at 5 % and 1 %; hatched where the fit exceeds the rigid bond."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.2), constrained_layout=True)
        mesh = _error_panel(axes[0], ds, "Sn", "normal: Sn fit / exact - 1")
        _error_panel(axes[1], ds, "St", f"shear: St fit / exact - 1 (nu = {ds.attrs['grain_nu']:.3f})")
        fig.colorbar(mesh, ax=axes, label="fit / exact - 1 (%)", ticks=ERROR_LEVELS, extend="both")
        return save(fig, path, dpi)


def fig_dvorkin_touching(ds: xr.Dataset, path, dpi: int = 150):
    """C/C2 against d = a^2/(2 R h0) from the paper's range (d < 1) to touching grains (top): the
    exact sphere-gap and parabolic-gap solutions, eq. (7)'s solvers (d < 1), the closed form C1 + C2,
    the touching value and Dvorkin's (at the right edge); the closed form's and Dvorkin's relative
    error against the exact sphere-gap compliance (bottom)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(2, 2, figsize=(10.0, 7.0), sharex=True, constrained_layout=True)
        d = ds.d.values
        edge = d[-1] * 30.0
        for col, problem in enumerate(ds.problem.values):
            ax, ax2 = axes[0, col], axes[1, col]
            for k, cement in enumerate(ds.cement.values):
                s, c = ds.sel(problem=problem, cement=cement), f"C{k}"
                ax.plot(d, s.C_sphere, "-", color=c, label=str(cement))
                ax.plot(d, s.C_parabolic, ":", color=c, lw=1)
                ax.plot(d, s.C_eq7, "o", color=c, ms=4, mfc="none")
                ax.plot(d, s.C_best, "--", color=c, lw=1)
                ax.plot([edge], [float(s.C_touch)], "s", color=c, ms=6)
                ax.plot([edge], [float(s.C_dvorkin)], "x", color=c, ms=8, mew=1.5)
                ax2.plot(d, 100 * (s.C_best / s.C_sphere - 1), "--", color=c, lw=1.2)
                ax2.plot([edge], [100 * (1 / float(s.C_touch) - 1)], "s", color=c, ms=6)
                ax2.plot([edge], [100 * (float(s.C_dvorkin / s.C_touch) - 1)], "x", color=c, ms=8, mew=1.5)
            ax.axhline(1.0, color="k", lw=0.6)
            ax.set(xscale="log", yscale="log", ylabel="C / C2 (rigid bond)",
                   title=f"{problem}, alpha = {ds.attrs['alpha']:g}, quartz grains")
            ax2.axhline(0.0, color="k", lw=0.6)
            ax2.set(xscale="log", xlabel="d = a^2/(2 R h0)   (touching at the right edge)",
                    ylabel="estimate / exact - 1 (%)",
                    title="closed form (dashed), its limit C2 (square), Dvorkin (cross)")
            for a in (ax, ax2):
                a.axvline(1.0, color="0.5", lw=0.6)
        handles = [plt.Line2D([], [], color="k", ls=ls, marker=m, mfc=mf, lw=lw, label=lab) for ls, m, mf, lw, lab in (
            ("-", "", "k", 1.2, "exact, sphere gap"), (":", "", "k", 1, "exact, parabolic gap"),
            ("", "o", "none", 1, "eq. (7) solver (d < 1)"), ("--", "", "k", 1, "closed form C1 + C2"),
            ("", "s", "k", 1, "touching (h0 = 0)"), ("", "x", "k", 1, "Dvorkin's fit"))]
        axes[0, 0].legend(handles=handles + axes[0, 0].get_legend_handles_labels()[0], fontsize=7, loc="upper right")
        return save(fig, path, dpi)


def fig_dvorkin_verification(ds: xr.Dataset, path, dpi: int = 150):
    """The sphere-gap solvers' evidence: error against a fine reference by resolution; the film
    thinning to touching (C(h0)/C(0) - 1 against h0, slope 1); the axis layer q(0)/lam against lam."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2, ax3) = plt.subplots(1, 3, figsize=(12.0, 3.8), constrained_layout=True)
        err = abs(ds.conv_rel_diff).clip(min=1e-17)
        n_lv = int(ds.attrs["levels_steps"])
        x = np.concatenate([np.arange(n_lv), n_lv + 1 + np.arange(ds.step.size - n_lv)])
        for i, problem in enumerate(ds.problem.values):
            for j, case in enumerate(ds.case.values):
                e = err.sel(problem=problem, case=case).values
                style = {"color": f"C{j}", "ms": 3, "marker": "o" if i == 0 else "s", "ls": "-" if i == 0 else "--"}
                ax.semilogy(x[:n_lv], e[:n_lv], label=f"{problem}: {case}", **style)
                ax.semilogy(x[n_lv:], e[n_lv:], **style)
        ax.axvline(n_lv, color="0.5", lw=0.6)
        ax.set_xticks(x, ds.step.values, rotation=60, ha="right", fontsize=6)
        ax.set(ylabel="|C / C_reference - 1|", title="convergence: levels (left), order (right)")
        ax.legend(fontsize=6)
        for problem, m in zip(ds.problem.values, ("o-", "s--")):
            ax2.loglog(ds.h0, abs(ds.thinning_rel_diff.sel(problem=problem)), m, label=problem)
        ax2.set(xlabel="h0 / R", ylabel="C(h0)/C(0) - 1", title="film thinning to touching")
        ax2.legend()
        ax3.semilogx(ds.axis_lambda, ds.axis_q0, "o-", label="q(0)/lam")
        ax3.semilogx(ds.axis_lambda, ds.axis_excess / 100.0, "s--", label="(lam Q - ln lam)/100")
        ax3.set(xlabel="lam = pi E1 a/(2 R (1 - nu1^2) E2)", title="touching: the axis layer")
        ax3.legend()
        return save(fig, path, dpi)
