"""Cost of bindercontact.bond_springs per contact: one vectorised call, one call a contact, the sphere gap.

Asphalt-mastic bonds drawn inside the validated box (aggregate E1 50-70 GPa, nu1 0.2; mastic
G2 0.3-1 GPa, nu2 0.30-0.45; a 1-4 mm, h0/a 0.02-0.2, d 0-0.9; seeded), rtol = 0.01 (softer
mastic puts G1/G2 above 100, thicker and nearly incompressible binder the layer bound above 1 %:
both need FEM).
Prints the median over repeats of the wall time per contact (normal and tangential springs
together), the models that served, the packages imported, and the numpy/scipy versions. Run
it on one thread:

    OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 python workflow/benchmarks/bond_springs_cost.py [N]
"""

import sys
import time

import numpy as np
import scipy

from bindercontact import bond_springs


def bonds(n, seed=1):
    rng = np.random.default_rng(seed)
    a = rng.uniform(1e-3, 4e-3, n)
    return dict(E1=rng.uniform(50e9, 70e9, n), nu1=0.2, G2=10 ** rng.uniform(np.log10(3e8), 9, n),
                nu2=rng.uniform(0.30, 0.45, n), a=a, h0=a * rng.uniform(0.02, 0.2, n), d=rng.uniform(0, 0.9, n))


def median_per_contact(call, n, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        call()
        times.append((time.perf_counter() - t0) / n)
    return float(np.median(times))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    b = bonds(n)
    E1, nu1 = b.pop("E1"), b.pop("nu1")
    s = bond_springs(E1, nu1, **b)  # warm: tables loaded
    models, counts = np.unique(np.concatenate([s.kn_model, s.ks_model]).astype(str), return_counts=True)
    print(f"numpy {np.__version__}, scipy {scipy.__version__}; {n} contacts, rtol 0.01; springs served by "
          + ", ".join(f"{m} {c}" for m, c in zip(models, counts)))
    print(f"largest bound: kn {np.max(s.kn_error):.2%}, ks {np.max(s.ks_error):.2%}")
    batch = median_per_contact(lambda: bond_springs(E1, nu1, **b), n, 5)
    print(f"batch, one call for {n} contacts, rtol 0.01: {batch * 1e6:.2f} us a contact (median of 5)")
    table = median_per_contact(lambda: bond_springs(E1, nu1, **b, rtol=None), n, 5)
    print(f"batch, rtol None (table cost only, no solver): {table * 1e6:.2f} us a contact (median of 5)")
    m = 200
    one = [({k: (float(v[i]) if np.ndim(v) else v) for k, v in b.items()}, float(E1[i])) for i in range(m)]
    scalar = median_per_contact(lambda: [bond_springs(e1, nu1, **kw) for kw, e1 in one], m, 5)
    print(f"scalar, one call a contact, rtol 0.01: {scalar * 1e6:.0f} us a contact (median of 5 x {m} calls)")
    scalar = median_per_contact(lambda: [bond_springs(e1, nu1, **kw, rtol=None) for kw, e1 in one], m, 5)
    print(f"scalar, one call a contact, rtol None: {scalar * 1e6:.0f} us a contact (median of 5 x {m} calls)")
    R, a = 5e-3, np.linspace(0.5e-3, 2e-3, 20)
    sphere = median_per_contact(lambda: bond_springs(60e9, 0.2, G2=1e7, nu2=0.4, a=a, h0=0.0, R=R, rtol=None),
                                a.size, 3)
    print(f"sphere gap (R given), {a.size} distinct contacts: {sphere * 1e3:.0f} ms a contact (median of 3)")
    heavy = {"xarray", "netCDF4", "matplotlib", "yaml", "snakemake", "gmsh", "skfem", "jinja2"}
    print("pipeline or FEM packages imported:", sorted(heavy & {k.split(".")[0] for k in sys.modules}) or "none")


if __name__ == "__main__":
    main()
