"""Time the static solve of a bonded packing's stiffness (bindercontact.dem.network), single-threaded.

Usage (run with OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 for one core):

    python workflow/benchmarks/network_benchmark.py [--bridges results/dem/bridges.nc] [--sizes 10 20 27]
        [--repeats 3]

Times ``effective_stiffness`` (six unit strains, block-Jacobi CG to tol 1e-10) on the
DEM stage's packing (every law in ``bridges.nc``, if given) and on jittered simple cubic
lattices of n^3 spheres (bonds to the 6 face and 12 edge neighbours, random radii and
stiffnesses), and prints the median wall time of ``repeats`` solves, the CG iterations
and the time per sphere. A timing, not a test: the numbers depend on the machine and its
load.
"""

import argparse
import itertools

import numpy as np

from bindercontact.dem.network import effective_stiffness
from bindercontact.replication.timing import median_seconds


def jittered_lattice(cells, L=2.1e-3, jitter=0.15, seed=1):
    """A jittered simple cubic lattice of cells^3 spheres in a periodic cube (SI units)."""
    rng = np.random.default_rng(seed)
    idx = np.array(list(itertools.product(range(cells), repeat=3)))
    pos = (idx + jitter * rng.uniform(-1, 1, idx.shape)) * L
    number = (idx[:, 0] * cells + idx[:, 1]) * cells + idx[:, 2]
    steps = np.array([s for s in itertools.product((-1, 0, 1), repeat=3) if 0 < np.abs(s).sum() <= 2 and s > (0, 0, 0)])
    i = np.repeat(number, len(steps))
    nb = (idx[:, None, :] + steps[None]) % cells
    j = ((nb[..., 0] * cells + nb[..., 1]) * cells + nb[..., 2]).ravel()
    return (pos, L * rng.uniform(0.35, 0.5, len(pos)), cells * L, i, j, rng.uniform(1e6, 3e6, len(i)),
            rng.uniform(3e5, 1.5e6, len(i)))


def report(name, args, repeats):
    result = effective_stiffness(*args)
    seconds = median_seconds(lambda: effective_stiffness(*args), repeats)
    n = len(args[0])
    print(f"{name:>28} {n:>7d} spheres {len(args[3]):>7d} bonds  median {seconds:8.3f} s  "
          f"{1e6 * seconds / n:7.1f} us/sphere  CG iterations {result.iterations.min()}-{result.iterations.max()}  "
          f"max residual {result.residual.max():.1e}", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bridges", help="the DEM stage's bridges.nc")
    parser.add_argument("--sizes", type=int, nargs="*", default=[10, 20, 27], help="lattice cells per side")
    parser.add_argument("--repeats", type=int, default=3)
    opts = parser.parse_args()
    if opts.bridges:
        import xarray as xr

        b = xr.open_dataset(opts.bridges)
        for law in b.law.values:
            report(f"bridges.nc, law {law}", (b.position.values, b.radius.values, b.cell.values, b.id1.values,
                                               b.id2.values, b.kn.sel(law=law).values, b.ks.sel(law=law).values),
                   opts.repeats)
    for cells in opts.sizes:
        report(f"jittered lattice {cells}^3", jittered_lattice(cells), opts.repeats)


if __name__ == "__main__":
    main()
