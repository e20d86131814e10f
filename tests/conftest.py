"""Shared fixtures: the repository root and a runner for the workflow in a temp folder."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def copy_workflow(dest: Path, config: Path | None = None) -> Path:
    """Copy the Snakefile, workflow/ and config/ into ``dest``; optionally replace the config."""
    shutil.copy(ROOT / "Snakefile", dest / "Snakefile")
    shutil.copytree(ROOT / "workflow", dest / "workflow")
    shutil.copytree(ROOT / "config", dest / "config")
    shutil.copy(ROOT / "requirements.lock", dest / "requirements.lock")
    if config is not None:
        shutil.copy(config, dest / "config" / "config.yaml")
    return dest


def run_snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    proc = subprocess.run(SNAKEMAKE + ["--cores", "2", *args], cwd=workdir, env=env,
                          capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """The whole workflow on the tiny test config, run once for the session."""
    work = copy_workflow(tmp_path_factory.mktemp("wf"), ROOT / "tests" / "data" / "tiny_config.yaml")
    run_snakemake(work)
    return work
