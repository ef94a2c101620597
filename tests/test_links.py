"""Every relative link of the committed Markdown a reader opens on the repository host (README.md,
CONTRIBUTING.md, paper_figures/README.md and the published copy docs/, AUTO07P.md included) resolves to a
committed file or folder: generated files that are not committed (ERRATA.md and CLAIMS.md at the top,
paper_figures/*.png) are dead links there. And every page of docs/ is reached: linked from the gallery
(docs/README.md) and from README.md."""

import os
import re
import subprocess
from pathlib import Path
from urllib.parse import unquote

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: inline Markdown links and images, ``[text](target)`` / ``![alt](target "title")``; reference definitions
#: ``[label]: target``
_INLINE = re.compile(r"\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
_REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)", re.M)
#: fenced code blocks and code spans: a link shown as code is not a link
_CODE = re.compile(r"```.*?```|`[^`\n]*`", re.S)


def _tracked() -> list[str]:
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        pytest.skip(f"not a git checkout ({out.stderr.strip()}): the committed files are unknown")
    return out.stdout.splitlines()


def relative_links(text: str) -> list[str]:
    """The relative targets of the Markdown links in ``text`` (no scheme, not a same-page anchor), without
    their ``#anchor``, percent-decoded; links inside code are not links."""
    text = _CODE.sub("", text)
    targets = [m.group(1) for m in _INLINE.finditer(text)] + [m.group(1) for m in _REFERENCE.finditer(text)]
    return [unquote(t.split("#")[0]) for t in targets if not re.match(r"^[A-Za-z][A-Za-z0-9+.-]*:", t) and t[0] != "#"]


def dead_links(root: Path, files: list[str]) -> list[str]:
    """``"doc -> target"`` for each relative link of the Markdown files among ``files`` (README.md,
    CONTRIBUTING.md, paper_figures/README.md, docs/**.md; read from ``root``) that names no file or folder
    of ``files``."""
    tracked = set(files)
    folders = {str(p) for f in files for p in Path(f).parents if str(p) != "."}
    docs = [f for f in files if f in ("README.md", "CONTRIBUTING.md", "paper_figures/README.md")] + [
        f for f in files if f.startswith("docs/") and f.endswith(".md")
    ]
    dead = []
    for doc in docs:
        for target in relative_links((root / doc).read_text(encoding="utf-8")):
            path = os.path.normpath(Path(doc).parent / target)
            if path not in tracked and path not in folders:
                dead.append(f"{doc} -> {target}")
    return dead


def test_the_link_reader_finds_links_and_skips_code_and_urls():
    text = (
        '[a](x/y.md) ![b](img.png "t") [c](https://e.org/z) [d](#here) `[e](not/a/link)`\n'
        "```\n[f](in/a/block.md)\n```\n[ref]: ../up.md\n[g](dir/with%20space.md#part)"
    )
    assert sorted(relative_links(text)) == sorted(["x/y.md", "img.png", "../up.md", "dir/with space.md"])


def test_a_link_to_a_file_that_is_not_committed_is_dead(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "README.md").write_text("[errata](ERRATA.md), [published](docs/ERRATA.md), [gallery](docs/)")
    (tmp_path / "docs" / "README.md").write_text("[up](../README.md) [fig](figures/fig02.png)")
    (tmp_path / "ERRATA.md").write_text("generated: on disk, not committed")
    (tmp_path / "docs" / "ERRATA.md").write_text("the published copy, committed")
    files = ["README.md", "docs/README.md", "docs/ERRATA.md"]
    assert dead_links(tmp_path, files) == ["README.md -> ERRATA.md", "docs/README.md -> figures/fig02.png"]


def test_every_relative_link_resolves_to_a_committed_file():
    dead = dead_links(ROOT, _tracked())
    assert not dead, "links to files that are not committed:\n" + "\n".join(dead)


def unlinked_pages(root: Path, files: list[str]) -> list[str]:
    """``"doc -> page"`` for each Markdown page of docs/ among ``files`` (docs/*.md but the gallery
    docs/README.md) that the gallery or README.md does not link to."""
    pages = [f for f in files if f.startswith("docs/") and f.endswith(".md") and f != "docs/README.md"]
    missing = []
    for doc in ("docs/README.md", "README.md"):
        if doc not in files:
            continue
        linked = {
            os.path.normpath(Path(doc).parent / t) for t in relative_links((root / doc).read_text(encoding="utf-8"))
        }
        missing += [f"{doc} -> {page}" for page in pages if page not in linked]
    return missing


def test_a_page_of_docs_that_nothing_links_to_is_found(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "README.md").write_text("[gallery](docs/README.md), [errata](docs/ERRATA.md)")
    (tmp_path / "docs" / "README.md").write_text("[errata](ERRATA.md) [auto](AUTO07P.md)")
    files = ["README.md", "docs/README.md", "docs/ERRATA.md", "docs/AUTO07P.md"]
    for f in files[2:]:
        (tmp_path / f).write_text("# a page\n")
    assert unlinked_pages(tmp_path, files) == ["README.md -> docs/AUTO07P.md"]


def test_every_page_of_docs_is_linked_from_the_gallery_and_the_readme():
    missing = unlinked_pages(ROOT, _tracked())
    assert not missing, "pages of docs/ that are not linked:\n" + "\n".join(missing)
