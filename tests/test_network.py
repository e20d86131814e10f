r"""The relaxed stiffness of a bonded periodic packing (bindercontact.dem.network).

References, each independent of the solver:

* a simple cubic lattice (spacing L, one sphere a cell, bonds to the six neighbours):
  every sphere is a centre of inversion and the x-, y- and z-bonds exert equal and
  opposite torques, so the affine field with no rotation is the equilibrium and the
  Voigt sum is exact: D11 = kn/L, D12 = 0, D44 = ks/(2 L) (a shear gamma_xy stretches
  the x-bonds' shear springs by L gamma/2 and likewise the y-bonds);
* a jittered lattice with random radii (no symmetry): the relaxed state is checked
  against the bonds' energy written out here (its gradient by central differences,
  exact for a quadratic energy; perturbations; the affine energy), and against the
  solver's sparse direct solve;
* YADE: its dynamic relaxation of the same network (skipped where YADE is missing).

Tolerances: the solves run to tol = 1e-12 on |K q + G e|/|G e|, so the solution's
relative error is below the block-Jacobi-preconditioned condition number (5 for the
jittered network) times that; the sparse direct solve's rounding is bounded by the
double precision times the condition number of K itself (3.5e6 there: translations
against rotations of lever arm R), about 1e-9, the tolerance TOL of every result that
depends linearly on a solve.
"""

import itertools

import numpy as np
import pytest

from bindercontact.dem.network import effective_stiffness
from bindercontact.replication.stages.dem import moduli, run_scene, yade_executable

RTOL = 1e-12  # the solves' tolerance
TOL = 1e-9  # eps times the condition number of K: what depends linearly on a solve


def simple_cubic(cells=3, L=2.1e-3, R=1e-3):
    """Positions, cell side, bonds (i, j) of a simple cubic lattice with periodic wrap."""
    idx = np.array(list(itertools.product(range(cells), repeat=3)))
    pos = idx * L
    number = {tuple(v): k for k, v in enumerate(idx)}
    i, j = [], []
    for k, v in enumerate(idx):
        for axis in range(3):
            w = v.copy()
            w[axis] = (w[axis] + 1) % cells
            i.append(k)
            j.append(number[tuple(w)])
    return pos, np.full(len(pos), R), cells * L, np.array(i), np.array(j)


def jittered(cells=3, L=2.1e-3, seed=2, jitter=0.15, radii=(0.35, 0.5)):
    """A jittered simple cubic lattice, random radii, bonds to the 6 faces' and the 12
    edges' neighbours, random stiffness: a disordered network with no symmetry."""
    rng = np.random.default_rng(seed)
    idx = np.array(list(itertools.product(range(cells), repeat=3)))
    pos = (idx + jitter * rng.uniform(-1, 1, idx.shape)) * L
    number = {tuple(v): k for k, v in enumerate(idx)}
    steps = [s for s in itertools.product((-1, 0, 1), repeat=3) if 0 < np.abs(s).sum() <= 2 and s > (0, 0, 0)]
    i, j = [], []
    for k, v in enumerate(idx):
        for s in steps:
            i.append(k)
            j.append(number[tuple((v + s) % cells)])
    nb = len(i)
    radius = L * rng.uniform(*radii, len(pos))
    return (pos, radius, cells * L, np.array(i), np.array(j), rng.uniform(1e6, 3e6, nb), rng.uniform(3e5, 1.5e6, nb))


def energy(pos, radius, cell, i, j, kn, ks, E, u, omega):
    """The bonds' energy, written out: 1/2 sum (kn dn^2 + ks |dt|^2) with the relative
    displacement at the contact point (lever arms R - delta/2)."""
    branch = pos[j] - pos[i]
    branch -= cell * np.round(branch / cell)
    length = np.linalg.norm(branch, axis=1)
    n = branch / length[:, None]
    delta = radius[i] + radius[j] - length
    arm_i, arm_j = radius[i] - delta / 2, radius[j] - delta / 2
    rel = branch @ E.T + u[j] - u[i] - np.cross(arm_i[:, None] * omega[i] + arm_j[:, None] * omega[j], n)
    dn = np.sum(rel * n, axis=1)
    dt = rel - dn[:, None] * n
    return 0.5 * np.sum(kn * dn**2 + ks * np.sum(dt**2, axis=1))


def voigt_tensor(e):
    """Symmetric strain tensor of a Voigt vector with engineering shear."""
    return np.array([[e[0], e[5] / 2, e[4] / 2], [e[5] / 2, e[1], e[3] / 2], [e[4] / 2, e[3] / 2, e[2]]])


def test_simple_cubic_normal_springs():
    pos, radius, cell, i, j = simple_cubic()
    kn = 2e6
    r = effective_stiffness(pos, radius, cell, i, j, kn, 0.0, tol=RTOL)
    L = cell / 3
    D = r.stiffness
    assert np.allclose(np.diag(D)[:3], kn / L, rtol=TOL)
    assert np.allclose(D[:3, :3][~np.eye(3, dtype=bool)], 0.0, atol=TOL * kn / L)
    # no shear spring: the shear moduli are zero (planes slide freely), and reported so
    assert np.allclose(D[3:, :], 0.0, atol=TOL * kn / L)
    assert np.allclose(D[:, 3:], 0.0, atol=TOL * kn / L)
    assert r.rattlers == 0
    assert r.null_dofs == 3 * len(pos)  # the spheres' rotations: nothing resists them
    assert np.allclose(r.fluctuation, 0.0, atol=TOL * L)


def test_simple_cubic_with_shear_springs():
    pos, radius, cell, i, j = simple_cubic()
    kn, ks = 2e6, 7e5
    r = effective_stiffness(pos, radius, cell, i, j, kn, ks, tol=RTOL)
    L = cell / 3
    expected = np.zeros((6, 6))
    expected[:3, :3] = np.eye(3) * kn / L
    expected[3:, 3:] = np.eye(3) * ks / (2 * L)
    assert np.allclose(r.stiffness, expected, rtol=0, atol=TOL * kn / L)
    assert np.allclose(r.stiffness, r.affine_stiffness, rtol=0, atol=TOL * kn / L)  # relaxed = affine
    assert np.allclose(r.fluctuation, 0.0, atol=TOL * L)
    assert np.allclose(r.rotation, 0.0, atol=TOL)


@pytest.fixture(scope="module")
def network():
    pos, radius, cell, i, j, kn, ks = jittered()
    return (pos, radius, cell, i, j, kn, ks), effective_stiffness(pos, radius, cell, i, j, kn, ks, tol=RTOL)


def test_relaxed_below_affine(network):
    _, r = network
    D, A = r.stiffness, r.affine_stiffness
    assert r.rattlers == 0 and r.null_dofs == 0
    assert np.all(r.residual <= RTOL)
    assert np.all(np.diag(D) < np.diag(A) * (1 - 1e-3))  # strictly below: the network relaxes
    assert np.all(np.linalg.eigvalsh(A - D) > -TOL * np.abs(A).max())  # A - D positive semidefinite


def test_stiffness_symmetric_positive(network):
    _, r = network
    D = r.stiffness
    scale = np.abs(D).max()
    assert np.allclose(D, D.T, rtol=0, atol=TOL * scale)
    assert np.all(np.linalg.eigvalsh(0.5 * (D + D.T)) > 0)
    assert np.all(r.stress_asymmetry < TOL)  # the moment balance of every sphere


def test_relaxed_state_is_energy_minimum(network):
    (pos, radius, cell, i, j, kn, ks), r = network
    rng = np.random.default_rng(5)
    for alpha in range(6):
        E = voigt_tensor(np.eye(6)[alpha])
        u, om = r.fluctuation[alpha], r.rotation[alpha]
        W = energy(pos, radius, cell, i, j, kn, ks, E, u, om)
        assert W == pytest.approx(0.5 * r.volume * r.stiffness[alpha, alpha], rel=TOL)
        W_affine = energy(pos, radius, cell, i, j, kn, ks, E, 0 * u, 0 * om)
        assert W_affine == pytest.approx(0.5 * r.volume * r.affine_stiffness[alpha, alpha], rel=TOL)
        assert W < W_affine
        # gradient by central differences (exact for a quadratic energy), against the
        # force scale of the affine state
        h_u, h_w = 1e-3 * cell, 1e-3
        grad, grad_affine = [], []
        for which, h in ((0, h_u), (1, h_w)):
            for k in range(len(pos)):
                for c in range(3):
                    for state, out in (((u, om), grad), ((0 * u, 0 * om), grad_affine)):
                        plus, minus = [s.copy() for s in state], [s.copy() for s in state]
                        plus[which][k, c] += h
                        minus[which][k, c] -= h
                        out.append((energy(pos, radius, cell, i, j, kn, ks, E, *plus)
                                    - energy(pos, radius, cell, i, j, kn, ks, E, *minus)) / (2 * h)
                                   * (1.0 if which == 0 else 1.0 / cell))
        assert np.linalg.norm(grad) <= 1e3 * RTOL * np.linalg.norm(grad_affine)
        for _ in range(5):  # any perturbation raises the energy
            du = 1e-3 * cell * rng.standard_normal(u.shape)
            dw = 1e-3 * rng.standard_normal(om.shape)
            assert energy(pos, radius, cell, i, j, kn, ks, E, u + du, om + dw) > W


def test_direct_solve_agrees(network):
    args, r = network
    d = effective_stiffness(*args, method="direct")
    assert np.allclose(r.stiffness, d.stiffness, rtol=0, atol=TOL * np.abs(d.stiffness).max())
    L = args[2]
    assert np.allclose(r.fluctuation, d.fluctuation, rtol=0, atol=TOL * L)
    assert np.allclose(r.rotation, d.rotation, rtol=0, atol=TOL)
    assert np.all(d.iterations == 0) and np.all(d.residual < RTOL)


def test_relabelling_invariance(network):
    (pos, radius, cell, i, j, kn, ks), r = network
    rng = np.random.default_rng(11)
    perm = rng.permutation(len(pos))  # new label of old sphere k: inverse[k]
    inverse = np.argsort(perm)
    order = rng.permutation(len(i))
    # bonds reordered and half of them reversed (i <-> j)
    flip = rng.random(len(i)) < 0.5
    a, b = np.where(flip, j, i)[order], np.where(flip, i, j)[order]
    s = effective_stiffness(pos[perm], radius[perm], cell, inverse[a], inverse[b], kn[order], ks[order], tol=RTOL)
    assert np.allclose(s.stiffness, r.stiffness, rtol=0, atol=TOL * np.abs(r.stiffness).max())
    assert np.allclose(s.fluctuation, r.fluctuation[:, perm], rtol=0, atol=TOL * cell)
    assert np.allclose(s.rotation, r.rotation[:, perm], rtol=0, atol=TOL)


def test_cell_period_translation_invariance(network):
    (pos, radius, cell, i, j, kn, ks), r = network
    shifted = pos.copy()
    shifted[::2] += cell * np.array([1, -2, 0])  # some spheres moved by cell periods
    shifted += 0.3 * cell  # and everything by an arbitrary offset
    s = effective_stiffness(shifted, radius, [cell] * 3, i, j, kn, ks, tol=RTOL)
    assert np.allclose(s.stiffness, r.stiffness, rtol=0, atol=TOL * np.abs(r.stiffness).max())
    assert np.allclose(s.fluctuation, r.fluctuation, rtol=0, atol=TOL * cell)


def test_rattlers_change_nothing(network):
    (pos, radius, cell, i, j, kn, ks), r = network
    n = len(pos)
    # one unbonded sphere and a bonded pair bonded to nothing else (a free cluster)
    extra = np.array([[0.5, 0.5, 0.5], [0.2, 0.7, 0.1], [0.2, 0.7, 0.1 + 0.3]]) * cell
    s = effective_stiffness(np.vstack([pos, extra]), np.concatenate([radius, [0.1 * cell] * 3]), cell,
                            np.append(i, n + 1), np.append(j, n + 2), np.append(kn, 1e6), np.append(ks, 1e6),
                            tol=RTOL)
    assert s.rattlers == 3
    assert list(np.flatnonzero(s.rattler)) == [n, n + 1, n + 2]
    assert np.allclose(s.stiffness, r.stiffness, rtol=0, atol=TOL * np.abs(r.stiffness).max())
    assert np.all(s.fluctuation[:, n:] == 0) and np.all(s.rotation[:, n:] == 0)
    assert np.allclose(s.fluctuation[:, :n], r.fluctuation, rtol=0, atol=TOL * cell)


def test_strain_argument_is_linear_combination(network):
    args, r = network
    e = np.array([1e-4, -2e-5, 3e-5, 1e-5, -4e-5, 2e-5])
    s = effective_stiffness(*args, strain=voigt_tensor(e), tol=RTOL)
    assert s.strain.shape == (1, 6)
    assert np.allclose(s.strain[0], e, rtol=1e-15)
    assert np.allclose(s.stress[0], r.stiffness @ e, rtol=TOL)
    assert np.allclose(s.fluctuation[0], np.einsum("a,anj->nj", e, r.fluctuation), rtol=0,
                       atol=TOL * np.abs(e).max() * args[2])


def test_rolling_and_twisting_springs_stiffen():
    pos, radius, cell, i, j, kn, ks = jittered()
    r = effective_stiffness(pos, radius, cell, i, j, kn, ks, tol=RTOL)
    k_rot = kn.mean() * radius.mean() ** 2  # N m/rad, comparable to the shear springs' rolling resistance
    s = effective_stiffness(pos, radius, cell, i, j, kn, ks, kr=k_rot, ktw=k_rot, tol=RTOL)
    # the extra springs constrain the relaxation: between the free relaxation and the affine bound
    assert np.all(np.linalg.eigvalsh(s.stiffness - r.stiffness) > -TOL * np.abs(r.stiffness).max())
    assert np.all(np.linalg.eigvalsh(s.affine_stiffness - s.stiffness) > -TOL * np.abs(r.stiffness).max())
    assert np.all(np.diag(s.stiffness) > np.diag(r.stiffness))
    assert np.allclose(s.affine_stiffness, r.affine_stiffness, rtol=1e-14)  # rotations are not affine


GOOD = dict(zip(("position", "radius", "cell", "id1", "id2", "kn", "ks"), simple_cubic()[:5] + (1e6, 1e5)))


@pytest.mark.parametrize(
    "change, fragments",
    [
        ({"id1": np.r_[GOOD["id1"][:-1], 27]}, ["id1=27", "[0, 26]"]),
        ({"id2": np.r_[-1, GOOD["id2"][1:]]}, ["id2=-1", "[0, 26]"]),
        ({"id2": GOOD["id1"]}, ["bond 0", "itself", "id1 != id2"]),
        ({"kn": -1.0}, ["kn=-1.0", "kn >= 0"]),
        ({"ks": np.r_[np.ones(80), -2.0]}, ["ks=-2.0", "ks >= 0"]),
        ({"ks": np.ones(5)}, ["ks", "(5,)", "(81,)"]),
        ({"cell": 0.0}, ["cell=0.0", "cell > 0"]),
        ({"cell": [1.0, -1.0, 1.0]}, ["cell=-1.0", "cell > 0"]),
        ({"cell": np.ones((3, 3))}, ["cell", "off-diagonal", "orthorhombic"]),
        ({"radius": np.ones(5)}, ["radius", "(5,)", "(27,)"]),
        ({"radius": np.r_[0.0, np.ones(26)]}, ["radius=0.0", "radius > 0"]),
        ({"id2": GOOD["id2"][:-1]}, ["id1", "(81,)", "id2", "(80,)"]),
        ({"id1": GOOD["id1"] * 1.0}, ["id1", "integers"]),
        ({"position": np.ones((27, 2))}, ["position", "(27, 2)", "(N, 3)"]),
        ({"id1": np.r_[GOOD["id1"], 0], "id2": np.r_[GOOD["id2"], 1]}, ["listed twice"]),
    ],
    ids=["id1-high", "id2-negative", "self-bond", "kn-negative", "ks-negative", "ks-length", "cell-zero",
         "cell-negative", "cell-sheared", "radius-length", "radius-zero", "ids-mismatched", "ids-float",
         "position-shape", "duplicate-bond"],
)
def test_bad_input(change, fragments):
    kwargs = GOOD | change
    with pytest.raises(ValueError) as err:
        effective_stiffness(kwargs.pop("position"), kwargs.pop("radius"), kwargs.pop("cell"), kwargs.pop("id1"),
                            kwargs.pop("id2"), kwargs.pop("kn"), kwargs.pop("ks"))
    for fragment in fragments:
        assert fragment in str(err.value)


@pytest.mark.parametrize("kwargs, fragments", [({"kr": -1.0}, ["kr=-1.0", "kr >= 0"]),
                                               ({"method": "lu"}, ["method='lu'", "'cg', 'direct'"]),
                                               ({"strain": np.ones(4)}, ["strain", "(4,)", "(6,)"])])
def test_bad_options(kwargs, fragments):
    with pytest.raises(ValueError) as err:
        effective_stiffness(*GOOD.values(), **kwargs)
    for fragment in fragments:
        assert fragment in str(err.value)


@pytest.mark.skipif(yade_executable() is None, reason="YADE is not installed (make yade installs it)")
def test_agrees_with_yade_relaxation():
    """YADE relaxes the same network dynamically (the pipeline's ``load`` scene) to an
    unbalanced force of 1e-8 at a strain of 1e-6: its normal block of D (from the three
    uniaxial strains) matches the static solve to first order in the strain (3 |eps| of
    the largest modulus, as for the FCC lattice in YADE, test_yade_lattice.py)."""
    # YADE's periodic collider needs every sphere's detection box below half the cell
    pos, radius, cell, i, j, kn, ks = jittered(cells=5, radii=(0.44, 0.5))
    strain = -1e-6
    branch = pos[j] - pos[i]
    branch -= cell * np.round(branch / cell)
    reach = np.max(np.linalg.norm(branch, axis=1) / (radius[i] + radius[j]))  # detection factor of every bond
    job = {"mode": "load", "cell": [cell] * 3, "pos": np.mod(pos, cell).tolist(), "radius": radius.tolist(),
           "i": i.tolist(), "j": j.tolist(), "kn": kn.tolist(), "ks": ks.tolist(),
           "detection_factor": 1.01 * reach, "strain": strain, "ramp_steps": 100,
           "check_interval": 100, "unbalanced": 1e-8, "max_steps": 200000, "damping": 0.7, "dt_safety": 0.5,
           "density": 2600.0}
    out = run_scene(job)
    assert out["bonds"] == len(i) and max(out["unbalanced"]) < 1e-8
    _, _, D_yade = moduli(out["stress"], out["strain"])
    D = effective_stiffness(pos, radius, cell, i, j, kn, ks, tol=RTOL).stiffness[:3, :3]
    assert np.allclose(D_yade, D, rtol=0, atol=3 * abs(strain) * np.abs(D).max())
