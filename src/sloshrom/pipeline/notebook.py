"""Execute a notebook with papermill, refusing a parameter the notebook does not take.

    python -m sloshrom.pipeline.notebook INPUT.ipynb OUTPUT.ipynb --parameters JSON [--kernel python3]

papermill itself only warns about a parameter the notebook's ``parameters`` cell does not define
("Passed unknown parameter") and then injects it anyway, so a misspelt or stale config key would run
silently with the notebook's default. Here, before any execution, the parameters the rule passes (one
JSON object, as written by the rule: a value change reruns it) are compared with the notebook's
parameters as papermill reads them (:func:`notebook_parameters`): an unknown one is an error naming it,
and so is a line of the parameters cell that papermill cannot parse (e.g. a comment holding ``=``),
because papermill would drop it from its list. A failing cell is reported with the notebook, the cell
and the error; the traceback of the cell follows. Exit status: 0 done, 1 a cell failed, 2 refused.
"""

from __future__ import annotations

import argparse
import ast
import json
import logging
import sys

__all__ = [
    "NotebookError",
    "reproducible_notebook",
    "cell_parameters",
    "notebook_parameters",
    "check_parameters",
    "parse_parameters",
    "kernel_died_starting",
    "with_kernel_retry",
    "KERNEL_START_ATTEMPTS",
    "KERNEL_ARGUMENTS",
    "main",
]

#: how often a kernel that died while starting is started again (see :func:`with_kernel_retry`)
KERNEL_START_ATTEMPTS = 3

#: arguments of every kernel a job starts: IPython's input history in memory, not in the user's
#: ``~/.ipython`` database, which all kernels share (a job writes nothing outside the checkout; two kernels
#: at once waited for its lock, about 3 s at a kernel's end); and, after each cell, the objects that exist
#: then (the imported modules above all) moved out of the garbage collector's reach (``gc.freeze``, through
#: IPython's documented ``exec_lines`` and ``post_run_cell`` event): a full collection in a figure's cells
#: then walks only that cell's new objects, not the ~300 000 of numpy, matplotlib, scipy and IPython
#: (fig04: 3 full collections took 1.2 s, 1 after freezing 0.1 s, on the loaded 2-core machine). Run with
#: store_history=False, the line binds no name and counts no execution; cells cannot see it.
KERNEL_ARGUMENTS = (
    "--HistoryManager.hist_file=:memory:",
    "--IPKernelApp.exec_lines=get_ipython().events.register('post_run_cell', "
    "lambda result, freeze=__import__('gc').freeze: freeze())",
)


class NotebookError(ValueError):
    """The notebook or its parameters cannot be executed as asked (nothing was executed)."""


def _parameters_cell(nb) -> str:
    cells = [c for c in nb.cells if c.cell_type == "code" and "parameters" in c.metadata.get("tags", [])]
    if len(cells) != 1:
        raise NotebookError(f"a notebook has exactly one code cell tagged `parameters`, not {len(cells)}")
    return cells[0].source


def cell_parameters(source: str) -> list[str]:
    """The names the parameters cell ``source`` assigns (``name: type = value`` or ``name = value``), read
    with Python's own parser."""
    names = []
    for node in ast.parse(source).body:
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.append(node.target.id)
        elif isinstance(node, ast.Assign):
            names += [t.id for t in node.targets if isinstance(t, ast.Name)]
    return names


def notebook_parameters(path) -> list[str]:
    """The parameters of notebook ``path`` as papermill reads them (``papermill.inspect_notebook``); a
    :class:`NotebookError` if papermill cannot parse a line of the parameters cell that assigns one, since
    it then reports no such parameter and injects a passed value after the default unnoticed."""
    import nbformat
    import papermill

    nb = nbformat.read(str(path), as_version=4)
    assigned = cell_parameters(_parameters_cell(nb))
    inferred = list(papermill.inspect_notebook(str(path), parameters=None))
    lost = [n for n in assigned if n not in inferred]
    if lost:
        raise NotebookError(
            f"{path}: papermill cannot parse the parameters cell's line(s) for {', '.join(lost)} "
            "(one `name: type = value  # comment` per line; a comment must not hold `=`)"
        )
    return inferred


def check_parameters(path, parameters: dict) -> None:
    """A :class:`NotebookError` naming every key of ``parameters`` that notebook ``path`` does not take."""
    takes = notebook_parameters(path)
    unknown = [k for k in parameters if k not in takes]
    if unknown:
        raise NotebookError(
            f"{path} takes no parameter {', '.join(map(repr, unknown))}: its parameters cell "
            f"defines {', '.join(takes)}; the rule passing it (or the config key it came from) "
            "is wrong, or the notebook lacks the parameter"
        )


def kernel_died_starting(exc: BaseException) -> bool:
    """Whether ``exc`` is nbclient's or jupyter_client's report of a kernel that died before it answered
    ``kernel_info``: before any cell ran. Two kernels started at the same moment can pick the same free TCP
    port (jupyter_client chooses ports, then the kernel binds them; "zmq.error.ZMQError: Address already in
    use"), so with ``snakemake -c2`` one of two notebook jobs can lose that race."""
    return isinstance(exc, RuntimeError) and "Kernel died before replying to kernel_info" in str(exc)


def with_kernel_retry(run, attempts: int = KERNEL_START_ATTEMPTS, log=None):
    """``run()``, started again (up to ``attempts`` times in all) when its kernel died while starting
    (:func:`kernel_died_starting`): no cell has run then, so a new start gives the same notebook. Any other
    error, or the last attempt's, is raised."""
    for attempt in range(1, attempts + 1):
        try:
            return run()
        except RuntimeError as exc:
            if not kernel_died_starting(exc) or attempt == attempts:
                raise
            if log is not None:
                print(f"the kernel died while starting ({exc}); starting it again ({attempt + 1}/{attempts})", file=log)


def parse_parameters(text: str) -> dict:
    """The rule's parameters: one JSON object (NaN and infinities refused, as the config refuses them)."""

    def refuse(constant):
        raise NotebookError(f"parameter value {constant} is not a finite number")

    try:
        value = json.loads(text, parse_constant=refuse)
    except json.JSONDecodeError as exc:
        raise NotebookError(f"the parameters are not one JSON object: {exc}") from None
    if not isinstance(value, dict):
        raise NotebookError(f"the parameters are not one JSON object but {type(value).__name__}")
    return value


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m sloshrom.pipeline.notebook", description=__doc__.split("\n")[0])
    parser.add_argument("input", help="the notebook (notebooks/<name>.ipynb)")
    parser.add_argument("output", help="the executed copy (results/notebooks/<name>.ipynb)")
    parser.add_argument("--parameters", required=True, help="the parameters: one JSON object")
    parser.add_argument("--kernel", default="python3", help="the Jupyter kernel (default python3)")
    args = parser.parse_args(argv)

    try:
        parameters = parse_parameters(args.parameters)
        check_parameters(args.input, parameters)
    except (NotebookError, OSError, SyntaxError) as exc:
        print(f"error: {args.input} was not executed: {exc}", file=sys.stderr)
        return 2

    import papermill
    from papermill.exceptions import PapermillExecutionError

    # papermill's --log-output: the cells' outputs go to the log as they come
    logging.basicConfig(level=logging.INFO, format="%(message)s")

    def execute():
        # the kernel is stopped at once when the last cell is done (every output has arrived, and the
        # history is in memory): a graceful shutdown only waited ~0.2 s for it
        return papermill.execute_notebook(
            args.input,
            args.output,
            parameters=parameters,
            kernel_name=args.kernel,
            log_output=True,
            progress_bar=False,
            extra_arguments=list(KERNEL_ARGUMENTS),
            shutdown_kernel="immediate",
        )

    try:
        # a kernel that died while starting (two jobs' kernels on one port) is started again
        with_kernel_retry(execute, log=sys.stderr)
    except PapermillExecutionError as exc:
        print(
            f"error: {args.input} failed in cell In [{exc.exec_count}] (counting papermill's injected cell): "
            f"{exc.ename}: {exc.evalue}\n{exc}",
            file=sys.stderr,
        )
        return 1
    reproducible_notebook(args.output)
    return 0


def merged_streams(outputs) -> list:
    """``outputs`` of a cell with consecutive stream outputs of the same stream (stdout, stderr) joined into one:
    how the kernel splits printed text into messages depends on timing, the text does not."""
    merged = []
    for o in outputs:
        if (
            o.get("output_type") == "stream"
            and merged
            and merged[-1].get("output_type") == "stream"
            and merged[-1].get("name") == o.get("name")
        ):
            text = merged[-1]["text"]
            merged[-1]["text"] = ("".join(text) if isinstance(text, list) else text) + (
                "".join(o["text"]) if isinstance(o["text"], list) else o["text"]
            )
        else:
            o = o.copy()
            if o.get("output_type") == "stream" and isinstance(o.get("text"), list):
                o["text"] = "".join(o["text"])
            merged.append(o)
    return merged


def reproducible_notebook(path) -> None:
    """Make the executed notebook ``path`` the same on every run: the cells the source lacked (papermill's
    injected parameters cell) get a fixed id instead of nbformat's random one, and printed text split into
    several stream messages by timing is joined (:func:`merged_streams`), so that two runs write the same
    notebook and the same HTML (else the published copy's bytes would change on every build)."""
    import nbformat

    nb = nbformat.read(path, as_version=4)
    seen, changed = set(), False
    for cell in nb.cells:
        if cell.get("cell_type") == "code" and cell.get("outputs"):
            before = len(cell["outputs"])
            cell["outputs"] = merged_streams(cell["outputs"])
            changed = changed or len(cell["outputs"]) != before
    for i, cell in enumerate(nb.cells):
        if "id" not in cell:
            continue
        if "injected-parameters" in cell.get("metadata", {}).get("tags", []):
            new = "injected-parameters"
        else:
            new = cell["id"]
        if new in seen:
            new = f"cell-{i}"
        if new != cell["id"]:
            cell["id"], changed = new, True
        seen.add(new)
    if changed:
        nbformat.write(nb, path)


if __name__ == "__main__":
    sys.exit(main())
