"""Claims X1, X2: statements nothing in the model can test (comparisons with experiments and CFD)."""

from __future__ import annotations

from .registry import Claim, claim
from .tolerances import NOT_CHECKABLE

_NO_DATA = "no data of the cited experiments or of h/l in the model"


@claim("X1", figures=("fig14d", "fig15c"))
def agreement_with_experiments(R):
    """Section 5, Figs. 14a–c, 15a–b: the regimes agree qualitatively with experiments and CFD — the model
    holds no data of the cited experiments."""
    return Claim(
        "X1",
        "section 5, Figs. 14a-c, 15a-b",
        "the regimes agree qualitatively with experiments and CFD (Faltinsen, Hill, Frandsen, Zhang, Ikeda)",
        _NO_DATA,
        NOT_CHECKABLE,
        "—",
        "—",
    )


@claim("X2", figures=("fig02",))
def hardening_and_fill_depth(R):
    """Section 2.1: hardening (k > 0) corresponds to a fill depth h < h*, softening to h > h* — the model's k
    is a parameter, not computed from h/l."""
    return Claim(
        "X2",
        "section 2.1",
        "hardening (k > 0) corresponds to h < h*, softening to h > h*",
        _NO_DATA,
        NOT_CHECKABLE,
        "—",
        "—",
    )
