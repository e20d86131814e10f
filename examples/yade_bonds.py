"""Bond spheres with the contact law in YADE, pull and shear them, and check force over displacement.

    yade -n -x examples/yade_bonds.py

Three pairs of spheres (radii 2 mm with 2, 4 and 8 mm), each at a surface gap of 40 um
bridged by 6e-12 m^3 of asphalt mastic (G2 = 0.5 GPa, nu2 = 0.4) on aggregate (E1 =
60 GPa, nu1 = 0.2). The bridges' geometry is bindercontact.bridge, the springs
bindercontact.bond_springs (rtol = 1 %, the tabulated edge-aware law), set on the
interactions YADE detects by bindercontact.dem.yade.bond_interactions. The second sphere of
each pair is moved by U from rest, along the line of centres (tension) and across it
(shear); the bond's force over the displacement must equal kn and ks (relative 1e-6:
the shear adds the bond's second-order stretch kn (sqrt(L^2 + U^2) - L), 1e-8 of the
force here). Runs in YADE's own Python (the repository's src/ is put on sys.path); exits
with status 1 if a check fails. SI units.
"""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), os.pardir, "src"))

import numpy as np  # noqa: E402
from yade import O, utils  # noqa: E402
from yade._minieigenHP import Vector3  # noqa: E402
from yade.wrapper import (  # noqa: E402
    Bo1_Sphere_Aabb,
    CohFrictMat,
    ForceResetter,
    Ig2_Sphere_Sphere_ScGeom6D,
    InsertionSortCollider,
    InteractionLoop,
    Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
    Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
    NewtonIntegrator,
)

from bindercontact import bond_springs, bridge  # noqa: E402
from bindercontact.dem import yade as bc_yade  # noqa: E402

R1, R2 = np.full(3, 2e-3), np.array([2e-3, 4e-3, 8e-3])  # m
GAP, VOLUME = 4e-5, 6e-12  # m, m^3
E1, NU1, G2, NU2 = 60e9, 0.2, 5e8, 0.4  # Pa
DENSITY = 2650.0  # kg/m^3
U, STEPS = 1e-7, 100  # m, steps of the imposed motion
SPACING = 0.05  # m between the pairs, so that only the bonded spheres interact


def bonded_scene(kn, ks):
    """The three pairs, their bonds set on the interactions detected on a first step; returns the pairs' ids.
    The time step is half the critical one of the free spheres (bindercontact.dem.yade.critical_time_step)."""
    O.reset()
    # cohesion so large that the law keeps the new contacts across their gap until bond_interactions sets them
    O.materials.append(CohFrictMat(young=1.0, poisson=0.3, frictionAngle=0.0, density=DENSITY, isCohesive=True,
                                   normalCohesion=bc_yade.NEVER, shearCohesion=bc_yade.NEVER, momentRotationLaw=False))
    id1, id2 = [], []
    for k, (r1, r2) in enumerate(zip(R1, R2)):
        z = k * SPACING
        id1.append(O.bodies.append(utils.sphere((0, 0, z), r1)))
        id2.append(O.bodies.append(utils.sphere((r1 + r2 + GAP, 0, z), r2)))
    factor = 1.0 + 2.0 * GAP / float(np.min(R1 + R2))  # detection out to the gap
    ig2 = Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=factor, avoidGranularRatcheting=False)
    bo1 = Bo1_Sphere_Aabb(aabbEnlargeFactor=factor)
    ip2 = Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionOnNewContacts=True)
    O.engines = [ForceResetter(), InsertionSortCollider([bo1]),
                 InteractionLoop([ig2], [ip2], [Law2_ScGeom6D_CohFrictPhys_CohesionMoment()]),
                 NewtonIntegrator(damping=0.0)]
    O.dt = 1e-300  # the first step only detects the bonds (YADE's collider skips pairs of fixed bodies)
    O.step()
    for body in O.bodies:
        body.dynamic = False  # from now on each sphere moves only as imposed
    id1, id2 = np.array(id1), np.array(id2)
    bc_yade.bond_interactions(O, id1, id2, kn, ks)
    ig2.interactionDetectionFactor = bo1.aabbEnlargeFactor = 1.0
    ip2.setCohesionOnNewContacts = False
    mass = np.array([b.state.mass for b in O.bodies])
    O.dt = 0.5 * bc_yade.critical_time_step(mass, id1, id2, kn, ks)
    return id1, id2


def move(kn, ks, direction):
    """From the bonded scene at rest, move each pair's second sphere by U along ``direction``; per pair
    (displacement, normal force, shear force) of the second sphere."""
    id1, id2 = bonded_scene(kn, ks)
    pairs = []
    for b in id2:
        O.bodies[int(b)].state.vel = Vector3(*direction) * (U / (STEPS * O.dt))
    O.run(STEPS, True)
    for b in id2:
        O.bodies[int(b)].state.vel = Vector3.Zero
    O.step()
    for k, (i, j) in enumerate(zip(id1, id2)):
        start = R1[k] + R2[k] + GAP
        pos = O.bodies[int(j)].state.pos
        inter = O.interactions[int(i), int(j)]
        pairs.append((np.array([pos[0] - start, pos[1], pos[2] - k * SPACING]), np.array(inter.phys.normalForce),
                      np.array(inter.phys.shearForce)))
    return pairs


def main():
    b = bridge(R1, R2, GAP, volume=VOLUME)
    springs = bond_springs(E1, NU1, G2=G2, nu2=NU2, a=b.a, h0=b.h0, d=b.d)
    kn, ks = springs.kn, springs.ks
    failures, worst = 0, 0.0
    tension = move(kn, ks, (1, 0, 0))
    shear = move(kn, ks, (0, 1, 0))
    print(f"{'R2 (m)':>8} {'a (m)':>10} {'h0/a':>6} {'d':>6} {'kn (N/m)':>11} {'F/u':>11} {'ks (N/m)':>11} "
          f"{'F/u':>11}  models")
    for k in range(len(kn)):
        (u_t, fn, _), (u_s, _, fs) = tension[k], shear[k]
        kn_yade, ks_yade = -fn[0] / u_t[0], -fs[1] / u_s[1]
        deviation = max(abs(kn_yade / kn[k] - 1), abs(ks_yade / ks[k] - 1))
        ok = deviation <= 1e-6
        failures, worst = failures + (not ok), max(worst, deviation)
        print(f"{R2[k]:8.1e} {b.a[k]:10.3e} {b.h0[k] / b.a[k]:6.3f} {b.d[k]:6.3f} {kn[k]:11.5e} {kn_yade:11.5e} "
              f"{ks[k]:11.5e} {ks_yade:11.5e}  {springs.kn_model[k]}, {springs.ks_model[k]}"
              f"{'' if ok else '  FAILED'}")
    print(f"bound on kn, ks against full elasticity: {np.max(springs.kn_error):.2%}, {np.max(springs.ks_error):.2%}")
    print(f"largest |(F/u)/k - 1| = {worst:.1e} (allowed 1e-6): "
          + ("force over displacement equals kn and ks" if not failures else f"{failures} bond(s) FAILED"))
    sys.exit(1 if failures else 0)


main()
