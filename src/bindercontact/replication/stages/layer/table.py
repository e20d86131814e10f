r"""The layer model at closed-form cost (:mod:`bindercontact.fastlaw.layer_interpolated`): its table and validation.

* :func:`layer_table_chunk_dataset`: q = ln(C_layer/C_reduced) and the layer bound
  (:func:`bindercontact.fastlaw.envelope.layer_bound`) at one chunk of the table's nodes
  (the node grid flattened in C order, split into ``n_chunks`` consecutive chunks).
* :func:`write_layer_table`: joins the chunks, takes the Chebyshev coefficients, sets
  the table's bound from seeded calibration points and writes the table file.
* :func:`layer_table_slice_dataset`: q and the layer bound at a seeded sample of the
  table's nodes (the slice of the rebuild that the default build recomputes).
* :func:`layer_table_validation_dataset`: the package tables against the layer model at
  held-out random points of the box (a seed not used to build them), and against the
  rebuilt slice of nodes.
* :func:`judge_layer_table_claims`: the verdicts.

The box is :data:`bindercontact.fastlaw.envelope.BOX` (ratio E1/M2 normal, G1/G2 tangential);
units a = 1, G2 = 1; all quantities dimensionless.
"""

from __future__ import annotations

import json
import time

import numpy as np
import xarray as xr

from bindercontact import __version__, chebyshev, moduli
from bindercontact.fastlaw import envelope, layer_interpolated
from bindercontact.fastlaw.layer_interpolated import AXES, Table, nu2_coordinate
from bindercontact.replication import claims, reproducibility, table_validation
from bindercontact.replication.table_build import write_table
from bindercontact.replication.timing import median_seconds

_ONE = {"units": "1"}
#: The nu2 axis per problem (:func:`bindercontact.fastlaw.layer_interpolated.nu2_coordinate`).
NU2_MAP = {"normal": "constrained", "tangential": "linear"}


def box(problem: str) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) of the box in the table's coordinates (:data:`~bindercontact.fastlaw.layer_interpolated.AXES`)."""
    b = envelope.BOX
    lo = [b["h0"][0], float(nu2_coordinate(b["nu2"][0], NU2_MAP[problem])), np.log10(b["ratio"][0]), b["d"][0],
          b["nu1"][0]]
    hi = [b["h0"][1], float(nu2_coordinate(b["nu2"][1], NU2_MAP[problem])), np.log10(b["ratio"][1]), b["d"][1],
          b["nu1"][1]]
    return np.array(lo, float), np.array(hi, float)


def physical(problem: str, coords) -> tuple:
    """(h0/a, nu2, ratio, d, nu1) from table coordinates (inverse of the nu2 map)."""
    h0, u, s, d, nu1 = coords
    nu2 = u if NU2_MAP[problem] == "linear" else (np.exp(u) - 1.0) / (2.0 * np.exp(u) - 1.0)
    return h0, nu2, 10.0 ** s, d, nu1


def _chunk_range(total: int, chunk: int, n_chunks: int) -> tuple[int, int]:
    if not 0 <= chunk < n_chunks:
        raise ValueError(f"chunk={chunk!r} is not allowed (allowed: 0 <= chunk < n_chunks={n_chunks})")
    edges = np.linspace(0, total, n_chunks + 1).round().astype(int)
    return int(edges[chunk]), int(edges[chunk + 1])


def nodes_at(problem: str, counts, node) -> list[np.ndarray]:
    """Table coordinates of the flat node indices ``node`` (C order) of the grid ``counts``
    (Chebyshev points, descending per axis)."""
    lo, hi = box(problem)
    axes = [chebyshev.to_interval(chebyshev.points(int(n)), lo[k], hi[k]) for k, n in enumerate(counts)]
    index = np.unravel_index(np.asarray(node, dtype=int), tuple(int(n) for n in counts))
    return [axes[k][index[k]] for k in range(len(axes))]


def layer_values(problem: str, coords) -> tuple[np.ndarray, np.ndarray]:
    """(q, layer bound) of the layer model at table coordinates (1-d arrays)."""
    C_red, C, est = envelope.reduced_and_layer(problem, *physical(problem, coords))
    return np.log(C / C_red), envelope.layer_bound(est)


def _node_dataset(problem, counts, node, title, **attrs) -> xr.Dataset:
    """q and the layer bound at the flat nodes ``node`` of the grid ``counts``, with the wall time."""
    t0 = time.perf_counter()
    q, b = layer_values(problem, nodes_at(problem, counts, node))
    return xr.Dataset(
        {"q": ("node", q, {**_ONE, "long_name": "ln(C_layer/C_reduced) at the node"}),
         "layer_bound": ("node", b, {**_ONE, "long_name": "layer model's bound 2 est + 1e-4 at the node"}),
         "seconds": ((), time.perf_counter() - t0, {"units": "s", "long_name": "wall time of the node solves"})},
        coords={"node": ("node", np.asarray(node, dtype=int), {**_ONE, "long_name": "flat node index (C order)"})},
        attrs={"title": title, "problem": problem, "counts": [int(n) for n in counts], **attrs})


def layer_table_chunk_dataset(problem, counts, chunk, n_chunks) -> xr.Dataset:
    """q and the layer bound at chunk ``chunk`` of ``n_chunks`` of the node grid ``counts``."""
    start, stop = _chunk_range(int(np.prod(counts)), int(chunk), int(n_chunks))
    return _node_dataset(problem, counts, np.arange(start, stop), f"Layer table nodes of the {problem} problem",
                         chunk=int(chunk), n_chunks=int(n_chunks))


def slice_nodes(counts, n_nodes: int, seed: int) -> np.ndarray:
    """``n_nodes`` distinct flat node indices (C order) of the grid ``counts``, seeded, ascending."""
    total = int(np.prod(counts))
    if not 1 <= int(n_nodes) <= total:
        raise ValueError(f"n_nodes={n_nodes!r} is not allowed (allowed: 1 <= n_nodes <= {total}, the nodes "
                         f"of the grid {tuple(int(n) for n in counts)})")
    return np.sort(np.random.default_rng(int(seed)).choice(total, int(n_nodes), replace=False))


def layer_table_slice_dataset(problem, counts, n_nodes, seed) -> xr.Dataset:
    """q and the layer bound at ``n_nodes`` seeded nodes (:func:`slice_nodes`) of the node grid ``counts``."""
    return _node_dataset(problem, counts, slice_nodes(counts, n_nodes, seed),
                         f"A seeded slice of the layer table nodes of the {problem} problem",
                         seed=int(seed), n_nodes=int(n_nodes))


def _law(problem: str, h0, nu2, ratio, d, nu1):
    """(C, bound) of the package's tabulated law at a = 1, G2 = 1 (E1 = ratio M2 normal, G1 = ratio)."""
    if problem == "normal":
        M2 = moduli.constrained_modulus(1.0, nu2)
        return layer_interpolated.normal_compliance_with_bound(ratio * M2, nu1, M2, h0=h0, d=d, a=1.0, nu2=nu2)
    return layer_interpolated.tangential_compliance_with_bound(ratio, nu1, 1.0, h0=h0, d=d, a=1.0, nu2=nu2)


def random_coordinates(problem: str, n_points: int, seed: int) -> list[np.ndarray]:
    """``n_points`` seeded points uniform in the box's table coordinates (log-uniform ratio)."""
    lo, hi = box(problem)
    rng = np.random.default_rng(int(seed))
    return [rng.uniform(lo[k], hi[k], int(n_points)) for k in range(len(AXES))]


def write_layer_table(*chunks: xr.Dataset, path, calibration_points, calibration_seed, factor, layer_margin) -> None:
    """The table file from the node chunks: coefficients, layer bound at the nodes, and
    ``table_bound`` = :func:`bindercontact.replication.table_validation.error_bound` (``factor`` times the
    largest |C_table/C_layer - 1| at ``calibration_points`` random points from ``calibration_seed``)."""
    problem = chunks[0].attrs["problem"]
    counts, grid_q, grid_b = node_grids(chunks)
    lo, hi = box(problem)
    # Node values in descending Chebyshev order per axis; the layer bound stored ascending (cell lookup).
    grid_b = grid_b[(slice(None, None, -1),) * len(counts)]
    t0 = time.perf_counter()
    arrays = {"problem": np.array(problem), "axes": np.array(AXES), "nu2_map": np.array(NU2_MAP[problem]),
              "lo": lo, "hi": hi, "counts": np.array(counts), "coefficients": chebyshev.coefficients(grid_q).ravel(),
              "layer_bound_nodes": grid_b.ravel(), "layer_margin": np.array(float(layer_margin)),
              "layer_factor": np.array(envelope.LAYER_FACTOR), "layer_floor": np.array(envelope.LAYER_FLOOR),
              "solver": np.array("layer (default resolution and modes)"), "version": np.array(__version__)}
    coords = random_coordinates(problem, calibration_points, calibration_seed)
    q_ref, _ = layer_values(problem, coords)
    err = np.abs(np.expm1(Table(arrays).q(coords) - q_ref))
    arrays |= {"table_bound": np.array(table_validation.error_bound(float(err.max()), factor)),
               "calibration_points": np.array(int(calibration_points)), "calibration_max": np.array(float(err.max())),
               "calibration_factor": np.array(float(factor)),
               "calibration_design": np.array(json.dumps({"seed": int(calibration_seed), "uniform": list(AXES)})),
               "build_seconds": np.array(float(sum(float(c.seconds) for c in chunks)) + time.perf_counter() - t0)}
    write_table(path, arrays)


def node_grids(chunks) -> tuple[tuple, np.ndarray, np.ndarray]:
    """(counts, q, layer bound) of one problem's node chunks joined, the grids in node order."""
    counts = tuple(int(n) for n in chunks[0].attrs["counts"])
    node = np.concatenate([c.node.values for c in chunks])
    if not np.array_equal(node, np.arange(int(np.prod(counts)))):
        raise ValueError(f"the chunks do not cover the node grid {counts} once, in order")
    q = np.concatenate([c.q.values for c in chunks]).reshape(counts)
    return counts, q, np.concatenate([c.layer_bound.values for c in chunks]).reshape(counts)


def slice_of(slices, problem: str) -> xr.Dataset:
    """The slice of ``problem`` among ``slices`` (:func:`layer_table_slice_dataset`)."""
    return next(c for c in slices if c.attrs["problem"] == problem)


def _package_difference(problem: str, table: Table, rebuilt: xr.Dataset) -> tuple[float, float]:
    """Largest |difference| of the package table's q and of its layer bound nodes from the
    rebuilt slice's, at the slice's nodes (inf, inf if its node grid is not the package's)."""
    counts = tuple(int(n) for n in rebuilt.attrs["counts"])
    if counts != table.counts:
        return np.inf, np.inf
    node = rebuilt.node.values
    ascending = tuple(n - 1 - i for n, i in zip(counts, np.unravel_index(node, counts)))  # the bound's order
    return (float(np.max(np.abs(table.q(nodes_at(problem, counts, node)) - rebuilt.q.values))),
            float(np.max(np.abs(table.layer_nodes[ascending] - rebuilt.layer_bound.values))))


def layer_table_validation_dataset(*slices: xr.Dataset, n_points, seed, timed_contacts, timed_repeats) -> xr.Dataset:
    """The package tables against the layer model at ``n_points`` random points per problem
    (``seed``), and against the rebuilt ``slices`` of nodes (:func:`layer_table_slice_dataset`,
    one per problem): Chebyshev interpolation is exact at its nodes, so the package table
    evaluated there must give the rebuilt q, and its layer bound nodes the rebuilt bound.

    Cost, in the same run: the layer model (with its estimate, as the chooser calls it)
    timed once over the held-out points; the tabulated law as the median of
    ``timed_repeats`` vectorized calls over the points repeated to at least
    ``timed_contacts`` contacts; both per point (s). Run single-threaded.
    """
    out = {}
    for problem in ("normal", "tangential"):
        packaged = layer_interpolated.load_table(problem)
        rebuilt = slice_of(slices, problem)
        diff_q, diff_bound = _package_difference(problem, packaged, rebuilt)
        coords = random_coordinates(problem, n_points, seed)
        h0, nu2, ratio, d, nu1 = physical(problem, coords)
        t0 = time.perf_counter()
        C_red, C_layer, est = envelope.reduced_and_layer(problem, h0, nu2, ratio, d, nu1)
        seconds = (time.perf_counter() - t0) / int(n_points)
        q_ref, b_ref = np.log(C_layer / C_red), envelope.layer_bound(est)
        C, bound = _law(problem, h0, nu2, ratio, d, nu1)
        many = [np.tile(np.asarray(v, float), -(-int(timed_contacts) // int(n_points)))
                for v in (h0, nu2, ratio, d, nu1)]
        table_seconds = median_seconds(lambda: _law(problem, *many), int(timed_repeats)) / many[0].size
        e2 = packaged.layer_bound(coords)
        dim = f"{problem}_point"
        out |= {
            f"{problem}_rel_error": (dim, C / C_layer - 1.0,
                                     {**_ONE, "long_name": "C_table/C_layer - 1 at held-out points"}),
            f"{problem}_table_bound": ((), packaged.table_bound, {**_ONE, "long_name": "table's bound e1"}),
            f"{problem}_layer_bound": (dim, b_ref, {**_ONE, "long_name": "layer bound 2 est + 1e-4 there"}),
            f"{problem}_layer_bound_tabulated": (dim, e2, {**_ONE, "long_name": "tabulated layer bound e2 there"}),
            f"{problem}_bound": (dim, bound, {**_ONE, "long_name": "stated bound e1 + e2 + e1 e2"}),
            f"{problem}_q": (dim, q_ref, {**_ONE, "long_name": "ln(C_layer/C_reduced)"}),
            f"{problem}_layer_seconds": ((), seconds, {"units": "s", "long_name": "layer model's time a point"}),
            f"{problem}_table_seconds": ((), table_seconds, {"units": "s", "long_name": "tabulated law's time a point "
                                                             f"(median of {int(timed_repeats)} calls at once)"}),
            f"{problem}_package_difference": ((), diff_q, {**_ONE, "long_name": "max |q difference| of the package "
                                                                       "table from the rebuilt slice of nodes"}),
            f"{problem}_package_bound_difference": ((), diff_bound, {**_ONE, "long_name": "max |layer bound node "
                                                                                "difference| from the rebuilt slice"}),
            f"{problem}_slice_nodes": ((), int(rebuilt.node.size), {**_ONE, "long_name": "nodes in the rebuilt slice"}),
            **{f"{problem}_{k}": (dim, np.asarray(v, float), {**_ONE, "long_name": k})
               for k, v in zip(("h0", "nu2", "ratio", "d", "nu1"), (h0, nu2, ratio, d, nu1))},
        }
    return xr.Dataset(out, attrs={"title": "Held-out validation of the layer tables", "seed": int(seed),
                                  "n_points": int(n_points)})


def judge_layer_table_claims(ds: xr.Dataset, path) -> list[dict]:
    """Verdicts on the layer tables (``ds``: :func:`layer_table_validation_dataset`)."""
    records = []
    for problem in ("normal", "tangential"):
        err = np.abs(ds[f"{problem}_rel_error"].values)
        e1 = float(ds[f"{problem}_table_bound"])
        use_l = ds[f"{problem}_layer_bound"].values / ds[f"{problem}_layer_bound_tabulated"].values
        diff = float(ds[f"{problem}_package_difference"])
        diff_b = float(ds[f"{problem}_package_bound_difference"])
        n_slice = int(ds[f"{problem}_slice_nodes"])
        ok = bool(np.all(err <= e1) and np.all(use_l <= 1.0) and diff <= reproducibility.LAYER_TABLE_Q
                  and diff_b <= reproducibility.LAYER_TABLE_BOUND)
        records.append(claims.judge(
            f"layer-table-{problem}",
            {"held-out points": int(err.size), "max |C_table/C_layer - 1|": float(err.max()), "table bound": e1,
             "max layer bound/tabulated": float(use_l.max()), "max stated bound": float(ds[f"{problem}_bound"].max()),
             "rebuilt nodes": n_slice, "package vs rebuilt nodes, q": diff,
             "package vs rebuilt nodes, layer bound": diff_b},
            claims.holds(ok), path,
            f"{problem}: at {err.size} held-out points |C_table/C_layer - 1| <= {err.max():.1e} "
            f"({np.sum(err > e1)} above the table's bound {e1:.0e}); the layer bound at most {use_l.max():.0%} of "
            f"its tabulated value; stated bound against elasticity at most "
            f"{float(ds[f'{problem}_bound'].max()):.2%}; "
            + (f"at {n_slice} nodes rebuilt from the layer model the package table gives q to {diff:.1e} (tolerance "
               f"{reproducibility.LAYER_TABLE_Q:.0e}) and its layer bound to {diff_b:.1e} (tolerance "
               f"{reproducibility.LAYER_TABLE_BOUND:.0e}): the spread over BLAS kernels times "
               f"{reproducibility.SAFETY:g}." if np.isfinite(diff) else
               "the package's node grid is not the rebuild's (config counts differ).")))
    rate = {p: 1.0 / float(ds[f"{p}_table_seconds"]) for p in ("normal", "tangential")}
    ratio = {p: float(ds[f"{p}_layer_seconds"] / ds[f"{p}_table_seconds"]) for p in ("normal", "tangential")}
    need = claims.criterion("layer-table-cost", "min_rate")
    records.append(claims.judge(
        "layer-table-cost",
        {"min evaluations/s": min(rate.values()), **{f"evaluations/s {p}": r for p, r in rate.items()},
         **{f"layer model/table time {p}": r for p, r in ratio.items()}},
        claims.holds(min(rate.values()) >= need), path,
        "; ".join(f"{p}: {rate[p]:.3g} evaluations/s, {ratio[p]:.3g} times the layer model's speed in the same run"
                  for p in ("normal", "tangential")) + "."))
    return records
