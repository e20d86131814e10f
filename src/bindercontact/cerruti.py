r"""Cerruti's problem: surface displacement of a half-space under tangential traction.

Point force (Johnson 1985, eqs. 3.86a–c)
----------------------------------------
A tangential point force ``Q_x`` at the origin of the surface ``z = 0`` of an
isotropic half-space ``z >= 0`` (shear modulus ``G``, Poisson ratio ``nu``) displaces
the point ``(x, y, z)``, ``R = sqrt(x^2 + y^2 + z^2)``, by

.. math::
    u_x &= \frac{Q_x}{4\pi G}\Big[\frac1R + \frac{x^2}{R^3}
           + (1-2\nu)\Big(\frac1{R+z} - \frac{x^2}{R(R+z)^2}\Big)\Big],\\
    u_y &= \frac{Q_x}{4\pi G}\Big[\frac{xy}{R^3} - (1-2\nu)\frac{xy}{R(R+z)^2}\Big],\\
    u_z &= \frac{Q_x}{4\pi G}\Big[\frac{xz}{R^3} + (1-2\nu)\frac{x}{R(R+z)}\Big].

On the surface (``z = 0``, ``R = xi``) the tangential part is

.. math:: u_x = \frac{1}{2\pi G}\Big[\frac{1-\nu}{\xi} + \nu\frac{x^2}{\xi^3}\Big] Q_x
          + \frac{\nu}{2\pi G}\frac{xy}{\xi^3} Q_y,

and its x–x entry is the paper's kernel ``F/(2 pi G1)`` of eqs. (12)–(13): the
prefactor ``1/(2 pi G1)`` of (12) is right. (12) keeps only this entry, i.e. it
drops the x-displacement due to ``q_y`` and the condition on ``u_y``. With complex
notation ``Q = Q_x + i Q_y``, ``u = u_x + i u_y`` and ``alpha`` the direction of the
separation vector (field point minus source point),

.. math:: u = \frac{1}{2\pi G\,\xi}\Big[(1-\tfrac{\nu}{2})\,Q
          + \tfrac{\nu}{2}\,e^{2i\alpha}\,\overline{Q}\Big].

Ring kernels
------------
For a traction mode ``f(rho) e^{i m phi}`` on the disk, the two parts of the complex
form give displacement modes at radius ``r`` (Graf's addition theorem for
``1/xi = ∫_0^∞ J_0(k xi) dk`` and ``e^{2 i alpha}/xi = e^{2 i alpha} ∫_0^∞ J_2(k xi) dk``):

.. math:: \int_0^{2\pi}\frac{e^{im\varphi}}{\xi}\,d\varphi = e^{im\theta} L_m(r,\rho),
          \qquad \int_0^{2\pi}\frac{e^{2i\alpha}e^{im\varphi}}{\xi}\,d\varphi
          = e^{i(m+2)\theta}\,T_m(r,\rho),

with ``L_m = 2 pi W_{|m|,|m|}`` and ``T_m = 2 pi W_{|m+2|,|m|}`` (``m`` even), where
``W_{mu,nu}(r, rho) = ∫_0^∞ J_mu(k r) J_nu(k rho) dk`` is a Weber–Schafheitlin
integral. In closed form (DLMF 10.22.56, ``lambda = 0``) it is a zero-balanced Gauss
function ``2F1(a, b; a+b; kappa^2)``, ``kappa = min(r, rho)/max(r, rho)``; the balance
``c = a + b`` is what makes every kernel exactly logarithmically singular at
``rho = r``. ``L_0`` is the Boussinesq ring kernel ``4K(m)/(r + rho)`` of eq. (7).

The angular form of ``T_m``, ``∫ (r - rho e^{i phi})^2 e^{i m phi} xi^{-3} d phi``,
splits into three integrals ``∫ e^{i k phi} xi^{-3} d phi``, each hypersingular
(``~ (r - rho)^{-2}``); only their sum is log-singular. Here each kernel is one
Weber–Schafheitlin function, evaluated by its hypergeometric series or — for the
four kernels of the vector model — by closed forms in K and E (the recurrence
``J_2(x) = (2/x) J_1(x) - J_0(x)`` reduces ``W_20`` to ``W_00`` and a bounded
integral with weight 1/k), so no singular pieces cancel numerically. The two evaluations agree to ~1e-15 (tests).

All lengths in any consistent unit; the ring kernels have units 1/length.
"""

from __future__ import annotations

import numpy as np
from scipy.special import digamma, ellipe, ellipkm1, gamma

from bindercontact._checks import as_float_array, integer, poisson_ratio, positive
from bindercontact.moduli import lame_lambda
from bindercontact.quadrature import tanh_sinh

#: Relative size below which a series term ends the summation.
_SERIES_EPS = 1e-17
#: Hard cap on series terms (never reached for 0 <= z <= 1 with the switch below).
_SERIES_MAX = 2000


# ------------------------------------------------------------ point force ----
def point_force_displacement(x, y, z, Qx, Qy, G, nu):
    """Displacement (u_x, u_y, u_z) of a half-space under a surface point force (Q_x, Q_y).

    Johnson (1985) eqs. (3.86a–c) for Q_x, and the same rotated by 90 degrees for
    Q_y. The force acts at the origin of the surface z = 0; ``z >= 0`` is depth into
    the solid, ``(x, y, z) != 0``. Units: force/(modulus * length) = length.
    """
    x, y, z = (as_float_array(n, v) for n, v in (("x", x), ("y", y), ("z", z)))
    G = positive("G", G)
    nu = poisson_ratio("nu", nu)
    if np.any(z < 0):
        raise ValueError(f"z={z[z < 0].flat[0]!r} is out of range (allowed: z >= 0, depth into the solid)")
    R = np.sqrt(x * x + y * y + z * z)
    Rz = R + z
    c = 1.0 - 2.0 * nu
    pre = 1.0 / (4.0 * np.pi * G)

    def from_qx(a, b):
        """(u_a, u_b, u_z) for a unit force along axis a (b the other surface axis)."""
        ua = 1.0 / R + a * a / R**3 + c * (1.0 / Rz - a * a / (R * Rz**2))
        ub = a * b / R**3 - c * a * b / (R * Rz**2)
        uz = a * z / R**3 + c * a / (R * Rz)
        return ua, ub, uz

    ax, ay, az = from_qx(x, y)
    by, bx, bz = from_qx(y, x)
    return (pre * (Qx * ax + Qy * bx), pre * (Qx * ay + Qy * by), pre * (Qx * az + Qy * bz))


def surface_displacement(dx, dy, Qx, Qy, G, nu):
    r"""Tangential surface displacement (u_x, u_y) at separation (dx, dy) from a point force.

    The z = 0 limit of :func:`point_force_displacement`:
    ``u_x = [((1-nu)/xi + nu dx^2/xi^3) Q_x + nu dx dy/xi^3 Q_y]/(2 pi G)`` and
    symmetrically for ``u_y``; the x–x coefficient is ``F/(2 pi G)`` of eq. (13).
    Units: length.
    """
    dx, dy = as_float_array("dx", dx), as_float_array("dy", dy)
    G = positive("G", G)
    nu = poisson_ratio("nu", nu)
    xi = np.hypot(dx, dy)
    pre = 1.0 / (2.0 * np.pi * G * xi)
    cxx = (1.0 - nu) + nu * (dx / xi) ** 2
    cyy = (1.0 - nu) + nu * (dy / xi) ** 2
    cxy = nu * dx * dy / xi**2
    return pre * (cxx * Qx + cxy * Qy), pre * (cxy * Qx + cyy * Qy)


def surface_displacement_complex(dx, dy, Q, G, nu):
    r"""The same as :func:`surface_displacement` in complex form.

    ``u = [(1 - nu/2) Q + (nu/2) e^{2 i alpha} conj(Q)]/(2 pi G xi)`` with
    ``Q = Q_x + i Q_y``, ``u = u_x + i u_y`` and ``e^{i alpha} = (dx + i dy)/xi``.
    """
    dx, dy = as_float_array("dx", dx), as_float_array("dy", dy)
    G = positive("G", G)
    nu = poisson_ratio("nu", nu)
    s = dx + 1j * dy
    xi = np.abs(s)
    Q = np.asarray(Q, dtype=complex)
    return ((1.0 - 0.5 * nu) * Q + 0.5 * nu * (s / xi) ** 2 * np.conj(Q)) / (2.0 * np.pi * G * xi)


def hemisphere_resultant(radius, G, nu, Qx=1.0, Qy=0.0, n_polar: int = 24, n_azimuth: int = 48,
                         step: float = 5e-4) -> np.ndarray:
    r"""Force on the hemisphere |x| < radius, z > 0 from the solid outside it, plus the point force.

    The stresses of :func:`point_force_displacement` come from 4th-order central
    differences of the displacement (relative step ``step``), Hooke's law
    sigma = lambda tr(eps) I + 2 G eps, lambda = 2 G nu/(1 - 2 nu); the traction
    sigma . n is integrated over the spherical face by Gauss–Legendre in the polar
    angle and the trapezoidal rule in azimuth. The flat face z = 0 is free except
    for the force (Q_x, Q_y) at the origin, so equilibrium makes the returned vector
    (F_x + Q_x, F_y + Q_y, F_z) zero: a check of the solution's prefactor
    1/(4 pi G) independent of the formula's derivation. Units: force.
    """
    R = float(positive("radius", radius))
    x, w = np.polynomial.legendre.leggauss(n_polar)
    theta = 0.25 * np.pi * (x + 1.0)
    wt = 0.25 * np.pi * w
    psi = 2.0 * np.pi * np.arange(n_azimuth) / n_azimuth
    th, ps = np.meshgrid(theta, psi, indexing="ij")
    n = np.stack([np.sin(th) * np.cos(ps), np.sin(th) * np.sin(ps), np.cos(th)])
    pts = R * n
    h = step * R
    grad = np.empty((3, 3) + th.shape)  # grad[i, j] = d u_i / d x_j
    for j in range(3):
        e = np.zeros((3, 1, 1))
        e[j] = h
        u = [np.array(point_force_displacement(*(pts + k * e), Qx, Qy, G, nu)) for k in (-2, -1, 1, 2)]
        grad[:, j] = (u[0] - 8.0 * u[1] + 8.0 * u[2] - u[3]) / (12.0 * h)
    eps = 0.5 * (grad + grad.transpose(1, 0, 2, 3))
    lam = float(lame_lambda(G, nu))
    sigma = 2.0 * float(G) * eps + lam * np.trace(eps)[None, None] * np.eye(3)[:, :, None, None]
    traction = np.einsum("ijab,jab->iab", sigma, n)
    area = R * R * np.sin(th) * wt[:, None] * (2.0 * np.pi / n_azimuth)
    return np.einsum("iab,ab->i", traction, area) + np.array([Qx, Qy, 0.0])


# ------------------------------------------------------- hypergeometric -----
def _switch_point(a: float) -> float:
    """Where the series in z hands over to the series in 1 - z for 2F1(a, b; a+b; z).

    The series in 1 - z sums terms of size up to ~z^(-a) to an O(1) result; moving
    the switch toward 1 for large ``a`` keeps that cancellation below a factor ~10.
    """
    return float(np.clip(10.0 ** (-1.0 / max(a, 1.0)), 0.5, 0.85))


def hyp2f1_balanced(a: float, b: float, z, one_minus_z=None) -> np.ndarray:
    r"""Gauss's function 2F1(a, b; a + b; z) for 0 <= z < 1 (zero-balanced: c = a + b).

    For ``z`` up to a switch point (0.5 for small ``a``) the Gauss series; above it
    the logarithmic expansion about z = 1 (DLMF 15.8.10),

    .. math:: F = \frac{\Gamma(a+b)}{\Gamma(a)\Gamma(b)}\sum_{k\ge0}
              \frac{(a)_k(b)_k}{k!^2}\,[2\psi(k+1)-\psi(a+k)-\psi(b+k)-\ln(1-z)]\,(1-z)^k,

    which carries the ``-ln(1-z)`` divergence exactly. Pass ``one_minus_z`` when the
    complement is known more accurately than ``1 - z`` (near the singularity it
    should be); at z = 1 the value is infinite. ``a > 0``; ``b`` not a non-positive integer. Relative accuracy
    ~1e-14 (tested against mpmath for the orders the ring kernels use).
    """
    z = np.asarray(z, dtype=float)
    w = 1.0 - z if one_minus_z is None else np.asarray(one_minus_z, dtype=float)
    z, w = np.broadcast_arrays(z, w)
    out = np.empty(z.shape)
    low = z <= _switch_point(a)
    if low.any():
        out[low] = _gauss_series(a, b, z[low])
    at_one = w == 0.0
    out[at_one] = np.copysign(np.inf, gamma(a + b) / (gamma(a) * gamma(b)))
    high = ~low & ~at_one
    if high.any():
        out[high] = _log_series(a, b, w[high])
    return out


def _summed(first, step, n_points):
    """Sum a series elementwise, dropping converged points from the work as it goes.

    ``first`` is the k = 0 term; ``step(k, active)`` returns term k + 1 for the
    points ``active`` (an index array), updating any state it keeps per point.
    """
    total = first.copy()
    active = np.arange(n_points)
    for k in range(_SERIES_MAX):
        term = step(k, active)
        total[active] += term
        keep = np.abs(term) > _SERIES_EPS * np.abs(total[active])
        if k > 2 and not keep.any():
            return total
        if k > 2:
            active = active[keep]
    raise RuntimeError("hyp2f1_balanced: series did not converge")


def _gauss_series(a, b, z):
    term = np.ones_like(z)

    def step(k, idx):
        term[idx] *= ((a + k) * (b + k) / ((a + b + k) * (k + 1.0))) * z[idx]
        return term[idx]

    return _summed(np.ones_like(z), step, z.size)


def _log_series(a, b, w):
    logw = np.log(w)
    power = np.ones_like(w)
    psi_by_k = [2.0 * digamma(1.0) - digamma(a) - digamma(b)]
    coef_by_k = [1.0]

    def step(k, idx):
        coef_by_k.append(coef_by_k[-1] * (a + k) * (b + k) / (k + 1.0) ** 2)
        psi_by_k.append(psi_by_k[-1] + 2.0 / (k + 1.0) - 1.0 / (a + k) - 1.0 / (b + k))
        power[idx] *= w[idx]
        return coef_by_k[-1] * power[idx] * (psi_by_k[-1] - logw[idx])

    total = _summed(psi_by_k[0] - logw, step, w.size)
    return gamma(a + b) / (gamma(a) * gamma(b)) * total


# ------------------------------------------------------------ ring kernels --
#: Order pairs (order at the larger radius, order at the smaller) with elliptic forms.
ELLIPTIC_PAIRS = ((0, 0), (2, 0), (0, 2), (2, 2))
#: Below this kappa^2 the Gauss series is used even where an elliptic form exists
#: (the elliptic forms of W_20 and W_22 cancel like 1/kappa^2 and 1/kappa^4 there).
_ELLIPTIC_MIN_Z = 0.25


def _elliptic_form(m_big, m_small, B, kappa, gap):
    r"""W for the pairs of :data:`ELLIPTIC_PAIRS` by complete elliptic integrals.

    ``B`` the larger radius, ``kappa`` = smaller/larger, ``gap`` = |r - rho| (exact).
    With K, E of parameter z = kappa^2 (complement w = 1 - z):
    W_00 = 2K/(pi B); W with order 2 at the larger radius and 0 at the smaller,
    (2/(pi B))(2E - K); the reverse, (2/(pi B))(2(E - wK)/z - K) (from J_2(x) =
    (2/x) J_1(x) - J_0(x) and DLMF 10.22.56 with lambda = 1); and
    W_22 = Q_{3/2}(chi)/(pi sqrt(r rho)), chi = (1 + z)/(2 kappa), by the Legendre
    recurrence Q_{3/2} = [(4 chi^2 - 1) sqrt(m) K(m) - 8 chi E(m)/sqrt(m)]/3 with the
    symmetric parameter m = 4 kappa/(1 + kappa)^2, 1 - m = (gap/(r + rho))^2.
    """
    if (m_big, m_small) == (2, 2):
        s = B * kappa
        m1 = (gap / (B + s)) ** 2
        m = 1.0 - m1
        chi = (1.0 + kappa * kappa) / (2.0 * kappa)
        sm = np.sqrt(m)
        q32 = ((4.0 * chi * chi - 1.0) * sm * ellipkm1(m1) - 8.0 * chi * ellipe(m) / sm) / 3.0
        return q32 / (np.pi * B * np.sqrt(kappa))
    z = kappa * kappa
    w = gap * (B + B * kappa) / (B * B)
    K, E = ellipkm1(w), ellipe(1.0 - w)
    if (m_big, m_small) == (0, 0):
        return 2.0 * K / (np.pi * B)
    if (m_big, m_small) == (2, 0):
        return 2.0 * (2.0 * E - K) / (np.pi * B)
    return 2.0 * (2.0 * (E - w * K) / z - K) / (np.pi * B)


def weber_schafheitlin(mu: int, nu: int, r, rho, diff=None, method: str = "auto") -> np.ndarray:
    r"""W_{mu,nu}(r, rho) = ∫_0^∞ J_mu(k r) J_nu(k rho) dk, for integers mu, nu >= 0, mu - nu even.

    DLMF 10.22.56 with lambda = 0: for rho < r (kappa = rho/r)

    .. math:: W = \frac{\kappa^\nu}{r}\,
              \frac{\Gamma(\frac{\mu+\nu+1}{2})}{\Gamma(\frac{\mu-\nu+1}{2})\,\nu!}\,
              {}_2F_1\Big(\frac{\mu+\nu+1}{2},\frac{\nu-\mu+1}{2};\nu+1;\kappa^2\Big),

    and the same with (mu, r) and (nu, rho) exchanged for rho > r. The complement
    ``1 - kappa^2 = |r - rho| (r + rho)/max^2`` is formed from ``diff = r - rho``
    (exact if given). Logarithmically singular at rho = r. ``method``: ``"auto"``
    uses the elliptic forms of :func:`_elliptic_form` for the orders 0 and 2 where
    kappa^2 >= 1/4 and the hypergeometric series elsewhere; ``"hypergeometric"``
    always the series (an independent second evaluation). Units: 1/length.
    """
    mu, nu = integer("mu", mu, 0), integer("nu", nu, 0)
    if (mu - nu) % 2:
        raise ValueError(f"mu - nu = {mu - nu} is not allowed (allowed: even differences)")
    if method not in ("auto", "hypergeometric"):
        raise ValueError(f"method={method!r} is not allowed (allowed: 'auto', 'hypergeometric')")
    r = np.asarray(r, dtype=float)
    rho = np.asarray(rho, dtype=float)
    dr = (r - rho) if diff is None else np.asarray(diff, dtype=float)
    r, rho, dr = np.broadcast_arrays(r, rho, dr)
    out = np.empty(r.shape)
    inner = dr > 0  # rho < r
    for mask, big, small, m_big, m_small in ((inner, r, rho, mu, nu), (~inner, rho, r, nu, mu)):
        if not mask.any():
            continue
        B, s, gap = big[mask], small[mask], np.abs(dr[mask])
        kappa = s / B
        vals = np.empty(B.shape)
        series = np.ones(B.shape, dtype=bool)
        if method == "auto" and (m_big, m_small) in ELLIPTIC_PAIRS:
            series = kappa * kappa < _ELLIPTIC_MIN_Z
            ell = ~series
            with np.errstate(divide="ignore", invalid="ignore"):
                vals[ell] = _elliptic_form(m_big, m_small, B[ell], kappa[ell], gap[ell])
        if series.any():
            Bs, ks, gs = B[series], kappa[series], gap[series]
            a = 0.5 * (m_big + m_small + 1)
            b = 0.5 * (m_small - m_big + 1)
            pref = gamma(a) / (gamma(0.5 * (m_big - m_small + 1)) * gamma(m_small + 1.0))
            with np.errstate(divide="ignore"):
                F = hyp2f1_balanced(a, b, ks * ks, gs * (Bs + Bs * ks) / (Bs * Bs))
            vals[series] = pref * ks**m_small / Bs * F
        out[mask] = vals
    return out


def ring_kernel_L(m: int, r, rho, diff=None, method: str = "auto") -> np.ndarray:
    r"""L_m(r, rho) = ∫_0^{2pi} cos(m psi)/xi dpsi = 2 pi W_{|m|,|m|}(r, rho).

    The displacement mode ``e^{i m theta}`` at radius r from a unit traction mode
    ``e^{i m phi}`` on the ring of radius rho, through the 1/xi part of the Cerruti
    (or Boussinesq) kernel. ``L_0 = 4 K(m)/(r + rho)``. Symmetric in (r, rho); units
    1/length. ``method`` as in :func:`weber_schafheitlin`.
    """
    n = abs(int(m))
    return 2.0 * np.pi * weber_schafheitlin(n, n, r, rho, diff, method)


def ring_kernel_T(m: int, r, rho, diff=None, method: str = "auto") -> np.ndarray:
    r"""T_m(r, rho) = ∫_0^{2pi} e^{2 i alpha} e^{i m phi}/xi dphi at theta = 0 = 2 pi W_{|m+2|,|m|}(r, rho).

    The displacement mode ``e^{i(m+2) theta}`` at radius r from a unit traction mode
    ``e^{i m phi}`` on the ring of radius rho, through the ``e^{2 i alpha}/xi`` part of
    the Cerruti kernel (``alpha`` the direction of the separation). ``m`` even.
    Real; ``T_{-m-2}(r, rho) = T_m(rho, r)``. Units 1/length. ``method`` as in
    :func:`weber_schafheitlin`.
    """
    m = int(m)
    if m % 2:
        raise ValueError(f"m={m!r} is not allowed (allowed: even integers)")
    return 2.0 * np.pi * weber_schafheitlin(abs(m + 2), abs(m), r, rho, diff, method)


# ------------------------------------------------------------- Mindlin ------
def mindlin_displacement_modes(r, nu, G=1.0, P=1.0, a=1.0, step: float = 1.0 / 40.0):
    r"""Displacement modes (U0, U2) of Mindlin's traction q = P/(2 pi a) (a^2 - rho^2)^(-1/2) x-hat.

    The bonded rigid punch's tangential traction, eq. (23), on the half-space:
    ``u_x + i u_y = U0(r) + U2(r) e^{2 i theta}`` with

    .. math:: U_0 = \frac{1-\nu/2}{2\pi G}\int_0^a L_0(r,\rho)\,q\,\rho\,d\rho,\qquad
              U_2 = \frac{\nu/2}{2\pi G}\int_0^a T_0(r,\rho)\,q\,\rho\,d\rho.

    Each integral is split at rho = r; on each side a tanh-sinh rule handles the
    log singularity at rho = r and the inverse square root at rho = a, with the
    distances to both ends formed exactly. Exact values: U0 = (2 - nu) P/(8 a G)
    (Mindlin, eq. 25) and U2 = 0 (no y-displacement, x-displacement uniform).
    ``r`` in [0, a); units of length.
    """
    a = float(positive("a", a))
    r = np.atleast_1d(as_float_array("r", r)) / a
    if np.any((r < 0) | (r >= 1)):
        raise ValueError(f"r={r * a!r} is out of range (allowed: 0 <= r < a)")
    nu = float(poisson_ratio("nu", nu))
    u, v, w = tanh_sinh(step, 4.0)
    R = r[:, None]
    pieces = (
        (R * v, R * u, R * w, 1.0 - R * v),  # rho in (0, r): rho = r(1-u), r - rho = r u
        (R + (1.0 - R) * u, -(1.0 - R) * u, (1.0 - R) * w, (1.0 - R) * v),  # rho in (r, 1)
    )
    U0 = np.zeros(r.shape)
    U2 = np.zeros(r.shape)
    for rho, sep, wt, one_minus_rho in pieces:
        live = wt > 0  # the piece (0, r) is empty at r = 0
        with np.errstate(divide="ignore", invalid="ignore"):
            dens = rho * wt / np.sqrt(one_minus_rho * (1.0 + rho))
            U0 += np.where(live, ring_kernel_L(0, R, rho, sep) * dens, 0.0).sum(axis=1)
            U2 += np.where(live, ring_kernel_T(0, R, rho, sep) * dens, 0.0).sum(axis=1)
    scale = float(P) / (2.0 * np.pi * a) / (2.0 * np.pi * float(positive("G", G)))
    return (1.0 - 0.5 * nu) * scale * U0, 0.5 * nu * scale * U2
