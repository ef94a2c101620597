"""The registry of claims: one small function per statement of the paper, registered with its id and quote.

A claim function takes the loaded :class:`~.results.Results` and returns one :class:`Claim` (or, for a
statement checked on each of several results — each regime map, each parameter set, each figure case —
a list of them, with ids ``<id>-<which>``, which the registry merges into the one row of the statement:
:func:`merge`; or, for the panels of one figure, separate rows ``<id><panel>``). It reads nothing but the
results object: every number it reports comes from a result file, every label from a result file or a
config value passed to the job. The paper's words are registered with the function (:func:`claim`:
``quote``, verbatim, and its ``place``; ``reading``, how the quote is read where that is a choice), so that a
test can hold every quote against the paper's text without any result. :data:`CLAIMS` holds the functions
in the order of the ledger (the order the modules are imported by :mod:`.render`, and within a module the
order of definition).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .tolerances import BEYOND, CAUSES, CONFIRMED, CONFIRMED_11, DEPENDS, FRAGILE, NOT_CHECKABLE, PAPER, REFUTED

__all__ = [
    "Claim",
    "ClaimFunction",
    "CLAIMS",
    "claim",
    "merge",
    "verdict",
    "share",
    "nearest",
    "fmt",
    "number",
]


@dataclass
class Claim:
    """One row of the ledger: the paper's statement, how it is checked, the verdict and the evidence.

    ``figure`` is the evidence figure CLAIMS.md cites; ``figures`` the keys of the other figures (notebooks)
    whose claim this is (``fig08``: Fig. 8 quotes the number), set by :func:`claim`. ``paper``, ``computed`` and
    ``tolerance`` are the row of a notebook's verdict table (:mod:`.table`): the paper's value, the computed one
    and what decides between them, as text with the numbers formatted; empty: the statement, the evidence and
    the check stand for them. ``quote``, ``reading``, ``kind`` (:data:`~.tolerances.PAPER` or
    :data:`~.tolerances.BEYOND`) come from the registration (:func:`claim`); ``cause`` (a key of
    :data:`~.tolerances.CAUSES`) says why a refuted row fails; ``sensitivity`` what the verdict is with the
    tolerances halved and doubled (set by :func:`.render.evaluate`)."""

    id: str
    where: str
    statement: str
    check: str
    verdict: str
    evidence: str
    figure: str
    why: str = ""
    paper: str = ""
    computed: str = ""
    tolerance: str = ""
    figures: tuple = ()
    quote: str = ""
    reading: str = ""
    kind: str = PAPER
    cause: str = ""
    sensitivity: str = ""


@dataclass(frozen=True)
class ClaimFunction:
    """An entry of :data:`CLAIMS`: the claim's id, its function and the paper's words it tests.

    ``family``: the function returns a list of claims whose ids extend ``id`` (``<id>-<set>``: merged into
    one row, :func:`merge`; ``<id><panel>``: one row per panel, when ``merged`` is False). ``quote`` (verbatim
    from the paper, LaTeX as the paper's text prints it), ``place`` (section, equation, caption), ``reading``
    (how the quote is read, where that is a choice) and ``kind`` are written into every row it returns."""

    id: str
    func: Callable
    family: bool = False
    figures: tuple = ()
    quote: str = ""
    place: str = ""
    reading: str = ""
    kind: str = PAPER
    merged: bool = True

    def __call__(self, results) -> list[Claim]:
        got = self.func(results)
        got = [got] if isinstance(got, Claim) else list(got)
        for c in got:
            if (c.id != self.id) if not self.family else not (c.id.startswith(self.id) and c.id != self.id):
                raise ValueError(f"claim function {self.func.__name__} (id {self.id}) returned a claim with id {c.id}")
            # the figures of the registration, after those the claim names itself (one figure per family member)
            c.figures = tuple(dict.fromkeys((*c.figures, *self.figures)))
            if c.verdict == REFUTED and c.cause not in CAUSES:
                raise ValueError(f"claim {c.id} is refuted with cause {c.cause!r}, not one of {sorted(CAUSES)}")
        if self.family and self.merged:
            got = [merge(self.id, got)] if got else []
        for c in got:
            c.quote, c.reading, c.kind = self.quote or c.quote, self.reading or c.reading, self.kind
            c.where = self.place or c.where
        return got


#: every claim function, in the order of the ledger
CLAIMS: list[ClaimFunction] = []


def claim(
    id: str,
    family: bool = False,
    figures: tuple = (),
    *,
    quote: str = "",
    place: str = "",
    reading: str = "",
    kind: str = PAPER,
    merged: bool = True,
):
    """Register the decorated ``f(results) -> Claim`` (``family``: ``-> list[Claim]``) as claim ``id``;
    ``figures``: the keys of the figures (``fig08``, ``atlas``; names of the config sections and of the
    paper_figures/ files) whose notebooks show the claim in their verdict table, besides its evidence figure;
    ``quote``, ``place``, ``reading``, ``kind``, ``merged``: :class:`ClaimFunction`. A statement of the paper
    (``kind`` PAPER) needs its quote."""
    if kind not in (PAPER, BEYOND):
        raise ValueError(f"claim {id}: kind {kind!r} is not {PAPER!r} or {BEYOND!r}")
    if kind == PAPER and not (quote and place):
        raise ValueError(f"claim {id}: a statement of the paper is registered with its quote and its place")

    def register(func):
        if any(c.id == id for c in CLAIMS):
            raise ValueError(f"claim id {id} is registered twice")
        CLAIMS.append(ClaimFunction(id, func, family, tuple(figures), quote, place, reading, kind, merged))
        return func

    return register


#: the verdict a merged row takes: the first of these any member has (a statement that fails on one of its
#: results fails; one that is fragile on one is fragile; ...)
_PRECEDENCE = (REFUTED, FRAGILE, DEPENDS, CONFIRMED_11, CONFIRMED, NOT_CHECKABLE)


def _joined(parts: list[tuple[str, str]]) -> str:
    """``which: text`` for each member with a text, once each text (members that agree say it once)."""
    texts = {}
    for which, text in parts:
        if text:
            texts.setdefault(text, []).append(which)
    if len(texts) == 1 and len(parts) > 1 and len(next(iter(texts.values()))) == len(parts):
        return next(iter(texts))
    return " · ".join(f"{', '.join(w)}: {t}" for t, w in texts.items())


def merge(id: str, members: list[Claim]) -> Claim:
    """One row for a statement checked on several results (``<id>-<which>``): each member's check, evidence,
    value and reason under its ``which``, the verdict by :data:`_PRECEDENCE`, the cause of the refuted members,
    the figures of all."""
    which = [c.id[len(id) :].lstrip("-") or c.id for c in members]
    pick = lambda f: _joined([(w, getattr(c, f)) for w, c in zip(which, members)])  # noqa: E731
    v = next(x for x in _PRECEDENCE if any(c.verdict == x for c in members))
    first = members[0]
    return Claim(
        id,
        first.where,
        first.statement,
        pick("check"),
        v,
        pick("evidence"),
        first.figure,
        why=_joined([(w, c.why) for w, c in zip(which, members) if c.verdict == v]),
        paper=pick("paper"),
        computed=pick("computed"),
        tolerance=pick("tolerance"),
        figures=tuple(dict.fromkeys(f for c in members for f in c.figures)),
        cause=next((c.cause for c in members if c.verdict == v and c.cause), ""),
        sensitivity=pick("sensitivity"),
    )


# ----------------------------------------------------------------------------- helpers of the claims
def verdict(ok: bool) -> str:
    return CONFIRMED if ok else REFUTED


def share(mask, among):
    """(k, n, k/n): how many of the ``among`` points satisfy ``mask``."""
    among = np.asarray(among, dtype=bool)
    n = int(among.sum())
    k = int((np.asarray(mask, dtype=bool) & among).sum())
    return k, n, (k / n if n else math.nan)


def nearest(values, x) -> float:
    """The value of ``values`` nearest to ``x`` (a map column or row)."""
    v = np.unique(values)
    return float(v[np.argmin(np.abs(v - x))])


def fmt(x, d=3) -> str:
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{d}f}"


def number(x: float) -> str:
    """A parameter value as the paper writes it: a short decimal as is (0.2), else a fraction (4/3, −4/3)."""
    from fractions import Fraction

    x = float(x)
    if len(repr(x)) <= 6:
        return f"{x:g}".replace("-", "−")
    f = Fraction(x).limit_denominator(12)
    return f"{'−' if f < 0 else ''}{abs(f.numerator)}/{f.denominator}"
