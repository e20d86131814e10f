r"""What a YADE script needs to bond its spheres with the contact law: the springs and the time step.

YADE runs its own (distribution's) Python; this module imports nothing of YADE: the
script passes its objects in (``O``, YADE's Omega). The springs come from
:func:`bindercontact.bond_springs` (kn, ks between the centres, N/m) and are set on
interactions YADE has detected between the bonded spheres:

.. code-block:: python

    # yade -n -x script.py  (with the repository's src/ on sys.path)
    from bindercontact import bond_springs, bridge
    from bindercontact.dem import yade as bc_yade
    b = bridge(R1, R2, gap, volume=V)                     # h0, a, d of each bond
    s = bond_springs(E1, nu1, G2=G2, nu2=nu2, a=b.a, h0=b.h0, d=b.d)
    O.step()                                               # detect (interactionDetectionFactor > 1)
    bc_yade.bond_interactions(O, id1, id2, s.kn, s.ks)
    O.dt = 0.5 * bc_yade.critical_time_step(masses, id1, id2, s.kn, s.ks)

Conventions. A bond is YADE's ``CohFrictPhys`` (materials ``CohFrictMat``,
``Ip2_CohFrictMat_CohFrictMat_CohFrictPhys``, geometry ``ScGeom6D``, law
``Law2_ScGeom6D_CohFrictPhys_CohesionMoment`` without moment stiffness): its normal
force is ``kn (penetrationDepth - unp)`` and its shear force ``ks`` times the shear
displacement at the contact point, so ``kn`` and ``ks`` are the stiffnesses between
the centres that :func:`~bindercontact.bond_springs` returns. ``unp`` (the initial
penetration) is set to the penetration at bonding, negative across a gap, so the bond
carries no force in its initial state; the cohesion never breaks (adhesions of
:data:`NEVER` N). ``ScGeom6D``'s ``avoidGranularRatcheting=False`` makes ks the ratio
of shear force to the relative tangential displacement of the centres (the convention
of the paper's delta_x). SI units.
"""

from __future__ import annotations

import numpy as np

from bindercontact._checks import broadcast, nonnegative, positive

__all__ = ["NEVER", "bond_interactions", "critical_time_step"]

#: Normal and shear adhesion (N) of a bond that must never break.
NEVER = 1e300


def _pairs(id1, id2) -> tuple[np.ndarray, np.ndarray]:
    id1, id2 = (np.asarray(x) for x in (id1, id2))
    if id1.shape != id2.shape or id1.ndim != 1 or id1.dtype.kind not in "iu" or id2.dtype.kind not in "iu":
        raise ValueError(f"id1, id2 must be 1-d integer arrays of one length (allowed: body ids); got shapes "
                         f"{id1.shape}, {id2.shape} and kinds {id1.dtype.kind!r}, {id2.dtype.kind!r}")
    return id1, id2


def bond_interactions(omega, id1, id2, kn, ks) -> int:
    """Set each detected interaction (id1[k], id2[k]) of ``omega.interactions`` as a never-breaking bond.

    ``omega``: YADE's Omega, ``O`` in a YADE script.

    ``kn``, ``ks`` (N/m, broadcast to the pairs): the springs between the centres.
    Sets ``phys.kn``, ``phys.ks``, ``phys.unp = geom.penetrationDepth`` (no force in the
    initial state), ``phys.cohesionBroken = False`` and ``phys.normalAdhesion =
    phys.shearAdhesion =`` :data:`NEVER`. Every pair must be a real interaction already
    (detected on a first step with an enlarged detection range); otherwise ValueError
    names the first missing pair and its index. Returns the number of bonds set.
    """
    id1, id2 = _pairs(id1, id2)
    kn, ks = (np.broadcast_to(x, id1.shape) for x in broadcast(kn=positive("kn", kn), ks=positive("ks", ks)))
    interactions = []
    for k, (i, j) in enumerate(zip(id1.tolist(), id2.tolist())):
        try:
            inter = omega.interactions[i, j]
        except IndexError:
            inter = None
        if inter is None or not inter.isReal:
            raise ValueError(f"pair (id1, id2)=({i}, {j}) at index {k} is not a detected interaction (allowed: "
                             "pairs YADE has detected; enlarge interactionDetectionFactor and aabbEnlargeFactor to "
                             "the largest gap and run one step first)")
        interactions.append(inter)
    for inter, kn_k, ks_k in zip(interactions, kn.tolist(), ks.tolist()):
        inter.phys.kn, inter.phys.ks = kn_k, ks_k
        inter.phys.unp = inter.geom.penetrationDepth
        inter.phys.cohesionBroken = False
        inter.phys.normalAdhesion = inter.phys.shearAdhesion = NEVER
    return len(interactions)


def critical_time_step(mass, id1, id2, kn, ks) -> float:
    r"""A lower bound on the critical time step of the bonded spheres (s), for leapfrog integration.

    Linearised, each sphere b has a translation x_b (mass m_b) and a rotation, taken
    as phi_b = R_b theta_b (mass 0.4 m_b, a solid sphere; the lever of the shear force is
    R_b, gaps small against R). A bond (kn, ks; unit normal n) stores
    kn (n.(x_c - x_b))^2/2 + ks |P (x_c - x_b) + n x (phi_b + phi_c)|^2/2. The
    block Gershgorin theorem on M^{-1} K (block norms: max(kn, ks) between translations,
    ks between any translation or rotation and a rotation) bounds its largest eigenvalue,

    .. math:: \omega_\max^2 \le \max_b \max\Big(\frac{\sum_c 2\max(k_n, k_s) + 2 k_s}{m_b},
              \ \frac{\sum_c 4 k_s}{0.4\,m_b}\Big),

    the sums over the bonds of b, so the step dt < 2/omega_max is stable:
    :math:`dt_c = 2/\omega_\max` is returned (exact for two free spheres joined by a
    normal spring: sqrt(2 m/kn) at equal masses). Multiply by a safety factor below 1.
    ``mass`` (kg) per body id, ``id1``, ``id2`` the bonded pairs, ``kn > 0``, ``ks >= 0`` (N/m).
    """
    mass = positive("mass", mass)
    id1, id2 = _pairs(id1, id2)
    kn, ks = (np.broadcast_to(x, id1.shape) for x in broadcast(kn=positive("kn", kn), ks=nonnegative("ks", ks)))
    out_of_range = (id1 < 0) | (id1 >= mass.size) | (id2 < 0) | (id2 >= mass.size)
    if out_of_range.any():
        k = int(np.flatnonzero(out_of_range)[0])
        raise ValueError(f"pair (id1, id2)=({int(id1[k])}, {int(id2[k])}) at index {k} is out of range "
                         f"(allowed: ids in [0, {mass.size - 1}], one mass per body)")
    translation = np.zeros(mass.size)
    rotation = np.zeros(mass.size)
    for ids in (id1, id2):
        np.add.at(translation, ids, 2.0 * np.maximum(kn, ks) + 2.0 * ks)
        np.add.at(rotation, ids, 4.0 * ks)
    omega2 = np.max(np.maximum(translation / mass, rotation / (0.4 * mass)))
    return float(2.0 / np.sqrt(omega2))
