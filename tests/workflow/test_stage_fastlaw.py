"""The fastlaw stage at tiny settings: table pieces, references, the package-data writers,
the slice rebuild, the held-out validation, the benchmark and their judges."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from bindercontact.fastlaw import corrected as co
from bindercontact.fastlaw import interpolated as ip
from bindercontact.reduced import normal, tangential
from bindercontact.replication import archive, claims, io, reproducibility
from bindercontact.replication import table_validation as tv
from bindercontact.replication.stages import fastlaw as fl
from bindercontact.replication.stages.fastlaw import rebuild
from bindercontact.replication.stages.fastlaw import tables as flt

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["fastlaw"]
BOX = {"log10_modulus_ratio": [-6, 6], "log10_h0_over_a": [-3, 1], "d": [0, 0.999], "nu1": [0, 0.499],
       "face_fraction": 0.25}
ABOVE = {**BOX, "log10_modulus_ratio": [6, 8], "log10_h0_over_a": [1, 2]}
NORMAL_REF = {"levels": 10, "order": 10}
TANGENTIAL_RES = {"order": 8, "grading": 0.5, "interior": 2, "base_levels": 8, "levels_per_decade": 1,
                  "max_levels": 12}
TINY_NORMAL = {"edges": [-1, 0, 1], "pieces": [{"n_s": 4, "n_d": 3}, {"n_s": 3, "n_d": 3}],
               "resolution": {"levels": 6, "order": 6, "grading": 0.5, "coarse": 1}}
TINY_VALIDATION = {"boxes": {"box": {"n": 4, "seed": 5, "box": BOX}}, "corners": {"d": [0.0], "nu1": [0.2]},
                   "reference": NORMAL_REF, "bound_factor": 2.0, "chunk_points": 3}


def package_piece(problem, p, path=None):
    """Piece ``p`` of the package's table rebuilt from the config's settings (optionally via NetCDF)."""
    table = CONFIG["tables"][problem]
    ds = fl.piece_dataset(problem, p, table["edges"][p:p + 2], table["pieces"][p], table["resolution"])
    if path is not None:
        io.write_dataset(ds, path, config={})
        ds = io.read_dataset(path)
    return ds


def tiny_pieces():
    return [fl.piece_dataset("normal", p, TINY_NORMAL["edges"][p:p + 2], TINY_NORMAL["pieces"][p],
                             TINY_NORMAL["resolution"]) for p in (1, 0)]


def tiny_references(problem, reference, box=BOX):
    spec = {"n": 4, "seed": 5, "box": box}
    return [fl.reference_dataset(problem, "box", c, 3, spec, reference) for c in (0, 1)]


# ----------------------------------------------------------------- tables ---
@pytest.mark.regeneration
def test_piece_round_trips_through_netcdf_and_is_the_package_piece(tmp_path):
    """Through NetCDF bit for bit (the same on every machine); against the package within the
    fast-law tables' spread over BLAS kernels (:mod:`bindercontact.replication.reproducibility`)."""
    fresh = package_piece("normal", 16)
    ds = package_piece("normal", 16, tmp_path / "piece.nc")
    io.check_metadata(ds)
    arrays = flt.table_arrays(ds)
    assert list(arrays)[:3] == ["problem", "edges", "counts"] and arrays["counts"].dtype == np.int64
    assert np.array_equal(arrays["coefficients"], flt.table_arrays(fresh)["coefficients"])
    package = ip.load_table("normal").pieces[16].ravel()
    assert np.abs(arrays["coefficients"] - package).max() <= reproducibility.FASTLAW_COEFFICIENT
    assert archive.is_timing(ds.build_seconds)


def test_reference_chunks_split_the_design_points():
    parts = tiny_references("normal", NORMAL_REF)
    pts = tv.validation_points(4, 5, BOX)
    assert [p.sizes["point"] for p in parts] == [3, 1]
    assert np.array_equal(np.concatenate([p.d.values for p in parts]), pts["d"])
    with pytest.raises(ValueError, match="chunk=2"):
        fl.reference_dataset("normal", "box", 2, 3, {"n": 4, "seed": 5, "box": BOX}, NORMAL_REF)
    corners = fl.reference_dataset("normal", "corners", 0, 10, {"edges": [-1, 0, 1], "d": [0.0], "nu1": [0.2]},
                                   NORMAL_REF)
    eps = ip.normal_variables(corners.ratio, corners.nu1, 1.0, corners.h0, corners.d, 1.0)[0]
    assert np.allclose(eps, [0.1, 1.0, 10.0], rtol=1e-14)


def test_write_table_joins_pieces_and_states_the_validated_bound(tmp_path, capsys):
    refs = tiny_references("normal", NORMAL_REF)
    path = tmp_path / "t.npz"
    table = fl.write_table(*tiny_pieces(), *refs, path=path, problem="normal", validation=TINY_VALIDATION)
    back = ip.table_from_arrays(dict(np.load(path)))
    assert back.edges.tolist() == [-1.0, 0.0, 1.0] and [c.shape for c in back.pieces] == [(4, 3), (3, 3)]
    points, ref = flt.references(refs, "normal")
    worst = tv.law_errors(back, points, ref)["error"].max()
    assert back.error_bound == tv.error_bound(worst, 2.0) and int(table["validation_points"]) == 4
    assert json.loads(str(table["validation_design"]))["corners"]["eps"] == "10**edges"
    assert "differences from the package's table" in capsys.readouterr().out


def test_write_corrected_fits_bounds_and_records(tmp_path):
    grid = {"u": {"lo": -8.0, "hi": 8.0, "n": 9}, "d": {"lo": 0.0, "hi": 0.9, "n": 3}}
    settings = {"normal": {"grid": grid | {"nu1": [0.0]}, "digits": 5, "resolution": TINY_NORMAL["resolution"]},
                "tangential": {"grid": grid | {"nu1": [0.0, 0.3]}, "digits": 5, "resolution": TANGENTIAL_RES}}
    samples = [fl.samples_dataset(p, **settings[p]) for p in ("normal", "tangential")]
    # the tangential table is the package's last piece alone (eps in [1e7, 1e8]): points above it
    refs = tiny_references("normal", NORMAL_REF) + tiny_references("tangential", TANGENTIAL_RES, ABOVE)
    t_pieces = [package_piece("tangential", 16).assign_attrs(piece=0)]
    scan = {"n": 500, "seed": 3, "box": ABOVE}
    record = fl.write_corrected(*samples, *refs, *tiny_pieces(), *t_pieces, path=tmp_path / "c.json",
                                **settings, bound_factor=1.0, scan=scan)
    for p in ("normal", "tangential"):
        fit = record[p]["fit"]
        assert fit["samples"] == 9 * 3 * len(settings[p]["grid"]["nu1"]) and fit["held_out_points"] == 4
        assert record[p]["error_bound"] >= max(fit["max_error_held_out"], fit["max_error_scan"])
        assert fit["scan_box"] == ABOVE and fit["grid"]["u"] == [-8.0, 8.0, 9]
    assert json.loads((tmp_path / "c.json").read_text()) == record


def test_corrected_differences_name_the_keys():
    a = {"normal": {"error_bound": 4e-4, "fit": {"scan_seed": 1, "digits": 5}}}
    b = {"normal": {"error_bound": 4e-4, "fit": {"scan_seed": 2, "digits": 5}}, "x": 1}
    assert flt.corrected_differences(a, b) == ["normal.fit.scan_seed", "x"]


# ------------------------------------------------------------------ slice ---
@pytest.fixture(scope="module")
def slice_ds(tmp_path_factory):
    pieces = [package_piece("normal", 16, tmp_path_factory.mktemp("s") / "n.nc"), package_piece("tangential", 16)]
    return fl.slice_dataset(*pieces, tables=CONFIG["tables"], corrected=CONFIG["corrected"])


@pytest.mark.regeneration
def test_slice_of_the_package_tables_is_rebuilt_within_the_kernels_spread(slice_ds):
    io.check_metadata(slice_ds)
    assert slice_ds.piece.values.tolist() == [16, 16]
    assert float(slice_ds.max_coefficient_difference.max()) <= reproducibility.FASTLAW_COEFFICIENT
    assert slice_ds.settings_agree.all(), slice_ds.attrs["settings_mismatch"]


def test_slice_settings_check_sees_a_changed_config():
    tables = json.loads(json.dumps(CONFIG["tables"]))
    tables["normal"]["resolution"]["levels"] = 13
    tables["tangential"]["validation"]["boxes"]["box"]["seed"] = 99
    assert rebuild.settings_mismatch("normal", tables["normal"]) == ["levels"]
    assert rebuild.settings_mismatch("tangential", tables["tangential"]) == ["validation_design"]


# ------------------------------------------------------------- validation ---
@pytest.fixture(scope="module")
def validation():
    tiny = {"boxes": {"box": {"n": 3, "seed": 7, "box": BOX}, "above": {"n": 1, "seed": 8, "box": ABOVE}}}
    return fl.validation_dataset(normal=tiny | {"reference": {"levels": 16, "order": 16}},
                                 tangential={"boxes": {"above": {"n": 2, "seed": 8, "box": ABOVE}},
                                             "reference": TANGENTIAL_RES})


def test_validation_dataset_holds_points_errors_and_bounds(validation):
    io.check_metadata(validation)
    assert validation.problem_of_point.values.tolist() == ["normal"] * 4 + ["tangential"] * 2
    assert set(validation.region.values[3:]) == {1}
    sel = validation.isel(point=slice(0, 4))
    pts = {k: sel[k].values for k in ("ratio", "h0", "d", "nu1")}
    C = ip.normal_compliance(pts["ratio"], pts["nu1"], 1.0, h0=pts["h0"], d=pts["d"], a=1.0)
    assert np.array_equal(sel.error.sel(law="interpolated"), np.abs(C / sel.C_reference - 1))
    assert float(validation.stated_bound.sel(law="corrected", problem="tangential")) == \
        co.load_correction("tangential").error_bound
    assert int(validation.table_coefficients.sel(problem="normal")) == ip.load_table("normal").metadata[
        "coefficients"].size


def test_judges_read_datasets_only(validation, slice_ds, monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("a judge called a solver")

    for module, name in ((normal, "compliance"), (normal, "compliance_with_error"), (tangential, "solve"),
                         (tangential, "compliance")):
        monkeypatch.setattr(module, name, refuse)
    records = fl.judge_fastlaw_claims(validation, slice_ds, "validation.nc", "slice.nc")
    merged = {r["id"]: r for r in claims.merge("fastlaw", records)}
    assert merged["fastlaw-interpolated-accuracy"]["verdict"] == "reproduced"
    assert merged["fastlaw-corrected-accuracy"]["verdict"] == "reproduced"
    assert "p0 = " in merged["fastlaw-corrected-accuracy"]["detail"]
    assert merged["fastlaw-table-reproducible"]["evidence"] == "slice.nc"


def test_a_point_above_the_stated_bound_is_reported(validation, slice_ds):
    bad = validation.copy(deep=True)
    bad["error"].loc[{"law": "interpolated"}] = bad.error.sel(law="interpolated").values + np.r_[[0] * 5, 1e-13]
    verdicts = {r["id"]: r for r in fl.judge_fastlaw_claims(bad, slice_ds, "v.nc", "s.nc")}
    bound = verdicts["fastlaw-interpolated-bound"]
    assert bound["verdict"] == "not reproduced" and bound["measured"]["points over the bound"] == 1
    assert "tangential: 1 of the points above" in bound["detail"]
    assert verdicts["fastlaw-interpolated-accuracy"]["verdict"] == "reproduced"  # 1e-13 is still <= 1e-10


# ------------------------------------------------------------------- cost ---
@pytest.mark.filterwarnings("ignore::bindercontact.errors.ToleranceWarning")  # the tiny reference is coarse
def test_cost_dataset_and_its_judge():
    ds = fl.cost_dataset(contacts=300, seed=1, box={**BOX, "face_fraction": 0.0}, repeats=1,
                         solver_points={"normal": 2, "tangential": 1},
                         reference={"normal": NORMAL_REF, "tangential": TANGENTIAL_RES})
    io.check_metadata(ds)
    assert ds.attrs["contains_timings"] == 1
    assert all(archive.is_timing(ds[v]) for v in ("seconds_per_point", "evaluations_per_second",
                                                  "solver_cost_ratio", "wall_all_contacts"))
    assert not archive.is_timing(ds.max_error)
    err = ds.max_error_vs_interpolated
    assert (err.sel(closed_form="best") > err.sel(closed_form="corrected")).all()
    assert float(ds.max_error.sel(problem="normal", estimate="interpolated")) < 1e-13
    records = fl.judge_cost_claims(ds, "cost.nc")
    assert [r["id"] for r in claims.merge("fastlaw", records, claims_set="cost")] == ["fastlaw-throughput"]
    assert claims.ledger("fastlaw", "cost")["fastlaw-throughput"]["timing"] is True
