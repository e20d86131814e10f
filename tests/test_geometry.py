"""The two-sphere bridge (bindercontact.geometry): volume by independent quadrature, symmetry, limits."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from bindercontact.geometry import bridge, bridge_volume, equivalent_radius
from bindercontact.reduced import spheres


def _volume_by_quadrature(R1, R2, gap, a):
    """Binder between the two spheres' near-axis surfaces, z1(r) = r^2/(2 R1), z2(r) = gap + ... out to a:
    the integral of 2 pi r (gap + r^2/(2 R1) + r^2/(2 R2)) dr, each surface taken separately."""
    def thickness(r):
        return gap + r * r / (2 * R1) + r * r / (2 * R2)
    return quad(lambda r: 2 * np.pi * r * thickness(r), 0.0, a, epsabs=0, epsrel=1e-13)[0]


@settings(max_examples=100, deadline=None)
@given(R1=st.floats(1e-3, 8e-3), R2=st.floats(1e-3, 8e-3), gap_rel=st.floats(0.0, 0.05),
       v_rel=st.floats(1e-6, 1e-3))
def test_the_bridge_holds_its_volume(R1, R2, gap_rel, v_rel):
    """a from V: the bridge of that a holds V (quadrature to 1e-13; the root's rounding ~1e-15)."""
    gap, V = gap_rel * R1, v_rel * R1**3
    b = bridge(R1, R2, gap, volume=V)
    assert not b.capped
    assert _volume_by_quadrature(R1, R2, gap, float(b.a)) == pytest.approx(V, rel=1e-11)
    assert float(b.volume) == pytest.approx(V, rel=1e-12)


@settings(max_examples=50, deadline=None)
@given(R1=st.floats(1e-3, 8e-3), R2=st.floats(1e-3, 8e-3), gap_rel=st.floats(1e-4, 0.05), a_rel=st.floats(0.01, 0.5))
def test_the_profile_is_the_pairs_half_gap(R1, R2, gap_rel, a_rel):
    """h0 (1 + d r^2/a^2) is half the near-axis gap at every r; wetting out to a gives (G3)'s volume."""
    gap, a = gap_rel * R1, a_rel * min(R1, R2)
    b = bridge(R1, R2, gap, a=a)
    r = np.linspace(0, a, 7)
    half = (gap + r**2 / (2 * R1) + r**2 / (2 * R2)) / 2
    np.testing.assert_allclose(b.h0 * (1 + b.d * r**2 / a**2), half, rtol=1e-14)
    assert float(b.volume) == pytest.approx(_volume_by_quadrature(R1, R2, gap, a), rel=1e-11)
    assert float(bridge_volume(R1, R2, gap, a)) == pytest.approx(float(b.volume), rel=1e-15)


def test_equal_spheres_are_the_symmetric_case():
    b = bridge(3e-3, 3e-3, 1e-5, volume=1e-10)
    assert float(b.R) == pytest.approx(3e-3, rel=1e-15) and float(b.h0) == 5e-6
    assert float(b.d) == pytest.approx(float(b.a) ** 2 / (2 * 3e-3 * 5e-6), rel=1e-14)  # d = a^2/(2 R h0)
    swapped = bridge(2e-3, 5e-3, 1e-5, volume=1e-10)
    same = bridge(5e-3, 2e-3, 1e-5, volume=1e-10)
    assert float(swapped.a) == pytest.approx(float(same.a), rel=1e-15)


def test_touching_spheres_have_infinite_d_and_the_lens_volume():
    """g = 0: h0 = 0, d = inf, V = pi a^4/(4 R*) (G3); the sphere-gap form takes R_eq, h0 = 0."""
    R1, R2, V = 2e-3, 6e-3, 1e-11
    b = bridge(R1, R2, 0.0, volume=V)
    R_star = R1 * R2 / (R1 + R2)
    assert float(b.h0) == 0.0 and np.isinf(b.d)
    assert float(b.a) == pytest.approx((4 * R_star * V / np.pi) ** 0.25, rel=1e-14)
    assert float(b.R) == pytest.approx(float(equivalent_radius(R1, R2)), rel=0)
    h = spheres.half_gap(np.array([0.0, float(b.a)]), float(b.R), 0.0, "parabolic")
    assert h[1] == pytest.approx(float(b.a) ** 2 / (4 * R_star), rel=1e-14)  # the same near-axis half-gap


def test_d_max_caps_the_radius():
    b = bridge(np.array([1.0, 1.3]), np.array([0.8, 1.0]), np.array([0.1, 0.02]), volume=np.array([1e-3, 5e-3]),
               d_max=0.9)
    assert b.capped.tolist() == [False, True]
    assert float(b.d[1]) == pytest.approx(0.9, rel=1e-14) and float(b.volume[1]) < 5e-3
    assert float(b.volume[0]) == pytest.approx(1e-3, rel=1e-13)


def test_arrays_broadcast():
    b = bridge(np.full((2, 1), 2e-3), np.array([2e-3, 4e-3, 8e-3]), 1e-5, volume=1e-10)
    assert b.a.shape == b.d.shape == b.R.shape == (2, 3)
