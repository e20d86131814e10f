"""Bad configurations are rejected before any job runs, naming key, value and allowed range."""

import copy

import pytest
import yaml

from bindercontact.replication.config import ConfigError, check_config

from pipeline import ROOT

SCHEMA = ROOT / "workflow" / "schemas"
GOOD = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def mutate(path: str, value=None, delete=False) -> dict:
    cfg = copy.deepcopy(GOOD)
    *parents, leaf = path.split(".")
    node = cfg
    for p in parents:
        node = node[p]
    if delete:
        del node[leaf]
    else:
        node[leaf] = value
    return cfg


# (config, fragments the message must contain)
BAD = [
    (mutate("kernel.n_linear", "many"), ["kernel.n_linear = 'many'", "type integer"]),
    (mutate("kernel.min_gap", delete=True), ["kernel: missing key(s) min_gap"]),
    (mutate("kernel.foo", 1), ["kernel: unknown key(s) foo", "allowed: min_gap, n_linear, n_log"]),
    (mutate("stage9", {}), ["unknown key(s) stage9"]),
    (mutate("hfunc.d_max", 1.0), ["hfunc.d_max = 1.0", "allowed: < 1"]),
    (mutate("hfunc.d_max", -0.2), ["hfunc.d_max = -0.2", "allowed: > 0"]),
    (mutate("bounds.d_max", 0.0), ["bounds.d_max = 0.0", "allowed: > 0"]),
    (mutate("bounds.n_d", 1), ["bounds.n_d = 1", "allowed: >= 2"]),
    (mutate("hfunc.coarse_n", []), ["hfunc.coarse_n = []", "at least 1 items"]),
    (mutate("hfunc.coarse_n", [3, 2]), ["hfunc.coarse_n = [3, 2]", "strictly increasing"]),
    (mutate("kernel.min_gap", 0), ["kernel.min_gap = 0", "allowed: > 0"]),
    (mutate("kernel.min_gap", -1e-3), ["kernel.min_gap = -0.001", "allowed: > 0"]),
    (mutate("kernel.min_gap", 0.5), ["kernel.min_gap = 0.5", "allowed: <= 0.01"]),
    (mutate("plot.dpi", 10), ["plot.dpi = 10", "allowed: >= 50"]),
    (mutate("plot.dpi", 72.5), ["plot.dpi = 72.5", "type integer"]),
    (mutate("plot", delete=True), ["missing key(s) plot"]),
    (mutate("bounds.n_t", True), ["bounds.n_t = True", "type integer"]),
    (mutate("hfunc.n_d", 3), ["hfunc.n_d = 3", "allowed: >= 7"]),
    (mutate("hfunc.coarse_n", [0, 2]), ["hfunc.coarse_n.0 = 0", "allowed: >= 1"]),
    (mutate("bounds", "all"), ["bounds = 'all'", "type object"]),
]


def test_default_config_is_valid():
    assert check_config(copy.deepcopy(GOOD), SCHEMA) == GOOD


@pytest.mark.parametrize("cfg,fragments", BAD, ids=[f"bad{i}" for i in range(len(BAD))])
def test_bad_config_is_rejected_with_key_value_and_range(cfg, fragments):
    with pytest.raises(ConfigError) as err:
        check_config(cfg, SCHEMA)
    for frag in fragments:
        assert frag in str(err.value), (frag, str(err.value))


def test_all_problems_reported_at_once():
    cfg = mutate("plot.dpi", 10)
    cfg["kernel"]["n_log"] = 0
    with pytest.raises(ConfigError) as err:
        check_config(cfg, SCHEMA)
    assert "plot.dpi" in str(err.value) and "kernel.n_log" in str(err.value)


def test_sections_are_few_and_each_has_its_schema_file():
    """The config is nested by subject: at most 16 sections, each described by its own
    schema file (workflow/schemas/<section>.schema.yaml), no schema without a section."""
    files = {p.name[: -len(".schema.yaml")] for p in SCHEMA.glob("*.schema.yaml")} - {"definitions"}
    assert set(GOOD) == files
    assert len(GOOD) <= 16


def test_a_definition_given_by_two_schema_files_is_rejected(tmp_path):
    for path in SCHEMA.glob("*.schema.yaml"):
        (tmp_path / path.name).write_text(path.read_text())
    kernel = yaml.safe_load((tmp_path / "kernel.schema.yaml").read_text())
    twice = kernel | {"definitions": {"count": {"type": "integer"}}}  # "count" is a shared definition
    (tmp_path / "kernel.schema.yaml").write_text(yaml.safe_dump(twice))
    with pytest.raises(ValueError, match="definition 'count' is already given"):
        check_config(copy.deepcopy(GOOD), tmp_path)
