"""Figures of the compare stage (accuracy against cost), each drawn from the stage's Datasets
only (the shared style: :mod:`bindercontact.replication.plotting`)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from bindercontact.replication.plotting import STYLE, save


def _fast_laws(ax, fastlaw: xr.Dataset, problem: str, floor: float) -> None:
    """The DEM benchmark's methods as points: per-contact cost (vectorized: wall/n) and max error."""
    marks = {"best": "P", "corrected": "D", "interpolated": "s", "solver": "X"}
    for j, m in enumerate(fastlaw.estimate.values):
        t = float(fastlaw.seconds_per_point.sel(problem=problem, estimate=m))
        err = max(float(fastlaw.max_error.sel(problem=problem, estimate=m)), floor)
        label = f"DEM benchmark: {m}" + (" (per point)" if m == "solver" else " (vectorized)")
        ax.loglog([t], [err], marks[str(m)], ms=7, mfc="none", mew=1.5, color=f"C{6 + j}", label=label)


def fig_cost(normal: xr.Dataset, tangential: xr.Dataset, fastlaw: xr.Dataset, path, dpi: int = 150) -> Path:
    """Accuracy against cost: |relative error| against wall time per point (median of
    repeats, cached operators) and for a cold call, for every method and resolution;
    closed forms as points. Normal (the normal stage) and tangential (the tangential stage) side by side.
    The DEM benchmark of the fastlaw stage adds, per contact, the closed form, the
    corrected and interpolated laws (one vectorized call / n) and the solver (per
    point), with the largest error over its contacts."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 3, figsize=(12.0, 4.0))
        floor = 1e-16
        for col, (ax, tcol) in enumerate(zip(axes[:2], ("time_per_point", "time_first"))):
            for i, fam in enumerate(dict.fromkeys(normal.family.values)):
                sel = normal.family == fam
                err = np.maximum(abs(normal.rel_error.where(sel, drop=True)), floor)
                t = normal[tcol].where(sel, drop=True)
                style = "*" if str(fam).startswith("closed") else "-o"
                ax.loglog(t, err, style, ms=5 if style == "*" else 3, color=f"C{i}", label=str(fam))
            ax.set(xlabel=f"{'per point (cached)' if col == 0 else 'cold call'} [s]",
                   ylabel="|C/C_ref - 1|", title=f"normal (7): {'per point' if col == 0 else 'cold'}")
        _fast_laws(axes[0], fastlaw, "normal", floor)
        axes[0].legend(fontsize=6, loc="center left")  # clear of the fast laws in the corners
        ax = axes[2]
        for i, m in enumerate(tangential.model.values):
            err = np.maximum(abs(tangential.error.sel(model=m)), floor)
            ax.loglog(tangential.solve_time.sel(model=m), err, "-o", ms=3, color=f"C{i}", label=f"{m}, warm")
            ax.loglog(tangential.cold_time.sel(model=m), err, "--s", ms=3, color=f"C{i}", label=f"{m}, cold")
        _fast_laws(ax, fastlaw, "tangential", floor)
        ax.set(xlabel="wall time [s]", ylabel="|C/C_ref - 1|", title="tangential (12) and vector model")
        ax.legend(fontsize=6)
        return save(fig, path, dpi)
