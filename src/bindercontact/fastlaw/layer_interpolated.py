r"""The edge-aware layer model at closed-form cost: the reduced model times a tabulated correction.

What is tabulated
-----------------
The layer model (:mod:`bindercontact.layer.normal`, :mod:`bindercontact.layer.tangential`)
and the reduced model at closed-form cost (:mod:`bindercontact.fastlaw.interpolated`: eq. (7)
normal, the vector model tangential) differ by a factor that depends on dimensionless
variables only,

.. math:: C = C_\text{reduced}\,\exp q, \qquad
          q(h_0/a, \nu_2, \log_{10} r, d, \nu_1) = \ln\frac{C_\text{layer}}{C_\text{reduced}},

with the stiffness ratio ``r = E1/E2`` (normal; ``E2`` the binder's constrained
modulus ``M2 = 2 G2 (1 - nu2)/(1 - 2 nu2)``) or ``r = G1/G2`` (tangential). ``q`` is a
tensor-product Chebyshev interpolant (points of the first kind, :mod:`bindercontact.chebyshev`)
over the layer model's validated box (:data:`bindercontact.fastlaw.envelope.BOX`): h0/a in
[0.01, 0.25], nu2 in [0, 0.45], r in [0.01, 100], d in [0, 0.9], nu1 in [0, 0.4]. The
nu2 axis of the normal table is ``u = ln((1 - nu2)/(1 - 2 nu2))`` (``ln(M2/(2 G2))``,
in which q is much smoother than in nu2 near 0.45); the tangential table's is nu2
itself (``nu2_map`` in the table file). The node values are the layer model's
(default resolution, modes 4), the coefficients package data
(``data/layer_table/<problem>.npz``) written by the replication pipeline (target
``layer_tables``, config section ``layer_table``).

Error bound
-----------
``bound`` is relative, against full elasticity:

.. math:: b = e_1 + e_2 + e_1 e_2,

``e_1`` the table's bound against the layer model (``table_bound`` in the file:
``factor`` times the largest ``|C_table/C_layer - 1|`` on seeded calibration points
of the box that are not nodes, rounded up to one significant digit) and ``e_2`` the
layer model's bound against FEM, :func:`bindercontact.fastlaw.envelope.layer_bound` =
2 est + 1e-4 of its mode estimate, tabulated at the nodes: at a point, the largest
node value of the cell of nodes holding it (the end cells reach the box's faces)
times ``1 + layer_margin``. The pipeline checks both parts on separate held-out
points (rule ``layer_table_validation``, config ``layer_table.n_points``, another seed).

Package tables (config ``layer_table``; 1000 calibration and 1000 held-out points each):

* normal: nodes (h0/a, u, log10 r, d, nu1) = 8 x 8 x 15 x 6 x 5 = 28800; table bound
  1e-3 (calibration max 4.7e-4; held-out max 5.8e-4);
* tangential: nodes (h0/a, nu2, log10 r, d, nu1) = 7 x 5 x 15 x 6 x 6 = 18900; table
  bound 3e-4 (calibration max 1.1e-4; held-out max 1.4e-4).

The layer bound at the held-out points was at most 77 % (normal) and 85 % (tangential)
of its tabulated value. Evaluation: the basis rows of two groups of axes are multiplied
out and one matrix product per block of :data:`CHUNK` points does the sum; measured at
2-3 microseconds a contact on one thread (10^5 contacts a call).

Outside the box
---------------
``bound`` is NaN (unknown), as in :func:`bindercontact.fastlaw.envelope.modelling_bound`, and
C is still returned, with q taken at the nearest point of the box (never
extrapolated): a value without a known error, for callers that check the bound.

Conventions and units as :mod:`bindercontact.fastlaw.interpolated`: ``E1`` the particle's
Young's modulus, ``E2`` the binder's constrained modulus, ``G1``, ``G2`` shear moduli,
``h0`` the binder thickness at r = 0, ``d`` the shape parameter of eq. (1), ``a`` the
contact radius, ``nu1``, ``nu2`` the Poisson ratios; C = delta/P in length/force
(any consistent units); the bound is dimensionless. Imports nothing beyond what
:mod:`bindercontact.fastlaw.interpolated` needs (numpy, scipy.special); no solver runs.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from itertools import combinations

import numpy as np

from bindercontact import chebyshev
from bindercontact._checks import broadcast, poisson_ratio, representable_result
from bindercontact.conventions import PROBLEMS
from bindercontact.fastlaw import interpolated

#: The table's axes, in the order of its coefficient array.
AXES = ("h0_over_a", "nu2", "log10_ratio", "d", "nu1")
#: Points per block in the evaluation (the partial sums stay in cache).
CHUNK = 512
#: Relative slack on the box's faces (rounding of inputs such as 10**2).
SLACK = 1e-12


def nu2_coordinate(nu2, nu2_map: str) -> np.ndarray:
    """The table's nu2 coordinate: nu2 (``"linear"``) or ln((1 - nu2)/(1 - 2 nu2)) (``"constrained"``)."""
    nu2 = np.asarray(nu2, float)
    if nu2_map == "linear":
        return nu2
    if nu2_map == "constrained":
        return np.log((1.0 - nu2) / (1.0 - 2.0 * nu2))
    raise ValueError(f"nu2_map={nu2_map!r} is not allowed (allowed: 'linear', 'constrained')")


def table_coordinates(h0_over_a, nu2, ratio, d, nu1, nu2_map: str) -> list[np.ndarray]:
    """The five table coordinates (:data:`AXES`, nu2 mapped by :func:`nu2_coordinate`) of the inputs."""
    return [np.asarray(h0_over_a, float), nu2_coordinate(nu2, nu2_map), np.log10(np.asarray(ratio, float)),
            np.asarray(d, float), np.asarray(nu1, float)]


def ascending_nodes(n: int, lo: float, hi: float) -> np.ndarray:
    """The ``n`` Chebyshev points of the first kind on [lo, hi], ascending."""
    return chebyshev.to_interval(chebyshev.points(int(n))[::-1], lo, hi)


def _outer(rows) -> np.ndarray:
    """The products T_i(x) T_j(y) ... of per-axis basis rows ((n_k, m) each), as (prod n_k, m)."""
    out = rows[0]
    for r in rows[1:]:
        out = (out[:, None, :] * r[None, :, :]).reshape(-1, out.shape[-1])
    return out


def _split(counts) -> tuple[tuple, tuple]:
    """Two groups of axes whose node counts multiply to about sqrt(prod counts) each."""
    axes = range(len(counts))
    target = 0.5 * np.log(np.prod(counts))
    best = min((g for r in range(1, len(counts)) for g in combinations(axes, r)),
               key=lambda g: abs(np.log(np.prod([counts[k] for k in g])) - target))
    return tuple(best), tuple(k for k in axes if k not in best)


class Table:
    """A 5-D Chebyshev table of q and the tabulated layer bound (module docstring).

    ``arrays``: the entries of a table file (``problem``, ``lo``, ``hi``, ``counts``,
    ``nu2_map``, ``coefficients``, ``layer_bound_nodes``, ``layer_margin``,
    ``table_bound``, ...); box ``lo``/``hi`` in the table's coordinates.
    """

    def __init__(self, arrays: dict):
        self.arrays = {k: np.asarray(v) for k, v in arrays.items()}
        a = self.arrays
        self.problem = str(a["problem"])
        self.nu2_map = str(a["nu2_map"])
        self.lo, self.hi = a["lo"].astype(float), a["hi"].astype(float)
        self.counts = tuple(int(n) for n in a["counts"])
        self.coef = a["coefficients"].reshape(self.counts)
        # Evaluation: sum_ab C_ab A_a(x) B_b(x) with A, B the products of the basis rows of two
        # groups of axes of about equal size, so that one matrix product does the work.
        self._groups = _split(self.counts)
        sizes = [int(np.prod([self.counts[k] for k in g])) for g in self._groups]
        self._matrix = np.ascontiguousarray(np.transpose(self.coef, self._groups[1] + self._groups[0])
                                            .reshape(sizes[1], sizes[0]))
        self.nodes = [ascending_nodes(n, lo, hi) for n, lo, hi in zip(self.counts, self.lo, self.hi)]
        self.layer_nodes = a["layer_bound_nodes"].reshape(self.counts) if "layer_bound_nodes" in a else None
        if self.layer_nodes is not None:
            # Per cell of nodes, the largest of its 2^5 corner values.
            v = self.layer_nodes
            for ax in range(v.ndim):
                lo_, hi_ = [slice(None)] * v.ndim, [slice(None)] * v.ndim
                lo_[ax], hi_[ax] = slice(None, -1), slice(1, None)
                v = np.maximum(v[tuple(lo_)], v[tuple(hi_)])
            self._cell_max = v
        self.table_bound = float(a["table_bound"]) if "table_bound" in a else float("nan")
        self.layer_margin = float(a["layer_margin"]) if "layer_margin" in a else float("nan")

    def clamped(self, coords) -> tuple[list[np.ndarray], np.ndarray]:
        """(coordinates clamped into the box, True where the point was inside it, faces widened by :data:`SLACK`)."""
        x = np.broadcast_arrays(*coords)
        inside = np.ones(x[0].shape, bool)
        out = []
        for xi, lo, hi in zip(x, self.lo, self.hi):
            c = np.clip(xi, lo, hi)
            inside &= np.abs(xi - c) <= SLACK * max(abs(lo), abs(hi))
            out.append(c)
        return out, inside

    def q(self, coords) -> np.ndarray:
        """q at table coordinates (5 arrays, broadcast; clamped into the box), in blocks of :data:`CHUNK`."""
        x, _ = self.clamped(coords)
        shape = x[0].shape
        x = [chebyshev.from_interval(xi.ravel(), lo, hi) for xi, lo, hi in zip(x, self.lo, self.hi)]
        out = np.empty(x[0].size)
        for s in range(0, out.size, CHUNK):
            rows = [chebyshev.basis(n, xi[s:s + CHUNK]) for n, xi in zip(self.counts, x)]
            A, B = (_outer([rows[k] for k in g]) for g in self._groups)
            out[s:s + CHUNK] = np.einsum("bm,bm->m", self._matrix @ A, B)
        return out.reshape(shape)

    def layer_bound(self, coords) -> np.ndarray:
        """e_2 (module docstring) at table coordinates: the cell's largest node value times
        1 + layer_margin; NaN outside the box."""
        x, inside = self.clamped(coords)
        index = [np.clip(np.searchsorted(nodes, xi, side="right") - 1, 0, nodes.size - 2)
                 for nodes, xi in zip(self.nodes, x)]
        return np.where(inside, self._cell_max[tuple(index)] * (1.0 + self.layer_margin), np.nan)

    def correction_and_bound(self, h0_over_a, nu2, ratio, d, nu1) -> tuple[np.ndarray, np.ndarray]:
        """(exp q, bound against full elasticity; NaN outside the box) at physical inputs (broadcast)."""
        coords = table_coordinates(h0_over_a, nu2, ratio, d, nu1, self.nu2_map)
        e1, e2 = self.table_bound, self.layer_bound(coords)
        return np.exp(self.q(coords)), e1 + e2 + e1 * e2


@lru_cache(maxsize=2)
def load_table(problem: str) -> Table:
    """The package's table for ``problem`` (``"normal"`` or ``"tangential"``), cached."""
    if problem not in PROBLEMS:
        raise ValueError(f"problem={problem!r} is not allowed (allowed: {', '.join(map(repr, PROBLEMS))})")
    path = resources.files("bindercontact").joinpath("data", "layer_table", f"{problem}.npz")
    with path.open("rb") as fh, np.load(fh) as npz:
        return Table({k: npz[k] for k in npz.files})


def _law(problem, reduced, first, nu1, second, h0, d, a, nu2, table):
    table = load_table(problem) if table is None else table
    C_red = np.asarray(reduced(first, nu1, second, h0=h0, d=d, a=a)[0])  # checks every input but nu2
    nu2 = poisson_ratio("nu2", nu2)
    first, nu1, second, h0, d, a, nu2, C_red = broadcast(first=np.asarray(first, float), nu1=np.asarray(nu1, float),
                                                         second=np.asarray(second, float), h0=np.asarray(h0, float),
                                                         d=np.asarray(d, float), a=np.asarray(a, float), nu2=nu2,
                                                         C=C_red)
    with np.errstate(all="ignore"):  # ratios outside float64 lie outside the box: NaN bound
        factor, bound = table.correction_and_bound(h0 / a, nu2, first / second, d, nu1)
        C = C_red * factor
    moduli = ("E1", "E2") if problem == "normal" else ("G1", "G2")
    C = representable_result(C, (moduli[0], "nu1", moduli[1], "h0", "d", "a", "nu2"), (first, nu1, second, h0, d, a,
                                                                                          nu2))
    return C, (bound if bound.ndim else bound[()])


def normal_compliance_with_bound(E1, nu1, E2, *, h0, d, a, nu2, table=None):
    """(C, bound): the layer model's normal compliance delta_z/P_z at closed-form cost.

    ``C = C_reduced exp q`` with ``C_reduced`` eq. (7) interpolated
    (:func:`bindercontact.fastlaw.interpolated.normal_compliance`) and q from the table at
    (h0/a, nu2, log10(E1/E2), d, nu1). E1: particle Young's modulus; E2: the binder's
    CONSTRAINED modulus 2 G2 (1 - nu2)/(1 - 2 nu2); -1 < nu1, nu2 < 0.5, 0 <= d < 1,
    E1, E2, h0, a > 0 (else ValueError naming the value). Arguments broadcast; C in
    length/force. ``bound``: relative bound against full elasticity (module
    docstring), NaN outside the box. ``table``: a :class:`Table` (default: the package's).
    """
    return _law("normal", interpolated.normal_compliance_with_bound, E1, nu1, E2, h0, d, a, nu2, table)


def normal_compliance(E1, nu1, E2, *, h0, d, a, nu2):
    """C of :func:`normal_compliance_with_bound`."""
    return normal_compliance_with_bound(E1, nu1, E2, h0=h0, d=d, a=a, nu2=nu2)[0]


def tangential_compliance_with_bound(G1, nu1, G2, *, h0, d, a, nu2, table=None):
    """(C, bound): the layer model's tangential compliance delta_x/P_x at closed-form cost.

    ``C = C_reduced exp q`` with ``C_reduced`` the vector model interpolated
    (:func:`bindercontact.fastlaw.interpolated.tangential_compliance`) and q at (h0/a, nu2,
    log10(G1/G2), d, nu1). G1, G2: shear moduli; other arguments, ``bound`` and
    ``table`` as :func:`normal_compliance_with_bound`.
    """
    return _law("tangential", interpolated.tangential_compliance_with_bound, G1, nu1, G2, h0, d, a, nu2, table)


def tangential_compliance(G1, nu1, G2, *, h0, d, a, nu2):
    """C of :func:`tangential_compliance_with_bound`."""
    return tangential_compliance_with_bound(G1, nu1, G2, h0=h0, d=d, a=a, nu2=nu2)[0]
