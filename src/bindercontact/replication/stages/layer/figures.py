"""Figures of the layer stage (the edge-aware layer model against FEM), each drawn from the
stage's Datasets only (the shared style: :mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def _layer_panels(ds: xr.Dataset, path, dpi: int, problem: str) -> Path:
    """Each held-out point's error with its band against h0/a (the reduced model for
    contrast), and the worst error by number of binder modes."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
        ax.errorbar(ds.h0, 100 * abs(ds.rel_error), yerr=[0 * ds.band, 100 * ds.band], fmt="o", ms=3,
                    lw=0.6, capsize=2, label=f"layer model, {int(ds.attrs['modes'])} modes (bar: its band)")
        ax.plot(ds.h0, 100 * abs(ds.rel_error_reduced), "x", color="C3", ms=4, label="reduced model")
        ax.axhline(0.5, color="k", lw=0.5, ls="--")
        ax.set(xlabel="h0/a", ylabel="|C/C_FEM - 1| (%)", yscale="log",
               title=f"{problem}: held-out points against FEM")
        ax.legend(fontsize=6)
        worst = 100 * abs(ds.rel_error_by_modes).max("point")
        ax2.plot(ds.modes, worst, "o-")
        ax2.set(xlabel="binder modes n", ylabel="max |C/C_FEM - 1| (%)", yscale="log",
                title="convergence in modes")
        return save(fig, path, dpi)


def fig_adequacy_layer(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The edge-aware layer model against FEM on held-out points, normal load."""
    return _layer_panels(ds, path, dpi, "normal")


def fig_adequacy_layer_tangential(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The edge-aware layer model against mode-1 FEM on held-out points, tangential load."""
    return _layer_panels(ds, path, dpi, "tangential")
