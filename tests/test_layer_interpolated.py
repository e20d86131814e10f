"""The layer model at closed-form cost (bindercontact.fastlaw.layer_interpolated) against the layer model."""

import numpy as np
import pytest

from bindercontact import moduli
from bindercontact.fastlaw import envelope, interpolated
from bindercontact.fastlaw import layer_interpolated as li
from bindercontact.replication import reproducibility
from bindercontact.replication.stages.layer import table as lt

PROBLEMS = ("normal", "tangential")


def _law(problem, h0, nu2, ratio, d, nu1, a=1.0, G2=1.0):
    """(C, bound) of the tabulated law at physical inputs (G2 = 1 unless given)."""
    if problem == "normal":
        M2 = moduli.constrained_modulus(G2, nu2)
        return li.normal_compliance_with_bound(ratio * M2, nu1, M2, h0=h0 * a, d=d, a=a, nu2=nu2)
    return li.tangential_compliance_with_bound(ratio * G2, nu1, G2, h0=h0 * a, d=d, a=a, nu2=nu2)


@pytest.mark.parametrize("problem", PROBLEMS)
def test_table_box_is_the_layer_models_validated_box(problem):
    t = li.load_table(problem)
    lo, hi = lt.box(problem)
    np.testing.assert_array_equal(t.lo, lo)
    np.testing.assert_array_equal(t.hi, hi)
    h0, nu2, ratio, d, nu1 = lt.physical(problem, [np.array([x, y]) for x, y in zip(lo, hi)])
    for k, v in zip(("h0", "nu2", "ratio", "d", "nu1"), (h0, nu2, ratio, d, nu1)):
        np.testing.assert_allclose(v, envelope.BOX[k], rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("problem", PROBLEMS)
def test_heldout_points_within_the_tables_bound(problem):
    """Fresh random points of the box (a seed used neither for the nodes, the calibration
    nor the pipeline's validation): the table within its bound of the layer model."""
    coords = lt.random_coordinates(problem, 4, 31)
    q_ref, b_ref = lt.layer_values(problem, coords)
    h0, nu2, ratio, d, nu1 = lt.physical(problem, coords)
    C, bound = _law(problem, h0, nu2, ratio, d, nu1)
    t = li.load_table(problem)
    assert np.all(np.abs(np.expm1(t.q(coords) - q_ref)) <= t.table_bound)
    assert np.all(b_ref <= t.layer_bound(coords))
    assert np.all(np.isfinite(bound)) and np.all(bound >= t.table_bound)
    np.testing.assert_allclose(C * np.exp(q_ref - t.q(coords)),
                               envelope.reduced_and_layer(problem, h0, nu2, ratio, d, nu1)[1], rtol=1e-10)


@pytest.mark.regeneration
@pytest.mark.parametrize("problem", PROBLEMS)
def test_package_nodes_regenerate_from_the_layer_solver(problem):
    """A few nodes of the package table recomputed by the layer model: the interpolant passes
    through them (Chebyshev interpolation is exact at its nodes) and the tabulated layer bound
    is the solver's there, so the table and the solver cannot drift apart. Tolerances: the
    spread over BLAS kernels (:mod:`bindercontact.replication.reproducibility`)."""
    t = li.load_table(problem)
    index = lt.slice_nodes(t.counts, 3, 5)
    coords = lt.nodes_at(problem, t.counts, index)
    q, b = lt.layer_values(problem, coords)
    np.testing.assert_allclose(t.q(coords), q, rtol=0, atol=reproducibility.LAYER_TABLE_Q)
    flat = np.unravel_index(index, t.counts)
    ascending = tuple(n - 1 - i for n, i in zip(t.counts, flat))  # the bound is stored ascending
    np.testing.assert_allclose(t.layer_nodes[ascending], b, rtol=0, atol=reproducibility.LAYER_TABLE_BOUND)


@pytest.mark.parametrize("problem", PROBLEMS)
def test_value_is_reduced_model_times_exp_q_and_scales(problem):
    h0, nu2, ratio, d, nu1 = 0.1, 0.3, 2.0, 0.4, 0.2
    C, _ = _law(problem, h0, nu2, ratio, d, nu1)
    t = li.load_table(problem)
    q = t.q(li.table_coordinates(h0, nu2, ratio, d, nu1, t.nu2_map))
    if problem == "normal":
        M2 = moduli.constrained_modulus(1.0, nu2)
        C_red = interpolated.normal_compliance(ratio * M2, nu1, M2, h0=h0, d=d, a=1.0)
    else:
        C_red = interpolated.tangential_compliance(ratio, nu1, 1.0, h0=h0, d=d, a=1.0)
    np.testing.assert_allclose(C, C_red * np.exp(q), rtol=1e-14)
    # C a G2 depends on the dimensionless inputs only
    C2, b2 = _law(problem, h0, nu2, ratio, d, nu1, a=3e-3, G2=2e9)
    np.testing.assert_allclose(C2 * 3e-3 * 2e9, C, rtol=1e-12)


@pytest.mark.parametrize("problem", PROBLEMS)
def test_outside_the_box_the_bound_is_nan_and_C_is_returned(problem):
    h0 = np.array([0.1, 0.5, 0.1, 0.1, 0.1])
    nu2 = np.array([0.3, 0.3, 0.49, 0.3, 0.3])
    ratio = np.array([1.0, 1.0, 1.0, 1e3, 1.0])
    d = np.array([0.4, 0.4, 0.4, 0.4, 0.95])
    C, bound = _law(problem, h0, nu2, ratio, d, 0.2)
    assert np.isfinite(bound[0]) and np.all(np.isnan(bound[1:]))
    assert np.all(np.isfinite(C) & (C > 0))


@pytest.mark.parametrize("problem", PROBLEMS)
def test_q_is_small_for_thin_binders(problem):
    """The layer model's corrections (free edge, interface shear) fade as h0/a -> 0: over a
    grid of the other four axes, max |q| grows with h0/a, and at the thinnest binder of the
    box it is an order of magnitude below its value at the thickest."""
    t = li.load_table(problem)
    grid = np.meshgrid(*[np.linspace(lo, hi, 5) for lo, hi in zip(t.lo[1:], t.hi[1:])], indexing="ij")
    worst = [np.abs(t.q([np.full(grid[0].shape, h), *grid])).max() for h in (0.01, 0.05, 0.1, 0.25)]
    assert np.all(np.diff(worst) > 0) and worst[0] < 0.1 * worst[-1]


def test_broadcasting_and_scalars():
    C, b = li.normal_compliance_with_bound(10.0, [[0.1], [0.3]], 2.0, h0=[0.05, 0.1, 0.2], d=0.3, a=1.0, nu2=0.25)
    assert C.shape == b.shape == (2, 3)
    C, b = li.tangential_compliance_with_bound(3.0, 0.2, 1.0, h0=0.1, d=0.3, a=1.0, nu2=0.25)
    assert np.ndim(C) == np.ndim(b) == 0 and isinstance(float(C), float)
    assert li.tangential_compliance(3.0, 0.2, 1.0, h0=0.1, d=0.3, a=1.0, nu2=0.25) == C


@pytest.mark.parametrize("kw, name", [({"nu2": 0.5}, "nu2"), ({"h0": -1.0}, "h0"), ({"d": 1.0}, "d"),
                                      ({"E1": 0.0}, "E1"), ({"nu1": -1.0}, "nu1"), ({"a": np.nan}, "a")])
def test_bad_input_names_the_value(kw, name):
    args = {"E1": 1.0, "nu1": 0.2, "E2": 1.0, "h0": 0.1, "d": 0.2, "a": 1.0, "nu2": 0.3} | kw
    with pytest.raises(ValueError, match=name):
        li.normal_compliance_with_bound(**args)


def test_shapes_that_do_not_broadcast_are_refused():
    with pytest.raises(ValueError, match="broadcast"):
        li.tangential_compliance_with_bound(1.0, 0.2, 1.0, h0=[0.1, 0.2], d=0.2, a=1.0, nu2=[0.1, 0.2, 0.3])
