r"""Building the interpolated laws' tables from the accurate solvers.

A table (:mod:`bindercontact.fastlaw.interpolated`) holds, per piece ``[s_p, s_p+1]`` of
``s = log10 eps``, the Chebyshev coefficients of ``F = ln(C/(C1 + C2))`` on a tensor
grid of Chebyshev points of the first kind in ``(s, d)`` (normal) or
``(s, d, gamma)`` (tangential), ``d in [0, 1]``, ``gamma in [0, 1/9]``. The node
values are solver runs:

* normal: ``Q`` of eq. (7) from :func:`bindercontact.reduced.normal.load_moment` on the
  accurate operator (:func:`bindercontact.reduced.normal.accurate_operator`) at the given
  resolution; ``C/C2 = 1/(pi^2 Q)``;
* tangential: :func:`bindercontact.reduced.tangential.compliance` (model ``"vector"``,
  ``G1 = G2 = a = 1``, ``h0 = kappa = eps (2 - nu1)/2``, ``nu1 = 2 beta/(1 + beta)``,
  ``beta = sqrt(gamma)``) with the graded levels of each piece chosen by
  :func:`tangential_levels`, since the edge layer of width ``~ kappa a`` needs
  panels down to that size.

Every layout and resolution parameter is an argument (no defaults); the returned
dict of arrays is what :func:`write_table` stores and
:func:`bindercontact.fastlaw.interpolated.table_from_arrays` reads.
"""

from __future__ import annotations

import os
import tempfile
import time

import numpy as np

from bindercontact import __version__, chebyshev
from bindercontact._checks import choice
from bindercontact.fastlaw import limits
from bindercontact.fastlaw.interpolated import D_RANGE, GAMMA_MAX, PROBLEMS
from bindercontact.reduced import normal, tangential


def _layout(edges, counts, axes):
    edges = np.asarray(edges, dtype=float)
    counts = np.asarray(counts, dtype=int)
    if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0):
        raise ValueError(f"edges={edges.tolist()!r} is not allowed (allowed: at least two ascending values)")
    if counts.shape != (edges.size - 1, axes) or counts.min() < 1:
        raise ValueError(f"counts of shape {counts.shape} is not allowed (allowed: one row of {axes} "
                         f"node counts >= 1 per piece, {edges.size - 1} rows)")
    return edges, counts


def piece_nodes(edges, counts, p, with_gamma: bool):
    """The node coordinates (s, d[, gamma]) of piece ``p``: Chebyshev points per axis."""
    axes = [chebyshev.to_interval(chebyshev.points(counts[p][0]), edges[p], edges[p + 1]),
            chebyshev.to_interval(chebyshev.points(counts[p][1]), *D_RANGE)]
    if with_gamma:
        axes.append(chebyshev.to_interval(chebyshev.points(counts[p][2]), 0.0, GAMMA_MAX))
    return axes


def normal_node_values(s, d, operator) -> np.ndarray:
    """F(s, d) = ln(C/(C1z + C2z)) of eq. (7) on the grid s x d (1-d arrays), shape (s, d)."""
    eps = 10.0 ** np.asarray(s, dtype=float)[:, None]
    d = np.asarray(d, dtype=float)[None, :]
    Q = normal.load_moment(operator, eps, d)
    return -np.log(np.pi**2 * Q) - np.log1p(limits.fraction_slope("normal", d) * eps)


def poisson_of_gamma(gamma) -> np.ndarray:
    """nu1 >= 0 with (nu1/(2 - nu1))^2 = gamma: nu1 = 2 beta/(1 + beta), beta = sqrt(gamma)."""
    beta = np.sqrt(np.asarray(gamma, dtype=float))
    return 2.0 * beta / (1.0 + beta)


def tangential_levels(s_lo, base_levels, levels_per_decade, max_levels) -> int:
    """Graded levels for eps >= 10^s_lo: base + per_decade * ceil(log10(1/kappa_min)), capped.

    ``kappa_min = 0.75 * 10^s_lo`` is the smallest ``G1 h0/(G2 a)`` on the piece
    (``kappa = eps (2 - nu1)/2``, nu1 < 0.5).
    """
    decades = max(0.0, np.ceil(-np.log10(0.75 * 10.0**s_lo)))
    return int(min(max_levels, base_levels + levels_per_decade * decades))


def tangential_node_values(s, d, gamma, resolution: dict) -> np.ndarray:
    """F(s, d, gamma) of the vector model on the grid s x d x gamma, shape (s, d, gamma).

    ``resolution``: options of :func:`bindercontact.reduced.tangential.make_resolution`.
    """
    out = np.empty((len(s), len(d), len(gamma)))
    for k, g in enumerate(gamma):
        nu = float(poisson_of_gamma(g))
        for i, si in enumerate(s):
            eps = 10.0**si
            kappa = eps * (2.0 - nu) / 2.0
            for j, dj in enumerate(d):
                C = tangential.compliance(1.0, nu, 1.0, h0=kappa, d=dj, a=1.0, model="vector", check=False,
                                          **resolution)
                out[i, j, k] = np.log(8.0 * C / (2.0 - nu)) - np.log1p(limits.fraction_slope("tangential", dj) * eps)
    return out


def _trailing(coef) -> np.ndarray:
    """Per axis, the largest |coefficient| of the last index on that axis (truncation indicator)."""
    return np.array([np.abs(np.take(coef, -1, axis=ax)).max() for ax in range(coef.ndim)])


def _assemble(problem, edges, counts, pieces, extra, t0) -> dict:
    sizes = [c.size for c in pieces]
    return {
        "problem": np.array(problem),
        "edges": edges,
        "counts": counts,
        "offsets": np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        "coefficients": np.concatenate([c.ravel() for c in pieces]),
        "trailing": np.stack([_trailing(c) for c in pieces]),
        "d_range": np.array(D_RANGE),
        "gamma_max": np.array(GAMMA_MAX),
        "version": np.array(__version__),
        "build_seconds": np.array(time.perf_counter() - t0),
        **extra,
    }


def build_normal_table(edges, counts, levels: int, order: int, grading: float, coarse: int) -> dict:
    """The table of eq. (7): pieces ``edges`` in log10 eps, ``counts[p] = (n_s, n_d)``.

    Node values by the accurate operator at ``(levels, order, grading, coarse)`` (the
    accurate method reports its check resolution, base + (4, 4): pass that to
    reproduce :func:`bindercontact.reduced.normal.compliance`). Returns the table arrays.
    """
    t0 = time.perf_counter()
    edges, counts = _layout(edges, counts, 2)
    op = normal.accurate_operator(int(levels), int(order), float(grading), int(coarse))
    pieces = [chebyshev.coefficients(normal_node_values(*piece_nodes(edges, counts, p, False), op))
              for p in range(len(counts))]
    extra = {"solver": np.array("normal.accurate_operator"), "levels": np.array(levels),
             "order": np.array(order), "grading": np.array(grading), "coarse": np.array(coarse)}
    return _assemble("normal", edges, counts, pieces, extra, t0)


def build_tangential_table(edges, counts, order: int, grading: float, interior: int, base_levels: int,
                           levels_per_decade: int, max_levels: int) -> dict:
    """The vector model's table: ``counts[p] = (n_s, n_d, n_gamma)``; levels per piece by
    :func:`tangential_levels`, ``order``, ``grading``, ``interior`` as in
    :class:`bindercontact.reduced.tangential.Resolution`. Returns the table arrays."""
    t0 = time.perf_counter()
    edges, counts = _layout(edges, counts, 3)
    levels = [tangential_levels(edges[p], base_levels, levels_per_decade, max_levels) for p in range(len(counts))]
    pieces = []
    for p, lev in enumerate(levels):
        res = {"levels": lev, "order": int(order), "grading": float(grading), "interior": int(interior)}
        pieces.append(chebyshev.coefficients(tangential_node_values(*piece_nodes(edges, counts, p, True), res)))
    extra = {"solver": np.array("tangential.compliance(model='vector')"), "levels": np.array(levels),
             "order": np.array(order), "grading": np.array(grading), "interior": np.array(interior),
             "base_levels": np.array(base_levels), "levels_per_decade": np.array(levels_per_decade),
             "max_levels": np.array(max_levels)}
    return _assemble("tangential", edges, counts, pieces, extra, t0)


#: Entries of a table that hold one value per piece (joined by :func:`join_pieces`).
PER_PIECE = ("counts", "trailing")
#: Entries of a table that are not settings: summed (build time) or rebuilt when pieces are joined.
JOINED = ("edges", "offsets", "coefficients", "build_seconds", "levels") + PER_PIECE


def join_pieces(tables) -> dict:
    """One table from tables of consecutive pieces (each from :func:`build_normal_table`
    or :func:`build_tangential_table`), in ascending order of s.

    The coefficients of a piece depend on its own edges, node counts and resolution
    only, so a table built piece by piece equals the table built at once;
    ``build_seconds`` is the sum of the pieces' build times. Raises ValueError when
    the pieces are of different problems or settings, or do not join edge to edge.
    """
    tables = list(tables)
    if not tables:
        raise ValueError("join_pieces needs at least one table (allowed: one or more tables)")
    first = tables[0]
    for t in tables[1:]:
        differ = sorted(k for k in set(first) | set(t) if k not in JOINED
                        and not (k in first and k in t and np.array_equal(first[k], t[k])))
        if differ:
            raise ValueError(f"pieces differ in {differ} (allowed: pieces of one table, same settings)")
    edges = [np.asarray(t["edges"], dtype=float) for t in tables]
    for lo, hi in zip(edges, edges[1:]):
        if lo[-1] != hi[0]:
            raise ValueError(f"pieces end at s={lo[-1]!r} and start at s={hi[0]!r} (allowed: consecutive pieces)")
    levels = [np.asarray(t["levels"]) for t in tables]
    if not levels[0].ndim and any(lev != levels[0] for lev in levels):
        raise ValueError("pieces differ in ['levels'] (allowed: pieces of one table, same settings)")
    sizes = [np.asarray(t["coefficients"]).size for t in tables]
    joined = {
        "edges": np.concatenate([edges[0][:1]] + [e[1:] for e in edges]),
        "offsets": np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        "coefficients": np.concatenate([np.asarray(t["coefficients"]) for t in tables]),
        "build_seconds": np.array(sum(float(t["build_seconds"]) for t in tables)),
        "levels": np.concatenate(levels) if levels[0].ndim else levels[0],
        **{k: np.concatenate([np.asarray(t[k]) for t in tables]) for k in PER_PIECE},
    }
    return {k: joined.get(k, v) for k, v in first.items()}


def fraction_grid(u, d, nu1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Flattened grid (t, d, gamma) of samples for the corrected closed form.

    ``t = 1/(1 + exp(-u))`` with ``u = linspace(*u)`` (the logit spreads samples into
    both limits), ``d = linspace(*d)``, ``gamma = (nu1/(2 - nu1))^2`` for the listed nu1.
    """
    t = 1.0 / (1.0 + np.exp(-np.linspace(float(u[0]), float(u[1]), int(u[2]))))
    nu = np.asarray(nu1, dtype=float)
    grid = np.meshgrid(t, np.linspace(float(d[0]), float(d[1]), int(d[2])), (nu / (2.0 - nu)) ** 2, indexing="ij")
    return tuple(g.ravel() for g in grid)


def fraction_samples(problem: str, t, d, gamma, resolution: dict) -> np.ndarray:
    """F = ln(C/(C1 + C2)) by the accurate solver at compliance fractions ``t = C1/(C1 + C2)``.

    ``t`` in (0, 1), ``d``, ``gamma`` 1-d arrays of one length (gamma ignored for
    ``"normal"``): the samples the corrected closed form (:mod:`bindercontact.fastlaw.corrected`)
    is fitted to. ``resolution``: ``levels, order, grading, coarse`` of
    :func:`bindercontact.reduced.normal.accurate_operator` (normal) or ``order, grading,
    interior, base_levels, levels_per_decade, max_levels`` (tangential, levels per
    point by :func:`tangential_levels`).
    """
    choice("problem", problem, PROBLEMS)
    t, d, gamma = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (t, d, gamma)))
    eps = t / (limits.fraction_slope(problem, d) * (1.0 - t))
    s = np.log10(eps)
    if problem == "normal":
        op = normal.accurate_operator(*(resolution[k] for k in ("levels", "order", "grading", "coarse")))
        return np.array([normal_node_values([si], [di], op)[0, 0] for si, di in zip(s, d)])
    rule = {k: resolution[k] for k in ("base_levels", "levels_per_decade", "max_levels")}
    res = {k: resolution[k] for k in ("order", "grading", "interior")}
    return np.array([tangential_node_values([si], [di], [gi], {**res, "levels": tangential_levels(si, **rule)})[0, 0, 0]
                     for si, di, gi in zip(s, d, gamma)])


def piece_resolution(table: dict, p: int) -> dict:
    """The solver resolution a table used on piece ``p`` (keywords of its solver)."""
    choice("problem", str(table["problem"]), PROBLEMS)
    if str(table["problem"]) == "normal":
        return {k: table[k].item() for k in ("levels", "order", "grading", "coarse")}
    return {"levels": int(np.asarray(table["levels"])[p]),
            **{k: table[k].item() for k in ("order", "grading", "interior")}}


def write_table(path, table: dict) -> None:
    """Write the table arrays to ``path`` (.npz, compressed) atomically: temp name + os.replace."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".table-", suffix=".npz", dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez_compressed(fh, **{k: np.asarray(v) for k, v in table.items()})
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
