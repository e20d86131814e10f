"""bindercontact.dem.yade without YADE: the critical time step against the exact eigenvalues, the bonding loop."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bindercontact.dem import yade as bc_yade


def _stiffness_and_mass(mass, radius, pos, id1, id2, kn, ks):
    """K and M of the linearised spheres (the docstring of critical_time_step): per body 3 translations x
    and 3 rotations phi = R theta (mass 0.4 m); normal n.(x_c - x_b), shear P (x_c - x_b) + n x (phi_b + phi_c)."""
    n_b = mass.size
    K = np.zeros((6 * n_b, 6 * n_b))
    for b, c, k_n, k_s in zip(id1, id2, kn, ks):
        n = pos[c] - pos[b]
        n /= np.linalg.norm(n)
        cross = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
        P = np.eye(3) - np.outer(n, n)
        Bn, Bs = np.zeros((1, 6 * n_b)), np.zeros((3, 6 * n_b))
        Bn[0, 3 * b:3 * b + 3], Bn[0, 3 * c:3 * c + 3] = -n, n
        Bs[:, 3 * b:3 * b + 3], Bs[:, 3 * c:3 * c + 3] = -P, P
        for body in (b, c):
            Bs[:, 3 * n_b + 3 * body:3 * n_b + 3 * body + 3] += cross
        K += k_n * Bn.T @ Bn + k_s * Bs.T @ Bs
    M = np.concatenate([np.repeat(mass, 3), np.repeat(0.4 * mass, 3)])
    return K, M


def test_two_free_spheres_normal_spring_is_exact():
    """One normal spring between two free spheres of mass m: omega^2 = 2 kn/m, dt_c = sqrt(2 m/kn)."""
    m, kn = 3.0e-4, 4.0e7
    dt = bc_yade.critical_time_step(np.array([m, m]), np.array([0]), np.array([1]), kn, 0.0)
    assert dt == pytest.approx(np.sqrt(2 * m / kn), rel=1e-15)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(2, 7))
def test_bound_is_below_the_exact_critical_step(seed, n):
    """Random bonded spheres: 2/sqrt(max eigenvalue of M^-1 K) >= the returned step (eigenvalues to ~1e-12)."""
    rng = np.random.default_rng(seed)
    pos = rng.normal(size=(n, 3))
    radius = rng.uniform(1e-3, 4e-3, n)
    mass = 2500.0 * 4.0 / 3.0 * np.pi * radius**3
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n) if rng.random() < 0.6] or [(0, 1)]
    id1, id2 = (np.array(v) for v in zip(*pairs))
    kn = 10.0 ** rng.uniform(5, 8, len(pairs))
    ks = kn * rng.uniform(0.05, 2.0, len(pairs))
    K, M = _stiffness_and_mass(mass, radius, pos, id1, id2, kn, ks)
    Minv = 1.0 / np.sqrt(M)
    omega2 = np.linalg.eigvalsh(Minv[:, None] * K * Minv[None, :]).max()
    exact = 2.0 / np.sqrt(omega2)
    assert bc_yade.critical_time_step(mass, id1, id2, kn, ks) <= exact * (1 + 1e-12)


class _Phys:
    kn = ks = unp = normalAdhesion = shearAdhesion = 0.0
    cohesionBroken = True


class _Geom:
    def __init__(self, depth):
        self.penetrationDepth = depth


class _Interaction:
    def __init__(self, depth):
        self.isReal, self.phys, self.geom = True, _Phys(), _Geom(depth)


class _Container(dict):
    """YADE's InteractionContainer as bond_interactions uses it: [i, j], IndexError if absent."""

    def __getitem__(self, key):
        if key not in self:
            raise IndexError("No such interaction")
        return dict.__getitem__(self, key)


class _Omega:
    def __init__(self, pairs):
        self.interactions = _Container(pairs)


def test_bond_interactions_sets_springs_unp_and_cohesion():
    pairs = {(0, 1): _Interaction(-2e-5), (1, 2): _Interaction(1e-6)}
    omega = _Omega(pairs)
    assert bc_yade.bond_interactions(omega, np.array([0, 1]), np.array([1, 2]), np.array([1e7, 2e7]), 5e6) == 2
    assert [p.phys.kn for p in pairs.values()] == [1e7, 2e7] and all(p.phys.ks == 5e6 for p in pairs.values())
    assert [p.phys.unp for p in pairs.values()] == [-2e-5, 1e-6]
    assert all(not p.phys.cohesionBroken and p.phys.normalAdhesion == bc_yade.NEVER for p in pairs.values())


def test_a_missing_pair_is_named_and_nothing_is_set():
    pairs = {}
    with pytest.raises(ValueError, match=r"\(id1, id2\)=\(0, 1\) at index 0 is not a detected interaction"):
        bc_yade.bond_interactions(_Omega(pairs), np.array([0]), np.array([1]), 1e7, 1e6)
    first = _Interaction(0.0)
    with pytest.raises(ValueError, match="at index 1"):
        bc_yade.bond_interactions(_Omega({(0, 1): first}), np.array([0, 2]), np.array([1, 3]), 1e7, 1e6)
    assert first.phys.kn == 0.0  # checked before any bond is set


def test_importing_the_module_imports_no_yade():
    import subprocess
    import sys

    code = "import sys, bindercontact.dem.yade; print(any(m.split('.')[0] == 'yade' for m in sys.modules))"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip() \
        == "False"
