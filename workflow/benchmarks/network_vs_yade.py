"""The DEM stage's YADE stiffness against the static solve of the same network.

Usage:

    python workflow/benchmarks/network_vs_yade.py results/dem/bridges.nc results/dem/loading.nc
    python workflow/benchmarks/network_vs_yade.py results/dem/cement/bridges.nc results/dem/cement/loading.nc

YADE's loading (``loading.nc``, one per scene since the stage takes every law's moduli from
the static solve) is of one law, the scene's reference law. For that law in ``bridges.nc``
(spheres, cell, bonds, kn and ks), solves the relaxed stiffness with
:func:`bindercontact.dem.network.effective_stiffness` and compares its normal block D_kl
(sigma_kk / eps_l) with YADE's ``D`` (three uniaxial strains relaxed in YADE to the stage's
unbalanced-force threshold). Prints D_static / D_yade - 1 on the diagonal and off it, YADE's
own asymmetry (D_kl - D_lk, relative) and its final unbalanced forces. YADE's D carries the
strain's second-order terms (relative size of order the imposed strain) and the residual of
its relaxation; the static solve is linear and held to tol 1e-10.
"""

import argparse

import numpy as np
import xarray as xr

from bindercontact.dem.network import effective_stiffness


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bridges")
    parser.add_argument("loading")
    opts = parser.parse_args()
    b = xr.open_dataset(opts.bridges)
    yade = xr.open_dataset(opts.loading)
    law = yade.attrs["law"]
    off = ~np.eye(3, dtype=bool)
    Y = yade.D.values
    r = effective_stiffness(b.position.values, b.radius.values, b.cell.values, b.id1.values, b.id2.values,
                            b.kn.sel(law=law).values, b.ks.sel(law=law).values)
    ratio = r.stiffness[:3, :3] / Y - 1
    print(f"{law}: strain {yade.attrs.get('strain')}, unbalanced {yade.unbalanced.values.max():.1e}")
    print(f"  D_static/D_yade - 1, diagonal     {np.array2string(np.diag(ratio), precision=6)}")
    print(f"  D_static/D_yade - 1, off-diagonal {np.array2string(ratio[off], precision=6)}")
    print(f"  YADE asymmetry (D_kl - D_lk)/D_lk {np.array2string((Y / Y.T - 1)[np.triu(off)], precision=6)}")
    print(f"  static: rattlers {r.rattlers}, CG iterations {r.iterations.max()}, "
          f"residual {r.residual.max():.1e}, affine/relaxed diagonal "
          f"{np.array2string(np.diag(r.affine_stiffness)[:3] / np.diag(r.stiffness)[:3], precision=3)}")


if __name__ == "__main__":
    main()
