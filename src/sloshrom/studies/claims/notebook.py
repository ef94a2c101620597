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
import sys
import tempfile
from pathlib import Path

from .table import TABLE_ENV

__all__ = ["VerdictError", "VERDICT_TAG", "verdict_cells", "add_verdict", "main", "kernel_died_starting", "with_kernel_retry", "KERNEL_START_ATTEMPTS"]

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


#: how often a kernel that died while starting is started again (see :func:`with_kernel_retry`)
KERNEL_START_ATTEMPTS = 3


def kernel_died_starting(exc: BaseException) -> bool:
    """Whether ``exc`` is nbclient's report of a kernel that died before it answered ``kernel_info``: before
    any cell ran. Two kernels started at the same moment can pick the same free TCP port (jupyter_client
    chooses ports, then the kernel binds them; "zmq.error.ZMQError: Address already in use"), so with
    ``snakemake -c2`` one of two notebook jobs can lose that race."""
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
        def execute():
            for c in run.cells:
                c.outputs, c.execution_count = [], None
            NotebookClient(run, timeout=timeout, kernel_name=kernel, allow_errors=True,
                           resources={"metadata": {"path": os.getcwd()}}).execute()

        with_kernel_retry(execute, log=sys.stderr)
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
