r"""Chebyshev interpolation on tensor grids (the tables of :mod:`bindercontact.fastlaw.interpolated`).

On ``[-1, 1]`` the ``n`` Chebyshev points of the first kind are
``x_k = cos(pi (k + 1/2)/n)``, ``k = 0..n-1`` (descending, interior: the ends of a
range are never sampled, so a table may span ``d`` up to 1 or ``nu1`` up to 0.5,
where the solvers refuse to go). The interpolant through values ``f_k`` is
``p(x) = sum_j c_j T_j(x)`` with

.. math:: c_j = \frac{2}{n}\sum_{k=0}^{n-1} f_k \cos\frac{\pi j (k + 1/2)}{n},

and ``c_0`` halved (a discrete cosine transform of type II). For a function analytic
inside the Bernstein ellipse of parameter ``rho`` the coefficients fall like ``rho^-j``.
"""

from __future__ import annotations

import numpy as np


def points(n: int) -> np.ndarray:
    """The ``n`` Chebyshev points of the first kind on [-1, 1], descending (``n >= 1``)."""
    return np.cos(np.pi * (np.arange(n) + 0.5) / n)


def to_interval(x, lo, hi) -> np.ndarray:
    """Map ``x`` in [-1, 1] to [lo, hi] (``x = -1`` -> ``lo``)."""
    return lo + 0.5 * (hi - lo) * (np.asarray(x, dtype=float) + 1.0)


def from_interval(t, lo, hi) -> np.ndarray:
    """Map ``t`` in [lo, hi] to [-1, 1]."""
    return (2.0 * np.asarray(t, dtype=float) - (lo + hi)) / (hi - lo)


def transform_matrix(n: int) -> np.ndarray:
    """The (n, n) matrix taking values at the n points to Chebyshev coefficients."""
    j = np.arange(n)[:, None]
    k = np.arange(n)[None, :]
    M = (2.0 / n) * np.cos(np.pi * j * (k + 0.5) / n)
    M[0] *= 0.5
    return M


def coefficients(values: np.ndarray) -> np.ndarray:
    """Chebyshev coefficients of tensor-grid values at the points, every axis transformed."""
    c = np.asarray(values, dtype=float)
    for axis in range(c.ndim):
        c = np.moveaxis(np.tensordot(transform_matrix(c.shape[axis]), c, axes=(1, axis)), 0, axis)
    return c


def basis(n: int, x: np.ndarray) -> np.ndarray:
    """Rows T_0(x) .. T_{n-1}(x) for points ``x`` (shape (m,)), as an (n, m) array."""
    x = np.asarray(x, dtype=float)
    T = np.empty((n,) + x.shape)
    T[0] = 1.0
    if n > 1:
        T[1] = x
    two_x = 2.0 * x
    for j in range(2, n):
        np.multiply(two_x, T[j - 1], out=T[j])
        T[j] -= T[j - 2]
    return T
