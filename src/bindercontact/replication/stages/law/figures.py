"""Figures of the law stage (the contact law that chooses its model), each drawn from the
stage's Datasets only (the shared style: :mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def fig_model_choice(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The chosen law's model map: for each load and tolerance (rows) and nu2 (columns), the
    model that serves over (stiffness ratio, h0/a), and the wall time a contact cost."""
    from matplotlib.colors import ListedColormap

    models = [str(m) for m in ds.model.values]
    cmap = ListedColormap(["0.75", "C2", "C0", "C4", "C1", "C3"][:len(models)])
    rows = [(p, t) for p in ds.problem.values for t in ds.tol.values]
    nus = ds.nu2.values
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(len(rows), len(nus), figsize=(2.7 * len(nus), 2.5 * len(rows)),
                                 squeeze=False, sharex=True, sharey=True)
        for i, (problem, tol) in enumerate(rows):
            cost = float(ds.seconds_per_contact.sel(problem=problem, tol=tol))
            for j, nu2 in enumerate(nus):
                ax = axes[i, j]
                ax.grid(False)
                m = ds.model_index.sel(problem=problem, tol=tol, nu2=nu2).transpose("h0", "ratio")
                ax.pcolormesh(ds.ratio.values, ds.h0.values, m.values, cmap=cmap, vmin=-0.5,
                              vmax=len(models) - 0.5, shading="nearest")
                ax.set(xscale="log", yscale="log")
                ax.set_title(f"{problem}, rtol {tol:.0%}, nu2 = {nu2:g}\n{cost * 1e3:.2g} ms a contact", fontsize=7)
                if i == len(rows) - 1:
                    ax.set_xlabel("E1/M2 (normal), G1/G2 (tangential)", fontsize=7)
                if j == 0:
                    ax.set_ylabel("h0/a")
        handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(k)) for k in range(len(models))]
        fig.legend(handles, models, loc="lower center", ncol=len(models), fontsize=7, bbox_to_anchor=(0.5, -0.02))
        return save(fig, path, dpi)
