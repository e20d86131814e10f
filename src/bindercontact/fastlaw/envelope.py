r"""A cheap upper bound on the reduced model's modelling error, from the edge-aware layer model.

The reduced models (eq. (7), the tangential vector model (10)–(14)) leave out the
binder's free edge, the interface shear and (tangential) the interface moment; their
relative error against full elasticity depends on h0/a, nu2, the stiffness ratio
(E1/M2 normal, G1/G2 tangential, M2 the binder's constrained modulus), d and nu1.
The envelope tabulates, at nodes of (h0/a, nu2, log10 ratio),

.. math:: e(h_0/a, \nu_2, \log_{10} r) = \max_{\text{grid of } d, \nu_1}
          \Big|\frac{C_\text{reduced}}{C_\text{layer}} - 1\Big| + b_\text{layer},

with the layer model's bound :math:`b_\text{layer} = f\,\text{est} + b_0` (its
mode-truncation estimate scaled by :data:`LAYER_FACTOR`, plus :data:`LAYER_FLOOR`;
:func:`layer_bound`). Between nodes, :func:`modelling_bound` takes the largest of the
cell's four corners times ``1 + margin`` (margin stored with the table). The table is
package data (``data/envelope/<problem>.npz``) written by the replication pipeline
(target ``envelope_tables``, config section ``envelope``), which validates it on
random points of the box against the layer model and on the layer model's held-out
FEM points; a point above the envelope is a defect of the table, not of the point.

The bound is defined inside the layer model's validated box (:data:`BOX`) and, for thin
binders, below it down to h0/a = :data:`THIN_H0` (the thinnest binder the FEM reference
reaches in seconds a solve): there the envelope is held at its value on the box's thin
face, h0/a = 0.01 (:func:`modelling_bound`). Elsewhere it is NaN (unknown). All
quantities dimensionless.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import numpy as np

from bindercontact import moduli
from bindercontact.conventions import PROBLEMS
from bindercontact.fastlaw import interpolated
from bindercontact.layer import normal as layer
from bindercontact.layer import tangential as layer_tangential

#: The layer model's validated box: h0/a, nu2, stiffness ratio, d, nu1 (closed intervals).
BOX = {"h0": (0.01, 0.25), "nu2": (0.0, 0.45), "ratio": (0.01, 100.0), "d": (0.0, 0.9), "nu1": (0.0, 0.4)}

#: The layer model's bound is LAYER_FACTOR * estimate + LAYER_FLOOR (validated on held-out FEM points:
#: the largest error/estimate there is 1.88 normal, 0.76 tangential; the floor covers the resolution's
#: own error, below 3e-5, where the mode estimate vanishes).
LAYER_FACTOR = 2.0
LAYER_FLOOR = 1e-4



#: Thinnest binder (h0/a) served by the envelope below the box. Between it and the box the
#: reduced model's error falls as the binder thins (the free edge's zone, of width ~h0,
#: and the interface shear it carries shrink; slowest for soft particles, normal, E1/M2 =
#: 0.01: 3.6 % at h0/a = 0.01, 1.2 % at 1e-3), so the envelope is held at the box's thin
#: face. Checked against FEM at h0/a = 5e-3, 2e-3, 1e-3 on (nu2, ratio, d, nu1) combinations
#: spanning the box, |C_red/C_fem - 1| + FEM's estimate against the bound: normal, 26
#: combinations (70 solves), at most 0.54 of it (nu2 = 0, E1/M2 = 0.01, d = 0.5, nu1 = 0,
#: h0/a = 5e-3); tangential, 16 combinations (36 solves), at most 0.15 (nu2 = 0,
#: G1/G2 = 100, d = 0.9, h0/a = 5e-3). tests/test_fuzz_edges.py (slow) repeats the worst.
THIN_H0 = 1e-3


def layer_bound(estimate) -> np.ndarray:
    """The layer model's relative error bound from its mode-truncation ``estimate``."""
    return LAYER_FACTOR * np.asarray(estimate, float) + LAYER_FLOOR


#: Relative slack on the box's and the nodes' ends (rounding of inputs such as 10**2).
SLACK = 1e-12


def _between(x, lo, hi):
    return (x >= lo - SLACK * abs(lo)) & (x <= hi + SLACK * abs(hi))


def in_box(h0_over_a, nu2, ratio, d, nu1) -> np.ndarray:
    """True where (h0/a, nu2, ratio, d, nu1) lies in :data:`BOX` (arrays broadcast; ends
    widened by :data:`SLACK`)."""
    ok = True
    for (lo, hi), x in zip(BOX.values(), (h0_over_a, nu2, ratio, d, nu1)):
        ok = ok & _between(np.asarray(x, float), lo, hi)
    return np.asarray(ok)


def reduced_and_layer(problem: str, h0, nu2, ratio, d, nu1):
    """(C_reduced, C_layer, layer estimate) at a = 1, G2 = 1 (arrays broadcast).

    Normal: E1 = ratio * M2 with M2 the constrained modulus of (G2 = 1, nu2) and E2 = M2
    in eq. (7); tangential: G1 = ratio. The reduced model is the interpolated law.
    """
    if problem == "normal":
        M2 = moduli.constrained_modulus(1.0, nu2)
        E1 = ratio * M2
        C_red = interpolated.normal_compliance(E1, nu1, M2, h0=h0, d=d, a=1.0)
        C, est = layer.normal_compliance_with_error(E1, nu1, 1.0, nu2, h0=h0, d=d, a=1.0)
    elif problem == "tangential":
        C_red = interpolated.tangential_compliance(ratio, nu1, 1.0, h0=h0, d=d, a=1.0)
        C, est = layer_tangential.tangential_compliance_with_error(ratio, nu1, 1.0, nu2, h0=h0, d=d, a=1.0)
    else:
        raise ValueError(f"problem={problem!r} is not one of {PROBLEMS}")
    return np.asarray(C_red), np.asarray(C), np.asarray(est)


def node_values(problem: str, h0_nodes, nu2_nodes, log10_ratio_nodes, d_grid, nu1_grid) -> np.ndarray:
    """The envelope's node values (module docstring), shape (len(h0), len(nu2), len(log10 ratio))."""
    h, n, r, dd, n1 = np.meshgrid(np.asarray(h0_nodes, float), np.asarray(nu2_nodes, float),
                                  10.0 ** np.asarray(log10_ratio_nodes, float), np.asarray(d_grid, float),
                                  np.asarray(nu1_grid, float), indexing="ij")
    C_red, C, est = reduced_and_layer(problem, h, n, r, dd, n1)
    e = np.abs(C_red / C - 1.0) + layer_bound(est)
    return e.reshape(h.shape[:3] + (-1,)).max(axis=3)


def write_table(path, problem: str, nodes: dict, values, margin, grids: dict) -> None:
    """Write the envelope of ``problem`` to ``path`` (.npz): ``nodes`` (h0, nu2, log10_ratio), node
    ``values``, the relative ``margin`` and the grids of d and nu1 maximized over."""
    np.savez(path, problem=np.array(problem), **{k: np.asarray(v, float) for k, v in nodes.items()},
             values=np.asarray(values, float), margin=np.array(float(margin)),
             layer_factor=np.array(LAYER_FACTOR), layer_floor=np.array(LAYER_FLOOR),
             **{f"grid_{k}": np.asarray(v, float) for k, v in grids.items()})


@lru_cache(maxsize=None)
def load_table(problem: str) -> dict:
    """The package's envelope of ``problem`` ("normal" or "tangential") as a dict of arrays."""
    if problem not in PROBLEMS:
        raise ValueError(f"problem={problem!r} is not one of {PROBLEMS}")
    with resources.files("bindercontact").joinpath(f"data/envelope/{problem}.npz").open("rb") as f:
        with np.load(f) as z:
            return {k: z[k] for k in z.files}


def cell_bound(table: dict, h0_over_a, nu2, log10_ratio) -> np.ndarray:
    """Largest node value of the (h0, nu2, log10 ratio) cell holding each point, times 1 + margin
    (NaN off the nodes' span, ends widened by :data:`SLACK`)."""
    x = np.broadcast_arrays(*(np.asarray(v, float) for v in (h0_over_a, nu2, log10_ratio)))
    axes = [table[k] for k in ("h0", "nu2", "log10_ratio")]
    index, inside = [], True
    for nodes, xi in zip(axes, x):
        index.append(np.clip(np.searchsorted(nodes, xi, side="right") - 1, 0, nodes.size - 2))
        inside = inside & _between(xi, nodes[0], nodes[-1])
    v = table["values"]
    corners = np.maximum.reduce([v[index[0] + i, index[1] + j, index[2] + k]
                                 for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    return np.where(inside, corners * (1.0 + float(table["margin"])), np.nan)


def modelling_bound(problem: str, h0_over_a, nu2, ratio, d, nu1, table=None) -> np.ndarray:
    """Bound on |C_reduced/C_elastic - 1| of ``problem`` at each point; NaN outside :data:`BOX`.

    ``ratio``: E1/M2 (normal, M2 the binder's constrained modulus E2) or G1/G2
    (tangential). Arrays broadcast; dimensionless.
    """
    table = load_table(problem) if table is None else table
    h = np.asarray(h0_over_a, float)
    face = BOX["h0"][0]
    h = np.where(_between(h, THIN_H0, face), np.maximum(h, face), h)  # thin binders: the box's thin face
    with np.errstate(divide="ignore", invalid="ignore"):
        b = cell_bound(table, h, nu2, np.log10(ratio))
    return np.where(in_box(h, nu2, ratio, d, nu1), b, np.nan)
