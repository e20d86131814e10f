"""Archived replication artifacts and their verification.

``make_archive`` packs figures, NetCDF files, claims, the report, the config and the
lock file actually used into ``<name>.tar.gz`` with a ``MANIFEST.json`` that holds

* the sha256 of every file;
* for each NetCDF file, a content hash of the decoded arrays and attributes
  (:func:`bindercontact.io.content_hash`), which, unlike the bytes, HDF5 keeps stable;
* the git revision, the package version and the versions of the key dependencies.

``verify_archive`` rebuilds the pipeline from scratch in a temporary folder with the
archived config and compares the result with the archive: NetCDF numbers and claims'
measured numbers within the build's spread across machines
(:mod:`bindercontact.replication.reproducibility`: ``|a - b| <= rtol |b| + atol S``, S = 1
for dimensionless numbers and the variable's largest magnitude otherwise, the tolerance
by stage, raised by a variable's ``reproducible_atol``), timing datasets by structure
only, claims verdicts exactly. A timing claim
(ledger field ``timing: true``) judges a wall time, so its numbers and its verdict depend
on the machine and its load: it is compared by structure, and a change of its verdict is
returned as a note beside the differences, not as one.
"""

from __future__ import annotations

import hashlib
import io as _io
import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from importlib import metadata
from pathlib import Path
from typing import NamedTuple

import numpy as np

from bindercontact import __version__
from bindercontact._files import atomic_write
from bindercontact.replication import reproducibility
from bindercontact.replication.io import content_hash, git_revision, read_dataset

KEY_PACKAGES = ("numpy", "scipy", "xarray", "netCDF4", "matplotlib", "snakemake", "PyYAML")
PATTERNS = ("figures/*.png", "*/*.nc", "claims/*.json", "report/*")
RTOL = reproducibility.ARCHIVE.rtol


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def collect(results: Path) -> list[Path]:
    """The result files that go into an archive, sorted (archive/ and logs/ excluded)."""
    files = {p for pat in PATTERNS for p in results.glob(pat) if p.is_file()}
    return sorted(p for p in files if p.parts[-2] not in ("archive", "logs"))


def manifest(results: Path, files: list[Path], extra: dict[str, Path]) -> dict:
    """The MANIFEST: hashes of every file, content hashes of NetCDF data, provenance."""
    entries = {}
    for p in files:
        rel = p.relative_to(results.parent).as_posix()
        entries[rel] = {"sha256": sha256(p)}
        if p.suffix == ".nc":
            entries[rel]["content_sha256"] = content_hash(read_dataset(p))
    for arcname, p in extra.items():
        entries[arcname] = {"sha256": sha256(p)}
    versions = {}
    for pkg in KEY_PACKAGES:
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = "not installed"
    return {
        "bindercontact_version": __version__,
        "git_revision": git_revision(results.parent if (results.parent / ".git").exists() else None),
        "python": sys.version.split()[0],
        "packages": versions,
        "tolerance_rtol": RTOL,
        "files": entries,
    }


def installed_distributions() -> str:
    """``name==version`` of every installed distribution: the environment actually used."""
    names = {(d.metadata["Name"] or "").lower(): d.version for d in metadata.distributions()}
    return "".join(f"{n}=={v}\n" for n, v in sorted(names.items()) if n)


def make_archive(out: str | os.PathLike, results: str | os.PathLike, config: str | os.PathLike,
                 lock: str | os.PathLike) -> Path:
    """Write ``out`` (a .tar.gz) atomically with the results, the config used, the lock
    file, the installed environment and the MANIFEST."""
    out, results = Path(out), Path(results)
    out.parent.mkdir(parents=True, exist_ok=True)
    files = collect(results)
    scratch = Path(tempfile.mkdtemp(prefix=".env-", dir=out.parent))
    env_file = scratch / "environment.txt"
    env_file.write_text(installed_distributions())
    extra = {"config.yaml": Path(config), "requirements.lock": Path(lock), "environment.txt": env_file}
    man = manifest(results, files, extra)

    def write(tmp):
        with tarfile.open(tmp, "w:gz") as tar:
            for p in files:
                tar.add(p, arcname=p.relative_to(results.parent).as_posix())
            for arcname, p in extra.items():
                tar.add(p, arcname=arcname)
            data = json.dumps(man, indent=2, sort_keys=True).encode()
            info = tarfile.TarInfo("MANIFEST.json")
            info.size = len(data)
            tar.addfile(info, _io.BytesIO(data))

    try:
        return atomic_write(out, write)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def tolerance(stage: str | None, rtol: float, claims: bool = False) -> reproducibility.Tolerance:
    """The comparison's (rtol, atol) for the NetCDF numbers (or, ``claims``, the claims'
    measured numbers) of ``stage``: the stage's own
    (:data:`~bindercontact.replication.reproducibility.ARCHIVE_BY_STAGE`) or the default,
    never tighter than ``rtol``."""
    default = reproducibility.ARCHIVE_CLAIMS if claims else reproducibility.ARCHIVE
    own = reproducibility.ARCHIVE_BY_STAGE.get(stage or "", default)
    return reproducibility.Tolerance(max(own.rtol, rtol), own.atol)


def _stage_of(path: Path) -> str | None:
    """The stage of a result file: the folder under ``results/`` (None elsewhere)."""
    parts = Path(path).parts
    return parts[parts.index("results") + 1] if "results" in parts[:-1] else None


def _compare_numbers(a, b, tol: reproducibility.Tolerance, dimensionless: bool = True) -> bool:
    """Equal integers, strings and shapes; floats with |a - b| <= rtol |b| + atol S
    (S = 1 if ``dimensionless``, else the largest finite |b|); NaN equals NaN."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape:
        return False
    if a.dtype.kind in "fc" or b.dtype.kind in "fc":
        finite = np.abs(b[np.isfinite(b)]) if b.size else np.zeros(0)
        scale = 1.0 if dimensionless else (float(finite.max()) if finite.size else 0.0)
        return bool(np.allclose(a, b, rtol=tol.rtol, atol=tol.atol * scale, equal_nan=True))
    return bool(np.array_equal(a, b))


def is_timing(var) -> bool:
    """A wall-clock time (units of s) or a number derived from one: not reproducible."""
    return var.attrs.get("units") == "s" or bool(var.attrs.get("timing_derived", 0))


def _comparable(a, b) -> tuple[np.ndarray, np.ndarray]:
    """The values of two variables to compare: as floats where the variable states a
    ``reproducible_atol`` (a count such as a run's steps, which may move by it), else as stored."""
    if "reproducible_atol" in a.attrs:
        return np.asarray(a.values, dtype=float), np.asarray(b.values, dtype=float)
    return a.values, b.values


def compare_netcdf(old: Path, new: Path, rtol: float) -> list[str]:
    """Differences between two NetCDF files: variables, shapes, values (:func:`tolerance`
    of the file's stage, with ``rtol`` at least; a variable's ``reproducible_atol`` raises atol)."""
    a, b = read_dataset(old), read_dataset(new)
    tol = tolerance(_stage_of(new), rtol)
    diffs = []
    if set(a.variables) != set(b.variables):
        diffs.append(f"{new.name}: variables differ: {sorted(set(a.variables) ^ set(b.variables))}")
        return diffs
    for name in sorted(map(str, a.variables)):
        if a[name].dims != b[name].dims:
            diffs.append(f"{new.name}:{name}: dims {a[name].dims} != {b[name].dims}")
        elif is_timing(a[name]):
            continue  # wall times: compared by structure only
        elif not _compare_numbers(*_comparable(a[name], b[name]),
                                  tol._replace(atol=max(tol.atol, float(a[name].attrs.get("reproducible_atol", 0)))),
                                  dimensionless=a[name].attrs.get("units") == "1"):
            diffs.append(f"{new.name}:{name}: values differ beyond rtol={tol.rtol:g}, atol={tol.atol:g}")
    return diffs


def _flatten(value, prefix=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _flatten(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _flatten(v, f"{prefix}[{i}]")
    else:
        yield prefix, value


def _claims_by_id(path: Path) -> dict[str, dict]:
    return {c["id"]: c for c in json.loads(path.read_text())}


def compare_claims(old: Path, new: Path, rtol: float) -> list[str]:
    """Differences between two judged-claims files: verdicts exactly, numbers (dimensionless:
    ratios and relative errors) within the :func:`tolerance` of the claim's stage.

    A timing claim (ledger field ``timing: true``) measures wall time: its numbers and
    its verdict depend on the machine, so it is compared by structure only (the same
    keys); :func:`timing_verdict_changes` lists its verdict changes.
    """
    a, b = _claims_by_id(old), _claims_by_id(new)
    diffs = [f"{new.name}: claim {i} missing or new" for i in sorted(set(a) ^ set(b))]
    for cid in sorted(set(a) & set(b)):
        fa, fb = dict(_flatten(a[cid]["measured"])), dict(_flatten(b[cid]["measured"]))
        if a[cid].get("timing"):
            if set(fa) != set(fb):
                diffs.append(f"{new.name}:{cid}: measured values differ in their keys")
            continue
        if a[cid]["verdict"] != b[cid]["verdict"]:
            diffs.append(f"{new.name}:{cid}: verdict {a[cid]['verdict']!r} -> {b[cid]['verdict']!r}")
        for key in sorted(set(fa) | set(fb)):
            va, vb = fa.get(key), fb.get(key)
            tol = tolerance(a[cid].get("stage"), rtol, claims=True)
            tol = tol._replace(atol=max(tol.atol, float(a[cid].get("reproducible_atol", 0))))
            same = (_compare_numbers(va, vb, tol) if isinstance(va, float) and isinstance(vb, float)
                    else va == vb)
            if not same:
                diffs.append(f"{new.name}:{cid}: measured {key or 'value'} {va!r} -> {vb!r}")
    return diffs


def timing_verdict_changes(old: Path, new: Path) -> list[str]:
    """The timing claims whose verdict differs between two claims files (machine-dependent)."""
    a, b = _claims_by_id(old), _claims_by_id(new)
    return [f"{new.name}:{cid}: timing verdict {a[cid]['verdict']!r} -> {b[cid]['verdict']!r} "
            "(a wall time on this machine; not a difference of the replication)"
            for cid in sorted(set(a) & set(b))
            if a[cid].get("timing") and a[cid]["verdict"] != b[cid]["verdict"]]


def _rebuilt_pairs(archived_root: Path, rebuilt_root: Path, man: dict):
    for rel in sorted(man["files"]):
        if rel.startswith("results/"):
            yield rel, archived_root / rel, rebuilt_root / rel


def compare_trees(archived_root: Path, rebuilt_root: Path, man: dict, rtol: float) -> list[str]:
    """Compare every archived result file with its rebuilt counterpart."""
    diffs = []
    for rel, old, new in _rebuilt_pairs(archived_root, rebuilt_root, man):
        if not new.exists():
            diffs.append(f"{rel}: not rebuilt")
        elif rel.endswith(".nc"):
            diffs += compare_netcdf(old, new, rtol)
        elif rel.startswith("results/claims/"):
            diffs += compare_claims(old, new, rtol)
    return diffs


def timing_notes(archived_root: Path, rebuilt_root: Path, man: dict) -> list[str]:
    """The machine-dependent verdict changes of the archived claims files."""
    return [note for rel, old, new in _rebuilt_pairs(archived_root, rebuilt_root, man)
            if rel.startswith("results/claims/") and new.exists()
            for note in timing_verdict_changes(old, new)]


def rebuild(workflow_root: Path, config: Path, dest: Path, cores: int = 2) -> None:
    """Run the whole workflow from scratch in ``dest`` with ``config``."""
    shutil.copy(workflow_root / "Snakefile", dest / "Snakefile")
    shutil.copytree(workflow_root / "workflow", dest / "workflow")
    shutil.copy(workflow_root / "requirements.lock", dest / "requirements.lock")
    (dest / "config").mkdir()
    shutil.copy(config, dest / "config" / "config.yaml")
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--cores", str(cores), "all"],
                          cwd=dest, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"the rebuild failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")


class Verification(NamedTuple):
    """The outcome of :func:`verify_archive`: differences (empty: verified) and notes."""

    differences: list[str]
    timing_notes: list[str]


def verify_archive(archive: str | os.PathLike, workflow_root: str | os.PathLike, rtol: float | None = None,
                   cores: int = 2) -> Verification:
    """Rebuild from scratch and list every difference from the archive (empty: verified),
    and, as notes, the timing claims whose machine-dependent verdict changed."""
    archive, workflow_root = Path(archive), Path(workflow_root)
    with tempfile.TemporaryDirectory(prefix="bindercontact-verify-") as tmp:
        tmp = Path(tmp)
        unpacked, rebuilt = tmp / "archive", tmp / "rebuild"
        unpacked.mkdir()
        rebuilt.mkdir()
        with tarfile.open(archive) as tar:
            tar.extractall(unpacked, filter="data")
        man = json.loads((unpacked / "MANIFEST.json").read_text())
        diffs = [f"{rel}: sha256 mismatch inside the archive" for rel, e in man["files"].items()
                 if sha256(unpacked / rel) != e["sha256"]]
        rebuild(workflow_root, unpacked / "config.yaml", rebuilt, cores)
        rtol = rtol if rtol is not None else man["tolerance_rtol"]
        return Verification(diffs + compare_trees(unpacked, rebuilt, man, rtol),
                            timing_notes(unpacked, rebuilt, man))
