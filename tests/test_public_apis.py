"""The library's two structural rules that tests/test_layers.py does not cover (issue 22):

* **no import circle**: the graph "module A imports module B" over ``src/sloshrom`` (every import statement,
  at module level or inside a function, except those under ``if TYPE_CHECKING:``) has no cycle;
* **public APIs only**: no code under ``src/`` or ``workflow/scripts/`` uses a private name (``_x``, not
  ``__x__``) of another package — no ``from pkg import _x``, no ``pkg._x`` on an imported module, no
  ``pkg._mod`` import, and no class overriding a private method of a base class from another package (as
  a subclass of jupyter_client's kernel manager overriding ``_async_launch_kernel`` would).
"""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

# a module's dotted name and a relative import's target, as the layering test reads them (one definition)
from test_layers import PKG, ROOT, _library_modules, _resolve


def _is_private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _type_checking_nodes(tree) -> set[int]:
    """ids of the nodes under ``if TYPE_CHECKING:`` (imports for annotations only, never executed)."""
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for child in node.body:
                skip.update(id(n) for n in ast.walk(child))
    return skip


def import_graph(modules: dict[str, Path]) -> dict[str, set[str]]:
    """module -> the sloshrom modules it imports (``from P import x`` counts P.x when that is a module)."""
    graph = {}
    for module, f in modules.items():
        tree = ast.parse(f.read_text())
        skip = _type_checking_nodes(tree)
        is_package = f.name == "__init__.py"
        deps = set()
        for node in ast.walk(tree):
            if id(node) in skip:
                continue
            if isinstance(node, ast.Import):
                deps.update(a.name for a in node.names if a.name.split(".")[0] == "sloshrom")
            elif isinstance(node, ast.ImportFrom):
                target = _resolve(module, is_package, node)
                if target.split(".")[0] != "sloshrom":
                    continue
                for a in node.names:
                    deps.add(f"{target}.{a.name}" if f"{target}.{a.name}" in modules else target)
        graph[module] = {d for d in deps if d in modules and d != module}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of ``graph`` with more than one module (Tarjan), each sorted."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_circle_in_the_library():
    """A package's ``__init__`` re-exporting its modules is not a circle unless a module imports the
    package back; every cycle found names its modules."""
    found = cycles(import_graph(_library_modules()))
    assert not found, f"import circles: {found}"


def private_uses(code: str, own: str = "sloshrom") -> list[str]:
    """Private names of packages other than ``own`` that ``code`` uses (one line each)."""
    tree = ast.parse(code)
    foreign = {}  # local name -> dotted module (or module.attr) it was bound to
    bad = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == own:
                    continue
                if any(_is_private(p) for p in a.name.split(".")):
                    bad.append(f"line {node.lineno}: import {a.name}")
                foreign[a.asname or a.name.split(".")[0]] = a.name if a.asname else a.name.split(".")[0]
        elif isinstance(node, ast.ImportFrom) and not node.level and (node.module or "").split(".")[0] != own:
            mod = node.module or ""
            if any(_is_private(p) for p in mod.split(".")):
                bad.append(f"line {node.lineno}: from {mod} import ...")
            for a in node.names:
                if _is_private(a.name):
                    bad.append(f"line {node.lineno}: from {mod} import {a.name}")
                foreign[a.asname or a.name] = f"{mod}.{a.name}"
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _is_private(node.attr):
            base = node.value
            while isinstance(base, ast.Attribute):
                base = base.value
            if isinstance(base, ast.Name) and base.id in foreign:
                bad.append(f"line {node.lineno}: {ast.unparse(node)}")
        elif isinstance(node, ast.ClassDef):
            bad += _private_overrides(node, foreign)
    return bad


def _private_overrides(cls: ast.ClassDef, foreign: dict[str, str]) -> list[str]:
    """Methods of ``cls`` that override a private attribute of a base class imported from another package."""
    bases = []
    for b in cls.bases:
        dotted = ast.unparse(b)
        head, _, rest = dotted.partition(".")
        if head in foreign:
            bases.append((foreign[head] + ("." + rest if rest else "")))
    out = []
    for target in bases:
        mod, _, attr = target.rpartition(".")
        try:
            base = getattr(importlib.import_module(mod), attr)
        except (ImportError, AttributeError):
            continue
        for item in cls.body:
            if (
                isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef))
                and _is_private(item.name)
                and hasattr(base, item.name)
            ):
                out.append(f"line {item.lineno}: {cls.name}.{item.name} overrides {target}.{item.name}")
    return out


def _code_files():
    yield from sorted(PKG.rglob("*.py"))
    yield from sorted((ROOT / "workflow").rglob("*.py"))


@pytest.mark.parametrize("path", [str(f.relative_to(ROOT)) for f in _code_files()])
def test_no_private_name_of_another_package(path):
    bad = private_uses((ROOT / path).read_text())
    assert not bad, f"{path} uses private names of other packages: {bad}"


def test_the_checks_can_fail():
    # a circle of two modules, and one through a third, are found; a chain is not a circle
    assert cycles({"a": {"b"}, "b": {"a"}}) == [["a", "b"]]
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": {"c"}, "c": set()}) == []
    # every form of private use is caught; public use and own private names are not
    assert private_uses("from jupyter_client.manager import _x")
    assert private_uses("import atexit\natexit._run_exitfuncs()")
    assert private_uses("from numba.core import _helperlib")
    assert private_uses("import numba\nnumba.core.registry.cpu_target._internal")
    assert private_uses("from argparse import ArgumentParser\nclass P(ArgumentParser):\n def _get_values(self): pass")
    assert private_uses("import os\nos.path.join('a')\nclass C:\n def _mine(self): self._y = 1") == []
    assert private_uses("from sloshrom.full import simulation\nsimulation._grid") == []  # test_layers' rule
    assert private_uses("import os\nos.__name__") == []
