"""The Appendix A scheme as printed against its intended form: the numbers of the errata claims."""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact.reduced import normal as nm
from bindercontact.replication.stages.normal.common import ONE
from bindercontact.replication.sweeps import coords as _coords

#: Printed forms of (A9)-(A11) compared with the intended scheme at the same N, M and a.
VARIANTS = ("no-rho", "literal-delta", "column-sums")


def appendix_a_variant(ratio, nu1, h0, d, N: int, M: int, variant: str, a: float) -> float:
    """C of the Appendix A scheme (kernel I_a) with one printed form restored.

    ``variant``: ``"intended"`` (hat weights, rho, Delta = a/(2N), exact P_z);
    ``"no-rho"`` (A9) without rho; ``"literal-delta"`` Delta = 1/(2N) in (A9) and
    (A12) for contact radius ``a``; ``"column-sums"`` (A11) as printed, p_j = sum_i
    (L^-1)_ij; ``"literal-pz"`` (A12)'s weights 4 pi Delta on every node. ``ratio`` =
    E1/E2 with E2 = 1, ``h0`` in the length unit of ``a``; C in units 1/(length E2).
    """
    eps = float(nm.binder_parameter(ratio, nu1, 1.0, h0, a))
    x = np.arange(N + 1) / N
    scale = 1.0 / a if variant == "literal-delta" else 1.0
    L = nm.appendix_a_matrix(N, M, "approx", rho_factor=variant != "no-rho", delta_scale=scale)
    A = L + np.diag(eps * (1.0 + d * x**2))
    moment = nm.hat_moments(N, "literal" if variant == "literal-pz" else "exact") * scale
    if variant == "column-sums":
        q = np.linalg.inv(A).sum(axis=0)
    else:
        q = np.linalg.solve(A, np.ones(N + 1))
    return float((1.0 - nu1**2) / (2.0 * np.pi**2 * a * ratio * (moment @ q)))


def errata_dataset(stiffness_ratio: float, d: float, h0_over_a: float, nu1: float, N: int, M: int, a: float,
                   pz_N) -> xr.Dataset:
    """C of the intended Appendix A scheme and of each printed form, and their relative changes.

    At one scene point (``stiffness_ratio`` = E1/E2, ``d``, ``h0_over_a``, ``nu1``; kernel I_a,
    ``N`` intervals, 2 ``M`` Gauss points each): (A9) without rho and (A11)'s column
    sums at contact radius 1; Delta = 1/(2N) literally at contact radius ``a`` (the
    same h0), against the intended scheme at that radius; (A12)'s printed end weights
    at each N of ``pz_N``. Lengths in units of the scene's contact radius (a = 1),
    E2 = 1.
    """
    ratio, h0 = float(stiffness_ratio), float(h0_over_a)
    radius = {"no-rho": 1.0, "literal-delta": float(a), "column-sums": 1.0}

    def run(variant, n, radius_):
        return appendix_a_variant(float(ratio), float(nu1), h0, float(d), int(n), int(M), variant, radius_)

    intended = np.array([run("intended", N, radius[v]) for v in VARIANTS])
    printed = np.array([run(v, N, radius[v]) for v in VARIANTS])
    nz = np.asarray(pz_N, dtype=int)
    intended_pz = np.array([run("intended", n, 1.0) for n in nz])
    printed_pz = np.array([run("literal-pz", n, 1.0) for n in nz])
    c = {"units": "1/(a E2)"}
    data = {
        "C_intended": ("variant", intended, {"units": "1/(length E2)", "long_name":
                       "C of the intended scheme at the variant's contact radius"}),
        "C_printed": ("variant", printed, {"units": "1/(length E2)", "long_name":
                      "C of the scheme with the printed form"}),
        "rel_change": ("variant", printed / intended - 1.0, {**ONE, "long_name": "C_printed/C_intended - 1"}),
        "contact_radius": ("variant", np.array([radius[v] for v in VARIANTS]),
                           {"units": "a", "long_name": "contact radius of the run, in units of the scene's a"}),
        "C_intended_pz": ("pz_N", intended_pz, {**c, "long_name": "C of the intended scheme (exact P_z integral)"}),
        "C_printed_pz": ("pz_N", printed_pz, {**c, "long_name": "C with (A12)'s weights 4 pi Delta on every node"}),
        "rel_change_pz": ("pz_N", printed_pz / intended_pz - 1.0,
                          {**ONE, "long_name": "C_printed_pz/C_intended_pz - 1"}),
    }
    coords = _coords(variant=(list(VARIANTS), "printed form of (A9)-(A11)"),
                     pz_N=(nz, "number of uniform intervals"))
    attrs = {"title": "The Appendix A scheme as printed against its intended form", "ratio": float(ratio),
             "d": float(d), "h0_over_a": h0, "nu1": float(nu1), "N": int(N), "M": int(M), "kernel": "approx",
             "units_note": "lengths in units of the scene's contact radius a = 1, E2 = 1"}
    return xr.Dataset(data, coords=coords, attrs=attrs)
