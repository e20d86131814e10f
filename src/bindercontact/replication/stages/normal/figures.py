"""Figures of the normal stage, each drawn from the stage's Datasets only (the shared style:
:mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from bindercontact.replication.plotting import STYLE, fig4_panels, save


def fig_4(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """Fig. 4 redrawn: C_norm (46)-(47) of the best estimate C1z + C2z (solid), the
    accurate solution of (7) (dashed) and the paper's Appendix A scheme (dotted); and
    the relative deviation of the best estimate and of the scheme from the accurate C."""
    acc = ds.C.sel(scheme="accurate")
    num = {"accurate (7)": ds.C_norm.sel(scheme="accurate")}
    dev = {"(C1 + C2)/C - 1": ds.C_best / acc - 1}
    if "paper" in ds.scheme.values:
        num["Appendix A (I_a)"] = ds.C_norm.sel(scheme="paper")
        dev["Appendix A/C - 1"] = ds.C.sel(scheme="paper") / acc - 1
    return fig4_panels(ds.C_norm_best, num, dev, ds.ratio.values, ds.d.values, "E1/E2",
                        f"Fig. 4: normal, h0 = {ds.attrs['h0_over_a']:g} a, nu1 = {ds.attrs['nu1']:g}", path, dpi)


def fig_normal_convergence(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The normal stage's convergence: |error| of the Appendix A scheme against N (each M, both
    kernels) and of the accurate method against its unknowns, at each ratio."""
    with plt.rc_context(STYLE):
        ratios = ds.ratio.values
        fig, axes = plt.subplots(1, len(ratios) + 1, figsize=(3.3 * (len(ratios) + 1), 3.6), squeeze=False)
        axes = axes[0]
        for ax, r in zip(axes, ratios):
            for i, M in enumerate(ds.M.values):
                for kernel, ls in (("exact", "-"), ("approx", ":")):
                    err = abs(ds.rel_error_paper.sel(kernel=kernel, M=M, ratio=r))
                    ax.loglog(ds.N, err, ls, color=f"C{i}", marker="o", ms=3,
                              label=f"2M = {2 * int(M)}, {'I' if kernel == 'exact' else 'I_a'}")
            ax.set(xlabel="N (uniform intervals)", ylabel="|C/C_ref - 1|", title=f"Appendix A, E1/E2 = {r:g}")
        axes[0].legend(fontsize=6)
        ax = axes[-1]
        for i, r in enumerate(ratios):
            err = np.maximum(abs(ds.rel_error_accurate.sel(ratio=r)), 1e-17)
            ax.semilogy(ds.unknowns_accurate, err, "-o", color=f"C{i}", ms=3, label=f"error, E1/E2 = {r:g}")
            ax.semilogy(ds.unknowns_accurate, np.maximum(ds.error_estimate_accurate.sel(ratio=r), 1e-17), "--",
                        color=f"C{i}", label=f"estimate, E1/E2 = {r:g}")
        ax.axhline(1e-10, color="k", lw=0.6)
        ax.set(xlabel="unknowns", ylabel="|C/C_ref - 1|", title="accurate method")
        ax.legend(fontsize=6)
        return save(fig, path, dpi)


def fig_stability(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The normal stage's stability map over E1/E2: the Appendix A scheme's error, the accurate
    method's error and estimate, the condition number, and eps N (edge-layer cells)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.6))
        r = ds.ratio.values
        for i, h0 in enumerate(ds.h0.values):
            for j, d in enumerate(ds.d.values):
                sel = dict(h0=h0, d=d)
                color, ls = f"C{i}", ("-", "--", ":", "-.")[j % 4]
                lab = f"h0/a = {h0:g}, d = {d:g}"
                axes[0].loglog(r, abs(ds.rel_error_paper.sel(scheme="paper-exact-kernel", **sel)), ls, color=color,
                               label=lab)
                axes[1].loglog(r, np.maximum(abs(ds.rel_error_accurate.sel(**sel)), 1e-17), ls, color=color,
                               label=lab)
                axes[2].loglog(r, ds.condition_number.isel(system=0).sel(**sel), ls, color=color, label=lab)
        axes[0].set(xlabel="E1/E2", ylabel="|C/C_ref - 1|", title="Appendix A scheme, exact kernel")
        axes[1].set(xlabel="E1/E2", ylabel="|C/C_ref - 1|", title="accurate method (default)")
        axes[1].axhline(1e-10, color="k", lw=0.6)
        axes[2].set(xlabel="E1/E2", ylabel="1-norm condition number", title="conditioning")
        axes[0].legend(fontsize=6)
        return save(fig, path, dpi)
