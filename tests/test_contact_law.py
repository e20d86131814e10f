"""The contact law as a library: result objects, their dict form, identities, imports."""

import dataclasses
import json
import math
import subprocess
import sys

import pytest

from bindercontact import contact_law, moduli
from bindercontact.cli import parser as cli

EXAMPLE = dict(E1=70e9, nu1=0.2, E2=2e9, a=1e-3, h0=2.5e-4, d=0.25)
TANGENTIAL = dict(G1=29e9, nu1=0.2, G2=6e8, a=1e-3, h0=2.5e-4, d=0.25)


def test_interface_shear_is_ln3_at_nu1_zero():
    """Bonded over frictionless punch: (1 - nu1) ln(3 - 4 nu1)/(1 - 2 nu1) = ln 3 at nu1 = 0."""
    shear = contact_law.interface_shear_indication(0.0, 3.0, 1.0)
    assert shear.bonded_over_frictionless == pytest.approx(math.log(3.0), rel=1e-14)
    assert shear.particle_part_change == pytest.approx(-(1 - 1 / math.log(3.0)) / 4, rel=1e-14)


def test_binder_moduli_invert_the_constrained_modulus():
    for nu2 in (-0.5, 0.0, 0.3, 0.49):
        b = contact_law.binder_moduli_from_constrained(2e9, nu2)
        assert float(moduli.constrained_modulus(b.shear, nu2)) == pytest.approx(2e9, rel=1e-14)
        assert b.youngs == pytest.approx(2 * b.shear * (1 + nu2), rel=1e-15)
    assert contact_law.binder_moduli_from_constrained(2e9, 0.0) == contact_law.BinderModuli(shear=1e9, youngs=2e9)


def test_normal_law_is_what_the_cli_prints(capsys):
    law = contact_law.normal_law(**EXAMPLE, nu2=0.3)
    args = [f"--{k}={v!r}" for k, v in EXAMPLE.items()] + ["--nu2=0.3", "--json"]
    assert cli.main(["normal", *args]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == {"command": "normal", **law.as_dict(), "units": cli.UNITS["SI"]}
    assert law.spring_stiffness.accurate == 1 / (2 * law.accurate.compliance)
    assert law.binder_moduli.shear == contact_law.binder_moduli_from_constrained(2e9, 0.3).shear
    assert law.fem is None


def test_tangential_law_is_what_the_cli_prints(capsys):
    law = contact_law.tangential_law(**TANGENTIAL, model="scalar")
    args = [f"--{k}={v!r}" for k, v in TANGENTIAL.items()] + ["--model=scalar", "--json"]
    assert cli.main(["tangential", *args]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == {"command": "tangential", **law.as_dict(), "units": cli.UNITS["SI"]}
    assert law.closed_form.lower < law.accurate.compliance < law.closed_form.upper


def test_fast_laws_are_the_libraries():
    from bindercontact.fastlaw import corrected, interpolated

    law = contact_law.normal_law(**EXAMPLE)
    args, joint = [EXAMPLE[k] for k in ("E1", "nu1", "E2")], {k: EXAMPLE[k] for k in ("h0", "d", "a")}
    assert law.interpolated == contact_law.FastLaw(*map(float, interpolated.normal_compliance_with_bound(*args,
                                                                                                         **joint)))
    assert law.corrected == contact_law.FastLaw(*map(float, corrected.normal_compliance_with_bound(*args, **joint)))
    t = contact_law.tangential_law(**TANGENTIAL, model="scalar")
    args, joint = [TANGENTIAL[k] for k in ("G1", "nu1", "G2")], {k: TANGENTIAL[k] for k in ("h0", "d", "a")}
    assert t.interpolated == contact_law.FastLaw(*map(float, interpolated.tangential_compliance_with_bound(*args,
                                                                                                           **joint)))
    assert t.corrected == contact_law.FastLaw(*map(float, corrected.tangential_compliance_with_bound(*args, **joint)))


def test_results_are_frozen_plain_values():
    law = contact_law.normal_law(**EXAMPLE)
    with pytest.raises(dataclasses.FrozenInstanceError):
        law.accurate.compliance = 1.0
    values = [v for part in law.as_dict().values() if isinstance(part, dict) for v in part.values()]
    assert all(type(v) in (float, bool, type(None)) for v in values)


def test_fem_needs_nu2():
    with pytest.raises(ValueError, match="fem needs nu2"):
        contact_law.normal_law(**EXAMPLE, with_fem=True)


def test_library_modules_import_no_pipeline_packages():
    """A DEM code imports every library module (all but the replication package) without
    xarray, netCDF4, matplotlib, yaml or snakemake."""
    code = (
        "import sys\n"
        "import importlib, pathlib, bindercontact\nfrom bindercontact import contact_law\n"
        "root = pathlib.Path(bindercontact.__file__).parent\n"
        "for path in sorted(root.rglob('*.py')):\n"
        "    parts = path.relative_to(root.parent).with_suffix('').parts\n"
        "    if 'replication' not in parts and parts[-1] != '__main__':\n"
        "        importlib.import_module('.'.join(p for p in parts if p != '__init__'))\n"
        "contact_law.normal_law(70e9, 0.2, 2e9, a=1e-3, h0=2.5e-4, d=0.25, nu2=0.3)\n"
        "contact_law.tangential_law(29e9, 0.2, 6e8, a=1e-3, h0=2.5e-4, d=0.25)\n"
        "heavy = {'xarray', 'netCDF4', 'matplotlib', 'yaml', 'snakemake'} & {m.split('.')[0] for m in sys.modules}\n"
        "print(sorted(heavy))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
