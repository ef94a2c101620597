"""The verdict of an executed notebook: its cells tagged ``verdict`` executed once more, with the claim table.

    python -m sloshrom.studies.claims.notebook --notebook EXECUTED --claims results/claims.csv --output FINAL

The figure rules execute a notebook before the claim ledger exists (``snakemake -c2 paper_figures`` needs no
regime stage), so its verdict cell can only say where the verdict will come from. The rule ``notebook_verdict``
(workflow/rules/notebooks.smk) then runs :func:`add_verdict`: a fresh kernel executes the parameters cells
(papermill's ``parameters`` and ``injected-parameters``: assignments only) and the ``verdict`` cells of the
executed notebook, with $SLOSHROM_CLAIMS_TABLE naming the claim table, and their outputs replace those of
the verdict cells; every other cell and output is kept as the figure rule made it. The result is written
atomically; it is refused unless every verdict cell shows a table or the statement that CLAIMS.md has no row
on the figure (display metadata ``sloshrom.verdict``, :class:`~.table.VerdictTable`).
"""

from __future__ import annotations

import argparse
import copy
import os
import tempfile
from pathlib import Path

from .table import TABLE_ENV

__all__ = ["VerdictError", "VERDICT_TAG", "verdict_cells", "add_verdict", "main"]

#: the tag of a notebook's verdict cell(s)
VERDICT_TAG = "verdict"
_SETUP_TAGS = {"parameters", "injected-parameters"}


class VerdictError(RuntimeError):
    """A notebook has no verdict cell, or a verdict cell did not show a verdict."""


def _tags(cell) -> set:
    return set(cell.get("metadata", {}).get("tags", []))


def verdict_cells(nb) -> list[int]:
    """Indices of the code cells of ``nb`` tagged :data:`VERDICT_TAG`."""
    return [i for i, c in enumerate(nb.cells) if c.cell_type == "code" and VERDICT_TAG in _tags(c)]


def _status(outputs) -> list[str]:
    return [o.get("metadata", {}).get("sloshrom", {}).get("verdict") for o in outputs
            if o.get("output_type") in ("display_data", "execute_result")]


def add_verdict(notebook, claims, output, timeout: int = 600) -> None:
    """Write ``output``: the executed ``notebook`` with its verdict cells executed again against the claim table
    ``claims`` (see the module docstring). Raises :class:`VerdictError` naming the notebook if it has no verdict
    cell or a verdict cell shows no table (an error, or a pending verdict), and FileNotFoundError if the claim
    table does not exist; nothing is written then."""
    import nbformat
    from nbclient import NotebookClient

    notebook, claims, output = Path(notebook), Path(claims), Path(output)
    if not claims.is_file():
        raise FileNotFoundError(f"claim table {claims} does not exist (rule `claims` writes it with CLAIMS.md)")
    nb = nbformat.read(notebook, as_version=4)
    targets = verdict_cells(nb)
    if not targets:
        raise VerdictError(f"{notebook} has no code cell tagged {VERDICT_TAG!r}: every notebook ends with its verdict "
                           "cell (`from sloshrom.studies.claims import verdict; verdict(output_stem)`)")
    setup = [i for i, c in enumerate(nb.cells) if c.cell_type == "code" and _tags(c) & _SETUP_TAGS]
    run = nbformat.v4.new_notebook(metadata=copy.deepcopy(nb.metadata))
    run.cells = [copy.deepcopy(nb.cells[i]) for i in setup + targets]
    for c in run.cells:
        c.outputs, c.execution_count = [], None
    kernel = nb.metadata.get("kernelspec", {}).get("name", "python3")
    old = os.environ.get(TABLE_ENV)
    os.environ[TABLE_ENV] = str(claims.resolve())  # the kernel inherits the environment
    try:
        NotebookClient(run, timeout=timeout, kernel_name=kernel, allow_errors=True,
                       resources={"metadata": {"path": os.getcwd()}}).execute()
    finally:
        if old is None:
            os.environ.pop(TABLE_ENV, None)
        else:
            os.environ[TABLE_ENV] = old
    for i, done in zip(targets, run.cells[len(setup):]):
        errors = [o for o in done.outputs if o.get("output_type") == "error"]
        if errors:
            e = errors[0]
            raise VerdictError(f"{notebook}: the verdict cell {i} failed: {e.get('ename')}: {e.get('evalue')}")
        status = _status(done.outputs)
        if not status or any(s not in ("table", "none") for s in status):
            raise VerdictError(f"{notebook}: the verdict cell {i} shows no verdict table (status {status}) although "
                               f"the claim table {claims} exists")
        nb.cells[i].outputs = done.outputs
    output.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=output.parent, prefix=f".{output.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            nbformat.write(nb, f)
        os.replace(tmp, output)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(prog="python -m sloshrom.studies.claims.notebook",
                                 description="Execute the verdict cells of an executed notebook against the claim table.")
    ap.add_argument("--notebook", required=True, help="the executed notebook (a figure rule's output)")
    ap.add_argument("--claims", required=True, help="the claim table (results/claims.csv)")
    ap.add_argument("--output", required=True, help="the notebook with its verdict")
    ap.add_argument("--timeout", type=int, default=600, help="seconds per cell")
    a = ap.parse_args(argv)
    add_verdict(a.notebook, a.claims, a.output, a.timeout)


if __name__ == "__main__":
    main()
