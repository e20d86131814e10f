"""bond_springs, the library's face: the chooser's values at E1, nu1, G2, nu2, k = 1/(2C), no silent FEM."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bindercontact
from bindercontact import chooser, moduli
from bindercontact.fastlaw import envelope
from bindercontact.reduced import spheres
from bindercontact.springs import bond_springs

# Asphalt-mastic bonds inside the validated box: aggregate E1 = 60 GPa, nu1 = 0.2; mastic G2 = 0.3-1 GPa.
E1, NU1 = 60e9, 0.2
G2 = np.array([3e8, 5e8, 1e9])
NU2 = np.array([0.30, 0.40, 0.45])
A = np.array([2e-3, 4e-3, 8e-3])
H0 = A * np.array([0.02, 0.1, 0.25])
D = np.array([0.0, 0.5, 0.9])


def test_the_face_exports_bond_springs_and_the_errors():
    assert bindercontact.bond_springs is bond_springs
    assert bindercontact.FEMRequired is chooser.FEMRequired and issubclass(chooser.FEMRequired, chooser.ToleranceNotMet)
    assert issubclass(chooser.FEMRequired, ValueError)


def test_springs_are_the_choosers_at_the_derived_moduli():
    """kn, ks are 1/(2C) of chooser.normal at M2 = 2 G2 (1 - nu2)/(1 - 2 nu2) and chooser.tangential at
    G1 = E1/(2 (1 + nu1)): the same function at the same inputs, so equal to the last bit."""
    s = bond_springs(E1, NU1, G2=G2, nu2=NU2, a=A, h0=H0, d=D)
    M2 = 2 * G2 * (1 - NU2) / (1 - 2 * NU2)
    G1 = E1 / (2 * (1 + NU1))
    rtol_c = 0.01 / 1.01  # so that k = 1/(2C) meets 0.01: e/(1 - e) <= 0.01
    n = chooser.normal(E1, NU1, M2, h0=H0, d=D, a=A, nu2=NU2, rtol=rtol_c)
    t = chooser.tangential(G1, NU1, G2, h0=H0, d=D, a=A, nu2=NU2, rtol=rtol_c)
    np.testing.assert_array_equal(s.kn, 1.0 / (2.0 * n.compliance))
    np.testing.assert_array_equal(s.ks, 1.0 / (2.0 * t.compliance))
    np.testing.assert_array_equal(s.kn_error, n.error / (1 - n.error))
    np.testing.assert_array_equal(s.ks_error, t.error / (1 - t.error))
    assert s.kn_model.tolist() == n.model.tolist() and s.ks_model.tolist() == t.model.tolist()
    assert np.all(s.kn_error <= 0.01) and np.all(s.ks_error <= 0.01) and s.rtol == 0.01


def test_inside_the_box_one_percent_is_served_at_table_cost():
    """The tabulated edge-aware law serves every one of these contacts: its values and bounds."""
    from bindercontact.fastlaw import layer_interpolated as li

    s = bond_springs(E1, NU1, G2=G2, nu2=NU2, a=A, h0=H0, d=D)
    M2 = moduli.constrained_modulus(G2, NU2)
    Cn, bn = li.normal_compliance_with_bound(E1, NU1, M2, h0=H0, d=D, a=A, nu2=NU2)
    served = s.kn_model == "layer_interpolated"
    assert served.all()
    np.testing.assert_array_equal(s.kn, 0.5 / Cn)
    np.testing.assert_array_equal(s.kn_error, bn / (1 - bn))


@settings(max_examples=40, deadline=None)
@given(h0_over_a=st.floats(0.01, 0.25), nu2=st.floats(0.0, 0.45), log_g2=st.floats(8.4, 9.0),
       d=st.just(0.0) | st.floats(1e-300, 0.9), nu1=st.floats(0.0, 0.4))
def test_default_tolerance_is_met_everywhere_in_the_box(h0_over_a, nu2, log_g2, d, nu1):
    """Inside envelope.BOX (both stiffness ratios in [0.01, 100]) rtol = 0.01 is always met without FEM."""
    G2_ = 10.0**log_g2
    M2 = float(moduli.constrained_modulus(G2_, nu2))
    G1 = float(moduli.shear_modulus(E1, nu1))
    if not (envelope.in_box(h0_over_a, nu2, E1 / M2, d, nu1) and envelope.in_box(h0_over_a, nu2, G1 / G2_, d, nu1)):
        return  # a ratio beyond 100 at this G2 and nu2: outside the box, covered by the FEMRequired tests
    s = bond_springs(E1, nu1, G2=G2_, nu2=nu2, a=1e-3, h0=h0_over_a * 1e-3, d=d)
    assert s.kn_error <= 0.01 and s.ks_error <= 0.01
    assert s.kn > 0 and s.ks > 0


def test_outside_the_box_fem_is_refused_with_count_bound_and_cost():
    h0 = A * np.array([0.1, 0.3, 0.4])  # two contacts beyond h0/a = 0.25
    with pytest.raises(chooser.FEMRequired) as err:
        bond_springs(E1, NU1, G2=G2, nu2=NU2, a=A, h0=h0, d=D)
    e = err.value
    assert e.count == 4 and e.outside == {"h0/a above 0.25": 4}  # 2 normal + 2 tangential
    assert e.seconds == pytest.approx(2 * chooser.FEM_SECONDS["normal"] + 2 * chooser.FEM_SECONDS["tangential"])
    text = str(e)
    assert "2 normal contact(s)" in text and "2 tangential contact(s)" in text and "allow_fem=True" in text
    assert f"{chooser.FEM_SECONDS['normal']:g} s a contact" in text and "h0/a in [0.01, 0.25]" in text


def test_soft_mastic_lies_beyond_the_stiffness_ratio():
    """G2 = 10 MPa against 60 GPa aggregate: E1/M2 and G1/G2 are far above 100, so only FEM has a bound."""
    with pytest.raises(chooser.FEMRequired) as err:
        bond_springs(E1, NU1, G2=1e7, nu2=0.4, a=4e-3, h0=4e-4, d=0.5)
    assert err.value.outside == {"E1/M2 above 100": 1, "G1/G2 above 100": 1}


def test_without_tolerance_the_most_accurate_table_model_serves():
    s = bond_springs(E1, NU1, G2=G2, nu2=NU2, a=A, h0=H0, d=D, rtol=None)
    n = chooser.normal(E1, NU1, moduli.constrained_modulus(G2, NU2), h0=H0, d=D, a=A, nu2=NU2)
    for i in range(3):
        table_bounds = {m: n.bounds[m][i] for m in chooser.TABLE_MODELS}
        e = min(table_bounds.values())
        assert s.kn_error[i] == e / (1 - e)
        assert s.kn_model[i] == min(table_bounds, key=table_bounds.get)
    assert s.rtol is None
    out = bond_springs(E1, NU1, G2=G2, nu2=NU2, a=A, h0=A * 0.4, d=D, rtol=None)  # outside: reduced model, NaN
    assert np.all(out.kn_model == "interpolated") and np.all(np.isnan(out.kn_error))


def test_broadcasting_shapes():
    s = bond_springs(E1, NU1, G2=G2[:, None], nu2=0.4, a=4e-3, h0=4e-4 * np.ones(5), d=0.3)
    assert s.kn.shape == s.ks.shape == s.kn_error.shape == s.kn_model.shape == (3, 5)


def test_sphere_gap_springs_are_the_solvers_once_per_distinct_contact():
    """R given: k = 1/(2C) of spheres.solve_normal/solve_tangential; repeated rows are solved once
    and get identical values; touching grains (h0 = 0) included."""
    R = np.array([5e-3, 5e-3, 5e-3, 8e-3])
    a = np.array([1e-3, 2e-3, 1e-3, 2e-3])
    h0 = np.array([0.0, 1e-4, 0.0, 0.0])
    s = bond_springs(E1, NU1, G2=1e7, nu2=0.4, a=a, h0=h0, R=R, rtol=None)
    M2 = float(moduli.constrained_modulus(1e7, 0.4))
    G1 = float(moduli.shear_modulus(E1, NU1))
    for i in range(4):
        assert s.kn[i] == 0.5 / spheres.solve_normal(E1, NU1, M2, R=R[i], a=a[i], h0=h0[i]).compliance
        assert s.ks[i] == 0.5 / spheres.solve_tangential(G1, NU1, 1e7, R=R[i], a=a[i], h0=h0[i]).compliance
    assert s.kn[0] == s.kn[2] and np.all(s.kn_model == "sphere_gap") and np.all(np.isnan(s.kn_error))


def test_sphere_gap_agrees_with_the_profile_where_both_apply():
    """h0 > 0, parabolic gap: the sphere-gap solver is eq. (7) with d = a^2/(2 R h0) (both accurate
    to 1e-8), the interpolated law without nu2's modelling correction."""
    R, a, h0 = 5e-3, 1e-3, 2e-4
    d = a * a / (2 * R * h0)
    M2 = float(moduli.constrained_modulus(5e8, 0.3))
    C = spheres.solve_normal(E1, NU1, M2, R=R, a=a, h0=h0, gap="parabolic").compliance
    from bindercontact.fastlaw import interpolated

    assert C == pytest.approx(float(interpolated.normal_compliance(E1, NU1, M2, h0=h0, d=d, a=a)), rel=1e-7)


def test_rtol_with_the_sphere_gap_is_refused():
    with pytest.raises(ValueError, match=r"rtol=0.01 is not allowed with R= \(allowed: rtol=None\)"):
        bond_springs(E1, NU1, G2=1e8, nu2=0.4, a=1e-3, h0=0.0, R=5e-3)


@pytest.mark.parametrize("rtol", [0.0, 1.0, 1.5, -0.01, True, "0.01"])
def test_rtol_is_a_tolerance_in_0_1_as_the_chooser_takes_it(rtol):
    with pytest.raises(ValueError, match=r"rtol=.* \(allowed: (rtol in \(0, 1\)|a real number in \(0, 1\))\)"):
        bond_springs(E1, NU1, G2=5e8, nu2=0.4, a=4e-3, h0=4e-4, d=0.5, rtol=rtol)


def test_layer_model_is_continuous_at_d_zero():
    """At the box's corner the property test above found (h0/a = 0.25, nu2 = 0.4375), where the
    tabulated bound sends the contact to the layer model: C(d) tends to C(0) as d -> 0 (the lens
    is written in its jump, :mod:`bindercontact.layer.energy`)."""
    from bindercontact.layer import normal as layer

    args = (60e9, 0.0, 1e9, 0.4375)
    C0 = layer.normal_compliance(*args, h0=0.25e-3, d=0.0, a=1e-3)
    for d in (1e-12, 5.5e-282):
        assert abs(layer.normal_compliance(*args, h0=0.25e-3, d=d, a=1e-3) / C0 - 1) < 1e-6


def test_the_face_imports_no_pipeline_or_fem_package():
    """import bindercontact and bond_springs on arrays: numpy and scipy only (the core dependencies)."""
    import subprocess
    import sys

    code = ("import sys, numpy as np\n"
            "from bindercontact import bond_springs, bridge\n"
            "b = bridge(np.full(2, 2e-3), np.array([2e-3, 4e-3]), 4e-5, volume=6e-12)\n"
            "bond_springs(6e10, 0.2, G2=5e8, nu2=0.4, a=b.a, h0=b.h0, d=b.d)\n"
            "heavy = {'xarray', 'netCDF4', 'matplotlib', 'yaml', 'snakemake', 'gmsh', 'skfem', 'jinja2'}\n"
            "print(sorted(heavy & {m.split('.')[0] for m in sys.modules}))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


@settings(max_examples=200, deadline=None)
@given(C_true=st.floats(1e-12, 1e-3), e=st.floats(0.0, 0.5), side=st.sampled_from([-1.0, 1.0]))
def test_spring_bound_covers_k_whenever_the_compliance_bound_covers_c(C_true, e, side):
    """|C/C_true - 1| <= e (here at its extreme) implies |k/k_true - 1| <= e/(1 - e) for k = 1/(2C)."""
    from bindercontact.springs import spring_bound

    C = C_true * (1 + side * e)
    k, k_true = 0.5 / C, 0.5 / C_true
    assert abs(k / k_true - 1) <= float(spring_bound(e)) * (1 + 1e-12) + 1e-15
