"""Helpers of the pipeline tests: the repository root, the test data, the tiny config, a
workflow runner."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
#: What the tiny test config changes in config/config.yaml (:func:`tiny_config`).
TINY_OVERLAY = DATA / "tiny_overlay.yaml"


def overlay(base: dict, changes: dict) -> dict:
    """``base`` with ``changes`` laid over it: mappings merged key by key, any other value
    (lists included) replaced, and a key whose value in ``changes`` is null removed."""
    out = dict(base)
    for key, value in changes.items():
        if value is None:
            out.pop(key, None)
        elif isinstance(value, dict) and isinstance(base.get(key), dict):
            out[key] = overlay(base[key], value)
        else:
            out[key] = value
    return out


def tiny_config() -> dict:
    """The tiny test config: the main config with :data:`TINY_OVERLAY` laid over it."""
    main = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    return overlay(main, yaml.safe_load(TINY_OVERLAY.read_text()))


def write_config(config: dict, path: Path) -> Path:
    """Write ``config`` as YAML to ``path``."""
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    return path


def copy_workflow(dest: Path, config: Path | dict | None = None) -> Path:
    """Copy the Snakefile, workflow/ and config/ into ``dest``; optionally replace the config
    (a file, or a mapping written as the config file)."""
    shutil.copy(ROOT / "Snakefile", dest / "Snakefile")
    shutil.copytree(ROOT / "workflow", dest / "workflow")
    shutil.copytree(ROOT / "config", dest / "config")
    shutil.copy(ROOT / "requirements.lock", dest / "requirements.lock")
    if isinstance(config, dict):
        write_config(config, dest / "config" / "config.yaml")
    elif config is not None:
        shutil.copy(config, dest / "config" / "config.yaml")
    return dest


def run_snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    proc = subprocess.run(SNAKEMAKE + ["--cores", "2", *args], cwd=workdir, env=env,
                          capture_output=True, text=True, timeout=1800)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc
