"""The contact law that chooses its model (bindercontact.chooser) and the modelling-error envelope."""

import numpy as np
import pytest

from bindercontact import contact_law as cl
from bindercontact import moduli
from bindercontact.fastlaw import envelope as ev
from bindercontact.replication import reproducibility

# A glass-bead joint: E1 = 70 GPa, binder G2 = 0.7 GPa, nu2 = 0.3 (E2 its constrained modulus), a = 1 mm.
G2, NU2, A = 0.7e9, 0.3, 1e-3
E2 = float(moduli.constrained_modulus(G2, NU2))
H0 = np.array([1e-5, 5e-5, 1e-4, 2.5e-4])


def test_without_nu2_the_modelling_error_is_unknown():
    r = cl.normal(70e9, 0.2, E2, h0=H0, d=0.25, a=A)
    assert not r.modelling_error_known and np.all(np.isnan(r.error)) and "unknown" in r.note
    assert np.all(r.model == "interpolated")
    np.testing.assert_allclose(r.stiffness, 1.0 / (2.0 * r.compliance))


@pytest.mark.parametrize("law", [cl.normal, cl.tangential])
def test_rtol_without_nu2_is_refused_naming_nu2(law):
    with pytest.raises(ValueError, match="nu2"):
        law(1.0, 0.2, 1.0, h0=0.1, d=0.2, a=1.0, rtol=0.01)


@pytest.mark.parametrize("rtol", [0.0, -0.1, np.nan, np.inf])
def test_bad_rtol_is_refused(rtol):
    with pytest.raises(ValueError, match="rtol"):
        cl.normal(1.0, 0.2, 1.0, h0=0.1, d=0.2, a=1.0, nu2=0.3, rtol=rtol)


@pytest.mark.parametrize("kw, name", [({"nu2": 0.5}, "nu2"), ({"h0": -1.0}, "h0"), ({"d": 1.0}, "d")])
def test_bad_input_names_the_value(kw, name):
    args = {"E1": 1.0, "nu1": 0.2, "E2": 1.0, "h0": 0.1, "d": 0.2, "a": 1.0, "nu2": 0.3} | kw
    with pytest.raises(ValueError, match=name):
        cl.normal(**args)


@pytest.mark.parametrize("law, modulus", [(cl.normal, 70e9), (cl.tangential, 29e9)])
def test_served_bound_meets_rtol_and_cheaper_models_failed(law, modulus):
    second = E2 if law is cl.normal else G2
    for rtol in (0.2, 0.05, 0.01, 0.003):
        r = law(modulus, 0.2, second, h0=H0, d=0.25, a=A, nu2=NU2, rtol=rtol)
        assert np.all(r.error <= rtol)
        for i, m in enumerate(r.model):
            for cheaper in cl.MODELS[:cl.MODELS.index(m)]:
                b = r.bounds.get(cheaper)
                assert b is None or not b[i] <= rtol  # NaN (not evaluated / unknown) or too large


def test_tabulated_layer_model_sits_between_the_reduced_and_the_layer_model():
    assert cl.MODELS.index("interpolated") + 1 == cl.MODELS.index("layer_interpolated") == cl.MODELS.index("layer") - 1


@pytest.mark.parametrize("law, modulus", [(cl.normal, 70e9), (cl.tangential, 29e9)])
def test_at_one_percent_the_tabulated_layer_model_serves_inside_the_box(law, modulus):
    """The glass-bead joints (h0/a 0.01-0.25, inside the box) at rtol = 0.01: the tabulated layer
    model's bound meets it, so no ~20-40 ms layer solve is made."""
    from bindercontact.fastlaw import layer_interpolated as li
    second = E2 if law is cl.normal else G2
    r = law(modulus, 0.2, second, h0=H0, d=0.25, a=A, nu2=NU2, rtol=0.01)
    assert np.all(r.model == "layer_interpolated") and np.all(np.isnan(r.bounds["layer"]))
    f = li.normal_compliance_with_bound if law is cl.normal else li.tangential_compliance_with_bound
    C, bound = f(modulus, 0.2, second, h0=H0, d=0.25, a=A, nu2=NU2)
    np.testing.assert_array_equal(r.compliance, C)
    np.testing.assert_array_equal(r.error, bound)


def test_model_cost_rank_is_monotone_in_rtol():
    rank = []
    for rtol in (0.3, 0.1, 0.03, 0.01, 0.003):
        r = cl.normal(70e9, 0.2, E2, h0=H0, d=0.25, a=A, nu2=NU2, rtol=rtol)
        rank.append([cl.MODELS.index(m) for m in r.model])
    assert np.all(np.diff(np.array(rank), axis=0) >= 0)


def test_broadcasting_and_shapes():
    r = cl.tangential(29e9, [[0.1], [0.3]], G2, h0=H0, d=0.25, a=A, nu2=NU2)
    assert r.compliance.shape == r.error.shape == r.model.shape == (2, H0.size)


def test_outside_the_box_only_fem_can_serve():
    # h0/a = 0.5 lies outside the layer model's validated box: the cheap bounds are unknown.
    b = ev.modelling_bound("normal", 0.5, 0.3, 10.0, 0.2, 0.2)
    assert np.isnan(b)
    r = cl.normal(10.0, 0.2, 1.0, h0=0.5, d=0.2, a=1.0, nu2=0.3)
    assert np.isnan(r.error)


@pytest.mark.regeneration
def test_envelope_slice_regenerates():
    """One (h0, nu2) node row of the stored envelope, recomputed from the layer model, within
    the envelope's spread over BLAS kernels (:mod:`bindercontact.replication.reproducibility`)."""
    for problem in ev.PROBLEMS:
        t = ev.load_table(problem)
        i, j = 2, 3
        v = ev.node_values(problem, t["h0"][i:i + 1], t["nu2"][j:j + 1], t["log10_ratio"][::4],
                           t["grid_d"], t["grid_nu1"])
        np.testing.assert_allclose(v[0, 0], t["values"][i, j, ::4], rtol=0, atol=reproducibility.ENVELOPE_VALUE)


def test_envelope_covers_random_layer_points():
    """Fresh random points of the box (seed not used to build the table): the reduced model's
    error against the layer model, plus the layer's bound, lies below the envelope."""
    rng = np.random.default_rng(2027)
    n = 12
    for problem in ev.PROBLEMS:
        h, nu2, d, nu1 = (rng.uniform(lo, hi, n) for lo, hi in (ev.BOX["h0"], ev.BOX["nu2"], ev.BOX["d"],
                                                                ev.BOX["nu1"]))
        r = 10.0 ** rng.uniform(-2, 2, n)
        C_red, C, est = ev.reduced_and_layer(problem, h, nu2, r, d, nu1)
        e = np.abs(C_red / C - 1.0) + ev.layer_bound(est)
        assert np.all(e <= ev.modelling_bound(problem, h, nu2, r, d, nu1))


@pytest.mark.slow
def test_rtol_one_percent_is_within_one_percent_of_fem():
    from bindercontact.fem import normal as fem
    h0, nu2, ratio, d, nu1 = 0.2, 0.4, 0.5, 0.6, 0.3
    M2 = float(moduli.constrained_modulus(1.0, nu2))
    r = cl.normal(ratio * M2, nu1, M2, h0=h0, d=d, a=1.0, nu2=nu2, rtol=0.01, allow_fem=True)
    C_fem, err = fem.normal_compliance_with_error(ratio * M2, nu1, 1.0, nu2, h0=h0, d=d, a=1.0)
    assert abs(float(r.compliance) / float(C_fem) - 1.0) <= 0.01 - float(err)


def test_cli_rtol_prints_the_model_and_why(capsys):
    from bindercontact.cli import parser as cli
    assert cli.main(["normal", "--E1", "70e9", "--nu1", "0.2", "--E2", "2e9", "--a", "1e-3", "--h0", "2.5e-4",
                     "--d", "0.25", "--nu2", "0.3", "--rtol", "0.01"]) == 0
    out = capsys.readouterr().out
    assert "served by: layer_interpolated" in out and "<= rtol 1 %" in out and "closed_form" in out
    assert "\n  interpolated " in out


@pytest.mark.parametrize("command, moduli_args", [("normal", ["--E1", "1", "--E2", "1"]),
                                                   ("tangential", ["--G1", "1", "--G2", "1"])])
def test_cli_rtol_without_nu2_is_refused(command, moduli_args, capsys):
    from bindercontact.cli import parser as cli
    with pytest.raises(SystemExit) as exc:
        cli.main([command, *moduli_args, "--nu1", "0.2", "--a", "1", "--h0", "0.1", "--d", "0.2", "--rtol", "0.01"])
    assert exc.value.code == 2 and "--nu2" in capsys.readouterr().err


JOINT_OUTSIDE = ["--E1", "70e9", "--nu1", "0.2", "--E2", "2e9", "--a", "1e-3", "--h0", "4e-4", "--d", "0.25",
                 "--nu2", "0.3", "--rtol", "0.01"]  # h0/a = 0.4: outside the validated box


def test_cli_outside_the_box_refuses_fem_without_allow_fem(capsys):
    from bindercontact.cli import parser as cli
    with pytest.raises(SystemExit) as exc:
        cli.main(["normal", *JOINT_OUTSIDE])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and "1 normal contact(s) need FEM" in err and "h0/a above 0.25: 1" in err
    assert "--allow-fem" in err


def test_cli_allow_fem_runs_it_with_its_estimate_on_stderr(capsys):
    from bindercontact.cli import parser as cli
    assert cli.main(["normal", *JOINT_OUTSIDE, "--allow-fem"]) == 0
    out, err = capsys.readouterr()
    assert "served by: fem" in out
    assert "1 normal FEM solve(s), estimated" in err and "1 of 1 FEM solves" in err


def test_allow_fem_without_rtol_is_refused(capsys):
    from bindercontact.cli import parser as cli
    with pytest.raises(SystemExit) as exc:
        cli.main(["normal", *JOINT_OUTSIDE[:-2], "--allow-fem"])
    assert exc.value.code == 2 and "--allow-fem is used with --rtol only" in capsys.readouterr().err
