"""Faults and determinism: interrupted runs recover; two rebuilds give identical content."""

import json
import os
import signal
import subprocess
import time

import pytest

from bindercontact.replication import archive, io

from pipeline import SNAKEMAKE, copy_workflow, run_snakemake, tiny_config

TINY = tiny_config()


def running_job_log(results):
    """A log of a job that has started and not finished, if any."""
    for log in (results / "logs").glob("*.log") if (results / "logs").exists() else []:
        text = log.read_text()
        if "started" in text and "done in" not in text:
            return log
    return None


def all_outputs_valid(results):
    ncs = list(results.rglob("*.nc"))
    for nc in ncs:
        io.read_dataset(nc)  # raises on a partial or corrupt file
    for js in results.rglob("*.json"):
        json.loads(js.read_text())
    return len(ncs)


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_interrupted_run_then_rerun_completes_with_valid_outputs(tiny_run, tmp_path, sig):
    work = copy_workflow(tmp_path, TINY)
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    proc = subprocess.Popen(SNAKEMAKE + ["--cores", "1"], cwd=work, env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    while running_job_log(work / "results") is None and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    assert proc.poll() is None, "the run ended before a job could be interrupted"
    os.killpg(proc.pid, sig)
    proc.wait(timeout=60)
    # whatever is on disk under a final name is complete
    all_outputs_valid(work / "results")
    if sig == signal.SIGKILL:  # a killed snakemake cannot release its lock: the documented recovery
        run_snakemake(work, "--unlock")
    run_snakemake(work, "--rerun-incomplete")
    assert all_outputs_valid(work / "results") == len(list((tiny_run / "results").rglob("*.nc")))
    assert "Nothing to be done" in run_snakemake(work, "--dry-run").stdout


@pytest.mark.slow
def test_two_rebuilds_are_identical_in_content(tiny_run, tmp_path):
    other = copy_workflow(tmp_path, TINY)
    run_snakemake(other)
    for nc in sorted((tiny_run / "results").rglob("*.nc")):
        twin = other / nc.relative_to(tiny_run)
        # exact equality (rtol = 0) of every variable except wall-clock timings
        assert archive.compare_netcdf(nc, twin, rtol=0.0) == [], nc.name
        if not any(archive.is_timing(v) for v in io.read_dataset(nc).variables.values()):
            assert io.content_hash(io.read_dataset(nc)) == io.content_hash(io.read_dataset(twin)), nc.name
    for js in sorted((tiny_run / "results" / "claims").glob("*.json")):
        twin = other / js.relative_to(tiny_run)
        if any(c.get("timing") for c in json.loads(js.read_text())):  # wall times: by structure
            assert archive.compare_claims(js, twin, rtol=0.0) == [], js.name
        else:
            assert js.read_text() == twin.read_text(), js.name
