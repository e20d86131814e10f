"""Command-line entry: ``bindercontact <command>``.

``normal``      the normal contact law of a particle-binder joint: the closed forms
                (42), (39), (31), the accurate solution of eq. (7) with its error
                estimate, the interpolated law and the corrected closed form with
                their error bounds, the spring stiffness between particle centres,
                and the modelling error (with ``--nu2 --fem``: by finite elements);
                with ``--nu2 NU2 --rtol RTOL`` the cheapest model whose error
                bound meets RTOL, and why (:mod:`bindercontact.cli.chosen`).
``tangential``  the tangential contact law: the closed forms (43), (41), (35), the
                accurate solution of eqs. (10)-(14), the interpolated and corrected
                laws of the vector model with their error bounds, and the spring
                stiffness; ``--nu2 NU2 --rtol RTOL`` as for ``normal``.
``springs``     the springs kn, ks of many bonds, one a row of a CSV file, with their
                error bounds and models (:mod:`bindercontact.cli.springs`).
``verify ARCHIVE``  rebuild from scratch in a temporary folder and compare with an
archive's MANIFEST; prints every difference and exits 1 if there is any (a
changed verdict of a timing claim, a wall time, is printed as a note).

Inputs are in any consistent units (SI: Pa, m; compliances then in m/N, stiffnesses
in N/m). ``bindercontact normal --help`` gives the conventions.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import textwrap
from pathlib import Path

from bindercontact import contact_law
from bindercontact._checks import tolerance
from bindercontact.cli import springs as cli_springs
from bindercontact.cli.chosen import format_chosen
from bindercontact.cli.grains import GAP_TEXT, GRAIN_KEYS, format_grains
from bindercontact.cli.laws import (
    NORMAL_KEYS,
    TANGENTIAL_KEYS,
    TANGENTIAL_MODELS,
    UNITS,
    format_normal,
    format_tangential,
)
from bindercontact.conventions import CONVENTIONS
from bindercontact.errors import FEMRequired
from bindercontact.grains import law as grain_law

#: Entries of :data:`bindercontact.conventions.CONVENTIONS` in each command's help.
NORMAL_CONVENTIONS = ("units", "h(r)", "delta", "C", "DEM spring", "E1 (particle)", "E2 (binder)")
TANGENTIAL_CONVENTIONS = ("units", "h(r)", "delta", "C", "DEM spring", "G1, G2")

#: Notes of the help text that concern this command line, after the conventions.
NORMAL_NOTES = """\
  --units consistent prints generic unit labels. --nu2 (optional), the binder's
  Poisson ratio, prints its shear and Young's moduli; with --fem the joint is also
  solved as full axisymmetric elasticity (binder bulging at its free edge and
  interface shear included) and the error of eqs. (7) and (42) is computed for
  these inputs.
"""

TANGENTIAL_NOTES = """\
  --units consistent prints generic unit labels. The models omit the normal
  displacement a tangential traction causes and any coupling to the normal
  problem, as the paper does.
"""

#: The flags of the paper's binder profile: required without --R, h0 optional and d refused with it.
GEOMETRY_FLAGS = ("h0", "d")

__all__ = ["NORMAL_KEYS", "TANGENTIAL_KEYS", "GRAIN_KEYS", "UNITS", "build_parser", "format_normal",
           "format_tangential", "main"]

_NP_SCALAR = re.compile(r"np\.float64\(([^()]*)\)")


def _plain(message: str) -> str:
    """A library message with numpy scalar reprs shown as plain numbers."""
    return _NP_SCALAR.sub(r"\1", message)


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors can be one line (``one_line_errors = True``)."""

    one_line_errors = False

    def error(self, message):
        if not self.one_line_errors:
            super().error(message)
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


class _Once(argparse.Action):
    """Store an option's value, refusing the option a second time (argparse keeps the last)."""

    def __call__(self, parser, namespace, values, option_string=None):
        given = namespace.__dict__.setdefault("_given", set())
        if self.dest in given:
            parser.error(f"{option_string} is given twice (allowed: each option once)")
        given.add(self.dest)
        setattr(namespace, self.dest, values)


def _real(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a real number (allowed: finite reals)") from None


def _rtol(text: str) -> float:
    """--rtol: a relative tolerance in (0, 1) (:func:`bindercontact._checks.tolerance`)."""
    try:
        return tolerance("rtol", _real(text))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _conventions_help(symbols, notes: str) -> str:
    """The entries ``symbols`` of :data:`bindercontact.conventions.CONVENTIONS`, then ``notes``."""
    meaning = dict(CONVENTIONS)
    lines = ["conventions (Zhu, Chang & Rish 1996):"]
    for symbol in symbols:
        lines += textwrap.wrap(meaning[symbol], width=88, initial_indent=f"  {symbol:<15}",
                               subsequent_indent=" " * 17, break_on_hyphens=False, break_long_words=False)
    return "\n".join(lines) + "\n\n" + notes


def _keys_help(keys: dict) -> str:
    return ("--json prints one JSON object with the keys\n"
            + "\n".join(f"  {key:<42}{text}" for key, text in keys.items())
            + "\nwith --R (two bonded grains) the keys\n"
            + "\n".join(f"  {key:<42}{text}" for key, text in GRAIN_KEYS.items()))


def _law_parser(sub, name, help_text, conventions_text, keys, law_args):
    p = sub.add_parser(name, help=help_text, description=help_text, allow_abbrev=False,
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       epilog="\n".join([conventions_text, _keys_help(keys)]))
    p.one_line_errors = True
    p.set_defaults(law_parser=p)
    for flag, text in law_args:
        # h0 and d describe the paper's profile; with --R (grains) h0 is optional and d derived
        p.add_argument(f"--{flag}", type=_real, action=_Once, required=flag not in GEOMETRY_FLAGS, default=None,
                       metavar=flag.upper(), help=text)
    p.add_argument("--R", type=_real, action=_Once, default=None, metavar="R",
                   help="grain radius: the law of two bonded spheres (a <= R), h0 = 0 (touching grains, with "
                        "Dvorkin's contact-cement factor beside it) unless --h0 is given, d = a^2/(2 R h0) derived")
    p.add_argument("--gap", choices=tuple(GAP_TEXT), action=_Once, default="sphere",
                   help="with --R, the half-gap: " + "; ".join(f"{k}: {v}" for k, v in GAP_TEXT.items()))
    p.add_argument("--units", choices=tuple(UNITS), action=_Once, default="SI",
                   help="unit labels of the text output: SI (Pa, m, m/N, N/m; default) or consistent")
    p.add_argument("--json", action="store_true", help="print one JSON object (keys below) instead of text")
    return p


def _geometry(args, parser, refused: dict) -> bool:
    """True when the command serves two bonded grains (--R); checks the geometry flags.

    ``refused``: option name -> whether it was given, for the options --R does not take.
    """
    if args.R is None:
        missing = [f"--{flag}" for flag in GEOMETRY_FLAGS if getattr(args, flag) is None]
        if missing:
            parser.error(f"the following arguments are required: {', '.join(missing)} (or --R for two bonded grains)")
        if args.gap != "sphere":
            parser.error(f"--gap {args.gap} needs --R, the grain radius")
        return False
    if args.d is not None:
        parser.error("--d is derived from the grains with --R (d = a^2/(2 R h0)); give --h0 instead")
    given = [name for name, was_given in refused.items() if was_given]
    if given:
        parser.error(f"{', '.join(given)} cannot be combined with --R (the grain law has no such option)")
    if args.h0 is None:
        args.h0 = 0.0
    return True


def _run_grains(args, parser, compute) -> int:
    return _run_law(args, parser, compute, lambda law, units: format_grains(law, UNITS[units]))


def _run_law(args, parser, compute, fmt) -> int:
    try:
        law = {"command": args.command, **compute(args).as_dict()}
    except (ValueError, ImportError) as exc:  # ImportError: an optional package (fem, rockphysics extras)
        hint = " (on the command line: --allow-fem)" if isinstance(exc, FEMRequired) else ""
        parser.exit(2, f"{parser.prog}: error: {_plain(str(exc))}{hint}\n")
    if args.json:
        law["units"] = UNITS[args.units]
        print(json.dumps(law, indent=2))
    else:
        sys.stdout.write(fmt(law, args.units))
    return 0


def _rtol_argument(p) -> None:
    p.add_argument("--rtol", type=_rtol, action=_Once, default=None, metavar="RTOL",
                   help="serve the cheapest model (closed form, corrected, interpolated, edge-aware binder model, "
                        "FEM with --allow-fem) whose relative error bound against full elasticity is <= RTOL; "
                        "needs --nu2")
    p.add_argument("--allow-fem", action="store_true",
                   help="with --rtol: let FEM (seconds) serve where no cheaper model meets RTOL")


def _allow_fem_needs_rtol(args, parser) -> None:
    if args.allow_fem and args.rtol is None:
        parser.error("--allow-fem is used with --rtol only (it lets FEM serve where no cheaper model meets RTOL)")


def _run_chosen(args, parser, compute) -> int:
    if args.nu2 is None:
        parser.error("--rtol needs --nu2, the binder's Poisson ratio (allowed: -1 < nu2 < 0.5): without it the "
                     "modelling error is unknown")
    return _run_law(args, parser, compute, lambda law, units: format_chosen(law, units, UNITS[units]))


def _verify(args) -> int:
    from bindercontact.replication.archive import verify_archive

    if not args.archive.is_file():
        print(f"bindercontact verify: archive={str(args.archive)!r} does not exist "
              "(allowed: a results/archive/NAME.tar.gz made by the pipeline)", file=sys.stderr)
        return 2
    if not (args.workflow / "Snakefile").is_file():
        print(f"bindercontact verify: --workflow={str(args.workflow)!r} holds no Snakefile "
              "(allowed: the repository root)", file=sys.stderr)
        return 2
    diffs, notes = verify_archive(args.archive, args.workflow, rtol=args.rtol, cores=args.cores)
    for line in diffs + notes:
        print(line)
    if diffs:
        print(f"{len(diffs)} difference(s) from {args.archive}")
        return 1
    print(f"verified: a rebuild from scratch matches {args.archive}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="bindercontact", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    normal_help = _conventions_help(NORMAL_CONVENTIONS, NORMAL_NOTES)
    n = _law_parser(sub, "normal", "normal compliance and spring stiffness of a particle-binder joint",
                    normal_help, NORMAL_KEYS, [
                        ("E1", "particle Young's modulus"), ("nu1", "particle Poisson ratio, -1 < nu1 < 0.5"),
                        ("E2", "binder constrained (oedometric) modulus"), ("a", "radius of the bonded area"),
                        ("h0", "binder thickness on the axis, particle to mid-plane"),
                        ("d", "shape parameter of eq. (1), 0 <= d < 1"),
                    ])
    n.add_argument("--nu2", type=_real, action=_Once, default=None, metavar="NU2",
                   help="binder Poisson ratio, -1 < nu2 < 0.5 (optional)")
    n.add_argument("--fem", action="store_true",
                   help="also solve the joint by finite elements (needs --nu2; a second or two)")
    _rtol_argument(n)

    def normal_run(args):
        if _geometry(args, n, {"--nu2": args.nu2 is not None, "--fem": args.fem, "--rtol": args.rtol is not None,
                               "--allow-fem": args.allow_fem}):
            return _run_grains(args, n, lambda a: grain_law.normal_grain_law(a.E1, a.nu1, a.E2, a.R, a.a, a.h0,
                                                                             a.gap))
        if args.fem and args.nu2 is None:
            n.error("--fem needs --nu2, the binder's Poisson ratio (allowed: -1 < nu2 < 0.5)")
        if args.fem and args.rtol is not None:
            n.error("--fem cannot be combined with --rtol (with --rtol the law picks its model, FEM "
                    "with --allow-fem where no cheaper one meets RTOL; without it, --fem adds the FEM check)")
        _allow_fem_needs_rtol(args, n)
        if args.rtol is not None:
            return _run_chosen(args, n, lambda a: contact_law.normal(a.E1, a.nu1, a.E2, h0=a.h0, d=a.d, a=a.a,
                                                                      nu2=a.nu2, rtol=a.rtol,
                                                                      allow_fem=a.allow_fem))
        return _run_law(args, n, lambda a: contact_law.normal_law(a.E1, a.nu1, a.E2, a=a.a, h0=a.h0, d=a.d,
                                                                  nu2=a.nu2, with_fem=a.fem), format_normal)

    n.set_defaults(run=normal_run)

    tangential_help = _conventions_help(TANGENTIAL_CONVENTIONS, TANGENTIAL_NOTES)
    t = _law_parser(sub, "tangential", "tangential compliance and spring stiffness of a particle-binder joint",
                    tangential_help, TANGENTIAL_KEYS, [
                        ("G1", "particle shear modulus"), ("nu1", "particle Poisson ratio, -1 < nu1 < 0.5"),
                        ("G2", "binder shear modulus"), ("a", "radius of the bonded area"),
                        ("h0", "binder thickness on the axis, particle to mid-plane"),
                        ("d", "shape parameter of eq. (1), 0 <= d < 1"),
                    ])
    t.add_argument("--model", choices=tuple(TANGENTIAL_MODELS), action=_Once, default="vector",
                   help="vector: both traction components, full Cerruti tensor (default); "
                        "scalar: eq. (12) as posed")
    t.add_argument("--nu2", type=_real, action=_Once, default=None, metavar="NU2",
                   help="binder Poisson ratio, -1 < nu2 < 0.5 (used with --rtol)")
    _rtol_argument(t)

    def tangential_run(args):
        refused = {"--nu2": args.nu2 is not None, "--rtol": args.rtol is not None,
                   "--model scalar": args.model != "vector", "--allow-fem": args.allow_fem}
        if _geometry(args, t, refused):
            return _run_grains(args, t, lambda a: grain_law.tangential_grain_law(a.G1, a.nu1, a.G2, a.R, a.a,
                                                                                 a.h0, a.gap))
        _allow_fem_needs_rtol(args, t)
        if args.rtol is not None:
            return _run_chosen(args, t, lambda a: contact_law.tangential(a.G1, a.nu1, a.G2, h0=a.h0, d=a.d, a=a.a,
                                                                          nu2=a.nu2, rtol=a.rtol,
                                                                          allow_fem=a.allow_fem))
        if args.nu2 is not None:
            t.error("--nu2 is used with --rtol only (the tangential law without a tolerance needs no nu2)")
        return _run_law(args, t, lambda a: contact_law.tangential_law(a.G1, a.nu1, a.G2, a=a.a, h0=a.h0, d=a.d,
                                                                          model=a.model),
                        format_tangential)

    t.set_defaults(run=tangential_run)

    cli_springs.add_parser(sub, _real)

    v = sub.add_parser("verify", help="rebuild from scratch and compare with an archive")
    v.add_argument("archive", type=Path, help="results/archive/NAME.tar.gz")
    v.add_argument("--workflow", type=Path, default=Path("."),
                   help="folder holding the Snakefile, workflow/ and requirements.lock (default: .)")
    v.add_argument("--rtol", type=float, default=None,
                   help="relative tolerance for numbers (default: the archive's, 1e-9)")
    v.add_argument("--cores", type=int, default=2)
    v.set_defaults(run=_verify)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:
        # the law commands report unknown options on one line, as their other errors
        getattr(args, "law_parser", parser).error(f"unrecognized arguments: {' '.join(extra)}")
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
