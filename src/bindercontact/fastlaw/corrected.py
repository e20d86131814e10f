r"""A readable corrected closed form: the paper's C1 + C2 times a fitted correction.

The form
--------
With the compliance fraction ``t = C1/(C1 + C2)`` (``C1`` rigid particle, (20) or
(21); ``C2`` rigid binder, (24) or (25)) and ``X = ln(1 + d)/d`` (19),

.. math:: C = (C_1 + C_2)\,\Big[1 + t(1-t)\Big(L\ln\frac1t + p_0 + p_1 d + p_2\sqrt t
          + (p_3 + p_4 d)\,t\Big)\Big],\qquad L = \frac{(1+d)X}{4}.

The factor ``t(1 - t)`` makes it exact in both limits (``t -> 0``: C -> C2, rigid
binder; ``t -> 1``: C -> C1, rigid particle). ``L ln(1/t)`` is the exact leading
rigid-binder correction, ``C/(C1 + C2) - 1 ~ L t ln(1/t)``, the same for the normal
law and the tangential vector model (:mod:`bindercontact.fastlaw.limits`: ``alpha/k`` is
``(1 + d) X/4`` for both). The five numbers ``p0..p4`` of each law are fitted
(:func:`fit_coefficients`) to the accurate solvers by minimising the largest
relative error, rounded to the digits printed by :func:`formula`, which are the
digits the library evaluates. nu1 enters the tangential law only through C2x; its
remaining effect (through ``gamma = (nu1/(2 - nu1))^2``, see :mod:`bindercontact.fastlaw.limits`)
is within the validated error.

The coefficients and the validated bound are package data,
``data/tables/corrected.json``, written by the replication pipeline (target
``fastlaw_tables``, settings in its config section ``fastlaw.corrected``, recorded in
the file). The bound is the largest relative error against the accurate solver on
the held-out points of :mod:`bindercontact.fastlaw.interpolated` (and on a seeded scan of
10^6 random points of the whole input domain against its table, which equals the
solver to 1e-14), rounded up to one significant digit: normal 4e-4 (largest error
3.4e-4), tangential 8e-4 (largest error 7.4e-4). Units: those of the inputs; C in
length/force.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np
from scipy.optimize import linprog

from bindercontact._checks import choice, representable_result
from bindercontact.fastlaw import limits
from bindercontact.fastlaw.interpolated import PROBLEMS, normal_variables, tangential_variables

COEFFICIENT_FILE = "corrected.json"
NAMES = ("p0", "p1", "p2", "p3", "p4")


@dataclass(frozen=True)
class Correction:
    """One law's fitted coefficients ``p0..p4`` and its validated relative error bound."""

    problem: str
    coefficients: tuple
    error_bound: float

    def correction(self, t, d) -> np.ndarray:
        """C/(C1 + C2) - 1 as a function of the compliance fraction t and d."""
        t = np.asarray(t, dtype=float)
        d = np.asarray(d, dtype=float)
        return t * (1.0 - t) * (correction_basis(t, d) @ np.asarray(self.coefficients)
                                + rigid_binder_slope(d) * _log_inverse(t))

    def factor(self, t, d) -> np.ndarray:
        """C/(C1 + C2) as a function of the compliance fraction t and d."""
        return 1.0 + self.correction(t, d)


def rigid_binder_slope(d) -> np.ndarray:
    """L = (1 + d) X/4: C/(C1 + C2) - 1 ~ L t ln(1/t) as t -> 0 (both laws)."""
    d = np.asarray(d, dtype=float)
    return (1.0 + d) * limits.shape_factor(d) / 4.0


def _log_inverse(t) -> np.ndarray:
    """ln(1/t), 0 at t = 0 (where it is multiplied by t)."""
    with np.errstate(divide="ignore"):
        return np.where(t > 0.0, -np.log(np.where(t > 0.0, t, 1.0)), 0.0)


def correction_basis(t, d) -> np.ndarray:
    """The fitted terms' basis, last axis (1, d, sqrt t, t, d t)."""
    t, d = np.broadcast_arrays(np.asarray(t, dtype=float), np.asarray(d, dtype=float))
    return np.stack([np.ones_like(t), d, np.sqrt(t), t, d * t], axis=-1)


def fraction_of_eps(problem: str, eps, d) -> np.ndarray:
    """t = C1/(C1 + C2) = k eps/(1 + k eps) (k of :func:`bindercontact.fastlaw.limits.fraction_slope`)."""
    k_eps = limits.fraction_slope(problem, d) * eps
    return k_eps / (1.0 + k_eps)


# -------------------------------------------------------------------- fit ---
def fit_coefficients(t, d, F, digits: int) -> tuple[tuple, float]:
    """Minimax fit of p0..p4 to samples ``F = ln(C/(C1 + C2))`` at (t, d).

    Minimises ``max |(correction) - (e^F - 1)|/e^F`` (the relative error of C) by
    linear programming, then rounds the coefficients to ``digits`` significant digits.
    Returns ``(coefficients, max relative error on the samples with the rounded digits)``.
    """
    t, d, F = (np.ravel(np.asarray(v, dtype=float)) for v in (t, d, F))
    g = np.exp(F)
    w = t * (1.0 - t) / g
    A = correction_basis(t, d) * w[:, None]
    y = (np.expm1(F) - t * (1.0 - t) * rigid_binder_slope(d) * _log_inverse(t)) / g
    n = A.shape[1]
    # variables (p, z): minimise z subject to -z <= A p - y <= z
    ones = np.ones((A.shape[0], 1))
    res = linprog(np.r_[np.zeros(n), 1.0], A_ub=np.block([[A, -ones], [-A, -ones]]), b_ub=np.r_[y, -y],
                  bounds=[(None, None)] * n + [(0.0, None)], method="highs")
    if not res.success:
        raise RuntimeError(f"minimax fit failed: {res.message}")
    coef = tuple(float(f"{c:.{int(digits)}g}") for c in res.x[:n])
    return coef, float(np.max(np.abs(A @ np.asarray(coef) - y)))


def write_coefficients(path, corrections: dict, fits: dict) -> None:
    """Write ``{problem: Correction}`` as JSON to ``path`` atomically (temp name + os.replace).

    ``fits``: per problem, how the fit was made (sample design, digits, solver
    resolution, validation summary), stored beside the coefficients under ``"fit"``.
    """
    path = os.fspath(path)
    data = {p: {"coefficients": dict(zip(NAMES, c.coefficients)), "error_bound": c.error_bound,
                "fit": fits[p]} for p, c in corrections.items()}
    fd, tmp = tempfile.mkstemp(prefix=".corrected-", suffix=".json", dir=os.path.dirname(os.path.abspath(path)))
    try:
        with os.fdopen(fd, "w") as fh:
            json.dump(data, fh, indent=2)
            fh.write("\n")
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


@lru_cache(maxsize=2)
def load_correction(problem: str) -> Correction:
    """The package's fitted :class:`Correction` of ``problem`` (``"normal"``, ``"tangential"``)."""
    choice("problem", problem, PROBLEMS)
    text = resources.files("bindercontact").joinpath("data", "tables", COEFFICIENT_FILE).read_text()
    entry = json.loads(text)[problem]
    return Correction(problem, tuple(float(entry["coefficients"][k]) for k in NAMES), float(entry["error_bound"]))


# --------------------------------------------------------------- the laws ---
def normal_compliance_with_bound(E1, nu1, E2, *, h0, d, a, correction=None):
    """(C, bound): the corrected closed form of eq. (7)'s compliance and its validated bound.

    Arguments as :func:`bindercontact.closed_form.normal_compliance` (E1 Young's
    modulus, E2 constrained modulus), broadcast together; C in length/force.
    ``correction``: a :class:`Correction` (default: the package's).
    """
    corr = load_correction("normal") if correction is None else correction
    with np.errstate(all="ignore"):  # reported by representable_result
        eps, dd, C12 = normal_variables(E1, nu1, E2, h0, d, a)
        C = C12 * corr.factor(fraction_of_eps("normal", eps, dd), dd)
    C = representable_result(C, ("E1", "nu1", "E2", "h0", "d", "a"), (E1, nu1, E2, h0, d, a))
    return C, np.full(np.shape(C), corr.error_bound)[()]


def normal_compliance(E1, nu1, E2, *, h0, d, a):
    """The corrected closed form of the normal compliance (:func:`normal_compliance_with_bound`)."""
    return normal_compliance_with_bound(E1, nu1, E2, h0=h0, d=d, a=a)[0]


def tangential_compliance_with_bound(G1, nu1, G2, *, h0, d, a, correction=None):
    """(C, bound): the corrected closed form of the vector model's compliance and its bound.

    Arguments as :func:`bindercontact.closed_form.tangential_compliance` (shear
    moduli), broadcast together; C in length/force.
    """
    corr = load_correction("tangential") if correction is None else correction
    with np.errstate(all="ignore"):  # reported by representable_result
        eps, dd, _, C12 = tangential_variables(G1, nu1, G2, h0, d, a)
        C = C12 * corr.factor(fraction_of_eps("tangential", eps, dd), dd)
    C = representable_result(C, ("G1", "nu1", "G2", "h0", "d", "a"), (G1, nu1, G2, h0, d, a))
    return C, np.full(np.shape(C), corr.error_bound)[()]


def tangential_compliance(G1, nu1, G2, *, h0, d, a):
    """The corrected closed form of the tangential compliance (:func:`tangential_compliance_with_bound`)."""
    return tangential_compliance_with_bound(G1, nu1, G2, h0=h0, d=d, a=a)[0]


# ---------------------------------------------------------------- formula ---
def formula(problem: str, correction=None) -> str:
    """The corrected law as text to copy into a DEM code, with the fitted digits."""
    choice("problem", problem, PROBLEMS)
    corr = load_correction(problem) if correction is None else correction
    if problem == "normal":
        head = ["Normal compliance delta_z/P_z (E1 Young's modulus, E2 constrained modulus):",
                "  C1 = h0/(pi a^2 E2 X)              rigid particle, eq. (20)",
                "  C2 = (1 - nu1^2)/(2 a E1)          rigid binder, eq. (24)"]
    else:
        head = ["Tangential compliance delta_x/P_x (G1, G2 shear moduli):",
                "  C1 = h0/(pi a^2 G2 X)              rigid particle, eq. (21)",
                "  C2 = (2 - nu1)/(8 a G1)            rigid binder, eq. (25)"]
    p = dict(zip(NAMES, corr.coefficients))
    coef = ", ".join(f"{k} = {v:+.10g}" for k, v in p.items())
    return "\n".join(head + [
        "  X  = ln(1 + d)/d  (X = 1 at d = 0),  L = (1 + d) X/4,  t = C1/(C1 + C2)",
        "  C  = (C1 + C2) (1 + t (1 - t) (L ln(1/t) + p0 + p1 d + p2 sqrt(t) + (p3 + p4 d) t))",
        f"  {coef}",
        f"  relative error <= {corr.error_bound:.2g} ({100 * corr.error_bound:.2g} %) against the accurate solver "
        "(validated on held-out points)",
    ])
