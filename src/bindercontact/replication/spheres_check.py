r"""Second discretisations of the sphere-gap problems of :mod:`bindercontact.reduced.spheres`, for verification.

They share no quadrature and no mesh with :mod:`bindercontact.reduced.spheres`:

* normal — the generic Nyström of :func:`bindercontact.reduced.normal.nystrom_quad_operator`:
  Gauss–Legendre panels graded toward the rim only (no axis grading), polynomial
  basis in x, near-field weights by adaptive quadrature (:func:`scipy.integrate.quad`)
  of the elliptic kernel against each basis function;
* tangential — the panels and tanh-sinh product rules of
  :func:`bindercontact.reduced.tangential.operator_matrix` (``interior`` equal panels on
  [0, 1 - grading], rim grading), closed here with the sphere-gap coefficient.

Neither grades toward the axis, so they resolve the touching pair's axis layer
(width ~1/lam in units of a, see :mod:`bindercontact.reduced.spheres`) only for moderate
lam; there they are an independent check. Same inputs, conventions and units as
:func:`bindercontact.reduced.spheres.solve_normal` / :func:`~bindercontact.reduced.spheres.solve_tangential`.
"""

from __future__ import annotations

import numpy as np

from bindercontact._checks import poisson_ratio, positive
from bindercontact.reduced import normal, tangential
from bindercontact.reduced.spheres import checked_geometry, half_gap


def normal_compliance_generic(E1, nu1, E2, R, a, h0=0.0, gap: str = "sphere", levels: int = 8,
                              order: int = 10) -> float:
    """C_z of the sphere-gap normal problem by the generic quadrature Nyström (scalars)."""
    E1, E2, nu1 = float(positive("E1", E1)), float(positive("E2", E2)), float(poisson_ratio("nu1", nu1))
    R, a, h0 = (float(v) for v in checked_geometry(R, a, h0, gap))
    op = normal.nystrom_quad_operator(levels, order)
    beta = np.pi * E1 / ((1.0 - nu1**2) * E2) * (half_gap(a * op.x, R, h0, gap) / a)
    q = np.linalg.solve(np.asarray(op.matrix) + np.diag(beta), np.ones(op.size))
    return (1.0 - nu1**2) / (2.0 * np.pi**2 * a * E1 * float(op.moment @ q))


def tangential_compliance_generic(G1, nu1, G2, R, a, h0=0.0, gap: str = "sphere", levels: int = 20,
                                  order: int = 12, interior: int = 8, grading: float = 0.5) -> float:
    """C_x of the sphere-gap tangential (vector) problem on the tangential solver's panels (scalars)."""
    G1, G2, nu = float(positive("G1", G1)), float(positive("G2", G2)), float(poisson_ratio("nu1", nu1))
    R, a, h0 = (float(v) for v in checked_geometry(R, a, h0, gap))
    key = (levels, order, grading, interior)
    mesh = tangential.make_mesh(*key)
    kappa = np.diag((G1 / G2) * (half_gap(a * mesh.nodes, R, h0, gap) / a))
    L0, L2, Tm2, T0 = (tangential.operator_matrix(key, kind, m)
                       for kind, m in (("L", 0), ("L", 2), ("T", -2), ("T", 0)))
    A = np.block([[(1 - nu / 2) * L0 + kappa, (nu / 2) * Tm2], [(nu / 2) * T0, (1 - nu / 2) * L2 + kappa]])
    rhs = np.concatenate([np.ones(mesh.size), np.zeros(mesh.size)])
    s = np.linalg.solve(A, rhs)[: mesh.size]
    return 1.0 / (2.0 * np.pi * a * G1 * float((mesh.weights * mesh.nodes) @ s))
