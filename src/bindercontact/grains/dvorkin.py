r"""Dvorkin's contact-cement stiffness factors and this project's contact compliance.

Dvorkin's variables
-------------------
The contact-cement model (Dvorkin, Nur & Yin 1994; Dvorkin & Nur 1996; the Rock
Physics Handbook, §5.4) gives a random pack of identical grains (radius R,
coordination number C_n, porosity phi_c) cemented at the contacts the moduli

.. math:: K = \tfrac16 C_n(1-\varphi_c)\,M_c\,\hat S_n,\qquad
          G = \tfrac35 K + \tfrac{3}{20} C_n(1-\varphi_c)\,G_c\,\hat S_\tau,

``M_c`` the cement's constrained modulus, ``G_c`` its shear modulus, with the
stiffness factors ``Ŝn(Λn, α)``, ``Ŝτ(Λτ, α, ν)`` of

.. math:: \Lambda_n = \frac{2G_c(1-\nu)(1-\nu_c)}{\pi G(1-2\nu_c)} = \frac{M_c(1-\nu)}{\pi G}
          = \frac{2E_2(1-\nu_1^2)}{\pi E_1},\qquad
          \Lambda_\tau = \frac{G_c}{\pi G} = \frac{G_2}{\pi G_1},\qquad \alpha = \frac{a}{R}

(``G``, ``ν`` the grain's; ``E1 = 2G(1 + ν)``; ``E2 = M_c``, ``G2 = G_c``).

From the pack's moduli to one contact (derived, not assumed)
------------------------------------------------------------
Under a uniform strain the centres move affinely: a contact with unit normal n and
branch vector 2R n closes by ``δ_cc = 2R n·ε·n`` and slides by
``2R (ε·n - (n·ε·n) n)``. With centre-to-centre springs ``k_n``, ``k_t`` the
contact force is ``k_n δ_cc n + k_t (...)``, and the stress is the volume average
``σ = (N_c/V) <f ⊗ 2R n>`` over ``N_c/V = C_n(1-φ)·3/(8πR^3)`` contacts per volume.
Isotropic averages over n (``<n_i n_j> = δ_ij/3``, ``<n_i n_j n_k n_l>`` =
``(δ_ij δ_kl + δ_ik δ_jl + δ_il δ_jk)/15``) give

.. math:: K = \frac{C_n(1-\varphi)}{6\pi R}\,k_n,\qquad
          G = \frac{C_n(1-\varphi)}{10\pi R}\Big(k_n + \tfrac32 k_t\Big).

In this project's convention (``C = δ/P`` with δ ONE particle's centroid relative to
the mid-plane, so ``k = 1/(2C)``) this is ``K = C_n(1-φ)/(12πR C_z)``,
``G = C_n(1-φ)/(20πR) (1/C_z + 1.5/C_x)`` (:func:`pack_moduli`), the form coded for
Hertz–Mindlin packs with ``S_n = 1/C_z``, ``S_τ = 1/C_x`` (tested against both libraries).
Equating with Dvorkin's K and G:

.. math:: \frac{1}{C_z} = 2\pi R\,M_c\,\hat S_n,\qquad \frac{1}{C_x} = 2\pi R\,G_c\,\hat S_\tau,

and the 3/5 K term of G is the same averaging's normal part. So
``k_n = π R M_c Ŝn`` centre to centre. In the dimensionless solution of
:mod:`bindercontact.reduced.spheres` (touching, h0 = 0): ``Ŝn = 2α Q/Λn`` with ``Q = ∫ q x dx``,
and ``Ŝτ = α ∫ S x dx/(π Λτ)``; ``Ŝn`` depends on (Λn, α) alone, ``Ŝτ`` also on ν.

The rigid-bond bound (cement infinitely stiff: the grain bonded over r <= a, C_z = C2z,
C_x = C2x of eqs. (24), (25)) is the largest stiffness the model allows:
``Ŝn <= 2α/(π^2 Λn)``, ``Ŝτ <= 4α/(π^2 (2 - ν) Λτ)``.
"""

from __future__ import annotations

import importlib

import numpy as np

from bindercontact._checks import broadcast, choice, in_range, poisson_ratio, positive
from bindercontact.conventions import PROBLEMS
from bindercontact.reduced import spheres

#: The (Λ, α) box over which the dvorkin stage compares the fit with the exact model.
COMPARED_LAMBDA = (0.01, 10.0)
COMPARED_ALPHA = (0.02, 0.6)


def _ratio(alpha):
    return in_range("alpha", alpha, 0.0, 1.0, lo_open=True, hi_open=False)


# --------------------------------------------------------- dimensionless ----
def normal_lambda(E1, nu1, E2) -> np.ndarray:
    """Λn = 2 E2 (1 - nu1^2)/(pi E1): E1 the grain's Young's modulus, E2 the cement's constrained modulus."""
    return 2.0 * positive("E2", E2) * (1.0 - poisson_ratio("nu1", nu1) ** 2) / (np.pi * positive("E1", E1))


def shear_lambda(G1, G2) -> np.ndarray:
    """Λτ = G2/(pi G1): G1 the grain's, G2 the cement's shear modulus."""
    return positive("G2", G2) / (np.pi * positive("G1", G1))


# ------------------------------------------------------------ conversion ----
def normal_factor(C, R, E2) -> np.ndarray:
    """Ŝn = 1/(2 pi R E2 C_z) from a normal compliance C_z (length/force), R the grain radius, E2 = M_c."""
    return 1.0 / (2.0 * np.pi * positive("R", R) * positive("E2", E2) * positive("C", C))


def normal_compliance_from_factor(S, R, E2) -> np.ndarray:
    """C_z = 1/(2 pi R E2 Ŝn): the per-contact compliance (one particle) a factor Ŝn stands for."""
    return 1.0 / (2.0 * np.pi * positive("R", R) * positive("E2", E2) * positive("S", S))


def shear_factor(C, R, G2) -> np.ndarray:
    """Ŝτ = 1/(2 pi R G2 C_x) from a tangential compliance C_x, G2 the cement's shear modulus."""
    return 1.0 / (2.0 * np.pi * positive("R", R) * positive("G2", G2) * positive("C", C))


def shear_compliance_from_factor(S, R, G2) -> np.ndarray:
    """C_x = 1/(2 pi R G2 Ŝτ)."""
    return 1.0 / (2.0 * np.pi * positive("R", R) * positive("G2", G2) * positive("S", S))


def rigid_bond_normal_factor(Lambda_n, alpha) -> np.ndarray:
    """Ŝn of the rigid bond (C_z = C2z = (1 - nu^2)/(2 a E1)): 2 alpha/(pi^2 Λn), the model's upper bound."""
    return 2.0 * _ratio(alpha) / (np.pi**2 * positive("Lambda_n", Lambda_n))


def rigid_bond_shear_factor(Lambda_t, alpha, nu1) -> np.ndarray:
    """Ŝτ of the rigid bond (C_x = C2x = (2 - nu)/(8 a G1)): 4 alpha/(pi^2 (2 - nu) Λτ)."""
    return 4.0 * _ratio(alpha) / (np.pi**2 * (2.0 - poisson_ratio("nu1", nu1)) * positive("Lambda_t", Lambda_t))


def exact_normal_factor(Lambda_n, alpha, gap: str = "sphere"):
    """(Ŝn, relative error estimate) of the touching pair (h0 = 0) from :mod:`bindercontact.reduced.spheres`.

    Solved in units R = 1, E1 = 1, nu1 = 0 (Ŝn depends on E1, nu1, E2 only through Λn),
    E2 = pi Λn/2, a = alpha. Broadcast over the inputs.
    """
    Lambda_n, alpha = broadcast(Lambda_n=positive("Lambda_n", Lambda_n), alpha=_ratio(alpha))
    E2 = 0.5 * np.pi * Lambda_n
    C, err = spheres.normal_compliance_with_error(1.0, 0.0, E2, R=1.0, a=alpha, h0=0.0, gap=gap)
    return normal_factor(C, 1.0, E2), err


def exact_shear_factor(Lambda_t, alpha, nu1, gap: str = "sphere"):
    """(Ŝτ, relative error estimate) of the touching pair, vector model; units R = 1, G1 = 1, G2 = pi Λτ."""
    Lambda_t, alpha, nu1 = broadcast(Lambda_t=positive("Lambda_t", Lambda_t), alpha=_ratio(alpha),
                                     nu1=poisson_ratio("nu1", nu1))
    G2 = np.pi * Lambda_t
    C, err = spheres.tangential_compliance_with_error(1.0, nu1, G2, R=1.0, a=alpha, h0=0.0, gap=gap)
    return shear_factor(C, 1.0, G2), err


# ------------------------------------------------------------------ packs ---
def pack_moduli(Cz, Cx, R, coordination, porosity, shear_reduction=1.0):
    """(K, G) of a random pack of identical grains from the per-contact compliances (module docstring).

    ``K = C_n (1 - phi)/(12 pi R C_z)``, ``G = C_n (1 - phi)/(20 pi R) (1/C_z + 1.5 f/C_x)``;
    ``Cz``, ``Cx`` one particle's compliances (length/force), ``R`` grain radius,
    ``coordination`` C_n, ``porosity`` phi in [0, 1), ``shear_reduction`` f in [0, 1]
    scales the tangential stiffness as the libraries' option of that name does. Units
    of force/length^2.
    """
    Cz, Cx, R = positive("Cz", Cz), positive("Cx", Cx), positive("R", R)
    n, phi = positive("coordination", coordination), in_range("porosity", porosity, 0.0, 1.0)
    f = in_range("shear_reduction", shear_reduction, 0.0, 1.0, hi_open=False)
    density = n * (1.0 - phi) / (np.pi * R)
    return density / (12.0 * Cz), density / 20.0 * (1.0 / Cz + 1.5 * f / Cx)


def hertz_contact_radius(pressure, R, G, nu, coordination, porosity) -> np.ndarray:
    r"""Contact radius of a Hertz pack under confining pressure (length).

    The same averaging gives the mean contact force ``F = 4 pi R^2 P/(C_n (1 - phi))``
    and Hertz for equal spheres ``a^3 = 3 F R (1 - nu)/(8 G)``, so
    :math:`a = R\,[3\pi(1-\nu)P/(2 C_n(1-\varphi)G)]^{1/3}`.
    """
    P, R, G = positive("pressure", pressure), positive("R", R), positive("G", G)
    nu = poisson_ratio("nu", nu)
    n, phi = positive("coordination", coordination), in_range("porosity", porosity, 0.0, 1.0)
    force = 4.0 * np.pi * R**2 * P / (n * (1.0 - phi))
    return np.cbrt(3.0 * force * R * (1.0 - nu) / (8.0 * G))


# -------------------------------------------------------------- the fit ---
def fitted_factor(problem: str, M1, nu1, M2, alpha) -> float:
    """Dvorkin's fitted factor Ŝn (``problem="normal"``) or Ŝτ at one point, as
    ``open_petro_elastic`` codes it (an optional dependency: the ``rockphysics`` extra).

    ``M1`` the grain's Young's (normal) or shear (tangential) modulus, ``nu1`` its
    Poisson ratio, ``M2`` the cement's constrained (normal) or shear modulus,
    ``alpha`` = a/R. Dimensionless; may be negative outside the fit's range.
    """
    choice("problem", problem, PROBLEMS)
    try:  # the module (its package re-exports a function of the same name)
        fit = importlib.import_module("open_petro_elastic.material.sandstone.contact_cement")
    except ImportError as exc:  # pragma: no cover - the rockphysics extra is not installed
        raise ImportError("Dvorkin's value needs the optional dependency open_petro_elastic "
                          "(pip install 'bindercontact[rockphysics]')") from exc
    M1, nu1, M2 = (float(v) for v in (positive("M1", M1), poisson_ratio("nu1", nu1), positive("M2", M2)))
    alpha = float(_ratio(alpha))
    if problem == "normal":
        G1 = M1 / (2.0 * (1.0 + nu1))
        # a cement with nu_c = 0 and G_c = E2/2 has constrained modulus E2: the same Λn
        return float(fit.normal_stiffness(nu1, 0.0, 0.5 * M2, G1, alpha))
    return float(fit.shear_stiffness(M2, M1, nu1, alpha))
