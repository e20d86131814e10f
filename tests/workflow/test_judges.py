"""Datasets compute, judges read: no judge_* function of the stages reaches a solver, and
the builders take every parameter from the config (no defaults of their own)."""

import ast
import importlib
import inspect
import pkgutil
import textwrap
import types

import pytest

import bindercontact.replication.stages as stages

#: Modules whose use inside a judge would mean it computes instead of reading.
SOLVERS = ("bindercontact.reduced", "bindercontact.layer", "bindercontact.fem", "bindercontact.cerruti",
           "bindercontact.closed_form", "bindercontact.kernels", "bindercontact.quadrature", "bindercontact.moduli",
           "bindercontact.contact_law", "scipy")
PIPELINE = "bindercontact.replication"


def _stage_modules():
    for info in pkgutil.walk_packages(stages.__path__, prefix=f"{stages.__name__}."):
        yield importlib.import_module(info.name)


def _defined_here(module, predicate):
    return [obj for name, obj in vars(module).items()
            if predicate(name) and inspect.isfunction(obj) and obj.__module__ == module.__name__]


JUDGES = [fn for m in _stage_modules() for fn in _defined_here(m, lambda n: n.startswith("judge_"))]
BUILDERS = [fn for m in _stage_modules() for fn in _defined_here(m, lambda n: n.endswith("_dataset"))]


def _is_solver(name: str) -> bool:
    return any(name == s or name.startswith(s + ".") for s in SOLVERS)


def _solver_uses(fn, seen=None) -> list[str]:
    """Solver modules or functions that ``fn`` (or a pipeline helper it calls) refers to."""
    seen = set() if seen is None else seen
    if fn in seen:
        return []
    seen.add(fn)
    tree = ast.parse(textwrap.dedent(inspect.getsource(fn)))
    found, helpers = [], []

    def resolve(value, label):
        if isinstance(value, types.ModuleType):
            if _is_solver(value.__name__):
                found.append(f"{fn.__qualname__}: {label} ({value.__name__})")
            return value
        module = getattr(value, "__module__", None) or ""
        if _is_solver(module):
            found.append(f"{fn.__qualname__}: {label} ({module})")
        elif inspect.isfunction(value) and module.startswith(PIPELINE):
            helpers.append(value)
        return None

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [f"{fn.__qualname__}: import {a.name}" for a in node.names if _is_solver(a.name)]
        elif isinstance(node, ast.ImportFrom) and node.module and _is_solver(node.module):
            found.append(f"{fn.__qualname__}: from {node.module} import ...")
        elif isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            base = fn.__globals__.get(node.value.id)
            if isinstance(base, types.ModuleType):
                resolve(base, node.value.id)
                if base.__name__.startswith(PIPELINE) and hasattr(base, node.attr):
                    resolve(getattr(base, node.attr), f"{node.value.id}.{node.attr}")
        elif isinstance(node, ast.Name) and node.id in fn.__globals__:
            resolve(fn.__globals__[node.id], node.id)
    for helper in helpers:
        found += _solver_uses(helper, seen)
    return found


def test_every_stage_has_judges():
    assert {fn.__module__.split(".")[3] for fn in JUDGES} == {
        "kernel", "hfunc", "bounds", "normal", "tangential", "adequacy", "layer", "law", "fastlaw", "dvorkin",
        "rotation", "dem"}


@pytest.mark.parametrize("judge", JUDGES, ids=lambda f: f"{f.__module__}.{f.__name__}")
def test_judges_reach_no_solver(judge):
    assert _solver_uses(judge) == []


def test_the_check_finds_a_solver_call():
    from bindercontact.replication.stages.normal import errata

    assert _solver_uses(errata.appendix_a_variant)  # a builder's helper: it solves


@pytest.mark.parametrize("builder", BUILDERS, ids=lambda f: f"{f.__module__}.{f.__name__}")
def test_builders_have_no_defaults(builder):
    defaults = [p.name for p in inspect.signature(builder).parameters.values() if p.default is not p.empty]
    assert defaults == []
