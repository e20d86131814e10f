"""Figures of the tangential stage, each drawn from the stage's Datasets only (the shared
style: :mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from bindercontact.replication.plotting import STYLE, fig4_panels, save


def fig_4_tangential(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The tangential twin of Fig. 4: C_norm of C1x + C2x (43) against the vector
    (full Cerruti) and scalar (eq. 12) solutions, and the relative deviations."""
    num = {f"{m} model": ds.C_norm.sel(model=m) for m in ds.model.values}
    dev = {f"(C1 + C2)/C_{m} - 1": ds.best_rel_dev.sel(model=m) for m in ds.model.values}
    return fig4_panels(ds.C_norm_best, num, dev, ds.ratio.values, ds.d.values, "G1/G2",
                        "Fig. 4 twin: tangential", path, dpi)


def fig_coupling(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """The neglected coupling of (12): |C_scalar/C_vector - 1| against nu1 on log axes,
    each ratio and d, with a nu1^2 guide; and the axisymmetric (one-mode) truncation."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
        nu = ds.nu1.values
        pos = nu > 0
        k = 0
        for d in ds.d.values:
            for r in ds.ratio.values:
                e = abs(ds.rel_diff.sel(d=d, ratio=r).values)
                p = float(ds.exponent.sel(d=d, ratio=r))
                ax.loglog(nu[pos], np.maximum(e[pos], 1e-17), "-o", ms=3, color=f"C{k}",
                          label=f"G1/G2 = {r:g}, d = {d:g} (p = {p:.2f})")
                e2 = abs(ds.rel_diff_axisymmetric.sel(d=d, ratio=r).values)
                ax2.loglog(nu[pos], np.maximum(e2[pos], 1e-17), "-o", ms=3, color=f"C{k}")
                k += 1
        guide = nu[pos]
        ax.loglog(guide, 1e-3 * (guide / guide.max()) ** 2, "k:", label="slope 2 guide")
        ax.set(xlabel="nu1", ylabel="|C_scalar/C_vector - 1|", title="eq. (12) as posed vs full Cerruti")
        ax.legend(fontsize=6)
        ax2.set(xlabel="nu1", ylabel="|C_axisym/C_vector - 1|", title="one-mode truncation of (12)")
        return save(fig, path, dpi)
