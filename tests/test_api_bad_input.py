"""The library's bad-input table: every public entry point rejects bad input up front.

Each row calls one public function with one bad argument and requires a ValueError
whose message names the parameter, the offending value and the allowed range (for
shape clashes: every parameter with its shape). Rows marked xfail are known defects
of the library, each described in its reason; they are strict, so a fix shows up as
an unexpected pass.
"""

import numpy as np
import pytest

from bindercontact import bond_springs, bridge, kernels
from bindercontact import closed_form as cf
from bindercontact.fem import normal as fem
from bindercontact.reduced import normal, tangential

NORMAL = dict(E1=70.0, nu1=0.2, E2=2.0, h0=0.25, d=0.25, a=1.0)
TANGENTIAL = dict(G1=30.0, nu1=0.2, G2=1.0, h0=0.25, d=0.25, a=1.0)
JOINT = dict(E1=70.0, nu1=0.2, G2=1.0, nu2=0.3, h0=0.25, d=0.25, a=1.0)
CLOSED_N = dict(E1=1.0, nu1=0.2, E2=1.0, h0=0.1, d=0.2, a=1.0)
CLOSED_T = dict(G1=1.0, nu1=0.2, G2=1.0, h0=0.1, d=0.2, a=1.0)
# A DEM user's bonds: three contacts, the bad entry of an array in the middle (index 1).
BOND = dict(E1=np.array([6e10, 6e10, 6e10]), nu1=0.2, G2=np.array([3e8, 5e8, 1e9]), nu2=0.4,
            a=np.array([2e-3, 4e-3, 8e-3]), h0=np.array([4e-5, 4e-4, 2e-3]), d=0.5)
BRIDGE = dict(R1=np.array([2e-3, 4e-3, 8e-3]), R2=np.array([2e-3, 4e-3, 8e-3]), gap=np.array([1e-5, 2e-5, 0.0]),
              volume=1e-10)
BASES = (NORMAL, TANGENTIAL, JOINT, CLOSED_N, CLOSED_T, BOND, BRIDGE)


def _same(base, value) -> bool:
    return isinstance(base, float) and isinstance(value, float) and base == value


def row(func, kwargs, *fragments, absent=(), defect=None):
    """One table row: ``func(**kwargs)`` must raise ValueError containing every fragment
    and none of ``absent``; ``defect`` marks a known library defect (strict xfail)."""
    bad = {k: v for k, v in kwargs.items() if not any(_same(b.get(k), v) for b in BASES)}
    name = f"{func.__module__.rsplit('.', 1)[-1]}.{func.__name__}:" + ",".join(
        f"{k}={np.shape(v) if np.ndim(v) else v!r}" for k, v in bad.items()
    )
    marks = [pytest.mark.xfail(strict=True, reason=defect)] if defect else []
    return pytest.param(func, kwargs, fragments, absent, id=name, marks=marks)


TABLE = [
    # ---------------------------------------------------------------- normal ----
    row(normal.compliance, NORMAL | dict(nu1=0.5), "nu1=", "0.5", "allowed: nu1 in (-1.0, 0.5)"),
    row(normal.compliance, NORMAL | dict(E1=np.nan), "E1=", "nan", "allowed: finite reals"),
    row(normal.compliance, NORMAL | dict(E2=np.inf), "E2=", "inf", "allowed: finite reals"),
    row(normal.compliance, NORMAL | dict(E2=0.0), "E2=", "0.0", "allowed: E2 > 0"),
    row(normal.compliance, NORMAL | dict(h0=-0.1), "h0=", "-0.1", "allowed: h0 > 0"),
    row(normal.compliance, NORMAL | dict(a=0.0), "a=", "0.0", "allowed: a > 0"),
    row(normal.compliance, NORMAL | dict(d=1.0), "d=", "1.0", "allowed: d in [0.0, 1.0)"),
    row(normal.compliance, NORMAL | dict(d=np.array([])), "d ", "empty array",
        "allowed: a scalar or a non-empty array"),
    row(normal.compliance, NORMAL | dict(E1="stiff"), "E1=", "'stiff'", "allowed: finite reals"),
    row(normal.compliance, NORMAL | dict(E1=np.ones(2), d=np.zeros(3)), "E1(2,)", "d(3,)", "do not broadcast"),
    row(normal.compliance, NORMAL | dict(method="galerkin"), "method=", "'galerkin'", "allowed: 'accurate'"),
    row(normal.compliance, NORMAL | dict(levels=0), "levels=", "0", "allowed: an integer >= 1"),
    row(normal.compliance, NORMAL | dict(order=2.5), "order=", "2.5", "allowed: an integer >= 2"),
    row(normal.compliance, NORMAL | dict(grading=1.5), "grading=", "1.5", "allowed: grading in (0.0, 1.0)"),
    row(normal.compliance, NORMAL | dict(tol=0.0), "tol=", "0.0", "allowed: tol > 0"),
    row(normal.compliance, NORMAL | dict(panels=4), "resolution=", "'panels'", "allowed: ['coarse'"),
    row(normal.compliance, NORMAL | dict(method="paper", levels=3), "resolution=", "'levels'", "allowed: ['M'"),
    row(normal.compliance, NORMAL | dict(method="paper", pz_rule="simpson"), "pz_rule=", "'simpson'",
        "allowed: 'exact', 'trapezoid', 'literal'"),
    row(normal.compliance, NORMAL | dict(method="paper", N=0), "N=", "0", "allowed: an integer >= 1"),
    row(normal.compliance, NORMAL | dict(strict="no"), "strict=", "'no'", "allowed:"),
    row(normal.compliance_with_error, NORMAL | dict(nu1=-1.0), "nu1=", "-1.0", "allowed: nu1 in (-1.0, 0.5)"),
    row(normal.solve, NORMAL | dict(E1=np.ones(2)), "solve()", "(2,)", "allowed: scalars"),
    row(normal.solve, NORMAL | dict(method="fast"), "method=", "'fast'", "allowed: 'accurate'"),
    # ------------------------------------------------------------ tangential ----
    row(tangential.compliance, TANGENTIAL | dict(G1=0.0), "G1=", "0.0", "allowed: G1 > 0"),
    row(tangential.compliance, TANGENTIAL | dict(nu1=0.5), "nu1=", "0.5", "allowed: nu1 in (-1.0, 0.5)"),
    row(tangential.compliance, TANGENTIAL | dict(model="tensor"), "model=", "'tensor'", "allowed: 'vector', 'scalar'"),
    row(tangential.compliance, TANGENTIAL | dict(h0=[]), "h0 ", "empty array",
        "allowed: a scalar or a non-empty array"),
    row(tangential.compliance, TANGENTIAL | dict(G1=np.ones(2), d=np.zeros(3)), "G1(2,)", "d(3,)", "do not broadcast"),
    row(tangential.compliance, TANGENTIAL | dict(h0=np.inf), "h0=", "inf", "allowed: finite reals"),
    row(tangential.solve, TANGENTIAL | dict(d=np.nan), "d=", "nan", "allowed: finite reals"),
    row(tangential.solve, TANGENTIAL | dict(modes=0), "modes=", "0", "allowed: an integer in [1, 24]"),
    row(tangential.solve, TANGENTIAL | dict(order=1), "order=", "1", "allowed: an integer in [2, 40]"),
    row(tangential.solve, TANGENTIAL | dict(levels=True), "levels=", "True", "allowed: an integer in [1, 60]"),
    row(tangential.solve, TANGENTIAL | dict(grading=1.0), "grading=", "1.0", "allowed: grading in (0.0, 1.0)"),
    row(tangential.solve, TANGENTIAL | dict(tol=-1.0), "tol=", "-1.0", "allowed: tol > 0"),
    row(tangential.solve, TANGENTIAL | dict(panels=3), "option(s)", "'panels'", "allowed: levels, order"),
    row(tangential.solve, TANGENTIAL | dict(G1=np.ones(2)), "solve", "scalar parameters", "compliance() for arrays"),
    # ----------------------------------------------------------- closed form ----
    row(cf.normal_compliance, CLOSED_N | dict(estimate="mean"), "estimate=", "'mean'", "allowed: 'best'"),
    row(cf.normal_compliance, CLOSED_N | dict(estimate="upper", H_source="fit"), "H_source=", "'fit'",
        "allowed: 'integral', 'paper'"),
    row(cf.normal_compliance, CLOSED_N | dict(H_source="fit"), "H_source=", "'fit'", "allowed: 'integral', 'paper'"),
    row(cf.normal_compliance, CLOSED_N | dict(E1=np.ones(2), E2=np.ones(3)), "E1(2,)", "E2(3,)", "do not broadcast"),
    row(cf.normal_compliance, CLOSED_N | dict(nu1=-2.0), "nu1=", "-2.0", "allowed: nu1 in (-1.0, 0.5)"),
    row(cf.tangential_compliance, CLOSED_T | dict(G2=-1.0), "G2=", "-1.0", "allowed: G2 > 0"),
    row(cf.tangential_compliance, CLOSED_T | dict(nu1=np.inf), "nu1=", "inf", "allowed: finite reals"),
    row(cf.tangential_compliance, CLOSED_T | dict(G1=np.ones(2), G2=np.ones(3)), "G1(2,)", "G2(3,)",
        "do not broadcast"),
    row(cf.X, dict(d=-0.1), "d=", "-0.1", "allowed: d in [0.0, 1.0)"),
    row(cf.H, dict(d=0.1, source="table"), "source=", "'table'", "allowed: 'integral', 'paper'"),
    row(cf.H_integral, dict(d=0.1, kernel="bad"), "kernel=", "'bad'", "allowed: 'exact', 'approx'"),
    row(cf.H_integral, dict(d=0.1, levels=0), "levels=", "0", "allowed:"),
    row(cf.H_integral, dict(d=0.1, n=0), "n=", "0", "allowed:"),
    row(cf.f_profile, dict(rho=2.0, d=0.1), "rho=", "2.0", "allowed: rho in [0.0, 1.0]"),
    row(cf.f_profile, dict(rho=np.zeros(2), d=np.zeros(3)), "rho(2,)", "d(3,)", "do not broadcast"),
    row(cf.f_profile, dict(rho=0.5, d=0.1, levels=0), "levels=", "0", "allowed:"),
    row(cf.b1, dict(d=1.0), "d=", "1.0", "allowed: d in [0.0, 1.0)"),
    row(cf.b2, dict(d=np.nan), "d=", "nan", "allowed: finite reals"),
    row(cf.f_bounds, dict(d=[]), "d ", "empty array", "allowed: a scalar or a non-empty array"),
    # --------------------------------------------------------------- kernels ----
    row(kernels.ring_integral, dict(k=1.0), "k=", "1.0", "allowed: k in [0.0, 1.0)"),
    row(kernels.ring_integral, dict(k=np.nan), "k=", "nan", "allowed: finite reals"),
    row(kernels.ring_integral, dict(k=[]), "k ", "empty array", "allowed: a scalar or a non-empty array"),
    row(kernels.ring_integral, dict(k=None, one_minus_k=0.0), "one_minus_k=", "0.0",
        "allowed: one_minus_k in (0.0, 1.0]"),
    row(kernels.ring_integral_approx, dict(k=0.5, form="printed"), "form=", "'printed'",
        "allowed: 'intended', 'transcribed'"),
    row(kernels.J1, dict(k=-0.1), "k=", "-0.1", "allowed: k in [0.0, 1.0)"),
    row(kernels.J2, dict(k=np.inf), "k=", "inf", "allowed: finite reals"),
    row(kernels.ring_kernel, dict(r=-1.0, rho=0.5), "r=", "-1.0", "allowed:"),
    row(kernels.ring_kernel, dict(r=np.nan, rho=0.5), "r=", "nan", "allowed:"),
    row(kernels.ring_kernel, dict(r=[], rho=0.5), "r ", "empty array", "allowed:"),
    row(kernels.ring_kernel, dict(r=np.zeros(2), rho=np.zeros(3)), "r(2,)", "rho(3,)", "do not broadcast"),
    # ------------------------------------------------------------------- FEM ----
    row(fem.normal_compliance, JOINT | dict(nu2=0.5), "nu2=", "0.5", "allowed: nu2 in (-1.0, 0.5)"),
    row(fem.normal_compliance, JOINT | dict(E1=np.nan), "E1=", "nan", "allowed: E1 > 0, or inf"),
    row(fem.normal_compliance, JOINT | dict(E1=-np.inf), "E1=", "-inf", "allowed:", absent=("finite reals",)),
    row(fem.normal_compliance, JOINT | dict(G2=0.0), "G2=", "0.0", "allowed: G2 > 0"),
    row(fem.normal_compliance, JOINT | dict(h0=-1.0), "h0=", "-1.0", "allowed: h0 > 0"),
    row(fem.normal_compliance, JOINT | dict(d=[]), "d ", "empty array", "allowed: a scalar or a non-empty array"),
    row(fem.normal_compliance, JOINT | dict(h0=np.full(2, 0.1), d=np.zeros(3)), "h0(2,)", "d(3,)", "do not broadcast"),
    row(fem.normal_compliance, JOINT | dict(grading=0.0), "grading=", "0.0", "allowed: grading in (0.0, 1.0]"),
    row(fem.normal_compliance, JOINT | dict(L=5.0), "L=", "5.0", "allowed: L in [10.0, 1000000.0]"),
    row(fem.normal_compliance, JOINT | dict(n_layer=0), "n_layer=", "0", "allowed: an integer in [1, 64]"),
    row(fem.normal_compliance, JOINT | dict(mesh="fine"), "key(s)", "'mesh'", "allowed: grading, h_min, n_layer, L"),
    row(fem.normal_compliance_with_error, JOINT | dict(grading=2.0), "grading=", "2.0",
        "allowed: grading in (0.0, 1.0]"),
    row(fem.solve, JOINT | dict(h0=np.full(2, 0.1)), "h0", "(2,)", "allowed: scalars"),
    row(fem.solve_punch, dict(E1=np.ones(2), nu1=0.2, a=1.0), "E1", "(2,)", "allowed: scalars"),
    row(fem.punch_compliance, dict(E1=1.0, nu1=0.2, a=1.0, interface="glued"), "interface=", "'glued'",
        "allowed: 'frictionless', 'bonded'"),
    row(fem.punch_compliance, dict(E1=np.ones(2), nu1=np.full(3, 0.2), a=1.0), "E1(2,)", "nu1(3,)", "do not broadcast"),
    row(fem.constrained_modulus, dict(G=1.0, nu=0.5), "nu=", "0.5", "allowed: nu in (-1.0, 0.5)"),
    # ---------------------------------------------------- bond_springs, bridge ----
    row(bond_springs, BOND | dict(nu1=np.array([0.2, 0.7, 0.2])), "nu1=0.7 at index 1",
        "allowed: nu1 in (-1.0, 0.5)"),
    row(bond_springs, BOND | dict(nu2=np.array([0.3, 0.5, 0.4])), "nu2=0.5 at index 1",
        "allowed: nu2 in (-1.0, 0.5)"),
    row(bond_springs, BOND | dict(G2=np.array([3e8, -1.0, 1e9])), "G2=-1.0 at index 1", "allowed: G2 > 0"),
    row(bond_springs, BOND | dict(E1=np.array([6e10, np.nan, 6e10])), "E1=nan at index 1", "allowed: finite reals"),
    row(bond_springs, BOND | dict(h0=np.array([4e-5, 0.0, 2e-3])), "h0=0.0 at index 1", "allowed: h0 > 0"),
    row(bond_springs, BOND | dict(a=np.array([[2e-3, 4e-3], [np.inf, 8e-3]])), "a=inf at index (1, 0)",
        "allowed: finite reals"),
    row(bond_springs, BOND | dict(d=np.array([0.5, 1.0, 0.5])), "d=1.0 at index 1", "allowed: d in [0.0, 1.0)"),
    row(bond_springs, BOND | dict(rtol=0.0), "rtol=0.0", "allowed: rtol in (0, 1)"),
    row(bond_springs, BOND | dict(rtol=1.5), "rtol=1.5", "allowed: rtol in (0, 1)"),
    row(bond_springs, BOND | dict(rtol=np.nan), "rtol=nan", "allowed: rtol in (0, 1)"),
    row(bond_springs, BOND | dict(d=None), "exactly one of d=", "or R=", "d=None, R=None"),
    row(bond_springs, BOND | dict(R=5e-3), "exactly one of d=", "or R="),
    row(bond_springs, BOND | dict(d=None, R=np.array([5e-3, 1e-3, 1e-2]), rtol=None), "a=0.004 at index 1",
        "allowed: 0 < a <= R = 0.001"),
    row(bond_springs, BOND | dict(d=None, R=5e-3, h0=np.array([0.0, -1e-4, 0.0]), rtol=None),
        "h0=-0.0001 at index 1", "allowed: h0 >= 0"),
    row(bond_springs, BOND | dict(d=None, R=5e-3), "rtol=0.01 is not allowed with R=", "allowed: rtol=None"),
    row(bond_springs, BOND | dict(G2=np.ones(2)), "G2(2,)", "do not broadcast"),
    row(bond_springs, BOND | dict(allow_fem="yes"), "allow_fem=", "'yes'", "allowed: True or False"),
    row(bridge, BRIDGE | dict(gap=np.array([1e-5, -1e-6, 0.0])), "gap=-1e-06 at index 1", "allowed: gap >= 0"),
    row(bridge, BRIDGE | dict(R1=np.array([2e-3, 0.0, 8e-3])), "R1=0.0 at index 1", "allowed: R1 > 0"),
    row(bridge, BRIDGE | dict(volume=np.array([1e-10, np.nan, 1e-10])), "volume=nan at index 1",
        "allowed: finite reals"),
    row(bridge, BRIDGE | dict(volume=None), "exactly one of volume=", "or a=", "volume=None, a=None"),
    row(bridge, BRIDGE | dict(a=1e-3), "exactly one of volume=", "or a="),
    row(bridge, BRIDGE | dict(volume=None, a=np.array([1e-3, 5e-3, 1e-3])), "a=0.005 at index 1",
        "allowed: a <= R_eq", "0.004"),
    row(bridge, BRIDGE | dict(d_max=-0.5), "d_max=", "-0.5", "allowed: d_max > 0"),
    row(bridge, BRIDGE | dict(R2=np.ones(2)), "R2(2,)", "do not broadcast"),
]


@pytest.mark.parametrize("func,kwargs,fragments,absent", TABLE)
def test_bad_input_is_named(func, kwargs, fragments, absent):
    with pytest.raises(ValueError) as info:
        func(**kwargs)
    message = str(info.value)
    missing = [f for f in fragments if f not in message]
    assert not missing, f"message {message!r} lacks {missing}"
    wrong = [f for f in absent if f in message]
    assert not wrong, f"message {message!r} states {wrong}"


def test_table_covers_the_required_kinds():
    """NaN, inf, shape clashes, empty arrays, ranges, moduli, lengths, names, resolutions."""
    kinds = {
        "nan": lambda kw, fr: any(isinstance(v, float) and np.isnan(v) for v in kw.values()),
        "inf": lambda kw, fr: any(isinstance(v, float) and np.isinf(v) for v in kw.values()),
        "shapes": lambda kw, fr: "do not broadcast" in fr,
        "empty": lambda kw, fr: "empty array" in fr,
        "nu1 range": lambda kw, fr: "nu1=" in fr,
        "d range": lambda kw, fr: "d=" in fr,
        "moduli": lambda kw, fr: any(f in fr for f in ("E1=", "E2=", "G1=", "G2=")),
        "lengths": lambda kw, fr: any(f in fr for f in ("h0=", "a=")),
        "names": lambda kw, fr: any(f in fr for f in ("method=", "model=", "estimate=", "form=", "kernel=")),
        "resolution": lambda kw, fr: any(f in fr for f in ("levels=", "modes=", "grading=", "resolution=",
                                                            "option(s)", "key(s)")),
    }
    passing = [p.values for p in TABLE if not p.marks]
    assert len(passing) >= 15
    for kind, test in kinds.items():
        assert any(test(kw, fr) for _, kw, fr, _ in passing), kind
