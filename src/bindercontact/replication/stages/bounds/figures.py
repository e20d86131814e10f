"""Figures of the bounds stage, each drawn from the stage's Datasets only (the shared style:
:mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def fig_2(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """Fig. 2: b1(d) (with the integral H and the paper's H) and b2(d); and the maximum
    relative gap of the bounds over C1/(C1+C2), by definition."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
        d = ds.d.values
        ax.plot(d, ds.b1.sel(source="integral"), "C3-", label="b1 (32), H from the integral")
        ax.plot(d, ds.b1.sel(source="paper"), "C3--", label="b1 (32), paper's H")
        ax.plot(d, ds.b2, "C0-", label="b2 (40)")
        ax.axhline(1.0, color="k", lw=0.6)
        ax.set(xlabel="d", ylabel="b", title="Fig. 2 redrawn: b1 and b2")
        ax.legend()
        gmax = ds.gap.max("t").sel(source="integral")
        for i, defn in enumerate(ds.definition.values):
            ax2.plot(d, 100 * gmax.sel(definition=defn), f"C{i}-", label=str(defn))
        ax2.axhspan(18, 20, color="0.85", label="paper: 18-20 %")
        ax2.set(xlabel="d", ylabel="max relative gap (%)", title="gap between the bounds")
        ax2.legend()
        return save(fig, path, dpi)
