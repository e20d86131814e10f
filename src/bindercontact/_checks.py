"""Input validation, the tolerance warning and read-only arrays, shared by the public API.

Every public function converts its inputs with these helpers, so that bad input
raises :class:`ValueError` naming the parameter, the offending value (in an array,
the first offending element and its index) and the allowed range, before any
numerical work is done. Solvers that hold their error
estimate to a tolerance warn with :class:`ToleranceWarning` when it is exceeded, and
cached arrays are handed out read-only (:func:`frozen`).
"""

from __future__ import annotations

import math
import numbers

import numpy as np


class ToleranceWarning(UserWarning):
    """A solver's error estimate exceeds its tolerance; the result is returned and flagged."""


def frozen(*arrays: np.ndarray) -> tuple[np.ndarray, ...]:
    """Make ``arrays`` read-only in place (they are cached and shared) and return them."""
    for a in arrays:
        a.flags.writeable = False
    return arrays


def _first_bad(x: np.ndarray, bad: np.ndarray) -> str:
    """The first offending element as a Python number (so that messages read E1=-1.0), followed,
    in an array of more than one element, by its index: ``-1.0 at index 3`` (``(2, 0)`` in 2-d)."""
    value = repr(x[bad].flat[0].item())
    if x.size == 1:
        return value
    index = np.unravel_index(np.flatnonzero(bad)[0], x.shape)
    where = int(index[0]) if x.ndim == 1 else tuple(int(i) for i in index)
    return f"{value} at index {where}"


def as_float_array(name: str, value) -> np.ndarray:
    """Return ``value`` as a float64 array; reject non-numeric, empty, NaN or inf."""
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
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}={value!r} is not a real number "
                         f"(allowed: {name} > 0, or inf for a rigid particle)") from exc
    if x.size == 0:
        raise ValueError(f"{name} is an empty array (allowed: a scalar or a non-empty array)")
    bad = ~(np.isposinf(x) | (np.isfinite(x) & (x > 0)))
    if bad.any():
        raise ValueError(f"{name}={_first_bad(x, bad)} is not allowed "
                         f"(allowed: {name} > 0, or inf for a rigid particle)")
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
