r"""Continuous piecewise polynomials on the bond radius, for :mod:`bindercontact.layer.normal`.

Every field of the layer model is a function of ``x = r/a`` on ``[0, 1]``,
represented by its values at the Gauss–Lobatto–Legendre (GLL) nodes of panels
graded geometrically toward the rim ``x = 1``: ``coarse`` equal panels on
``[0, 1 - rim]``, then ``levels`` panels with edges ``1 - rim ratio^k``,
``k = 0..levels - 1``, and 1 (the last, at the rim, of length
``rim ratio^(levels - 1)``). On each panel the
field is the Lagrange interpolant of degree ``order`` through the panel's
``order + 1`` GLL nodes; neighbouring panels share their end node, so the field is
continuous (C0), as the energy's first radial derivatives require. Geometric
grading resolves the binder's edge layer (width of order h0) and the traction's
singularity at the rim with exponential convergence in the number of levels.

Integrals over ``x`` use ``quad`` Gauss–Legendre points per panel; the basis values
and derivatives at these points are returned panel by panel (``values[p, q, j]``:
basis function ``j`` of panel ``p`` at its point ``q``), with the global node of
each local function in ``nodes[p, j]``. Dimensionless (a = 1).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from bindercontact._checks import frozen, in_range, integer
from bindercontact.quadrature import gauss_legendre


@lru_cache(maxsize=16)
def gll_nodes(order: int) -> np.ndarray:
    """The ``order + 1`` Gauss–Lobatto–Legendre nodes on [0, 1], ascending."""
    inner = np.polynomial.legendre.Legendre.basis(order).deriv().roots()
    (nodes,) = frozen(0.5 * (np.concatenate([[-1.0], np.sort(inner.real), [1.0]]) + 1.0))
    return nodes


def lagrange(order: int, t) -> tuple[np.ndarray, np.ndarray]:
    """Values and t-derivatives of the GLL Lagrange basis of degree ``order`` at ``t`` in [0, 1].

    Shapes ``t.shape + (order + 1,)``. Computed from the Legendre–Vandermonde matrix
    of the nodes (well conditioned for the degrees used here, <= 12).
    """
    nodes = gll_nodes(order)
    t = np.asarray(t, dtype=float)
    V = np.polynomial.legendre.legvander(2.0 * nodes - 1.0, order)
    inv = np.linalg.inv(V)  # column j: Legendre coefficients of basis function j
    P = np.polynomial.legendre.legvander(2.0 * t - 1.0, order)
    dP = np.stack([np.polynomial.legendre.legval(2.0 * t - 1.0, np.polynomial.legendre.legder(np.eye(order + 1)[i]))
                   for i in range(order + 1)], axis=-1) * 2.0
    return P @ inv, dP @ inv


@dataclass(frozen=True, eq=False)
class PanelBasis:
    """The C0 basis and its quadrature on graded panels (see the module docstring).

    ``edges`` panel edges in x; ``order`` polynomial degree; ``size`` number of
    global nodes (``n_panels * order + 1``); ``node_x`` their positions;
    ``x[p, q]``, ``w[p, q]`` quadrature points and weights; ``values``,
    ``slopes`` basis values and x-derivatives at them, ``(P, Q, order + 1)``;
    ``nodes[p, j]`` the global node of local function j of panel p.
    """

    edges: np.ndarray
    order: int
    node_x: np.ndarray
    x: np.ndarray
    w: np.ndarray
    values: np.ndarray
    slopes: np.ndarray
    nodes: np.ndarray

    @property
    def size(self) -> int:
        return self.node_x.size

    def dense(self, which: str = "values") -> np.ndarray:
        """The (all quadrature points, all nodes) matrix of basis values or slopes."""
        local = self.values if which == "values" else self.slopes
        P, Q, J = local.shape
        out = np.zeros((P * Q, self.size))
        rows = np.arange(P * Q).reshape(P, Q)
        for j in range(J):
            out[rows, self.nodes[:, j][:, None]] += local[:, :, j]
        return out

    def evaluate(self, coefficients, x) -> np.ndarray:
        """The field with nodal ``coefficients`` at points ``x`` in [0, 1]."""
        x = np.asarray(x, dtype=float)
        p = np.clip(np.searchsorted(self.edges, x, side="right") - 1, 0, self.edges.size - 2)
        lo, hi = self.edges[p], self.edges[p + 1]
        phi, _ = lagrange(self.order, (x - lo) / (hi - lo))
        return np.einsum("...j,...j->...", phi, np.asarray(coefficients, float)[self.nodes[p]])


def panel_edges(levels: int, ratio: float, rim: float, coarse: int) -> np.ndarray:
    """Ascending panel edges on [0, 1]: ``coarse`` equal panels on [0, 1 - rim], then
    ``levels`` panels graded by ``ratio`` toward x = 1."""
    levels, coarse = integer("levels", levels, 1, 60), integer("coarse", coarse, 1, 60)
    ratio = float(in_range("ratio", ratio, 0.0, 1.0, lo_open=True))
    rim = float(in_range("rim", rim, 0.0, 1.0, lo_open=True))
    inner = (1.0 - rim) * np.arange(coarse + 1) / coarse
    graded = 1.0 - rim * ratio ** np.arange(1, levels)
    return np.concatenate([inner, graded, [1.0]])


@lru_cache(maxsize=32)
def panel_basis(levels: int, ratio: float, rim: float, coarse: int, order: int, quad: int) -> PanelBasis:
    """The cached :class:`PanelBasis` of :func:`panel_edges` with degree ``order`` and
    ``quad`` Gauss points per panel."""
    order, quad = integer("order", order, 1, 12), integer("quad", quad, 1, 64)
    edges = panel_edges(levels, ratio, rim, coarse)
    lo, length = edges[:-1], np.diff(edges)
    u, wu = gauss_legendre(quad)
    x = lo[:, None] + length[:, None] * u[None, :]
    w = length[:, None] * wu[None, :]
    phi, dphi = lagrange(order, u)
    P = length.size
    values = np.broadcast_to(phi, (P, quad, order + 1)).copy()
    slopes = dphi[None, :, :] / length[:, None, None]
    nodes = np.arange(P)[:, None] * order + np.arange(order + 1)[None, :]
    node_x = np.concatenate([lo[:, None] + length[:, None] * gll_nodes(order)[None, :-1], [[1.0]]], axis=None)
    frozen(edges, node_x, x, w, values, slopes, nodes)
    return PanelBasis(edges, order, node_x, x, w, values, slopes, nodes)
