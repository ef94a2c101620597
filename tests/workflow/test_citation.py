"""CITATION.cff names the software and the paper it reproduces; its version is the package's."""
from pathlib import Path

import yaml

import sloshrom

CFF = Path(__file__).parents[2] / "CITATION.cff"


def test_version_is_the_single_package_version():
    # the version lives in src/sloshrom/_version.py; CITATION.cff must repeat exactly that
    assert yaml.safe_load(CFF.read_text())["version"] == sloshrom.__version__


def test_references_the_reproduced_paper():
    c = yaml.safe_load(CFF.read_text())
    assert c["cff-version"] == "1.2.0" and c["type"] == "software"
    (ref,) = c["references"]
    assert ref["type"] == "article"
    assert "Moderately Nonlinear Liquid Sloshing" in ref["title"]
    assert [a["family-names"] for a in ref["authors"]] == ["Farid", "Gendelman"]
