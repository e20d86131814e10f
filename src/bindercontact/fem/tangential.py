r"""A finite-element reference for the tangential problem: mode 1 of the axisymmetric body.

The joint and its meshes are those of the normal FEM (:mod:`bindercontact.fem.normal`,
:mod:`bindercontact.fem.mesh`): binder 0 <= z <= h(r), particle above it bonded along
z = h(r), a quarter-disk of radius L about (0, h(a)) standing in for the half-space.
A tangential force T e_x loads the particle. The geometry is axisymmetric and the load
is the first azimuthal harmonic, so the displacement is exactly

.. math:: u_r = U(r,z)\cos\theta,\quad u_\theta = -V(r,z)\sin\theta,\quad u_z = W(r,z)\cos\theta

(the semi-analytical, Fourier-mode technique): a 2D problem in three fields. A rigid
translation along x is U = V = 1, W = 0; a rigid rotation about the y-axis through
the origin, u = omega (z, 0, -x), is (U, V, W) = omega (z, z, -r).

Weak form. The strains are e_rr = U_r cos, e_zz = W_z cos, e_tt = (U - V)/r cos,
g_rz = (U_z + W_r) cos, g_rt = -(V_r + (U - V)/r) sin, g_tz = -(V_z + W/r) sin, and
the angular integrals of cos^2 and sin^2 are both pi, so the strain energy is
U_e = (1/2) ∫∫ pi r [2G (e_rr^2 + e_zz^2 + e_tt^2 + (g_rz^2 + g_rt^2 + g_tz^2)/2)
+ lambda (e_rr + e_zz + e_tt)^2] dr dz in the amplitudes; a surface traction
t = (T_r cos, -T_th sin, T_z cos) does the work pi ∫ (T_r U + T_th V + T_z W) r ds.
The unknowns are A = (U + V)/2, B = (U - V)/2 and W (quadratic triangles for each),
because on the axis u must be single-valued: W = 0 and U = V there, i.e. B = 0.

Mid-plane. The two particles are loaded by +T and -T; reflected in z = 0 the load of
the upper one becomes +T on the lower one, so the solution is antisymmetric:
u_x(x, y, -z) = -u_x(x, y, z), u_y likewise, u_z(x, y, -z) = u_z(x, y, z). On z = 0
this forces u_x = u_y = 0 and, as du_z/dz and the in-plane strains are odd in z,
sigma_zz = 0: **in-plane displacement zero, normal traction zero** (A = B = 0, W free).
The shear tractions are free to act and carry -T; the normal traction being zero,
the mid-plane carries no moment about the y-axis, so the load on the truncation arc
must have zero moment about the origin. Conversely a rigid rotation of the whole
joint about the y-axis through the origin meets these conditions: it is the one
zero-energy mode, removed by pinning one W once the load is in exact moment balance.

Far field. Outside the arc the particle is a half-space (surface z = h(a), depth
zeta = z - h(a)) loaded at its surface point by the force the binder transmits, -T e_x
(Cerruti, Johnson 1985 eqs. 3.86), and by the couple h(a) T e_y that keeps the joint
in moment balance; a surface couple's field is the x-derivative of Boussinesq's,
M_y d/dx u_B (normal forces ±P at x = ∓eps/2, P eps = M_y). Their traction
sigma(u_far).n (stresses by complex-step differentiation, exact to rounding) is applied
on the arc; the couple's amount is set so that the discrete load vector f has
f.n_rot = 0 exactly (n_rot the rotation mode), which it meets to quadrature accuracy
at h(a) T (checked). Without the couple the load is not in balance and no solution
exists.

The displacement delta. Far from the bond the particle moves as delta e_x plus a
rotation about the origin plus u_far, which decays; by reciprocity with the arc load
(force T_h, zero moment),

.. math:: \delta = \Big(f^T u_h - \int_{\Gamma_L} t\cdot u_{far}\,dA\Big)\Big/T_h,

the energy functional of the normal FEM (doubled convergence rate; the subtraction
removes the O(a/L) truncation error). delta is the x-displacement of one particle's
far field (its centroid, for a large particle) relative to the mid-plane, the
package's convention; the centre-to-centre spring is 1/(2C). Rigid particle
(G1 = inf): the bonded top z = h(r) is translated by delta = 1 and T = 2 U_e/delta
(a rigid particle may also rotate about the origin at no cost, so this is the
free-to-tilt value the joint approaches).

Particle alone (a rigid disc of radius a on z = 0): ``"bonded"`` (u = 0 under the
disc) gives the disc's 2x2 compliance in translation and tilt from two load cases
(Cerruti force and surface couple on the arc), C_ij = (f_i.u_j - ∫ t_i.u_far,j dA)
/(g_i g_j), g the quadrature force and moment; loads are the force along x and the
moment about y the disc applies to the half-space, displacements its translation and
rotation relative to the far field (z into the solid). ``"frictionless"`` (Mindlin's
punch: u_x = delta, u_y = 0, sigma_zz = 0 under the disc) has the tilt free and gives
(2 - nu)/(8 G a) exactly.

Checks (tests/test_fem_tangential.py; grading 0.18 unless said): Mindlin's punch
-2.2e-5, -2.3e-5, -5.1e-5 relative at nu = 0, 0.2, 0.45 (from below); the bonded disc at
nu = 0.2, in units of G a, stiffness 4.54302 with tilt prevented and 4.45352 free to
tilt, and the moment that prevents the tilt (C12/C22) T = 0.125482 T a, against
4.5429, 4.4534 and ln(3 - 4 nu)/(2 pi) = 0.125487 of an independent mode-1 solution;
the binder alone, C/C1x - 1 vanishing linearly with h0/a; the stiff binder (G2/G1 =
1e5, d = 0, h0 = 0.25 a) within 5e-5 of C11 - 2 h C12 + h^2 C22. The compliance error
falls 4.0 and 2.9-fold per grading / sqrt(2); L = 30 a to 3000 a moves it by < 1e-6.

Error estimate, units: as the normal FEM (two gradings, grading and grading sqrt(2);
the mesh and the stiffness parts cached per geometry). Work in units of a and of the
binder's (for the disc, the particle's) shear modulus, scaled back: compliance in
1/(length * modulus) of the inputs.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from functools import lru_cache

import numpy as np
import scipy.sparse.linalg as spl

from bindercontact._checks import (
    broadcast,
    choice,
    particle_modulus,
    poisson_ratio,
    positive,
    representable_result,
    shape_parameter,
)
from bindercontact.fem.mesh import (
    JointMesh,
    MaterialSystem,
    Resolution,
    assemble_material_system,
    build_mesh,
    check_supported,
    coarser,
    require_packages,
    resolution_from,
)
from bindercontact.moduli import lame_lambda

DISC_INTERFACES = ("bonded", "frictionless")


# ------------------------------------------------------------ far fields ------
def cerruti_displacement(x, y, z, nu):
    """Displacement of a unit surface force along +x at the origin of the half-space z >= 0
    (G = 1; Johnson 1985, eqs. 3.86). Complex-safe, for complex-step derivatives."""
    R = np.sqrt(x * x + y * y + z * z)
    Rz, c = R + z, 1.0 - 2.0 * nu
    k = 1.0 / (4.0 * np.pi)
    return (k * (1.0 / R + x * x / R**3 + c * (1.0 / Rz - x * x / (R * Rz**2))),
            k * (x * y / R**3 - c * x * y / (R * Rz**2)),
            k * (x * z / R**3 + c * x / (R * Rz)))


def couple_displacement(x, y, z, nu):
    """Displacement of a unit surface couple M_y = 1 at the origin of the half-space z >= 0
    (G = 1): d/dx of Boussinesq's field u_B of a unit normal force into the solid,
    u_B = ((x z/R^3 - (1 - 2 nu) x q), (y z/R^3 - (1 - 2 nu) y q), z^2/R^3 + 2 (1 - nu)/R)/(4 pi),
    q = 1/(R (R + z)), dq/dx = -x s, s = (2R + z)/(R^3 (R + z)^2). Complex-safe."""
    R = np.sqrt(x * x + y * y + z * z)
    Rz, c = R + z, 1.0 - 2.0 * nu
    q, s = 1.0 / (R * Rz), (2.0 * R + z) / (R**3 * Rz**2)
    k = 1.0 / (4.0 * np.pi)
    return (k * (z / R**3 - 3.0 * x * x * z / R**5 - c * (q - x * x * s)),
            k * (-3.0 * x * y * z / R**5 + c * x * y * s),
            k * (-3.0 * x * z * z / R**5 - 2.0 * (1.0 - nu) * x / R**3))


def _traction(field, x, y, z, n, nu):
    """(u, t): displacement and traction sigma.n (G = 1) of a Cartesian field at points."""
    h = 1e-30
    u = np.array([c.real for c in field(x, y, z, nu)])
    grad = np.empty((3, 3) + np.shape(x))
    for j in range(3):
        p = [x + 0j, y + 0j, z + 0j]
        p[j] = p[j] + 1j * h
        grad[:, j] = np.array([c.imag / h for c in field(*p, nu)])
    eps = 0.5 * (grad + grad.transpose(1, 0, *range(2, grad.ndim)))
    sigma = 2.0 * eps + float(lame_lambda(1.0, nu)) * np.trace(grad) * np.eye(3).reshape((3, 3) + (1,) * np.ndim(x))
    return u, np.einsum("ij...,j...->i...", sigma, n)


def arc_loads(mesh: JointMesh, element, field, nu, z0):
    """Mode-1 load vector of ``field``'s traction on the arc, its quadrature force along x
    and moment about the y-axis through (0, z0), and the functional v -> ∫ t.v_field dA
    as a function of a second field (G1 = 1)."""
    from skfem import FacetBasis, Functional, LinearForm, asm

    fb = FacetBasis(mesh.mesh, element, facets=mesh.boundaries["arc"], intorder=6)

    def amplitudes(w, f):  # (T_r, T_th, T_z), (U, V, W) from the field at theta = 0 and pi/2
        r, zeta = w.x[0], w.x[1] - mesh.z_surface
        zero = np.zeros_like(r)
        u0, t0 = _traction(f, r, zero, zeta, np.array([w.n[0], zero, w.n[1]]), nu)
        u1, t1 = _traction(f, zero, r, zeta, np.array([zero, w.n[0], w.n[1]]), nu)
        return (t0[0], t1[0], t0[2]), (u0[0], u1[0], u0[2])

    @LinearForm
    def load(v, w):
        (tr, tt, tz), _ = amplitudes(w, field)
        return np.pi * w.x[0] * ((tr + tt) * v[0] + (tr - tt) * v[1] + tz * v[2])

    @Functional
    def force(w):
        (tr, tt, _), _ = amplitudes(w, field)
        return np.pi * w.x[0] * (tr + tt)

    @Functional
    def moment(w):
        (tr, tt, tz), _ = amplitudes(w, field)
        return np.pi * w.x[0] * ((w.x[1] - z0) * (tr + tt) - w.x[0] * tz)

    def work_with(other):
        @Functional
        def work(w):
            (tr, tt, tz), _ = amplitudes(w, field)
            _, (U, V, W) = amplitudes(w, other)
            return np.pi * w.x[0] * (tr * U + tt * V + tz * W)
        return float(asm(work, fb))

    return asm(load, fb), float(asm(force, fb)), float(asm(moment, fb)), work_with


def _scaled(field, scale):
    return lambda x, y, z, nu: tuple(scale * c for c in field(x, y, z, nu))


# ------------------------------------------------------------ elasticity ------
def _mode1_forms():
    """Mode-1 elasticity split as K = sum over materials of 2G S + lambda B (module docstring)."""
    from skfem import BilinearForm

    def strains(q, r):  # e_rr, e_zz, e_tt, g_rz, g_rt, g_tz from (A, B, W)
        B, W = q[1], q[2]
        dA, dB, dW = q.grad[0], q.grad[1], q.grad[2]
        return (dA[0] + dB[0], dW[1], 2.0 * B / r, dA[1] + dB[1] + dW[0],
                dA[0] - dB[0] + 2.0 * B / r, dA[1] - dB[1] + W / r)

    @BilinearForm
    def shear(u, v, w):
        e, f = strains(u, w.x[0]), strains(v, w.x[0])
        return np.pi * w.x[0] * (e[0] * f[0] + e[1] * f[1] + e[2] * f[2]
                                 + 0.5 * (e[3] * f[3] + e[4] * f[4] + e[5] * f[5]))

    @BilinearForm
    def volumetric(u, v, w):
        e, f = strains(u, w.x[0]), strains(v, w.x[0])
        return np.pi * w.x[0] * (e[0] + e[1] + e[2]) * (f[0] + f[1] + f[2])

    return shear, volumetric


def clear_cache() -> None:
    """Forget the cached meshes and mode-1 stiffness parts."""
    _system.cache_clear()


@lru_cache(maxsize=8)
def _system(h0: float, d: float, res: Resolution, binder: bool, particle: bool) -> MaterialSystem:
    """Mesh and mode-1 stiffness parts of one geometry; moduli enter later as scalar factors."""
    from skfem import ElementTriP2, ElementVector

    mesh = build_mesh(h0, d, res, binder, particle)
    return assemble_material_system(mesh, ElementVector(ElementTriP2(), dim=3), _mode1_forms())


@dataclass
class TangentialFEMSolution:
    """A solved tangential joint: ``compliance`` delta/T (units of the inputs), ``approach``
    delta and ``force`` T_h in units of a and of the modulus unit, ``couple`` the far-field
    couple per unit force that balances the discrete load (h(a)/a to quadrature accuracy),
    ``force_balance`` T_h - 1, and the mesh size."""

    compliance: float
    approach: float
    force: float
    couple: float
    force_balance: float
    ndof: int
    nelements: int


def _stiffness(system, moduli):
    return sum(2.0 * G * S + float(lame_lambda(G, nu)) * B
               for name, (S, B) in system.parts.items() for G, nu in [moduli[name]])


def _dofs(system, names, component):
    b = system.mesh.boundaries
    facets = np.concatenate([b[k] for k in names if k in b])
    return system.basis.get_dofs(facets).all(component)


def _factor(K, free):
    # K is symmetric positive definite on the free dofs (see fem._solve for the options)
    return spl.splu(K[free][:, free].tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                    options={"SymmetricMode": True})


def _rotation_mode(system):
    """Nodal values of the rigid rotation about the y-axis through the origin, (A, B, W) = (z, 0, -r)."""
    basis = system.basis
    ia, _, iw = basis.split_indices()
    n = np.zeros(basis.N)
    n[ia] = basis.doflocs[1, ia]
    n[iw] = -basis.doflocs[0, iw]
    return n


def _solve_balanced(system, K, fixed, nu1, z0):
    """Solve under the far field -Cerruti + s couple at (0, z0), s chosen so that the load
    does no work on the rotation mode; one W dof pinned. Returns (u, f, T_h, s, work_far)."""
    field_F = _scaled(cerruti_displacement, -1.0)
    fF, TF, _, work_F = arc_loads(system.mesh, system.element, field_F, nu1, z0)
    fM, _, _, work_M = arc_loads(system.mesh, system.element, couple_displacement, nu1, z0)
    n = _rotation_mode(system)
    s = -float(fF @ n) / float(fM @ n)
    f = fF + s * fM
    _, _, iw = system.basis.split_indices()
    candidates = np.setdiff1d(iw, fixed)
    pin = candidates[np.argmax(np.abs(n[candidates]))]
    fixed = np.union1d(fixed, [pin])
    free = np.setdiff1d(np.arange(K.shape[0]), fixed)
    u = np.zeros(K.shape[0])
    u[free] = _factor(K, free).solve(f[free])
    far = lambda x, y, z, nu: tuple(a + s * b for a, b in zip(field_F(x, y, z, nu),  # noqa: E731
                                                               couple_displacement(x, y, z, nu)))
    work_far = work_F(far) + s * work_M(far)
    return u, f, TF, s, work_far


def solve(G1, nu1, G2, nu2, *, h0, d, a, **resolution) -> TangentialFEMSolution:
    """Tangential FEM of one joint (scalars): G1, nu1 the particle's shear modulus (``np.inf``:
    rigid particle) and Poisson ratio, G2, nu2 the binder's, h0, d, a as eq. (1)."""
    require_packages()
    G1 = float(particle_modulus("G1", G1))
    nu1, nu2 = float(poisson_ratio("nu1", nu1)), float(poisson_ratio("nu2", nu2))
    G2, h0, a = float(positive("G2", G2)), float(positive("h0", h0)), float(positive("a", a))
    d = float(shape_parameter(d))
    res = resolution_from(**resolution)
    rigid = bool(np.isposinf(G1))
    with np.errstate(all="ignore"):  # ratios outside float64 are refused by check_supported
        h, stiffness = h0 / a, G1 / G2
    check_supported(h, stiffness, "")
    system = _system(h, d, res, True, not rigid)
    moduli = {"binder": (1.0, nu2)}
    if not rigid:
        moduli["particle"] = (stiffness, nu1)
    K = _stiffness(system, moduli)
    fixed = [_dofs(system, ["axis_binder", "axis_particle"], c) for c in ("u^2", "u^3")]
    fixed += [_dofs(system, ["base"], c) for c in ("u^1", "u^2")]
    if rigid:
        top = [_dofs(system, ["interface"], c) for c in ("u^1", "u^2", "u^3")]
        fixed = np.unique(np.concatenate(fixed + top))
        u = np.zeros(K.shape[0])
        u[top[0]] = 1.0  # unit translation delta along x: A = 1, B = W = 0
        free = np.setdiff1d(np.arange(K.shape[0]), fixed)
        u[free] = _factor(K, free).solve(-(K[free][:, fixed] @ u[fixed]))
        T = float(u @ (K @ u))
        sol = TangentialFEMSolution(1.0 / T, 1.0, T, float("nan"), 0.0, K.shape[0], system.mesh.mesh.t.shape[1])
    else:
        fixed = np.unique(np.concatenate(fixed))
        u, f, T, s, work_far = _solve_balanced(system, K, fixed, nu1, 0.0)
        delta = (float(f @ u) - work_far * G2 / G1) / T
        sol = TangentialFEMSolution(delta / T, delta, T, s, T - 1.0, K.shape[0], system.mesh.mesh.t.shape[1])
    with np.errstate(all="ignore"):
        C = sol.compliance / (a * G2)
    C = float(representable_result(C, ("G1", "nu1", "G2", "nu2", "h0", "d", "a"), (G1, nu1, G2, nu2, h0, d, a)))
    return replace(sol, compliance=C)


def solve_disc(nu, interface="bonded", **resolution) -> np.ndarray:
    """The rigid disc of radius 1 on the half-space (G = 1), by mode-1 FEM.

    ``"bonded"``: the 2x2 compliance [[C11, C12], [C12, C22]] in (force x, moment y) and
    (translation x, rotation y) (module docstring), units 1/(G a), 1/(G a^2), 1/(G a^3).
    ``"frictionless"`` (Mindlin: sigma_zz = 0 under the disc, tilt free): the 1x1 translation
    compliance, exactly (2 - nu)/8. The mesh is the normal FEM's punch mesh.
    """
    require_packages()
    nu = float(poisson_ratio("nu", nu))
    choice("interface", interface, DISC_INTERFACES)
    res = resolution_from(**resolution)
    system = _system(1.0, 0.0, res, False, True)
    K = _stiffness(system, {"particle": (1.0, nu)})
    axis = [_dofs(system, ["axis_particle"], c) for c in ("u^2", "u^3")]
    disc = [_dofs(system, ["interface"], c) for c in (("u^1", "u^2", "u^3") if interface == "bonded"
                                                     else ("u^1", "u^2"))]
    fixed = np.unique(np.concatenate(axis + disc))
    if interface == "frictionless":
        u, f, T, _, work_far = _solve_balanced(system, K, fixed, nu, 0.0)
        return np.array([[(float(f @ u) - work_far) / T**2]])
    free = np.setdiff1d(np.arange(K.shape[0]), fixed)
    lu = _factor(K, free)
    cases = []
    for field in (_scaled(cerruti_displacement, -1.0), _scaled(couple_displacement, -1.0)):
        f, F, M, work = arc_loads(system.mesh, system.element, field, nu, 0.0)
        u = np.zeros(K.shape[0])
        u[free] = lu.solve(f[free])
        cases.append((f, u, field, work, F if abs(F) > abs(M) else M))  # F = 1 or M = 1; the other ~ 0
    C = np.empty((2, 2))
    for i, (f_i, _, _, work_i, g_i) in enumerate(cases):
        for j, (_, u_j, field_j, _, g_j) in enumerate(cases):
            C[i, j] = (float(f_i @ u_j) - work_i(field_j)) / (g_i * g_j)
    return C


# ---------------------------------------------------------- public results ----
def tangential_compliance(G1, nu1, G2, nu2, *, h0, d, a, **resolution) -> np.ndarray:
    """Tangential compliance C = delta_x/T of the joint by mode-1 FEM (delta_x of one particle's
    far field relative to the mid-plane; centre-to-centre spring 1/(2C)).

    Arguments broadcast (one solve per element): G1, nu1 the particle's shear modulus
    (``np.inf``: rigid particle) and Poisson ratio; G2, nu2 the binder's; h0, d, a as
    eq. (1). Units 1/(length * modulus). ``resolution``: keywords of
    :class:`bindercontact.fem.mesh.Resolution`.
    """
    G1 = particle_modulus("G1", G1)
    arrays = broadcast(G1=np.where(np.isposinf(G1), 1.0, G1), nu1=poisson_ratio("nu1", nu1),
                       G2=positive("G2", G2), nu2=poisson_ratio("nu2", nu2), h0=positive("h0", h0),
                       d=shape_parameter(d), a=positive("a", a))
    G1 = np.broadcast_to(G1, arrays[0].shape).ravel()
    args = [x.ravel() for x in arrays]
    res = resolution_from(**resolution)
    kw = {f.name: getattr(res, f.name) for f in fields(Resolution)}
    out = np.empty(G1.size)
    for i in np.lexsort((args[5], args[4] / args[6])):  # one geometry after another: its mesh is reused
        nu1_i, G2_i, nu2_i, h0_i, d_i, a_i = (x[i] for x in args[1:])
        out[i] = solve(G1[i], nu1_i, G2_i, nu2_i, h0=h0_i, d=d_i, a=a_i, **kw).compliance
    return out.reshape(arrays[0].shape)


def tangential_compliance_with_error(G1, nu1, G2, nu2, *, h0, d, a, **resolution):
    """(C, relative error estimate |C - C_coarse|/|C|), C_coarse at grading * sqrt(2): the
    convention of :func:`bindercontact.fem.normal.normal_compliance_with_error`."""
    res = resolution_from(**resolution)
    kw = {f.name: getattr(res, f.name) for f in fields(Resolution)}
    C = tangential_compliance(G1, nu1, G2, nu2, h0=h0, d=d, a=a, **kw)
    kw["grading"] = coarser(res).grading
    C_coarse = tangential_compliance(G1, nu1, G2, nu2, h0=h0, d=d, a=a, **kw)
    return C, np.abs(C - C_coarse) / np.abs(C)
