"""Which files of the library a workflow job depends on, so that a library change reruns exactly the jobs
that use the changed code.

A job runs either a notebook or a library module (a job function of :mod:`sloshrom.pipeline.jobs`). Its
dependencies are the library modules it imports, followed transitively through the imports inside those
modules (at module level or inside functions, absolute or relative). For a name taken from the package
itself (``import sloshrom as s; s.fixed_points``, ``from sloshrom import Params``) the module that defines
the name counts (as re-exported by ``sloshrom/__init__.py``), not ``__init__.py``; the same holds for the
``__init__.py`` of a subpackage, which only documents it.

Every function takes the checkout's root (the folder holding ``src/sloshrom``) and returns paths relative
to it, sorted, so that the rule inputs do not depend on where the checkout lies.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

__all__ = [
    "module_file",
    "imported_modules",
    "package_exports",
    "notebook_code",
    "notebook_modules",
    "module_closure",
    "module_sources",
    "notebook_sources",
    "DependencyError",
]

PACKAGE = "sloshrom"

#: (root, file, module, mtime, size) -> the ``sloshrom`` modules the file imports (:func:`module_closure` parses each
#: module once per process: the Snakefile asks for the closure of some 35 notebooks and jobs, which share
#: most modules, and parsing them again for each cost ~3 s of every Snakemake start)
_IMPORTS: dict = {}


class DependencyError(LookupError):
    """A notebook or module imports a ``sloshrom`` module that does not exist."""


def module_file(root, dotted: str) -> Path | None:
    """The source file of module ``dotted`` (``sloshrom.a.b``) in the checkout ``root``: ``a/b.py`` or,
    for a package, ``a/b/__init__.py``; None if there is none."""
    parts = dotted.split(".")
    base = Path(root, "src", *parts)
    for f in (base.with_suffix(".py"), base / "__init__.py"):
        if f.is_file():
            return f
    return None


def _is_package(root, dotted: str) -> bool:
    f = module_file(root, dotted)
    return f is not None and f.name == "__init__.py"


def _statements(tree: ast.AST):
    """Every statement of ``tree``, nested ones included (bodies of functions, classes, ``if``, ``try``, ``with``,
    ``match``...), and no expression: an import is a statement, and skipping the expressions makes the walk
    about 5 times shorter than ``ast.walk`` (the Snakefile walks every module of the library at each start)."""
    todo = [tree]
    while todo:
        node = todo.pop()
        yield node
        for _, value in ast.iter_fields(node):
            if isinstance(value, list):
                todo.extend(v for v in value if isinstance(v, (ast.stmt, ast.excepthandler, ast.match_case)))


def imported_modules(root, tree: ast.AST, module: str | None = None) -> set[str]:
    """The ``sloshrom`` modules named by the import statements anywhere in ``tree``.

    ``module``: the dotted name of the module ``tree`` is the source of (resolves relative imports);
    None for notebook or script code, where only absolute imports count. ``from P import x`` names the
    module ``P.x`` where that is a module, else ``P``.
    """
    found = set()
    for node in _statements(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == PACKAGE}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if module is None:
                    continue
                package = module if _is_package(root, module) else module.rpartition(".")[0]
                base = ".".join(package.split(".")[: len(package.split(".")) - (node.level - 1)])
                mod = f"{base}.{node.module}" if node.module else base
            else:
                mod = node.module or ""
            if mod.split(".")[0] != PACKAGE:
                continue
            for a in node.names:
                sub = f"{mod}.{a.name}"
                found.add(sub if module_file(root, sub) else mod)
    return found


def package_exports(root, package: str = PACKAGE) -> dict[str, str]:
    """Names ``package``'s ``__init__.py`` re-exports → defining module: those it imports
    (``from .m import name``) and those it resolves on first use (PEP 562), listed in its module-level dict
    literal ``name: "package.module"`` (sloshrom's ``_LAZY``)."""
    f = module_file(root, package)
    out = {}
    for node in ast.parse(f.read_text()).body:
        if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module:
            for a in node.names:
                out[a.asname or a.name] = f"{package}.{node.module}"
        elif isinstance(node, (ast.Assign, ast.AnnAssign)) and isinstance(node.value, ast.Dict):
            for k, v in zip(node.value.keys, node.value.values):
                if (
                    isinstance(k, ast.Constant)
                    and isinstance(v, ast.Constant)
                    and isinstance(v.value, str)
                    and v.value.startswith(f"{package}.")
                ):
                    out[k.value] = v.value
    return out


def notebook_code(notebook) -> str:
    """The code cells of a Jupyter notebook, joined."""
    nb = json.loads(Path(notebook).read_text())
    return "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")


def _names_from_package(tree: ast.AST) -> set[str]:
    """Names used as ``s.<name>`` where ``import sloshrom as s``, and those of ``from sloshrom import ...``."""
    aliases = {
        a.asname or a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names if a.name == PACKAGE
    }
    names = {
        n.attr
        for n in ast.walk(tree)
        if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id in aliases
    }
    names |= {
        a.name
        for n in ast.walk(tree)
        if isinstance(n, ast.ImportFrom) and n.module == PACKAGE and not n.level
        for a in n.names
    }
    return names


def notebook_modules(root, code: str | ast.AST) -> set[str]:
    """The ``sloshrom`` modules that notebook or script ``code`` uses directly."""
    tree = ast.parse(code) if isinstance(code, str) else code
    exports = package_exports(root)
    mods = imported_modules(root, tree) - {PACKAGE}  # the package itself: the names it re-exports count
    mods |= {exports[n] for n in _names_from_package(tree) if n in exports}
    return mods


def module_closure(root, modules) -> set[str]:
    """``modules`` and every ``sloshrom`` module they import, transitively. A package's ``__init__.py`` is
    followed only where the package is imported as such (``import sloshrom`` counts its re-exports)."""
    todo, seen = set(modules), set()
    while todo:
        mod = todo.pop()
        if mod in seen:
            continue
        f = module_file(root, mod)
        if f is None:
            raise DependencyError(f"{mod} is imported but is not a module of src/{PACKAGE} in {root}")
        seen.add(mod)
        todo |= _module_imports(root, f, mod) - seen
    return seen


def _module_imports(root, f: Path, mod: str) -> set[str]:
    """:func:`imported_modules` of module ``mod`` (source file ``f``), parsed once while ``f`` is unchanged."""
    st = f.stat()
    key = (str(Path(root).resolve()), str(f), mod, st.st_mtime_ns, st.st_size)
    if key not in _IMPORTS:
        _IMPORTS[key] = frozenset(imported_modules(root, ast.parse(f.read_text()), module=mod))
    return set(_IMPORTS[key])


def _paths(root, modules) -> list[str]:
    files = {module_file(root, m) for m in modules}
    return sorted(f.relative_to(root).as_posix() for f in files if f.name != "__init__.py")


def module_sources(root, modules) -> list[str]:
    """Source files (relative to ``root``) of ``modules`` and of what they import, transitively; the
    ``__init__.py`` files, which only re-export or document, are left out."""
    return _paths(root, module_closure(root, modules))


def notebook_sources(root, notebook) -> list[str]:
    """Source files of ``sloshrom`` that ``notebook`` uses, transitively (see the module docstring)."""
    return module_sources(root, notebook_modules(root, notebook_code(Path(root, notebook))))
