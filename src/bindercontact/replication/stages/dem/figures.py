"""The DEM stage's figures: effective moduli by law, their differences, and the cost of each law."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from bindercontact.replication.plotting import save


def _tolerance_lines(ax):
    """Dotted lines at +-1 % and +-5 %, the tolerances of the DEM claims."""
    for tol in (1, 5):
        ax.axhline(tol, color="0.5", ls=":", lw=0.8)
        ax.axhline(-tol, color="0.5", ls=":", lw=0.8)


def _cost_panel(ax, ds: xr.Dataset, x):
    """Each law's wall time per bridge beside the exact solve's per bridge, and YADE's loading of the
    reference law per bridge (a line; log scale); returns YADE's time per bridge."""
    n = ds.attrs["bridges"]
    ax.bar(x - 0.2, ds.seconds_per_bridge.values, 0.4, label="law, per bridge", color="C2")
    ax.bar(x + 0.2, ds.solve_seconds.values / n, 0.4, label="exact solve, per bridge", color="C0")
    per_bridge_yade = float(ds.yade_seconds) / n
    ax.axhline(per_bridge_yade, color="C3", lw=1.2, label=f"YADE loading ({ds.attrs['reference_law']}), per bridge")
    ax.set_yscale("log")
    ax.set_ylabel("wall time (s)")
    return per_bridge_yade


def _agreement(ds: xr.Dataset) -> str:
    """The exact solve against YADE on the reference law, for a title."""
    return (f"exact solve vs YADE ({ds.attrs['reference_law']}): max |D_ll/D_ll,YADE - 1| = "
            f"{float(ds.yade_agreement):.1e}")


def fig_dem(ds: xr.Dataset, path, dpi: int = 150):
    """Three panels: E/E_ref - 1 by law, nu by law, law time and exact-solve time per bridge against
    YADE's time per bridge."""
    laws = [str(x) for x in ds.law.values]
    x = np.arange(len(laws))
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    ax[0].bar(x, 100 * ds.E_rel_diff.values, color="C0")
    _tolerance_lines(ax[0])
    ax[0].set_ylabel(f"E / E[{ds.attrs['reference_law']}] - 1 (%)")
    ax[0].set_title(f"effective Young's modulus (E_ref = {float(ds.E.sel(law=ds.attrs['reference_law'])):.3g} Pa)",
                    fontsize=9)
    ax[1].bar(x, ds.nu.values, color="C1")
    ax[1].set_ylim(0.9 * float(ds.nu.min()), 1.05 * float(ds.nu.max()))
    ax[1].set_ylabel("effective Poisson ratio")
    _cost_panel(ax[2], ds, x)
    ax[2].legend(fontsize=8, loc="center left")
    for a in ax:
        a.set_xticks(x, laws, fontsize=8, rotation=20)
    fig.suptitle(f"{ds.attrs['particles']} spheres, {ds.attrs['bridges']} binder bridges; {_agreement(ds)}",
                 fontsize=10)
    fig.tight_layout()
    return save(fig, path, dpi=dpi)


def fig_dem_cement(ds: xr.Dataset, path, dpi: int = 150):
    """Four panels of the cemented scene: E and nu by law against the reference law, Dvorkin's effective
    medium against the DEM packing (K, G) by law, law time and exact-solve time per bridge against YADE's."""
    laws = [str(x) for x in ds.law.values]
    ref = ds.attrs["reference_law"]
    x = np.arange(len(laws))
    fig, ax = plt.subplots(1, 4, figsize=(15, 3.8))
    ax[0].bar(x - 0.2, 100 * ds.E_rel_diff.values, 0.4, label="E", color="C0")
    ax[0].bar(x + 0.2, 100 * ds.nu_rel_diff.values, 0.4, label="nu", color="C1")
    _tolerance_lines(ax[0])
    ax[0].set_ylabel(f"modulus / modulus[{ref}] - 1 (%)")
    ax[0].set_title(f"DEM: E_ref = {float(ds.E.sel(law=ref)):.3g} Pa, nu_ref = {float(ds.nu.sel(law=ref)):.3f}",
                    fontsize=9)
    ax[0].legend(fontsize=8)
    ax[1].bar(x, ds.E.values, color="C0")
    ax[1].set_ylabel("effective Young's modulus (Pa)")
    ax[2].bar(x - 0.2, 100 * ds.K_em_rel_diff.values, 0.4, label="K", color="C4")
    ax[2].bar(x + 0.2, 100 * ds.G_em_rel_diff.values, 0.4, label="G", color="C5")
    ax[2].axhline(0, color="0.3", lw=0.8)
    ax[2].set_ylabel("effective medium / DEM - 1 (%)")
    ax[2].set_title(f"Dvorkin's K_dry, G_dry (C_n = {ds.attrs['coordination']:.2f}, "
                    f"phi = {ds.attrs['porosity']:.3f})", fontsize=9)
    top = max(0.0, float(np.max(100 * ds.K_em_rel_diff.values)), float(np.max(100 * ds.G_em_rel_diff.values)))
    ax[2].set_ylim(top=1.3 * top if top > 0 else None)
    ax[2].legend(fontsize=8, loc="upper center", ncol=2)
    per_bridge_yade = _cost_panel(ax[3], ds, x)
    ax[3].set_ylim(top=100 * max(float(ds.seconds_per_bridge.max()), per_bridge_yade))
    ax[3].legend(fontsize=7, loc="upper center", ncol=2)
    for a in ax:
        a.set_xticks(x, laws, fontsize=8, rotation=20)
    fig.suptitle(f"cemented sand: {ds.attrs['particles']} touching grains, {ds.attrs['bridges']} cement bonds, "
                 f"alpha {ds.attrs['alpha_min']:.2f}-{ds.attrs['alpha_max']:.2f}; {_agreement(ds)}", fontsize=10)
    fig.tight_layout()
    return save(fig, path, dpi=dpi)
