"""Figures of the fastlaw stage, each drawn from the stage's Datasets only (the shared style:
:mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def fig_fastlaw_validation(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The fast laws' errors at held-out points: maps over (log10 eps, d) for both laws,
    over (log10 eps, nu1) for the tangential law (the table's eps range dotted), and the
    error distributions with the stated bounds (dashed); errors of 0 shown at 1e-17."""
    floor = 1e-17
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(2, 4, figsize=(14.0, 6.4))
        panels = [("normal", "d"), ("tangential", "d"), ("tangential", "nu1")]
        for row, law in enumerate(ds.law.values):
            err = np.maximum(ds.error.sel(law=law).values, floor)
            lo, hi = np.log10(err).min(), np.log10(err).max()
            for col, (problem, y) in enumerate(panels):
                sel = ds.problem_of_point.values == problem
                ax = axes[row, col]
                sc = ax.scatter(np.log10(ds.eps.values[sel]), ds[y].values[sel], c=np.log10(err[sel]), s=9,
                                cmap="viridis", vmin=lo, vmax=hi)
                for end in ds.table_log10_eps_range.sel(problem=problem).values:
                    ax.axvline(end, color="k", ls=":", lw=0.8)
                ax.set(xlabel="log10 eps", ylabel=y, title=f"{law}, {problem}")
            fig.colorbar(sc, ax=axes[row, 2], label="log10 |C/C_ref - 1|")
            ax = axes[row, 3]
            for i, problem in enumerate(ds.problem.values):
                e = np.sort(err[ds.problem_of_point.values == problem])
                ax.semilogx(e, np.arange(1, e.size + 1) / e.size, color=f"C{i}", label=str(problem))
                ax.axvline(float(ds.stated_bound.sel(law=law, problem=problem)), color=f"C{i}", ls="--")
            ax.set(xlabel="|C/C_ref - 1|", ylabel="fraction of points", title=f"{law}: distribution")
            ax.legend(fontsize=7)
        fig.tight_layout()
        return save(fig, path, dpi)
