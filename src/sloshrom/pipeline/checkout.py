"""Where the workflow may write: its working directory, the checkout, and nowhere else.

Snakemake keeps its records in ``.snakemake/`` of the working directory and the rules write
``results/``, ``paper_figures/`` and files at the top of the checkout (CLAIMS.md, ERRATA.md); every
rule's inputs (notebooks/, src/, config.yaml) are paths relative to the checkout, so the working
directory is the checkout. :func:`unwritable` finds, before any job is planned, what of that cannot
be written (a read-only checkout, a read-only mount), and :func:`read_only_message` says what to do
instead of Snakemake's raw ``OSError`` traceback about ``.snakemake``. :func:`outside` lists paths
that would lead out of the checkout (absolute, or climbing out with ``..``), which no target may.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

__all__ = ["WRITTEN", "unwritable", "read_only_message", "outside"]

#: what the workflow writes in its working directory, besides new top-level files
WRITTEN = (".snakemake", "results", "paper_figures")


def unwritable(workdir, names: Iterable[str] = WRITTEN) -> list[str]:
    """The folders the workflow writes that cannot be written: ``workdir`` itself (new files such as
    CLAIMS.md, and ``.snakemake`` where it is missing), and each of ``names`` that exists in it
    (``os.access`` with W_OK and X_OK, which also reports a read-only file system)."""
    workdir = Path(workdir)
    found = []
    for folder in [workdir, *(workdir / n for n in names)]:
        if folder.exists() and not os.access(folder, os.W_OK | os.X_OK):
            found.append(str(folder))
    return found


def read_only_message(workdir, folders: Iterable[str]) -> str:
    """What to do when the checkout ``workdir`` cannot be written (``folders``: :func:`unwritable`)."""
    workdir = Path(workdir)
    return (
        f"this checkout cannot be written: {', '.join(folders)} (read-only folder or file system). "
        "Snakemake keeps its records in .snakemake/ and the rules write results/, paper_figures/ and "
        "CLAIMS.md, ERRATA.md into the checkout, and its rules read notebooks/, src/ and config.yaml "
        "relative to it, so the workflow runs in a writable copy, not with --directory elsewhere. "
        f"Copy the checkout somewhere writable and run there, e.g.\n"
        f"  cp -a {workdir} ~/sloshrom && cd ~/sloshrom && snakemake -c2\n"
        "(or `git clone` it). Nothing was run or written."
    )


def outside(paths: Iterable[str], root) -> list[str]:
    """The ``paths`` (relative to ``root``, as the rules name their outputs) that lie outside ``root``:
    absolute paths elsewhere, and relative ones that climb out with ``..``."""
    root = os.path.normpath(os.path.abspath(root))
    out = []
    for p in paths:
        full = os.path.normpath(os.path.join(root, str(p)))
        if os.path.commonpath([root, full]) != root:
            out.append(str(p))
    return out
