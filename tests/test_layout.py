"""The library's layout: one face, at most 16 top-level modules, no import circle, no
private name of one subpackage imported by another, and the flat layout's old module
paths either still importing or naming their new path."""

import ast
import importlib
from pathlib import Path

import pytest

import bindercontact

ROOT = Path(bindercontact.__file__).parent
#: The top-level private modules every part of bindercontact shares (input checks with
#: the error convention, atomic file writes); any other underscore name is private to
#: its subpackage.
SHARED_PRIVATE = {"bindercontact._checks", "bindercontact._files"}
FACE = {"__version__", "bond_springs", "BondSprings", "bridge", "Bridge", "FEMRequired", "ToleranceNotMet",
        "ToleranceWarning", "ToleranceError", "CONVENTIONS"}


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(p for p in parts if p != "__init__")


MODULES = {_module_name(p): p for p in sorted(ROOT.rglob("*.py")) if p.name != "__main__.py"}


def _family(module: str) -> str:
    """The subpackage a module belongs to (``bindercontact.layer``), or the top level."""
    parts = module.split(".")
    return ".".join(parts[:2]) if f"{parts[0]}.{parts[1]}" in MODULES and len(parts) > 2 else "bindercontact"


def _imports(module: str) -> list[tuple[str, str | None]]:
    """(imported module, imported name or None) for every import statement, lazy ones included."""
    tree = ast.parse(MODULES[module].read_text())
    package = module if MODULES[module].name == "__init__.py" else module.rpartition(".")[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(alias.name, None) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{anchor}.{base}" if base else anchor
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                out.append((sub, None) if sub in MODULES else (base, alias.name))
    return [(m, n) for m, n in out if m.startswith("bindercontact")]


def test_the_face_lists_what_a_dem_code_calls():
    assert set(bindercontact.__all__) == FACE
    for name in FACE:
        assert getattr(bindercontact, name) is not None


def test_at_most_16_top_level_modules():
    top = sorted(p.name for p in ROOT.glob("*.py"))
    assert len(top) <= 16, top


def test_no_import_circle():
    graph = {m: {i for i, _ in _imports(m) if i in MODULES and i != m} for m in MODULES}
    state: dict[str, int] = {}

    def visit(m, path):
        state[m] = 1
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                raise AssertionError("import circle: " + " -> ".join(path[path.index(n):] + [n]))
            if n not in state:
                visit(n, path + [n])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])


def test_no_private_name_crosses_a_subpackage():
    crossings = []
    for m in MODULES:
        for target, name in _imports(m):
            private_module = any(p.startswith("_") for p in target.split(".")[1:]) and target not in SHARED_PRIVATE
            private_name = name is not None and name.startswith("_") and name != "__version__"
            if (private_module or private_name) and target in MODULES and _family(target) != _family(m):
                crossings.append(f"{m} imports {target}{'.' + name if name else ''}")
    assert not crossings, crossings


@pytest.mark.parametrize("old, new", sorted(bindercontact._KEPT.items()))
def test_kept_old_paths_import_the_module_that_now_holds_them(old, new):
    assert importlib.import_module(f"bindercontact.{old}") is importlib.import_module(f"bindercontact.{new}")


@pytest.mark.parametrize("old, new", sorted(bindercontact._MOVED.items()))
def test_moved_old_paths_name_their_new_path(old, new):
    with pytest.raises(ModuleNotFoundError, match=rf"bindercontact\.{old} has moved to bindercontact\.{new}"):
        importlib.import_module(f"bindercontact.{old}")
    importlib.import_module(f"bindercontact.{new}")
