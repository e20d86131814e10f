"""How far the bond stiffnesses DEM users pick today are from the contact law, on asphalt-mastic bonds.

Seeded bonds inside the validated box (the bonds of bond_springs_cost.py, this folder:
aggregate E1 50-70 GPa, nu1 0.2; mastic G2 0.3-1 GPa, nu2 0.30-0.45; a 1-4 mm, h0/a 0.02-0.2,
d 0-0.9). The reference is bindercontact.bond_springs (rtol=None: the table-cost model of
smallest bound against full elasticity; its largest bound is printed). Each law's kn and ks
are compared with it, k_law/k_reference - 1, median and range over the bonds:

* parallel bond, Young's modulus: a binder cylinder of radius a and length 2 h0 in uniaxial
  stress, kn = E2 pi a^2/(2 h0), E2 = 2 G2 (1 + nu2); ks = G2 pi a^2/(2 h0) (rigid particles);
* parallel bond, constrained modulus: the same cylinder in uniaxial strain, kn = M2 pi a^2/(2 h0),
  M2 = 2 G2 (1 - nu2)/(1 - 2 nu2) (the paper's eq. (20) at d = 0);
* rigid particles, the bond's profile: k = 1/(2 C1), C1 of eqs. (20), (21) (d included);
* the paper's closed form C1 + C2, eqs. (42), (43);
* the reduced model, eq. (7) and the vector model (10)-(14), interpolated.

    OPENBLAS_NUM_THREADS=1 python workflow/benchmarks/compare_dem_laws.py [N]

prints a Markdown table (the README quotes it).
"""

import sys

import numpy as np
from bond_springs_cost import bonds  # this folder's benchmark: the same bonds

from bindercontact import bond_springs, moduli
from bindercontact import closed_form as cf
from bindercontact.fastlaw import interpolated


def laws(E1, nu1, G2, nu2, a, h0, d):
    """name -> (kn, ks) of each law (N/m)."""
    M2, G1 = moduli.constrained_modulus(G2, nu2), moduli.shear_modulus(E1, nu1)
    E2 = moduli.youngs_modulus(G2, nu2)
    area_over_length = np.pi * a**2 / (2.0 * h0)
    return {
        "parallel bond, Young's modulus E2": (E2 * area_over_length, G2 * area_over_length),
        "parallel bond, constrained modulus M2": (M2 * area_over_length, G2 * area_over_length),
        "rigid particles, the profile: C1, eqs. (20), (21)": (0.5 / cf.binder_compliance_normal(M2, h0, d, a),
                                                              0.5 / cf.binder_compliance_tangential(G2, h0, d, a)),
        "paper's closed form C1 + C2, eqs. (42), (43)": (0.5 / cf.normal_compliance(E1, nu1, M2, h0=h0, d=d, a=a),
                                                         0.5 / cf.tangential_compliance(G1, nu1, G2, h0=h0, d=d, a=a)),
        "reduced model, eq. (7) / (10)-(14)": (0.5 / interpolated.normal_compliance(E1, nu1, M2, h0=h0, d=d, a=a),
                                               0.5 / interpolated.tangential_compliance(G1, nu1, G2, h0=h0, d=d, a=a)),
    }


def _cell(x) -> str:
    return f"{np.median(x):+.1%} ({np.min(x):+.1%} to {np.max(x):+.1%})"


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    b = bonds(n)
    ref = bond_springs(b["E1"], b["nu1"], G2=b["G2"], nu2=b["nu2"], a=b["a"], h0=b["h0"], d=b["d"], rtol=None)
    print(f"{n} bonds; reference bond_springs(rtol=None), largest bound kn {np.max(ref.kn_error):.2%}, "
          f"ks {np.max(ref.ks_error):.2%}\n")
    print("| law | kn/kn_ref - 1, median (range) | ks/ks_ref - 1, median (range) |")
    print("| --- | --- | --- |")
    for name, (kn, ks) in laws(**b).items():
        print(f"| {name} | {_cell(kn / ref.kn - 1)} | {_cell(ks / ref.ks - 1)} |")


if __name__ == "__main__":
    main()
