r"""Elastic moduli of an isotropic solid, each conversion written once.

Symbols (linear isotropic elasticity, Poisson ratio -1 < nu < 1/2):

* ``E`` Young's modulus: stress over strain in uniaxial stress;
* ``G`` the shear modulus, Lamé's second constant mu, ``G = E/(2 (1 + nu))``;
* ``lambda`` Lamé's first constant, ``lambda = 2 G nu/(1 - 2 nu)``;
* ``M`` the constrained (oedometric) modulus, stress over strain in uniaxial strain,
  ``M = lambda + 2 G = 2 G (1 - nu)/(1 - 2 nu)``: eq. (3) of the paper.

In the paper's formulas E1 is the particle's Young's modulus (Boussinesq, eq. 6) and
E2 the binder's constrained modulus M2 (the thin layer of eq. 5 is in uniaxial
strain); see :mod:`bindercontact.conventions`.

Every function validates its inputs (ValueError naming the parameter), broadcasts
them and returns an array in the unit of the modulus given.
"""

from __future__ import annotations

import numpy as np

from bindercontact._checks import poisson_ratio, positive


def shear_modulus(E, nu) -> np.ndarray:
    """G = E/(2 (1 + nu)): the shear modulus from Young's modulus E and Poisson ratio nu."""
    return positive("E", E) / (2.0 * (1.0 + poisson_ratio("nu", nu)))


def youngs_modulus(G, nu) -> np.ndarray:
    """E = 2 G (1 + nu): Young's modulus from the shear modulus G and Poisson ratio nu."""
    return 2.0 * positive("G", G) * (1.0 + poisson_ratio("nu", nu))


def constrained_modulus(G, nu) -> np.ndarray:
    """M = 2 G (1 - nu)/(1 - 2 nu): the constrained (oedometric) modulus of eq. (3).

    The stiffness of a layer in uniaxial strain, the modulus that the thin-layer law
    w2 = h p/E2 (5) needs for E2. G the shear modulus, nu the Poisson ratio.
    """
    nu = poisson_ratio("nu", nu)
    return 2.0 * positive("G", G) * (1.0 - nu) / (1.0 - 2.0 * nu)


def shear_from_constrained(M, nu) -> np.ndarray:
    """G = M (1 - 2 nu)/(2 (1 - nu)): the shear modulus from the constrained modulus M.

    The inverse of :func:`constrained_modulus`, evaluated as M over the constrained
    modulus of a unit shear modulus.
    """
    return positive("M", M) / constrained_modulus(1.0, nu)


def lame_lambda(G, nu) -> np.ndarray:
    """lambda = 2 G nu/(1 - 2 nu): Lamé's first constant from the shear modulus G and nu."""
    nu = poisson_ratio("nu", nu)
    return 2.0 * positive("G", G) * nu / (1.0 - 2.0 * nu)
