"""The provenance manifest and the verify command on the real workflow (CI overlay: coarse regime maps).

Reads `paper_figures/MANIFEST.json` built in a copy of the tracked sources (conftest.py: full_build), then: a
clean rebuild by `python -m sloshrom.provenance.verify` reports every output identical; a config change is
reported as exactly the outputs of the sections that changed; one tampered CSV value is detected and named.
"""

import io
import json
import shutil

import pytest

from sloshrom.pipeline.config import load_layers, merge_layers
from sloshrom.provenance.manifest import section_hash
from sloshrom.provenance.verify import config_changes, verify

from conftest import CI_CONFIGS as CONFIGS

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def built(full_build):
    """The workflow built to `paper_figures/MANIFEST.json` in a fresh clone (conftest.py: full_build, shared by
    the session; read it only)."""
    return full_build, json.loads((full_build / "paper_figures" / "MANIFEST.json").read_text())


def _config(repo):
    return merge_layers(load_layers([repo / f for f in CONFIGS]))[0]


def test_manifest_covers_every_output_with_its_sections(built):
    repo, m = built
    files = m["files"]
    for fig in ["fig02", "fig08", "fig13", "fig15c", "errata_comparison", "regime_map_fig8_set", "basins"]:
        for ext in ("png", "pdf", "csv"):
            assert f"paper_figures/{fig}.{ext}" in files
    assert "ERRATA.md" in files and "CLAIMS.md" in files
    cfg = _config(repo)
    assert files["paper_figures/fig08.csv"]["notebook"] == "notebooks/fig08_bifurcation_diagrams.ipynb"
    # fig08 names a parameter set, so the set's section is recorded too (a change of the set is a change of Fig. 8)
    assert files["paper_figures/fig08.csv"]["config_sections"] == {
        "fig08": section_hash(cfg["fig08"]),
        "figure_output": section_hash(cfg["figure_output"]),
        "parameter_sets": section_hash(cfg["parameter_sets"]),
    }
    assert m["software"]["commit"] and m["software"]["dirty"] is False
    # Snakemake's merge: the Snakefile's config.yaml, then each --configfile in order
    assert [(r["path"], r["role"]) for r in m["config_files"]] == [
        ("config.yaml", "configfile"),
        *((f, "--configfile") for f in CONFIGS),
    ]
    assert m["environment"]["packages"]["numpy"]


def test_clean_rebuild_verifies_identical(built):
    repo, m = built
    buf = io.StringIO()
    rc = verify(repo, out=buf)
    text = buf.getvalue()
    assert rc == 0, text
    assert f"summary: {len(m['files'])} identical" in text


def test_config_change_touches_exactly_its_outputs(built):
    repo, m = built
    cfg = _config(repo)
    cfg["fig08"] = {**cfg["fig08"], "N_max": cfg["fig08"]["N_max"] + 0.1}
    # Fig. 8's three files, and CLAIMS.md, whose Fig. 8 claims read the section; nothing else
    fig08 = [f"paper_figures/fig08.{e}" for e in ("csv", "pdf", "png")]
    assert config_changes(m, cfg) == {"fig08": ["CLAIMS.md"] + fig08}
    cfg = _config(repo)
    cfg["errata"] = {**cfg["errata"], "unused_key_for_the_test": 1}
    touched = config_changes(m, cfg)
    assert set(touched) == {"errata"}
    # ERRATA.md, the comparison figure, and CLAIMS.md, which cites the errata by the numbers ERRATA.md gives them
    assert set(touched["errata"]) == {"ERRATA.md", "CLAIMS.md"} | {
        f"paper_figures/errata_comparison.{e}" for e in ("csv", "pdf", "png")
    }


def test_tampered_csv_value_is_detected_and_named(built, tmp_path):
    repo, m = built
    copy = tmp_path / "copy"
    shutil.copytree(repo, copy, symlinks=True)  # an exact copy of the build stands for the rebuild
    f = copy / "paper_figures" / "fig08.csv"
    lines = f.read_text().splitlines()
    header = [i for i, line in enumerate(lines) if not line.startswith("#")][0]
    cols = lines[header].split(",")
    row = lines[header + 5].split(",")
    j = next(
        i for i, v in enumerate(row) if v not in ("", "True", "False") and v.replace(".", "").lstrip("-").isdigit()
    )
    row[j] = repr(float(row[j]) * 1.5 + 1.0)
    lines[header + 5] = ",".join(row)
    f.write_text("\n".join(lines) + "\n")
    buf = io.StringIO()
    rc = verify(copy, rebuilt=repo, out=buf)
    text = buf.getvalue()
    assert rc == 1
    assert "changed since build  paper_figures/fig08.csv" in text
    assert "differs            paper_figures/fig08.csv" in text and f"column {cols[j]!r}, row 4" in text
    assert [line for line in text.splitlines() if line.startswith("differs")] == [
        line for line in text.splitlines() if line.startswith("differs            paper_figures/fig08.csv")
    ]
