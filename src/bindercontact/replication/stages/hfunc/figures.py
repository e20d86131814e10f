"""Figures of the hfunc stage, each drawn from the stage's Datasets only (the shared style:
:mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def fig_H(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """H(d): the integral, the paper's fit (30), our fit, and H with I_a; relative errors."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
        d = ds.d.values
        ax.plot(d, ds.H, "k-", label="H from its definition")
        ax.plot(d, ds.H_paper, "C3--", label="paper's fit (30)")
        ax.plot(d, ds.H_kernel.sel(kernel="approx"), "C0:", label="H with I_a (intended)")
        ax.set(xlabel="d", ylabel="H(d)", title="H(d), eq. (30)")
        ax.legend()
        ax2.plot(d, 100 * ds.rel_err_paper, "C3-", label="paper's fit / integral - 1")
        ax2.plot(d, 100 * ds.rel_err_fit, "C1-", label="our fit / integral - 1")
        ax2.plot(d, 100 * (ds.H_kernel.sel(kernel="approx") / ds.H - 1), "C0:", label="I_a route / integral - 1")
        ax2.set(xlabel="d", ylabel="relative difference (%)", title="against the integral")
        ax2.legend()
        return save(fig, path, dpi)
