r"""Strain energy of the binder and the lens in the first azimuthal mode, for :mod:`bindercontact.layer.tangential`.

Displacements of mode 1 (the convention of :mod:`bindercontact.fem.tangential`):
:math:`u_r = U\cos\theta`, :math:`u_\theta = -V\sin\theta`, :math:`u_z = W\cos\theta`,
written with :math:`A = (U+V)/2`, :math:`B = (U-V)/2` (on the axis B = W = 0, so u is
single-valued). Amplitude strains (a = 1)

.. math:: e_{rr} = \partial_r(A+B),\quad e_{\theta\theta} = 2B/r,\quad e_{zz} = \partial_z W,\quad
          \gamma_{rz} = \partial_z(A+B) + \partial_r W,\\
          \gamma_{r\theta} = \partial_r(A-B) + 2B/r,\quad \gamma_{\theta z} = \partial_z(A-B) + W/r,

and, as the azimuthal means of cos^2 and sin^2 are both 1/2, the strain energy is

.. math:: U = \pi\int\!\!\int \big(G\,[e_{rr}^2 + e_{\theta\theta}^2 + e_{zz}^2
          + \tfrac12(\gamma_{rz}^2 + \gamma_{r\theta}^2 + \gamma_{\theta z}^2)]
          + \tfrac{\lambda}{2}(e_{rr} + e_{\theta\theta} + e_{zz})^2\big)\,r\,dz\,dr
          = \tfrac12\,x^T (2G\,S + \lambda\,V)\,x .

*Binder*, :math:`0 \le z \le h(r)`, :math:`\zeta = z/h`, ``n`` modes. The joint is
antisymmetric about the mid-plane (in-plane displacement odd in z, u_z even), so

.. math:: A = \zeta\,a_s + \sum_{k=1}^{n} A_k\,\zeta(1-\zeta^{2k}),\quad
          B = \zeta\,b_s + \sum_k B_k\,\zeta(1-\zeta^{2k}),\quad
          W = w_s + \sum_k W_k\,(1-\zeta^{2k}),

``(a_s, b_s, w_s)`` the binder's top. On z = 0 this gives U = V = 0 and, every
in-plane strain and e_zz being odd in z, sigma_zz = 0: the FEM's mid-plane
conditions, met by every member of the kinematics.

*Lens* (d > 0), :math:`h(r) \le z \le H = h(1)`, :math:`\eta = (z-h)/(H-h)`: each of
A, B, W is the binder's top plus ``eta`` times the jump across the lens
``(a_j, b_j, w_j)`` plus ``m`` bubbles :math:`\eta^j(1-\eta)`; the half-space's surface
moves by top plus jump (written in the jumps, the lens's 1/(H - h) stiffness is a
definite block and the system stays well conditioned as d -> 0; see
:mod:`bindercontact.layer.energy`).

Derivatives at fixed z: :math:`\partial_r\zeta = -\zeta h'/h`,
:math:`\partial_r\eta = -(1-\eta)h'/(H-h)`. The z-integrals are Gauss rules exact for the
polynomial integrands, the r-integrals the basis's rule
(:func:`bindercontact.layer.energy.assemble`). B- and W-type fields are held at zero
on the axis. The rigid rotation of the joint about the y-axis through the origin,
u = omega (z, 0, -x) (A = omega z, B = 0, W = -omega r: a_s = omega h, w_s = -omega r,
jump a_j = omega (H - h), w_j = 0), lies in the kinematics and has zero energy
(:func:`rotation_mode`).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from bindercontact._checks import frozen
from bindercontact.layer.basis import PanelBasis, panel_basis
from bindercontact.layer.energy import LayerParts, assemble, binder_geometry, lens_geometry, thickness_modes

#: Strain components rr, theta-theta, zz, rz, r-theta, theta-z and their weights in S.
WEIGHTS = np.array([1.0, 1.0, 1.0, 0.5, 0.5, 0.5])


def _strain(kind: str, p, dp, dz, sr, x, shape) -> np.ndarray:
    """E[component, derivative] of a field f(r) p(s) of ``kind`` a, b or w (the A, B or W
    amplitude): ``dp`` = dp/ds, ``dz`` = ds/dz, ``sr`` = ds/dr at fixed z."""
    E = np.zeros((6, 2) + shape)
    ps, pz = dp * sr, dp * dz
    if kind == "a":
        E[0, 0], E[0, 1] = ps, p
        E[3, 0] = pz
        E[4, 0], E[4, 1] = ps, p
        E[5, 0] = pz
    elif kind == "b":
        E[0, 0], E[0, 1] = ps, p
        E[1, 0] = 2.0 * p / x
        E[3, 0] = pz
        E[4, 0], E[4, 1] = -ps + 2.0 * p / x, -p
        E[5, 0] = -pz
    else:
        E[2, 0] = pz
        E[3, 0], E[3, 1] = ps, p
        E[5, 0] = p / x
    return E


def _binder_strains(basis: PanelBasis, h0, d, n):
    """The mode-1 strains of the binder fields (:func:`bindercontact.layer.energy.binder_geometry`)."""
    x, h, hp, zeta, wz, shape = binder_geometry(basis, h0, d, n)
    one = np.ones(shape)
    dz, sr = 1.0 / h * one, -zeta * hp / h * one
    zeta = zeta * one
    E = {"as": _strain("a", zeta, one, dz, sr, x, shape), "bs": _strain("b", zeta, one, dz, sr, x, shape),
         "ws": _strain("w", one, 0.0 * one, dz, sr, x, shape)}
    for k, (e, de, p, dp) in enumerate(thickness_modes(zeta, n), start=1):
        E[f"A{k}"] = _strain("a", p, dp, dz, sr, x, shape)
        E[f"B{k}"] = _strain("b", p, dp, dz, sr, x, shape)
        E[f"W{k}"] = _strain("w", e, de, dz, sr, x, shape)
    vol = np.pi * basis.x[:, :, None] * basis.w[:, :, None] * h * wz[None, None, :]
    return E, vol


def _lens_strains(basis: PanelBasis, h0, d, m):
    """The mode-1 strains of the lens fields (:func:`bindercontact.layer.energy.lens_geometry`)."""
    x, t, hp, eta, we, shape = lens_geometry(basis, h0, d, m)
    one = np.ones(shape)
    dz, sr = 1.0 / t * one, -(1.0 - eta) * hp / t * one
    eta = eta * one
    E = {}
    for kind in "abw":
        E[f"{kind}s"] = _strain(kind, one, 0.0 * one, dz, sr, x, shape)
        E[f"{kind}j"] = _strain(kind, eta, one, dz, sr, x, shape)
        for j in range(1, m + 1):
            b, db = eta**j * (1.0 - eta), j * eta ** (j - 1) - (j + 1) * eta**j
            E[f"L{kind}{j}"] = _strain(kind, b, db, dz, sr, x, shape)
    vol = np.pi * basis.x[:, :, None] * basis.w[:, :, None] * t * we[None, None, :]
    return E, vol


def _kind(name: str) -> str:
    """a, b or w: the amplitude a field belongs to."""
    return name[1] if name[0] == "L" else name[0].lower()


@lru_cache(maxsize=8)
def tangential_layer_parts(h0: float, d: float, modes: int, lens_modes: int, resolution: tuple) -> LayerParts:
    """The cached mode-1 :class:`~bindercontact.layer.energy.LayerParts` of one geometry
    (h0/a, d): ``radial`` lists the fields held at zero on the axis, ``surface`` the
    (a, b, w) fields that meet the half-space, ``top`` the binder's top."""
    basis = panel_basis(*resolution)
    fields = ["as", "bs", "ws"] + [f"{c}{k}" for k in range(1, modes + 1) for c in "ABW"]
    if d > 0:
        fields += ["aj", "bj", "wj"] + [f"L{c}{j}" for j in range(1, lens_modes + 1) for c in "abw"]
    held = tuple(f for f in fields if _kind(f) in "bw")
    binder = assemble(basis, fields, *_binder_strains(basis, h0, d, modes), WEIGHTS)
    lens = assemble(basis, fields, *_lens_strains(basis, h0, d, lens_modes), WEIGHTS) if d > 0 else None
    frozen(*binder, *(lens or ()))
    surface = tuple((f"{c}s", f"{c}j") if d > 0 else (f"{c}s",) for c in "abw")
    return LayerParts(tuple(fields), held, basis.size, binder, lens, surface, ("as", "bs", "ws"))


def rotation_mode(parts: LayerParts, h0: float, d: float, resolution: tuple) -> np.ndarray:
    """Nodal values (node-major, every node) of the joint's rigid rotation about the
    y-axis through the origin, omega = 1 (module docstring)."""
    x = panel_basis(*resolution).node_x
    F = len(parts.fields)
    n = np.zeros(parts.size * F)
    values = {"as": h0 * (1.0 + d * x**2), "ws": -x}
    if d > 0:
        values["aj"] = h0 * d * (1.0 - x**2)  # H - h(r); the jump of w is zero
    for name, v in values.items():
        n[np.arange(parts.size) * F + parts.fields.index(name)] = v
    return n
