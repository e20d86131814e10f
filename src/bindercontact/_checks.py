"""Input validation, the tolerance warning and read-only arrays, shared by the public API.

Every public function converts its inputs with these helpers, so that bad input
raises :class:`ValueError` naming the parameter, the offending value and the
allowed range, before any numerical work is done. Solvers that hold their error
estimate to a tolerance warn with :class:`ToleranceWarning` when it is exceeded, and
cached arrays are handed out read-only (:func:`frozen`).
"""

from __future__ import annotations

import math
import numbers

import numpy as np


def frozen(*arrays: np.ndarray) -> tuple[np.ndarray, ...]:
    """Make ``arrays`` read-only in place (they are cached and shared) and return them."""
    for a in arrays:
        a.flags.writeable = False
    return arrays


def _where(index: tuple) -> str:
    """`` at index i`` (or ``(i, j)``) of an array element; nothing for a scalar."""
    if not index:
        return ""
    return f" at index {index[0] if len(index) == 1 else index}"


def _first_bad(x: np.ndarray, bad: np.ndarray) -> str:
    """``value`` of the first offending element as a Python number (so that messages read
    E1=-1.0), followed by its index in an array (E1=-1.0 at index 3)."""
    index = tuple(int(i) for i in np.argwhere(bad)[0]) if x.ndim else ()
    return f"{x[index].item()!r}{_where(index)}"


def _is_number(v) -> bool:
    """A real number that is not a bool (True is not a modulus of 1) nor text."""
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _reject_non_numbers(name: str, value, allowed: str) -> None:
    """Raise if ``value`` (a scalar, sequence or array) holds a bool, a string or another
    non-real: numpy would convert True to 1.0 and "7e10" to 7e10 without a word."""
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "iuf":
            return
        flat = value.reshape(-1) if value.dtype.kind == "O" else None
        if flat is None:
            raise ValueError(f"{name} has dtype {value.dtype} (allowed: {allowed})")
        shape = value.shape
    elif isinstance(value, (list, tuple)):
        try:
            obj = np.array(value, dtype=object)
        except ValueError as exc:  # ragged nesting
            raise ValueError(f"{name}={value!r} is not a real number (allowed: {allowed})") from exc
        flat, shape = obj.reshape(-1), obj.shape
    elif hasattr(value, "__array__"):  # numpy scalars, xarray and pandas objects
        return _reject_non_numbers(name, np.asarray(value), allowed)
    else:
        if not _is_number(value):
            raise ValueError(f"{name}={value!r} is not a real number (allowed: {allowed})")
        return
    for k, v in enumerate(flat):
        if not _is_number(v):
            index = tuple(int(i) for i in np.unravel_index(k, shape)) if shape else ()
            raise ValueError(f"{name}={v!r}{_where(index)} is not a real number (allowed: {allowed})")


def as_float_array(name: str, value) -> np.ndarray:
    """Return ``value`` as a float64 array; reject bools, strings, non-numeric, empty, NaN or inf."""
    _reject_non_numbers(name, value, "finite reals")
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}={value!r} is not a real number (allowed: finite reals)") from exc
    if x.size == 0:
        raise ValueError(f"{name} is an empty array (allowed: a scalar or a non-empty array)")
    bad = ~np.isfinite(x)
    if bad.any():
        raise ValueError(f"{name}={_first_bad(x, bad)} is not finite (allowed: finite reals)")
    return x


def in_range(name: str, value, lo: float, hi: float, *, lo_open=False, hi_open=True) -> np.ndarray:
    """Check ``lo <= value < hi`` (open/closed ends as given) elementwise."""
    x = as_float_array(name, value)
    below = x <= lo if lo_open else x < lo
    above = x >= hi if hi_open else x > hi
    bad = below | above
    if bad.any():
        lb = "(" if lo_open else "["
        rb = ")" if hi_open else "]"
        raise ValueError(
            f"{name}={_first_bad(x, bad)} is out of range (allowed: {name} in {lb}{lo}, {hi}{rb})"
        )
    return x


def positive(name: str, value) -> np.ndarray:
    """Check ``value > 0`` elementwise (moduli, lengths)."""
    x = as_float_array(name, value)
    bad = x <= 0
    if bad.any():
        raise ValueError(f"{name}={_first_bad(x, bad)} must be positive (allowed: {name} > 0)")
    return x


def particle_modulus(name: str, value) -> np.ndarray:
    """Check a particle's modulus elementwise: ``value > 0``, or ``+inf`` for a rigid particle."""
    allowed = f"{name} > 0, or inf for a rigid particle"
    _reject_non_numbers(name, value, allowed)
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}={value!r} is not a real number (allowed: {allowed})") from exc
    if x.size == 0:
        raise ValueError(f"{name} is an empty array (allowed: a scalar or a non-empty array)")
    bad = ~(np.isposinf(x) | (np.isfinite(x) & (x > 0)))
    if bad.any():
        raise ValueError(f"{name}={_first_bad(x, bad)} is not allowed (allowed: {allowed})")
    return x


def nonnegative(name: str, value) -> np.ndarray:
    """Check ``value >= 0`` elementwise (radii)."""
    x = as_float_array(name, value)
    bad = x < 0
    if bad.any():
        raise ValueError(f"{name}={_first_bad(x, bad)} must be non-negative (allowed: {name} >= 0)")
    return x


def shape_parameter(d) -> np.ndarray:
    """The binder shape parameter d of eq. (1): 0 <= d < 1."""
    return in_range("d", d, 0.0, 1.0)


def poisson_ratio(name: str, nu) -> np.ndarray:
    """A Poisson ratio: -1 < nu < 0.5."""
    return in_range(name, nu, -1.0, 0.5, lo_open=True)


def broadcast(**arrays: np.ndarray) -> list[np.ndarray]:
    """Broadcast the named arrays together, naming them if their shapes clash."""
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError as exc:
        shapes = ", ".join(f"{k}{np.shape(v)}" for k, v in arrays.items())
        raise ValueError(f"input shapes do not broadcast: {shapes}") from exc


def choice(name: str, value, allowed) -> str:
    """Check that ``value`` is one of ``allowed``."""
    if value not in allowed:
        raise ValueError(f"{name}={value!r} is not allowed (allowed: {', '.join(map(repr, allowed))})")
    return value


def flag(name: str, value) -> bool:
    """A yes/no option: exactly True or False (no truthy strings)."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name}={value!r} is not allowed (allowed: True or False)")
    return bool(value)


def integer(name: str, value, lo: int, hi: int | None = None) -> int:
    """An integer option, ``lo <= value``, and ``value <= hi`` when ``hi`` is given.

    Integral reals (4, numpy integers, 4.0) are accepted and returned as ``int``;
    booleans, strings and non-integral or non-finite numbers are rejected.
    """
    ok = (isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))
          and math.isfinite(value) and float(value).is_integer()
          and lo <= value and (hi is None or value <= hi))
    if not ok:
        allowed = f"an integer >= {lo}" if hi is None else f"an integer in [{lo}, {hi}]"
        raise ValueError(f"{name}={value!r} is not allowed (allowed: {allowed})")
    return int(value)


def scalar(name: str, value, hint: str = "use the vectorized compliance()") -> float:
    """One finite real number (functions that solve one problem at a time); ``hint`` ends
    the error message: where to go for arrays."""
    x = as_float_array(name, value)
    if x.size != 1:
        raise ValueError(f"{name} has shape {x.shape} (allowed: scalars; {hint})")
    return float(x.reshape(()))


#: The smallest and largest positive normal float64: a compliance or stiffness outside
#: [TINY, HUGE] has underflowed (lost its digits, or become 0.0) or overflowed.
TINY, HUGE = float(np.finfo(float).tiny), float(np.finfo(float).max)


def representable_result(value, names, arrays, what: str = "compliance") -> np.ndarray:
    """``value`` (an array of positive results) if every element is a normal positive
    float64; else a ValueError naming the inputs of the first bad element.

    Inputs that each pass their own check can still combine into a result that
    overflows to inf or NaN, or underflows to 0.0 or a subnormal number (a = 1e300:
    C ~ 1e-312 keeps 4 digits): such a value is never returned."""
    value = np.asarray(value, dtype=float)
    with np.errstate(invalid="ignore"):
        bad = ~((value >= TINY) & (value <= HUGE))
    if bad.any():
        i = np.flatnonzero(bad.ravel())[0]
        full = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in arrays), value)[:-1]
        where = ", ".join(f"{n}={float(v.ravel()[i])!r}" for n, v in zip(names, full))
        at = f" (element {i} of the flattened inputs)" if value.ndim else ""
        v = float(value.ravel()[i])
        problem = ("is not finite" if not np.isfinite(v) else "is negative" if v < 0.0
                   else "underflows float64")
        short = what.split(" = ")[0]
        raise ValueError(f"{what} {v!r} {problem} at {where}{at} (allowed: inputs whose {short} is a normal "
                         f"positive float64, in [{TINY:.3g}, {HUGE:.3g}]; rescale the units)")
    return value if value.ndim else value[()]


def tolerance(name: str, value, hi: float = 1.0) -> float:
    """A relative tolerance: one real number in (0, hi) (not a bool, not a string).

    A relative error bound of ``hi`` = 100 % or more says nothing about a value."""
    if not _is_number(value):
        raise ValueError(f"{name}={value!r} is not allowed (allowed: a real number in (0, {hi:g}))")
    r = float(value)
    if not (0.0 < r < hi):
        raise ValueError(f"{name}={value!r} is out of range (allowed: {name} in (0, {hi:g}))")
    return r

