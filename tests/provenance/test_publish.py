"""sloshrom.provenance.publish: the gallery, the published copy docs/ and its check, on a miniature build.

The miniature build in tmp_path has what the workflow's gallery rule reads (two figures, their executed
notebooks, captions, the claim table results/claims.csv, CLAIMS.md, ERRATA.md, MANIFEST.json); every
expected value below is typed from that tree, not from the code's output.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from sloshrom.provenance import publish as pub
from sloshrom.studies.claims.table import COLUMNS

ROOT = Path(__file__).resolve().parents[2]

CONFIG = {"alpha": {"n": 7}, "maps": {"m1": {"lam_max": 0.6}}}


def _notebook(stamp: str, version: str, output: str = "N = 1.25") -> dict:
    """An executed notebook as papermill leaves it: stamps in the notebook's and the cells' metadata."""
    return {
        "nbformat": 4,
        "nbformat_minor": 5,
        "metadata": {
            "language_info": {"name": "python", "version": version},
            "papermill": {"start_time": stamp, "end_time": stamp, "duration": 1.5, "parameters": {"n": 7}},
        },
        "cells": [
            {
                "cell_type": "code",
                "execution_count": 1,
                "id": "c1",
                "source": "print(N)",
                "metadata": {
                    "execution": {"iopub.status.busy": stamp},
                    "papermill": {"start_time": stamp, "end_time": stamp, "duration": 0.1, "status": "completed"},
                },
                "outputs": [{"output_type": "stream", "name": "stdout", "text": output + "\n"}],
            }
        ],
    }


def _claims_table(rows) -> pd.DataFrame:
    return pd.DataFrame([{c: r.get(c, "") for c in COLUMNS} for r in rows], columns=list(COLUMNS))


CLAIMS = [
    {
        "id": "T1",
        "figures": "alpha",
        "statement": "λ_cr,H = 0.268",
        "paper": "0.268",
        "computed": "0.268055",
        "tolerance": "3 decimals",
        "verdict": "confirmed",
    },
    {
        "id": "M3-m1",
        "figures": "map_m1 alpha",
        "statement": "a weak | modulation",
        "paper": "weak-qp",
        "computed": "2.1%",
        "tolerance": "≥ 90%",
        "verdict": "refuted",
    },
    {"id": "X9", "figures": "", "statement": "on no figure", "verdict": "not checkable"},
]

SPEC = {
    "figures": [
        {
            "name": "alpha",
            "png": "paper_figures/alpha.png",
            "notebook": "alpha_nb",
            "caption": "workflow/report/alpha.rst",
            "category": "Paper figures",
        },
        {
            "name": "map_m1",
            "png": "paper_figures/map_m1.png",
            "notebook": "map_m1",
            "caption": "workflow/report/map.rst",
            "wildcards": {"map": "m1"},
            "category": "Beyond the paper",
        },
    ],
    "claims": "CLAIMS.md",
    "claims_table": "results/claims.csv",
    "errata": "ERRATA.md",
    "manifest": "paper_figures/MANIFEST.json",
    "config": CONFIG,
}


def _manifest(commit="abc", dirty=False, png_sha="11", config_files=None) -> dict:
    return {
        "format": 2,
        "software": {"name": "sloshrom", "version": "0.1.0", "commit": commit, "dirty": dirty},
        "environment": {"python": "3.11.7", "packages": {"numpy": "2.0"}},
        "config_files": config_files
        if config_files is not None
        else [{"path": "config.yaml", "role": "configfile", "sha256": "cf", "sections": ["alpha"], "replaced": False}],
        "files": {
            "paper_figures/alpha.png": {
                "sha256": png_sha,
                "bytes": 3,
                "notebook": "notebooks/alpha_nb.ipynb",
                "config_sections": {"alpha": "aa"},
            }
        },
    }


def _build(root: Path, stamp="2026-01-01T00:00:00", version="3.11.7") -> Path:
    """A miniature completed build in ``root`` (what `snakemake -c2` leaves for the gallery rule)."""
    (root / "workflow" / "report").mkdir(parents=True)
    (root / "workflow" / "report" / "alpha.rst").write_text(
        '**Fig. A — the alpha figure.** Drawn with n = {{ snakemake.config["alpha"]["n"] }} points, ``code``.\n'
    )
    (root / "workflow" / "report" / "map.rst").write_text(
        '{% set m = snakemake.config["maps"][snakemake.wildcards.map] %}\n'
        "**Map {{ snakemake.wildcards.map }} (not in the paper).** λ up to {{ m['lam_max'] }}.\n"
    )
    (root / "paper_figures").mkdir()
    (root / "paper_figures" / "alpha.png").write_bytes(b"PNG-alpha")
    (root / "paper_figures" / "map_m1.png").write_bytes(b"PNG-map")
    (root / "paper_figures" / "MANIFEST.json").write_text(json.dumps(_manifest(), indent=2))
    nbdir = root / "results" / "notebooks"
    nbdir.mkdir(parents=True)
    for nb in ("alpha_nb", "map_m1"):
        (nbdir / f"{nb}.ipynb").write_text(json.dumps(_notebook(stamp, version)))
        (nbdir / f"{nb}.html").write_text(f"<html>{nb}</html>")
    _claims_table(CLAIMS).to_csv(root / "results" / "claims.csv", index=False)
    (root / "CLAIMS.md").write_text("# CLAIMS\n")
    (root / "ERRATA.md").write_text("# Errata\n\n| Eq. | Verdict |\n|---|---|\n| (1) | holds |\n")
    pub.write_gallery(SPEC, root)
    return root


@pytest.fixture
def build(tmp_path):
    return _build(tmp_path / "build")


def _sha(p: Path) -> str:
    return hashlib.sha256(p.read_bytes()).hexdigest()


# ------------------------------------------------------------------ the gallery


def test_gallery_shows_each_figure_with_caption_verdicts_and_links(build):
    text = (build / pub.GALLERY).read_text()
    alpha = text[text.index('<a id="alpha"></a>') : text.index('<a id="map_m1"></a>')]
    map_m1 = text[text.index('<a id="map_m1"></a>') :]
    # image, caption (its Jinja fields filled in from the config and the wildcards), notebook links
    assert "### Fig. A — the alpha figure\n" in alpha and "![Fig. A — the alpha figure](figures/alpha.png)" in alpha
    assert "Drawn with n = 7 points, ``code``." in alpha
    assert "[`alpha_nb.ipynb`](notebooks/alpha_nb.ipynb) ([HTML](notebooks/alpha_nb.html))" in alpha
    assert "**Map m1 (not in the paper).** λ up to 0.6." in map_m1
    # the verdicts: the claims on each figure, as rows (a "|" in a cell escaped), none of another figure's
    assert "| T1 | λ_cr,H = 0.268 | 0.268 | 0.268055 | 3 decimals | **confirmed** |" in alpha
    assert "| M3-m1 | a weak \\| modulation | weak-qp | 2.1% | ≥ 90% | **refuted** |" in alpha
    assert "**Verdicts** (1 confirmed, 1 refuted)" in alpha
    assert "M3-m1" in map_m1 and "T1 |" not in map_m1 and "X9" not in text
    # contents: every figure with its verdict counts, in sections by category; the ledger's total
    assert "| [Fig. A — the alpha figure](#alpha) | 1 confirmed, 1 refuted |" in text
    assert "| [Map m1 (not in the paper)](#map_m1) | 1 refuted |" in text
    assert text.index("## Paper figures") < text.index("alpha.png") < text.index("## Beyond the paper")
    assert "(3 claims: 1 confirmed, 1 refuted, 1 not checkable)" in text


def test_a_figure_without_claims_says_so(tmp_path):
    root = _build(tmp_path / "b")
    _claims_table(CLAIMS[:1]).to_csv(root / "results" / "claims.csv", index=False)
    pub.write_gallery(SPEC, root)
    text = (root / pub.GALLERY).read_text()
    assert "no claim of CLAIMS.md is on this figure" in text[text.index('<a id="map_m1"></a>') :]
    assert "| [Map m1 (not in the paper)](#map_m1) | — |" in text


def test_a_claim_on_a_figure_the_gallery_lacks_is_an_error(build):
    _claims_table(CLAIMS + [{"id": "Z", "figures": "fig99", "verdict": "confirmed"}]).to_csv(
        build / "results" / "claims.csv", index=False
    )
    with pytest.raises(ValueError, match=r"\['fig99'\]"):
        pub.write_gallery(SPEC, build)


def test_caption_with_an_unknown_field_is_an_error():
    with pytest.raises(Exception, match="nope"):
        pub.render_caption('{{ snakemake.config["nope"] }}', CONFIG)
    assert pub.render_caption("x = {{ snakemake.wildcards.map }}", CONFIG, {"map": "m1"}) == "x = m1"
    assert pub.caption_title("**Fig. 2 — masses.** text", "fig02") == "Fig. 2 — masses"
    assert pub.caption_title("no bold", "fig02") == "fig02"


def test_index_lists_every_published_file_once(build):
    index = json.loads((build / pub.INDEX).read_text())
    assert {e["docs"]: (e["build"], e["compare"]) for e in index} == {
        "README.md": ("results/publish/README.md", "bytes"),
        "CLAIMS.md": ("CLAIMS.md", "bytes"),
        "ERRATA.md": ("ERRATA.md", "bytes"),
        "MANIFEST.json": ("paper_figures/MANIFEST.json", "manifest"),
        "figures/alpha.png": ("paper_figures/alpha.png", "bytes"),
        "figures/map_m1.png": ("paper_figures/map_m1.png", "bytes"),
        "notebooks/alpha_nb.html": ("results/notebooks/alpha_nb.html", "bytes"),
        "notebooks/alpha_nb.ipynb": ("results/notebooks/alpha_nb.ipynb", "notebook"),
        "notebooks/map_m1.html": ("results/notebooks/map_m1.html", "bytes"),
        "notebooks/map_m1.ipynb": ("results/notebooks/map_m1.ipynb", "notebook"),
    }
    clash = {**SPEC, "figures": SPEC["figures"] + [{**SPEC["figures"][0], "png": "elsewhere/alpha.png"}]}
    with pytest.raises(ValueError, match="docs/figures/alpha.png would come from both"):
        pub.published_index(clash)


# ------------------------------------------------------------------ publish and check


def test_publish_copies_the_build_and_the_check_passes(build):
    docs = build / "docs"
    (docs / "figures").mkdir(parents=True)
    (docs / "figures" / "old.png").write_bytes(b"old")  # a figure the build no longer makes
    written = pub.publish(build)
    assert not (docs / "figures" / "old.png").exists()
    assert sorted(p.relative_to(docs).as_posix() for p in docs.rglob("*") if p.is_file()) == written
    assert len(written) == 10
    for rel, src in [
        ("figures/alpha.png", "paper_figures/alpha.png"),
        ("README.md", pub.GALLERY),
        ("MANIFEST.json", "paper_figures/MANIFEST.json"),
        ("CLAIMS.md", "CLAIMS.md"),
        ("notebooks/map_m1.html", "results/notebooks/map_m1.html"),
    ]:
        assert _sha(docs / rel) == _sha(build / src), rel
    # the notebook copy has no execution stamps, and everything else of the notebook
    nb = json.loads((docs / "notebooks" / "alpha_nb.ipynb").read_text())
    assert "start_time" not in json.dumps(nb) and "iopub" not in json.dumps(nb) and "3.11.7" not in json.dumps(nb)
    assert nb["cells"][0]["outputs"][0]["text"] == "N = 1.25\n"
    assert nb["metadata"]["papermill"]["parameters"] == {"n": 7}
    assert pub.check_published(build) == []


def test_check_reports_stale_missing_and_extra_files(build):
    docs = build / "docs"
    pub.publish(build)
    (build / "paper_figures" / "alpha.png").write_bytes(b"PNG-alpha, rebuilt differently")
    (docs / "notebooks" / "map_m1.html").unlink()
    (docs / "figures" / "stray.png").write_bytes(b"x")
    problems = pub.check_published(build)
    assert len(problems) == 3, problems
    stale, missing, extra = problems
    want = hashlib.sha256(b"PNG-alpha, rebuilt differently").hexdigest()[:12]
    have = hashlib.sha256(b"PNG-alpha").hexdigest()[:12]
    assert stale.startswith("stale docs/figures/alpha.png") and have in stale and want in stale
    assert "paper_figures/alpha.png" in stale and "snakemake -c2 publish" in stale
    assert missing.startswith("missing docs/notebooks/map_m1.html") and "results/notebooks/map_m1.html" in missing
    assert extra.startswith("extra docs/figures/stray.png")
    pub.publish(build)
    assert pub.check_published(build) == []


def test_a_rerun_notebook_is_not_stale_but_a_changed_output_is(build):
    pub.publish(build)
    nb = build / "results" / "notebooks" / "alpha_nb.ipynb"
    nb.write_text(json.dumps(_notebook("2027-06-30T12:00:00", "3.11.9"), indent=4))  # another run, same content
    assert pub.check_published(build) == []
    nb.write_text(json.dumps(_notebook("2027-06-30T12:00:00", "3.11.9", output="N = 1.26")))
    (problem,) = pub.check_published(build)
    assert problem.startswith("stale docs/notebooks/alpha_nb.ipynb") and "execution stamps" in problem


def test_manifest_is_compared_without_the_build_environment(build):
    pub.publish(build)
    path = build / "paper_figures" / "MANIFEST.json"
    rebuilt = _manifest(commit="def", dirty=True)
    rebuilt["environment"] = {"python": "3.11.9", "packages": {"numpy": "2.1", "bifpy": "0.3.0"}}
    path.write_text(json.dumps(rebuilt, indent=1))
    assert pub.check_published(build) == []
    path.write_text(json.dumps(_manifest(commit="def", png_sha="22")))
    (problem,) = pub.check_published(build)
    assert problem.startswith("stale docs/MANIFEST.json") and "paper_figures/alpha.png: sha256" in problem


def test_check_without_a_build_says_to_build_first(tmp_path):
    (problem,) = pub.check_published(tmp_path)
    assert "results/publish/index.json" in problem and "snakemake -c2" in problem


def test_check_names_a_build_output_that_is_gone(build):
    pub.publish(build)
    (build / "ERRATA.md").unlink()
    (problem,) = pub.check_published(build)
    assert problem.startswith("build incomplete: ERRATA.md")


_CANONICAL = {"path": "config.yaml", "role": "configfile", "replaced": False}


@pytest.mark.parametrize(
    "config_files",
    [
        [_CANONICAL, {"path": "quick.yaml", "role": "--configfile", "replaced": False}],  # an overlay
        [_CANONICAL, {"path": None, "role": "--config", "replaced": False}],  # --config values
        [{**_CANONICAL, "replaced": True}, {"path": "x.yaml", "role": "--configfile", "replaced": False}],
        ["config.yaml", "tests/config_ci.yaml"],  # format 1: paths
    ],
)
def test_publish_refuses_a_build_with_another_config(build, config_files):
    (build / "paper_figures" / "MANIFEST.json").write_text(json.dumps(_manifest(config_files=config_files)))
    with pytest.raises(ValueError, match="canonical build only"):
        pub.publish(build)
    assert not (build / "docs").exists()


def test_main_publishes_checks_and_exits_1_when_stale(build, capsys):
    assert pub.main(["--root", str(build), "--check"]) == 1  # nothing published yet: every file missing
    assert capsys.readouterr().out.count("missing docs/") == 10
    assert pub.main(["--root", str(build)]) == 0
    assert "published 10 files" in capsys.readouterr().out
    assert pub.main(["--root", str(build), "--check"]) == 0
    assert "up to date" in capsys.readouterr().out
    (build / "CLAIMS.md").write_text("# CLAIMS, changed\n")
    assert pub.main(["--root", str(build), "--check"]) == 1
    assert capsys.readouterr().out.startswith("stale docs/CLAIMS.md")


def test_ledger_as_html_keeps_its_tables(tmp_path):
    html = pub.markdown_html("# Errata\n\n| Eq. | Verdict |\n|---|---|\n| (1) | **holds** |\n", "ERRATA.md")
    assert "<title>ERRATA.md</title>" in html and "<table>" in html
    assert re.search(r"<td>\s*<strong>holds</strong>\s*</td>", html)


# ------------------------------------------------------------------ the workflow's rules


def test_publish_is_not_part_of_the_default_target():
    """`snakemake -c2` builds the gallery (in results/) but never writes docs/: rule publish runs only when
    asked for (`snakemake -c2 publish`)."""

    def jobs(*args):
        proc = subprocess.run(
            [sys.executable, "-m", "snakemake", "-n", "--nolock", "--forceall", *args],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
        assert proc.returncode == 0, proc.stdout + proc.stderr
        stats = proc.stdout[proc.stdout.index("Job stats") :]
        return set(re.findall(r"^(\w+)\s+\d+$", stats, re.M))

    default = jobs()
    assert {"gallery", "report_ledgers"} <= default and "publish" not in default
    assert "publish" in jobs("publish")


def test_sloshrom_verify_published_checks_docs_against_the_build(build, capsys):
    # the CI's check of the published copy goes through `sloshrom verify --published`: no rebuild, the
    # same report as publish --check, exit 1 when docs/ is stale, 0 once refreshed
    from sloshrom.cli import main as sloshrom_main

    assert sloshrom_main(["verify", "--repo", str(build), "--published"]) == 1
    out = capsys.readouterr().out
    assert out.count("missing docs/") == 10 and "verify: FAILED (published copy" in out
    pub.publish(build)
    assert sloshrom_main(["verify", "--repo", str(build), "--published"]) == 0
    assert "verify: OK (published copy" in capsys.readouterr().out
    (build / "paper_figures" / "alpha.png").write_bytes(b"PNG-alpha, rebuilt differently")
    assert sloshrom_main(["verify", "--repo", str(build), "--published", str(build / "docs")]) == 1
    assert "stale docs/figures/alpha.png" in capsys.readouterr().out
