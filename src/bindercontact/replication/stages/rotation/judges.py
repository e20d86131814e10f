"""Verdicts on the rotation stage's twisting claims, read from the twisting dataset (no solver is called here)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact.replication import claims


def _listing(values: dict) -> str:
    """``key: value`` pairs for a verdict's detail text."""
    return ", ".join(f"{k}: {v:.3g}" for k, v in values.items())


def _span(ds: xr.Dataset, name: str) -> str:
    """The range of one of the box's axes, ``lo-hi``."""
    return f"{float(ds[name].min()):g}-{float(ds[name].max()):g}"


def observed_orders(h0, error) -> dict:
    """The observed order ln(e_k+1/e_k)/ln(h_k+1/h_k) of |error| in h0/a between successive
    binder thicknesses (``h0`` ascending), keyed ``h0/a=<h_k> to <h_k+1>``."""
    h, e = np.asarray(h0, float), np.abs(np.asarray(error, float))
    orders = np.log(e[1:] / e[:-1]) / np.log(h[1:] / h[:-1])
    return {f"h0/a={a:g} to {b:g}": float(p) for a, b, p in zip(h[:-1], h[1:], orders)}


def successive_change_ratios(C_coarse_to_fine) -> tuple[np.ndarray, np.ndarray]:
    """The changes C_k+1 - C_k from each mesh to the next finer, and the ratios of successive
    changes (C_k+1 - C_k)/(C_k+2 - C_k+1): >= 2 when the changes fall at least twofold."""
    steps = np.diff(np.asarray(C_coarse_to_fine, float))
    return steps, steps[:-1] / steps[1:]


def _judge_reissner_sagoci(ds: xr.Dataset, evidence) -> dict:
    """twist-fem-reissner-sagoci: the stiff binder's FEM against 3/(16 G1 a^3) + 2 h0/(pi G2 a^4 Y(d))."""
    cid = "twist-fem-reissner-sagoci"
    dev = float(ds.C_stiff_fem / ds.C_stiff_limit) - 1.0
    est = float(ds.C_stiff_fem_error)
    factor = claims.criterion(cid, "estimate_factor")
    share = float(ds.C_stiff_binder / ds.C_stiff_limit)
    ratio = float(ds.attrs["stiff_stiffness_ratio"])
    return claims.judge(
        cid, {"FEM/limit - 1": dev, "FEM error estimate": est, "binder term/limit": share, "G2/G1": 1.0 / ratio},
        claims.holds(abs(dev) <= factor * est), evidence,
        f"FEM at G2/G1 = {1.0 / ratio:g}, h0/a = {float(ds.attrs['stiff_h0_over_a']):g}, "
        f"d = {float(ds.attrs['stiff_d']):g}: {dev:+.2e} relative to 3/(16 G1 a^3) + 2 h0/(pi G2 a^4) "
        f"(the binder's term is {share:.1e} of it), approached from {'below' if dev < 0 else 'above'}; "
        f"the FEM's two-mesh estimate {est:.1e}, tolerance {factor:g} x estimate = {factor * est:.1e}.",
    )


def _judge_thin_layer(ds: xr.Dataset, evidence) -> dict:
    """twist-fem-thin-layer: the rigid particle, flat layer exact, curved layer's error ~ (h0/a)^2."""
    cid = "twist-fem-thin-layer"
    flat = ds.C_rigid_fem.sel(d_rigid=0.0) / ds.C_rigid_closed_form.sel(d_rigid=0.0) - 1.0
    flat_dev = float(np.abs(flat).max())
    curved_d = float(ds.d_rigid.max())
    curved = ds.C_rigid_closed_form.sel(d_rigid=curved_d) / ds.C_rigid_fem.sel(d_rigid=curved_d) - 1.0
    h = ds.h0_rigid.values
    orders = observed_orders(h, curved.values)
    lo, hi = claims.criterion(cid, "min_order"), claims.criterion(cid, "max_order")
    max_dev = claims.criterion(cid, "flat_max_dev")
    ok = flat_dev <= max_dev and all(lo <= p <= hi for p in orders.values())
    errors = {f"h0/a={x:g}": float(e) for x, e in zip(h, curved.values)}
    return claims.judge(
        cid, {"observed order": orders, "max |FEM/C1t - 1|, d = 0": flat_dev,
              f"C1t/FEM - 1, d = {curved_d:g}": errors,
              "max FEM error estimate": float(ds.C_rigid_fem_error.max())},
        claims.holds(ok), evidence,
        f"rigid particle: the flat layer's FEM equals 2 h0/(pi G2 a^4) to {flat_dev:.1e} (tolerance {max_dev:g}) "
        f"at h0/a = {', '.join(f'{x:g}' for x in h)}; at d = {curved_d:g} the closed form C1t is off by "
        f"{_listing(errors)}; its observed order in h0/a, {_listing(orders)} (allowed {lo:g} to {hi:g}).",
    )


def _judge_convergence(ds: xr.Dataset, evidence) -> dict:
    """twist-fem-convergence: successive changes fall at least twofold per refinement, from below."""
    cid = "twist-fem-convergence"
    order = ds.sortby("grading", ascending=False)  # coarse to fine
    gradings = order.grading.values
    steps, ratios = successive_change_ratios(order.C_convergence.values)
    from_below = bool(np.all(steps > 0))
    min_ratio = claims.criterion(cid, "min_ratio")
    ok = from_below and bool(np.all(ratios >= min_ratio))
    joint = {label: float(ds.attrs[f"convergence_{k}"])
             for k, label in (("h0_over_a", "h0/a"), ("d", "d"), ("stiffness_ratio", "G1/G2"))}
    return claims.judge(
        cid, {"ratio of successive changes": [float(r) for r in ratios],
              "relative changes": [float(s) for s in steps / order.C_convergence.values[-1]],
              "error estimate by grading": {f"{g:g}": float(e) for g, e in zip(gradings,
                                                                                 order.C_convergence_error.values)},
              "from below": from_below},
        claims.holds(ok), evidence,
        f"one joint ({_listing(joint)}) at gradings {', '.join(f'{g:g}' for g in gradings)}: the compliance "
        f"{'rises' if from_below else 'does not rise'} with each refinement (the discrete joint is stiffer), "
        f"by {', '.join(f'{s:.2e}' for s in steps / order.C_convergence.values[-1])} relative; successive "
        f"changes fall {', '.join(f'{r:.2f}' for r in ratios)}-fold (required >= {min_ratio:g}).",
    )


def _worst(err: xr.DataArray) -> dict:
    """The box's joint (h0/a, d, G1/G2) of the largest |error|."""
    idx = np.unravel_index(int(np.argmax(np.abs(err.values))), err.shape)
    return {name: float(err[name].values[i]) for name, i in zip(err.dims, idx)}


def _judge_closed_form(ds: xr.Dataset, evidence, cid: str) -> dict:
    """twist-closed-form-*pct: C1t + C2t within the claim's tolerance of the FEM (its estimate
    added) at every joint of the box."""
    tol = claims.criterion(cid, "tolerance")
    err = ds.rel_error
    ok = np.abs(err) + ds.C_fem_error <= tol
    worst_at = _worst(err)
    worst = float(np.abs(err).max())
    by_h0 = {f"h0/a={float(h):g}": float(np.abs(err.sel(h0=h)).max()) for h in ds.h0.values}
    share = float(ok.mean())
    binder_share = float(ds.binder_share.sel(h0=worst_at["h0"], d=worst_at["d"],
                                             stiffness_ratio=worst_at["stiffness_ratio"]))
    pct = f"{100 * tol:g} %"
    return claims.judge(
        cid, {"max |error|": worst, "at": {"h0/a": worst_at["h0"], "d": worst_at["d"],
                                           "G1/G2": worst_at["stiffness_ratio"], "C1t/(C1t + C2t)": binder_share},
              "min error": float(err.min()), "max error": float(err.max()), "max |error| by h0/a": by_h0,
              f"share of box within {pct}": share, "max FEM error estimate": float(ds.C_fem_error.max())},
        claims.holds(bool(ok.all())), evidence,
        f"C1t + C2t against the FEM at {err.size} joints (h0/a {_span(ds, 'h0')}, d {_span(ds, 'd')}, "
        f"G1/G2 {_span(ds, 'stiffness_ratio')}): (C1t + C2t)/FEM - 1 from {float(err.min()):+.1%} to "
        f"{float(err.max()):+.1%}; the largest |error|, {worst:.1%}, at h0/a = {worst_at['h0']:g}, "
        f"d = {worst_at['d']:g}, G1/G2 = {worst_at['stiffness_ratio']:g} (the binder's share C1t/(C1t + C2t) "
        f"{binder_share:.2f}); largest |error| by h0/a: "
        + ", ".join(f"{k}: {v:.1%}" for k, v in by_h0.items())
        + f"; {share:.0%} of the joints within {pct} (FEM's estimate added, at most "
        f"{float(ds.C_fem_error.max()):.1e}).",
    )


def judge_twisting_claims(ds: xr.Dataset, evidence) -> list[dict]:
    """Verdicts on the torsion FEM (its exact limits, its convergence) and on the closed-form
    twisting law C1t + C2t against it.

    ``ds``: :func:`~bindercontact.replication.stages.rotation.twisting.twisting_dataset`'s
    output; ``evidence``: the file it was read from. Reads the dataset only.
    """
    evidence = str(evidence)
    return [
        _judge_reissner_sagoci(ds, evidence),
        _judge_thin_layer(ds, evidence),
        _judge_convergence(ds, evidence),
        _judge_closed_form(ds, evidence, "twist-closed-form-1pct"),
        _judge_closed_form(ds, evidence, "twist-closed-form-5pct"),
    ]
