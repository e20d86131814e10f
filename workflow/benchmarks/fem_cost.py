"""Wall time of one FEM solve with its error estimate, per contact, on one thread.

The cost :data:`bindercontact.chooser.FEM_SECONDS` states: FEM of the normal and the
tangential joint (:func:`bindercontact.fem.normal.normal_compliance_with_error`,
:func:`bindercontact.fem.normal.tangential_compliance_with_error`) at asphalt-mastic bonds
(aggregate E1 = 60 GPa, nu1 = 0.2; mastic G2 = 100 MPa, nu2 = 0.4; a = 4 mm), each
geometry solved cold (mesh caches cleared: in a packing every bond has its own
geometry). Prints one line per solve and the median and largest time per problem.

    OPENBLAS_NUM_THREADS=1 python workflow/benchmarks/fem_cost.py
"""

import time

import numpy as np

from bindercontact import moduli
from bindercontact.fem import normal as fem
from bindercontact.fem import tangential as fem_tangential

E1, NU1, G2, NU2, A = 60e9, 0.2, 100e6, 0.4, 4e-3
GEOMETRIES = [(0.3, 0.2), (0.1, 0.95), (0.02, 0.5), (0.25, 0.0)]  # (h0/a, d)


def main():
    solvers = {"normal": (fem.normal_compliance_with_error, E1),
               "tangential": (fem.tangential_compliance_with_error, float(moduli.shear_modulus(E1, NU1)))}
    for problem, (solve, particle) in solvers.items():
        times = []
        for h0_over_a, d in GEOMETRIES:
            fem.clear_cache()
            fem_tangential.clear_cache()
            t0 = time.perf_counter()
            solve(particle, NU1, G2, NU2, h0_over_a * A, d, A)
            times.append(time.perf_counter() - t0)
            print(f"{problem:<10} h0/a={h0_over_a:<5} d={d:<5} {times[-1]:.2f} s")
        print(f"{problem:<10} median {np.median(times):.2f} s, largest {max(times):.2f} s a contact")


if __name__ == "__main__":
    main()
