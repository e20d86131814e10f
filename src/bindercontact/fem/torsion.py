r"""A finite-element reference for the twisting (torsion) of the bonded joint.

The joint and its meshes are those of the normal FEM (:mod:`bindercontact.fem.normal`,
:mod:`bindercontact.fem.mesh`): the binder fills 0 <= r <= a, 0 <= z <= h(r) =
h0 (1 + d r^2/a^2) (eq. 1 of the paper), shear modulus G2; the particle, shear modulus
G1, is bonded to it along z = h(r) and stands in for a half-space: the quarter-disk of
radius L about (0, h(a)) above the plane z = h(a), plus the lens h(r) <= z <= h(a) (none
for d = 0). The binder's edge r = a and the plane z = h(a), r > a, are traction-free.
A torque T about the z axis twists the particle.

Torsion of an axisymmetric isotropic body is exactly u = u_theta(r, z) e_theta, with the
strains gamma_rtheta = du/dr - u/r, gamma_thetaz = du/dz and the energy

.. math:: U = \tfrac12 \int G\,(\gamma_{r\theta}^2 + \gamma_{\theta z}^2)\,2\pi r\,dr\,dz \qquad (1)

(no Poisson ratio enters). A scalar problem: quadratic isoparametric triangles
(scikit-fem ``ElementTriP2`` on the ``MeshTri2`` of :func:`~bindercontact.fem.mesh.build_mesh`),
with u = 0 imposed on the axis r = 0. The rigid rotation u = phi r is in this space and
has no strain.

Mid-plane. The two particles are twisted by +T and -T; a rotation about z is unchanged
by the reflection z -> -z, so the solution of this load pair is odd in z and u_theta = 0 on z = 0: the
binder's mid-plane does not rotate.

Exact references. A rigid disc of radius a bonded to a half-space and turned by phi
carries T = 16 G1 a^3 phi/3 (Reissner–Sagoci):

.. math:: \phi/T = 3/(16\,G_1 a^3) \qquad (2)

(:func:`rigid_disc_twisting_compliance`). A point torque M at the surface of the
half-space zeta >= 0 (zeta = z - h(a), into the particle) has the field

.. math:: u_\theta = \frac{M r}{4\pi G R^3},\quad \tau_{r\theta} = -\frac{3 M r^2}{4\pi R^5},
   \quad \tau_{\theta z} = -\frac{3 M r \zeta}{4\pi R^5},\quad R^2 = r^2 + \zeta^2 \qquad (3)

(:func:`point_torque_field`): twice the field of a point torque in the infinite solid,
M r/(8 pi G R^3), whose tau_thetaz vanishes on zeta = 0, so that each half carries M/2;
the traction of (3) on a hemisphere has the moment M (checked by quadrature in the tests).

Far field and the rotation phi. Far from the bond the particle turns rigidly by phi (its
far field, or centroid for a large particle, relative to the mid-plane: the paper's
convention, one particle against the mid-plane) plus the field (3) of the torque
M = -T that the binder applies to it, which decays. On the arc R = L the displacement
phi r + u_far is prescribed, and the joint's field is phi u_A + T u_B: u_A with u_A = r on
the arc (unit rotation, no far field) and u_B with u_B = u_far(M = -1) there, both zero on
the base and the axis. The torques transmitted through the arc are energy products,
M_A = u_A^T K u_A, M_B = u_A^T K u_B, and the balance phi M_A + T M_B = T gives

.. math:: \phi/T = (1 - M_B)/M_A \qquad (4)

with the doubled convergence rate of the energy; M_B, of order (a/L)^3 (1e-5 at L = 30 a,
3e-10 at the default L = 1000 a), removes the leading truncation error, and the next
multipole of (3) that keeps the surface traction-free is (a/L)^2 smaller still. The
unit-rotation field is solved for w_A = u_A - r (zero on the arc and axis, -r on the
base), so that every unknown is of order one. Rigid particle (G1 = inf): the particle is
dropped, the bonded top z = h(r) turned by phi = 1 (u = r there) and T = M_A.

Why the displacement, not the traction, on the arc: loaded by the traction of (3) (the
pattern of :mod:`~bindercontact.fem.normal`), the rigid rotation of the particle's
region, u = phi r up to r = L, is a near-null mode held only by the thin binder: the
sparse solve leaves a relative residual of 1e-5 to 6e-5 that iterative refinement does
not reduce, and phi scattered by 1e-5 relative between meshes without converging
(measured, G1 = G2, h0 = 0.1 a, d = 0.5, gradings 0.25 to 0.09). Clamped at the arc the
problem has no such mode.

Convergence (measured): the compliance approaches from below (the discrete joint is
stiffer) and its change per grading -> grading/sqrt(2) falls 2.6 to 4.3-fold (gradings
0.35 to 0.09; fourfold is the energy rate of quadratic elements). At the default grading
0.18 the error (against the extrapolation from 0.125 and 0.09) is 3e-6 to 7e-6 relative
with an elastic particle (1e-7 for G1 = 100 G2, where the binder's smooth field
dominates), and the two-mesh estimate is 2.8 to 3.6 times the error (G1/G2 = 1e-9 to
100, h0/a = 0.01 to 0.25, d = 0 to 0.9); a stiff binder (G2 = 1e6 to 1e9 G1, d = 0,
h0 = 0.1 a) gives 7.5e-6 below the exact limit (2) plus the binder's 2 h0/(pi G2 a^4).
The rigid particle with d > 0 is off by 5e-8, set by the binder's size cap h0/n_layer
that the grading does not refine: there the estimate (3e-8) does not bound the error. The
rigid particle with d = 0 is the simple shear u = phi r z/h0 (tau_rtheta = 0, so the free
edge is exactly traction-free), which quadratic elements contain: the FEM gives
2 h0/(pi G2 a^4) to round-off (1e-14). The radius L moves the compliance by < 5e-8
relative from L = 30 a to 1000 a (grading 0.125; without M_B it would move by 1e-5).

Cost (single-threaded): a cold solve (mesh, assembly, factorisation) about 0.3 s at the
default grading for h0/a = 0.01 to 0.1 (11 000 to 14 000 dofs), 1.3 s at h0/a = 1e-3; a
solve on a cached geometry 0.06 s; :func:`solve` (two meshes) 0.5 s. The mesh and the
stiffness of each material per unit shear modulus are cached per geometry (h0/a, d) and
resolution. Supported range: that of the normal FEM, :func:`bindercontact.fem.mesh.check_supported`
(at its ends, G1 = G2 and d = 0.5: h0/a = 5, error 1.1e-5 with the estimate 2.4e-5; h0/a = 1e-3,
7e-6 with 2.1e-5, :func:`solve` 2.4 s; G1/G2 = 1e-9 as above; at G1/G2 = 1e6, h0 = 0.1 a,
d = 0.5 the compliance exceeds the rigid particle's by 5.9e-7 relative, proportional to
1/G1 (5.9e-5 at 1e4): the particle's own compliance, no round-off drift).

Units: any consistent set; phi/T in rad/(N m) for Pa and m (1/(modulus length^3)). The
work is done in units of a and G2 and scaled back.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from functools import lru_cache

import numpy as np
import scipy.sparse.linalg as spl

from bindercontact._checks import broadcast, particle_modulus, positive, representable_result, shape_parameter
from bindercontact.fem.mesh import (
    JointMesh,
    Resolution,
    build_mesh,
    check_supported,
    coarser,
    require_packages,
    resolution_from,
    single_value,
)

NAMES = ("G1", "G2", "h0", "d", "a")


# ------------------------------------------------------ exact references ------
def rigid_disc_twisting_compliance(G1, a) -> np.ndarray:
    """phi/T = 3/(16 G1 a^3) of a rigid disc of radius a bonded to a half-space (Reissner–Sagoci).

    T = 16 G1 a^3 phi/3 (eq. 2 of the module docstring); G1 the half-space's shear
    modulus. Units: rad/(N m) for G1 in Pa and a in m.
    """
    G1, a = positive("G1", G1), positive("a", a)
    return 3.0 / (16.0 * G1 * a**3)


def point_torque_field(r, zeta, M, G):
    r"""Displacement and stresses of a torque M e_z at the surface point of a half-space.

    The half-space is zeta >= 0 (zeta measured into the solid), the torque acts on it at
    the origin, about the inward normal. With R = sqrt(r^2 + zeta^2) (eq. 3):

    u_theta = M r/(4 pi G R^3),  tau_rtheta = -3 M r^2/(4 pi R^5),  tau_thetaz = -3 M r zeta/(4 pi R^5).

    It is twice the field of a point torque in the infinite solid, u_theta = M r/(8 pi G R^3),
    whose tau_thetaz vanishes on the plane zeta = 0 (so each half carries M/2). Returns
    ``(u_theta, tau_rtheta, tau_thetaz)``; units of M, G and r as given.
    """
    r = np.asarray(r, dtype=float)
    zeta = np.asarray(zeta, dtype=float)
    R = np.hypot(r, zeta)
    c = M / (4.0 * np.pi)
    return c * r / (G * R**3), -3.0 * c * r * r / R**5, -3.0 * c * r * zeta / R**5


# ------------------------------------------------------------- elasticity -----
def _torsion_form():
    """Torsional stiffness per unit G, the bilinear form of eq. (1):
    2 pi ∫ (gamma_rtheta(u) gamma_rtheta(v) + gamma_thetaz(u) gamma_thetaz(v)) r dr dz,
    gamma_rtheta = du/dr - u/r, gamma_thetaz = du/dz."""
    from skfem import BilinearForm

    @BilinearForm
    def shear(u, v, w):
        r = w.x[0]
        return 2.0 * np.pi * r * ((u.grad[0] - u / r) * (v.grad[0] - v / r) + u.grad[1] * v.grad[1])

    return shear


@dataclass
class TorsionSystem:
    """A meshed geometry with its stiffness per material per unit shear modulus (units of a):
    K = sum over materials of G parts[material]."""

    mesh: JointMesh
    element: object
    basis: object
    parts: dict


def clear_cache() -> None:
    """Forget the cached meshes and stiffness parts (for instance, to time a cold solve)."""
    _system.cache_clear()


@lru_cache(maxsize=8)
def _system(h0: float, d: float, res: Resolution, particle: bool) -> TorsionSystem:
    """Mesh and torsional stiffness parts of one geometry; the shear moduli enter later as factors."""
    from skfem import Basis, ElementTriP2, asm

    mesh = build_mesh(h0, d, res, True, particle)
    element = ElementTriP2()
    form = _torsion_form()
    parts = {}
    for name in np.unique(mesh.material):
        sub = Basis(mesh.mesh, element, intorder=4, elements=np.nonzero(mesh.material == name)[0])
        parts[str(name)] = asm(form, sub).tocsr()
    return TorsionSystem(mesh, element, Basis(mesh.mesh, element, intorder=4), parts)


def _clamped(system: TorsionSystem, clamp: str):
    """Dofs held fixed: the axis, the base z = 0 and the boundary ``clamp`` ("arc" or "interface")."""
    b = system.mesh.boundaries
    dofs = {k: system.basis.get_dofs(np.concatenate([b[n] for n in names if n in b])).all()
            for k, names in (("axis", ("axis_binder", "axis_particle")), ("base", ("base",)), ("clamp", (clamp,)))}
    return dofs, np.unique(np.concatenate(list(dofs.values())))


def _factor(K, free):
    # K is symmetric positive definite on the free dofs (see fem.normal._solve for the options)
    return spl.splu(K[free][:, free].tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                    options={"SymmetricMode": True})


def _with_free_dofs_solved(K, lu, free, fixed, u):
    """``u`` with its free dofs set to the solution of K u = 0 there (values on ``fixed`` given)."""
    u[free] = lu.solve(-(K[free][:, fixed] @ u[fixed]))
    return u


@dataclass
class TorsionFEMSolution:
    """A solved twisted joint.

    ``compliance`` phi/T in the units of the inputs (rad/(N m) for Pa and m);
    ``error_estimate`` |C - C_coarse|/|C| against the mesh of grading * sqrt(2) (NaN
    where not computed); ``rotation`` phi and ``torque`` T in units of a and G2 (the
    solve runs at unit torque, or at unit rotation for a rigid particle);
    ``far_field_torque`` M_B of eq. (4), the torque the far field's own displacement on
    the arc transmits (0 for a rigid particle); ``points`` (2, N) dof coordinates (r, z)/a
    and ``displacement`` u_theta/a there for that load.
    """

    compliance: float
    error_estimate: float
    rotation: float
    torque: float
    far_field_torque: float
    ndof: int
    nelements: int
    points: np.ndarray
    displacement: np.ndarray
    resolution: Resolution


def _twist(system: TorsionSystem, stiffness: float, res: Resolution) -> TorsionFEMSolution:
    """Solve in units of a and G2 (binder G = 1, particle G = ``stiffness``; inf: rigid particle).

    The unit-rotation field u_A = r + w_A (eq. 4) is solved for w_A = u_A - r: zero on the
    axis and on the clamped boundary, -r on the base; all unknowns are of order one. Each
    material's stiffness annihilates the rigid rotation r (K r = 0), so the torques of
    eq. (4), u_A^T K v = w_A^T K v, are evaluated in the binder with u_A (of order one there)
    and in the particle with w_A (u_A grows as r up to L there)."""
    rigid = bool(np.isposinf(stiffness))
    K_b = system.parts["binder"]
    K = K_b if rigid else K_b + stiffness * system.parts["particle"]
    n = K.shape[0]
    dofs, fixed = _clamped(system, "interface" if rigid else "arc")
    free = np.setdiff1d(np.arange(n), fixed)
    lu = _factor(K, free)
    r = system.basis.doflocs[0]
    w_A = np.zeros(n)
    w_A[dofs["base"]] = -r[dofs["base"]]
    w_A = _with_free_dofs_solved(K, lu, free, fixed, w_A)
    u_A = r + w_A

    def torque(v):  # the torque that the field v transmits through the clamped boundary (eq. 4)
        particle = 0.0 if rigid else stiffness * float(w_A @ (system.parts["particle"] @ v))
        return float(u_A @ (K_b @ v)) + particle

    M_A = torque(w_A)
    if rigid:
        phi, T, M_B, u = 1.0, M_A, 0.0, u_A
    else:
        arc = dofs["clamp"]
        u_B = np.zeros(n)
        u_B[arc] = point_torque_field(r[arc], system.basis.doflocs[1, arc] - system.mesh.z_surface, -1.0,
                                      stiffness)[0]
        u_B = _with_free_dofs_solved(K, lu, free, fixed, u_B)
        M_B = torque(u_B)
        T, phi = 1.0, (1.0 - M_B) / M_A  # eq. (4) at unit torque
        u = phi * u_A + u_B
    return TorsionFEMSolution(phi / T, float("nan"), phi, T, M_B, n, system.mesh.mesh.t.shape[1],
                              system.basis.doflocs, u, res)


def _one(name: str, x: np.ndarray) -> float:
    return single_value(name, x, "twisting_compliance")


def _validated(G1, G2, h0, d, a):
    return (_one("G1", particle_modulus("G1", G1)), _one("G2", positive("G2", G2)), _one("h0", positive("h0", h0)),
            _one("d", shape_parameter(d)), _one("a", positive("a", a)))


def _solve_at(G1, G2, h0, d, a, res: Resolution) -> TorsionFEMSolution:
    """One validated joint at one resolution, the compliance scaled back to the inputs' units."""
    with np.errstate(all="ignore"):  # ratios outside float64 are refused by check_supported
        h, stiffness = h0 / a, G1 / G2
    check_supported(h, stiffness, "")
    sol = _twist(_system(h, d, res, not np.isposinf(stiffness)), stiffness, res)
    with np.errstate(all="ignore"):
        C = sol.compliance / (G2 * a**3)
    return replace(sol, compliance=float(representable_result(C, NAMES, (G1, G2, h0, d, a))))


def solve(G1, G2, *, h0, d, a, **resolution) -> TorsionFEMSolution:
    """Solve one twisted joint by FEM, with its two-mesh error estimate (module docstring).

    G1: particle shear modulus (``np.inf``: rigid particle, the binder alone); G2: binder
    shear modulus (torsion involves the shear moduli only); h0: binder thickness on the
    axis (half the gap); d: shape parameter of eq. (1); a: bond radius. Scalars only
    (see :func:`twisting_compliance` for arrays). The compliance is phi/T of one particle
    against the mid-plane in the inputs' units; fields in units of a and G2. Two solves:
    the resolution given and grading * sqrt(2) for ``error_estimate``.
    """
    require_packages()
    args = _validated(G1, G2, h0, d, a)
    res = resolution_from(**resolution)
    sol = _solve_at(*args, res)
    C_coarse = _solve_at(*args, coarser(res)).compliance
    return replace(sol, error_estimate=abs(sol.compliance - C_coarse) / abs(sol.compliance))


# ---------------------------------------------------------- public results ----
def twisting_compliance(G1, G2, *, h0, d, a, **resolution) -> np.ndarray:
    """Twisting compliance C_t = phi/T of the joint by FEM (phi of one particle's far field
    against the mid-plane; centre-to-centre torsional spring 1/(2 C_t)).

    Arguments broadcast (one solve per element): G1 the particle's shear modulus
    (``np.inf``: rigid particle), G2 the binder's; h0, d, a as eq. (1). Units
    rad/(N m) for Pa and m (1/(modulus length^3) in general). ``resolution``: keywords
    of :class:`bindercontact.fem.mesh.Resolution`.
    """
    require_packages()
    G1, G2, h0, d, a = _broadcast_joint(G1, G2, h0, d, a)
    res = resolution_from(**resolution)
    args = [x.ravel() for x in (G1, G2, h0, d, a)]
    out = np.empty(G1.size)
    for i in np.lexsort((args[3], args[2] / args[4])):  # one geometry after another: its mesh is reused
        out[i] = _solve_at(*(float(x[i]) for x in args), res).compliance
    return out.reshape(G1.shape)


def twisting_compliance_with_error(G1, G2, *, h0, d, a, **resolution):
    """(C_t, error_estimate): C_t at the given resolution and the relative |C_t - C_check|/|C_t|,
    C_check on the mesh of grading * sqrt(2) (the convention of
    :func:`bindercontact.fem.normal.normal_compliance_with_error`). Arguments as
    :func:`twisting_compliance`; C_t in rad/(N m), the estimate dimensionless.
    """
    res = resolution_from(**resolution)
    kw = {f.name: getattr(res, f.name) for f in fields(Resolution)}
    C = twisting_compliance(G1, G2, h0=h0, d=d, a=a, **kw)
    kw["grading"] = coarser(res).grading
    C_coarse = twisting_compliance(G1, G2, h0=h0, d=d, a=a, **kw)
    return C, np.abs(C - C_coarse) / np.abs(C)


def _broadcast_joint(G1, G2, h0, d, a):
    return broadcast(G1=np.asarray(particle_modulus("G1", G1), dtype=float), G2=positive("G2", G2),
                     h0=positive("h0", h0), d=shape_parameter(d), a=positive("a", a))
