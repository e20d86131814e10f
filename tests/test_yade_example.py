"""YADE: the example script bonds spheres with the law and checks them; the library's core runs in YADE's Python.

Runs YADE (``yade -n -x``) in a subprocess; skipped only where YADE is not installed (`make yade`
installs it), as the other YADE tests. YADE's Python is its distribution's (numpy 1.24, scipy 1.10 on
Debian 12): the second test runs bond_springs and bridge on arrays there, with the repository's src/ on
sys.path, and compares with this interpreter's values.
"""

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from bindercontact import bond_springs, bridge
from bindercontact.replication.stages.dem import yade_executable

pytestmark = pytest.mark.skipif(yade_executable() is None, reason="YADE is not installed (make yade installs it)")

ROOT = Path(__file__).resolve().parents[1]
ENV = os.environ | {"OMP_NUM_THREADS": "1"}


def _yade(script: Path, *args, cwd) -> subprocess.CompletedProcess:
    return subprocess.run([yade_executable(), "-n", "-x", str(script), *map(str, args)], cwd=cwd, env=ENV,
                          capture_output=True, text=True, timeout=600)


def test_the_example_bonds_pulls_and_shears(tmp_path):
    proc = _yade(ROOT / "examples" / "yade_bonds.py", cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "force over displacement equals kn and ks" in proc.stdout
    assert proc.stdout.count("layer_interpolated, layer_interpolated") == 3


CORE = """
import json, sys
sys.path.insert(0, sys.argv[1])
import numpy as np, scipy
from bindercontact import bond_springs, bridge
b = bridge(np.full(4, 2e-3), np.array([2e-3, 3e-3, 5e-3, 8e-3]), 4e-5, volume=6e-12)
s = bond_springs(60e9, 0.2, G2=np.array([3e8, 5e8, 7e8, 1e9]), nu2=0.4, a=b.a, h0=b.h0, d=b.d)
g = bond_springs(60e9, 0.2, G2=1e7, nu2=0.4, a=np.array([1e-3, 2e-3]), h0=0.0, R=5e-3, rtol=None)
try:
    bond_springs(60e9, np.array([0.2, 0.7]), G2=5e8, nu2=0.4, a=1e-3, h0=1e-4, d=0.5)
except ValueError as exc:
    message = str(exc)
out = {"numpy": np.__version__, "scipy": scipy.__version__, "a": b.a.tolist(), "d": b.d.tolist(),
       "kn": s.kn.tolist(), "ks": s.ks.tolist(), "kn_error": s.kn_error.tolist(), "model": s.kn_model.tolist(),
       "kn_sphere": g.kn.tolist(), "ks_sphere": g.ks.tolist(), "message": message}
with open(sys.argv[2], "w") as f:
    json.dump(out, f)
"""


def test_the_core_runs_in_yades_python(tmp_path):
    """Same values in YADE's Python as here, to 1e-12: the closed forms and table sums are evaluated in
    double precision in both, their rounding (~1e-15 relative, summation order of another numpy and BLAS)
    far below; the sphere-gap solves are dense LU solves of well-conditioned systems."""
    script, out = tmp_path / "core.py", tmp_path / "core.json"
    script.write_text(textwrap.dedent(CORE))
    proc = _yade(script, ROOT / "src", out, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    got = json.loads(out.read_text())
    print(f"YADE's Python: numpy {got['numpy']}, scipy {got['scipy']}; this one: numpy {np.__version__}",
          file=sys.stderr)
    b = bridge(np.full(4, 2e-3), np.array([2e-3, 3e-3, 5e-3, 8e-3]), 4e-5, volume=6e-12)
    s = bond_springs(60e9, 0.2, G2=np.array([3e8, 5e8, 7e8, 1e9]), nu2=0.4, a=b.a, h0=b.h0, d=b.d)
    g = bond_springs(60e9, 0.2, G2=1e7, nu2=0.4, a=np.array([1e-3, 2e-3]), h0=0.0, R=5e-3, rtol=None)
    for key, mine in (("a", b.a), ("d", b.d), ("kn", s.kn), ("ks", s.ks), ("kn_error", s.kn_error),
                      ("kn_sphere", g.kn), ("ks_sphere", g.ks)):
        np.testing.assert_allclose(got[key], mine, rtol=1e-12, err_msg=key)
    assert got["model"] == s.kn_model.tolist()
    assert got["message"] == "nu1=0.7 at index 1 is out of range (allowed: nu1 in (-1.0, 0.5))"
