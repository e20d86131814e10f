"""Figures of the rotation stage, each drawn from the stage's Datasets only (the shared style:
:mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def fig_rotation_twisting(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The closed-form twisting law against the torsion FEM: (C1t + C2t)/C_FEM - 1 in percent
    against G1/G2, one panel per d, one line per h0/a; the 1 % and 5 % bands."""
    with plt.rc_context(STYLE):
        n = ds.sizes["d"]
        fig, axes = plt.subplots(1, n, figsize=(3.2 * n + 0.6, 3.6), sharey=True, squeeze=False)
        for ax, d in zip(axes[0], ds.d.values):
            for i, h0 in enumerate(ds.h0.values):
                ax.semilogx(ds.stiffness_ratio, 100 * ds.rel_error.sel(h0=h0, d=d), "-o", color=f"C{i}", ms=3,
                            label=f"h0/a = {h0:g}")
            for level, ls in ((1, "-"), (5, "--")):
                for sign in (-1, 1):
                    ax.axhline(sign * level, color="k", lw=0.5, ls=ls)
            ax.set(xlabel="G1/G2", title=f"d = {d:g}")
        axes[0][0].set_ylabel("(C1t + C2t)/C_FEM - 1 (%)")
        axes[0][0].legend(fontsize=7)
        return save(fig, path, dpi)
