"""What the normal stage's datasets share: units, the reference compliance, the premise check.

Scenes are set in units a = 1, E2 = 1, so E1 = E1/E2 and compliances are in units of
1/(a E2).
"""

from __future__ import annotations

import contextlib
import warnings

import numpy as np

from bindercontact import closed_form as cf
from bindercontact.reduced import normal as nm

ONE = {"units": "1"}
C_UNITS = {"units": "1/(a E2)"}
SECONDS = {"units": "s"}
H_SOURCES = list(cf.H_SOURCES)


def reference_compliance(ratio, nu1, h0, d, reference: dict) -> np.ndarray:
    """C of the accurate discretization at the ``reference`` resolution (levels, order,
    coarse; no error control), units 1/(a E2)."""
    op = nm.accurate_operator(**reference)
    return nm.compliance_from_operator(op, ratio, nu1, 1.0, h0=h0, d=d, a=1.0)


def pr_min_slope(sol: nm.NormalSolution, a: float = 1.0) -> float:
    """Smallest slope of p(r) r between adjacent nodes, in units of max(p r)/a.

    Positive means p r increases monotonically through all nodes (the premise
    before eq. (30)); the nodes of the accurate method cluster at the rim, where
    a decrease would first show.
    """
    pr = sol.p * sol.r
    slope = np.diff(pr) / np.diff(sol.r)
    return float(a * np.min(slope) / np.max(pr))


@contextlib.contextmanager
def quiet():
    """Silence ToleranceWarning where the flag itself is the measured quantity."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", nm.ToleranceWarning)
        yield
