"""The verdicts of the executed notebooks: their cells tagged ``verdict`` executed once more, with the claim
table, in one kernel for all notebooks, and each result rendered to HTML.

    python -m sloshrom.pipeline.verdicts --claims results/claims.csv --executed results/notebooks/executed \\
        --output-dir results/notebooks NAME [NAME ...]

The figure rules execute a notebook before the claim ledger exists (``snakemake -c2 paper_figures`` needs no
regime stage), so its verdict cell can only say where the verdict will come from. The rules
``notebook_verdicts_*`` (workflow/rules/notebooks.smk, half of the notebooks each) then run :func:`add_verdicts`:
for each notebook ``NAME`` of ``--executed``, the parameters cells (papermill's ``parameters`` and
``injected-parameters``: assignments only) and the ``verdict`` cells are executed, with $SLOSHROM_CLAIMS_TABLE
naming the claim table, and their outputs replace those of the verdict cells; every other cell and output is
kept as the figure rule made it. The notebook with its verdict is written to ``--output-dir``/NAME.ipynb and
rendered to NAME.html (nbconvert's HTML exporter, as ``jupyter nbconvert --to html`` renders it).

Why one kernel for many notebooks: the claim table is an input of every verdict, so every verdict is executed
again whenever it changes; a job and a kernel per notebook (some twenty of each, and as many HTML renderings,
each a Python start with nbconvert's imports) cost more than all the verdict cells themselves. (The workflow
runs two such jobs, one per core of ``snakemake -c2``: this is the last stage, nothing else runs beside it.)
Between notebooks the kernel's namespace is reset (``%reset -f``), so that no notebook's verdict can see another's
parameters.

Nothing is written unless every notebook succeeds: each verdict cell must show a table or the statement that
CLAIMS.md has no row on the figure (display metadata ``sloshrom.verdict``,
:class:`~sloshrom.studies.claims.table.VerdictTable`); the files are then moved into place together.
"""

from __future__ import annotations

import argparse
import copy
import os
import sys
import tempfile
from pathlib import Path

from ..studies.claims.table import TABLE_ENV
from .notebook import KERNEL_ARGUMENTS, with_kernel_retry

__all__ = [
    "VerdictError",
    "VERDICT_TAG",
    "verdict_cells",
    "verdict_notebook",
    "render_html",
    "add_verdicts",
    "add_verdict",
    "main",
]

#: the tag of a notebook's verdict cell(s)
VERDICT_TAG = "verdict"
_SETUP_TAGS = {"parameters", "injected-parameters"}
#: executed first for every notebook in the shared kernel: no name survives from the notebook before
_RESET = "%reset -f"


class VerdictError(RuntimeError):
    """A notebook has no verdict cell, or a verdict cell did not show a verdict."""


def _tags(cell) -> set:
    return set(cell.get("metadata", {}).get("tags", []))


def verdict_cells(nb) -> list[int]:
    """Indices of the code cells of ``nb`` tagged :data:`VERDICT_TAG`."""
    return [i for i, c in enumerate(nb.cells) if c.cell_type == "code" and VERDICT_TAG in _tags(c)]


def _status(outputs) -> list[str]:
    return [
        o.get("metadata", {}).get("sloshrom", {}).get("verdict")
        for o in outputs
        if o.get("output_type") in ("display_data", "execute_result")
    ]


def _verdict_run(nb, notebook):
    """The notebook the kernel executes for ``nb``: the reset, its parameters cells and its verdict cells."""
    import nbformat

    targets = verdict_cells(nb)
    if not targets:
        raise VerdictError(
            f"{notebook} has no code cell tagged {VERDICT_TAG!r}: every notebook ends with its verdict "
            "cell (`from sloshrom.studies.claims import verdict; verdict(output_stem)`)"
        )
    setup = [i for i, c in enumerate(nb.cells) if c.cell_type == "code" and _tags(c) & _SETUP_TAGS]
    run = nbformat.v4.new_notebook(metadata=copy.deepcopy(nb.metadata))
    run.cells = [nbformat.v4.new_code_cell(_RESET)] + [copy.deepcopy(nb.cells[i]) for i in setup + targets]
    for c in run.cells:
        c.outputs, c.execution_count = [], None
    return run, targets


def verdict_notebook(nb, run, targets, notebook, claims):
    """``nb`` with the outputs of its verdict cells ``targets`` replaced by those executed in ``run`` (the last
    ``len(targets)`` cells); a :class:`VerdictError` naming ``notebook`` if a verdict cell failed or shows no
    verdict table although the claim table ``claims`` exists. A result's execution count is the cell's own in
    ``nb`` (its ``In [n]``), not the shared kernel's count."""
    done_cells = run.cells[len(run.cells) - len(targets) :]
    for i, done in zip(targets, done_cells):
        errors = [o for o in done.outputs if o.get("output_type") == "error"]
        if errors:
            e = errors[0]
            raise VerdictError(f"{notebook}: the verdict cell {i} failed: {e.get('ename')}: {e.get('evalue')}")
        status = _status(done.outputs)
        if not status or any(s not in ("table", "none") for s in status):
            raise VerdictError(
                f"{notebook}: the verdict cell {i} shows no verdict table (status {status}) although "
                f"the claim table {claims} exists"
            )
        for o in done.outputs:
            if o.get("output_type") == "execute_result":
                o["execution_count"] = nb.cells[i].get("execution_count")
        nb.cells[i].outputs = done.outputs
    return nb


def render_html(nb, name: str, exporter=None) -> str:
    """The HTML page of notebook ``nb`` named ``name`` (its file name without ``.ipynb``): nbconvert's
    :class:`~nbconvert.HTMLExporter` with the resources ``jupyter nbconvert --to html`` gives it (the name
    is the page's title)."""
    if exporter is None:
        from nbconvert import HTMLExporter

        exporter = HTMLExporter()
    resources = {"metadata": {"name": name}, "unique_key": name, "output_files_dir": f"{name}_files"}
    body, _ = exporter.from_notebook_node(nb, resources=resources)
    return body


class _Kernel:
    """One kernel (``kernel_name``) for the verdict cells of every notebook, started with
    :func:`~.notebook.with_kernel_retry`; the environment it inherits names the claim table."""

    def __init__(self, kernel_name: str, claims: Path):
        self.kernel_name, self.claims, self.km = kernel_name, claims, None

    def __enter__(self):
        from jupyter_client.manager import KernelManager

        old = os.environ.get(TABLE_ENV)
        os.environ[TABLE_ENV] = str(self.claims.resolve())  # the kernel inherits the environment
        try:

            def start():
                km = KernelManager(kernel_name=self.kernel_name)
                km.start_kernel(extra_arguments=list(KERNEL_ARGUMENTS))
                kc = km.client()
                kc.start_channels()
                try:
                    kc.wait_for_ready(timeout=60)
                except BaseException:
                    kc.stop_channels()
                    km.shutdown_kernel(now=True)
                    raise
                kc.stop_channels()
                return km

            self.km = with_kernel_retry(start, log=sys.stderr)
        finally:
            if old is None:
                os.environ.pop(TABLE_ENV, None)
            else:
                os.environ[TABLE_ENV] = old
        return self

    def execute(self, run, timeout: int) -> None:
        """Execute notebook ``run`` in this kernel (the kernel is kept for the next one)."""
        from nbclient import NotebookClient

        NotebookClient(
            run,
            km=self.km,
            timeout=timeout,
            kernel_name=self.kernel_name,
            allow_errors=True,
            resources={"metadata": {"path": os.getcwd()}},
        ).execute()

    def __exit__(self, *exc):
        if self.km is not None:
            self.km.shutdown_kernel(now=True)


def _write_atomic(text: str, target: Path) -> Path:
    """``text`` written to a temporary file beside ``target`` (moved into place by the caller)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    return Path(tmp)


def add_verdicts(jobs, claims, timeout: int = 600) -> None:
    """For each ``(notebook, output, html)`` of ``jobs``: write ``output``, the executed ``notebook`` with its
    verdict cells executed again against the claim table ``claims`` (see the module docstring), and ``html``
    (None: no page), its HTML page. All verdict cells run in one kernel, reset between notebooks.

    Raises :class:`VerdictError` naming the notebook if it has no verdict cell or a verdict cell shows no table
    (an error, or a pending verdict), and FileNotFoundError if the claim table does not exist; nothing is
    written then (every file is moved into place only after all notebooks succeeded)."""
    import nbformat

    claims = Path(claims)
    if not claims.is_file():
        raise FileNotFoundError(f"claim table {claims} does not exist (rule `claims` writes it with CLAIMS.md)")
    jobs = [(Path(n), Path(o), None if h is None else Path(h)) for n, o, h in jobs]
    loaded = {}  # kernel name -> the notebooks it executes
    for notebook, output, html in jobs:
        nb = nbformat.read(notebook, as_version=4)
        run, targets = _verdict_run(nb, notebook)  # refused before any kernel starts
        kernel = nb.metadata.get("kernelspec", {}).get("name", "python3")
        loaded.setdefault(kernel, []).append((notebook, output, html, nb, run, targets))
    exporter = None
    pending = []  # (temporary file, target)
    try:
        for kernel in sorted(loaded):
            with _Kernel(kernel, claims) as k:
                for notebook, output, html, nb, run, targets in loaded[kernel]:
                    k.execute(run, timeout)
                    final = verdict_notebook(nb, run, targets, notebook, claims)
                    text = nbformat.writes(final)
                    pending.append((_write_atomic(text if text.endswith("\n") else text + "\n", output), output))
                    if html is not None:
                        if exporter is None:
                            from nbconvert import HTMLExporter

                            exporter = HTMLExporter()
                        pending.append((_write_atomic(render_html(final, output.stem, exporter), html), html))
        for tmp, target in pending:
            os.replace(tmp, target)
        pending = []
    finally:
        for tmp, _ in pending:
            tmp.unlink(missing_ok=True)


def add_verdict(notebook, claims, output, timeout: int = 600) -> None:
    """:func:`add_verdicts` for one notebook, without its HTML page."""
    add_verdicts([(notebook, output, None)], claims, timeout)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m sloshrom.pipeline.verdicts",
        description="Execute the verdict cells of executed notebooks against the claim "
        "table (one kernel), and render each to HTML.",
    )
    ap.add_argument("names", nargs="+", help="the notebooks, by name (NAME.ipynb in --executed)")
    ap.add_argument("--claims", required=True, help="the claim table (results/claims.csv)")
    ap.add_argument(
        "--executed", required=True, help="the folder of the executed notebooks (results/notebooks/executed)"
    )
    ap.add_argument("--output-dir", required=True, help="where NAME.ipynb and NAME.html go (results/notebooks)")
    ap.add_argument("--timeout", type=int, default=600, help="seconds per cell")
    a = ap.parse_args(argv)
    out = Path(a.output_dir)
    try:
        add_verdicts(
            [(Path(a.executed, f"{n}.ipynb"), out / f"{n}.ipynb", out / f"{n}.html") for n in a.names],
            a.claims,
            a.timeout,
        )
    except (VerdictError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
