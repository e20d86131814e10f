"""End to end: the workflow on a tiny config in a temporary folder."""

import json
import os
import re
from importlib import resources
from pathlib import Path

import pytest
import yaml

from bindercontact.replication import claims, io

from pipeline import ROOT, TINY_OVERLAY, copy_workflow, run_snakemake, tiny_config

STAGE_OUTPUTS = {
    "kernel": ["results/kernel/kernel.nc", "results/claims/claims_kernel.json", "results/figures/fig_A1.png"],
    "hfunc": ["results/hfunc/H.nc", "results/claims/claims_hfunc.json", "results/figures/fig_H.png"],
    "bounds": ["results/bounds/b_curves.nc", "results/claims/claims_bounds.json", "results/figures/fig_2.png"],
    "normal": ["results/normal/sweep.nc", "results/normal/convergence.nc", "results/normal/stability.nc",
               "results/normal/errata.nc", "results/normal/cost.nc", "results/claims/claims_normal.json",
               "results/claims/claims_normal_scheme.json", "results/claims/claims_normal_errata.json",
               "results/figures/fig_stability.png", "results/figures/fig_normal_convergence.png"],
    "tangential": ["results/tangential/sweep.nc", "results/tangential/coupling.nc",
                   "results/tangential/derivation.nc", "results/tangential/convergence.nc",
                   "results/tangential/cost.nc", "results/claims/claims_tangential.json",
                   "results/claims/claims_tangential_coupling.json",
                   "results/claims/claims_tangential_derivation.json", "results/figures/fig_coupling.png"],
    "compare": ["results/figures/fig_4.png", "results/figures/fig_4_tangential.png", "results/figures/fig_cost.png",
                "results/report/replication.md", "results/report/replication.html", "results/report/claims.json"],
    "adequacy": ["results/adequacy/adequacy.nc", "results/adequacy/tangential.nc", "results/adequacy/cost.nc",
                 "results/claims/claims_adequacy.json", "results/claims/claims_adequacy_tangential.json",
                 "results/figures/fig_adequacy.png", "results/figures/fig_adequacy_tangential.png"],
    "layer": ["results/layer/normal.nc", "results/claims/claims_layer.json", "results/figures/fig_adequacy_layer.png",
              "results/layer/tangential.nc", "results/claims/claims_layer_tangential.json",
              "results/figures/fig_adequacy_layer_tangential.png",
              "results/layer/table_validation.nc", "results/claims/claims_layer_table.json"],
    "law": ["results/law/envelope_validation.nc", "results/law/heldout.nc", "results/law/model_choice.nc",
            "results/claims/claims_law_envelope.json", "results/claims/claims_law.json",
            "results/figures/fig_model_choice.png"],
    "fastlaw": ["results/fastlaw/slice.nc", "results/fastlaw/validation.nc", "results/fastlaw/cost.nc",
                "results/fastlaw/tables/pieces/normal_16.nc", "results/fastlaw/tables/pieces/tangential_16.nc",
                "results/claims/claims_fastlaw.json", "results/claims/claims_fastlaw_cost.json",
                "results/figures/fig_fastlaw_validation.png"],
    "dvorkin": ["results/dvorkin/factors.nc", "results/dvorkin/touching.nc", "results/dvorkin/verification.nc",
                "results/claims/claims_dvorkin.json", "results/claims/claims_dvorkin_touching.json",
                "results/claims/claims_dvorkin_verification.json", "results/figures/fig_dvorkin_error.png",
                "results/figures/fig_dvorkin_touching.png", "results/figures/fig_dvorkin_verification.png"],
    "rotation": ["results/rotation/twisting.nc", "results/claims/claims_rotation.json",
                 "results/figures/fig_rotation_twisting.png", "results/benchmarks/rotation_twisting.tsv"],
    "dem": ["results/dem/stiffness.nc", "results/dem/loading.nc", "results/dem/moduli.nc",
            "results/claims/claims_dem.json", "results/figures/fig_dem.png", "results/dem/cement/bridges.nc",
            "results/dem/cement/stiffness.nc", "results/dem/cement/loading.nc", "results/dem/cement/moduli.nc",
            "results/claims/claims_dem_cement.json", "results/figures/fig_dem_cement.png",
            "results/benchmarks/dem_stiffness.tsv", "results/benchmarks/dem_loading.tsv"],
}


def test_full_run_builds_every_stage(tiny_run):
    for stage, outputs in STAGE_OUTPUTS.items():
        for out in outputs:
            assert (tiny_run / out).stat().st_size > 0, out
    judged_sets = set()
    for claims_file in sorted((tiny_run / "results/claims").glob("claims_*.json")):
        judged = json.loads(claims_file.read_text())
        (stage, claims_set), = {(c["stage"], c["set"]) for c in judged}  # one claims set a file
        judged_sets.add((stage, claims_set))
        assert {c["id"] for c in judged} == set(claims.ledger(stage, claims_set))
        assert all(c["verdict"] in claims.VERDICTS for c in judged)
        assert all("origin" in c for c in judged if c["verdict"] == "erratum"), stage
        # each verdict names the NetCDF file(s) that hold its numbers
        for c in judged:
            for path in c["evidence"].split(", "):
                assert path.startswith("results/") and path.endswith(".nc"), (c["id"], path)
                assert (tiny_run / path).is_file(), (c["id"], path)
    # every claims set of the ledger is judged
    assert judged_sets == {(e["stage"], e["set"]) for e in claims.ledger().values()}
    ds = io.read_dataset(tiny_run / "results/kernel/kernel.nc")
    assert json.loads(ds.attrs["config"])["n_linear"] == 20
    assert not list((tiny_run / "results").rglob("*.tmp"))


def test_second_run_has_nothing_to_do(tiny_run):
    proc = run_snakemake(tiny_run, "--dry-run")
    assert "Nothing to be done" in proc.stdout + proc.stderr


def planned_rules(workdir, *args) -> set[str]:
    """The rules a dry run would execute (from lines 'rule NAME:' / 'localrule NAME:')."""
    proc = run_snakemake(workdir, "--dry-run", *args)
    return set(re.findall(r"^(?:local)?rule (\w+):", proc.stdout + proc.stderr, flags=re.M)) - {"all"}


@pytest.mark.parametrize(
    "section,key,value,expected",
    [
        ("plot", "dpi", 61, "every fig_ rule"),
        ("hfunc", "n_d", 10, {"hfunc_dataset", "claims_hfunc", "fig_H", "replication_report", "used_config"}),
    ],
)
def test_config_change_reruns_only_what_depends_on_it(tiny_run, tmp_path, section, key, value, expected):
    cfg = yaml.safe_load((tiny_run / "config/config.yaml").read_text())
    cfg[section][key] = value
    alt = tmp_path / "alt.yaml"
    alt.write_text(yaml.safe_dump(cfg))
    planned = planned_rules(tiny_run, "--configfile", str(alt))
    if expected == "every fig_ rule":
        # the figures, the report that shows them, and the record of the config used
        expected = {r for r in all_rules(tiny_run) if r.startswith("fig_")} | {"replication_report", "used_config"}
        assert len(expected) >= 5
    assert planned == expected


@pytest.mark.parametrize(
    "parts,expected",
    [
        (("data", "claims", "hfunc.yaml"), {"claims_hfunc", "replication_report"}),
        (("data", "report.yaml"), {"replication_report"}),
    ],
)
def test_package_data_edit_reruns_its_readers(tiny_run, parts, expected):
    """A claims ledger or the report's findings are inputs of the rules that read them:
    an edit (here a YAML comment appended, undone afterwards) reruns those rules and what
    depends on them, no more. Snakemake compares checksums, so only a change of content counts."""
    path = Path(str(resources.files("bindercontact.replication").joinpath(*parts)))
    original, stat = path.read_bytes(), path.stat()
    try:
        path.write_bytes(original + b"\n# an edit that changes no value\n")
        assert planned_rules(tiny_run) == expected
    finally:
        path.write_bytes(original)
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))


def all_rules(workdir) -> set[str]:
    proc = run_snakemake(workdir, "--list-rules")
    return set(proc.stdout.split())


def test_nu1_change_reruns_the_scene_stages_only(tiny_run, tmp_path):
    cfg = yaml.safe_load((tiny_run / "config/config.yaml").read_text())
    cfg["scene"]["nu1"] = 0.3
    alt = tmp_path / "alt.yaml"
    alt.write_text(yaml.safe_dump(cfg))
    planned = planned_rules(tiny_run, "--configfile", str(alt))
    assert {"normal_sweep_chunk", "normal_sweep", "claims_normal", "normal_convergence", "normal_stability",
            "normal_errata", "claims_normal_scheme", "claims_normal_errata", "normal_cost",
            "tangential_sweep_chunk", "tangential_sweep", "claims_tangential",
            "tangential_derivation", "adequacy_dataset", "adequacy_cost", "fig_4",
            "fig_4_tangential", "fig_cost", "replication_report"} <= planned
    assert not planned & {"kernel_dataset", "claims_kernel", "fig_A1", "hfunc_dataset", "claims_hfunc", "fig_H",
                          "bounds_dataset", "claims_bounds", "fig_2",
                          "tangential_coupling"}  # the coupling study sweeps nu1 itself


def test_fastlaw_validation_change_reruns_it_alone(tiny_run, tmp_path):
    cfg = yaml.safe_load((tiny_run / "config/config.yaml").read_text())
    cfg["fastlaw"]["validation"]["normal"]["boxes"]["box"]["seed"] = 7
    alt = tmp_path / "alt.yaml"
    alt.write_text(yaml.safe_dump(cfg))
    assert planned_rules(tiny_run, "--configfile", str(alt)) == {
        "fastlaw_validation", "claims_fastlaw", "fig_fastlaw_validation", "replication_report", "used_config"}


def test_full_table_rebuild_is_its_own_target(tiny_run):
    """The default run builds no reference chunk and no package file; fastlaw_tables does,
    one job per piece and per chunk of reference points."""
    assert not list((tiny_run / "results/fastlaw/tables").glob("*.npz"))
    planned = run_snakemake(tiny_run, "--dry-run", "fastlaw_tables").stdout
    jobs = dict(re.findall(r"^(fastlaw_\w+)\s+(\d+)$", planned, flags=re.M))
    pieces = sum(len(t["pieces"]) for t in yaml.safe_load(
        (tiny_run / "config/config.yaml").read_text())["fastlaw"]["tables"].values())
    assert int(jobs["fastlaw_piece"]) == pieces - 2  # the slice's two pieces are built
    assert int(jobs["fastlaw_table"]) == 2 and int(jobs["fastlaw_corrected"]) == 1
    assert int(jobs["fastlaw_reference"]) > 10


def test_forcerun_of_a_stage_reruns_it_and_its_dependents(tiny_run):
    assert planned_rules(tiny_run, "--forcerun", "bounds_dataset") == {
        "bounds_dataset", "claims_bounds", "fig_2", "replication_report"}


def test_lint_is_clean(tmp_path):
    work = copy_workflow(tmp_path)
    proc = run_snakemake(work, "--lint", check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Lints for" not in proc.stdout + proc.stderr


def test_bad_config_rejected_before_any_job(tmp_path):
    cfg = tiny_config()
    cfg["bounds"]["d_max"] = 1.5
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    work = copy_workflow(tmp_path / "w" if (tmp_path / "w").mkdir() is None else tmp_path, bad)
    proc = run_snakemake(work, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "bounds.d_max = 1.5" in out and "allowed: < 1" in out
    assert "Traceback" not in out
    assert not (work / "results").exists()


def test_table_layout_mismatch_rejected_before_any_job(tmp_path):
    cfg = tiny_config()
    cfg["fastlaw"]["tables"]["normal"]["edges"] = cfg["fastlaw"]["tables"]["normal"]["edges"][:-1]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    (tmp_path / "w").mkdir()
    work = copy_workflow(tmp_path / "w", bad)
    proc = run_snakemake(work, "--dry-run", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "Traceback" not in out
    assert "fastlaw.tables.normal.edges has 17 values (allowed: one more than its 17 pieces)" in out


def test_snakemake_report_has_every_figure_with_caption(tiny_run):
    run_snakemake(tiny_run, "--report", "report.html")
    text = (tiny_run / "report.html").read_text(errors="replace")
    for fig in ("fig_A1.png", "fig_H.png", "fig_2.png"):
        assert fig in text
    for category in ("kernel: ring kernel", "hfunc: H(d)", "bounds: bounds b1, b2"):
        assert category in text


def test_tiny_config_is_an_overlay_of_only_what_it_changes():
    """Every value of the overlay differs from the main config's, every key it names exists
    there (a null removes one), so a new key of the main config reaches the tiny run."""
    main = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())

    def changes(base, over, where=""):
        for key, value in over.items():
            assert key in base, f"{where}{key} is not a key of config/config.yaml"
            if isinstance(value, dict) and isinstance(base[key], dict):
                yield from changes(base[key], value, f"{where}{key}.")
            else:
                assert value != base[key], f"{where}{key} restates the main config's value {value!r}"
                yield f"{where}{key}"

    changed = list(changes(main, yaml.safe_load(TINY_OVERLAY.read_text())))
    assert changed and tiny_config() != main
