"""The figures' shared style: :data:`STYLE`, the atomic :func:`save`, and the panels that
two stages' figures share (:func:`fig4_panels`). Each figure is a function of its stage,
``stages/<stage>/figures.py``, drawn from the stage's Datasets only (never from a solver call).
"""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bindercontact._files import atomic_write  # noqa: E402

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
    meta = {"Software": None} if path.suffix == ".png" else None
    try:
        return atomic_write(path, lambda tmp: fig.savefig(tmp, format=path.suffix[1:], dpi=dpi, metadata=meta))
    finally:
        plt.close(fig)


def fig4_panels(C_norm_best, C_norm_num: dict, rel_dev: dict, ratio, d_values, xlabel, title, path, dpi):
    """Fig. 4 and its tangential twin: C_norm of the best estimate and of the numerical
    solutions over the modulus ratio per d (left), their deviations from the accurate
    solution in percent (right)."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
        for i, d in enumerate(d_values):
            color = f"C{i}"
            ax.semilogx(ratio, C_norm_best.sel(d=d), "-", color=color, lw=1.6, label=f"C1 + C2, d = {d:g}")
            for (name, cn), ls in zip(C_norm_num.items(), ("--", ":", "-.")):
                ax.semilogx(ratio, cn.sel(d=d), ls, color=color, lw=1.0, label=f"{name}, d = {d:g}")
            for (name, dev), ls in zip(rel_dev.items(), ("-", "--", ":")):
                ax2.semilogx(ratio, 100 * dev.sel(d=d), ls, color=color, label=f"{name}, d = {d:g}")
        ax.set(xlabel=xlabel, ylabel="C_norm", title=title)
        ax.legend(fontsize=6)
        ax2.axhline(0, color="k", lw=0.6)
        ax2.set(xlabel=xlabel, ylabel="relative deviation (%)", title="against the accurate solution")
        ax2.legend(fontsize=6)
        return save(fig, path, dpi)
