"""The library's layers, as the package's folders show them, and its privacy rule.

* Layers (``sloshrom/__init__.py``): model → averaged → full → studies → figures; the tools
  derivation, provenance and pipeline sit on top. A module may import its own layer and those below,
  never one above (the averaged analysis does not know the full model's numerics, and so on).
* A ``_private`` name is used only in the module that defines it: no import of a private name (or
  of a private module) from another module, anywhere in the library, its notebooks, workflow scripts,
  benchmarks or tests of other modules.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "src" / "sloshrom"

#: rank of each subpackage; a module may import only ranks <= its own (the tools may import anything,
#: nothing below them may import a tool)
LAYERS = {
    "numerics": 0,
    "model": 0,
    "averaged": 1,
    "full": 2,
    "studies": 3,
    "figures": 4,
    "derivation": 5,
    "provenance": 5,
    "pipeline": 5,
    "validation": 5,
    "cli": 6,
}  # the `sloshrom` command, on top of everything


def _module_name(f: Path) -> str:
    parts = f.relative_to(PKG.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _library_modules():
    return {_module_name(f): f for f in sorted(PKG.rglob("*.py"))}


def _resolve(module: str, is_package: bool, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    package = module if is_package else module.rpartition(".")[0]
    base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _imports(tree, module=None, is_package=False):
    """(imported module, imported name or None, line) for every import statement of ``tree``."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, None, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level and module is None:
                continue
            mod = _resolve(module, is_package, node) if module else node.module or ""
            for a in node.names:
                yield mod, a.name, node.lineno


def _layer(module: str):
    parts = module.split(".")
    return LAYERS.get(parts[1]) if len(parts) > 1 else None


def _private_uses(tree, module=None, is_package=False):
    mods = _library_modules()
    bad = []
    for mod, name, line in _imports(tree, module, is_package):
        if mod.split(".")[0] != "sloshrom" or mod == module:
            continue
        if (
            any(part.startswith("_") and part not in ("__init__",) for part in mod.split(".")[1:])
            and mod != "sloshrom._version"
        ):
            bad.append(f"line {line}: import of private module {mod}")
        if name and name.startswith("_") and name != "__version__" and f"{mod}.{name}" not in mods:
            bad.append(f"line {line}: from {mod} import {name}")
    return bad


def test_layers_are_the_subpackages():
    assert {p.name for p in PKG.iterdir() if p.is_dir() and (p / "__init__.py").is_file()} == set(LAYERS)
    assert sorted(f.name for f in PKG.glob("*.py")) == ["__init__.py", "__main__.py", "_version.py"]


@pytest.mark.parametrize("module", sorted(m for m in _library_modules() if _layer(m) is not None))
def test_no_import_from_a_higher_layer(module):
    f = _library_modules()[module]
    rank = _layer(module)
    up = [
        f"line {line}: {mod}"
        for mod, _, line in _imports(ast.parse(f.read_text()), module, f.name == "__init__.py")
        if mod.split(".")[0] == "sloshrom" and _layer(mod) is not None and _layer(mod) > rank
    ]
    assert not up, f"{module} (layer {rank}) imports from a higher layer: {up}"


def test_no_private_name_crosses_a_library_module():
    bad = {}
    for module, f in _library_modules().items():
        found = _private_uses(ast.parse(f.read_text()), module, f.name == "__init__.py")
        if found:
            bad[module] = found
    assert not bad, bad


def _outside_code():
    for f in sorted((ROOT / "notebooks").glob("*.ipynb")):
        nb = json.loads(f.read_text())
        yield f, "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    for folder in ("workflow", "benchmarks", "tests"):
        for f in sorted((ROOT / folder).rglob("*.py")):
            yield f, f.read_text()


def test_no_private_name_is_used_outside_the_library():
    bad = {}
    for f, code in _outside_code():
        found = _private_uses(ast.parse(code))
        if found:
            bad[str(f.relative_to(ROOT))] = found
    assert not bad, bad


def test_the_checks_can_fail():
    # a private import across modules, and an import upwards, are both caught
    assert _private_uses(ast.parse("from sloshrom.full.simulation import _grid"))
    assert _private_uses(ast.parse("from sloshrom.averaged import branch_scan as _b")) == []
    assert _private_uses(ast.parse("from sloshrom.averaged.hopf import hopf_locus")) == []
    tree = ast.parse("from ..full.simulation import simulate")
    mods = [m for m, _, _ in _imports(tree, "sloshrom.averaged.hopf")]
    assert mods == ["sloshrom.full.simulation"] and _layer(mods[0]) > _layer("sloshrom.averaged.hopf")


#: the limits of issue 22 on a function of the numerical layers (numerics, averaged, full): its length in
#: lines (as ruff formats it) and its positional parameters; options beyond travel in a small dataclass
MAX_LINES, MAX_POSITIONAL = 80, 8
NUMERICAL_LAYERS = ("numerics", "averaged", "full")


def oversized_functions(tree) -> list[str]:
    """``name (lines, positional)`` of every function of ``tree`` past :data:`MAX_LINES` or
    :data:`MAX_POSITIONAL`."""
    out = []
    for n in ast.walk(tree):
        if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef)):
            lines = n.end_lineno - n.lineno + 1
            positional = len(n.args.posonlyargs) + len(n.args.args)
            if lines > MAX_LINES or positional > MAX_POSITIONAL:
                out.append(f"{n.name} ({lines} lines, {positional} positional)")
    return out


def test_no_function_of_the_numerical_layers_is_long_or_takes_many_positional_parameters():
    bad = {}
    for layer in NUMERICAL_LAYERS:
        for f in sorted((PKG / layer).glob("*.py")):
            found = oversized_functions(ast.parse(f.read_text()))
            if found:
                bad[str(f.relative_to(ROOT))] = found
    assert not bad, bad


def test_the_size_check_can_fail():
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_LINES))
    assert oversized_functions(ast.parse(f"def f():\n{body}\n")) == [f"f ({MAX_LINES + 1} lines, 0 positional)"]
    params = ", ".join(f"a{i}" for i in range(MAX_POSITIONAL + 1))
    assert oversized_functions(ast.parse(f"def g({params}):\n    pass\n")) == ["g (2 lines, 9 positional)"]
    assert oversized_functions(ast.parse(f"def h({params[: params.rindex(',')]}, *, opt=1):\n    pass\n")) == []
