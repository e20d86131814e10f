r"""The binder bridge between two spheres: h0, a and d from the grains' radii, gap and binder volume.

Conventions (any consistent length unit; volumes in its cube)
-------------------------------------------------------------
Two spheres of radii ``R1``, ``R2`` face each other across a surface gap ``g >= 0``
measured on the line of centres. Near that axis (r << R1, R2) the gap at distance r
from it is, to second order in r,

.. math:: g(r) = g + \frac{r^2}{2 R^*}, \qquad R^* = \frac{R_1 R_2}{R_1 + R_2}.   \quad (G1)

The bridge is taken symmetric about its mid-plane (the paper's joint of two equal
particles), so each particle sees the half-gap

.. math:: h(r) = h_0 \Big(1 + d\,\frac{r^2}{a^2}\Big), \qquad h_0 = \frac{g}{2}, \qquad
          d = \frac{a^2}{4 R^* h_0},                                            \quad (G2)

the paper's profile (1) of a pair of equal spheres of radius :math:`R_\text{eq} = 2 R^*`
(``R_eq = R`` for equal spheres). The binder wets both spheres out to the radius ``a``
and fills the gap, so it holds the volume

.. math:: V = \int_0^a 2 h(r)\, 2\pi r\, dr = 2\pi h_0 a^2 + \frac{\pi a^4}{4 R^*}. \quad (G3)

Given V, (G3) is a quadratic in a^2 whose positive root is taken in the form
:math:`a^2 = 2V/(B + \sqrt{B^2 + 4 A V})`, ``A = pi/(4 R*)``, ``B = 2 pi h0``, exact
also at g = 0. ``d_max`` (optional) caps a at d = d_max: the bridge then holds less
binder than offered (``capped``), as in the DEM stage of the replication.

Which contact law takes the result: for ``d < 1`` (the paper's range; validated box
d <= 0.9) ``bond_springs(..., a=b.a, h0=b.h0, d=b.d)``; for touching grains (g = 0,
d infinite) or d >= 1 the sphere-gap form ``bond_springs(..., a=b.a, h0=b.h0, R=b.R)``,
whose half-gap is the exact sphere's ``h0 + R - sqrt(R^2 - r^2)`` for R = R_eq (equal
to (G2) to O(a^2/R^2)). Everything is vectorised (arrays broadcast).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bindercontact._checks import broadcast, nonnegative, positive

__all__ = ["Bridge", "bridge", "equivalent_radius", "bridge_volume"]


@dataclass(frozen=True)
class Bridge:
    """A binder bridge (module docstring), arrays of the broadcast shape.

    ``h0`` half-gap on the axis g/2, ``a`` bonded radius, ``d`` shape parameter of
    (G2) (inf where g = 0), ``R`` the equivalent equal-sphere radius 2 R1 R2/(R1 + R2)
    (lengths); ``volume`` the binder the bridge holds, (G3) (length^3); ``capped``
    True where a was capped at d = d_max.
    """

    h0: np.ndarray
    a: np.ndarray
    d: np.ndarray
    R: np.ndarray
    volume: np.ndarray
    capped: np.ndarray


def equivalent_radius(R1, R2) -> np.ndarray:
    """R_eq = 2 R* = 2 R1 R2/(R1 + R2): the equal spheres with the same near-axis gap (G1)."""
    R1, R2 = positive("R1", R1), positive("R2", R2)
    return 2.0 * R1 * R2 / (R1 + R2)


def bridge_volume(R1, R2, gap, a) -> np.ndarray:
    """V of (G3): the binder filling the gap of spheres R1, R2 at surface ``gap`` out to radius ``a``."""
    R1, R2, gap, a = broadcast(R1=positive("R1", R1), R2=positive("R2", R2), gap=nonnegative("gap", gap),
                               a=positive("a", a))
    return _volume(R1 * R2 / (R1 + R2), gap / 2.0, a**2)


def _volume(R_star, h0, a2):
    """V of (G3) from R*, the half-gap h0 and a^2."""
    return 2.0 * np.pi * h0 * a2 + np.pi * a2**2 / (4.0 * R_star)


def _radius_from_volume(R_star, h0, volume):
    """a^2 from (G3) given V (the positive root, module docstring)."""
    A, B = np.pi / (4.0 * R_star), 2.0 * np.pi * h0
    return 2.0 * volume / (B + np.sqrt(B**2 + 4.0 * A * volume))


def bridge(R1, R2, gap, *, volume=None, a=None, d_max=None) -> Bridge:
    """The bridge between spheres ``R1``, ``R2`` at surface ``gap`` (module docstring).

    Exactly one of ``volume`` (the binder volume V > 0 of one bridge: a from (G3)) or
    ``a`` (the radius the binder wets out to, a > 0) is given; ``d_max > 0`` (optional)
    caps a at d = d_max where g > 0. Arrays broadcast; lengths in one consistent unit.
    Raises ValueError naming the parameter, the bad value (with its index in an array)
    and the allowed range; ``a`` must not exceed R_eq (the sphere-gap form needs a <= R).
    """
    if (volume is None) == (a is None):
        raise ValueError("give exactly one of volume= (the binder volume of one bridge) or a= (the radius the "
                         f"binder wets out to); got volume={volume!r}, a={a!r}")
    R1, R2, gap = positive("R1", R1), positive("R2", R2), nonnegative("gap", gap)
    given = positive("volume", volume) if a is None else positive("a", a)
    R1, R2, gap, given = broadcast(R1=R1, R2=R2, gap=gap, **{"volume" if a is None else "a": given})
    R_star = R1 * R2 / (R1 + R2)
    h0 = gap / 2.0
    a2 = _radius_from_volume(R_star, h0, given) if a is None else given**2
    capped = np.zeros(a2.shape, bool)
    if d_max is not None:
        d_max = float(positive("d_max", d_max))
        a2_cap = d_max * 4.0 * R_star * h0
        capped = (a2 > a2_cap) & (h0 > 0.0)
        a2 = np.where(capped, a2_cap, a2)
    a_out = np.sqrt(a2)
    R_eq = equivalent_radius(R1, R2)
    beyond = a_out > R_eq
    if beyond.any():
        i = int(np.flatnonzero(beyond)[0])
        raise ValueError(f"a={float(a_out.flat[i])!r} at index {i} is out of range (allowed: a <= R_eq = "
                         f"2 R1 R2/(R1 + R2) = {float(R_eq.flat[i])!r}); the binder would wet past the sphere")
    with np.errstate(divide="ignore", over="ignore"):  # d beyond float64 at a subnormal gap: the touching limit
        d = np.where(h0 > 0.0, a2 / (4.0 * R_star * np.where(h0 > 0.0, h0, 1.0)), np.inf)
    return Bridge(h0=h0, a=a_out, d=d, R=R_eq, volume=_volume(R_star, h0, a2), capped=capped)
