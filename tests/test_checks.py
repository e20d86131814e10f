"""The shared checks: one integer rule, one tolerance warning, read-only arrays."""

import numpy as np
import pytest

import bindercontact
from bindercontact import _checks, errors
from bindercontact.reduced import normal, tangential


def test_one_tolerance_warning_for_every_solver():
    assert normal.ToleranceWarning is tangential.ToleranceWarning is errors.ToleranceWarning
    assert bindercontact.ToleranceWarning is errors.ToleranceWarning
    assert issubclass(errors.ToleranceWarning, UserWarning)


@pytest.mark.parametrize("value", [4, np.int64(4), 4.0, np.float64(4.0)])
def test_integer_accepts_integral_reals(value):
    out = _checks.integer("n", value, 1, 10)
    assert out == 4 and type(out) is int


@pytest.mark.parametrize("value", [True, np.True_, "4", 2.5, np.inf, np.nan, 0, 11, None])
def test_integer_rejects_the_rest(value):
    with pytest.raises(ValueError, match=r"n=.* is not allowed \(allowed: an integer in \[1, 10\]\)"):
        _checks.integer("n", value, 1, 10)


def test_integer_without_upper_bound():
    assert _checks.integer("n", 10**6, 1) == 10**6
    with pytest.raises(ValueError, match=r"allowed: an integer >= 1\)"):
        _checks.integer("n", 0, 1)


def test_frozen_arrays_are_read_only():
    a, b = _checks.frozen(np.zeros(2), np.ones(3))
    for x in (a, b):
        with pytest.raises(ValueError):
            x[0] = 1.0
