"""Every public entry point against bad and extreme values: one contract for all.

A call either returns finite, positive compliances (and finite bounds where it states
one), or raises one ValueError whose message names what is wrong and the allowed range
(naming the parameter, and for an array the index of the bad element). No other
exception, no warning before it (warnings are errors here), no NaN, inf, zero, negative
or subnormal compliance returned. Classes of values, per parameter:

* ``BAD_TYPES``: bools, strings (numeric ones too), None, complex: a ValueError naming
  the parameter and the value;
* ``BAD_VALUES``: NaN, inf, zero, negative (range errors): a ValueError naming the
  parameter;
* ``EXTREMES``: 1e300 and 1e-300 for moduli and lengths, d at 1e-300 and just below 1,
  Poisson ratios just inside (-1, 0.5): the value or a clear error;
* ``MIXED``: an array of a good and a bad entry: a ValueError naming the parameter and
  index 1 (scalar-only laws: naming the parameter's shape).

The layer models and FEM compute at their extremes only where they accept the input;
the cases that solve by FEM are marked slow. The command line: exit status 2 with one
line on stderr naming the problem, no traceback and no warning, or exit 0.
"""

import math
import subprocess
import sys
import warnings

import numpy as np
import pytest

from bindercontact import closed_form as cf
from bindercontact import contact_law
from bindercontact.cli import parser as cli
from bindercontact.errors import ToleranceWarning
from bindercontact.fastlaw import corrected, interpolated, layer_interpolated
from bindercontact.fem import normal as fem
from bindercontact.grains import law as grain_law
from bindercontact.layer import normal as layer
from bindercontact.layer import tangential as layer_tangential
from bindercontact.reduced import normal, spheres, tangential

# ------------------------------------------------------------ the entry points ---
N_BASE = dict(E1=70e9, nu1=0.2, E2=2e9, h0=1e-4, d=0.25, a=1e-3)
T_BASE = dict(G1=29e9, nu1=0.2, G2=6e8, h0=1e-4, d=0.25, a=1e-3)
LAYER_N = dict(E1=70e9, nu1=0.2, G2=6e8, nu2=0.3, h0=1e-4, d=0.25, a=1e-3)
LAYER_T = dict(G1=29e9, nu1=0.2, G2=6e8, nu2=0.3, h0=1e-4, d=0.25, a=1e-3)
GRAIN_N = dict(E1=96e9, nu1=0.064, E2=20e9, R=1e-4, a=3e-5, h0=0.0)
GRAIN_T = dict(G1=44e9, nu1=0.064, G2=9e9, R=1e-4, a=3e-5, h0=0.0)
SPHERE_N = dict(E1=96e9, nu1=0.064, E2=20e9, R=1e-4, a=3e-5, h0=1e-6)


def _values(result):
    """The compliances (and stated bounds) a call returned, as float arrays."""
    if isinstance(result, contact_law.ChosenLaw):
        return [result.compliance, result.stiffness, result.error], []
    if isinstance(result, (contact_law.NormalLaw, contact_law.TangentialLaw, grain_law.GrainLaw)):
        d = result.as_dict()
        return [d["accurate"]["compliance"], d["closed_form"]["best"], d["spring_stiffness"]["accurate"],
                d["spring_stiffness"]["closed_form_best"]], []
    if isinstance(result, tuple):
        return [result[0]], [result[1]]
    return [result], []


#: name -> (callable, base keyword arguments, vectorized, returns an error estimate/bound second)
ENTRY_POINTS = {
    "closed_form.normal best": (lambda **k: cf.normal_compliance(**k, estimate="best"), N_BASE, True),
    "closed_form.normal upper": (lambda **k: cf.normal_compliance(**k, estimate="upper"), N_BASE, True),
    "closed_form.tangential best": (lambda **k: cf.tangential_compliance(**k, estimate="best"), T_BASE, True),
    "interpolated.normal": (interpolated.normal_compliance_with_bound, N_BASE, True),
    "interpolated.tangential": (interpolated.tangential_compliance_with_bound, T_BASE, True),
    "corrected.normal": (corrected.normal_compliance_with_bound, N_BASE, True),
    "corrected.tangential": (corrected.tangential_compliance_with_bound, T_BASE, True),
    "normal.compliance_with_error": (lambda **k: normal.compliance_with_error(**k)[:2], N_BASE, True),
    "tangential.compliance": (tangential.compliance, T_BASE, True),
    "layer.normal": (layer.normal_compliance_with_error, LAYER_N, True),
    "layer_tangential": (layer_tangential.tangential_compliance_with_error, LAYER_T, True),
    "layer_interpolated.normal": (layer_interpolated.normal_compliance_with_bound, N_BASE | dict(nu2=0.3), True),
    "layer_interpolated.tangential": (layer_interpolated.tangential_compliance_with_bound, T_BASE | dict(nu2=0.3),
                                      True),
    "contact_law.normal rtol": (lambda **k: contact_law.normal(**k, nu2=0.3, rtol=0.01), N_BASE, True),
    "contact_law.tangential rtol": (lambda **k: contact_law.tangential(**k, nu2=0.3, rtol=0.01), T_BASE, True),
    "contact_law.normal_law": (contact_law.normal_law, N_BASE, False),
    "contact_law.tangential_law": (contact_law.tangential_law, T_BASE, False),
    "grain_law.normal": (grain_law.normal_grain_law, GRAIN_N, False),
    "grain_law.tangential": (grain_law.tangential_grain_law, GRAIN_T, False),
    "spheres.normal": (spheres.normal_compliance_with_error, SPHERE_N, True),
    "fem.normal": (fem.normal_compliance_with_error, LAYER_N, True),
    "fem.tangential": (fem.tangential_compliance_with_error, LAYER_T, True),
}

#: Entry points whose stated bound is NaN where it is unknown (documented: outside the
#: layer model's validated box); their compliances must still be finite.
UNKNOWN_BOUND_IS_NAN = {"layer_interpolated.normal", "layer_interpolated.tangential"}

#: Entry points whose extremes may solve by FEM (seconds a case): slow.
FEM_CALLERS = {"fem.normal", "fem.tangential", "contact_law.normal rtol", "contact_law.tangential rtol"}


MODULI = {"E1", "E2", "G1", "G2"}
LENGTHS = {"h0", "a", "R"}
POISSON = {"nu1", "nu2"}

BAD_TYPES = [True, "7e10", None, 1 + 2j]
BAD_VALUES = {"modulus": [np.nan, -np.inf, 0.0, -1.0], "length": [np.nan, np.inf, 0.0, -1e-3],
              "poisson": [np.nan, 0.5, -1.0, 2.0], "d": [np.nan, 1.0, -1e-300]}
EXTREMES = {"modulus": [1e300, 1e-300], "length": [1e300, 1e-300], "poisson": [-1.0 + 1e-12, 0.5 - 1e-12],
            "d": [1e-300, 1.0 - 1e-16]}


def _kind(param):
    if param in MODULI:
        return "modulus"
    if param in LENGTHS:
        return "length"
    return "poisson" if param in POISSON else "d"


def _cases(values_of):
    out = []
    for name, (_, base, _) in ENTRY_POINTS.items():
        for param in base:
            if param == "h0" and name.startswith("grain_law"):
                kind = "length"  # h0 >= 0 for grains: zero is allowed
            else:
                kind = _kind(param)
            for value in values_of(kind, name, param):
                marks = [pytest.mark.slow] if (name in FEM_CALLERS and values_of is _extremes) else []
                out.append(pytest.param(name, param, value, id=f"{name}:{param}={value!r}", marks=marks))
    return out


def _bad_types(kind, name, param):
    return BAD_TYPES


def _bad_values(kind, name, param):
    values = BAD_VALUES[kind]
    if (name.startswith("grain_law") or name.startswith("spheres")) and param == "h0":
        return [v for v in values if v != 0.0]  # touching grains: h0 = 0 is allowed
    if param in ("E1", "G1") and (name.startswith("layer") or name.startswith("fem")):
        return [v for v in values if not (isinstance(v, float) and math.isinf(v))]  # -inf only: +inf is rigid
    return values


def _extremes(kind, name, param):
    return EXTREMES[kind]


def _call(name, **changes):
    """Call an entry point with warnings as errors, but for ToleranceWarning: the documented
    flag of an accurate solver's value whose estimate exceeds its tolerance."""
    func, base, _ = ENTRY_POINTS[name]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", ToleranceWarning)
        return func(**(base | changes))


def _assert_clear(message, *fragments):
    assert "allowed" in message, message
    for f in fragments:
        assert f in message, f"{message!r} lacks {f!r}"
    assert "\n" not in message


def _assert_value_or_clear_error(name, **changes):
    try:
        result = _call(name, **changes)
    except ValueError as exc:
        _assert_clear(str(exc))
        return
    values, bounds = _values(result)
    for v in values:
        v = np.asarray(v, dtype=float)
        assert np.all(np.isfinite(v)) and np.all(v >= np.finfo(float).tiny), (name, changes, v)
    for b in bounds:
        b = np.asarray(b, dtype=float)
        if name in UNKNOWN_BOUND_IS_NAN:
            b = b[~np.isnan(b)]
        assert np.all(np.isfinite(b)) and np.all(b >= 0), (name, changes, b)


# ------------------------------------------------------------------ the library ---
@pytest.mark.timeout(60)
@pytest.mark.parametrize("name, param, value", _cases(_bad_types))
def test_bad_type_is_named(name, param, value):
    with pytest.raises(ValueError) as err:
        _call(name, **{param: value})
    _assert_clear(str(err.value), f"{param}=", repr(value))


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name, param, value", _cases(_bad_values))
def test_bad_value_is_named(name, param, value):
    with pytest.raises(ValueError) as err:
        _call(name, **{param: value})
    _assert_clear(str(err.value), param)


@pytest.mark.timeout(300)
@pytest.mark.parametrize("name, param, value", _cases(_extremes))
def test_extreme_value_gives_a_value_or_a_clear_error(name, param, value):
    _assert_value_or_clear_error(name, **{param: value})


def _mixed(kind):
    good = {"modulus": 1e9, "length": 1e-4, "poisson": 0.2, "d": 0.25}[kind]
    return [[good, BAD_VALUES[kind][0]], [good, True], [good, "1e9"]]


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name, param, value", _cases(lambda kind, name, param: _mixed(kind)))
def test_array_mixing_good_and_bad_entries_names_the_index(name, param, value):
    vectorized = ENTRY_POINTS[name][2]
    with pytest.raises(ValueError) as err:
        _call(name, **{param: value})
    message = str(err.value)
    if vectorized:
        _assert_clear(message, param, "at index 1")
    else:  # a scalar law: the bad element or the array itself is named
        _assert_clear(message, param)
        assert "at index 1" in message or "(2,)" in message, message


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name", ["contact_law.normal_law", "contact_law.tangential_law", "grain_law.normal",
                                  "grain_law.tangential"])
@pytest.mark.parametrize("param", ["nu1", "a"])
def test_scalar_laws_refuse_arrays_by_name(name, param):
    base = ENTRY_POINTS[name][1]
    with pytest.raises(ValueError) as err:
        _call(name, **{param: [base[param], base[param]]})
    _assert_clear(str(err.value), param, "(2,)", "scalars")


@pytest.mark.parametrize("rtol", [True, 2, 1.0, 0.0, -0.01, "abc", "0.01", np.nan, [0.01]])
def test_rtol_is_a_real_tolerance_below_one(rtol):
    with pytest.raises(ValueError) as err:
        contact_law.normal(**N_BASE, nu2=0.3, rtol=rtol)
    _assert_clear(str(err.value), "rtol=")


@pytest.mark.parametrize("with_fem", ["no", 1, 0, None])
def test_with_fem_is_a_flag(with_fem):
    with pytest.raises(ValueError) as err:
        contact_law.normal_law(**{k: N_BASE[k] for k in ("E1", "nu1", "E2", "a", "h0", "d")}, nu2=0.3,
                               with_fem=with_fem)
    _assert_clear(str(err.value), "with_fem=")


# ------------------------------------------------------- the cases ---
@pytest.mark.parametrize("a", [1e300, 1e-300])
@pytest.mark.parametrize("law", [interpolated.normal_compliance, corrected.normal_compliance,
                                 interpolated.tangential_compliance, corrected.tangential_compliance])
def test_fast_laws_never_underflow_to_zero(law, a):
    """a = 1e300: C ~ 7e-312 is subnormal (4 digits left) or 0.0: refused, not returned."""
    with pytest.raises(ValueError) as err:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            law(70e9, 0.2, 2e9, h0=1e-4, d=0.25, a=a)
    _assert_clear(str(err.value), f"a={a!r}")


@pytest.mark.parametrize("changes", [dict(E1=1e300), dict(E1=1e-300), dict(h0=1e-300), dict(h0=1e300),
                                     dict(a=1e-300), dict(E1=1e10 * 2e9)])
@pytest.mark.parametrize("solver", [fem.normal_compliance, fem.tangential_compliance])
def test_fem_outside_its_supported_range_is_refused_at_once(solver, changes):
    """Where the two-mesh estimate was not verified (stiff particles: E1/M2 = 1e10 served a
    bound of 3.7e-3 at an error of 6.1e-3), or a solve would take minutes, or gmsh fails."""
    args = LAYER_N | changes
    with pytest.raises(ValueError) as err:
        solver(*list(args.values())[:4], **{k: args[k] for k in ("h0", "d", "a")})
    _assert_clear(str(err.value), "supported range")


def test_chooser_refuses_thin_binders_it_cannot_bound_instead_of_running_fem_for_minutes():
    with pytest.raises(contact_law.ToleranceNotMet) as err:
        contact_law.normal(70e9, 0.2, 2e9, h0=1e-7, d=0.25, a=1e-3, nu2=0.3, rtol=0.01)
    _assert_clear(str(err.value), "h0/a=0.0001", "FEM's supported range")


def test_chooser_refuses_a_stiff_particle_fem_cannot_bound():
    with pytest.raises(contact_law.ToleranceNotMet) as err:
        contact_law.normal(1e10 * 2e9, 0.2, 2e9, h0=1e-4, d=0.25, a=1e-3, nu2=0.3, rtol=0.01)
    _assert_clear(str(err.value), "E1/E2=1e+10", "FEM's supported range")


@pytest.mark.slow
@pytest.mark.timeout(300)
def test_chooser_at_a_vanishing_d_serves_a_bound_that_holds():
    """d = 1e-300 reached the layer model's LinAlgError; now it is the flat joint's value."""
    law = contact_law.normal(70e9, 0.2, 2e9, h0=2.2e-4, d=1e-300, a=1e-3, nu2=0.44, rtol=0.004, allow_fem=True)
    flat = contact_law.normal(70e9, 0.2, 2e9, h0=2.2e-4, d=0.0, a=1e-3, nu2=0.44, rtol=0.004, allow_fem=True)
    assert law.model == flat.model
    assert abs(law.compliance / flat.compliance - 1.0) <= 1e-9
    assert np.isfinite(law.error) and law.error <= 0.004


@pytest.mark.parametrize("E1", [1e6 * 2.4, 1e-9 * 2.4])
def test_fem_serves_at_the_ends_of_its_supported_stiffness(E1):
    """G1/G2 = 1e6 and 1e-9 (E1 = 2.4 G1 at nu1 = 0.2) on the coarsest allowed mesh: served."""
    C, est = fem.normal_compliance_with_error(E1, 0.2, 1.0, 0.3, h0=0.1, d=0.0, grading=1.0, a=1.0)
    assert np.isfinite(C) and C > 0 and np.isfinite(est)


# ------------------------------------------------------------ the command line ---
N_ARGS = ["normal", "--E1", "70e9", "--nu1", "0.2", "--E2", "2e9", "--h0", "2.5e-4", "--d", "0.25", "--a", "1e-3"]
T_ARGS = ["tangential", "--G1", "29e9", "--nu1", "0.2", "--G2", "6e8", "--h0", "2.5e-4", "--d", "0.25", "--a",
          "1e-3"]
G_ARGS = ["normal", "--E1", "96e9", "--nu1", "0.064", "--E2", "20e9", "--a", "3e-5", "--R", "1e-4"]


def _with(args, flag, value):
    """``args`` with the value of ``flag`` replaced (or the flag added)."""
    out = list(args)
    if flag in out:
        out[out.index(flag) + 1] = value
    else:
        out += [flag, value]
    return out


CLI_CASES = [
    _with(N_ARGS, "--a", "1e300"), _with(T_ARGS, "--a", "1e300"), _with(N_ARGS, "--a", "1e-300"),
    _with(N_ARGS, "--E2", "1e-300"), _with(N_ARGS, "--h0", "1e300"), _with(N_ARGS, "--E1", "1e-300"),
    _with(G_ARGS, "--E1", "1e300"), _with(G_ARGS, "--E2", "1e-300"), _with(G_ARGS, "--R", "1e300"),
    _with(G_ARGS, "--a", "1e-300"), _with(G_ARGS, "--h0", "1e300"),
    N_ARGS + ["--nu2", "0.3", "--fem", "--h0", "1e-300"],
    _with(N_ARGS, "--E1", "1e-300") + ["--nu2", "0.3", "--fem"],
    _with(N_ARGS, "--E1", "1e300") + ["--nu2", "0.3", "--fem"],
    N_ARGS + ["--nu2", "0.3", "--rtol", "1e300"], N_ARGS + ["--nu2", "0.3", "--rtol", "abc"],
    N_ARGS + ["--nu2", "0.3", "--rtol", "0.01", "--fem"], N_ARGS + ["--h0", "1e-4"],
    _with(N_ARGS, "--E1", "True"), _with(N_ARGS, "--d", "nan"), _with(T_ARGS, "--G2", "-inf"),
    _with(N_ARGS, "--E1", "2e19") + ["--nu2", "0.3", "--rtol", "0.01"],
    _with(_with(N_ARGS, "--h0", "1e-7"), "--d", "0.25") + ["--nu2", "0.3", "--rtol", "0.01"],
]


def _run(capsys, argv):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            code = cli.main(argv)
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.timeout(120)
@pytest.mark.parametrize("argv", CLI_CASES, ids=[" ".join(a[1:]) for a in CLI_CASES])
def test_command_line_exits_0_or_2_with_one_line(capsys, argv):
    code, out, err = _run(capsys, argv)
    if code == 0:
        assert err == "" and out
        return
    assert code == 2, (code, err)
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"bindercontact {argv[0]}: error: "), err
    assert "Traceback" not in err and "Warning" not in err and out == ""


@pytest.mark.timeout(300)
def test_command_line_in_a_fresh_process_prints_no_traceback_or_warning():
    """The issue's worst lines, run as a user runs them (warnings shown as Python shows them)."""
    for argv in (_with(G_ARGS, "--E1", "1e300"), _with(N_ARGS, "--a", "1e300"), _with(G_ARGS, "--R", "1e300")):
        proc = subprocess.run([sys.executable, "-m", "bindercontact.cli", *argv], capture_output=True, text=True,
                              timeout=240)
        assert proc.returncode == 2, proc.stderr
        assert len(proc.stderr.splitlines()) == 1 and "Traceback" not in proc.stderr, proc.stderr


# ------------------------------------------------------------- determinism ---
@pytest.mark.parametrize("law", [interpolated.normal_compliance, corrected.normal_compliance,
                                 interpolated.tangential_compliance, corrected.tangential_compliance])
def test_a_point_alone_and_inside_an_array_agree_to_rounding(law):
    """Matrix products of different shapes round differently: measured <= 4.4e-16 relative
    over 200 points; held here to 1e-15, an order below the laws' bounds (8e-15 and up)."""
    rng = np.random.default_rng(0)
    n = 50
    args = (10 ** rng.uniform(8, 12, n), rng.uniform(0, 0.4, n), 10 ** rng.uniform(8, 10, n),
            10 ** rng.uniform(-6, -3, n), rng.uniform(0, 0.9, n), 1e-3)
    together = law(*args[:3], h0=args[3], d=args[4], a=args[5])
    one = [[x[i] if np.ndim(x) else x for x in args] for i in range(n)]
    alone = np.array([law(*v[:3], h0=v[3], d=v[4], a=v[5]) for v in one])
    assert np.max(np.abs(alone / together - 1.0)) <= 1e-15


# ---------------------------------------------- thin binders below the box ---
@pytest.mark.parametrize("h", [1e-3, 5e-3])
def test_thin_binders_are_served_by_the_cheap_models_without_fem(h):
    """Below the box (h0/a < 0.01) the envelope is held at the box's thin face down to
    h0/a = 1e-3: the reduced model serves with a finite bound, in closed-form time."""
    from bindercontact.fastlaw import envelope
    law = contact_law.normal(70e9, 0.2, 2e9, h0=h * 1e-3, d=0.25, a=1e-3, nu2=0.3, rtol=0.06)
    assert law.model in ("closed_form", "corrected", "interpolated")
    assert np.isfinite(law.error) and law.error <= 0.06
    assert envelope.modelling_bound("normal", h, 0.3, 35.0, 0.25, 0.2) == envelope.modelling_bound(
        "normal", 0.01, 0.3, 35.0, 0.25, 0.2)
    assert np.isnan(envelope.modelling_bound("normal", 0.9e-3, 0.3, 35.0, 0.25, 0.2))
    tangential = contact_law.tangential(29e9, 0.2, 6e8, h0=h * 1e-3, d=0.25, a=1e-3, nu2=0.3, rtol=0.06)
    assert tangential.model in ("closed_form", "corrected", "interpolated") and tangential.error <= 0.06


@pytest.mark.slow
@pytest.mark.timeout(600)
@pytest.mark.parametrize("nu2, ratio, d, nu1", [(0.0, 0.01, 0.5, 0.0), (0.0, 0.01, 0.9, 0.2),
                                                (0.45, 100.0, 0.9, 0.2), (0.45, 100.0, 0.5, 0.4)])
def test_thin_normal_envelope_covers_fem(nu2, ratio, d, nu1):
    """The reduced model (7) against FEM at h0/a = 5e-3 and 1e-3 (the thin extension's
    worst cases measured: soft particles, where the error falls slowest, and the
    near-incompressible stiff corner): its error plus FEM's estimate stays below the bound."""
    from bindercontact import moduli
    from bindercontact.fastlaw import envelope
    M2 = float(moduli.constrained_modulus(1.0, nu2))
    for h in (5e-3, 1e-3):
        C_red = float(interpolated.normal_compliance(ratio * M2, nu1, M2, h0=h, d=d, a=1.0))
        C_fem, est = fem.normal_compliance_with_error(ratio * M2, nu1, 1.0, nu2, h0=h, d=d, a=1.0)
        error = abs(C_red / float(C_fem) - 1.0) + float(est)
        assert error <= envelope.modelling_bound("normal", h, nu2, ratio, d, nu1)


@pytest.mark.slow
@pytest.mark.timeout(600)
@pytest.mark.parametrize("nu2, ratio, d, nu1", [(0.0, 100.0, 0.9, 0.2), (0.3, 0.01, 0.5, 0.0)])
def test_thin_tangential_envelope_covers_fem(nu2, ratio, d, nu1):
    """The vector model against mode-1 FEM at h0/a = 5e-3 and 1e-3 (the worst measured)."""
    from bindercontact.fastlaw import envelope
    for h in (5e-3, 1e-3):
        C_red = float(interpolated.tangential_compliance(ratio, nu1, 1.0, h0=h, d=d, a=1.0))
        C_fem, est = fem.tangential_compliance_with_error(ratio, nu1, 1.0, nu2, h0=h, d=d, a=1.0)
        error = abs(C_red / float(C_fem) - 1.0) + float(est)
        assert error <= envelope.modelling_bound("tangential", h, nu2, ratio, d, nu1)
