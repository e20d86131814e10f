"""Number and table formatting shared by the command line's text reports."""

from __future__ import annotations


def sig6(x) -> str:
    """``x`` to 6 significant digits."""
    return f"{x:.6g}"


def rows(pairs, width: int = 52) -> list[str]:
    """Two-column lines, indented by two spaces, the first column ``width`` wide."""
    return [f"  {label:<{width}}{value}" for label, value in pairs]


def unit_suffixes(labels: dict) -> tuple[str, str, str, str]:
    """The " unit" suffixes of a modulus, a length, a compliance and a stiffness from unit labels."""
    return tuple(f" {labels[key]}" for key in ("modulus", "length", "compliance", "stiffness"))
