r"""Quadrature and interpolation for log-singular and edge-singular integrands.

The normal-compliance operator (7) integrates a density against the ring kernel
``I(k)/sqrt(r^2 + rho^2)``, which is logarithmically singular at ``rho = r``, and
the density itself has an inverse-square-root edge at ``r = a`` in the rigid-punch
limit. These tools meet such integrands:

* :func:`gauss_legendre` — the n-point Gauss–Legendre rule on ``[0, 1]``.
* :func:`graded_rule` — Gauss–Legendre rules on panels that shrink by a constant
  ratio ``sigma`` toward the singular end of ``(0, length)``. For integrands
  analytic on each panel with a logarithmic or algebraic endpoint singularity this
  converges exponentially in the number of levels (Schwab's hp-quadrature), which
  is what lets the closed-form stage reach ~1e-15 with a few hundred points.
* :func:`sqrt_edge_panels` — panel edges in the edge variable ``s = sqrt(1 - x)``
  (``x = r/a``), graded geometrically toward ``s = 0`` (the rim ``r = a``). In ``s``
  the punch density ``(1 - x^2)^(-1/2)`` becomes ``s^(-1) (2 - s^2)^(-1/2)``: a pole
  that one factor ``s`` absorbs, leaving a function analytic on every panel.
* :func:`log_graded_rule` — a composite Gauss–Legendre rule on ``[0, 1]`` graded
  geometrically toward ``u = 0``, whose innermost interval is treated by the
  substitution ``u = u_min v^q``. It integrates ``f(u) = A(u) + B(u) ln(u + D)``
  (``A``, ``B`` analytic, ``D >= 0``) to near machine precision whatever ``D``: each
  subinterval lies at least ``ratio/(1 - ratio)`` of its own length from the
  singular point. Product-integration weights ``∫ K(u) l_j(u) du`` of a log-singular
  kernel against Lagrange basis functions are built from it.
* :func:`tanh_sinh` — the tanh-sinh (double-exponential) rule on ``(0, 1)``,
  clustered at both ends, with the complements ``1 - u`` formed exactly: for
  integrands with logarithmic or inverse-square-root singularities at either end.
* :func:`lagrange_matrix` — barycentric Lagrange interpolation from a panel's Gauss
  nodes, exact at the nodes.

All rules are dimensionless (``graded_rule`` in the unit of ``length``), returned as
read-only arrays and cached.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from bindercontact._checks import frozen, in_range, integer


@lru_cache(maxsize=64)
def gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    """n-point Gauss–Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w


@lru_cache(maxsize=64)
def graded_rule(length: float, levels: int, n: int, sigma: float = 0.25):
    """Nodes t in (0, length) and weights, panels graded geometrically toward t = 0.

    Panel edges: 0, length*sigma**levels, ..., length*sigma, length, each panel with
    an ``n``-point Gauss–Legendre rule. Returns the distances ``t`` from the singular
    end (exact, not formed as differences) and the weights, as read-only arrays.
    """
    levels, n = integer("levels", levels, 1, 200), integer("n", n, 1, 200)
    edges = np.concatenate([[0.0], length * sigma ** np.arange(levels, -1, -1)])
    x, w = gauss_legendre(n)
    h = np.diff(edges)
    t = (edges[:-1, None] + h[:, None] * x[None, :]).ravel()
    wt = (h[:, None] * w[None, :]).ravel()
    return frozen(t, wt)


@lru_cache(maxsize=8)
def tanh_sinh(step: float, reach: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""Tanh-sinh nodes u in (0, 1), their complements 1 - u and weights.

    ``u = 1/(1 + e^{-pi sinh t})`` for ``t = -reach, -reach + step, ..., reach``, so
    ``1 - u = e/(1 + e)`` with ``e = e^{-pi sinh t}`` is exact near ``u = 1``; weights
    ``step pi cosh(t) e/(1 + e)^2``. The nodes cluster double-exponentially at both
    ends, where an integrable endpoint singularity then costs no extra points.
    """
    t = np.arange(-reach, reach + 0.5 * step, step)
    e = np.exp(-np.pi * np.sinh(t))
    return frozen(1.0 / (1.0 + e), e / (1.0 + e), step * np.pi * np.cosh(t) * e / (1.0 + e) ** 2)


@lru_cache(maxsize=32)
def log_graded_rule(n: int = 16, ratio: float = 0.3, depth: int = 16, power: int = 4):
    r"""Nodes ``u`` and weights ``w`` on (0, 1) for integrands log-singular at or near u = 0.

    Subintervals ``[ratio^(k+1), ratio^k]``, k = 0..depth-1, carry ``n``-point
    Gauss–Legendre rules; the innermost ``[0, ratio^depth]`` is mapped by
    ``u = ratio^depth v^power``, which turns ``ln u`` into ``v^(power-1) ln v`` (Gauss
    error ~ n^(-2 power)) on an interval of length ``ratio^depth``. Total
    ``n (depth + 1)`` points. With the defaults (256 + 16 points) the rule integrates
    ``ln(u + D)`` times polynomials of degree <= 20 to ~1e-16 absolute for every
    D >= 0 (tested in ``tests/test_quadrature.py``).
    """
    x, w = gauss_legendre(n)
    lo = ratio ** np.arange(1, depth + 1)
    length = ratio ** np.arange(depth) - lo
    u = (lo[:, None] + length[:, None] * x[None, :]).ravel()
    wu = (length[:, None] * w[None, :]).ravel()
    umin = ratio**depth
    u0 = umin * x**power
    w0 = umin * power * x ** (power - 1) * w
    order = np.argsort(np.concatenate([u0, u]))
    return frozen(np.concatenate([u0, u])[order], np.concatenate([w0, wu])[order])


def sqrt_edge_panels(levels: int, ratio: float = 0.5, coarse: int = 1) -> np.ndarray:
    """Ascending panel edges in s = sqrt(1 - r/a) on [0, 1], graded toward s = 0 (r = a).

    Edges: ``0, ratio^levels, ..., ratio``, then ``coarse`` equal panels on
    ``[ratio, 1]`` (the disk's interior, r/a in [0, 1 - ratio^2]). A panel in ``s``
    of edges ``ratio^(k+1), ratio^k`` is a panel in ``1 - r/a`` of ratio
    ``ratio^2``: halving in ``s`` quarters the distance to the rim.
    """
    levels, coarse = integer("levels", levels, 1), integer("coarse", coarse, 1)
    in_range("ratio", ratio, 0.0, 1.0, lo_open=True)
    graded = ratio ** np.arange(levels, 0, -1)
    interior = ratio + (1.0 - ratio) * np.arange(1, coarse + 1) / coarse
    return np.concatenate([[0.0], graded, interior])


@lru_cache(maxsize=64)
def barycentric_weights(n: int) -> np.ndarray:
    """Barycentric weights of the n Gauss–Legendre nodes on [0, 1] (scaled to max 1)."""
    x, _ = gauss_legendre(n)
    diff = x[:, None] - x[None, :]
    np.fill_diagonal(diff, 1.0)
    lw = -np.log(np.abs(diff)).sum(axis=1)
    sign = np.prod(np.sign(diff), axis=1)
    lam = sign * np.exp(lw - lw.max())
    (lam,) = frozen(lam)
    return lam


def lagrange_matrix(n: int, xi) -> np.ndarray:
    """Values ``l_j(xi)`` of the n Lagrange basis polynomials on the Gauss nodes of [0, 1].

    Shape ``xi.shape + (n,)``. Second barycentric formula; exact (0/1) where ``xi``
    coincides with a node.
    """
    nodes, _ = gauss_legendre(n)
    lam = barycentric_weights(n)
    xi = np.asarray(xi, dtype=float)[..., None]
    diff = xi - nodes
    hit = diff == 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        terms = lam / diff
        out = terms / terms.sum(axis=-1, keepdims=True)
    rows = hit.any(axis=-1)
    if rows.any():
        out[rows] = hit[rows].astype(float)
    return out
