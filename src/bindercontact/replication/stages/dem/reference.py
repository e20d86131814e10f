r"""A scene's reference law at every bridge, by Chebyshev interpolation over the bridges' geometry.

All bridges of a scene share the materials (E1, nu1, G2, nu2), so the reference law's
dimensionless compliances are smooth functions of the bridge's shape alone: of
x = ln(h0/a) and d for the binder films (C a G2, the edge-aware layer model), of
alpha = a/R for the cement at touching grains (C R G2, the sphere-gap solver). The
solver runs at the Chebyshev points of the box the bridges span (``counts`` per
variable; :mod:`bindercontact.chebyshev`), the logarithm of each compliance is
interpolated to every bridge, and ``n_check`` seeded bridges are solved directly: the
largest |C_interpolated/C_direct - 1| there, over every compliance, is the
interpolation's measured error (about 1e-11 at the default nodes, the solvers' own
rounding), kept in the dataset and added to each bridge's error estimate. The direct
solves also give the solver's cost per bridge. A solver that also returns its own error
estimates (after its ``n_compliances`` compliances) has them taken as their largest
value over the nodes and the checked bridges, for every bridge alike.

A variable the bridges do not vary (its span below 1e-12 of its size) gets one node.
"""

from __future__ import annotations

import time
from typing import Callable, NamedTuple

import numpy as np

from bindercontact import chebyshev
from bindercontact._checks import integer


class Interpolated(NamedTuple):
    """The reference law at every bridge: ``values`` (one array per compliance the solver
    returns, as the solver's), ``estimates`` (the largest of each error estimate the solver
    returns after them, over the nodes and the checked bridges), the interpolation's measured
    error ``error`` (dimensionless), the bridges solved directly (``checked``, indices) and
    the solver's wall time per bridge on them (``seconds_per_bridge``, s)."""

    values: tuple
    estimates: tuple
    error: float
    checked: np.ndarray
    seconds_per_bridge: float


def _axes(coords, counts) -> list[tuple[float, float, int]]:
    """(lo, hi, nodes) per variable: the span of the bridges, one node where it does not vary."""
    out = []
    for x, n in zip(coords, counts):
        lo, hi = float(np.min(x)), float(np.max(x))
        flat = hi - lo <= 1e-12 * max(1.0, abs(lo), abs(hi))
        out.append((lo, hi, 1 if flat else integer("counts", n, 2, 64)))
    return out


def _basis(x, lo, hi, n) -> np.ndarray:
    """T_0 .. T_{n-1} at x mapped from [lo, hi] to [-1, 1] (n, m); ones for a single node."""
    x = np.asarray(x, dtype=float)
    return np.ones((1, x.size)) if n == 1 else chebyshev.basis(n, chebyshev.from_interval(x, lo, hi))


def _evaluate(coefficients: np.ndarray, axes, coords) -> np.ndarray:
    """The tensor Chebyshev series ``coefficients`` at the points ``coords`` (one array per variable)."""
    bases = [_basis(x, lo, hi, n) for x, (lo, hi, n) in zip(coords, axes)]
    out = np.tensordot(bases[0], coefficients, axes=(0, 0))  # (points, the other variables' coefficients)
    for B in bases[1:]:
        out = np.einsum("pj...,jp->p...", out, B)
    return out


def interpolated_law(solve: Callable, coords, counts, n_check: int, seed: int,
                     n_compliances: int | None = None) -> Interpolated:
    """The compliances ``solve(*variables)`` (a tuple of positive arrays, the first
    ``n_compliances`` of them, all by default; error estimates after them) at every bridge of
    ``coords`` (one array per variable, bridges along it), interpolated from ``counts``
    Chebyshev nodes per variable and checked at ``n_check`` seeded bridges (module docstring)."""
    coords = [np.asarray(x, dtype=float).ravel() for x in coords]
    axes = _axes(coords, counts)
    nodes = [np.array([0.5 * (lo + hi)]) if n == 1 else chebyshev.to_interval(chebyshev.points(n), lo, hi)
             for lo, hi, n in axes]
    grid = [g.ravel() for g in np.meshgrid(*nodes, indexing="ij")]
    shape = tuple(n for _, _, n in axes)
    at_nodes = solve(*grid)
    n = len(at_nodes) if n_compliances is None else int(n_compliances)
    coefficients = [chebyshev.coefficients(np.log(v).reshape(shape)) for v in at_nodes[:n]]
    values = tuple(np.exp(_evaluate(c, axes, coords)) for c in coefficients)
    n_bridges = coords[0].size
    checked = np.sort(np.random.default_rng(int(seed)).choice(
        n_bridges, min(integer("n_check", n_check, 1), n_bridges), replace=False))
    t0 = time.perf_counter()
    direct = solve(*(x[checked] for x in coords))
    seconds = (time.perf_counter() - t0) / checked.size
    error = max(float(np.max(np.abs(v[checked] / w - 1.0))) for v, w in zip(values, direct[:n]))
    estimates = tuple(max(float(np.max(e)), float(np.max(f))) for e, f in zip(at_nodes[n:], direct[n:]))
    return Interpolated(values, estimates, error, checked, seconds)


class SceneReference(NamedTuple):
    """A scene's reference law at every bridge: the normal and tangential compliances (m/N),
    their error estimates (dimensionless, the interpolation's error included), the
    interpolation's measured error, the checked bridges and the direct solve's wall time per
    bridge (s)."""

    C_normal: np.ndarray
    C_tangential: np.ndarray
    error_normal: np.ndarray
    error_tangential: np.ndarray
    interpolation_error: float
    checked: np.ndarray
    seconds_per_bridge: float


def record_variables(reference: SceneReference, seconds: float, item: str) -> dict:
    """The Dataset variables that record how ``reference`` was obtained: its wall time ``seconds``
    (nodes, interpolation and checks), its measured interpolation error and which of the
    scene's ``item`` (bridge or bond) were solved directly."""
    one = {"units": "1"}
    return {
        "reference_seconds": ((), seconds, {"units": "s", "long_name": f"wall time of the reference law at every "
                                                                       f"{item} (nodes, interpolation, checks)"}),
        "reference_interpolation_error": ((), reference.interpolation_error,
                                          {**one, "long_name": f"largest |C_interpolated/C_direct - 1| of the "
                                                               f"reference law at the checked {item}s"}),
        "reference_checked": ("checked", reference.checked,
                              {**one, "long_name": f"{item}s where the reference law was also solved directly"}),
    }
