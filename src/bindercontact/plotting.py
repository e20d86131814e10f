"""Figures, each drawn from a stage's Dataset only (never from a solver call).

One function per figure; a shared style. Files are written atomically.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

STYLE = {
    "figure.figsize": (7.0, 4.2),
    "axes.grid": True,
    "grid.alpha": 0.3,
    "font.size": 9,
    "legend.fontsize": 8,
    "savefig.bbox": "tight",
}


def save(fig, path: str | os.PathLike, dpi: int = 150) -> Path:
    """Save ``fig`` to ``path`` atomically (format from the suffix); close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, metadata={"Software": None} if path.suffix == ".png" else None)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    finally:
        plt.close(fig)
    return path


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
