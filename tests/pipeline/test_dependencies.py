"""sloshrom.pipeline.dependencies on a tiny fake checkout built in tmp_path (src/sloshrom/...)."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest

from sloshrom.pipeline.dependencies import (
    DependencyError,
    imported_modules,
    module_closure,
    module_file,
    module_sources,
    notebook_modules,
    notebook_sources,
)

#: the fake library: relative imports at one, two and three levels, an import inside a function, names
#: re-exported by the package's __init__.py, a module nobody imports
FILES = {
    "__init__.py": (
        "from .a.x import f\nfrom .b.y import g as gee\n"
        "_LAZY = {'late': 'sloshrom.lazy', 'skip': 'elsewhere.mod'}  # resolved on first use (PEP 562)\n"
    ),
    "a/__init__.py": '"""package a: documents only"""\n',
    "a/x.py": "from . import z\nfrom ..b import y\n\ndef f():\n    return z.h() + y.g()\n",
    "a/z.py": "def h():\n    from ..c.w import k  # inside a function\n    return k()\n",
    "b/__init__.py": "",
    "b/y.py": "import numpy as np\n\ndef g():\n    return 1\n",
    "c/__init__.py": "",
    "c/w.py": "from .deep.v import one\n\ndef k():\n    return one\n",
    "c/deep/__init__.py": "",
    "c/deep/v.py": "from ...model import m\none = 1\n",
    "model.py": "m = 0\n",
    "unused.py": "from .model import m\n",
    "lazy.py": "def late():\n    return 2\n",
}


def lib(*parts):
    return "src/sloshrom/" + "/".join(parts)


@pytest.fixture
def root(tmp_path):
    for rel, text in FILES.items():
        f = tmp_path / "src" / "sloshrom" / rel
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(text)
    return tmp_path


def notebook(root, *cells):
    nb = {
        "cells": [
            {
                "cell_type": "code",
                "source": c.splitlines(keepends=True),
                "metadata": {},
                "outputs": [],
                "execution_count": None,
            }
            for c in cells
        ]
        + [{"cell_type": "markdown", "source": ["import sloshrom.unused\n"], "metadata": {}}],
        "metadata": {},
        "nbformat": 4,
        "nbformat_minor": 5,
    }
    path = root / "notebooks" / "nb.ipynb"
    path.parent.mkdir(exist_ok=True)
    path.write_text(json.dumps(nb))
    return "notebooks/nb.ipynb"


def test_module_file_finds_modules_and_packages(root):
    assert module_file(root, "sloshrom.a.x") == root / lib("a", "x.py")
    assert module_file(root, "sloshrom.a") == root / lib("a", "__init__.py")
    assert module_file(root, "sloshrom.nothing") is None


def test_relative_imports_at_every_level_and_inside_functions(root):
    # x: `from . import z` (level 1, a module named by from-import), `from ..b import y` (level 2);
    # z: `from ..c.w import k` inside a function; w: `from .deep.v` ; v: `from ...model` (level 3)
    assert module_closure(root, ["sloshrom.a.x"]) == {
        "sloshrom.a.x",
        "sloshrom.a.z",
        "sloshrom.b.y",
        "sloshrom.c.w",
        "sloshrom.c.deep.v",
        "sloshrom.model",
    }
    assert module_sources(root, ["sloshrom.a.x"]) == sorted(
        [
            lib("a", "x.py"),
            lib("a", "z.py"),
            lib("b", "y.py"),
            lib("c", "w.py"),
            lib("c", "deep", "v.py"),
            lib("model.py"),
        ]
    )
    assert module_sources(root, ["sloshrom.c.deep.v"]) == [lib("c", "deep", "v.py"), lib("model.py")]


def test_names_re_exported_by_the_package_count_as_their_module(root):
    nb = notebook(root, "import sloshrom as s\n", "s.f()\n")
    assert notebook_modules(root, "import sloshrom as s\ns.f()\n") == {"sloshrom.a.x"}
    assert lib("a", "x.py") in notebook_sources(root, nb)
    assert lib("unused.py") not in notebook_sources(root, nb)  # markdown cells do not count
    assert all(not p.endswith("__init__.py") for p in notebook_sources(root, nb))
    # an alias of the re-export, from-import of the package's name
    assert notebook_modules(root, "from sloshrom import gee\n") == {"sloshrom.b.y"}
    assert notebook_sources(root, notebook(root, "from sloshrom import gee\n")) == [lib("b", "y.py")]
    # an absolute module import, and a module taken by from-import from its package
    assert notebook_modules(root, "import sloshrom.model\nfrom sloshrom.c import w\n") == {
        "sloshrom.model",
        "sloshrom.c.w",
    }
    # a name the package resolves on first use (its dict of name -> module, as sloshrom's _LAZY)
    assert notebook_modules(root, "import sloshrom as s\ns.late()\n") == {"sloshrom.lazy"}
    assert notebook_sources(root, notebook(root, "from sloshrom import late\n")) == [lib("lazy.py")]


def test_a_missing_module_is_a_dependency_error(root):
    (root / lib("b", "y.py")).write_text("from .gone import thing\n")
    with pytest.raises(DependencyError, match=r"sloshrom\.b\.gone"):
        module_sources(root, ["sloshrom.a.x"])
    with pytest.raises(DependencyError, match=r"sloshrom\.missing"):
        notebook_sources(root, notebook(root, "import sloshrom.missing\n"))


def test_the_real_library():
    """The checkout's notebooks and jobs resolve, and depend on the layers they use only."""
    root = Path(__file__).resolve().parents[2]
    fig02 = notebook_sources(root, "notebooks/fig02_modal_masses.ipynb")
    assert "src/sloshrom/model/linear_sloshing.py" in fig02
    assert not [p for p in fig02 if "/full/" in p or "/averaged/" in p]
    fig08 = notebook_sources(root, "notebooks/fig08_bifurcation_diagrams.ipynb")
    assert {"src/sloshrom/averaged/bifurcation_diagram.py", "src/sloshrom/figures/plotting.py"} <= set(fig08)
    assert "src/sloshrom/full/simulation.py" not in fig08
    # the atlas reaches the continuation through sloshrom's lazy names (s.bifurcation_curves): editing it reruns
    # the atlas (it did not, while only ``from .m import name`` re-exports counted)
    atlas = notebook_sources(root, "notebooks/atlas_bifurcations.ipynb")
    assert {"src/sloshrom/averaged/continuation.py", "src/sloshrom/numerics/continuation.py"} <= set(atlas)


def test_each_module_is_parsed_once_and_again_when_it_changes(root, monkeypatch):
    """The Snakefile asks for the closure of every notebook and job: a module is parsed once per process (the
    cache), but a module edited since (other size or mtime) is parsed again, so the inputs follow the edit."""
    from sloshrom.pipeline import dependencies

    parsed = []
    real = dependencies.imported_modules
    monkeypatch.setattr(
        dependencies,
        "imported_modules",
        lambda r, tree, module=None: parsed.append(module) or real(r, tree, module=module),
    )
    assert module_closure(root, {"sloshrom.a.x"}) == module_closure(root, {"sloshrom.a.x"})
    assert sorted(parsed) == sorted(set(parsed)) and "sloshrom.a.x" in parsed  # the second call parsed nothing
    (root / lib("a", "x.py")).write_text("from ..unused import m  # now another import\n")
    assert module_closure(root, {"sloshrom.a.x"}) == {"sloshrom.a.x", "sloshrom.unused", "sloshrom.model"}
    assert parsed.count("sloshrom.a.x") == 2


def _flat(tree: ast.Module) -> ast.Module:
    """Every import statement of ``tree`` (found by ``ast.walk``, which visits every node) in one flat body."""
    return ast.Module(body=[n for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))], type_ignores=[])


NESTED = """
import sloshrom.model.params
if X:
    from sloshrom.full import simulation
else:
    import sloshrom.full.rk4
try:
    from sloshrom.averaged import hopf
except ImportError:
    from sloshrom.averaged import stability
else:
    from sloshrom.averaged import criticality
finally:
    import sloshrom.numerics.continuation
class C:
    from sloshrom.figures import plotting
    async def f(self):
        async with a:
            import sloshrom.studies.regime_maps
while y:
    pass
else:
    import sloshrom.pipeline.config
match z:
    case 1:
        import sloshrom.derivation.cache
x = [i for i in range(3)]  # expressions hold no import
"""


def test_imports_are_found_in_every_kind_of_nested_block_as_a_full_walk_finds_them():
    """imported_modules walks statements only (not expressions): it finds the same modules as a walk of every
    node, in every kind of block, and in every module of this library."""
    root = Path(__file__).resolve().parents[2]
    tree = ast.parse(NESTED)
    found = imported_modules(root, tree)
    assert found == imported_modules(root, _flat(tree))
    assert {"sloshrom.derivation.cache", "sloshrom.pipeline.config", "sloshrom.studies.regime_maps"} <= found
    assert len(found) == 11, found  # the eleven imports of NESTED
    for f in sorted((root / "src" / "sloshrom").rglob("*.py")):
        parts = f.relative_to(root / "src").with_suffix("").parts
        mod = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        tree = ast.parse(f.read_text())
        assert imported_modules(root, tree, module=mod) == imported_modules(root, _flat(tree), module=mod), f
