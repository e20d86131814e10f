r"""Normal compliance of the joint with the binder's free edge: a Kantorovich layer on an exact half-space.

Eq. (7) treats the binder as a bed of independent springs in uniaxial strain
(w = h p/E2) and the particle as a half-space loaded by normal pressure only. Both
fail as the binder thickens: its free edge at r = a bulges (the uniaxial constraint
is released there) and the bonded interface carries radial shear, which stiffens
the particle. This model keeps full linear elasticity in the binder's energy and
the exact half-space in the particle, and reduces only the binder's (and the
lens's) variation through the thickness.

Geometry and conventions are those of the FEM reference (:mod:`bindercontact.fem.normal`):
upper half of the symmetric joint, mid-plane z = 0; binder 0 <= z <= h(r) =
h0 (1 + d r^2/a^2), r <= a, shear modulus G2, Poisson ratio nu2, edge r = a free;
particle (Young's modulus E1, Poisson ratio nu1) bonded to it: for d > 0 a lens of
particle material fills h(r) <= z <= H = h(a), above it the half-space z >= H,
whose surface is free for r > a. delta is the approach of the particle's far field
to the mid-plane, C = delta/P (paper's convention).

Kinematics (Kantorovich)
------------------------
With :math:`\zeta = z/h(r)` and ``n`` modes (:mod:`bindercontact.layer.energy`),

.. math:: u_r = u_s(r) + \sum_{k=1}^{n} U_k(r)\,(1-\zeta^{2k}), \qquad
          u_z = \zeta\,v_s(r) + \sum_{k=1}^{n} W_k(r)\,\zeta\,(1-\zeta^{2k}),

(``u_s``, ``v_s`` the displacement of the binder's top; ``n = 1`` is the classical
parabolic bulge of bonded elastomer layers), and in the lens, with
:math:`\eta = (z-h)/(H-h)`, linear interpolation between the binder's top and the
half-space's surface ``(u_h, v_h)`` plus ``m`` bubbles :math:`\eta^j(1-\eta)`,
written in the jump ``u_h - u_s`` across the lens, which keeps the system well
conditioned as d -> 0 (:mod:`bindercontact.layer.energy`).

Energy functional
-----------------
Let ``x`` collect the fields and :math:`\tau = (\tau_r, \tau_z)` the traction the
layer exerts on the half-space's surface (z into the solid). The joint's state is
the stationary point of the hybrid functional

.. math:: \Pi[x, \tau] = U_b[x] + U_l[x] + \int_{r<a} \tau\cdot(u_h + \delta\,e_z)\,dA
          - \tfrac12\int_{r<a}\tau\cdot\mathcal{G}\tau\,dA ,

``U_b``, ``U_l`` the strain energies of binder and lens integrated over their true
domains, every strain component kept,

.. math:: U = 2\pi\int\!\!\int \big(G\,\varepsilon:\varepsilon
          + \tfrac{\lambda}{2}(\operatorname{tr}\varepsilon)^2\big)\,r\,dz\,dr,

:math:`\mathcal{G}` the half-space's exact surface compliance (Boussinesq, Cerruti
and both cross terms, :mod:`bindercontact.layer.halfspace`) and ``-delta e_z + G tau``
the particle's surface displacement. Variation in ``x`` gives the layer's equilibrium
under the traction ``-tau``; in the through-thickness integrated energy density
:math:`\bar W(r; f, f')` of each field ``f`` it is the Euler–Lagrange system

.. math:: -\frac{1}{r}\frac{d}{dr}\Big(r\,\frac{\partial\bar W}{\partial f'}\Big)
          + \frac{\partial\bar W}{\partial f} = (\text{traction term, for } u_h, v_h),
          \qquad r\,\frac{\partial\bar W}{\partial f'}\Big|_{r=a} = 0,

whose natural boundary condition at r = a is the free edge (no fitted constant:
the bulging follows from the energy). Variation in ``tau`` gives compatibility:
the layer's surface moves with the particle's. P is :math:`\int\tau_z\,dA`.

Ritz–Galerkin system
--------------------
All fields and both traction components are expanded on the same C0 basis
(:mod:`bindercontact.layer.basis`; radial fields vanish at r = 0). With the layer's
stiffness :math:`K = 2G_2 S_b + \lambda_2 V_b + 2G_1 S_l + \lambda_1 V_l`, the mass
matrix ``B`` of the traction–displacement pairing, the half-space's Galerkin
compliance ``G`` and :math:`c = B\,e_z`:

.. math:: K x + B_s^T \tau = 0, \qquad B x_s + \delta\,c - G\tau = 0
          \;\Rightarrow\; (G + B\,(K^{-1})_{ss}\,B)\,\tau = \delta\,c, \qquad
          C = \frac{1}{c^T (G + B (K^{-1})_{ss} B)^{-1} c},

``s`` the half-space's surface dofs. ``K`` is banded in the node-major layout
(banded Cholesky); ``G`` depends on the resolution only and is cached. A rigid
particle (E1 = inf) fixes the binder's top: ``C = 1/(e^T S e)``, ``S`` the
binder's stiffness condensed onto its top.

Accuracy and cost (measured in ``tests/test_layer.py`` and the ``adequacy_layer``
dataset): the Ritz kinematics make the layer too stiff, so C approaches the
elastic value from below as ``modes`` grows; ``normal_compliance_with_error``
returns C at ``modes`` with the estimate ``|C(modes) - C(modes - 2)|/C``. The
resolution's own error is below 3e-5 at the defaults. Round-off: the stiffness's condition
number is 4e7-1e9 over the box and reaches 2.6e9 at thick, soft, nearly incompressible
binders (Legendre thickness modes, :func:`bindercontact.layer.energy.thickness_modes`;
the lens in its jump), so C depends on the BLAS kernels and threads at the level of 1e-11
(q = ln(C/C_reduced) moved by at most 4.0e-11 over every node of the layer tables under
another kernel, :mod:`bindercontact.replication.reproducibility`), far below the mode
estimate. Units: any consistent set
(work in units of a and G2); C in length/force.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.linalg import cho_solve_banded, cholesky_banded

from bindercontact._checks import (
    broadcast,
    integer,
    particle_modulus,
    poisson_ratio,
    positive,
    representable_result,
    shape_parameter,
)
from bindercontact.layer.basis import panel_basis
from bindercontact.layer.energy import banded_to_dense, field_dofs, fixed_dofs, layer_parts, surface_loads
from bindercontact.layer.halfspace import compliance_matrix, halfspace_parts
from bindercontact.moduli import lame_lambda, shear_modulus

#: Default number of binder modes and of lens modes.
DEFAULT_MODES = 4
DEFAULT_LENS_MODES = 1

#: Default resolution of the radial basis (see :func:`bindercontact.layer.basis.panel_edges`).
DEFAULT_RESOLUTION = {"levels": 8, "ratio": 0.35, "rim": 0.5, "coarse": 2, "order": 4, "quad": 7}


def _resolution(resolution) -> tuple:
    unknown = sorted(set(resolution) - set(DEFAULT_RESOLUTION))
    if unknown:
        raise ValueError(f"resolution={unknown!r} is not allowed (allowed: {sorted(DEFAULT_RESOLUTION)})")
    res = {**DEFAULT_RESOLUTION, **resolution}
    panel_basis(*(res[k] for k in DEFAULT_RESOLUTION))  # validates
    return tuple(res[k] for k in DEFAULT_RESOLUTION)


@lru_cache(maxsize=16)
def _pairing(resolution: tuple) -> tuple:
    """The mass matrix B on (radial, axial) coefficients and c = B e_z."""
    basis = panel_basis(*resolution)
    Phi = basis.dense("values")
    M = (Phi * (2.0 * np.pi * basis.w.ravel() * basis.x.ravel())[:, None]).T @ Phi
    N = basis.size
    B = np.zeros((2 * N - 1, 2 * N - 1))
    B[: N - 1, : N - 1] = M[1:, 1:]
    B[N - 1:, N - 1:] = M
    c = B @ np.concatenate([np.zeros(N - 1), np.ones(N)])
    return B, c


def _stiffness(parts, nu2, G1, nu1, lens=True):
    """The layer's K in units of G2 (banded; the lens with shear modulus G1/G2), the
    fixed dofs decoupled with a unit diagonal."""
    S, V = parts.binder
    K = 2.0 * S + float(lame_lambda(1.0, nu2)) * V
    if lens and parts.lens is not None:
        K = K + 2.0 * G1 * parts.lens[0] + float(lame_lambda(G1, nu1)) * parts.lens[1]
    u = K.shape[0] - 1
    k = np.arange(1, u + 1)
    for dof in fixed_dofs(parts):
        K[u - k, dof + k] = 0.0  # K[dof, dof + k]
        K[u - k[:dof], dof] = 0.0  # K[dof - k, dof]
        K[u, dof] = 1.0
    return K


def _rigid_particle(parts, nu2) -> float:
    """C a G2 with the binder's top fixed (u_s = 0, v_s = -1): C = 1/(e^T S e)."""
    binder = [parts.fields.index(f) for f in parts.fields if f[0] in "UW" or f in parts.top]
    dofs = np.flatnonzero(np.isin(np.arange(parts.size * len(parts.fields)) % len(parts.fields), binder))
    K = banded_to_dense(_stiffness(parts, nu2, 0.0, 0.0, lens=False))[np.ix_(dofs, dofs)]
    where = np.full(parts.size * len(parts.fields), -1)
    where[dofs] = np.arange(dofs.size)
    top = where[field_dofs(parts, "vs")]
    held = where[field_dofs(parts, "us")]
    free = np.setdiff1d(np.arange(dofs.size), np.concatenate([top, held]))
    e = np.zeros(dofs.size)
    e[top] = 1.0
    e[free] = -np.linalg.solve(K[np.ix_(free, free)], K[np.ix_(free, top)].sum(axis=1))
    return 1.0 / float(e @ K @ e)


def _dimensionless(E1, nu1, nu2, h0, d, modes, lens_modes, res) -> float:
    """C a G2 of one joint (a = 1, G2 = 1; E1 in units of G2, inf for a rigid particle)."""
    parts = layer_parts(h0, d, modes, lens_modes, res)
    if np.isinf(E1):
        return _rigid_particle(parts, nu2)
    G1 = float(shear_modulus(E1, nu1))
    K = _stiffness(parts, nu2, G1, nu1)
    T = surface_loads(parts)
    flexibility = T.T @ cho_solve_banded((cholesky_banded(K, lower=False), False), T)
    B, c = _pairing(res)
    A = compliance_matrix(E1, nu1, halfspace_parts(*res)) + B @ flexibility @ B
    return 1.0 / float(c @ np.linalg.solve(A, c))


def _inputs(E1, nu1, G2, nu2, h0, d, a):
    return broadcast(E1=particle_modulus("E1", E1), nu1=poisson_ratio("nu1", nu1), G2=positive("G2", G2),
                     nu2=poisson_ratio("nu2", nu2), h0=positive("h0", h0), d=shape_parameter(d),
                     a=positive("a", a))


def pointwise_compliance(dimensionless, arrays, modes, lens_modes, res, modulus: str = "E1") -> np.ndarray:
    """C = dimensionless(M1/G2, nu1, nu2, h0/a, d, modes, lens_modes, res)/(a G2), one solve
    for each element of the broadcast ``arrays`` (M1, nu1, G2, nu2, h0, d, a), M1 the
    particle's modulus, named ``modulus`` (E1 normal, G1 tangential). Ratios and results
    outside float64, and systems that are not definite in float64, raise ValueError."""
    names = (modulus, "nu1", "G2", "nu2", "h0", "d", "a")
    flat = [x.ravel() for x in arrays]
    M1, nu1, G2, nu2, h0, d, a = flat
    with np.errstate(all="ignore"):  # ratios outside float64 are refused just below
        stiffness, thickness = M1 / G2, h0 / a
    representable_result(np.where(np.isposinf(M1), 1.0, stiffness), names, flat, f"stiffness ratio {modulus}/G2")
    representable_result(thickness, names, flat, "thickness ratio h0/a")
    out = np.empty(M1.size)
    for i in range(M1.size):
        try:
            with np.errstate(all="ignore"):  # an overflow in the assembly ends in the errors caught here
                C = dimensionless(float(stiffness[i]), float(nu1[i]), float(nu2[i]), float(thickness[i]),
                                  float(d[i]), modes, lens_modes, res)
        except (np.linalg.LinAlgError, ValueError) as exc:  # not definite, or not finite, in float64
            where = ", ".join(f"{n}={float(x[i])!r}" for n, x in zip(names, flat))
            raise ValueError(f"the layer model's system is not positive definite in float64 at {where} "
                             f"({modulus}/G2={float(stiffness[i]):.3g}, h0/a={float(thickness[i]):.3g}; {exc}; "
                             "allowed: joints it can factorise; its bound is validated only in the box "
                             "bindercontact.fastlaw.envelope.BOX)") from None
        with np.errstate(all="ignore"):
            out[i] = C / (a[i] * G2[i])
    return representable_result(out, names, flat).reshape(arrays[0].shape)


def normal_compliance(E1, nu1, G2, nu2, *, h0, d, a, modes=DEFAULT_MODES, lens_modes=DEFAULT_LENS_MODES,
                      **resolution) -> np.ndarray:
    """Normal compliance C = delta/P of the joint, binder's edge included (module docstring).

    E1: particle Young's modulus (``np.inf``: rigid particle); nu1 its Poisson ratio;
    G2, nu2: binder shear modulus and Poisson ratio; h0, d, a: eq. (1). Arguments
    broadcast (one solve per element). ``modes``: binder modes n >= 0; ``lens_modes``:
    lens bubbles m >= 0 (d > 0 only); ``resolution``: keys of :data:`DEFAULT_RESOLUTION`.
    Units: any consistent set, C in length/force.
    """
    modes = integer("modes", modes, 0, 12)
    lens_modes = integer("lens_modes", lens_modes, 0, 6)
    return pointwise_compliance(_dimensionless, _inputs(E1, nu1, G2, nu2, h0, d, a), modes, lens_modes,
                                _resolution(resolution))


def normal_compliance_with_error(E1, nu1, G2, nu2, *, h0, d, a, modes=DEFAULT_MODES,
                                 lens_modes=DEFAULT_LENS_MODES, **resolution):
    """(C, error_estimate): C of :func:`normal_compliance` at ``modes`` (>= 2) and
    ``|C - C_check|/C`` with C_check at ``modes - 2``.

    The Ritz kinematics approach elasticity from below (C rises with the modes); at
    the measured convergence rate (error ~ n^-1.7 to n^-2) the estimate exceeds
    C's modelling error two- to threefold at n = 4. Dimensionless estimate.
    """
    modes = integer("modes", modes, 2, 12)
    C = normal_compliance(E1, nu1, G2, nu2, h0=h0, d=d, a=a, modes=modes, lens_modes=lens_modes, **resolution)
    C_check = normal_compliance(E1, nu1, G2, nu2, h0=h0, d=d, a=a, modes=modes - 2, lens_modes=lens_modes, **resolution)
    return C, np.abs(C - C_check) / np.abs(C)
