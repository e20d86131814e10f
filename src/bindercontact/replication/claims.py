"""The claims ledger: the paper's claims as data, and their verdicts.

Each claim of the paper (an equation that states a result, a sentence that states a
number or a property, a figure) is an entry in ``data/claims/<stage>.yaml`` with

``id``            unique, e.g. ``A1-bound``;
``stage``         the pipeline stage that measures it (its topic: ``kernel``, ``normal``, ...);
``set``           optional: which of the stage's claims sets judges it, when a stage
                  has several (one per dataset); absent for the stage's main set;
``where``         where in the paper (equation, section, figure);
``statement``     what the paper says;
``paper_value``   the paper's number or property (a string when not a number);
``method``        how we measure it;
``tolerance``     what counts as agreement (a string);
``criteria``      optional: the numbers the judging code applies (tolerances, limits)
                  and, under ``at``, the points of a dataset it reads; what
                  ``tolerance`` says in words;
``explanation``   optional: what the measured numbers mean, fixed text shown with
                  the verdict; a string, or a mapping from verdict to string when the
                  reading depends on the verdict;
``origin``        optional, for errata: our reading of whether the slip is the
                  transcription's or the printed paper's;
``timing``        optional, ``true`` for a claim measured in wall-clock time (its
                  numbers, and possibly its verdict, vary with the machine);
``reproducible_atol``  optional: how far its measured numbers may move on another
                  machine, for numbers at the level of rounding (an archive's
                  comparison, :mod:`bindercontact.replication.reproducibility`).

A judge reads its datasets, measures its claims and calls :func:`judge` for each,
with the numbers only; :func:`write_claims` merges the verdicts with their
definitions and writes ``claims_<stage>.json`` (or ``claims_<stage>_<set>.json``). A
claims set must judge every claim the ledger assigns to it, and nothing else.
"""

from __future__ import annotations

import json
import math
from functools import lru_cache
from importlib import resources
from pathlib import Path

import yaml

from bindercontact.replication.io import write_text

MAIN_SET = "main"
VERDICTS = ("reproduced", "not reproduced", "erratum", "cannot be checked")
FIELDS = ("id", "stage", "where", "statement", "paper_value", "method", "tolerance")


@lru_cache(maxsize=None)
def _ledger_cached() -> tuple:
    entries = []
    folder = resources.files("bindercontact.replication").joinpath("data", "claims")
    for item in sorted(folder.iterdir(), key=lambda p: p.name):
        if item.name.endswith(".yaml"):
            for entry in yaml.safe_load(item.read_text(encoding="utf-8")) or []:
                missing = [f for f in FIELDS if f not in entry]
                if missing:
                    raise ValueError(f"claim {entry.get('id')!r} in {item.name} lacks {missing}")
                text = entry.get("explanation", "")
                if isinstance(text, dict) and not set(text) <= set(VERDICTS):
                    raise ValueError(f"claim {entry['id']!r} in {item.name}: explanation keys "
                                     f"{sorted(text)} (allowed: {', '.join(VERDICTS)})")
                if not isinstance(entry.get("criteria", {}), dict):
                    raise ValueError(f"claim {entry['id']!r} in {item.name}: criteria must be a mapping")
                entry["stage"] = str(entry["stage"])
                entry["set"] = str(entry.get("set", MAIN_SET))
                entries.append(entry)
    ids = [e["id"] for e in entries]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise ValueError(f"duplicate claim ids in the ledger: {dupes}")
    return tuple(entries)


def ledger(stage: str | None = None, claims_set: str = MAIN_SET) -> dict[str, dict]:
    """The claim definitions, by id; only those of ``stage``'s ``claims_set`` if given."""
    return {
        e["id"]: dict(e) for e in _ledger_cached()
        if stage is None or (e["stage"] == stage and e["set"] == claims_set)
    }


def _clean(value):
    """Measured values as JSON-friendly numbers (12 significant digits), lists or dicts."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    x = float(value)
    if not math.isfinite(x):
        return str(x)
    return float(f"{x:.12g}")


def definition(claim_id: str) -> dict:
    """The ledger entry of one claim."""
    entries = ledger()
    if claim_id not in entries:
        raise ValueError(f"claim {claim_id!r} is not in the ledger")
    return entries[claim_id]


def criterion(claim_id: str, name: str):
    """One of the numbers (or dataset points, ``at``) a claim's judgement applies."""
    criteria = definition(claim_id).get("criteria", {})
    if name not in criteria:
        raise ValueError(f"claim {claim_id!r} has no criterion {name!r} (allowed: {sorted(criteria)})")
    return criteria[name]


def judge(claim_id: str, measured, verdict: str, evidence, detail: str = "") -> dict:
    """A verdict on one claim: what we measured, the verdict, and the evidence file(s).

    ``evidence``: the path of the file that holds the measured numbers, or a list of
    paths when they come from several files.
    """
    if verdict not in VERDICTS:
        raise ValueError(f"verdict={verdict!r} is not allowed (allowed: {', '.join(VERDICTS)})")
    paths = [evidence] if isinstance(evidence, (str, Path)) else list(evidence)
    return {
        "id": claim_id,
        "measured": _clean(measured),
        "verdict": verdict,
        "evidence": ", ".join(str(p) for p in paths),
        "detail": detail,
    }


def agrees(measured: float, target: float, rel_tol: float) -> str:
    """``reproduced`` if ``|measured/target - 1| <= rel_tol``, else ``not reproduced``."""
    return "reproduced" if abs(measured / target - 1.0) <= rel_tol else "not reproduced"


def holds(condition: bool) -> str:
    """``reproduced`` if a stated property holds, else ``not reproduced``."""
    return "reproduced" if bool(condition) else "not reproduced"


def merge(stage: str, records: list[dict], claims_set: str = MAIN_SET) -> list[dict]:
    """Join verdicts with their ledger definitions; every claim of the set exactly once."""
    defs = ledger(stage, claims_set)
    stage = stage if claims_set == MAIN_SET else f"{stage}/{claims_set}"
    seen = [r["id"] for r in records]
    unknown = sorted(set(seen) - set(defs))
    if unknown:
        raise ValueError(f"stage {stage} judged claims not in its ledger: {unknown}")
    missing = sorted(set(defs) - set(seen))
    if missing:
        raise ValueError(f"stage {stage} left claims unjudged: {missing}")
    twice = sorted({i for i in seen if seen.count(i) > 1})
    if twice:
        raise ValueError(f"stage {stage} judged claims twice: {twice}")
    return [_joined(defs[r["id"]], r) for r in sorted(records, key=lambda r: r["id"])]


def _joined(entry: dict, record: dict) -> dict:
    """A claim's definition and its verdict; a verdict-keyed explanation reduced to the verdict's."""
    out = {**entry, **record}
    text = entry.get("explanation")
    if isinstance(text, dict):
        out["explanation"] = text.get(record["verdict"], "")
    return out


def write_claims(stage: str, records: list[dict], path: str | Path, claims_set: str = MAIN_SET) -> Path:
    """Validate and write the judged claims of one claims set as JSON (atomically)."""
    merged = merge(stage, records, claims_set)
    return write_text(json.dumps(merged, indent=2, sort_keys=True) + "\n", path)


def read_claims(paths) -> list[dict]:
    """All judged claims from the given JSON files, in file order."""
    out = []
    for p in paths:
        out.extend(json.loads(Path(p).read_text(encoding="utf-8")))
    return out
