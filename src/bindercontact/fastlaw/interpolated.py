r"""The exact laws at closed-form cost: eq. (7) and the tangential vector model, interpolated.

What is tabulated
-----------------
Both laws are ``C = (C1 + C2) exp(F)`` with the paper's rigid-particle compliance
``C1`` ((20) or (21)) and rigid-binder compliance ``C2`` ((24) or (25)), and a
correction ``F >= 0`` (the paper's best estimate C1 + C2 is low) that depends on
dimensionless variables only
(:mod:`bindercontact.fastlaw.limits`):

* normal, eq. (7): ``F(eps, d)``, ``eps = pi h0 E1/((1 - nu1^2) a E2)``;
* tangential vector model (:mod:`bindercontact.reduced.tangential`):
  ``F(eps, d, gamma)``, ``eps = 2 G1 h0/((2 - nu1) G2 a)``, ``gamma = (nu1/(2 - nu1))^2``.

``E1`` is the particle's Young's modulus, ``E2`` the binder's constrained modulus,
``G1``, ``G2`` shear moduli, ``h0`` the binder thickness at r = 0, ``d`` the shape
parameter of eq. (1), ``a`` the contact radius; C is delta/P in length/force with
delta one particle's approach to the mid-plane (:mod:`bindercontact.closed_form`).
``F`` is at most 0.065 (at d -> 1, where C1 + C2 is 6.3 % low), so an absolute
error in F is the relative error of C.

The table
---------
F is a tensor-product Chebyshev interpolant on pieces of ``s = log10 eps`` (one
decade each over ``s in [-9, 8]``), with ``d in [0, 1]`` and ``gamma in [0, 1/9]``
whole on every piece; each piece has its own node counts. Chebyshev points of the
first kind never touch ``d = 1`` or ``nu1 = 0.5``, so the table covers every input
the solvers accept: ``d in [0, 1)``, ``-1 < nu1 < 0.5`` (all map into
``gamma in [0, 1/9)``) and every eps > 0. Below ``eps = 1e-9`` and above ``1e8`` F
continues with the rigid-binder and rigid-particle limits
(:func:`~bindercontact.fastlaw.limits.beyond_rigid_binder`,
:func:`~bindercontact.fastlaw.limits.beyond_rigid_particle`). The node values come from the
accurate solvers (:mod:`bindercontact.replication.table_build`), the coefficients are package
data (``data/tables/*.npz``), with their layout and the solver resolution used,
written by the replication pipeline (target ``fastlaw_tables``, settings in its config
section ``fastlaw.tables``).

Error bound
-----------
Each value comes with the table's validated relative error bound, ``error_bound``
in the table file: twice the largest error against the accurate solver on seeded
held-out random points, rounded up to one significant digit
(:mod:`bindercontact.replication.table_validation`). The reference is the solver at the
validation's reference resolution (``validation_design["reference"]`` in the file:
levels = order = 16 for eq. (7), 20 base levels for the vector model), finer than the
solvers' defaults; against a solver at its default resolution the bound holds up to
that solver's own error (its estimate is held to 1e-10 for eq. (7), 1e-8 for the
vector model, and can exceed the table's bound). A point evaluated alone and inside an
array can differ in the last bits (the Chebyshev sums are matrix products whose
rounding depends on their shape: measured at most 4.4e-16 relative over 200 random
points), far below the bound. The points cover the box E1/E2 (or G1/G2)
in [1e-6, 1e6], h0/a in [1e-3, 10], d in [0, 0.999], nu1 in [0, 0.499] (a quarter
of them on its faces), the whole input domain (d up to 0.99999, nu1 from -0.999),
eps below and above the table's ends, and the piece edges at the corners of d and
nu1. Bounds: normal 8e-15 (largest of 6072 errors 3.8e-15), tangential 1e-14
(largest of 1872 errors 4.9e-15): the solvers' own rounding level.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np

from bindercontact import chebyshev
from bindercontact._checks import broadcast, choice, poisson_ratio, positive, representable_result, shape_parameter
from bindercontact.conventions import PROBLEMS
from bindercontact.fastlaw import limits

TABLE_FILES = {"normal": "normal_interpolated.npz", "tangential": "tangential_interpolated.npz"}
#: gamma = (nu1/(2 - nu1))^2 is below 1/9 for every Poisson ratio in (-1, 0.5).
GAMMA_MAX = 1.0 / 9.0
D_RANGE = (0.0, 1.0)
#: Points per block in the table's evaluation.
CHUNK = 4096


@dataclass(frozen=True, eq=False)
class Table:
    """A piecewise Chebyshev table of F (module docstring).

    ``edges``: piece edges in s = log10 eps (ascending); ``pieces``: per piece its
    coefficient array, axes (s, d) or (s, d, gamma); ``error_bound``: the validated
    relative error bound of C (NaN for a table not yet validated); ``metadata``: the rest of the file (layout, solver
    resolution, version, validation summary).
    """

    problem: str
    edges: np.ndarray
    pieces: tuple
    error_bound: float
    metadata: dict

    @property
    def eps_range(self) -> tuple[float, float]:
        return 10.0 ** self.edges[0], 10.0 ** self.edges[-1]

    def interpolate(self, s, d, gamma=None) -> np.ndarray:
        """F at s = log10 eps inside the table (clamped to its ends), 1-d arrays.

        Points are sorted by piece and each piece is evaluated in chunks of
        :data:`CHUNK` points, so that the Chebyshev rows stay in cache.
        """
        s = np.clip(s, self.edges[0], self.edges[-1])
        axes = [chebyshev.from_interval(d, *D_RANGE)]
        if gamma is not None:
            axes.append(chebyshev.from_interval(gamma, 0.0, GAMMA_MAX))
        piece = self.piece_of(s)
        order = np.argsort(piece, kind="stable")
        starts = np.searchsorted(piece[order], np.arange(len(self.pieces) + 1))
        s, axes = s[order], [x[order] for x in axes]
        out = np.empty(s.shape)
        for p, coef in enumerate(self.pieces):
            lo, hi = self.edges[p], self.edges[p + 1]
            for a in range(starts[p], starts[p + 1], CHUNK):
                b = min(a + CHUNK, starts[p + 1])
                x_s = chebyshev.from_interval(s[a:b], lo, hi)
                out[a:b] = _piece_values(coef, x_s, *(x[a:b] for x in axes))
        result = np.empty(s.shape)
        result[order] = out
        return result

    def piece_of(self, s) -> np.ndarray:
        """Index of the piece holding each s (clamped to the table), as int16."""
        last = len(self.pieces) - 1
        width = np.diff(self.edges)
        if np.all(width == width[0]):
            piece = np.floor((s - self.edges[0]) * (1.0 / width[0]))
        else:
            piece = np.searchsorted(self.edges, s, side="right") - 1
        return np.clip(piece, 0, last).astype(np.int16)

    def log_correction(self, eps, d, gamma=None) -> np.ndarray:
        """F(eps, d[, gamma]) for any eps >= 0, with the limits beyond the table's ends."""
        with np.errstate(divide="ignore"):
            s = np.log10(eps)
        F = self.interpolate(s, d, gamma)
        lo, hi = self.eps_range
        below, above = eps < lo, eps > hi
        if below.any():
            alpha = limits.log_coefficient(self.problem, d[below])
            F[below] = limits.beyond_rigid_binder(F[below], lo, eps[below], alpha)
        if above.any():
            k = limits.fraction_slope(self.problem, d[above])
            F[above] = limits.beyond_rigid_particle(F[above], hi, eps[above], k)
        return F


def _piece_values(coef, x_s, x_d, x_g=None) -> np.ndarray:
    """sum c_ijk T_i(x_s) T_j(x_d) [T_k(x_g)] for one piece's coefficient array.

    The s axis is contracted by one matrix product, gamma and d by multiply-adds.
    """
    n_s = coef.shape[0]
    A = coef.reshape(n_s, -1).T @ chebyshev.basis(n_s, x_s)
    if x_g is not None:
        n_d, n_g = coef.shape[1:]
        A = A.reshape(n_d, n_g, -1)
        T_g = chebyshev.basis(n_g, x_g)
        B = A[:, 0] * T_g[0]
        for k in range(1, n_g):
            B += A[:, k] * T_g[k]
        A = B
    return np.einsum("jm,jm->m", A, chebyshev.basis(coef.shape[1], x_d))


def table_from_arrays(arrays) -> Table:
    """A :class:`Table` from the arrays of a table file (or of a fresh build)."""
    meta = {k: np.asarray(v) for k, v in arrays.items()}
    offsets, counts = meta["offsets"], meta["counts"]
    flat = meta["coefficients"]
    pieces = tuple(flat[offsets[p]:offsets[p + 1]].reshape(tuple(counts[p])) for p in range(counts.shape[0]))
    for c in pieces:
        c.flags.writeable = False
    bound = float(meta["error_bound"]) if "error_bound" in meta else float("nan")
    return Table(str(meta["problem"]), meta["edges"].astype(float), pieces, bound, meta)


@lru_cache(maxsize=2)
def load_table(problem: str) -> Table:
    """The package's table for ``problem`` (``"normal"`` or ``"tangential"``), cached."""
    choice("problem", problem, PROBLEMS)
    path = resources.files("bindercontact").joinpath("data", "tables", TABLE_FILES[problem])
    with path.open("rb") as fh, np.load(fh) as npz:
        return table_from_arrays({k: npz[k] for k in npz.files})


# --------------------------------------------------------------- variables ---
def normal_variables(E1, nu1, E2, h0, d, a):
    """Checked, broadcast inputs of eq. (7) -> (eps, d, C1z + C2z), each an array."""
    E1, E2, h0, a = positive("E1", E1), positive("E2", E2), positive("h0", h0), positive("a", a)
    nu1, d = poisson_ratio("nu1", nu1), shape_parameter(d)
    E1, nu1, E2, h0, d, a = broadcast(E1=E1, nu1=nu1, E2=E2, h0=h0, d=d, a=a)
    one_nu2 = 1.0 - nu1**2
    eps = np.pi * h0 * E1 / (one_nu2 * a * E2)
    C1 = h0 / (np.pi * a**2 * E2 * limits.shape_factor(d))
    C2 = one_nu2 / (2.0 * a * E1)
    return eps, d, C1 + C2


def tangential_variables(G1, nu1, G2, h0, d, a):
    """Checked, broadcast inputs of the vector model -> (eps, d, gamma, C1x + C2x)."""
    G1, G2, h0, a = positive("G1", G1), positive("G2", G2), positive("h0", h0), positive("a", a)
    nu1, d = poisson_ratio("nu1", nu1), shape_parameter(d)
    G1, nu1, G2, h0, d, a = broadcast(G1=G1, nu1=nu1, G2=G2, h0=h0, d=d, a=a)
    two_nu = 2.0 - nu1
    eps = 2.0 * G1 * h0 / (two_nu * G2 * a)
    C1 = h0 / (np.pi * a**2 * G2 * limits.shape_factor(d))
    C2 = two_nu / (8.0 * a * G1)
    return eps, d, (nu1 / two_nu) ** 2, C1 + C2


# ---------------------------------------------------------------- the laws ---
def normal_compliance_with_bound(E1, nu1, E2, *, h0, d, a, table=None):
    """(C, bound): eq. (7)'s compliance delta_z/P_z, interpolated, and its relative error bound.

    Arguments as :func:`bindercontact.reduced.normal.compliance` (E1 Young's modulus, E2
    constrained modulus, -1 < nu1 < 0.5, 0 <= d < 1), broadcast together; C in
    length/force. ``bound`` is the table's validated bound (module docstring),
    broadcast to C's shape. ``table``: a :class:`Table` of eq. (7) (default: the
    package's).
    """
    table = load_table("normal") if table is None else table
    with np.errstate(all="ignore"):  # reported by representable_result
        eps, dd, C12 = normal_variables(E1, nu1, E2, h0, d, a)
        C = C12 * np.exp(table.log_correction(eps.ravel(), dd.ravel()).reshape(eps.shape))
    C = representable_result(C, ("E1", "nu1", "E2", "h0", "d", "a"), (E1, nu1, E2, h0, d, a))
    return C, np.full(np.shape(C), table.error_bound)[()]


def normal_compliance(E1, nu1, E2, *, h0, d, a):
    """Eq. (7)'s compliance, interpolated (see :func:`normal_compliance_with_bound`)."""
    return normal_compliance_with_bound(E1, nu1, E2, h0=h0, d=d, a=a)[0]


def tangential_compliance_with_bound(G1, nu1, G2, *, h0, d, a, table=None):
    """(C, bound): the vector model's compliance delta_x/P_x, interpolated, and its bound.

    Arguments as :func:`bindercontact.reduced.tangential.compliance` (shear moduli G1, G2,
    -1 < nu1 < 0.5, 0 <= d < 1), broadcast together; C in length/force. ``bound``,
    ``table``: as in :func:`normal_compliance_with_bound`.
    """
    table = load_table("tangential") if table is None else table
    with np.errstate(all="ignore"):  # reported by representable_result
        eps, dd, gamma, C12 = tangential_variables(G1, nu1, G2, h0, d, a)
        C = C12 * np.exp(table.log_correction(eps.ravel(), dd.ravel(), gamma.ravel()).reshape(eps.shape))
    C = representable_result(C, ("G1", "nu1", "G2", "h0", "d", "a"), (G1, nu1, G2, h0, d, a))
    return C, np.full(np.shape(C), table.error_bound)[()]


def tangential_compliance(G1, nu1, G2, *, h0, d, a):
    """The vector model's compliance, interpolated (see :func:`tangential_compliance_with_bound`)."""
    return tangential_compliance_with_bound(G1, nu1, G2, h0=h0, d=d, a=a)[0]
