"""The README's first screen says the verdict on the paper in the words of the published ledger: its verdict block
is docs/CLAIMS.md's section "The verdict", written by ``snakemake -c2 publish`` and compared by the check."""

from pathlib import Path

import pytest

from sloshrom.provenance.publish import README_BEGIN, README_END, readme_with_verdict, verdict_section

ROOT = Path(__file__).resolve().parents[2]

CLAIMS = """# CLAIMS

## The verdict

Of the paper's 3 statements tested here, 2 are confirmed.

| cause | refuted rows | what it means |

## Verdicts and criteria

...
"""


def test_the_block_is_replaced_by_the_ledgers_verdict():
    readme = f"# x\n\n{README_BEGIN}\n\nold words\n\n{README_END}\n\nrest\n"
    new = readme_with_verdict(readme, CLAIMS)
    assert "old words" not in new and "Of the paper's 3 statements tested here" in new
    assert new.endswith(f"{README_END}\n\nrest\n") and "Verdicts and criteria" not in new
    assert readme_with_verdict(new, CLAIMS) == new  # written once, it stays


def test_a_readme_without_the_block_or_a_ledger_without_the_section_is_refused():
    with pytest.raises(ValueError, match="verdict block"):
        readme_with_verdict("# no block\n", CLAIMS)
    with pytest.raises(ValueError, match="The verdict"):
        verdict_section("# CLAIMS\n\n## Other\n")


def test_the_committed_readme_says_the_published_verdict():
    readme, claims = ROOT / "README.md", ROOT / "docs" / "CLAIMS.md"
    text = readme.read_text(encoding="utf-8")
    assert readme_with_verdict(text, claims.read_text(encoding="utf-8")) == text, (
        "README.md's verdict block is not docs/CLAIMS.md's section The verdict: run `snakemake -c2 publish`"
    )
    block = text.split(README_BEGIN)[1].split(README_END)[0]
    assert "Of the paper's" in block and "| cause |" in block
