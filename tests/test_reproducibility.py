"""The regeneration tests under other BLAS kernels: stored results hold on any machine.

numpy's OpenBLAS picks its kernels by CPU; ``OPENBLAS_CORETYPE`` forces others, and a
second thread splits the work differently, so one machine sees the rounding spread that
another CPU would give. Every test marked ``regeneration`` (it recomputes stored
package data and compares) is rerun here in a child process under two forced kernels and
with two threads; a tolerance set from one CPU's bits fails here, where it is written.
"""

import os
import platform
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: Two x86-64 kernels of OpenBLAS's DYNAMIC_ARCH builds (numpy's wheels) besides the native one.
CORETYPES = ("Prescott", "Sandybridge")
_CORENAME = ("import ctypes, glob, os, numpy\n"
             "lib = glob.glob(os.path.join(os.path.dirname(numpy.__file__), os.pardir, 'numpy.libs', "
             "'libscipy_openblas*.so'))\n"
             "f = ctypes.CDLL(lib[0]).scipy_openblas_get_corename64_\n"
             "f.restype = ctypes.c_char_p\n"
             "print(f().decode())")


def openblas_corename(env: dict) -> str:
    """The kernel name numpy's bundled OpenBLAS runs with under ``env``."""
    proc = subprocess.run([sys.executable, "-c", _CORENAME], env=env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, f"numpy's bundled OpenBLAS not found: {proc.stderr}"
    return proc.stdout.strip()


def _run_regeneration_tests(env: dict) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-m",
                           "regeneration and not slow", "tests"], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=1500)


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"),
                    reason="OPENBLAS_CORETYPE names x86-64 kernels; other CPUs are covered by the threads case")
@pytest.mark.parametrize("coretype", CORETYPES)
def test_regeneration_tests_hold_under_another_kernel(coretype):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    env.pop("OPENBLAS_CORETYPE", None)
    native = openblas_corename(env)
    forced = dict(env, OPENBLAS_CORETYPE=coretype)
    assert openblas_corename(forced) != native, f"OPENBLAS_CORETYPE={coretype} did not change the kernel ({native})"
    proc = _run_regeneration_tests(forced)
    assert proc.returncode == 0, proc.stdout[-6000:] + proc.stderr[-2000:]
    assert " passed" in proc.stdout and " deselected" in proc.stdout


def test_regeneration_tests_hold_with_two_threads():
    env = dict(os.environ, OPENBLAS_NUM_THREADS="2")
    env.pop("OPENBLAS_CORETYPE", None)
    proc = _run_regeneration_tests(env)
    assert proc.returncode == 0, proc.stdout[-6000:] + proc.stderr[-2000:]
