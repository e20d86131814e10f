"""Figures of the kernel stage, each drawn from the stage's Datasets only (the shared style:
:mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def fig_A1(ds: xr.Dataset, path, dpi: int = 150) -> Path:
    """Fig. A1: I(k) and I_a(k) with the bounds Z J and J (intended and transcribed J1),
    and a relative-error panel on a log axis in 1 - k."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
        k = ds.k.values
        ax.plot(k, ds.I, "k-", lw=1.6, label="I(k) exact (8)")
        for form, ls in (("intended", "-"), ("transcribed", ":")):
            sel = ds.sel(form=form)
            ax.plot(k, sel.I_a, ls, color="C0", label=f"I_a (A4), {form} J1")
            ax.plot(k, sel.J, ls, color="C3", lw=0.9, label=f"J (A1), {form}")
            ax.plot(k, sel.ZJ, ls, color="C2", lw=0.9, label=f"Z J (A1), {form}")
        ax.set(xlabel="k", ylabel="ring integral", ylim=(5.5, 16), xlim=(0, 1),
               title="Fig. A1 redrawn: I(k) and I_a(k)")
        ax.legend(ncol=1, loc="upper left")
        omk = ds.one_minus_k.values
        for form, ls in (("intended", "-"), ("transcribed", ":")):
            ax2.semilogx(omk, ds.rel_err_I_a.sel(form=form), ls, color="C0", label=f"I_a/I - 1, {form}")
        ax2.axhline(0, color="k", lw=0.6)
        ax2.invert_xaxis()
        ax2.set(xlabel="1 - k", ylabel="relative error", title="relative error of I_a")
        ax2.legend()
        return save(fig, path, dpi)
