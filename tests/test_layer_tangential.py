"""The edge-aware tangential layer model: its mode-1 half-space, its limits, convergence and FEM."""

import numpy as np
import pytest

from bindercontact.fem import normal as fem
from bindercontact.fem import tangential as ft
from bindercontact.layer import normal as layer
from bindercontact.layer import tangential as layer_tangential
from bindercontact.layer.energy import banded_to_dense
from bindercontact.layer.tangential_energy import rotation_mode, tangential_layer_parts
from bindercontact.layer.tangential_halfspace import (
    disc_compliance,
    pairing,
    tangential_compliance_matrix,
    tangential_halfspace_parts,
)

RES = layer._resolution({})


# ------------------------------------------------------------ half-space ------
@pytest.mark.parametrize("nu", [0.0, 0.2, 0.45])
def test_halfspace_gives_mindlins_punch(nu):
    # frictionless rigid punch: A = 1, B = 0 prescribed, no normal traction -> (2 - nu)/(8 G a)
    M, t, _ = pairing(RES)
    n = 2 * ((t.size + 2) // 3) - 1
    G = tangential_compliance_matrix(1.0, nu, tangential_halfspace_parts(*RES))[:n, :n]
    c = (M @ t)[:n]
    assert 1.0 / (c @ np.linalg.solve(G, c)) == pytest.approx((2.0 - nu) / 8.0, rel=1e-5)


def test_halfspace_gives_the_bonded_disc():
    # nu = 0.2, units G a: stiffness 4.5429 tilt prevented, 4.4534 free to tilt (independent
    # mode-1 solution), the moment that prevents the tilt ln(3 - 4 nu)/(2 pi) T a
    C = disc_compliance(0.2)
    assert C[0, 1] == pytest.approx(C[1, 0], rel=1e-6)
    assert 1.0 / C[0, 0] == pytest.approx(4.4534, abs=2e-4)
    assert 1.0 / (C[0, 0] - C[0, 1] ** 2 / C[1, 1]) == pytest.approx(4.5429, abs=2e-4)
    assert -C[0, 1] / C[1, 1] == pytest.approx(np.log(3.0 - 0.8) / (2.0 * np.pi), rel=1e-5)


@pytest.mark.slow
@pytest.mark.parametrize("nu", [0.0, 0.45])
def test_halfspace_disc_matches_the_fem_disc(nu):
    # entrywise within 1e-4 of C11 (the FEM's error is ~2e-5 of it; C12 is small at nu = 0.45,
    # where the kernels meet ln(3 - 4 nu)/(2 pi) to 3e-6 and the FEM's C12 to 8e-4 of itself)
    C, C_fem = disc_compliance(nu), ft.solve_disc(nu)
    assert np.abs(C - C_fem).max() <= 1e-4 * C_fem[0, 0]
    assert -C[0, 1] / C[1, 1] == pytest.approx(np.log(3.0 - 4.0 * nu) / (2.0 * np.pi), rel=1e-5)


# ------------------------------------------------------------ kinematics ------
@pytest.mark.parametrize("d", [0.0, 0.6])
def test_rigid_rotation_of_the_joint_has_zero_energy(d):
    parts = tangential_layer_parts(0.1, d, 3, 1, RES)
    n = rotation_mode(parts, 0.1, d, RES)
    for S in (parts.binder + (parts.lens or ())):
        K = banded_to_dense(S)
        assert np.abs(K @ n).max() < 1e-12 * np.abs(K).max()


# ------------------------------------------------------------ limits ----------
@pytest.mark.parametrize("nu1", [0.0, 0.2, 0.4])
def test_stiff_binder_gives_the_free_to_tilt_disc_loaded_at_the_edge_height(nu1):
    h0 = 0.25
    C = disc_compliance(nu1)
    limit = C[0, 0] - 2.0 * h0 * C[0, 1] + h0**2 * C[1, 1]
    assert layer_tangential.tangential_compliance(1.0, nu1, 1e7, 0.3, h0=h0, d=0.0, a=1.0) == pytest.approx(limit,
                                                                                                            rel=1e-5)


def test_rigid_particle_is_the_binder_alone_as_in_fem():
    args = (np.inf, 0.2, 1.0, 0.3)
    joint = dict(h0=0.1, d=0.0, a=1.0)
    C = layer_tangential.tangential_compliance(*args, **joint)
    assert C == pytest.approx(float(fem.tangential_compliance(*args, **joint)), rel=3e-4)
    assert C > 0.1 / np.pi  # the free edge softens the simple-shear bed h0/(pi G2 a^2)


# ------------------------------------------------------------ convergence -----
@pytest.mark.parametrize("args", [(1.0, 0.2, 1.0, 0.45, 0.25, 0.5, 1.0), (0.05, 0.3, 1.0, 0.2, 0.05, 0.0, 1.0)])
def test_compliance_rises_with_modes_and_converges(args):
    args, joint = args[:-3], dict(zip(("h0", "d", "a"), args[-3:]))
    C = [float(layer_tangential.tangential_compliance(*args, **joint, modes=m)) for m in (1, 2, 4, 6, 8)]
    assert np.all(np.diff(C) > 0)
    steps = np.abs(np.diff(C))
    assert np.all(steps[1:] < steps[:-1])
    _, est = layer_tangential.tangential_compliance_with_error(*args, **joint)
    assert est > (C[-1] - C[2]) / C[2]


@pytest.mark.parametrize("resolution", [{"levels": 10}, {"order": 5}, {"quad": 9}, {"coarse": 3}])
def test_resolution_error_is_below_1e_5(resolution):
    args = (1.0, 0.2, 1.0, 0.45)
    joint = dict(h0=0.25, d=0.5, a=1.0)
    base = layer_tangential.tangential_compliance(*args, **joint)
    assert layer_tangential.tangential_compliance(*args, **joint, **resolution) == pytest.approx(base, rel=1e-5)


def test_units_scale_with_a_and_g2_and_inputs_broadcast():
    C = layer_tangential.tangential_compliance([2.0, 4.0], 0.2, [1.0, 2.0], 0.3, h0=[0.1, 0.2], d=0.3, a=[1.0, 2.0])
    assert C[1] == pytest.approx(C[0] / 4.0, rel=1e-12)


@pytest.mark.parametrize("bad", [0.0, -1.0, np.nan, "x"])
def test_particle_modulus_is_checked(bad):
    with pytest.raises(ValueError, match="G1"):
        layer_tangential.tangential_compliance(bad, 0.2, 1.0, 0.3, h0=0.1, d=0.0, a=1.0)


# ------------------------------------------------------------ FEM -------------
@pytest.mark.slow
@pytest.mark.parametrize("args", [(1.0, 0.2, 1.0, 0.3, 0.1, 0.5, 1.0), (10.0, 0.3, 1.0, 0.45, 0.25, 0.0, 1.0),
                                  (0.01, 0.3, 1.0, 0.45, 0.25, 0.9, 1.0), (100.0, 0.0, 1.0, 0.0, 0.25, 0.9, 1.0),
                                  (1.0, 0.2, 1.0, 0.45, 0.25, 0.9, 1.0)])
def test_within_its_band_and_0p3_percent_of_fem(args):
    args, joint = args[:-3], dict(zip(("h0", "d", "a"), args[-3:]))
    C_fem, fem_err = fem.tangential_compliance_with_error(*args, **joint)
    C, est = layer_tangential.tangential_compliance_with_error(*args, **joint)
    assert abs(C / C_fem - 1.0) <= min(est + fem_err, 0.003)
