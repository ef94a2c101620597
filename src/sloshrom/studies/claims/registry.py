"""The registry of claims: one small function per claim of the paper, registered with its id.

A claim function takes the loaded :class:`~.results.Results` and returns one :class:`Claim` (or, for a
claim checked on each of several results — each regime map, each figure case — a list of them, with
ids ``<id>-<which>`` or ``<id><panel>``). It reads nothing but the results object: every number it
reports comes from a result file, every label from a result file or a config value passed to the job.
:data:`CLAIMS` holds the functions in the order of the ledger (the order the modules are imported by
:mod:`.render`, and within a module the order of definition).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .tolerances import CONFIRMED, REFUTED

__all__ = ["Claim", "ClaimFunction", "CLAIMS", "claim", "verdict", "share", "nearest", "fmt", "number"]


@dataclass
class Claim:
    """One row of the ledger: the paper's statement, how it is checked, the verdict and the evidence.

    ``figure`` is the evidence figure CLAIMS.md cites; ``figures`` the keys of the other figures (notebooks)
    whose claim this is (``fig08``: Fig. 8 quotes the number), set by :func:`claim`. ``paper``, ``computed`` and
    ``tolerance`` are the row of a notebook's verdict table (:mod:`.table`): the paper's value, the computed one
    and what decides between them, as text with the numbers formatted; empty: the statement, the evidence and
    the check stand for them."""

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


@dataclass(frozen=True)
class ClaimFunction:
    """An entry of :data:`CLAIMS`: the claim's id and its function; ``family``: the function returns
    a list of claims whose ids extend ``id``."""

    id: str
    func: Callable
    family: bool = False
    figures: tuple = ()

    def __call__(self, results) -> list[Claim]:
        got = self.func(results)
        got = [got] if isinstance(got, Claim) else list(got)
        for c in got:
            if (c.id != self.id) if not self.family else not (c.id.startswith(self.id) and c.id != self.id):
                raise ValueError(f"claim function {self.func.__name__} (id {self.id}) returned a claim with id {c.id}")
            # the figures of the registration, after those the claim names itself (one figure per family member)
            c.figures = tuple(dict.fromkeys((*c.figures, *self.figures)))
        return got


#: every claim function, in the order of the ledger
CLAIMS: list[ClaimFunction] = []


def claim(id: str, family: bool = False, figures: tuple = ()):
    """Register the decorated ``f(results) -> Claim`` (``family``: ``-> list[Claim]``) as claim ``id``;
    ``figures``: the keys of the figures (``fig08``, ``atlas``; names of the config sections and of the
    paper_figures/ files) whose notebooks show the claim in their verdict table, besides its evidence figure."""

    def register(func):
        if any(c.id == id for c in CLAIMS):
            raise ValueError(f"claim id {id} is registered twice")
        CLAIMS.append(ClaimFunction(id, func, family, tuple(figures)))
        return func

    return register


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
