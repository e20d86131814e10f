"""Figures of the adequacy stage (the reduced models against FEM), each drawn from the
stage's Datasets only (the shared style: :mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def fig_adequacy(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The reduced model against FEM: its worst relative error over the stiffness ratio
    and d versus h0/a, per nu2 and binder modulus; and the rigid-particle thin-layer
    limit C_FEM/C1z - 1 versus h0/a (it vanishes only with E2 = M2)."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
        worst = abs(ds.rel_error).max(("stiffness_ratio", "d"))
        for i, nu2 in enumerate(ds.nu2.values):
            for model, ls in zip(ds.model.values, ("-", "--", ":")):
                ax.plot(ds.h0, 100 * worst.sel(nu2=nu2, model=model), ls, color=f"C{i}", marker="o", ms=3,
                        label=f"nu2 = {nu2:g}, {model}")
        ax.set(xlabel="h0/a", ylabel="max |C_model/C_FEM - 1| (%)", yscale="log",
               title="modelling error against FEM")
        ax.axhline(1, color="k", lw=0.5)
        ax.axhline(5, color="k", lw=0.5, ls="--")
        ax.legend(fontsize=6)
        for i, nu2 in enumerate(ds.nu2.values):
            for modulus, ls in zip(ds.modulus.values, ("-", "--")):
                ax2.plot(ds.h0_thin, 100 * ds.thin_error.sel(nu2=nu2, modulus=modulus), ls, color=f"C{i}",
                         marker="o", ms=3, label=f"nu2 = {nu2:g}, E2 = {modulus}")
        ax2.set(xlabel="h0/a", ylabel="C_FEM/C1z - 1 (%)", title="rigid particle: binder alone")
        ax2.legend(fontsize=6)
        return save(fig, path, dpi)


def fig_adequacy_tangential(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The reduced tangential model (10)-(14) and the closed form (43) against mode-1 FEM:
    the relative error of each point against the lever arm h(a)/a, per nu2 (colour)
    and G1/G2 (marker)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.8), sharey=True)
        markers = ("o", "s", "^", "v", "D")
        for ax, model in zip(axes, ds.model.values):
            for i, nu2 in enumerate(ds.nu2.values):
                for j, ratio in enumerate(ds.stiffness_ratio.values):
                    sel = dict(nu2=nu2, stiffness_ratio=ratio)
                    ax.plot(ds.lever_arm.sel(**sel).values.ravel(),
                            100 * ds.rel_error.sel(model=model, **sel).values.ravel(), markers[j % 5],
                            color=f"C{i}", ms=4, ls="none",
                            label=f"nu2 = {nu2:g}, G1/G2 = {ratio:g}")
            ax.axhline(-1, color="k", lw=0.5)
            ax.axhline(-5, color="k", lw=0.5, ls="--")
            ax.set(xlabel="h(a)/a, lever arm of the tangential force", title=str(model))
        axes[0].set_ylabel("C_model/C_FEM - 1 (%)")
        axes[0].legend(fontsize=6)
        return save(fig, path, dpi)
