r"""The rigid-binder and rigid-particle limits of the exact laws, with their first corrections.

Both exact laws are written as ``C = (C1 + C2) exp(F)``, ``C1`` the rigid-particle
(binder) compliance, ``C2`` the rigid-binder (particle) compliance of the paper, and
``F`` a function of one binder parameter ``eps``, the shape parameter ``d`` and, for
the tangential vector model, ``gamma = (nu1/(2 - nu1))^2``:

* normal, eq. (7): ``eps = pi h0 E1/((1 - nu1^2) a E2)`` (:func:`bindercontact.reduced.normal.binder_parameter`),
  ``C1/C2 = k eps`` with ``k = 2/(pi^2 X)``, ``C/C2 = 1/(pi^2 Q)``,
  ``Q = ∫_0^1 q x dx`` for ``(eps h + W) q = 1``, ``h = 1 + d x^2``, ``W`` the
  Boussinesq operator of :mod:`bindercontact.reduced.normal`;
* tangential vector model: dividing both mode equations of
  :mod:`bindercontact.reduced.tangential` by ``1 - nu1/2`` leaves
  ``(eps h + L0) S + beta T_-2 D = 1``, ``(eps h + L2) D + beta T_0 S = 0`` with
  ``eps = 2 G1 h0/((2 - nu1) G2 a)``, ``beta = nu1/(2 - nu1)`` and the operators
  ``(1/2pi)∫ L_m rho drho`` (``L0 = W/(2 pi)``: it maps 1 to ``(2/pi) E(x)``).
  Eliminating D gives ``(eps h + L0 - beta^2 T_-2 (eps h + L2)^-1 T_0) S = 1``: C
  depends on nu1 only through ``gamma = beta^2``, which lies in ``[0, 1/9]`` for every
  Poisson ratio in (-1, 0.5). ``C1/C2 = k eps`` with ``k = 4/(pi X)`` and
  ``C/C2 = 2/(pi Q)``, ``Q = ∫_0^1 S x dx``.

``X = ln(1 + d)/d`` (19); ``E`` the complete elliptic integral of the second kind.

At ``nu1 = 0`` (``gamma = 0``) the tangential equation is ``(eps h + W/(2 pi)) S = 1``,
i.e. eq. (7) with ``eps_normal = 2 pi eps``: ``F_tangential(eps, d, 0) =
F_normal(2 pi eps, d)`` exactly. The two tables are built by different solvers
(:mod:`bindercontact.reduced.normal`, :mod:`bindercontact.reduced.tangential`) and agree on this
identity to 6e-15 (``tests/test_interpolated.py``).

Rigid binder, eps -> 0
----------------------
With ``<f, g> = ∫_0^1 f g x dx`` and the symmetric (reciprocal) operator,
differentiating ``(eps h + W) q = 1`` gives ``dQ/deps = -<q, h q>``. At ``eps = 0``
``q`` is the punch density, ``q0 = (1 - x^2)^(-1/2)/pi^2`` (normal) or
``S0 = (2/pi)(1 - x^2)^(-1/2)``, ``D0 = 0`` (Mindlin's bonded punch), and
``<q0, h q0>`` diverges logarithmically at the rim, ``x h/(1 - x^2) ~ (1 + d)/(2(1 - x))``.
The binder term cuts the divergence off at the edge layer ``1 - x ~ eps``, so
``dQ/deps = -c0^2 (1 + d)/2 ln(1/eps) + O(1)`` with ``c0 = Q(0)``, and

.. math:: \frac{C}{C_2} = 1 + \varepsilon\,[\alpha \ln(1/\varepsilon) + b(d,\gamma)]
          + O(\varepsilon^2\ln^2\varepsilon),\qquad
          \alpha_{normal} = \frac{1+d}{2\pi^2},\quad \alpha_{tangential} = \frac{1+d}{\pi},

``alpha`` independent of nu1 (the D mode lives in the edge layer). Since
``(C1 + C2)/C2 = 1 + k eps``, ``F = eps [alpha ln(1/eps) + b - k] + O(eps^2 ln^2 eps)``.
Checked against the solvers (``tests/test_interpolated.py``): the step of
``(C/C2 - 1)/eps`` per decade of eps between 1e-9 and 1e-7 is ``alpha ln 10`` to
within 1e-5 relative, normal and tangential, d = 0 and 0.999, nu1 = 0 and 0.499.

Rigid particle, eps -> infinity
-------------------------------
The Neumann series ``q = (eps h)^-1 sum_n (-W (eps h)^-1)^n 1`` converges for eps
above the norm of ``W h^-1``: ``Q = X/(2 eps) - A/eps^2 + O(eps^-3)`` with
``A = <h^-1, W h^-1>``, hence

.. math:: C = C_1 + c_\infty(d)\,C_2 + O(C_2/\varepsilon),\qquad
          c_\infty = \frac{4 A}{\pi^2 X^2},

and ``F = ln(1 + (c_inf - 1)/(1 + k eps)) + O(eps^-2)``. In the tangential model
the D mode enters at ``O(gamma eps^-3)`` and ``L0 = W/(2 pi)``, so ``c_inf(d)`` is
the same function for both laws. At ``d = 0``, ``W 1 = 4 E(x)`` and
``∫_0^1 4 E(x) x dx = 8/3`` give ``c_inf(0) = 32/(3 pi^2) = 1.0807593``
(:func:`rigid_particle_constant`): the exact coefficient of ``C2`` that the upper
bound (31) replaces by ``b1(0) = 1.1477``.

Beyond the table
----------------
:mod:`bindercontact.fastlaw.interpolated` tabulates F for ``eps`` in ``[eps_lo, eps_hi]`` and
continues it with these forms, their one free coefficient (``b`` or ``c_inf``) taken
from the table's edge value so that F is continuous there
(:func:`beyond_rigid_binder`, :func:`beyond_rigid_particle`). The neglected next
orders are ``O(eps_lo^2 ln^2 eps_lo)`` and ``O(eps_hi^-2)`` relative: about 4e-16
and 1e-16 for the table's ``eps_lo = 1e-9`` and ``eps_hi = 1e8``.
"""

from __future__ import annotations

import numpy as np
from scipy.special import xlogy

#: c_inf(0) = 32/(3 pi^2): the rigid-particle constant of a flat binder (d = 0).
RIGID_PARTICLE_CONSTANT_FLAT = 32.0 / (3.0 * np.pi**2)


def shape_factor(d) -> np.ndarray:
    """X(d) = ln(1 + d)/d of eq. (19), X(0) = 1; no input checks (callers check d)."""
    d = np.asarray(d, dtype=float)
    safe = np.where(d == 0.0, 1.0, d)
    return np.where(d == 0.0, 1.0, np.log1p(safe) / safe)


def fraction_slope(problem: str, d) -> np.ndarray:
    """k with C1/C2 = k eps: ``2/(pi^2 X)`` (normal) or ``4/(pi X)`` (tangential)."""
    X = shape_factor(d)
    return 2.0 / (np.pi**2 * X) if problem == "normal" else 4.0 / (np.pi * X)


def log_coefficient(problem: str, d) -> np.ndarray:
    """alpha of C/C2 = 1 + eps [alpha ln(1/eps) + b]: (1 + d)/(2 pi^2) or (1 + d)/pi."""
    d = np.asarray(d, dtype=float)
    return (1.0 + d) / (2.0 * np.pi**2) if problem == "normal" else (1.0 + d) / np.pi


def beyond_rigid_binder(F_edge, eps_edge, eps, alpha) -> np.ndarray:
    """F for eps below the table: eps [alpha ln(eps_edge/eps) + F_edge/eps_edge].

    This is ``eps (alpha ln(1/eps) + b - k)`` with ``b - k`` fixed by continuity at
    ``eps_edge``; exact 0 at eps = 0.
    """
    eps = np.asarray(eps, dtype=float)
    return alpha * (eps * np.log(eps_edge) - xlogy(eps, eps)) + eps * (F_edge / eps_edge)


def beyond_rigid_particle(F_edge, eps_edge, eps, k) -> np.ndarray:
    """F for eps above the table: ln(1 + g/(1 + k eps)), g = (e^F_edge - 1)(1 + k eps_edge).

    ``g = c_inf - 1 + O(1/eps_edge)`` is fixed by continuity at ``eps_edge``.
    """
    g = np.expm1(F_edge) * (1.0 + k * eps_edge)
    return np.log1p(g / (1.0 + k * np.asarray(eps, dtype=float)))


def rigid_particle_constant(d, operator) -> np.ndarray:
    """c_inf(d) = 4 <1/h, W 1/h>/(pi^2 X^2) from a discretized eq. (7) operator.

    ``operator``: a :class:`bindercontact.reduced.normal.DiscreteOperator` (e.g.
    ``normal.accurate_operator(14, 14)``). The check of the table's rigid-particle
    continuation; ``32/(3 pi^2)`` at d = 0.
    """
    d = np.atleast_1d(np.asarray(d, dtype=float))
    inv_h = 1.0 / (1.0 + d[:, None] * operator.x[None, :] ** 2)
    A = np.einsum("ki,ij,kj->k", inv_h * operator.moment[None, :], operator.matrix, inv_h)
    return 4.0 * A / (np.pi**2 * shape_factor(d) ** 2)
