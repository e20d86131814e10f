"""``bindercontact springs``: the springs of many bonds from a CSV file, one bond a row.

Each row gives E1, nu1 (particle Young's modulus and Poisson ratio), G2, nu2 (binder
shear modulus and Poisson ratio), a, h0 and either d (the paper's profile) or R (the
grains' radius); a value that is the same for every bond may be given as a flag
(``--E1 60e9``) instead of a column, never both. The output is the input's columns
followed by ``kn``, ``ks`` (N/m from Pa and m: 1/(2 C) between the centres),
``kn_error``, ``ks_error`` (relative bounds against full elasticity; ``nan``: unknown)
and ``kn_model``, ``ks_model``, computed by :func:`bindercontact.bond_springs` in one
vectorised call; floats are written with repr (they read back bit for bit). The file is
written atomically (:func:`bindercontact._files.atomic_write`): on any error nothing is
written. Errors name the row (1 = the first bond) and its line in the file.
"""

from __future__ import annotations

import argparse
import csv
import re
from pathlib import Path

import numpy as np

from bindercontact._checks import tolerance
from bindercontact._files import atomic_write
from bindercontact.errors import FEMRequired
from bindercontact.springs import bond_springs

#: The inputs of a bond, in the order the output repeats them when given as flags.
INPUTS = ("E1", "nu1", "G2", "nu2", "a", "h0")
GEOMETRY = ("d", "R")
OUTPUTS = ("kn", "ks", "kn_error", "ks_error", "kn_model", "ks_model")


def add_parser(sub, real) -> None:
    """The ``springs`` subcommand on the subparsers ``sub``; ``real`` parses a float flag."""
    p = sub.add_parser("springs", help="kn, ks of many bonds from a CSV file (one bond a row)",
                       description=__doc__, allow_abbrev=False)
    p.one_line_errors = True
    p.add_argument("--input", type=Path, required=True, metavar="BONDS.csv", help="one bond a row, with a header")
    p.add_argument("--output", type=Path, required=True, metavar="SPRINGS.csv", help="written atomically")
    for name in INPUTS + GEOMETRY:
        p.add_argument(f"--{name}", type=real, default=None, metavar=name.upper(),
                       help=f"{name} for every row (instead of a column)")
    p.add_argument("--rtol", type=_rtol, default=0.01, metavar="RTOL",
                   help="relative tolerance of each spring against full elasticity (default 0.01; 'none': the most "
                        "accurate model at table cost; with R it must be none)")
    p.add_argument("--allow-fem", action="store_true",
                   help="let FEM (seconds a contact) serve the bonds no cheaper model can")
    p.set_defaults(run=lambda args: run(args, p))


def _rtol(text: str):
    """'none' or a relative tolerance in (0, 1), as the chooser takes it."""
    if text.strip().lower() == "none":
        return None
    try:
        return tolerance("--rtol", float(text))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _read(path: Path) -> tuple[list[str], list[list[str]]]:
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    if not rows:
        raise ValueError(f"{path} is empty (allowed: a header line and one bond a row)")
    header, body = [h.strip() for h in rows[0]], [r for r in rows[1:] if any(c.strip() for c in r)]
    if not body:
        raise ValueError(f"{path} has a header and no bond (allowed: one bond a row)")
    for k, row in enumerate(body):
        if len(row) != len(header):
            raise ValueError(f"row {k + 1} (line {k + 2}) has {len(row)} fields, the header {len(header)}")
    return header, body


def _column(name, header, body, flag):
    """The values of ``name`` (a float array), from its column or its flag; None if neither."""
    if name in header and flag is not None:
        raise ValueError(f"{name} is both a column and the flag --{name} (allowed: one of them)")
    if flag is not None:
        return np.full(len(body), flag)
    if name not in header:
        return None
    j = header.index(name)
    out = np.empty(len(body))
    for k, row in enumerate(body):
        try:
            out[k] = float(row[j])
        except ValueError:
            raise ValueError(f"row {k + 1} (line {k + 2}): {name}={row[j]!r} is not a real number "
                             "(allowed: finite reals)") from None
    return out


def _rows_named(message: str) -> str:
    """The library's array positions ("at index 3", "element (3,)") as rows and lines of the file."""
    message = re.sub(r"at index (\d+)", lambda m: f"in row {int(m[1]) + 1} (line {int(m[1]) + 2})", message)
    return re.sub(r"element \((\d+),\)", lambda m: f"row {int(m[1]) + 1} (line {int(m[1]) + 2})", message)


def springs_table(header, body, flags: dict, rtol, allow_fem) -> tuple[list[str], list[list[str]]]:
    """(header, rows) of the output (module docstring) for the input's ``header`` and ``body``."""
    values = {name: _column(name, header, body, flags.get(name)) for name in INPUTS + GEOMETRY}
    missing = [n for n in INPUTS if values[n] is None]
    if missing:
        raise ValueError(f"no column or flag for {', '.join(missing)} (allowed: a column of the header or --NAME)")
    geometry = [n for n in GEOMETRY if values[n] is not None]
    if len(geometry) != 1:
        raise ValueError(f"give exactly one of d or R, as a column or a flag (got {', '.join(geometry) or 'neither'})")
    taken = [n for n in OUTPUTS if n in header]
    if taken:
        raise ValueError(f"the input already has the output column(s) {', '.join(taken)}")
    s = bond_springs(values["E1"], values["nu1"], G2=values["G2"], nu2=values["nu2"], a=values["a"],
                     h0=values["h0"], **{geometry[0]: values[geometry[0]]}, rtol=rtol, allow_fem=allow_fem)
    flagged = [n for n in INPUTS + GEOMETRY if flags.get(n) is not None]
    out_header = header + flagged + list(OUTPUTS)
    rows = []
    for k, row in enumerate(body):
        rows.append(row + [repr(float(values[n][k])) for n in flagged]
                    + [repr(float(x[k])) for x in (s.kn, s.ks, s.kn_error, s.ks_error)]
                    + [str(s.kn_model[k]), str(s.ks_model[k])])
    return out_header, rows


def run(args, parser) -> int:
    flags = {name: getattr(args, name) for name in INPUTS + GEOMETRY}
    try:
        header, body = _read(args.input)
        out_header, rows = springs_table(header, body, flags, args.rtol, args.allow_fem)
    except FEMRequired as exc:
        parser.exit(2, f"{parser.prog}: error: {_rows_named(str(exc))} (--allow-fem runs it)\n")
    except (ValueError, OSError) as exc:
        parser.exit(2, f"{parser.prog}: error: {_rows_named(str(exc))}\n")

    def write(tmp: Path) -> None:
        with open(tmp, "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(out_header)
            w.writerows(rows)

    atomic_write(args.output, write)
    print(f"{len(rows)} bonds: {args.output}")
    return 0
