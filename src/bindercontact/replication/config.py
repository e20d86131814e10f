"""Validation of the workflow configuration, with messages a user can act on.

The schema fixes types, ranges and allowed keys: one file per top-level section
(``workflow/schemas/<section>.schema.yaml``) and the definitions they share
(``definitions.schema.yaml``), joined by :func:`load_schema`. :func:`check_config` applies
it and the checks a JSON schema cannot express (grids sorted, ranges non-empty). Every
problem is reported with the key, the value and what is allowed, all at once, before any
job runs.
"""

from __future__ import annotations

from pathlib import Path

import jsonschema
import yaml


class ConfigError(ValueError):
    """The configuration is invalid; the message lists every problem."""


_ALLOWED = {
    "minimum": ">= {}",
    "maximum": "<= {}",
    "exclusiveMinimum": "> {}",
    "exclusiveMaximum": "< {}",
    "minItems": "at least {} items",
    "maxItems": "at most {} items",
    "type": "type {}",
    "enum": "one of {}",
}


def _describe(err: jsonschema.ValidationError) -> str:
    key = ".".join(str(p) for p in err.absolute_path) or "<top level>"
    if err.validator == "required":
        missing = [k for k in err.validator_value if k not in (err.instance or {})]
        return f"{key}: missing key(s) {', '.join(missing)}"
    if err.validator == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        return f"{key}: unknown key(s) {', '.join(extra)} (allowed: {', '.join(allowed)})"
    template = _ALLOWED.get(err.validator)
    allowed = template.format(err.validator_value) if template else err.message
    return f"{key} = {err.instance!r} is not allowed (allowed: {allowed})"


def _grid_problems(cfg, path="") -> list[str]:
    """Numeric lists must be strictly increasing; ranges need min < max (or lo < hi)."""
    out = []
    if isinstance(cfg, dict):
        for lo, hi in (("min", "max"), ("lo", "hi")):
            if {lo, hi} <= set(cfg) and all(isinstance(cfg[k], (int, float)) for k in (lo, hi)):
                if not cfg[lo] < cfg[hi]:
                    out.append(f"{path}: {lo} = {cfg[lo]!r} must be below {hi} = {cfg[hi]!r}")
        for k, v in cfg.items():
            out.extend(_grid_problems(v, f"{path}.{k}" if path else str(k)))
    elif isinstance(cfg, list) and cfg and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in cfg):
        if any(b <= a for a, b in zip(cfg, cfg[1:])):
            out.append(f"{path} = {cfg!r} is not allowed (allowed: a strictly increasing list)")
    return out


#: The file of the definitions that the section schemas share.
DEFINITIONS = "definitions.schema.yaml"
_SUFFIX = ".schema.yaml"


def load_schema(schema_dir: str | Path) -> dict:
    """One JSON schema (draft 7) of the whole config from the folder of section schemas:
    each ``<section>.schema.yaml`` describes the config section ``<section>`` (every
    section is required, no other is allowed); the ``definitions`` of every file,
    :data:`DEFINITIONS` included, are joined at the top, where ``#/definitions/<name>``
    resolves. A definition given by two files is an error."""
    folder = Path(schema_dir)
    shared = yaml.safe_load((folder / DEFINITIONS).read_text(encoding="utf-8"))
    definitions = dict(shared.get("definitions", {}))
    sections = {}
    for path in sorted(folder.glob(f"*{_SUFFIX}")):
        if path.name == DEFINITIONS:
            continue
        schema = yaml.safe_load(path.read_text(encoding="utf-8"))
        for name, definition in schema.pop("definitions", {}).items():
            if name in definitions:
                raise ValueError(f"{path.name}: definition {name!r} is already given (allowed: one file a name)")
            definitions[name] = definition
        sections[path.name[: -len(_SUFFIX)]] = schema
    return {
        "$schema": "http://json-schema.org/draft-07/schema#",
        "description": "Configuration of the bindercontact replication workflow.",
        "type": "object",
        "additionalProperties": False,
        "required": list(sections),
        "properties": sections,
        "definitions": definitions,
    }


def check_config(config: dict, schema_dir: str | Path) -> dict:
    """Validate ``config`` against the section schemas in ``schema_dir``
    (:func:`load_schema`); raise :class:`ConfigError` listing every problem found."""
    schema = load_schema(schema_dir)
    validator = jsonschema.Draft7Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path)))
    problems = [_describe(e) for e in errors]
    if not problems:
        problems = _grid_problems(config)
    if problems:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(problems))
    return config
