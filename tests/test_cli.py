"""The command line: ``bindercontact normal`` / ``tangential``.

The README's worked example is run and compared with its printed output; the numbers
are checked against the paper's closed forms computed here from their formulas, and
against identities (k = 1/(2C), G2 from the constrained modulus, the bonded punch at
nu1 = 0); bad input gives one line naming the parameter, value and range, exit 2.
"""

import json
import math
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from bindercontact.cli import parser as cli

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
OPEN, CLOSE = "<!-- cli-example -->", "<!-- /cli-example -->"

EXAMPLE = dict(E1=70e9, nu1=0.2, E2=2e9, a=1e-3, h0=2.5e-4, d=0.25)
EXAMPLE_ARGS = ["normal", "--E1", "70e9", "--nu1", "0.2", "--E2", "2e9", "--a", "1e-3", "--h0", "2.5e-4",
                "--d", "0.25"]
TANGENTIAL_ARGS = ["tangential", "--G1", "29e9", "--nu1", "0.2", "--G2", "6e8", "--a", "1e-3", "--h0", "2.5e-4",
                   "--d", "0.25"]


def run(capsys, argv):
    """(exit code, stdout, stderr) of ``bindercontact argv`` run in this process."""
    try:
        code = cli.main(argv)
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def run_json(capsys, argv):
    code, out, err = run(capsys, argv + ["--json"])
    assert code == 0, err
    return json.loads(out)


def flat_keys(obj, prefix=""):
    """Dotted paths of the leaves of a JSON object (null objects are leaves)."""
    keys = set()
    for k, v in obj.items():
        if isinstance(v, dict):
            keys |= flat_keys(v, f"{prefix}{k}.")
        else:
            keys.add(prefix + k)
    return keys


def readme_example():
    """(argv, expected output) of the console block between the README's markers."""
    text = README.read_text()
    if OPEN not in text or CLOSE not in text:
        pytest.fail(f"README.md has no CLI example: paste the section with its markers {OPEN} ... {CLOSE}")
    block = text.split(OPEN, 1)[1].split(CLOSE, 1)[0].strip().splitlines()
    assert block[0].startswith("```") and block[-1] == "```", "the CLI example is not one fenced block"
    command, *output = block[1:-1]
    assert command.startswith("$ bindercontact "), f"first line of the CLI example is not a command: {command!r}"
    return shlex.split(command[2:])[1:], "\n".join(output) + "\n"


# ------------------------------------------------------------ the README ----
def test_readme_example_is_what_the_command_prints(capsys):
    argv, expected = readme_example()
    assert argv == EXAMPLE_ARGS, "the README example is not the documented joint"
    code, out, err = run(capsys, argv)
    assert code == 0 and err == ""
    assert out == expected


# --------------------------------------------------------- normal numbers ----
def test_normal_closed_forms_match_the_formulas(capsys):
    law = run_json(capsys, EXAMPLE_ARGS)
    E1, nu1, E2, a, h0, d = (EXAMPLE[k] for k in ("E1", "nu1", "E2", "a", "h0", "d"))
    X = math.log1p(d) / d
    C1 = h0 / (math.pi * a**2 * E2 * X)  # eq. (20)
    C2 = (1 - nu1**2) / (2 * a * E1)  # eq. (24)
    c = law["closed_form"]
    assert c["binder"] == pytest.approx(C1, rel=1e-14)
    assert c["particle"] == pytest.approx(C2, rel=1e-14)
    assert c["best"] == pytest.approx(C1 + C2, rel=1e-14)
    assert c["lower"] == pytest.approx(math.pi / 4 * (1 + d / 2) * X * C1 + C2, rel=1e-14)  # (39), (40)
    # (31): b1 = 2 H/(pi^2 X) > 1, so the upper bound lies above C1 + C2 and is linear in C2
    assert c["upper"] > c["best"]
    assert law["inputs"] == {**EXAMPLE, "nu2": None}


def test_normal_accurate_solution_and_spring(capsys):
    from bindercontact.reduced import normal

    law = run_json(capsys, EXAMPLE_ARGS)
    acc, c, k = law["accurate"], law["closed_form"], law["spring_stiffness"]
    C, est, conv = normal.compliance_with_error(**EXAMPLE)
    assert acc["compliance"] == float(C) and acc["error_estimate"] == float(est)
    assert acc["converged"] is True and acc["error_estimate"] <= acc["tolerance"] == normal.DEFAULT_TOL
    # the paper's bounds (39), (31) bracket the solution of (7)
    assert c["lower"] < acc["compliance"] < c["upper"]
    assert k["accurate"] == 1 / (2 * acc["compliance"])
    assert k["closed_form_best"] == 1 / (2 * c["best"])
    assert law["binder_moduli"] is None and law["fem"] is None


def test_fem_path_keys_and_identities(capsys):
    """--nu2 --fem: every documented key, and C/C_FEM - 1 consistent with the C's printed."""
    law = run_json(capsys, EXAMPLE_ARGS + ["--nu2", "0.3", "--fem"])
    assert flat_keys(law) == set(cli.NORMAL_KEYS)
    f, acc = law["fem"], law["accurate"]
    assert f["error_of_accurate"] == pytest.approx(acc["compliance"] / f["compliance"] - 1, rel=1e-12)
    assert f["error_of_best"] == pytest.approx(law["closed_form"]["best"] / f["compliance"] - 1, rel=1e-12)
    assert f["spring_stiffness"] == 1 / (2 * f["compliance"])
    assert 0 < f["error_estimate"] < 1e-3
    # the binder bulges: the full joint is softer than uniaxial strain (5) allows
    assert f["compliance"] > acc["compliance"]
    code, out, _ = run(capsys, EXAMPLE_ARGS + ["--nu2", "0.3", "--fem"])
    assert code == 0
    assert f"{f['compliance']:.6g} m/N" in out and f"{100 * f['error_of_accurate']:+.3g} %" in out


@pytest.mark.parametrize("argv", [EXAMPLE_ARGS, TANGENTIAL_ARGS + ["--model", "scalar"]], ids=["normal", "tangential"])
def test_fast_laws_with_their_bounds(capsys, argv):
    """The interpolated and corrected values are the library's, with its stated bounds;
    the interpolated one equals the accurate solution (of the vector model) to its bound."""
    from bindercontact.fastlaw import corrected, interpolated
    from bindercontact.reduced import tangential

    law = run_json(capsys, argv)
    problem = argv[0]
    args = [law["inputs"][k] for k in (("E1", "nu1", "E2") if problem == "normal" else ("G1", "nu1", "G2"))]
    joint = {k: law["inputs"][k] for k in ("h0", "d", "a")}
    for name, module in (("interpolated", interpolated), ("corrected", corrected)):
        compliance = module.normal_compliance if problem == "normal" else module.tangential_compliance
        assert law[name]["compliance"] == float(compliance(*args, **joint))
        bound = (module.load_table(problem) if name == "interpolated" else module.load_correction(problem)).error_bound
        assert law[name]["error_bound"] == bound
    exact = law["accurate"]["compliance"] if problem == "normal" else float(tangential.compliance(*args, **joint))
    assert abs(law["interpolated"]["compliance"] / exact - 1) <= law["interpolated"]["error_bound"] + 1e-15
    assert abs(law["corrected"]["compliance"] / exact - 1) <= law["corrected"]["error_bound"]
    _, out, _ = run(capsys, argv)
    for name in ("interpolated", "corrected"):
        assert f"error <= {law[name]['error_bound']:.0e}" in out and f"{law[name]['compliance']:.6g} m/N" in out


def test_json_keys_without_nu2_are_documented(capsys):
    law = run_json(capsys, EXAMPLE_ARGS)
    documented = {k for k in cli.NORMAL_KEYS if not k.startswith(("fem.", "binder_moduli."))}
    assert flat_keys(law) == documented | {"fem", "binder_moduli"}
    law = run_json(capsys, EXAMPLE_ARGS + ["--nu2", "0.3"])
    assert law["fem"] is None and set(law["binder_moduli"]) == {"shear", "youngs"}


def test_text_shows_the_json_numbers(capsys):
    law = run_json(capsys, EXAMPLE_ARGS + ["--nu2", "0.3"])
    _, out, _ = run(capsys, EXAMPLE_ARGS + ["--nu2", "0.3"])
    numbers = [*law["closed_form"].values(), law["accurate"]["compliance"], *law["spring_stiffness"].values(),
               *law["binder_moduli"].values()]
    for x in numbers:
        assert f"{x:.6g}" in out
    assert "pass --fem" in out


def test_consistent_units_labels(capsys):
    _, out, _ = run(capsys, EXAMPLE_ARGS + ["--units", "consistent"])
    assert "length/force" in out and "force/length" in out and "m/N" not in out
    assert run_json(capsys, EXAMPLE_ARGS + ["--units", "consistent"])["units"] == cli.UNITS["consistent"]


def test_unconverged_solution_is_flagged(capsys):
    law = run_json(capsys, EXAMPLE_ARGS)
    law["accurate"]["converged"] = False
    assert "NOT converged" in cli.format_normal(law)


# ----------------------------------------------------- tangential numbers ----
def test_tangential_closed_forms_and_spring(capsys):
    from bindercontact.reduced import tangential

    law = run_json(capsys, TANGENTIAL_ARGS)
    assert flat_keys(law) == set(cli.TANGENTIAL_KEYS)
    G1, nu1, G2, a, h0, d = 29e9, 0.2, 6e8, 1e-3, 2.5e-4, 0.25
    X = math.log1p(d) / d
    C1 = h0 / (math.pi * a**2 * G2 * X)  # eq. (21)
    C2 = (2 - nu1) / (8 * a * G1)  # eq. (25)
    c = law["closed_form"]
    assert c["binder"] == pytest.approx(C1, rel=1e-14) and c["particle"] == pytest.approx(C2, rel=1e-14)
    assert c["best"] == pytest.approx(C1 + C2, rel=1e-14)
    assert c["lower"] == pytest.approx(math.pi / 4 * (1 + d / 2) * X * C1 + C2, rel=1e-14)  # (41)
    assert c["upper"] > c["best"]
    sol = tangential.solve(G1, nu1, G2, h0=h0, d=d, a=a)
    acc = law["accurate"]
    assert acc["compliance"] == sol.compliance and acc["converged"] is True
    assert acc["tolerance"] == tangential.Resolution().tol
    assert law["spring_stiffness"]["accurate"] == 1 / (2 * sol.compliance)
    _, out, _ = run(capsys, TANGENTIAL_ARGS)
    assert f"{sol.compliance:.6g} m/N" in out and "vector model" in out


def test_tangential_scalar_model(capsys):
    vector = run_json(capsys, TANGENTIAL_ARGS)["accurate"]["compliance"]
    law = run_json(capsys, TANGENTIAL_ARGS + ["--model", "scalar"])
    assert law["inputs"]["model"] == "scalar" and law["accurate"]["converged"] is True
    # the two models differ by the truncated O(nu1) mode coupling only
    assert law["accurate"]["compliance"] == pytest.approx(vector, rel=1e-4)


# ------------------------------------------------------- two bonded grains ----
GRAIN_ARGS = ["normal", "--E1", "96e9", "--nu1", "0.064", "--E2", "20e9", "--a", "3e-5", "--R", "1e-4"]


def test_grains_json_is_the_grain_law_with_documented_keys(capsys):
    from bindercontact.grains import law as grain_law

    law = run_json(capsys, GRAIN_ARGS)
    expected = grain_law.normal_grain_law(96e9, 0.064, 20e9, 1e-4, 3e-5).as_dict()
    assert law == {"command": "normal", **expected, "units": cli.UNITS["SI"]}
    documented = {k for k in cli.GRAIN_KEYS if k not in ("units.*", "dvorkin")}
    assert flat_keys(law) - {k for k in flat_keys(law) if k.startswith("units.")} == documented
    # a film and a parabolic gap: no Dvorkin comparison, d derived
    law = run_json(capsys, GRAIN_ARGS + ["--h0", "1e-6", "--gap", "parabolic"])
    assert law["dvorkin"] is None and law["inputs"]["d"] == pytest.approx(9e-10 / 2e-10, rel=1e-15)
    law = run_json(capsys, ["tangential", "--G1", "45e9", "--nu1", "0.064", "--G2", "8e9", "--a", "3e-5",
                            "--R", "1e-4"])
    assert law["problem"] == "tangential" and law["dvorkin"]["exact_factor"] > 0


def test_grains_text_shows_the_json_numbers(capsys):
    law = run_json(capsys, GRAIN_ARGS)
    _, out, _ = run(capsys, GRAIN_ARGS)
    dv = law["dvorkin"]
    for x in (law["accurate"]["compliance"], *law["spring_stiffness"].values(), dv["Lambda"], dv["exact_factor"],
              dv["fitted_factor"], dv["fitted_compliance"]):
        assert f"{x:.6g}" in out
    assert f"{dv['fit_error']:+.2%}" in out and "touching" in out and "inside the mapped box" in out
    _, out, _ = run(capsys, GRAIN_ARGS + ["--h0", "1e-6"])
    assert "applies to touching grains (h0 = 0) only" in out


# -------------------------------------------------------------- bad input ----
def replaced(argv, flag, value):
    """``argv`` with the value after ``flag`` replaced."""
    i = argv.index(flag)
    return argv[: i + 1] + [value] + argv[i + 2:]


BAD = [
    (replaced(EXAMPLE_ARGS, "--nu1", "0.7"), "nu1=0.7 is out of range (allowed: nu1 in (-1.0, 0.5))"),
    (replaced(EXAMPLE_ARGS, "--nu1", "nan"), "nu1=nan is not finite (allowed: finite reals)"),
    (replaced(EXAMPLE_ARGS, "--nu1", "soft"), "argument --nu1: 'soft' is not a real number (allowed: finite reals)"),
    (replaced(EXAMPLE_ARGS, "--h0", "-1"), "h0=-1.0 must be positive (allowed: h0 > 0)"),
    (replaced(EXAMPLE_ARGS, "--d", "1"), "d=1.0 is out of range (allowed: d in [0.0, 1.0))"),
    (EXAMPLE_ARGS[:1] + EXAMPLE_ARGS[3:], "the following arguments are required: --E1"),
    (EXAMPLE_ARGS + ["--fem"], "--fem needs --nu2, the binder's Poisson ratio (allowed: -1 < nu2 < 0.5)"),
    (EXAMPLE_ARGS + ["--nu2", "0.5"], "nu2=0.5 is out of range (allowed: nu2 in (-1.0, 0.5))"),
    (EXAMPLE_ARGS + ["--E3", "1"], "unrecognized arguments: --E3 1"),
    (EXAMPLE_ARGS + ["--units", "imperial"], "argument --units: invalid choice: 'imperial'"),
    (replaced(TANGENTIAL_ARGS, "--G2", "0"), "G2=0.0 must be positive (allowed: G2 > 0)"),
    (EXAMPLE_ARGS[:-4], "the following arguments are required: --h0, --d (or --R for two bonded grains)"),
    (GRAIN_ARGS + ["--d", "0.2"], "--d is derived from the grains with --R (d = a^2/(2 R h0)); give --h0 instead"),
    (GRAIN_ARGS + ["--nu2", "0.3", "--fem"], "--nu2, --fem cannot be combined with --R"),
    (EXAMPLE_ARGS + ["--gap", "parabolic"], "--gap parabolic needs --R, the grain radius"),
    (replaced(GRAIN_ARGS, "--a", "2e-4"), "a=0.0002 is out of range (allowed: 0 < a <= R = 0.0001)"),
    (TANGENTIAL_ARGS + ["--model", "tensor"],
     "argument --model: invalid choice: 'tensor' (choose from 'vector', 'scalar')"),
]


@pytest.mark.parametrize("argv,message", BAD, ids=[m.split(" ")[0] + str(i) for i, (_, m) in enumerate(BAD)])
def test_bad_input_is_one_line_exit_2(capsys, argv, message):
    code, out, err = run(capsys, argv)
    assert code == 2 and out == ""
    assert len(err.splitlines()) == 1, err
    assert err.startswith(f"bindercontact {argv[0]}: error: {message}")


def test_console_script_bad_input_has_no_traceback():
    """The installed process: exit status 2, one line on stderr, as the README shows."""
    script = Path(sys.executable).with_name("bindercontact")
    assert script.exists(), "console script missing: pip install -e . after [project.scripts]"
    proc = subprocess.run([str(script), *BAD[0][0]], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr == f"bindercontact normal: error: {BAD[0][1]}\n"


def test_help_states_units_conventions_and_json_keys(capsys):
    code, out, _ = run(capsys, ["normal", "--help"])
    assert code == 0
    for phrase in ("consistent", "constrained", "Young's modulus", "k = 1/(2 C)", "2 delta", "mid-plane"):
        assert phrase in out
    assert all(key in out for key in cli.NORMAL_KEYS)
    code, out, _ = run(capsys, ["tangential", "--help"])
    assert code == 0 and "shear modulus" in out and all(key in out for key in cli.TANGENTIAL_KEYS)


def test_verify_command_is_unchanged(capsys):
    args = cli.build_parser().parse_args(["verify", "results/archive/x.tar.gz"])
    assert args.run is cli._verify and args.archive == Path("results/archive/x.tar.gz")
    assert (args.workflow, args.rtol, args.cores) == (Path("."), None, 2)
    code, _, err = run(capsys, ["verify"])
    assert code == 2 and err.startswith("usage: bindercontact verify")


def test_verify_names_a_missing_archive(tmp_path):
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, "-m", "bindercontact.cli", "verify", str(tmp_path / "none.tar.gz")],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "does not exist" in proc.stderr and "Traceback" not in proc.stderr
