r"""The elastic stiffness of a bonded periodic sphere packing: a static, relaxed solve.

Spheres i (centres x_i, radii R_i) in a periodic orthorhombic cell of sides
(L_x, L_y, L_z), volume V = L_x L_y L_z, joined by linear springs that never break.
Under a small macroscopic strain E (symmetric 3x3) sphere i moves by E x_i + u_i and
rotates by omega_i, with the fluctuations u_i and omega_i periodic.

Bond geometry (YADE's ScGeom, ``Ig2_Sphere_Sphere_ScGeom``): the branch l from sphere
i = id1 to sphere j = id2 is the minimum image of x_j - x_i, n = l/|l|, and the
penetration depth delta = R_i + R_j - |l| (positive for an overlap, negative across a
gap). The contact point is x_i + (R_i - delta/2) n, so the lever arms are
c_i = a_i n and c_j = -a_j n with a_i = R_i - delta/2, a_j = R_j - delta/2
(a_i + a_j = |l|: a rigid rotation of the pair moves the contact point as one point).

Relative displacement at the contact point (of j against i) and relative rotation:

    Delta_c = E l + u_j - u_i - (a_i omega_i + a_j omega_j) x n,
    theta_c = omega_j - omega_i.

Force on sphere i (on j: minus it), and moment on sphere i (on j: minus it):

    f_c = kn (n.Delta_c) n + ks (I - n n) Delta_c,
    m_c = kr (I - n n) theta_c + ktw (n.theta_c) n,

so sphere i carries the torque c_i x f_c + m_c and sphere j c_j x (-f_c) - m_c. The
energy W = 1/2 sum_c (Delta_c.f_c + theta_c.m_c) is quadratic in the dofs q = (u, omega):
W = 1/2 q.K q + q.G e + 1/2 e.A e for a strain e; the relaxed state solves K q = -G e
(every sphere in force and moment equilibrium). The stress is Love-Weber's

    sigma = (1/V) sum_c f_c (x) l_c,

tension positive (a stretched bond pulls sphere i along +l), and D maps the strain to
the stress: sigma = D e. Voigt order xx, yy, zz, yz, xz, xy, with engineering shear
strains (e_4 = 2 E_yz, ...). Units: SI (m, N/m for kn and ks, N m/rad for kr and
ktw, Pa for D); any consistent set works.

Degenerate dofs. A sphere outside every cell-spanning cluster of bonds (no bond, or a
finite cluster that does not wrap around the periodic cell) is a rattler: a free
cluster relaxes to zero force, so its bonds carry no stress; its fluctuations are
reported as zero and it is left out of the system. A sphere whose own 6x6 block of K
has zero-energy directions (no shear spring: free rotations; a single bond: rolling
about the contact point) has those directions removed by the block-Jacobi
preconditioner (each block's pseudo-inverse), and the mean translation of each spanning
cluster (the rigid-body mode of a periodic cell) is fixed at zero. Collective
zero-energy modes (e.g. planes of a normal-springs-only lattice sliding under shear) are
left to conjugate gradients, which converge on the consistent singular system (the
load is orthogonal to every zero-energy mode); their modulus is reported as zero.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.sparse import csgraph
from scipy.sparse import linalg as splinalg

from bindercontact._checks import as_float_array, frozen, nonnegative, positive

#: Relative size below which an eigenvalue of a sphere's 6x6 block is a zero-energy mode:
#: a thousand times the double precision (rounding of the block's assembly and eigh).
NULL_EIGENVALUE = 1e3 * np.finfo(float).eps

#: Voigt index pairs (xx, yy, zz, yz, xz, xy).
VOIGT = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))


@dataclass(frozen=True)
class NetworkStiffness:
    """The relaxed stiffness of a bonded periodic packing (:func:`effective_stiffness`).

    ``stiffness`` (6, 6) Pa, sigma = D e in Voigt order with engineering shear strains;
    ``affine_stiffness`` (6, 6) Pa, the same with no fluctuation (u = omega = 0);
    ``strain`` (m, 6): the strains whose response is given (default the six unit strains);
    ``stress`` (m, 6) Pa: D applied to them;
    ``fluctuation`` (m, N, 3) m and ``rotation`` (m, N, 3) rad: u_i and omega_i of each
    strain (zero for rattlers; the mean translation of each spanning cluster is zero);
    ``residual`` (6,): |K q + G e| / |G e| of each unit strain's solve (0 for a load of zero);
    ``iterations`` (6,): conjugate-gradient iterations (0 for the direct solve);
    ``stress_asymmetry`` (6,): |sigma - sigma^T| / |sigma| of each unit strain (zero at
    equilibrium: the moment balance);
    ``rattler`` (N,) bool, ``rattlers`` their number, ``null_dofs`` the zero-energy
    directions removed from the spheres' own blocks, ``volume`` m^3, ``method``.
    """

    stiffness: np.ndarray
    affine_stiffness: np.ndarray
    strain: np.ndarray
    stress: np.ndarray
    fluctuation: np.ndarray
    rotation: np.ndarray
    residual: np.ndarray
    iterations: np.ndarray
    stress_asymmetry: np.ndarray
    rattler: np.ndarray
    rattlers: int
    null_dofs: int
    volume: float
    method: str


@dataclass(frozen=True)
class _Bonds:
    """Per-bond geometry and springs: branch l (nb, 3), normal n, lever arms a_i, a_j."""

    i: np.ndarray
    j: np.ndarray
    branch: np.ndarray
    normal: np.ndarray
    arm_i: np.ndarray
    arm_j: np.ndarray
    kn: np.ndarray
    ks: np.ndarray
    kr: np.ndarray
    ktw: np.ndarray


def _cell_sides(cell) -> np.ndarray:
    c = as_float_array("cell", cell)
    if c.shape == (3, 3):
        off = c[~np.eye(3, dtype=bool)]
        if np.any(off != 0):
            raise ValueError(f"cell has an off-diagonal entry {off[off != 0][0].item()!r} "
                             "(allowed: an orthorhombic cell, 3 side lengths or a diagonal 3x3)")
        c = np.diag(c).copy()
    if c.ndim == 0:
        c = np.full(3, float(c))
    if c.shape != (3,):
        raise ValueError(f"cell has shape {c.shape} (allowed: one side (a cube), 3 sides or a diagonal 3x3)")
    return positive("cell", c)


def _bond_ids(name: str, ids, n: int) -> np.ndarray:
    a = np.asarray(ids)
    if a.ndim != 1 or a.size == 0 or not np.issubdtype(a.dtype, np.integer):
        raise ValueError(f"{name} must be a non-empty 1-d array of integers (got dtype {a.dtype}, shape {a.shape})")
    bad = (a < 0) | (a >= n)
    if bad.any():
        raise ValueError(f"{name}={a[bad][0].item()!r} is out of range (allowed: {name} in [0, {n - 1}])")
    return a.astype(np.int64)


def _per_bond(name: str, value, nb: int) -> np.ndarray:
    x = nonnegative(name, value)
    if x.ndim == 0:
        return np.full(nb, float(x))
    if x.shape != (nb,):
        raise ValueError(f"{name} has shape {x.shape} (allowed: a scalar or one value per bond, ({nb},))")
    return x


def _bonds(position, radius, cell, id1, id2, kn, ks, kr, ktw) -> _Bonds:
    """The checked input as bond geometry (module docstring)."""
    x = as_float_array("position", position)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"position has shape {x.shape} (allowed: (N, 3))")
    r = positive("radius", radius)
    if r.shape != (len(x),):
        raise ValueError(f"radius has shape {r.shape} (allowed: one radius per sphere, ({len(x)},))")
    sides = _cell_sides(cell)
    i, j = _bond_ids("id1", id1, len(x)), _bond_ids("id2", id2, len(x))
    if i.shape != j.shape:
        raise ValueError(f"id1 has shape {i.shape} and id2 {j.shape} (allowed: the same length)")
    nb = len(i)
    self_bond = i == j
    if self_bond.any():
        k = int(np.flatnonzero(self_bond)[0])
        raise ValueError(f"bond {k} joins sphere {i[k]} to itself (allowed: id1 != id2)")
    pair = np.sort(np.stack([i, j], axis=1), axis=1)
    if len(np.unique(pair, axis=0)) != nb:
        raise ValueError("a pair of spheres is listed twice in id1, id2 (allowed: each bond once)")
    branch = x[j] - x[i]
    branch -= sides * np.round(branch / sides)
    length = np.linalg.norm(branch, axis=1)
    if np.any(length == 0):
        k = int(np.flatnonzero(length == 0)[0])
        raise ValueError(f"bond {k} joins coincident spheres {i[k]} and {j[k]} (allowed: distinct centres)")
    delta = r[i] + r[j] - length
    return _Bonds(i=i, j=j, branch=branch, normal=branch / length[:, None], arm_i=r[i] - delta / 2,
                  arm_j=r[j] - delta / 2, kn=_per_bond("kn", kn, nb), ks=_per_bond("ks", ks, nb),
                  kr=_per_bond("kr", 0.0 if kr is None else kr, nb),
                  ktw=_per_bond("ktw", 0.0 if ktw is None else ktw, nb))


def _cross_matrix(v: np.ndarray) -> np.ndarray:
    """[v]x (..., 3, 3) with [v]x w = v x w."""
    z = np.zeros(v.shape[:-1])
    return np.stack([np.stack([z, -v[..., 2], v[..., 1]], -1), np.stack([v[..., 2], z, -v[..., 0]], -1),
                     np.stack([-v[..., 1], v[..., 0], z], -1)], -2)


def _spanning_spheres(b: _Bonds, n: int, sides: np.ndarray):
    """(spanning, label): True for spheres in a cluster of bonds that wraps around the
    periodic cell, and each sphere's cluster number.

    Each cluster is unwrapped along a breadth-first spanning tree (p_j = p_i + l); a bond
    that closes a loop with p_i + l - p_j a nonzero cell period winds around the cell.
    """
    graph = sparse.coo_matrix((np.arange(1, len(b.i) + 1), (b.i, b.j)), shape=(n, n)).tocsr()
    n_comp, label = csgraph.connected_components(graph, directed=False)
    sym = (graph + graph.T).tocsr()
    unwrapped = np.full((n, 3), np.nan)
    for c in range(n_comp):
        root = int(np.flatnonzero(label == c)[0])
        order, pred = csgraph.breadth_first_order(sym, root, directed=False)
        unwrapped[root] = 0.0
        for node in order[1:]:
            p = pred[node]
            k = int(sym[p, node]) - 1
            unwrapped[node] = unwrapped[p] + (b.branch[k] if b.i[k] == p else -b.branch[k])
    winding = np.round((unwrapped[b.i] + b.branch - unwrapped[b.j]) / sides)
    wraps = np.zeros(n_comp, dtype=bool)
    wraps[label[b.i[np.any(winding != 0, axis=1)]]] = True
    return wraps[label], label


def _kinematics(b: _Bonds, n: int):
    """Sparse B (3 nb x 6 n): Delta_c = B q + (E l); R (3 nb x 6 n): theta_c = R q.

    Dof order per sphere: u_x, u_y, u_z, omega_x, omega_y, omega_z.
    """
    nb = len(b.i)
    eye = np.broadcast_to(np.eye(3), (nb, 3, 3))
    cross_n = _cross_matrix(b.normal)  # d Delta/d omega_i = a_i [n]x (from -a_i omega_i x n)
    blocks = {0: (b.j, eye), 1: (b.i, -eye), 2: (b.i, b.arm_i[:, None, None] * cross_n),
              3: (b.j, b.arm_j[:, None, None] * cross_n)}
    offsets = {0: 0, 1: 0, 2: 3, 3: 3}

    def assemble(parts):
        rows, cols, vals = [], [], []
        for key, (sphere, block) in parts.items():
            r = 3 * np.arange(nb)[:, None, None] + np.arange(3)[None, :, None]
            c = 6 * sphere[:, None, None] + offsets[key] + np.arange(3)[None, None, :]
            rows.append(np.broadcast_to(r, (nb, 3, 3)).ravel())
            cols.append(np.broadcast_to(c, (nb, 3, 3)).ravel())
            vals.append(np.asarray(block).ravel())
        return sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                                 shape=(3 * nb, 6 * n))

    B = assemble(blocks)
    R = assemble({2: (b.i, -eye), 3: (b.j, eye)})
    return B, R


def _spring_matrices(b: _Bonds):
    """Block-diagonal bond matrices: Kc = kn nn + ks (I - nn), Kr = kr (I - nn) + ktw nn."""
    nn = b.normal[:, :, None] * b.normal[:, None, :]
    t = np.eye(3) - nn
    kc = b.kn[:, None, None] * nn + b.ks[:, None, None] * t
    kr = b.kr[:, None, None] * t + b.ktw[:, None, None] * nn
    return _block_diagonal(kc), _block_diagonal(kr)


def _block_diagonal(blocks: np.ndarray) -> sparse.csr_matrix:
    """The sparse block-diagonal matrix of (m, 3, 3) blocks."""
    m = len(blocks)
    rows = np.broadcast_to(3 * np.arange(m)[:, None, None] + np.arange(3)[None, :, None], (m, 3, 3))
    cols = np.broadcast_to(3 * np.arange(m)[:, None, None] + np.arange(3)[None, None, :], (m, 3, 3))
    return sparse.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * m, 3 * m))


def _affine_relative_displacements(b: _Bonds) -> np.ndarray:
    """(3 nb, 6): E l of each bond for each unit Voigt strain (engineering shear)."""
    out = np.zeros((len(b.i), 3, 6))
    for alpha, (p, q) in enumerate(VOIGT):
        E = np.zeros((3, 3))
        E[p, q] = E[q, p] = 1.0 if p == q else 0.5
        out[:, :, alpha] = b.branch @ E.T
    return out.reshape(-1, 6)


def _sphere_blocks(K: sparse.csr_matrix, n: int):
    """Eigen-decomposition of each sphere's own 6x6 block of K: (eigenvalues (n, 6),
    eigenvectors (n, 6, 6), kept (n, 6)); a direction is dropped (a zero-energy mode of
    that sphere alone) when its eigenvalue is below NULL_EIGENVALUE times the largest."""
    coo = K.tocoo()
    own = coo.row // 6 == coo.col // 6
    blocks = np.zeros((n, 6, 6))
    np.add.at(blocks, (coo.row[own] // 6, coo.row[own] % 6, coo.col[own] % 6), coo.data[own])
    lam, vec = np.linalg.eigh(blocks)
    top = lam[:, -1:]
    return lam, vec, (lam > NULL_EIGENVALUE * top) & (top > 0)


def _block_jacobi(lam, vec, kept) -> sparse.csr_matrix:
    """The preconditioner: each sphere's block pseudo-inverted on its kept directions."""
    n = len(lam)
    inv = np.where(kept, 1.0 / np.where(kept, lam, 1.0), 0.0)
    blocks = np.einsum("nik,nk,njk->nij", vec, inv, vec)
    idx = 6 * np.arange(n)[:, None] + np.arange(6)
    rows = np.broadcast_to(idx[:, :, None], (n, 6, 6)).ravel()
    cols = np.broadcast_to(idx[:, None, :], (n, 6, 6)).ravel()
    return sparse.csr_matrix((blocks.ravel(), (rows, cols)), shape=(6 * n, 6 * n))


def _kept_basis(vec, kept) -> sparse.csr_matrix:
    """S (6 n x m): orthonormal columns spanning the spheres' kept directions."""
    n = len(vec)
    sphere, k = np.nonzero(kept)
    rows = (6 * sphere[:, None] + np.arange(6)).ravel()
    cols = np.repeat(np.arange(len(sphere)), 6)
    return sparse.csr_matrix((vec[sphere, :, k].ravel(), (rows, cols)), shape=(6 * n, len(sphere)))


def _translations(label: np.ndarray, active: np.ndarray) -> np.ndarray:
    """(6 n, 3 k): the rigid translations of each of the k spanning clusters."""
    clusters = np.unique(label[active])
    t = np.zeros((len(label), 6, 3 * len(clusters)))
    for c, cl in enumerate(clusters):
        members = active & (label == cl)
        t[members, :3, 3 * c:3 * c + 3] = np.eye(3)
    return t.reshape(6 * len(label), -1)


def _direct_solver(K, S, T):
    """Sparse LU of K on the kept directions, bordered by the clusters' translations
    (Lagrange multipliers: the translations' components of the solution vanish)."""
    K_r = (S.T @ K @ S).tocsc()
    C = sparse.csc_matrix(S.T @ T)
    lu = splinalg.splu(sparse.bmat([[K_r, C], [C.T, None]], format="csc"))
    m = K_r.shape[0]

    def solve(rhs):
        return S @ lu.solve(np.concatenate([S.T @ rhs, np.zeros(C.shape[1])]))[:m]

    return solve


def _solver(method: str, K, lam, vec, kept, label, spanning, tol: float, maxiter: int | None):
    """rhs -> (q, iterations) solving K q = rhs on the kept directions (module docstring)."""
    if method == "direct":
        solve = _direct_solver(K, _kept_basis(vec, kept), _translations(label, spanning))
        return lambda rhs: (solve(rhs), 0)
    M = _block_jacobi(lam, vec, kept)
    return lambda rhs: _cg(K, M, rhs, tol, maxiter)


def _cg(K, M, rhs, tol: float, maxiter: int | None):
    """q with K q = rhs by preconditioned conjugate gradients, and the iteration count."""
    count = [0]

    def step(_):
        count[0] += 1

    q, info = splinalg.cg(K, rhs, rtol=tol, atol=0.0, M=M, maxiter=maxiter, callback=step)
    if info > 0:
        raise RuntimeError(f"conjugate gradients did not reach tol={tol} in {info} iterations")
    return q, count[0]


def _fix_mean_translation(q: np.ndarray, label: np.ndarray, active: np.ndarray) -> np.ndarray:
    """Subtract each spanning cluster's mean translation (the periodic rigid-body mode)."""
    u = q.reshape(-1, 6)
    for c in np.unique(label[active]):
        members = active & (label == c)
        u[members, :3] -= u[members, :3].mean(axis=0)
    return u.reshape(-1)


def _love_weber(b: _Bonds, force: np.ndarray, volume: float) -> np.ndarray:
    """sigma = (1/V) sum_c f_c (x) l_c, force (nb, 3) on sphere id1."""
    return np.einsum("ci,cj->ij", force, b.branch) / volume


def _voigt(sigma: np.ndarray) -> np.ndarray:
    s = 0.5 * (sigma + sigma.T)
    return np.array([s[p, q] for p, q in VOIGT])


def _strains(strain) -> np.ndarray:
    """(m, 6) Voigt strains from None (the unit strains), a 6-vector, a 3x3 tensor or stacks."""
    if strain is None:
        return np.eye(6)
    e = as_float_array("strain", strain)
    if e.shape[-2:] == (3, 3):
        if not np.allclose(e, np.swapaxes(e, -1, -2), rtol=0, atol=1e-12 * np.abs(e).max()):
            raise ValueError("strain is a non-symmetric 3x3 tensor (allowed: a symmetric strain tensor)")
        e = np.stack([e[..., p, q] * (1 if p == q else 2) for p, q in VOIGT], axis=-1)
    if e.shape[-1] != 6 or e.ndim > 2:
        raise ValueError(f"strain has shape {e.shape} (allowed: (6,), (m, 6), (3, 3) or (m, 3, 3))")
    return e.reshape(-1, 6)


def effective_stiffness(position, radius, cell, id1, id2, kn, ks, *, kr=None, ktw=None, strain=None,
                        method: str = "cg", tol: float = 1e-10, maxiter: int | None = None) -> NetworkStiffness:
    """The relaxed 6x6 stiffness of a periodic packing of spheres bonded by linear springs.

    ``position`` (N, 3) m (wrapped or not), ``radius`` (N,) m, ``cell`` the sides of
    the orthorhombic periodic cell (3 values, a diagonal 3x3, or one value for a cube;
    m); bonds between ``id1`` and ``id2`` (0-based sphere indices, each pair once) with normal and shear
    springs ``kn``, ``ks`` (N/m) and optional rolling and twisting springs ``kr``,
    ``ktw`` (N m/rad), scalars or one per bond; ``strain``: strains whose stress and
    fluctuations to return (a Voigt 6-vector with engineering shear, a symmetric 3x3, or
    a stack; default the six unit strains). ``method``: ``"cg"`` (conjugate gradients,
    block-Jacobi preconditioned, to ``tol`` on |K q + G e|/|G e|) or ``"direct"``
    (sparse LU: small systems and checks; needs no collective zero-energy mode).
    Equations, conventions and units: the module docstring.
    """
    if method not in ("cg", "direct"):
        raise ValueError(f"method={method!r} is not allowed (allowed: 'cg', 'direct')")
    positive("tol", tol)
    strains = _strains(strain)
    b = _bonds(position, radius, cell, id1, id2, kn, ks, kr, ktw)
    n = len(np.asarray(position))
    sides = _cell_sides(cell)
    volume = float(sides.prod())
    spanning, label = _spanning_spheres(b, n, sides)
    keep = spanning[b.i]
    b = _Bonds(**{f: getattr(b, f)[keep] for f in b.__dataclass_fields__})
    B, R = _kinematics(b, n)
    Kc, Kr = _spring_matrices(b)
    K = (B.T @ Kc @ B + R.T @ Kr @ R).tocsr()
    affine = _affine_relative_displacements(b)
    rhs = -(B.T @ (Kc @ affine))
    lam, vec, kept = _sphere_blocks(K, n)
    kept &= spanning[:, None]
    solve = _solver(method, K, lam, vec, kept, label, spanning, tol, maxiter)
    q = np.zeros((6, 6 * n))
    iterations = np.zeros(6, dtype=int)
    residual = np.zeros(6)
    D, D_aff, asym = np.zeros((6, 6)), np.zeros((6, 6)), np.zeros(6)
    for alpha in range(6):
        norm = np.linalg.norm(rhs[:, alpha])
        if norm > 0:
            q[alpha], iterations[alpha] = solve(rhs[:, alpha])
            q[alpha] = _fix_mean_translation(q[alpha], label, spanning)
            residual[alpha] = np.linalg.norm(K @ q[alpha] - rhs[:, alpha]) / norm
        delta = B @ q[alpha] + affine[:, alpha]
        sigma = _love_weber(b, (Kc @ delta).reshape(-1, 3), volume)
        D[:, alpha] = _voigt(sigma)
        D_aff[:, alpha] = _voigt(_love_weber(b, (Kc @ affine[:, alpha]).reshape(-1, 3), volume))
        scale = np.linalg.norm(sigma)
        asym[alpha] = np.linalg.norm(sigma - sigma.T) / scale if scale > 0 else 0.0
    dofs = q.reshape(6, n, 6)
    fluct = np.einsum("ma,anj->mnj", strains, dofs)
    rattler = ~spanning
    return NetworkStiffness(
        stiffness=frozen(D)[0], affine_stiffness=frozen(D_aff)[0], strain=frozen(strains)[0],
        stress=frozen(strains @ D.T)[0], fluctuation=frozen(np.ascontiguousarray(fluct[..., :3]))[0],
        rotation=frozen(np.ascontiguousarray(fluct[..., 3:]))[0], residual=frozen(residual)[0],
        iterations=frozen(iterations)[0], stress_asymmetry=frozen(asym)[0], rattler=frozen(rattler)[0],
        rattlers=int(rattler.sum()), null_dofs=int((~kept[spanning]).sum()), volume=volume, method=method)
