r"""Strain energy of the binder and of the particle's lens, for :mod:`bindercontact.layer.normal`.

Kinematics (cylindrical r, z; a = 1; fields are functions of r on the C0 basis of
:mod:`bindercontact.layer.basis`; :math:`\zeta = z/h(r)`, :math:`h = h_0(1 + d r^2)`):

*Binder*, :math:`0 \le z \le h(r)`, with ``n`` modes:

.. math:: u_r = u_s + \sum_{k=1}^{n} U_k\,(1 - \zeta^{2k}), \qquad
          u_z = \zeta\,v_s + \sum_{k=1}^{n} W_k\,\zeta\,(1 - \zeta^{2k}),

``u_s``, ``v_s`` the radial and axial displacement of the binder's top (``v_s = -w_s``,
``w_s`` the approach of the top toward the mid-plane). ``u_r`` is even and ``u_z``
odd in z: the mid-plane is a plane of symmetry (``u_z = 0``, no shear).

*Lens* (``d > 0``), :math:`h(r) \le z \le H = h(1)`, thickness :math:`t = H - h(r)`,
:math:`\eta = (z - h)/t`, with ``m`` modes :math:`b_j(\eta) = \eta^j (1 - \eta)`:

.. math:: u_r = u_s + \eta\,u_j + \sum_j b_j\,A_j, \qquad
          u_z = v_s + \eta\,v_j + \sum_j b_j\,B_j,

``u_j``, ``v_j`` the jump of the displacement across the lens, so that the
half-space's surface z = H moves by ``(u_s + u_j, v_s + v_j)`` (:func:`surface_loads`).
The lens's stiffness grows as 1/t: written in the surface displacements ``u_h``
themselves, the 1/t part acts on ``u_h - u_s`` only, a rank-deficient block that
swamps the binder's stiffness (measured at h0 = 0.1 a, E1 = 117 G2: the Cholesky
factorisation fails at d = 1e-12, and at d = 1e-10 the mode estimate is 8.6e-4
instead of 3.5e-4). In the jumps it is a definite diagonal
block, the system stays well conditioned at every d, and the jumps vanish with t, so
d -> 0 tends continuously to the lens-free joint (d = 0).

Strains, with derivatives at fixed z (:math:`\partial_r\zeta = -\zeta h'/h`,
:math:`\partial_r\eta = -(1-\eta)h'/t` since :math:`t' = -h'`):
:math:`\varepsilon_{rr} = \partial_r u_r`, :math:`\varepsilon_{\theta\theta} = u_r/r`,
:math:`\varepsilon_{zz} = \partial_z u_z`,
:math:`\gamma_{rz} = \partial_z u_r + \partial_r u_z`. The energy of each body is

.. math:: U = 2\pi\int_0^1\!\!\int (G\,[\varepsilon_{rr}^2 + \varepsilon_{\theta\theta}^2
          + \varepsilon_{zz}^2 + \tfrac12\gamma_{rz}^2] + \tfrac{\lambda}{2}\,
          (\operatorname{tr}\varepsilon)^2)\,dz\,r\,dr
          = \tfrac12\,x^T (2G\,S + \lambda\,V)\,x,

``x`` the nodal coefficients of all fields. ``S`` (deviatoric-and-shear part) and
``V`` (volumetric part) depend on the geometry and the resolution only. The
z-integrals use Gauss rules exact for the polynomial integrands (the strains are
polynomials in zeta, eta of degree <= 2n + 1, resp. m + 1); the r-integrals the
basis's Gauss rule. Radial fields vanish at r = 0 (regularity of u_r/r); their
node there is held at zero (:func:`fixed_dofs`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.special import eval_legendre

from bindercontact._checks import frozen
from bindercontact.layer.basis import PanelBasis, panel_basis
from bindercontact.quadrature import gauss_legendre

#: Strain components: rr, theta-theta, zz, engineering shear rz; their weights in S.
SHEAR_WEIGHT = np.array([1.0, 1.0, 1.0, 0.5])


@dataclass(frozen=True, eq=False)
class LayerParts:
    """Geometry-only stiffness parts of the binder and the lens, and the field layout.

    ``fields``: names in dof order (dof = node * len(fields) + field); ``radial``:
    the fields that vanish on the axis, node 0 fixed (the radial ones here; in the
    tangential problem, :mod:`bindercontact.layer.tangential_energy`, the B- and
    W-type); ``binder``, ``lens``: (S, V) in upper banded storage on the node-major
    layout (``lens`` None for d = 0); ``surface``: per displacement component of the
    half-space's surface, the fields whose sum it is (the top alone for d = 0, the
    top plus the lens's jump for d > 0; :func:`surface_loads`); ``top``: the binder's top.
    """

    fields: tuple
    radial: tuple
    size: int
    binder: tuple
    lens: tuple | None
    surface: tuple
    top: tuple


def binder_geometry(basis: PanelBasis, h0, d, n):
    """The binder layer 0 <= z <= h(r) at the panel nodes, for ``n`` modes (a = 1).

    Returns (x, h, hp, zeta, wz, shape): radius r/a (panel, node, 1), half-gap
    h = h0 (1 + d r^2) of eq. (1), h'(r) = 2 h0 d r, the Gauss-Legendre nodes zeta = z/h
    in (0, 1) (1, 1, 2n + 2) and their weights, and the broadcast shape.
    """
    z, wz = gauss_legendre(2 * n + 2)
    x = basis.x[:, :, None]
    h = h0 * (1.0 + d * x**2)
    hp = 2.0 * h0 * d * x
    zeta = z[None, None, :]
    return x, h, hp, zeta, wz, np.broadcast_shapes(x.shape, zeta.shape)


def thickness_modes(zeta, n: int) -> list[tuple]:
    r"""The binder's k-th thickness modes and their zeta-derivatives, k = 1..n, at ``zeta``.

    Returns [(e_k, e_k', o_k, o_k')], with Legendre polynomials P_j:

    .. math:: e_k = \frac{P_{2k-2}(\zeta) - P_{2k}(\zeta)}{4k - 1}, \quad e_k' = -P_{2k-1}(\zeta);
              \qquad o_k = \frac{P_{2k-1}(\zeta) - P_{2k+1}(\zeta)}{4k + 1}, \quad o_k' = -P_{2k}(\zeta).

    The e_k are even and vanish at zeta = 1, the o_k odd and vanishing at zeta = 1: the
    first n of each span the same spaces as 1 - zeta^{2k} and zeta (1 - zeta^{2k})
    (e_1 = (1 - zeta^2)/2, o_1 = zeta (1 - zeta^2)/2), so the Ritz solution is that of the
    monomial modes of the module docstring. Their derivatives are orthogonal on
    (-1, 1), so the shear and axial-strain energies are nearly diagonal in the modes:
    the monomials' Gram matrix is close to Hilbert's. At n = 4 and three nodes of the
    layer tables the stiffness's condition number fell from 1.6e10-1.1e12 (monomials) to
    3.6e7-9.5e8 (these modes; 5e9 to 2.6e9 at the worst node, a thick, soft, nearly
    incompressible binder), what the graded radial basis leaves (a diagonal scaling
    does not lower it further), and the spread of q = ln(C/C_reduced) over BLAS kernels
    from 3.3e-10 to 1.2e-11 at 40 nodes (:mod:`bindercontact.replication.reproducibility`).
    """
    out = []
    for k in range(1, n + 1):
        P = [eval_legendre(j, zeta) for j in range(2 * k - 2, 2 * k + 2)]  # P_{2k-2} .. P_{2k+1}
        out.append(((P[0] - P[2]) / (4 * k - 1), -P[1], (P[1] - P[3]) / (4 * k + 1), -P[2]))
    return out


def _binder_strains(basis: PanelBasis, h0, d, n):
    """Coefficients E[field][component, derivative, p, q, m] and the volume weights."""
    x, h, hp, zeta, wz, shape = binder_geometry(basis, h0, d, n)
    zero = np.zeros(shape)

    def field():
        return np.zeros((4, 2) + shape)

    E = {}
    us = field()
    us[0, 1] = 1.0
    us[1, 0] = 1.0 / x + zero
    E["us"] = us
    vs = field()
    vs[2, 0] = 1.0 / h + zero
    vs[3, 0] = -zeta * hp / h
    vs[3, 1] = zeta + zero
    E["vs"] = vs
    for k, (f, df, g, dg) in enumerate(thickness_modes(zeta, n), start=1):
        U = field()
        U[0, 1] = f + zero
        U[0, 0] = -zeta * hp / h * df
        U[1, 0] = f / x
        U[3, 0] = df / h
        E[f"U{k}"] = U
        W = field()
        W[2, 0] = dg / h
        W[3, 0] = -zeta * hp / h * dg
        W[3, 1] = g + zero
        E[f"W{k}"] = W
    vol = 2.0 * np.pi * basis.x[:, :, None] * basis.w[:, :, None] * h * wz[None, None, :]
    return E, vol


def lens_geometry(basis: PanelBasis, h0, d, m):
    """The lens between h(r) and H = h(a) (a = 1) at the panel nodes, for ``m`` bubbles.

    Returns (x, t, hp, eta, we, shape): radius r/a (panel, node, 1), lens thickness
    t = H - h = h0 d (1 - r^2), h'(r) = 2 h0 d r, the Gauss-Legendre nodes eta in
    (0, 1) across the lens (1, 1, m + 3) and their weights, and the broadcast shape.
    """
    e, we = gauss_legendre(m + 3)
    x = basis.x[:, :, None]
    t = h0 * d * (1.0 - x) * (1.0 + x)
    hp = 2.0 * h0 * d * x
    eta = e[None, None, :]
    return x, t, hp, eta, we, np.broadcast_shapes(x.shape, eta.shape)


def _lens_strains(basis: PanelBasis, h0, d, m):
    """As :func:`_binder_strains` for the lens between h(r) and H = h(1)."""
    x, t, hp, eta, we, shape = lens_geometry(basis, h0, d, m)
    zero = np.zeros(shape)
    slope = -(1.0 - eta) * hp / t  # d eta/dr at fixed z

    def radial(f, df):
        E = np.zeros((4, 2) + shape)
        E[0, 1] = f + zero
        E[0, 0] = slope * df
        E[1, 0] = f / x
        E[3, 0] = df / t
        return E

    def axial(f, df):
        E = np.zeros((4, 2) + shape)
        E[2, 0] = df / t
        E[3, 0] = slope * df
        E[3, 1] = f + zero
        return E

    E = {"us": radial(1.0 + zero, zero), "uj": radial(eta, 1.0 + zero),
         "vs": axial(1.0 + zero, zero), "vj": axial(eta, 1.0 + zero)}
    for j in range(1, m + 1):
        b, db = eta**j * (1.0 - eta), j * eta ** (j - 1) - (j + 1) * eta**j
        E[f"A{j}"] = radial(b, db)
        E[f"B{j}"] = axial(b, db)
    vol = 2.0 * np.pi * basis.x[:, :, None] * basis.w[:, :, None] * t * we[None, None, :]
    return E, vol


def bandwidth(order: int, n_fields: int) -> int:
    """Half bandwidth of the node-major stiffness: a panel couples (order + 1) nodes."""
    return (order + 1) * n_fields - 1


def assemble(basis: PanelBasis, fields, E, vol, weights=SHEAR_WEIGHT):
    """(S, V) in upper banded storage (``ab[u + i - j, j] = K[i, j]``, i <= j) on the
    node-major layout (dof = node * len(fields) + field), from strain coefficients E
    (``E[field][component, derivative, p, q, m]``; the first three components normal
    strains, ``weights`` their weights in S). Only the fields in E enter a body's parts.

    At each radial quadrature point q the through-thickness integral gives the matrix
    Wt[q, d, e, f, g] of the fields' values and slopes (d, e = 0, 1); the panel's local
    matrix is ``sum_{q,d,e} D[q, j, d] D[q, k, e] Wt[q, d, e, f, g]`` (one small matrix
    product per panel), D the basis values and slopes, added into the band."""
    F, N = len(fields), basis.size
    P, Q, J = basis.values.shape
    M = vol.shape[-1]
    C = len(weights)
    present = [i for i, name in enumerate(fields) if name in E]
    Fe = len(present)
    coef = np.stack([np.broadcast_to(E[fields[i]], (C, 2, P, Q, M)) for i in present])  # (f, c, d, p, q, m)
    coef = np.transpose(coef * np.sqrt(vol), (3, 4, 1, 5, 2, 0))  # (p, q, c, m, d, f)
    D = np.stack([basis.values, basis.slopes], axis=-1)  # (P, Q, J, 2)
    DD = np.einsum("pqjd,pqke->pqdejk", D, D).reshape(P, 4 * Q, J * J)
    g = (basis.nodes[:, :, None] * F + np.asarray(present)[None, None, :]).reshape(P, J * Fe)  # global dofs
    i, j = np.triu_indices(J * Fe)  # g increases along the local order, so g[i] <= g[j]
    u = bandwidth(basis.order, F)
    where = (u + g[:, i] - g[:, j]) * (N * F) + g[:, j]  # flat index into the band
    out = []
    for A in ((coef * np.sqrt(np.asarray(weights))[:, None, None, None]).reshape(P * Q, C * M, 2 * Fe),
              coef[:, :, :3].sum(axis=2).reshape(P * Q, M, 2 * Fe)):
        Wt = np.matmul(np.swapaxes(A, 1, 2), A).reshape(P, Q, 2, Fe, 2, Fe)
        Wt = np.transpose(Wt, (0, 1, 2, 4, 3, 5)).reshape(P, 4 * Q, Fe * Fe)  # ((q, d, e), (f, g))
        local = np.matmul(np.swapaxes(DD, 1, 2), Wt).reshape(P, J, J, Fe, Fe)
        local = np.transpose(local, (0, 1, 3, 2, 4)).reshape(P, J * Fe, J * Fe)
        out.append(np.bincount(where.ravel(), local[:, i, j].ravel(), (u + 1) * N * F).reshape(u + 1, N * F))
    return tuple(out)


def banded_to_dense(ab: np.ndarray) -> np.ndarray:
    """The symmetric dense matrix of upper banded storage ``ab``."""
    u, n = ab.shape[0] - 1, ab.shape[1]
    K = np.zeros((n, n))
    for k in range(u + 1):
        idx = np.arange(n - k)
        K[idx, idx + k] = ab[u - k, k:]
        K[idx + k, idx] = ab[u - k, k:]
    return K


@lru_cache(maxsize=8)
def layer_parts(h0: float, d: float, modes: int, lens_modes: int, resolution: tuple) -> LayerParts:
    """The cached :class:`LayerParts` of one geometry (h0/a, d) and kinematics."""
    basis = panel_basis(*resolution)
    binder_fields = ["us", "vs"] + [f"U{k}" for k in range(1, modes + 1)] + [f"W{k}" for k in range(1, modes + 1)]
    fields = list(binder_fields)
    if d > 0:
        bubbles = range(1, lens_modes + 1)
        fields += ["uj", "vj"] + [f"A{j}" for j in bubbles] + [f"B{j}" for j in bubbles]
    radial = tuple(f for f in fields if f[0] in "uUA")
    binder = assemble(basis, fields, *_binder_strains(basis, h0, d, modes))
    lens = assemble(basis, fields, *_lens_strains(basis, h0, d, lens_modes)) if d > 0 else None
    frozen(*binder, *(lens or ()))
    surface = (("us", "uj"), ("vs", "vj")) if d > 0 else (("us",), ("vs",))
    return LayerParts(tuple(fields), radial, basis.size, binder, lens, surface, ("us", "vs"))


def fixed_dofs(parts: LayerParts) -> np.ndarray:
    """Dofs held at zero: the radial fields' node at r = 0 (node-major layout)."""
    return np.array([parts.fields.index(f) for f in parts.radial], dtype=np.int64)


def field_dofs(parts: LayerParts, name: str) -> np.ndarray:
    """Indices, in the node-major layout, of field ``name``'s free nodes (ascending r)."""
    i, F = parts.fields.index(name), len(parts.fields)
    start = 1 if name in parts.radial else 0
    return np.arange(start, parts.size) * F + i


def surface_loads(parts: LayerParts) -> np.ndarray:
    """The (dofs, surface coefficients) matrix T with T^T x the half-space's surface
    displacement: each column a unit at the free nodes of every field in that
    component's sum (``parts.surface``), components in order, nodes ascending in r.
    The surface flexibility of a stiffness K is T^T K^-1 T."""
    columns = [np.stack([field_dofs(parts, name) for name in names]) for names in parts.surface]
    n = sum(c.shape[1] for c in columns)
    T = np.zeros((parts.size * len(parts.fields), n))
    start = 0
    for c in columns:
        k = start + np.arange(c.shape[1])
        for dofs in c:
            T[dofs, k] = 1.0
        start += c.shape[1]
    return T
