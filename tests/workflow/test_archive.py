"""Archives: contents and MANIFEST; verify passes on a faithful rebuild and names differences."""

import json
import os
import platform
import shutil
import subprocess
import sys
import tarfile

import numpy as np
import pytest

from bindercontact.replication import archive, io

from pipeline import ROOT, run_snakemake


@pytest.mark.slow
def test_archive_and_verify(tiny_run, tmp_path):
    run_snakemake(tiny_run, "results/archive/t.tar.gz")
    tar_path = tiny_run / "results/archive/t.tar.gz"
    with tarfile.open(tar_path) as tar:
        names = set(tar.getnames())
        tar.extractall(tmp_path / "a", filter="data")
    for required in ("MANIFEST.json", "config.yaml", "requirements.lock", "environment.txt",
                     "results/report/replication.md", "results/kernel/kernel.nc",
                     "results/claims/claims_kernel.json", "results/figures/fig_2.png"):
        assert required in names, required
    man = json.loads((tmp_path / "a/MANIFEST.json").read_text())
    nc = "results/hfunc/H.nc"
    assert man["files"][nc]["content_sha256"] == io.content_hash(io.read_dataset(tiny_run / nc))
    assert man["files"][nc]["sha256"] == archive.sha256(tiny_run / nc)
    assert "numpy" in man["packages"] and man["git_revision"]

    # verify: a rebuild from scratch in a temporary folder, with other BLAS kernels than the
    # archive's build (as on another machine), matches the archive
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    if platform.machine() in ("x86_64", "AMD64"):
        env["OPENBLAS_CORETYPE"] = "Prescott"
    proc = subprocess.run([sys.executable, "-m", "bindercontact.cli", "verify", str(tar_path),
                           "--workflow", str(tiny_run)], capture_output=True, text=True, timeout=1800, env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "verified" in proc.stdout

    # a tampered archive is caught, and the difference is named
    tampered = tmp_path / "tampered"
    shutil.copytree(tmp_path / "a", tampered)
    claims_file = tampered / "results/claims/claims_hfunc.json"
    recs = json.loads(claims_file.read_text())
    recs[0]["measured"] = 1.0 if not isinstance(recs[0]["measured"], float) else recs[0]["measured"] * 1.01
    claims_file.write_text(json.dumps(recs))
    diffs = archive.compare_trees(tampered, tiny_run, man, man["tolerance_rtol"])
    assert any(recs[0]["id"] in d for d in diffs), diffs
    ds_diffs = archive.compare_netcdf(tiny_run / nc, tiny_run / nc, 1e-9)
    assert ds_diffs == []


def test_compare_netcdf_names_changed_variable(tmp_path, tiny_run):
    ds = io.read_dataset(tiny_run / "results/bounds/b_curves.nc")
    ds["b2"] = ds.b2 * (1 + 1e-6)
    changed = io.write_dataset(ds, tmp_path / "b.nc")
    diffs = archive.compare_netcdf(tiny_run / "results/bounds/b_curves.nc", changed, 1e-9)
    assert diffs == ["b.nc:b2: values differ beyond rtol=1e-09, atol=1e-09"]


def test_repository_has_lock_file():
    assert (ROOT / "requirements.lock").read_text().count("==") > 20


def test_compare_claims_takes_timing_claims_by_structure(tmp_path):
    """Wall-time numbers and verdicts of a timing claim may differ (noted); its keys may not."""
    def write(name, rate, verdict, timing=True):
        record = {"id": "c", "verdict": verdict, "measured": {"rate": rate}, **({"timing": True} if timing else {})}
        (tmp_path / name).write_text(json.dumps([record]))
        return tmp_path / name

    old = write("a.json", 1.0e6, "reproduced")
    assert archive.compare_claims(old, write("b.json", 2.0e6, "reproduced"), 1e-9) == []
    slower = write("c.json", 2.0e6, "not reproduced")
    assert archive.compare_claims(old, slower, 1e-9) == []
    assert archive.timing_verdict_changes(old, slower) == [
        "c.json:c: timing verdict 'reproduced' -> 'not reproduced' "
        "(a wall time on this machine; not a difference of the replication)"]
    (tmp_path / "f.json").write_text(json.dumps([{"id": "c", "verdict": "reproduced", "timing": True,
                                                   "measured": {"seconds": 1.0}}]))
    assert archive.compare_claims(old, tmp_path / "f.json", 1e-9) == ["f.json:c: measured values differ in their keys"]
    untimed = write("d.json", 1.0e6, "reproduced", timing=False)
    assert archive.compare_claims(untimed, write("e.json", 2.0e6, "reproduced", timing=False), 1e-9) == [
        "e.json:c: measured rate 1000000.0 -> 2000000.0"]
    assert archive.compare_claims(untimed, write("g.json", 1.0e6, "not reproduced", timing=False), 1e-9) == [
        "g.json:c: verdict 'reproduced' -> 'not reproduced'"]
    assert archive.timing_verdict_changes(untimed, tmp_path / "g.json") == []


def _one_variable(path, values, **attrs):
    import xarray as xr
    values = values if isinstance(values, np.ndarray) else np.asarray(values, float)  # arrays keep their dtype
    ds = xr.Dataset({"x": ("i", values, {"long_name": "x", **attrs})}, attrs={"title": "t"})
    path.parent.mkdir(parents=True, exist_ok=True)
    return io.write_dataset(ds, path, config={})


@pytest.mark.parametrize("folder,attrs,old,new,same", [
    # dimensionless: an absolute 1e-9 beside the relative 1e-9 (spread 5.3e-11)
    ("results/normal", {"units": "1"}, [1e-3, 0.0], [1e-3 + 5e-10, 4e-10], True),
    ("results/normal", {"units": "1"}, [1e-3, 0.0], [1e-3 + 5e-9, 0.0], False),
    # dimensional: the absolute part scales with the variable's largest magnitude
    ("results/normal", {"units": "m/N"}, [1.0, 1e-8], [1.0, 1e-8 + 1e-12], True),
    ("results/normal", {"units": "m/N"}, [1.0, 1e-8], [1.0 + 1e-6, 1e-8], False),
    # the DEM stage stops its relaxation at a threshold: 2e-4 (spread 2.0e-5)
    ("results/dem", {"units": "Pa"}, [1e9, 2e9], [1e9 * (1 + 1e-5), 2e9], True),
    ("results/dem", {"units": "Pa"}, [1e9, 2e9], [1e9 * (1 + 1e-3), 2e9], False),
    # a slope fitted to rounding-level errors states its own spread
    ("results/tangential", {"units": "1", "reproducible_atol": 2e-4}, [2.0], [2.0 + 5e-5], True),
    # a count that moves by its stated spread: YADE's steps by two stopping checks of 100
    ("results/dem", {"units": "1", "reproducible_atol": 200.0}, np.array([3401]), np.array([3501]), True),
    ("results/dem", {"units": "1", "reproducible_atol": 200.0}, np.array([3401]), np.array([3701]), False),
    ("results/dem", {"units": "1"}, np.array([3401]), np.array([3402]), False),  # other counts: exactly
])
def test_archive_compares_within_the_builds_spread_across_machines(tmp_path, folder, attrs, old, new, same):
    a = _one_variable(tmp_path / "a" / folder / "v.nc", old, **attrs)
    b = _one_variable(tmp_path / "b" / folder / "v.nc", new, **attrs)
    assert (archive.compare_netcdf(a, b, archive.RTOL) == []) is same


def test_claims_numbers_compare_within_their_spread_and_their_own(tmp_path):
    def write(name, value, **extra):
        (tmp_path / name).write_text(json.dumps([{"id": "c", "stage": "fastlaw", "verdict": "reproduced",
                                                  "measured": {"ratio": value}, **extra}]))
        return tmp_path / name

    assert archive.compare_claims(write("a.json", 0.5), write("b.json", 0.5 + 2e-8), archive.RTOL) == []
    assert archive.compare_claims(write("a.json", 0.5), write("b.json", 0.5 + 1e-6), archive.RTOL) == [
        "b.json:c: measured ratio 0.5 -> 0.500001"]
    own = {"reproducible_atol": 0.3}
    assert archive.compare_claims(write("a.json", 0.17, **own), write("b.json", 0.14, **own), archive.RTOL) == []
