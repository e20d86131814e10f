"""Command-line entry: ``bindercontact <command>``.

``verify ARCHIVE``  rebuild from scratch in a temporary folder and compare with an
archive's MANIFEST; prints every difference and exits 1 if there is any.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def _verify(args) -> int:
    from .archive import verify_archive

    diffs = verify_archive(args.archive, args.workflow, rtol=args.rtol, cores=args.cores)
    for d in diffs:
        print(d)
    if diffs:
        print(f"{len(diffs)} difference(s) from {args.archive}")
        return 1
    print(f"verified: a rebuild from scratch matches {args.archive}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="bindercontact", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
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
    args = build_parser().parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
