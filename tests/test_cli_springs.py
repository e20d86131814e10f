"""``bindercontact springs``: the CSV round trip equals bond_springs; bad rows are named; nothing half-written."""

import csv

import numpy as np
import pytest

from bindercontact import bond_springs
from bindercontact.cli import parser as cli

ROWS = [  # E1, G2, a, h0, d, id: asphalt-mastic bonds inside the validated box
    ("6e10", "3e8", "2e-3", "4e-5", "0.0", "b1"),
    ("5e10", "5e8", "4e-3", "4e-4", "0.5", "b2"),
    ("7e10", "1e9", "8e-3", "2e-3", "0.9", "b3"),
]


def _write(path, header, rows):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


def _read(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]


def test_round_trip_equals_bond_springs(tmp_path, capsys):
    """Columns E1, G2, a, h0, d (and a pass-through id); nu1 and nu2 as flags. The written floats read
    back to bond_springs' values bit for bit (repr)."""
    src, out = tmp_path / "bonds.csv", tmp_path / "springs.csv"
    _write(src, ["E1", "G2", "a", "h0", "d", "id"], ROWS)
    assert cli.main(["springs", "--input", str(src), "--output", str(out), "--nu1", "0.2", "--nu2", "0.4"]) == 0
    assert "3 bonds" in capsys.readouterr().out
    header, rows = _read(out)
    assert header == ["E1", "G2", "a", "h0", "d", "id", "nu1", "nu2", "kn", "ks", "kn_error", "ks_error",
                      "kn_model", "ks_model"]
    col = {h: [r[i] for r in rows] for i, h in enumerate(header)}
    f = {h: np.array([float(x) for x in col[h]]) for h in ("E1", "G2", "a", "h0", "d")}
    s = bond_springs(f["E1"], 0.2, G2=f["G2"], nu2=0.4, a=f["a"], h0=f["h0"], d=f["d"])
    for key in ("kn", "ks", "kn_error", "ks_error"):
        np.testing.assert_array_equal(np.array([float(x) for x in col[key]]), getattr(s, key))
    assert col["kn_model"] == s.kn_model.tolist() and col["id"] == ["b1", "b2", "b3"]
    assert col["nu1"] == ["0.2"] * 3


def test_sphere_gap_rows(tmp_path):
    src, out = tmp_path / "bonds.csv", tmp_path / "springs.csv"
    _write(src, ["a", "h0", "R"], [("1e-3", "0.0", "5e-3"), ("2e-3", "1e-5", "8e-3")])
    args = ["springs", "--input", str(src), "--output", str(out), "--E1", "6e10", "--nu1", "0.2", "--G2", "1e7",
            "--nu2", "0.4", "--rtol", "none"]
    assert cli.main(args) == 0
    header, rows = _read(out)
    s = bond_springs(6e10, 0.2, G2=1e7, nu2=0.4, a=np.array([1e-3, 2e-3]), h0=np.array([0.0, 1e-5]),
                     R=np.array([5e-3, 8e-3]), rtol=None)
    assert [float(r[header.index("kn")]) for r in rows] == s.kn.tolist()
    assert [r[header.index("kn_model")] for r in rows] == ["sphere_gap"] * 2
    assert [r[header.index("kn_error")] for r in rows] == ["nan"] * 2


@pytest.mark.parametrize("rows, flags, fragments", [
    ([ROWS[0], ("6e10", "3e8", "2e-3", "abc", "0.5", "b2")], [], ["row 2 (line 3)", "h0='abc'", "not a real"]),
    ([ROWS[0], ROWS[1], ("6e10", "3e8", "2e-3", "4e-5", "1.5", "b3")], [],
     ["d=1.5 in row 3 (line 4)", "allowed: d in [0.0, 1.0)"]),
    ([ROWS[0], ("6e10", "-3e8", "2e-3", "4e-5", "0.5", "b2")], [], ["G2=-300000000.0 in row 2 (line 3)",
                                                                     "allowed: G2 > 0"]),
    (ROWS, ["--E1", "6e10"], ["E1 is both a column and the flag --E1"]),
    (ROWS, ["--R", "5e-3"], ["exactly one of d or R"]),
    (ROWS, ["--rtol", "1.5"], ["--rtol=1.5 is out of range", "allowed: --rtol in (0, 1)"]),
    ([ROWS[0], ("6e10", "3e8", "2e-3", "1e-3", "0.5", "b2")], [],
     ["normal contact(s) need FEM", "first at row 2 (line 3)", "h0/a above 0.25: 1", "--allow-fem"]),
])
def test_bad_rows_are_named_and_nothing_is_written(tmp_path, capsys, rows, flags, fragments):
    src, out = tmp_path / "bonds.csv", tmp_path / "springs.csv"
    out.write_text("previous\n")
    _write(src, ["E1", "G2", "a", "h0", "d", "id"], rows)
    with pytest.raises(SystemExit) as exc:
        cli.main(["springs", "--input", str(src), "--output", str(out), "--nu1", "0.2", "--nu2", "0.4", *flags])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and all(f in err for f in fragments), err
    assert out.read_text() == "previous\n" and sorted(p.name for p in tmp_path.iterdir()) == ["bonds.csv",
                                                                                               "springs.csv"]


def test_missing_inputs_are_named(tmp_path, capsys):
    src = tmp_path / "bonds.csv"
    _write(src, ["E1", "a", "h0", "d"], [("6e10", "2e-3", "4e-5", "0.5")])
    with pytest.raises(SystemExit):
        cli.main(["springs", "--input", str(src), "--output", str(tmp_path / "o.csv")])
    assert "no column or flag for nu1, G2, nu2" in capsys.readouterr().err
    assert not (tmp_path / "o.csv").exists()
