"""The kernel stage: the ring integral I(k) against the paper's approximation I_a(k) (Fig. A1).

Builds the k-grid dataset (dense toward k = 1, where I diverges logarithmically),
and judges the claims of (A1)–(A4) for both the transcribed and the intended J1.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import kernels
from bindercontact.replication import claims


def k_grid(n_linear: int, n_log: int, min_gap: float) -> tuple[np.ndarray, np.ndarray]:
    """k on [0, 1): ``n_linear`` uniform points on [0, 0.9] joined to ``n_log`` points
    with 1 - k log-spaced from 0.1 down to ``min_gap``. Returns (k, 1 - k) with the
    complement exact (not formed from the rounded k)."""
    omk = np.concatenate([1.0 - np.linspace(0.0, 0.9, n_linear, endpoint=False),
                          np.logspace(-1.0, np.log10(min_gap), n_log)])
    return 1.0 - omk, omk


def kernel_dataset(n_linear: int, n_log: int, min_gap: float) -> xr.Dataset:
    """I, I_a (intended and transcribed), Z J and J on the k-grid, with relative errors."""
    k, omk = k_grid(n_linear, n_log, min_gap)
    forms = list(kernels.J1_FORMS)
    I = kernels.ring_integral(k, one_minus_k=omk)  # noqa: E741 (the paper's ring integral I(k), eq. 8)
    Ia = np.stack([kernels.ring_integral_approx(k, f, one_minus_k=omk) for f in forms])
    Jv = np.stack([kernels.J(k, f, one_minus_k=omk) for f in forms])
    one = {"units": "1"}
    return xr.Dataset(
        {
            "I": ("k", I, {**one, "long_name": "ring integral I(k), eq. (8), exact"}),
            "I_a": (("form", "k"), Ia, {**one, "long_name": "approximation I_a(k), eq. (A4)"}),
            "J": (("form", "k"), Jv, {**one, "long_name": "upper bound J(k) of (A1)"}),
            "ZJ": (("form", "k"), kernels.Z * Jv, {**one, "long_name": "lower bound Z J(k) of (A1)"}),
            "rel_err_I_a": (("form", "k"), Ia / I - 1.0,
                            {**one, "long_name": "relative error I_a/I - 1"}),
            "one_minus_k": ("k", omk, {**one, "long_name": "complementary modulus 1 - k (exact)"}),
        },
        coords={
            "k": ("k", k, {**one, "long_name": "ring modulus k = 2 r rho/(r^2 + rho^2)"}),
            "form": ("form", forms, {**one, "long_name": "form of J1 in (A3)"}),
        },
        attrs={"title": "I(k) versus I_a(k) (Fig. A1)", "Z": kernels.Z},
    )


def judge_kernel_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """Verdicts on (A1), (A2), (A4) and Fig. A1 from the kernel dataset."""
    evidence = str(evidence)
    I = ds["I"]  # noqa: E741 (the paper's ring integral I(k), eq. 8)
    interior = ds["k"] > 0
    lower_gap = ((I - ds["ZJ"]) / I).where(interior)
    upper_gap = ((ds["J"] - I) / I)
    err = abs(ds["rel_err_I_a"])
    tr, it = {"form": "transcribed"}, {"form": "intended"}

    def holds_both(f):
        return bool((lower_gap.sel(f) > 0).sum() == interior.sum()) and bool((upper_gap.sel(f) > 0).all())

    at0 = float(abs(ds["rel_err_I_a"].sel(it).isel(k=0)))
    end_tr = float(ds["rel_err_I_a"].sel(tr).isel(k=-1))
    end_it = float(ds["rel_err_I_a"].sel(it).isel(k=-1))
    kmax = float(err.sel(it).idxmax("k"))
    gap_end = float(ds["one_minus_k"].isel(k=-1))
    Z = float(ds.attrs["Z"])
    z_paper = float(claims.definition("A2-Z")["paper_value"])
    z_rel = Z / z_paper - 1.0
    ends = {name: claims.criterion("A4-endpoints", name) for name in ("at_zero_max", "transcribed_min", "intended_max")}
    return [
        claims.judge(
            "A1-bounds",
            {"transcribed_min_lower_gap": float(lower_gap.sel(tr).min()),
             "intended_min_lower_gap": float(lower_gap.sel(it).min()),
             "intended_min_upper_gap": float(upper_gap.sel(it).min())},
            "erratum" if (holds_both(it) and not holds_both(tr)) else claims.holds(holds_both(tr)),
            evidence,
            f"min (I - ZJ)/I on (0, 1 - {gap_end:.0e}]: transcribed J1 {float(lower_gap.sel(tr).min()):.3g}, "
            f"intended J1 {float(lower_gap.sel(it).min()):.3g}; min (J - I)/I, intended J1: "
            f"{float(upper_gap.sel(it).min()):.3g}.",
        ),
        claims.judge(
            "A2-Z", Z, claims.agrees(Z, z_paper, claims.criterion("A2-Z", "rel_tol")), evidence,
            f"Z = pi/(4 asinh 1) = {Z:.10f}; relative difference from {z_paper:g} is {z_rel:.2g}.",
        ),
        claims.judge(
            "A4-endpoints",
            {"I_a/I-1 at k=0": at0, "transcribed at 1-k=%g" % gap_end: end_tr,
             "intended at 1-k=%g" % gap_end: end_it},
            "erratum" if (abs(end_tr) > ends["transcribed_min"] and abs(end_it) < ends["intended_max"]
                          and at0 < ends["at_zero_max"]) else "not reproduced",
            evidence,
            f"|I_a/I - 1| at k = 0: {at0:.1g}; I_a/I - 1 at 1 - k = {gap_end:.0e}: transcribed {end_tr:.4f}, "
            f"intended {end_it:.4f}.",
        ),
        claims.judge(
            "FigA1-approximation", float(err.sel(it).max()),
            claims.holds(float(err.sel(it).max()) <= claims.criterion("FigA1-approximation", "max_rel_err")),
            evidence,
            f"max |I_a/I - 1| = {float(err.sel(it).max()):.4f} at k = {kmax:.3f} (intended form); "
            f"the transcribed form reaches {float(err.sel(tr).max()):.3f}.",
        ),
    ]
