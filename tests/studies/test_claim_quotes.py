"""Every row of the ledger's main table quotes the paper verbatim (whitespace aside), with its place.

The quotes are registered with the claim functions (:func:`sloshrom.studies.claims.registry.claim`), so they
are checked here without any result. The paper's text is ``../shared/paper/`` next to the checkout, which a
user's clone does not have: the test that reads it skips there, saying so.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from sloshrom.studies.claims import CLAIMS
from sloshrom.studies.claims.tolerances import BEYOND, PAPER

PAPER_DIR = Path(__file__).resolve().parents[2].parent / "shared" / "paper"


def _squeeze(text: str) -> str:
    """The text with all whitespace removed: a quote matches across the paper's line breaks and spacing."""
    return re.sub(r"\s+", "", text)


def _paper_text() -> str:
    files = sorted(PAPER_DIR.glob("*.txt")) if PAPER_DIR.is_dir() else []
    if not files:
        pytest.skip(f"the paper's text is not here ({PAPER_DIR}: a user's clone has no ../shared/)")
    return "\n".join(f.read_text(encoding="utf-8") for f in files)


def test_every_statement_of_the_paper_has_a_quote_and_a_place():
    for c in CLAIMS:
        assert c.kind in (PAPER, BEYOND), c.id
        if c.kind == PAPER:
            assert c.quote.strip() and c.place.strip(), c.id


@pytest.mark.parametrize("entry", [c for c in CLAIMS if c.kind == PAPER], ids=lambda c: c.id)
def test_the_quote_is_verbatim(entry):
    text = _squeeze(_paper_text())
    assert _squeeze(entry.quote) in text, f"{entry.id}: the quote is not in the paper: {entry.quote!r}"


def test_a_changed_quote_is_caught():
    """The check is not vacuous: a one-character change of a real quote is not found."""
    text = _squeeze(_paper_text())
    quote = next(c.quote for c in CLAIMS if c.id == "M1")
    assert _squeeze(quote) in text
    assert _squeeze(quote.replace("(11)", "(12)")) not in text


def test_registration_refuses_a_paper_row_without_its_quote():
    from sloshrom.studies.claims.registry import claim

    with pytest.raises(ValueError, match="quote"):
        claim("Z9")(lambda R: None)
