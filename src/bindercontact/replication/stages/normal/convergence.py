"""Convergence of the normal solvers: error against the reference as the resolution grows."""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from bindercontact.reduced import normal as nm
from bindercontact.replication.stages.normal.common import C_UNITS, ONE, reference_compliance
from bindercontact.replication.sweeps import coords as _coords
from bindercontact.replication.sweeps import ratio_grid


def convergence_dataset(stiffness_ratio, d: float, h0_over_a: float, nu1: float, N_values, M_values, pz_M: int,
                        accurate_steps, reference: dict) -> xr.Dataset:
    """Error against the reference of every method as its resolution grows.

    Appendix A scheme (kernel I_a and exact) over N and M, with each P_z rule of (A12)
    (exact kernel, M = ``pz_M``);
    the accurate method at levels = order = ``step`` (one operator, no check), and its
    error estimate against the library's check resolution of that step (levels and
    order + 4). Reference: the accurate discretization at ``reference`` (levels,
    order, coarse). Observed orders log2(|e_N|/|e_2N|) are given on the N grid (NaN at
    the last N). Units a = 1, E2 = 1.
    """
    ratios = ratio_grid(stiffness_ratio)
    N = np.asarray(N_values, dtype=int)
    Ms = np.asarray(M_values, dtype=int)
    h0 = float(h0_over_a)
    ref = reference_compliance(ratios, nu1, h0, d, reference)
    kernels = list(nm.PAPER_KERNELS)

    def paper(kernel, M, n, pz="exact"):
        op = nm.paper_operator(int(n), int(M), kernel, pz)
        return nm.compliance_from_operator(op, ratios, nu1, 1.0, h0=h0, d=d, a=1.0)

    C = np.array([[[paper(k, M, n) for n in N] for M in Ms] for k in kernels])  # (kernel, M, N, ratio)
    err = C / ref - 1.0
    change = np.full_like(C, np.nan)
    change[:, :, :-1] = C[:, :, :-1] / C[:, :, 1:] - 1.0
    order_ref = np.full_like(C, np.nan)
    order_ref[:, :, :-1] = np.log2(np.abs(err[:, :, :-1] / err[:, :, 1:]))
    order_self = np.full_like(C, np.nan)
    order_self[:, :, :-2] = np.log2(np.abs(change[:, :, :-2] / change[:, :, 1:-1]))
    pz_err = np.array([[paper("exact", pz_M, n, pz) / ref - 1.0 for n in N] for pz in nm.PZ_RULES])

    steps = np.asarray(accurate_steps, dtype=int)
    pairs = [nm.accurate_resolutions(levels=int(s), order=int(s)) for s in steps]
    acc = np.array([nm.compliance_from_operator(nm.accurate_operator(**base), ratios, nu1, 1.0, h0=h0, d=d, a=1.0)
                    for base, _ in pairs])
    chk = np.array([nm.compliance_from_operator(nm.accurate_operator(**check), ratios, nu1, 1.0, h0=h0, d=d, a=1.0)
                    for _, check in pairs])
    sizes = np.array([nm.accurate_operator(**base).size for base, _ in pairs])

    pk, pn = ("kernel", "M", "N", "ratio"), ("pz_rule", "N", "ratio")
    data = {
        "C_reference": ("ratio", ref, {**C_UNITS, "long_name": "accurate reference compliance"}),
        "C_paper": (pk, C, {**C_UNITS, "long_name": "Appendix A scheme compliance"}),
        "rel_error_paper": (pk, err, {**ONE, "long_name": "Appendix A scheme C/C_reference - 1"}),
        "rel_change_paper": (pk, change, {**ONE, "long_name": "C(N)/C(2N) - 1 of the Appendix A scheme"}),
        "order_vs_reference": (pk, order_ref,
                               {**ONE, "long_name": "observed order log2|e_N/e_2N| against the reference"}),
        "order_self": (pk, order_self, {**ONE, "long_name": "observed order from successive changes"}),
        "rel_error_pz_rule": (pn, pz_err,
                              {**ONE, "long_name": f"C/C_reference - 1, exact kernel, M = {int(pz_M)}, by P_z rule"}),
        "rel_error_accurate": (("step", "ratio"), acc / ref - 1.0,
                               {**ONE, "long_name": "accurate C at levels = order = step, C/C_reference - 1"}),
        "error_estimate_accurate": (("step", "ratio"), np.abs(acc / chk - 1.0),
                                    {**ONE, "long_name": "|C(step)/C(step + 4) - 1|"}),
        "unknowns_accurate": ("step", sizes, {**ONE, "long_name": "number of unknowns of the accurate method"}),
        "unknowns_paper": ("N", N + 1, {**ONE, "long_name": "number of unknowns of the Appendix A scheme"}),
    }
    coords = _coords(
        kernel=(kernels, "ring kernel of the Appendix A scheme (approx: I_a of (A4))"),
        M=(Ms, "Gauss rule of 2M points per interval"),
        N=(N, "number of uniform intervals"),
        ratio=(ratios, "modulus ratio E1/E2"),
        pz_rule=(list(nm.PZ_RULES), "rule for P_z, (A12)"),
        step=(steps, "accurate method levels = order"),
    )
    attrs = {"title": "Convergence of the normal solvers", "d": float(d), "h0_over_a": h0,
             "nu1": float(nu1), "reference_resolution": json.dumps(reference, sort_keys=True)}
    return xr.Dataset(data, coords=coords, attrs=attrs)
