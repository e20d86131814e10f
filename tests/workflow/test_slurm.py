"""The workflow through Snakemake's SLURM executor plugin on a real single-node SLURM.

`tests/workflow/slurm/cluster.sh up` brings up munged, slurmctld and slurmd on localhost from
Debian's packages (installing them when missing); the tiny config then runs with the
shipped profile `workflow/profiles/slurm`, and every output must equal that of a local run
of the same config: NetCDF files by decoded content, everything else byte for byte.

Selected only on request (`pytest -m slurm`; the default run deselects the marker). Once
selected it never skips: a cluster that cannot be brought up fails the test with the
reason. Every command runs in its own process group under a hard timeout that SIGKILLs
the group (Snakemake waits for its running jobs on SIGTERM); the cluster is torn down
at the end, cancelling any job left behind.
"""

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bindercontact.replication import archive, io
from bindercontact.replication.report import summary

from pipeline import ROOT, copy_workflow, tiny_config

pytestmark = [pytest.mark.slurm, pytest.mark.timeout(3600)]

CLUSTER = Path(__file__).resolve().parent / "slurm" / "cluster.sh"
SETUP_TIMEOUT = 300
# The tiny config is about 100 jobs (at 89: 540 s of job time, 4 min 41 s locally on 2 cores, 646-910 s
# through the test node; with the cemented scene, 1021 s with other work beside it); the node runs two at a time,
# each waiting up to one poll for its inputs. The limit is a guard against a hung cluster only.
RUN_TIMEOUT = 2400
TEARDOWN_TIMEOUT = 60
# The test cluster has no accounts; the plugin would otherwise try to guess one.
SITE_ARGS = ["--slurm-no-account"]


def run_guarded(cmd: list[str], cwd: Path, timeout: float) -> tuple[int, str, float]:
    """Run ``cmd`` in a new process group; return (exit code, output, seconds).

    On timeout the whole group is killed with SIGKILL and the test fails with the output.
    """
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    start = time.monotonic()
    with subprocess.Popen(cmd, cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, start_new_session=True) as proc:
        try:
            out, _ = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, _ = proc.communicate()
            pytest.fail(f"{' '.join(cmd)} killed after {timeout} s:\n{out}")
    return proc.returncode, out, time.monotonic() - start


@pytest.fixture(scope="module")
def cluster():
    """A single-node SLURM cluster on localhost; yields the seconds its set-up took."""
    code, out, seconds = run_guarded(["bash", str(CLUSTER), "up"], ROOT, SETUP_TIMEOUT)
    try:
        if code != 0:
            pytest.fail(f"the SLURM test cluster could not be brought up (exit {code}):\n{out}")
        yield seconds
    finally:
        down_code, down_out, _ = run_guarded(["bash", str(CLUSTER), "down"], ROOT, TEARDOWN_TIMEOUT)
        assert down_code == 0, f"tearing the SLURM test cluster down failed:\n{down_out}"


@pytest.fixture(scope="module")
def slurm_run(cluster, tmp_path_factory):
    """The tiny config through the SLURM executor: (workdir, snakemake output, seconds)."""
    work = copy_workflow(tmp_path_factory.mktemp("slurm_wf"), tiny_config())
    cmd = [sys.executable, "-m", "snakemake", "--workflow-profile", "workflow/profiles/slurm", *SITE_ARGS]
    code, out, seconds = run_guarded(cmd, work, RUN_TIMEOUT)
    assert code == 0, f"snakemake through SLURM failed (exit {code}):\n{out}"
    return work, out, seconds


def result_files(workdir: Path) -> set[Path]:
    """Every output under results/, relative to ``workdir``; logs/ and benchmarks/ (the jobs' wall
    times and memory: run-specific) excluded."""
    results = workdir / "results"
    return {p.relative_to(workdir) for p in results.rglob("*")
            if p.is_file() and not {"logs", "benchmarks"} & set(p.relative_to(results).parts)}


def test_every_job_ran_as_a_slurm_job(slurm_run, cluster, capsys):
    work, out, seconds = slurm_run
    with capsys.disabled():
        print(f"\nSLURM test cluster set-up {cluster:.1f} s, workflow run through SLURM {seconds:.1f} s")
    planned = re.findall(r"^rule (\w+):", out, flags=re.M)
    submitted = re.findall(r"has been submitted with SLURM jobid (\d+)", out)
    assert planned and len(submitted) == len(planned), out
    # The cluster's own record of this run: every job it ran under the run's name finished
    # on the local node, and they are exactly the jobs Snakemake submitted.
    run_id = re.search(r"^SLURM run ID: (\S+)", out, flags=re.M).group(1)
    squeue = subprocess.run(["squeue", "--states=all", "--noheader", "--name", run_id, "--format=%i|%T|%N"],
                            capture_output=True, text=True, timeout=30, check=True)
    states = dict((line.split("|")[0], line.split("|")[1:]) for line in squeue.stdout.split())
    assert sorted(states) == sorted(submitted)
    assert all(state == ["COMPLETED", "localhost"] for state in states.values()), states


# Figures that draw wall-clock timings (the accuracy-cost chart, the model-choice map's
# cost a contact, the DEM laws' cost against YADE's in both scenes): they differ between any two runs.
TIMING_FIGURES = {"fig_cost.png", "fig_model_choice.png", "fig_dem.png", "fig_dem_cement.png"}
# The report's pages render every claim, the wall times of timing claims included: they
# are compared through the report's claims.json (verdicts, summary, untimed numbers).
RENDERED_REPORTS = {"replication.md", "replication.html"}


def claims_of(path: Path):
    """The claim records of a claims file (a list, or the report's {"claims", "summary"}), else None."""
    data = json.loads(path.read_text())
    records = data.get("claims") if isinstance(data, dict) else data
    return records if isinstance(records, list) and all("verdict" in r for r in records) else None


def has_timing_claims(path: Path) -> bool:
    return path.suffix == ".json" and any(r.get("timing") for r in claims_of(path) or [])


def summary_inconsistent(report: dict, name: str) -> list[str]:
    """The report's verdict summary must count its own claims' verdicts."""
    consistent = report["summary"] == summary(report["claims"])
    return [] if consistent else [f"{name}: summary does not count its claims"]


def claims_equal(local: Path, remote: Path, tmp: Path) -> list[str]:
    """Differences of two claims files (a list, or the report's {"claims", "summary"}):
    verdicts and untimed numbers exactly, timing claims (wall times, whose verdicts
    depend on the machine's load) by structure; a report's summary counts its claims."""
    a, b = json.loads(local.read_text()), json.loads(remote.read_text())
    diffs = []
    if isinstance(a, dict):
        diffs += summary_inconsistent(a, local.name) + summary_inconsistent(b, remote.name)
        a, b = a["claims"], b["claims"]
    (tmp / "local.json").write_text(json.dumps(a))
    (tmp / "remote.json").write_text(json.dumps(b))
    return diffs + archive.compare_claims(tmp / "local.json", tmp / "remote.json", rtol=0.0)


def test_outputs_equal_a_local_run(slurm_run, tiny_run, tmp_path):
    work = slurm_run[0]
    files = result_files(tiny_run)
    assert files and result_files(work) == files
    for rel in sorted(files):
        if rel.suffix == ".nc":
            # every variable exactly equal (rtol = 0), wall-clock timings compared by structure
            assert archive.compare_netcdf(tiny_run / rel, work / rel, rtol=0.0) == [], rel
            ds = io.read_dataset(tiny_run / rel)
            if not any(archive.is_timing(v) for v in ds.variables.values()):
                assert io.content_hash(io.read_dataset(work / rel)) == io.content_hash(ds), rel
        elif has_timing_claims(tiny_run / rel):
            assert claims_equal(tiny_run / rel, work / rel, tmp_path) == [], rel
        elif rel.name not in TIMING_FIGURES | RENDERED_REPORTS:
            assert (work / rel).read_bytes() == (tiny_run / rel).read_bytes(), rel
