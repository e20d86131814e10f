r"""A finite-element reference for the normal problem: full axisymmetric elasticity.

The paper's governing equation (7) rests on three modelling choices: the particle is
a half-space loaded by normal pressure only (Boussinesq), the binder is a thin layer
in uniaxial strain (w2 = h p/E2, eq. 5), and E1, E2 are moduli of the right kind.
This module solves the same joint without any of them, as axisymmetric linear
elasticity, to measure how close (7) is to the physical joint.

Geometry (cylindrical r, z; z = 0 is the mid-plane, a plane of symmetry, so only the
upper half is modelled):

* the **binder** fills 0 <= r <= a, 0 <= z <= h(r) = h0 (1 + d r^2/a^2) (eq. 1), with
  shear modulus G2 and Poisson ratio nu2; its edge r = a is traction-free;
* the **particle** (Young's modulus E1, Poisson ratio nu1) is perfectly bonded to the
  binder along z = h(r). It stands in for a half-space: it fills the quarter-disk
  of radius L about the point (0, h(a)) above the plane z = h(a), plus the lens
  h(r) <= z <= h(a), r <= a, that the curved binder top leaves under that plane
  (the lens vanishes for d = 0). The plane z = h(a) outside the bond, r > a, is
  traction-free.

Boundary conditions: u_r = 0 on the axis; u_z = 0 and zero shear on the binder's
base z = 0 (symmetry); on the arc of radius L the traction of Boussinesq's point
force P (at (0, h(a)), into the particle) is applied. The discrete far-field force
P_h (the quadrature of that traction) is what the binder carries.

The approach delta. Far from the bond the particle's displacement is a rigid
translation -delta e_z plus the Boussinesq field u_B of the force P, which vanishes
at infinity; delta is therefore the approach of the particle's far field (its
centroid, for a large particle) to the mid-plane, the paper's convention (eq. 4).
It is extracted from the work of the far-field traction t_B,

.. math:: \delta = \Big(\int_{\Gamma_L} t_B\cdot u_h\,dA - \int_{\Gamma_L} t_B\cdot u_B\,dA\Big)\Big/P_h,

with dA = 2 pi r ds. The first integral is the compliance functional f^T u_h =
u_h^T K u_h, so delta inherits the doubled convergence rate of the energy; the
second removes the O(a/L) part of the truncation, leaving an error O((a/L)^2) (the
field's next multipole). The rigid-particle limit (E1 = inf) drops the particle:
the bonded top z = h(r) is moved by -delta and P is the energy 2U/delta.

Discretisation: quadratic isoparametric triangles (scikit-fem ``ElementTriP2`` on a
``MeshTri2``), meshed with gmsh. The only singular point is the binder's edge at the
bond, (a, h(a)), where binder, particle and free surface meet; element sizes grow
linearly with the distance from it, ``size = max(h_min, grading * distance)``, up to
the arc at L, and are capped at h0/n_layer inside the binder. With this grading the
compliance error falls about threefold per refinement ``grading -> grading/sqrt(2)``
(measured 2.7 to 3.3; fourfold is the asymptotic energy rate of quadratic elements)
and the discrete compliance approaches from below (the discrete joint is stiffer).
At the default grading 0.18 the error is 3e-5 to 4e-5 relative (against grading
0.09) and a cold solve (mesh, assembly, solve) takes about 0.6 s single-threaded;
it grows as a Poisson ratio approaches 1/2 (1e-4 at nu = 0.45 to 0.49, the mild
volumetric locking of displacement elements). The mesh and the stiffness matrix split by
material and by its shear and volumetric parts depend on the geometry (h0/a, d) and
the resolution only; they are cached, so that a sweep over moduli and Poisson ratios
on one geometry costs one sparse direct solve per point.

Checks against exact results (tests/test_fem.py): the frictionless rigid punch,
(1 - nu1^2)/(2 a E1) with E1 Young's modulus; the bonded rigid punch (Mossakovskii),
(kappa - 1)/(8 G1 a ln kappa), kappa = 3 - 4 nu1; the rigid particle with nu2 = 0 and
d = 0, exactly h0/(pi a^2 2 G2) = C1z.

Supported range (:data:`bindercontact.fem.mesh.H0_RANGE`, :data:`~bindercontact.fem.mesh.STIFFNESS_RANGE`):
h0/a in [1e-3, 5] and G1/G2 in [1e-9, 1e6] (or a rigid particle), where the two-mesh
estimate was measured to cover the error and a solve takes seconds; outside it
:func:`solve` raises ValueError (stiffer particles: round-off outgrows the estimate, at
E1/M2 = 1e10 an error of 2.3e-3 against the rigid-particle limit; thinner binders:
minutes a solve; h0/a = 30: the estimate 4.6e-5 against a change of 5.6e-4 to a finer
mesh).

Units: any consistent set (moduli in Pa, lengths in m -> compliance in m/N). The
work is done in units of a and of the binder's (or, for a punch, the particle's)
shear modulus and scaled back.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from functools import lru_cache

import numpy as np
import scipy.sparse.linalg as spl

from bindercontact._checks import (
    as_float_array,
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
    single_value,
)
from bindercontact.fem.tangential import tangential_compliance as tangential_compliance
from bindercontact.fem.tangential import tangential_compliance_with_error as tangential_compliance_with_error
from bindercontact.moduli import constrained_modulus as constrained_modulus
from bindercontact.moduli import lame_lambda, shear_modulus
from bindercontact.moduli import youngs_modulus as youngs_modulus

INTERFACES = ("frictionless", "bonded")


# ------------------------------------------------------ exact references ------
def frictionless_punch_compliance(E1, nu1, a) -> np.ndarray:
    """delta/P = (1 - nu1^2)/(2 a E1) of a flat rigid punch on a half-space, no friction.

    E1 is the half-space's Young's modulus (Boussinesq); eq. (24) of the paper.
    """
    E1, nu1, a = positive("E1", E1), poisson_ratio("nu1", nu1), positive("a", a)
    return (1.0 - nu1**2) / (2.0 * a * E1)


def bonded_punch_compliance(E1, nu1, a) -> np.ndarray:
    """delta/P of a flat rigid punch bonded to a half-space (Mossakovskii).

    P = 8 G1 a delta ln(kappa)/(kappa - 1), kappa = 3 - 4 nu1, G1 = E1/(2(1 + nu1)).
    Relative to the frictionless punch the stiffness is larger by the factor
    (1 - nu1) ln(3 - 4 nu1)/(1 - 2 nu1) (ln 3 at nu1 = 0, 1 as nu1 -> 1/2).
    """
    E1, nu1, a = positive("E1", E1), poisson_ratio("nu1", nu1), positive("a", a)
    G1 = shear_modulus(E1, nu1)
    x = 2.0 - 4.0 * nu1  # kappa - 1 > 0
    return x / (8.0 * G1 * a * np.log1p(x))


# ------------------------------------------------------ Boussinesq field -------
def boussinesq_field(r, z, nu, G):
    r"""Displacement and stress of a unit normal point force on a half-space.

    The force acts at the origin, into the solid z > 0 (z measured into the solid).
    Returns ``(u_r, u_z, s_rr, s_tt, s_zz, s_rz)`` (Johnson, Contact Mechanics, §3.2),
    with rho = sqrt(r^2 + z^2):

    u_r = [r z/rho^3 - (1 - 2 nu) r/(rho (rho + z))]/(4 pi G),
    u_z = [z^2/rho^3 + 2 (1 - nu)/rho]/(4 pi G),
    s_rr = [(1 - 2 nu)/(rho (rho + z)) - 3 r^2 z/rho^5]/(2 pi),
    s_tt = -(1 - 2 nu)[1/(rho (rho + z)) - z/rho^3]/(2 pi),
    s_zz = -3 z^3/(2 pi rho^5),  s_rz = -3 r z^2/(2 pi rho^5).

    The forms 1/(rho (rho + z)) replace (1 - z/rho)/r^2, which cancels near the axis.
    Units: per unit force; lengths as given, G the shear modulus.
    """
    r = np.asarray(r, dtype=float)
    z = np.asarray(z, dtype=float)
    rho = np.hypot(r, z)
    q = 1.0 / (rho * (rho + z))
    c = 1.0 / (4.0 * np.pi * G)
    s = 1.0 / (2.0 * np.pi)
    u_r = c * (r * z / rho**3 - (1.0 - 2.0 * nu) * r * q)
    u_z = c * (z**2 / rho**3 + 2.0 * (1.0 - nu) / rho)
    s_rr = s * ((1.0 - 2.0 * nu) * q - 3.0 * r**2 * z / rho**5)
    s_tt = -s * (1.0 - 2.0 * nu) * (q - z / rho**3)
    s_zz = -3.0 * s * z**3 / rho**5
    s_rz = -3.0 * s * r * z**2 / rho**5
    return u_r, u_z, s_rr, s_tt, s_zz, s_rz


# ------------------------------------------------------------- elasticity -----
def _elasticity_forms():
    """The two parts of axisymmetric elasticity, K = sum over materials of 2G S + lam B.

    S: 2 pi ∫ (eps_rr^2 + eps_zz^2 + eps_tt^2 + gamma_rz^2/2) r dr dz (shear part, per 2G);
    B: 2 pi ∫ tr(eps)^2 r dr dz (volumetric part, per lambda); eps_tt = u_r/r.
    """
    from skfem import BilinearForm

    def strains(q, r):  # eps_rr, eps_zz, eps_tt, gamma_rz
        return q.grad[0, 0], q.grad[1, 1], q[0] / r, q.grad[0, 1] + q.grad[1, 0]

    @BilinearForm
    def shear(u, v, w):
        e, f = strains(u, w.x[0]), strains(v, w.x[0])
        return 2.0 * np.pi * w.x[0] * (e[0] * f[0] + e[1] * f[1] + e[2] * f[2] + 0.5 * e[3] * f[3])

    @BilinearForm
    def volumetric(u, v, w):
        e, f = strains(u, w.x[0]), strains(v, w.x[0])
        return 2.0 * np.pi * w.x[0] * (e[0] + e[1] + e[2]) * (f[0] + f[1] + f[2])

    return shear, volumetric


def clear_cache() -> None:
    """Forget the cached meshes and stiffness parts (for instance, to time a cold solve)."""
    _system.cache_clear()


@lru_cache(maxsize=8)
def _system(h0: float, d: float, res: Resolution, binder: bool, particle: bool) -> MaterialSystem:
    """Mesh and stiffness parts of one geometry; moduli enter later as scalar factors."""
    from skfem import ElementTriP2, ElementVector

    mesh = build_mesh(h0, d, res, binder, particle)
    return assemble_material_system(mesh, ElementVector(ElementTriP2()), _elasticity_forms())


def _far_field(mesh: JointMesh, element, nu1: float):
    """Load vector of the Boussinesq traction (unit force) on the arc, its quadrature force
    P_h and ∫ t_B . u_B dA for G1 = 1 (u_B scales as 1/G1)."""
    from skfem import FacetBasis, Functional, LinearForm, asm

    fb = FacetBasis(mesh.mesh, element, facets=mesh.boundaries["arc"], intorder=6)

    def traction_and_field(w):
        r, z = w.x[0], w.x[1] - mesh.z_surface
        u_r, u_z, s_rr, _, s_zz, s_rz = boussinesq_field(r, z, nu1, 1.0)
        n_r, n_z = w.n[0], w.n[1]
        return (s_rr * n_r + s_rz * n_z, s_rz * n_r + s_zz * n_z), (u_r, u_z)

    @LinearForm
    def load(v, w):
        (t_r, t_z), _ = traction_and_field(w)
        return 2.0 * np.pi * w.x[0] * (t_r * v[0] + t_z * v[1])

    @Functional
    def force(w):
        (_, t_z), _ = traction_and_field(w)
        return -2.0 * np.pi * w.x[0] * t_z

    @Functional
    def work(w):
        (t_r, t_z), (u_r, u_z) = traction_and_field(w)
        return 2.0 * np.pi * w.x[0] * (t_r * u_r + t_z * u_z)

    return asm(load, fb), float(asm(force, fb)), float(asm(work, fb))


@dataclass
class FEMSolution:
    """A solved joint: the compliance, the fields and diagnostics.

    ``compliance`` delta/P (units of 1/(length * modulus) of the inputs);
    ``approach`` delta and ``force`` P (the solve runs at unit far-field force, or at
    unit approach for a rigid particle, in units of a and of ``modulus_unit``);
    ``points`` (2, N) node coordinates (r, z)/a and ``displacement`` (2, N) the
    displacement (u_r, u_z) there, in units of a for that force; ``material`` per
    element; ``force_balance`` P_h - 1, the quadrature error of the far-field force.
    """

    compliance: float
    approach: float
    force: float
    force_balance: float
    ndof: int
    nelements: int
    points: np.ndarray
    displacement: np.ndarray
    material: np.ndarray
    mesh: object
    basis: object
    u: np.ndarray
    resolution: Resolution
    modulus_unit: float


def _solve(system: MaterialSystem, moduli: dict, nu1: float, res: Resolution, mode: str) -> FEMSolution:
    """Solve in units of a; ``moduli``: material -> (G, nu). mode: joint | rigid | frictionless | bonded."""
    K = sum(2.0 * G * S + float(lame_lambda(G, nu)) * B
            for name, (S, B) in system.parts.items() for G, nu in [moduli[name]])
    basis, b = system.basis, system.mesh.boundaries
    n = K.shape[0]
    x = np.zeros(n)

    def dofs(names, component):
        facets = np.concatenate([b[k] for k in names if k in b])
        return basis.get_dofs(facets).all(component)

    fixed = [dofs(["axis_binder", "axis_particle"], "u^1")]
    if mode in ("joint", "rigid"):
        fixed.append(dofs(["base"], "u^2"))
    if mode == "rigid":
        top = dofs(["interface"], "u^2")
        fixed += [dofs(["interface"], "u^1"), top]
        x[top] = -1.0  # unit approach
    if mode in ("frictionless", "bonded"):
        fixed.append(dofs(["interface"], "u^2"))
        if mode == "bonded":
            fixed.append(dofs(["interface"], "u^1"))
    fixed = np.unique(np.concatenate(fixed))
    free = np.setdiff1d(np.arange(n), fixed)
    f = np.zeros(n)
    if mode != "rigid":
        G1 = moduli["particle"][0]
        f, P, work_B = _far_field(system.mesh, system.element, nu1)
        work_B /= G1
    rhs = f[free] - K[free][:, fixed] @ x[fixed]
    # K is symmetric positive definite: symmetric mode, minimum-degree ordering on K + K^T
    # and no pivoting make SuperLU about three times faster than its general default
    lu = spl.splu(K[free][:, free].tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                  options={"SymmetricMode": True})
    x[free] = lu.solve(rhs)
    if mode == "rigid":
        P = float(x @ (K @ x))
        delta, balance = 1.0, 0.0
    else:
        delta = (float(f @ x) - work_B) / P
        balance = P - 1.0
    i_r, i_z = basis.split_indices()
    mesh = system.mesh
    return FEMSolution(
        compliance=delta / P, approach=delta, force=P, force_balance=balance, ndof=n,
        nelements=mesh.mesh.t.shape[1], points=basis.doflocs[:, i_r], displacement=np.vstack([x[i_r], x[i_z]]),
        material=mesh.material, mesh=mesh.mesh, basis=basis, u=x, resolution=res, modulus_unit=1.0,
    )


def _one(name: str, x: np.ndarray) -> float:
    return single_value(name, x, "normal_compliance")


def solve(E1, nu1, G2, nu2, *, h0, d, a, **resolution) -> FEMSolution:
    """Solve one joint by FEM; see the module docstring for the model.

    E1: particle Young's modulus (``np.inf``: rigid particle); nu1: its Poisson ratio;
    G2, nu2: binder shear modulus and Poisson ratio; h0: binder thickness on the axis
    (half the gap between the particles); d: shape parameter of eq. (1); a: bond
    radius. Scalars only (see :func:`normal_compliance` for arrays). The returned
    compliance is delta/P in the units of the inputs; fields are in units of a and G2.
    """
    require_packages()
    E1 = _one("E1", particle_modulus("E1", E1))
    nu1, nu2 = _one("nu1", poisson_ratio("nu1", nu1)), _one("nu2", poisson_ratio("nu2", nu2))
    G2, h0, a = _one("G2", positive("G2", G2)), _one("h0", positive("h0", h0)), _one("a", positive("a", a))
    d = _one("d", shape_parameter(d))
    res = resolution_from(**resolution)
    rigid = bool(np.isposinf(E1))
    with np.errstate(all="ignore"):  # ratios outside float64 are refused by check_supported
        h, stiffness = h0 / a, np.inf if rigid else float(shear_modulus(E1, nu1)) / G2
    check_supported(h, stiffness, f"E1/G2={E1 / G2!r}")
    system = _system(h, d, res, True, not rigid)
    moduli = {"binder": (1.0, nu2)}
    if not rigid:
        moduli["particle"] = (stiffness, nu1)
    sol = _solve(system, moduli, nu1, res, "rigid" if rigid else "joint")
    with np.errstate(all="ignore"):
        C = sol.compliance / (a * G2)
    C = float(representable_result(C, ("E1", "nu1", "G2", "nu2", "h0", "d", "a"), (E1, nu1, G2, nu2, h0, d, a)))
    return replace(sol, compliance=C, modulus_unit=G2)


def solve_punch(E1, nu1, a, interface="frictionless", **resolution) -> FEMSolution:
    """FEM of a flat rigid punch of radius a on the particle alone (no binder).

    ``interface``: ``"frictionless"`` (no shear under the punch; exact compliance
    (1 - nu1^2)/(2 a E1)) or ``"bonded"`` (no slip; Mossakovskii). Fields in units of
    a and G1.
    """
    require_packages()
    E1, nu1 = _one("E1", positive("E1", E1)), _one("nu1", poisson_ratio("nu1", nu1))
    a = _one("a", positive("a", a))
    choice("interface", interface, INTERFACES)
    res = resolution_from(**resolution)
    sol = _solve(_system(1.0, 0.0, res, False, True), {"particle": (1.0, nu1)}, nu1, res, interface)
    G1 = float(shear_modulus(E1, nu1))
    return replace(sol, compliance=sol.compliance / (a * G1), modulus_unit=G1)


# ---------------------------------------------------------- public results ----
def normal_compliance(E1, nu1, G2, nu2, *, h0, d, a, **resolution) -> np.ndarray:
    """Normal compliance C = delta/P of the joint by FEM (paper's convention, delta to z = 0).

    Arguments broadcast against each other (one FEM solve per element). E1: particle
    Young's modulus (``np.inf`` for a rigid particle); G2, nu2: binder shear modulus
    and Poisson ratio, so that no modulus is ambiguous; h0, d, a: eq. (1). Units:
    1/(length * modulus) of the inputs. ``resolution``: keywords of
    :class:`Resolution`; the default gives ~3e-5 relative error (see
    :func:`normal_compliance_with_error` for an estimate per point).
    """
    arrays = _broadcast_joint(E1, nu1, G2, nu2, h0, d, a)
    args = [x.ravel() for x in arrays]
    res = resolution_from(**resolution)
    out = np.empty(args[0].size)
    for i in np.lexsort((args[5], args[4] / args[6])):  # one geometry after another: its mesh is reused
        E1_i, nu1_i, G2_i, nu2_i, h0_i, d_i, a_i = (x[i] for x in args)
        out[i] = solve(E1_i, nu1_i, G2_i, nu2_i, h0=h0_i, d=d_i, a=a_i, **_as_kwargs(res)).compliance
    return out.reshape(arrays[0].shape)


def normal_compliance_with_error(E1, nu1, G2, nu2, *, h0, d, a, **resolution):
    """(C, error_estimate): C at the given resolution and the relative estimate |C - C_check|/|C|.

    C_check is the compliance on the coarser mesh of grading * sqrt(2) (the
    convention of every ``*_with_error`` of the package: relative to the value
    returned). The estimate bounds the error of C when each refinement by sqrt(2) in
    grading at least halves it; the measured factor is about 3 (the adequacy stage's
    convergence study), so the estimate exceeds the error about twofold. Arguments
    as :func:`normal_compliance`; C in 1/(length * modulus), the estimate
    dimensionless.
    """
    res = resolution_from(**resolution)
    coarse = coarser(res)
    C = normal_compliance(E1, nu1, G2, nu2, h0=h0, d=d, a=a, **_as_kwargs(res))
    C_coarse = normal_compliance(E1, nu1, G2, nu2, h0=h0, d=d, a=a, **_as_kwargs(coarse))
    return C, np.abs(C - C_coarse) / np.abs(C)


def punch_compliance(E1, nu1, a, interface="frictionless", **resolution) -> np.ndarray:
    """delta/P of a flat rigid punch on the particle by FEM (broadcasts E1, nu1, a)."""
    E1, nu1, a = broadcast(E1=as_float_array("E1", E1), nu1=as_float_array("nu1", nu1), a=as_float_array("a", a))
    res = resolution_from(**resolution)
    out = np.array([
        solve_punch(e, n, r, interface, **_as_kwargs(res)).compliance
        for e, n, r in zip(E1.ravel(), nu1.ravel(), a.ravel())
    ])
    return out.reshape(E1.shape)


def punch_compliance_with_error(E1, nu1, a, interface="frictionless", **resolution):
    """(C, error_estimate) for the rigid punch: the relative |C - C_check|/|C| of
    :func:`normal_compliance_with_error`."""
    res = resolution_from(**resolution)
    coarse = coarser(res)
    C = punch_compliance(E1, nu1, a, interface, **_as_kwargs(res))
    return C, np.abs(C - punch_compliance(E1, nu1, a, interface, **_as_kwargs(coarse))) / np.abs(C)


def _as_kwargs(res: Resolution) -> dict:
    return {f.name: getattr(res, f.name) for f in fields(Resolution)}


def _broadcast_joint(E1, nu1, G2, nu2, h0, d, a):
    return broadcast(
        E1=np.asarray(particle_modulus("E1", E1), dtype=float), nu1=poisson_ratio("nu1", nu1),
        G2=positive("G2", G2), nu2=poisson_ratio("nu2", nu2), h0=positive("h0", h0),
        d=shape_parameter(d), a=positive("a", a),
    )
