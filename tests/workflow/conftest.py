"""Fixtures of the pipeline tests: the tiny workflow run once per session."""

import pytest

from pipeline import copy_workflow, run_snakemake, tiny_config


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """The whole workflow on the tiny test config, run once for the session."""
    work = copy_workflow(tmp_path_factory.mktemp("wf"), tiny_config())
    run_snakemake(work)
    return work
