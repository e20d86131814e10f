"""The DEM scenes, run by YADE's own interpreter: ``yade -n -x dem_scene.py job.json out.json``.

Not imported by the library (it needs YADE); ``stages.dem.yade_run`` writes the job file,
runs this script in a subprocess and reads the result. A job is a JSON object whose
``mode`` is one of

``pack``     a seeded random cloud of polydisperse spheres in a cubic periodic cell,
             compressed isotropically (frictionless, PeriIsoCompressor) to a dense
             state: returns the cell size, centres and radii;
``load``     the bonded packing: a bond at every listed pair, each with its own
             normal and tangential stiffness kn, ks; a small uniaxial strain imposed
             along each axis in turn (the other strains held at zero) through the
             periodic cell, ramped then held while the particles relax (local
             damping) to a small unbalanced force: returns the Love-Weber stress of
             each of the three states (the static solve of the same network,
             :func:`bindercontact.dem.network.effective_stiffness`, gives the same stiffness
             to first order in the strain);
``bond``     two spheres and one bond; the second sphere is moved in tension,
             compression and shear: returns the measured forces and displacements.

Conventions: SI units (m, N, Pa, s); YADE's stress is tensile-positive. A bond is a
CohFrictPhys with cohesion set so large that it never breaks, no rolling or twisting
stiffness, and its normal force zero in the initial state (``unp`` = the initial
penetration depth, negative across a gap). Shear is measured at the contact point
with the ratcheting correction off, so that ks is the ratio of shear force to
tangential relative displacement. All bonds are created on the first step (the
collider's detection range enlarged to the gap threshold, cohesion set on new
contacts), matched to the listed pairs, and the range and cohesion are then
reset, so no later contact can form with a default stiffness; the number of bonds
at the end is returned as a check.
"""

import json
import sys
import time

from yade import O, pack, utils
from yade._minieigenHP import Matrix3, Vector3
from yade.wrapper import (
    Bo1_Sphere_Aabb,
    CohFrictMat,
    ForceResetter,
    FrictMat,
    Ig2_Sphere_Sphere_ScGeom,
    Ig2_Sphere_Sphere_ScGeom6D,
    InsertionSortCollider,
    InteractionLoop,
    Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
    Ip2_FrictMat_FrictMat_FrictPhys,
    Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
    Law2_ScGeom_FrictPhys_CundallStrack,
    NewtonIntegrator,
    PeriIsoCompressor,
)

NEVER = 1e300  # cohesion (Pa) and adhesion (N) of a bond that must not break


def pack_scene(job):
    """A periodic packing: makeCloud, then isotropic compression to ``stress`` (Pa) until the
    unbalanced force is below ``unbalanced`` (PeriIsoCompressor's stopping rule)."""
    O.reset()
    O.periodic = True
    side = job["cloud_side"]
    O.cell.setBox(side, side, side)
    sp = pack.SpherePack()
    sp.makeCloud(Vector3(0, 0, 0), Vector3(side, side, side), -1, job["rel_fuzz"], job["n"], True,
                 job["cloud_porosity"], seed=job["seed"])
    O.materials.append(FrictMat(young=job["young"], poisson=0.3, frictionAngle=0.0, density=job["density"]))
    sp.toSimulation()
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                        [Law2_ScGeom_FrictPhys_CundallStrack()]),
        PeriIsoCompressor(charLen=2 * job["r_mean"], stresses=[-job["stress"]], maxUnbalanced=job["unbalanced"],
                          doneHook="O.pause()", globalUpdateInt=20, keepProportions=True),
        NewtonIntegrator(damping=0.6),
    ]
    O.dt = 0.5 * utils.PWaveTimeStep()
    t0 = time.perf_counter()
    O.run(job["max_steps"], True)
    bodies = list(O.bodies)
    return {"cell": [O.cell.hSize[i, i] for i in range(3)], "pos": [list(b.state.pos) for b in bodies],
            "radius": [b.shape.radius for b in bodies], "steps": O.iter, "seconds": time.perf_counter() - t0,
            "converged": O.iter < job["max_steps"]}


def _bonded_engines(factor):
    ig2 = Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=factor, avoidGranularRatcheting=False)
    bo1 = Bo1_Sphere_Aabb(aabbEnlargeFactor=factor)
    ip2 = Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionOnNewContacts=True)
    newton = NewtonIntegrator(damping=0.0)
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([bo1]),
        InteractionLoop([ig2], [ip2], [Law2_ScGeom6D_CohFrictPhys_CohesionMoment()]),
        newton,
    ]
    return ig2, bo1, ip2, newton


def _set_bond(i, kn, ks):
    i.phys.kn, i.phys.ks = kn, ks
    i.phys.unp = i.geom.penetrationDepth
    i.phys.cohesionBroken = False
    i.phys.normalAdhesion = i.phys.shearAdhesion = NEVER


def _bonded_scene(job):
    """Spheres and bonds of a ``load`` job; returns the time step and the bond count."""
    O.reset()
    O.periodic = True
    O.cell.setBox(*job["cell"])
    O.materials.append(CohFrictMat(young=1.0, poisson=0.3, frictionAngle=0.0, density=job["density"],
                                   isCohesive=True, normalCohesion=NEVER, shearCohesion=NEVER,
                                   momentRotationLaw=False))
    for p, r in zip(job["pos"], job["radius"]):
        O.bodies.append(utils.sphere(p, r))
    ig2, bo1, ip2, newton = _bonded_engines(job["detection_factor"])
    O.dt = 1e-300  # the first step only detects the bonds
    O.step()
    stiff = {(min(a, b), max(a, b)): (kn, ks) for a, b, kn, ks in zip(job["i"], job["j"], job["kn"], job["ks"])}
    found = set()
    for i in list(O.interactions):
        key = (min(i.id1, i.id2), max(i.id1, i.id2))
        if key in stiff:
            _set_bond(i, *stiff[key])
            found.add(key)
        else:
            O.interactions.erase(i.id1, i.id2)
    if len(found) != len(stiff):
        raise RuntimeError(f"{len(stiff) - len(found)} listed bonds were not detected")
    ig2.interactionDetectionFactor = bo1.aabbEnlargeFactor = 1.0
    ip2.setCohesionOnNewContacts = False
    k_sum = {}
    for a, b, kn, ks in zip(job["i"], job["j"], job["kn"], job["ks"]):
        for body in (a, b):
            k_sum[body] = k_sum.get(body, 0.0) + kn + ks
    # Translational and rotational stability (I = 0.4 m R^2, lever R): sqrt(0.4 m/K).
    O.dt = job["dt_safety"] * min((0.4 * O.bodies[b].state.mass / k) ** 0.5 for b, k in k_sum.items())
    newton.damping = job["damping"]
    return len(found)


def _stress():
    s = utils.getStress()
    return [[s[r, c] for c in range(3)] for r in range(3)]


def load_scene(job):
    """Three uniaxial-strain states (axis x, y, z) of the bonded packing, each relaxed."""
    out = {"stress": [], "strain": [], "steps": [], "seconds": [], "unbalanced": [], "bonds_end": []}
    for axis in range(3):
        n_bonds = _bonded_scene(job)
        t0 = time.perf_counter()
        rate = job["strain"] / (job["ramp_steps"] * O.dt)
        grad = Matrix3.Zero
        grad[axis, axis] = rate
        O.cell.velGrad = grad
        O.run(job["ramp_steps"], True)
        # Stopping the cell is enough: YADE removes the mean-field velocity (velGrad change
        # times position) itself. The velocities must not be zeroed here: the shear
        # increment of the next step is the relative velocity times dt, which carries the
        # last ramp step's motion to the shear springs (zeroing it left a spurious shear
        # preload of order 1/ramp_steps in every bond).
        O.cell.velGrad = Matrix3.Zero
        while True:
            O.run(job["check_interval"], True)
            unb = utils.unbalancedForce()
            if unb < job["unbalanced"] or O.iter >= job["max_steps"]:
                break
        out["stress"].append(_stress())
        out["strain"].append([[O.cell.trsf[r, c] - (r == c) for c in range(3)] for r in range(3)])
        out["steps"].append(O.iter)
        out["seconds"].append(time.perf_counter() - t0)
        out["unbalanced"].append(unb)
        out["bonds_end"].append(O.interactions.countReal())
    out["bonds"] = n_bonds
    out["dt"] = O.dt
    return out


def bond_scene(job):
    """Two spheres, one bond of stiffness kn, ks; sphere 2 moved by ``moves`` (each from rest)."""
    out = []
    for move in job["moves"]:
        O.reset()
        O.materials.append(CohFrictMat(young=1.0, poisson=0.3, frictionAngle=0.0, density=1.0, isCohesive=True,
                                       normalCohesion=NEVER, shearCohesion=NEVER, momentRotationLaw=False))
        r, gap = job["radius"], job["gap"]
        O.bodies.append([utils.sphere((0, 0, 0), r, fixed=True), utils.sphere((2 * r + gap, 0, 0), r, fixed=True)])
        _bonded_engines(1.0)
        O.dt = job["dt"]
        i = utils.createInteraction(0, 1)
        _set_bond(i, job["kn"], job["ks"])
        start = Vector3(O.bodies[1].state.pos)
        O.bodies[1].state.vel = Vector3(*move) / (job["steps"] * O.dt)
        O.run(job["steps"], True)
        O.bodies[1].state.vel = Vector3.Zero
        O.step()
        i = O.interactions[0, 1]
        out.append({"displacement": list(O.bodies[1].state.pos - start), "normal_force": list(i.phys.normalForce),
                    "shear_force": list(i.phys.shearForce), "force_on_2": list(O.forces.f(1))})
    return {"moves": out}


def main(argv):
    with open(argv[1], encoding="utf-8") as f:
        job = json.load(f)
    result = {"pack": pack_scene, "load": load_scene, "bond": bond_scene}[job["mode"]](job)
    with open(argv[2], "w", encoding="utf-8") as f:
        json.dump(result, f)


if __name__ == "__main__":
    main(sys.argv)
