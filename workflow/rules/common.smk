# Shared definitions of the workflow; included first by the Snakefile.
# - validates config.yaml against workflow/schemas/config.schema.yaml before any job is planned;
# - ALL_TARGETS: every rule file appends its final outputs (rule `all` takes them);
# - PAPER_FIGURE_TARGETS: the paper's figures only (rule `paper_figures`);
# - MANIFEST_ENTRIES: outputs other than the paper's figures that paper_figures/MANIFEST.json records,
#   as dicts {"path", "notebook", "sections"} (provenance.smk adds the figures itself);
# - PYTHON, NOTEBOOK_ENV, PAPERMILL, NBCONVERT, figure_parameters(): how notebooks are executed;
# - sloshrom_sources(): the library files a notebook depends on (rule inputs, so that a library
#   change reruns exactly the figures that import it).
import ast
import functools
import json
import os
import shlex
import sys
from pathlib import Path

import jsonschema
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

#: the Python running Snakemake = the project's venv; papermill, nbconvert and the kernel use it
#: (jupyter_client replaces the kernelspec's "python" by sys.executable of the papermill process)
PYTHON = sys.executable

#: environment of notebook executions: the library of this checkout (not whichever sloshrom is
#: installed: the rules declare this checkout's files as inputs), the venv's kernelspec before a
#: user-level one, a fixed hash seed (set/dict order cannot change a figure); matplotlib keeps the
#: kernel's inline backend, so the executed notebooks show their figure
NOTEBOOK_ENV = (f"PYTHONPATH={shlex.quote(str(Path(workflow.basedir) / 'src'))} "
                "JUPYTER_PREFER_ENV_PATH=1 PYTHONHASHSEED=0")

SCHEMA = Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml"

#: which rules read a config section (for the validation message); default: the rule of that name
CONFIG_SECTION_READERS = {
    "figure_output": "every figure rule (fig02 ... fig15c)",
    "errata": "the rules of workflow/rules/errata.smk",
    "regimes": "the rules of workflow/rules/regimes.smk",
}


def _config_error_message(cfg, schema_path):
    """A one-paragraph message per schema violation: key path, value, what is allowed, which rule."""
    schema = yaml.safe_load(Path(schema_path).read_text())
    validator = jsonschema.validators.validator_for(schema)(schema)
    lines = []
    for err in sorted(validator.iter_errors(cfg), key=lambda e: list(map(str, e.absolute_path))):
        path = ".".join(str(k) for k in err.absolute_path) or "(top level)"
        section = str(err.absolute_path[0]) if err.absolute_path else None
        readers = CONFIG_SECTION_READERS.get(section, f"rule {section}") if section else "the workflow"
        value = json.dumps(err.instance) if not isinstance(err.instance, dict) else "{...}"
        lines.append(f"config key {path} = {value} is invalid: {err.message} "
                     f"(schema: {'/'.join(map(str, err.absolute_schema_path))}; read by {readers})")
    return lines


try:
    validate(config, schema=str(SCHEMA))
except WorkflowError as exc:
    details = _config_error_message(config, SCHEMA) or [str(exc)]
    raise WorkflowError("config.yaml does not validate against workflow/schemas/config.schema.yaml; "
                        "no job was run.\n" + "\n".join(details)) from None

ALL_TARGETS = []
PAPER_FIGURE_TARGETS = []
MANIFEST_ENTRIES = []

LIBRARY = Path(workflow.basedir) / "src" / "sloshrom"


def _imports(tree, package_module=None):
    """sloshrom modules named by the import statements of ``tree`` (anywhere, also inside functions).

    ``package_module``: the dotted name of the module ``tree`` belongs to (resolves relative
    imports); None for notebook code, where only absolute ``sloshrom`` imports count.
    """
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "sloshrom"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if package_module is None:
                    continue
                base = ".".join(package_module.split(".")[: -node.level])
                mod = f"{base}.{node.module}" if node.module else base
            else:
                mod = node.module or ""
            if mod.split(".")[0] != "sloshrom":
                continue
            # `from sloshrom import plotting` names a module; `from sloshrom import Params` a name
            for a in node.names:
                sub = f"{mod}.{a.name}"
                found.add(sub if _module_file(sub) else mod)
    return found


def _module_file(dotted):
    parts = dotted.split(".")[1:]
    f = LIBRARY.joinpath(*parts).with_suffix(".py") if parts else LIBRARY / "__init__.py"
    return f if f.is_file() else None


@functools.lru_cache(maxsize=None)
def _package_exports():
    """Names re-exported by sloshrom/__init__.py → the module defining them."""
    tree = ast.parse((LIBRARY / "__init__.py").read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module:
            for a in node.names:
                out[a.asname or a.name] = f"sloshrom.{node.module}"
    return out


def _notebook_code(notebook):
    nb = json.loads(Path(notebook).read_text())
    return "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")


def _names_used_from_package(code):
    """Attributes used as s.<name> where `import sloshrom as s`, and names of `from sloshrom import ...`.

    ``code``: source text or an already parsed AST.
    """
    tree = ast.parse(code) if isinstance(code, str) else code
    aliases = {a.asname or a.name for n in ast.walk(tree) if isinstance(n, ast.Import)
               for a in n.names if a.name == "sloshrom"}
    names = {n.attr for n in ast.walk(tree)
             if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id in aliases}
    names |= {a.name for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module == "sloshrom"
              and not n.level for a in n.names}
    return names


@functools.lru_cache(maxsize=None)
def _module_imports(mod):
    """sloshrom modules imported by module ``mod`` (parsed once per workflow load)."""
    f = _module_file(mod)
    if f is None:
        raise WorkflowError(f"a notebook or module imports {mod}, which is not a module of src/sloshrom")
    return frozenset(_imports(ast.parse(f.read_text()), package_module=mod))


def sloshrom_sources(notebook):
    """Source files of sloshrom that ``notebook`` uses, transitively (sorted, relative paths).

    Starts from the notebook's imports: modules imported directly, and for names taken from the
    package itself (``import sloshrom as s; s.fixed_points``) the module that defines them
    (per ``__init__.py``). Then follows the imports inside those modules. ``__init__.py`` itself
    is not a dependency: it only re-exports.
    """
    tree = ast.parse(_notebook_code(notebook))
    exports = _package_exports()
    todo = {m for m in _imports(tree) if m != "sloshrom"}
    todo |= {exports[n] for n in _names_used_from_package(tree) if n in exports}
    seen = set()
    while todo:
        mod = todo.pop()
        if mod in seen or mod == "sloshrom":
            continue
        seen.add(mod)
        todo |= _module_imports(mod) - seen
    return sorted(str(_module_file(m).relative_to(workflow.basedir)) for m in seen)


def figure_parameters(fig):
    """Papermill parameters of figure ``fig`` (JSON): its config section, the output settings and the
    output stem paper_figures/<fig>. As a rule's params, a change in them reruns that figure."""
    return json.dumps({**config[fig], "dpi": config["figure_output"]["dpi"],
                       "output_stem": f"paper_figures/{fig}"}, sort_keys=True)


#: shell command of a notebook rule: execute {input.notebook} into {output.notebook} with papermill,
#: parameters from {params.parameters} (one JSON = YAML document, -y), stderr and the cell outputs
#: (--log-output) to {log}, where a PapermillExecutionError names the notebook and the failing cell.
PAPERMILL = (f"{NOTEBOOK_ENV} {shlex.quote(PYTHON)} -m papermill --no-progress-bar --log-output "
             "-k python3 {input.notebook:q} {output.notebook:q} -y {params.parameters:q} > {log:q} 2>&1")

#: shell command rendering an executed notebook {input} to {output} (HTML) for reading
NBCONVERT = (f"{shlex.quote(PYTHON)} -m nbconvert --to html --log-level WARN --output-dir {{params.outdir:q}} "
             "--output {params.name:q} {input:q} > {log:q} 2>&1")


def manifest_entries(wildcards=None):
    """What paper_figures/MANIFEST.json records (see provenance.smk) - the three files of
    every figure of FIGURES (figures.smk), made from its own section and figure_output, plus what
    other stages appended to MANIFEST_ENTRIES. Evaluated when the DAG is built, after all includes."""
    figures = [
        {"path": f"paper_figures/{fig}.{ext}", "notebook": f"notebooks/{nb}.ipynb", "sections": [fig, "figure_output"]}
        for fig, nb in FIGURES.items()
        for ext in ("png", "pdf", "csv")
    ]
    return figures + MANIFEST_ENTRIES
