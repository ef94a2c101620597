"""The claim table ``results/claims.csv`` and the verdict table that ends every notebook.

The rule ``claims`` evaluates the registered claims once and writes, from that one list of claims, both
CLAIMS.md and ``results/claims.csv`` (:func:`claims_frame`; :func:`.render.ledger`), so that the ledger and
the notebooks can never disagree. Each row of the CSV is one claim: its id, the figures it belongs to
(``figures``: the key of its evidence figure and of every figure whose notebook shows it, e.g.
``regime_map_fig8_set fig07 fig08``), the paper's statement, the paper's value, the computed value and the
tolerance that decides between them, the verdict, the check and the evidence, all as text with the numbers
formatted by the claim functions.

A notebook's last cell calls :func:`verdict` with its output stem (``paper_figures/fig08`` → key ``fig08``):
the rows of its figure as a table (:func:`verdict_rows`), or a clear statement when CLAIMS.md has no row on
it. The rules ``notebook_verdicts_*`` (workflow/rules/notebooks.smk, :mod:`sloshrom.pipeline.verdicts`) execute
that cell once the claim table exists; before that (when the figure rule runs the notebook) the cell says where the
verdict will come from. This module reads the CSV only: it imports nothing of the ledger, so that a change
of a claim does not rerun the figures whose notebooks import it.
"""

from __future__ import annotations

import html
import os
from pathlib import Path

import pandas as pd

# the names of .tolerances, as literals: the figure notebooks depend on this module alone, so it imports nothing of
# the ledger (tests/studies/test_claims_table.py holds them equal to those of .tolerances)
PAPER, BEYOND = "paper", "beyond"
CONFIRMED, REFUTED, NOT_CHECKABLE = "confirmed", "refuted", "not checkable"

__all__ = [
    "COLUMNS",
    "TABLE_COLUMNS",
    "DEFAULT_TABLE",
    "TABLE_ENV",
    "MissingClaimsTable",
    "figure_key",
    "claims_frame",
    "claims_table_path",
    "read_claims",
    "verdict_rows",
    "verdict_frame",
    "VerdictTable",
    "verdict",
    "figure_sentence",
]

#: the columns of results/claims.csv, in order
COLUMNS = (
    "id",
    "kind",
    "figures",
    "where",
    "quote",
    "reading",
    "statement",
    "paper",
    "computed",
    "tolerance",
    "verdict",
    "check",
    "evidence",
    "evidence_figure",
    "why",
    "cause",
    "sensitivity",
)
#: the columns of a notebook's verdict table (from the CSV's id, statement, paper, computed, tolerance, verdict,
#: cause, kind: a statement of the paper or a test the replication adds)
TABLE_COLUMNS = ("claim", "the paper says", "paper value", "computed", "tolerance", "verdict", "cause", "table")
#: where the rule ``claims`` writes the table, relative to the checkout
DEFAULT_TABLE = "results/claims.csv"
#: environment variable naming the table (set by the rules ``notebook_verdicts_*`` for the cell it executes)
TABLE_ENV = "SLOSHROM_CLAIMS_TABLE"


class MissingClaimsTable(FileNotFoundError):
    """The claim table results/claims.csv (written by the rule ``claims`` with CLAIMS.md) does not exist."""


def figure_key(figure) -> str:
    """The key of a figure — the name of its config section and of its files in paper_figures/ — from the key
    itself, an output stem (``paper_figures/fig08``) or a file (``paper_figures/fig08.png``)."""
    name = Path(str(figure)).name
    for ext in (".png", ".pdf", ".csv"):
        if name.endswith(ext):
            name = name[: -len(ext)]
    return name


def _figures(c) -> str:
    """The ``figures`` cell of claim ``c``: its evidence figure's key, then the figures it names, once each."""
    keys = [] if c.figure in ("", "—") else [figure_key(c.figure)]
    return " ".join(dict.fromkeys([*keys, *c.figures]))


def claims_frame(claims) -> pd.DataFrame:
    """results/claims.csv: one row per claim (objects with the fields of :class:`~.registry.Claim`), in the
    order of the ledger. An empty ``paper`` / ``computed`` is the statement / the evidence, an empty
    tolerance "—" (the check says what decides)."""
    rows = [
        {
            "id": c.id,
            "kind": c.kind,
            "figures": _figures(c),
            "where": c.where,
            "quote": c.quote,
            "reading": c.reading,
            "statement": c.statement,
            "paper": c.paper or c.statement,
            "computed": c.computed or c.evidence,
            "tolerance": c.tolerance or "—",
            "verdict": c.verdict,
            "check": c.check,
            "evidence": c.evidence,
            "evidence_figure": c.figure,
            "why": c.why,
            "cause": c.cause,
            "sensitivity": c.sensitivity,
        }
        for c in claims
    ]
    return pd.DataFrame(rows, columns=list(COLUMNS))


def claims_table_path(path=None) -> Path:
    """The claim table: ``path`` if given, else the file named by $SLOSHROM_CLAIMS_TABLE, else
    results/claims.csv of the checkout holding the working directory (the first of it and its parents with a
    Snakefile; a notebook opened in notebooks/ finds the checkout's table), else of the working directory."""
    if path is not None:
        return Path(path)
    if os.environ.get(TABLE_ENV):
        return Path(os.environ[TABLE_ENV])
    here = Path.cwd()
    for d in (here, *here.parents):
        if (d / "Snakefile").is_file():
            return d / DEFAULT_TABLE
    return here / DEFAULT_TABLE


def read_claims(path=None) -> pd.DataFrame:
    """The claim table as text (no value is parsed: the cells are shown as the claim functions wrote them).
    Raises :class:`MissingClaimsTable`, naming the file and the rule that writes it, if it does not exist."""
    p = claims_table_path(path)
    if not p.is_file():
        raise MissingClaimsTable(
            f"claim table {p} does not exist: it is written with CLAIMS.md by the rule `claims` "
            f"(`snakemake -c2 {DEFAULT_TABLE}`, after the regime stage)"
        )
    df = pd.read_csv(p, dtype=str, keep_default_na=False)
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(
            f"claim table {p} lacks the columns {missing} (sloshrom.studies.claims.table.COLUMNS); "
            "rebuild it with `snakemake -c2 results/claims.csv`"
        )
    return df


def verdict_rows(figure, path=None) -> pd.DataFrame:
    """The rows of the claim table on ``figure`` (a key, output stem or file; :func:`figure_key`), in the
    order of the ledger, as the verdict table shows them (columns :data:`TABLE_COLUMNS`, all text)."""
    key = figure_key(figure)
    df = read_claims(path)
    return verdict_frame(df[df["figures"].str.split().apply(lambda keys: key in keys)])


def verdict_frame(rows: pd.DataFrame) -> pd.DataFrame:
    """Rows of the claim table as a verdict table shows them (columns :data:`TABLE_COLUMNS`; kind → the paper /
    beyond the paper)."""
    out = rows[["id", "statement", "paper", "computed", "tolerance", "verdict", "cause", "kind"]].copy()
    out["kind"] = out["kind"].map({PAPER: "the paper", BEYOND: "beyond the paper"})
    out.columns = list(TABLE_COLUMNS)
    return out.reset_index(drop=True)


def _md_cell(x: str) -> str:
    return str(x).replace("|", "\\|").replace("\n", " ")


class VerdictTable:
    """What a notebook's verdict cell shows: the rows of its figure (``status`` "table"), the statement that
    CLAIMS.md has none (``"none"``), or where the verdict will come from (``"pending"``: no claim table yet).
    Displayed as HTML, Markdown and plain text; the display metadata ``sloshrom.verdict`` carries the status
    (the rules ``notebook_verdicts_*`` refuse a pending one)."""

    def __init__(self, figure, rows: pd.DataFrame | None, path: Path, status: str):
        self.figure, self.rows, self.path, self.status = figure_key(figure), rows, Path(path), status

    def summary(self) -> str:
        if self.status == "pending":
            return (
                f"Verdict pending: the claim table {self.path} does not exist yet. It is written with CLAIMS.md "
                f"by the rule `claims`; the rules `notebook_verdicts_*` then execute this cell again "
                f"(`snakemake -c2 results/notebooks/<notebook>.ipynb`)."
            )
        if self.status == "none":
            return (
                f"CLAIMS.md has no row on `{self.figure}`: the paper states no number or regime for this figure "
                "that the ledger tests beyond what the figure draws; the notebook's own checks above (its second "
                "routes, which stop the notebook on a disagreement) are its verification."
            )
        return (
            f"{figure_sentence(self.rows)} ({len(self.rows)} row(s) of CLAIMS.md on `{self.figure}`, from "
            f"{self.path.name}, written with CLAIMS.md by the rule `claims` from the same evaluation; the verdicts are "
            "those of config.yaml's parameters, not of a run with other ones.)"
        )

    def to_markdown(self) -> str:
        lines = [f"**Verdict — `{self.figure}`.** {self.summary()}"]
        if self.status == "table":
            lines += ["", "| " + " | ".join(TABLE_COLUMNS) + " |", "|" + "---|" * len(TABLE_COLUMNS)]
            for _, r in self.rows.iterrows():
                cells = [_md_cell(r[c]) for c in TABLE_COLUMNS]
                cells[-1] = f"**{cells[-1]}**"
                lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines) + "\n"

    def to_html(self) -> str:
        head = f"<p><b>Verdict — <code>{html.escape(self.figure)}</code>.</b> {html.escape(self.summary())}</p>"
        if self.status != "table":
            return head
        return head + self.rows.to_html(index=False, escape=True, border=0, classes="sloshrom-verdict")

    def __str__(self) -> str:
        if self.status != "table":
            return self.summary()
        body = "\n".join(
            f"{r['claim']}: {r['verdict']} — the paper: {r['paper value']}; computed: {r['computed']}; "
            f"tolerance: {r['tolerance']}"
            for _, r in self.rows.iterrows()
        )
        return f"{self.summary()}\n{body}"

    __repr__ = __str__

    def _repr_mimebundle_(self, include=None, exclude=None):
        data = {"text/plain": str(self), "text/markdown": self.to_markdown(), "text/html": self.to_html()}
        return data, {"sloshrom": {"verdict": self.status, "figure": self.figure}}


def verdict(figure, path=None, required: bool = False) -> VerdictTable:
    """The verdict table of ``figure`` (key, output stem or file) from the claim table (:func:`claims_table_path`).
    Without the table it says so (status "pending"), or, with ``required``, raises :class:`MissingClaimsTable`."""
    p = claims_table_path(path)
    try:
        rows = verdict_rows(figure, p)
    except MissingClaimsTable:
        if required:
            raise
        return VerdictTable(figure, None, p, "pending")
    return VerdictTable(figure, rows, p, "table" if len(rows) else "none")


def figure_sentence(rows: pd.DataFrame) -> str:
    """The sentence that says whether a figure reproduces the paper, written from its verdict rows (the frame of
    :func:`verdict_rows`): the gallery's and the notebook's, never typed by hand."""
    paper = rows[rows["table"] == "the paper"]
    beyond = rows[rows["table"] == "beyond the paper"]
    told = ", ".join(f"{n} {v}" for v, n in beyond["verdict"].value_counts(sort=False).items())
    extra = f" The replication's own rows here: {told}." if len(beyond) else ""
    checkable = paper[paper["verdict"] != NOT_CHECKABLE]
    if checkable.empty:
        return "The ledger tests no statement of the paper on this figure beyond what it draws." + extra
    ok = list(checkable[checkable["verdict"] == CONFIRMED]["claim"])
    bad = [f"{c} ({k})" if k else c for c, k, v in checkable[["claim", "cause", "verdict"]].values if v == REFUTED]
    other = [f"{c} ({v})" for c, v in checkable[["claim", "verdict"]].values if v not in (CONFIRMED, REFUTED)]
    n = len(checkable)
    head = (
        "Reproduces the paper"
        if len(ok) == n
        else ("Does not reproduce the paper" if not ok else "Reproduces the paper in part")
    )
    parts = [f"{len(ok)} of its {n} statements here confirmed" + (f" ({', '.join(ok)})" if ok else "")]
    if bad:
        parts.append(f"refuted: {', '.join(bad)}")
    if other:
        parts.append(", ".join(other))
    return f"{head}: " + "; ".join(parts) + "." + extra
