r"""Tangential compliance of the joint with the binder's free edge: the Kantorovich layer in mode 1 on a half-space.

The reduced tangential model (:mod:`bindercontact.reduced.tangential`) treats the binder as
a bed of shear springs and the particle as a half-space under tangential traction
only. The binder passes the force to the particle at a lever arm, so the bonded
interface also carries normal traction (a moment) and the particle tilts; the
binder's free edge relaxes its shear. This model keeps full linear elasticity in the
binder's (and the lens's) energy and the exact half-space (Cerruti, Boussinesq and
both cross terms) in the particle, and reduces only the variation through the
thickness, as :mod:`bindercontact.layer.normal` does for the normal load.

Geometry and conventions: those of the tangential FEM
(:mod:`bindercontact.fem.tangential`): upper half of the antisymmetric joint, binder
0 <= z <= h(r) = h0 (1 + d r^2/a^2), r <= a, shear modulus G2, Poisson ratio nu2,
edge free; the particle (shear modulus G1, Poisson ratio nu1) fills the lens
h(r) <= z <= H = h(a) (d > 0) and the half-space z >= H, free for r > a. A force
T e_x loads the particle; delta is the x-displacement of its far field relative to
the mid-plane with the rotation about the y-axis through the origin taken out (the
FEM's delta), C = delta/T; the centre-to-centre spring is 1/(2C).

Kinematics (first azimuthal mode)
---------------------------------
:math:`u_r = U\cos\theta`, :math:`u_\theta = -V\sin\theta`, :math:`u_z = W\cos\theta`,
:math:`A = (U+V)/2`, :math:`B = (U-V)/2`, :math:`\zeta = z/h(r)`, ``n`` modes:

.. math:: (A, B) = \zeta\,(a_s, b_s) + \sum_{k=1}^{n}(A_k, B_k)\,\zeta(1-\zeta^{2k}),\qquad
          W = w_s + \sum_{k=1}^{n} W_k\,(1-\zeta^{2k}),

odd in-plane and even normal displacement: on the mid-plane U = V = 0 and
sigma_zz = 0, the FEM's antisymmetry conditions, hold for every member. The lens
interpolates linearly between the binder's top and the half-space's surface
``(a_h, b_h, w_h)`` (written as the jump across the lens) plus ``m`` bubbles
(:mod:`bindercontact.layer.tangential_energy`).

Hybrid functional
-----------------
The particle's surface moves rigidly with its far field (translation delta e_x,
rotation omega about the y-axis through the origin, whose surface values are the
modes ``t``: A = 1 and ``rho``: A = H, W = -r) plus the half-space's response
:math:`\mathcal{G}\tau` to the traction tau the layer exerts on it
(:mod:`bindercontact.layer.tangential_halfspace`). The state is the stationary point of

.. math:: \Pi[x, \tau, \omega] = U_b[x] + U_l[x]
          + \langle\tau,\, u_h - \delta\,t - \omega\,\rho\rangle
          - \tfrac12\langle\tau, \mathcal{G}\tau\rangle,\qquad
          \langle\tau, u\rangle = \pi\int_0^a(\tau_A A + \tau_B B + \tau_z W)\,r\,dr,

``U_b``, ``U_l`` the mode-1 strain energies over the true domains (every strain
component kept; the free edge is the natural boundary condition). Variation in x:
the layer's equilibrium under -tau; in tau: compatibility,
:math:`u_h = \delta t + \omega\rho + \mathcal{G}\tau`; in omega:
:math:`\langle\tau,\rho\rangle = 0`, the moment balance (the mid-plane, with
sigma_zz = 0, carries no moment about the origin, so the interface's normal
traction makes the couple H T about the surface point that balances the force's
lever arm: the particle receives the moment and tilts, with no assumption added).
The force on the particle is :math:`T = -\langle\tau, t\rangle`.

Solution. The joint's rigid rotation ``n`` (x-part of omega) is a zero-energy mode of
``K = 2 S_b + \lambda_2 V_b + 2 G_1 S_l + \lambda_1 V_l`` (units of G2); omega = 0 is
taken without loss, and ``F`` is the surface flexibility of K with one dof of w_s
pinned (its row and column zero; K = U^T U banded, F = Y^T Y with Y = U^{-T} E_s), a
particular solution whenever the moment balance holds. With the pairing's mass
matrix ``M``, :math:`c = Mt`, :math:`r = M\rho`, :math:`\mathsf{A} = \mathcal{G} + M F M`
and delta = 1:

.. math:: \begin{pmatrix}\mathsf{A} & -r\\ -r^T & 0\end{pmatrix}
          \begin{pmatrix}\tau\\ \alpha\end{pmatrix} = \begin{pmatrix}-c\\ 0\end{pmatrix}
          \;\Rightarrow\; \frac1C = T = c^T\mathsf{A}^{-1}c
          - \frac{(r^T\mathsf{A}^{-1}c)^2}{r^T\mathsf{A}^{-1}r},

alpha the layer's rotation. Rigid particle (G1 = inf): the binder's top translated
by delta = 1 (a rigid rotation about the origin costs nothing) and C = 1/(e^T S e),
``S`` the binder's stiffness condensed on its top: the binder alone, as in the FEM.
Stiff binder (G2 -> inf): the binder only rotates about the origin, the interface is a
bonded rigid disc at height H, and C -> C11 - 2 H C12 + H^2 C22 (the disc's
compliances, :func:`bindercontact.layer.tangential_halfspace.disc_compliance`).

Checks (``tests/test_layer_tangential.py``; defaults: 4 modes, 1 lens bubble, the
resolution of :mod:`bindercontact.layer.normal`): the half-space alone gives Mindlin's punch
(2 - nu)/(8 G a) to 3e-6, the bonded disc's stiffnesses 4.45341 (free to tilt) and
4.54291 (tilt prevented) at nu = 0.2 in units of G a, its coupling ln(3 - 4 nu)/(2 pi)
to 3e-6 and the FEM disc's 2x2 compliance to 3e-5 of C11; the joint's rigid rotation
has zero energy; the stiff binder (G2 = 1e7 G1, d = 0) meets C11 - 2 H C12 + H^2 C22 to
3e-6; the rigid particle meets the FEM binder alone to 8e-5; the resolution moves C by
< 1e-5. Ritz kinematics make the layer too stiff, so C rises toward elasticity with
the modes; ``tangential_compliance_with_error`` returns C at ``modes`` and
``|C(modes) - C(modes - 2)|/C``. Against mode-1 FEM on 32 held-out points over h0/a
0.01-0.25, nu2 0-0.45, G1/G2 0.01-100, d 0-0.9, nu1 0-0.4 (the ``layer_tangential``
adequacy set): within 0.11 % (median 0.012 %), the estimate plus FEM's covering every
point; by modes n = 1, 2, 4, 6 the largest error is 0.57, 0.26, 0.11, 0.06 %. At the
box's thick corners (h0 = 0.25 a, nu2 = 0.45) the error reaches 0.15 % (d = 0.9,
G1 = G2). Cost: about 9 ms a solve at d = 0 and 15 ms at d > 0 for a new geometry
(assembly included), 13-20 ms with the estimate (one core). Units: any consistent
set, C in length/force (1/(length * modulus)).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import cho_factor, cho_solve, cholesky_banded
from scipy.linalg.lapack import dtbtrs

from bindercontact._checks import broadcast, integer, particle_modulus, poisson_ratio, positive, shape_parameter
from bindercontact.layer.energy import banded_to_dense, field_dofs, surface_loads
from bindercontact.layer.normal import DEFAULT_LENS_MODES, DEFAULT_MODES, _resolution, _stiffness, pointwise_compliance
from bindercontact.layer.tangential_energy import tangential_layer_parts
from bindercontact.layer.tangential_halfspace import pairing, tangential_compliance_matrix, tangential_halfspace_parts


def _rigid_particle(parts, nu2) -> float:
    """C a G2 with the binder's top translated by 1 (a_s = 1, b_s = w_s = 0)."""
    binder = [i for i, f in enumerate(parts.fields) if not (f.endswith("j") or f.startswith("L"))]
    F = len(parts.fields)
    dofs = np.flatnonzero(np.isin(np.arange(parts.size * F) % F, binder))
    K = banded_to_dense(_stiffness(parts, nu2, 0.0, 0.0, lens=False))[np.ix_(dofs, dofs)]
    where = np.full(parts.size * F, -1)
    where[dofs] = np.arange(dofs.size)
    moved = where[field_dofs(parts, "as")]
    held = where[np.concatenate([field_dofs(parts, "bs"), field_dofs(parts, "ws")])]
    axis = where[[i for i in binder if parts.fields[i] in parts.radial]]  # node 0 of the held fields
    free = np.setdiff1d(np.arange(dofs.size), np.concatenate([moved, held, axis]))
    e = np.zeros(dofs.size)
    e[moved] = 1.0
    e[free] = -np.linalg.solve(K[np.ix_(free, free)], K[np.ix_(free, moved)].sum(axis=1))
    return 1.0 / float(e @ K @ e)


def _dimensionless(G1, nu1, nu2, h0, d, modes, lens_modes, res) -> float:
    """C a G2 of one joint (a = 1, G2 = 1; G1 in units of G2, inf for a rigid particle)."""
    parts = tangential_layer_parts(h0, d, modes, lens_modes, res)
    if np.isinf(G1):
        return _rigid_particle(parts, nu2)
    K = _stiffness(parts, nu2, G1, nu1)
    u, F = K.shape[0] - 1, len(parts.fields)
    pin = (parts.size - 1) * F + parts.fields.index("ws")  # w_s at the rim
    k = np.arange(1, u + 1)
    right = k[pin + k < K.shape[1]]
    K[u - right, pin + right] = 0.0  # K[pin, pin + k]
    K[u - k[:pin], pin] = 0.0  # K[pin - k, pin]
    K[u, pin] = 1.0
    rhs = surface_loads(parts)
    rhs[pin] = 0.0
    Y, info = dtbtrs(cholesky_banded(K, lower=False), rhs, uplo="U", trans="T")  # K = U^T U: Y = U^-T rhs
    if info:
        raise np.linalg.LinAlgError(f"dtbtrs: info = {info}")
    flexibility = Y.T @ Y
    M, t, tilt = pairing(res)
    H = h0 * (1.0 + d)
    A = tangential_compliance_matrix(G1, nu1, tangential_halfspace_parts(*res)) + M @ flexibility @ M
    c, r = M @ t, M @ (H * t + tilt)
    factor = cho_factor(A)
    Ac, Ar = cho_solve(factor, c), cho_solve(factor, r)
    return 1.0 / float(c @ Ac - (r @ Ac) ** 2 / (r @ Ar))


def _inputs(G1, nu1, G2, nu2, h0, d, a):
    return broadcast(G1=particle_modulus("G1", G1), nu1=poisson_ratio("nu1", nu1), G2=positive("G2", G2),
                     nu2=poisson_ratio("nu2", nu2), h0=positive("h0", h0), d=shape_parameter(d),
                     a=positive("a", a))


def tangential_compliance(G1, nu1, G2, nu2, *, h0, d, a, modes=DEFAULT_MODES, lens_modes=DEFAULT_LENS_MODES,
                          **resolution) -> np.ndarray:
    """Tangential compliance C = delta_x/T of the joint, binder's edge and particle's tilt
    included (module docstring).

    G1: particle shear modulus (``np.inf``: rigid particle), nu1 its Poisson ratio; G2,
    nu2: the binder's; h0, d, a: eq. (1). Arguments broadcast (one solve per element).
    ``modes``: binder modes n >= 0; ``lens_modes``: lens bubbles m >= 0 (d > 0 only);
    ``resolution``: keys of :data:`bindercontact.layer.normal.DEFAULT_RESOLUTION`. Units: any
    consistent set, C in 1/(length * modulus).
    """
    modes = integer("modes", modes, 0, 12)
    lens_modes = integer("lens_modes", lens_modes, 0, 6)
    return pointwise_compliance(_dimensionless, _inputs(G1, nu1, G2, nu2, h0, d, a), modes, lens_modes,
                                _resolution(resolution), modulus="G1")


def tangential_compliance_with_error(G1, nu1, G2, nu2, *, h0, d, a, modes=DEFAULT_MODES,
                                     lens_modes=DEFAULT_LENS_MODES, **resolution):
    """(C, error_estimate): C of :func:`tangential_compliance` at ``modes`` (>= 2) and
    ``|C - C_check|/C`` with C_check at ``modes - 2``. Dimensionless estimate."""
    modes = integer("modes", modes, 2, 12)
    C = tangential_compliance(G1, nu1, G2, nu2, h0=h0, d=d, a=a, modes=modes, lens_modes=lens_modes, **resolution)
    C_check = tangential_compliance(G1, nu1, G2, nu2, h0=h0, d=d, a=a, modes=modes - 2, lens_modes=lens_modes,
                                    **resolution)
    return C, np.abs(C - C_check) / np.abs(C)
