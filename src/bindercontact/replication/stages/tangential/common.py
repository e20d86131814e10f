"""What the tangential stage's datasets share: units, the solve, the traction measures.

Scenes are set in units a = 1, G2 = 1 (so G1 = G1/G2 and compliances are in units of
1/(a G2); tractions per unit force P_x are in units P_x/a^2).
"""

from __future__ import annotations

import contextlib
import warnings

import numpy as np

from bindercontact import closed_form as cf
from bindercontact.reduced import tangential as T

ONE = {"units": "1"}
C_UNITS = {"units": "1/(a G2)"}
Q_UNITS = {"units": "P_x/a^2"}
F_UNITS = {"units": "a/h0"}
SECONDS = {"units": "s"}
MODELS = list(T.MODELS)
H_SOURCES = list(cf.H_SOURCES)
SLOPE_PROFILES = ["theta-average", "theta=0", "theta=pi/2"]


@contextlib.contextmanager
def quiet():
    """Tolerance warnings are recorded in the datasets (``converged``), not printed."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", T.ToleranceWarning)
        yield


def solve(ratio, nu1, h0, d, model, resolution, check=True) -> T.TangentialSolution:
    """:func:`bindercontact.reduced.tangential.solve` at G1/G2 = ``ratio``, a = G2 = 1."""
    with quiet():
        return T.solve(float(ratio), float(nu1), 1.0, h0=float(h0), d=float(d), model=model, check=check,
                       **resolution, a=1.0)


def qrho_min_slope(sol: T.TangentialSolution, theta=None) -> float:
    """Smallest slope of q_x(rho, theta) rho between adjacent nodes, in units of its max/a.

    ``theta=None``: the theta-average q_0 rho (= ∫ q dtheta rho/(2 pi), what the
    Chebyshev step after (34) needs). Positive means increasing through all nodes.
    """
    q = sol.traction[0] if theta is None else sol.traction_xy(sol.r, theta)[0]
    qr = q * sol.r
    return float(sol.a * np.min(np.diff(qr) / np.diff(sol.r)) / np.max(qr))


def higher_modes(sol: T.TangentialSolution) -> np.ndarray:
    """Pointwise size of the traction of angular order >= 2 (zero for a one-mode scalar solve)."""
    return np.abs(sol.traction[1:]).max(axis=0) if sol.traction.shape[0] > 1 else np.zeros(sol.r.size)
