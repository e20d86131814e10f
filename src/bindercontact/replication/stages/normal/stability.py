"""Stability of the normal solvers at extreme scenes: E1/E2 over many decades, d -> 1, thin binders."""

from __future__ import annotations

import json

import numpy as np
import xarray as xr
from scipy.special import ellipe

from bindercontact.reduced import normal as nm
from bindercontact.replication.stages.normal.common import C_UNITS, ONE, quiet, reference_compliance
from bindercontact.replication.sweeps import coords as _coords
from bindercontact.replication.sweeps import ratio_grid


def stability_dataset(stiffness_ratio, h0_over_a, d, nu1: float, paper_N: int, paper_M: int, gauss_N, gauss_M,
                      coarse_resolution: dict, reference: dict) -> xr.Dataset:
    """Extreme scenes: E1/E2 over ``stiffness_ratio``, thin binders ``h0_over_a``, ``d`` up to 1.

    Per point: the binder parameter eps and the number eps N of uniform intervals
    across the edge layer (below ~1 the uniform scheme is pre-asymptotic); relative
    errors of the Appendix A scheme (both kernels, ``paper_N``, ``paper_M``) and of the
    accurate method (default resolution, with its estimate and flag) against the
    reference (accurate discretization at ``reference``); the flag of a deliberately
    coarse accurate resolution ``coarse_resolution``; 1-norm condition numbers.
    Separately, what Gauss rules (``gauss_N`` intervals, 2 ``gauss_M`` points each) do
    with the log singularity at a node: the error of the discrete operator on p = 1
    against 4 E(x) (exact). Units a = 1, E2 = 1.
    """
    ratios = ratio_grid(stiffness_ratio)
    h0s = np.asarray(h0_over_a, dtype=float)
    ds_ = np.asarray(d, dtype=float)
    coarse = dict(coarse_resolution)
    shape = (h0s.size, ds_.size, ratios.size)
    H, D, R = np.meshgrid(h0s, ds_, ratios, indexing="ij")
    eps = nm.binder_parameter(R, nu1, 1.0, H, a=1.0)
    ref = reference_compliance(R, nu1, H, D, reference)
    methods = ["paper", "paper-exact-kernel"]
    errs = np.stack([nm.compliance(R, nu1, 1.0, h0=H, d=D, method=m, N=paper_N, M=paper_M, a=1.0) / ref - 1.0
                     for m in methods])
    with quiet():
        C_acc, est, conv = nm.compliance_with_error(R, nu1, 1.0, h0=H, d=D, a=1.0)
        C_c, est_c, conv_c = nm.compliance_with_error(R, nu1, 1.0, h0=H, d=D, **coarse, a=1.0)
    op_acc = nm.accurate_operator(**nm.accurate_resolutions()[1])
    op_pap = nm.paper_operator(paper_N, paper_M, "exact")
    cond = np.empty((2,) + shape)
    for idx in np.ndindex(shape):
        cond[(0,) + idx] = nm.condition_number(nm.system_matrix(op_acc, eps[idx], D[idx]))
        cond[(1,) + idx] = nm.condition_number(nm.system_matrix(op_pap, eps[idx], D[idx]))

    gN, gM = np.asarray(gauss_N, dtype=int), np.asarray(gauss_M, dtype=int)
    ident = np.array([[_identity_error(nm.paper_operator(int(n), int(m), "exact")) for n in gN] for m in gM])
    acc_ident = _identity_error(op_acc)

    dims = ("h0", "d", "ratio")
    data = {
        "eps": (dims, eps, {**ONE, "long_name": "binder parameter eps = pi h0 E1/((1 - nu1^2) a E2)"}),
        "layer_cells": (dims, eps * paper_N, {**ONE, "long_name": "uniform intervals across the edge layer, eps N"}),
        "C_reference": (dims, ref, {**C_UNITS, "long_name": "accurate reference compliance"}),
        "rel_error_paper": (("scheme",) + dims, errs, {**ONE, "long_name": "Appendix A scheme C/C_reference - 1"}),
        "rel_error_accurate": (dims, C_acc / ref - 1.0, {**ONE, "long_name": "accurate (default) C/C_reference - 1"}),
        "error_estimate_accurate": (dims, est, {**ONE, "long_name": "accurate (default) error estimate"}),
        "converged_accurate": (dims, conv, {**ONE, "long_name": "accurate (default) met tol"}),
        "rel_error_coarse": (dims, C_c / ref - 1.0, {**ONE, "long_name": "accurate (coarse) C/C_reference - 1"}),
        "error_estimate_coarse": (dims, est_c, {**ONE, "long_name": "accurate (coarse) error estimate"}),
        "converged_coarse": (dims, conv_c, {**ONE, "long_name": "accurate (coarse) met tol (flag)"}),
        "condition_number": (("system",) + dims, cond,
                             {**ONE, "long_name": "1-norm condition number (LAPACK estimate)"}),
        "gauss_identity_error": (("gauss_M", "gauss_N"), ident,
                                 {**ONE, "long_name": "max |(L 1)_i/(4 E(x_i)) - 1|, Appendix A rule, exact I"}),
        "accurate_identity_error": ((), acc_ident,
                                    {**ONE, "long_name": "max_i |(W 1)_i/(4 E(x_i)) - 1|, accurate product rule"}),
    }
    coords = _coords(
        h0=(h0s, "binder thickness h0/a"),
        d=(ds_, "shape parameter d of eq. (1)"),
        ratio=(ratios, "modulus ratio E1/E2"),
        scheme=(methods, "Appendix A scheme (paper: I_a, paper-exact-kernel: exact I)"),
        system=(["accurate", "paper-exact-kernel"], "system matrix (accurate: check resolution)"),
        gauss_M=(gM, "Gauss rule of 2M points per interval"),
        gauss_N=(gN, "number of uniform intervals"),
    )
    attrs = {"title": "Stability of the normal solvers", "nu1": float(nu1), "paper_N": int(paper_N),
             "paper_M": int(paper_M), "coarse_resolution": json.dumps(coarse, sort_keys=True),
             "tol": nm.DEFAULT_TOL}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _identity_error(op: nm.DiscreteOperator) -> float:
    """max_i |(W 1)_i/(4 E(x_i)) - 1|: the operator on p = 1 against its exact image 4 E(x)."""
    return float(np.max(np.abs(op.matrix.sum(axis=1) / (4.0 * ellipe(op.x**2)) - 1.0)))
