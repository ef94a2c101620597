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


def test_preferred_citation_is_this_replication_at_this_version():
    c = yaml.safe_load(CFF.read_text())
    pc = c["preferred-citation"]
    assert pc["type"] == "software" and pc["title"] == c["title"]
    assert pc["version"] == sloshrom.__version__ == c["version"]
    assert pc["date-released"] == c["date-released"]


def test_the_paper_reference_states_only_what_the_paper_states():
    # the paper's byline is "M. Farid and O. V. Gendelman", Faculty of Mechanical Engineering, Technion; its
    # text gives no journal, volume, pages, year or DOI: a reference that had them would be invented
    (ref,) = yaml.safe_load(CFF.read_text())["references"]
    assert [(a["family-names"], a["given-names"]) for a in ref["authors"]] == [("Farid", "M."), ("Gendelman", "O. V.")]
    assert "Technion" in ref["institution"]["name"]
    invented = {
        "journal",
        "year",
        "volume",
        "issue",
        "start",
        "end",
        "doi",
        "date-published",
        "month",
        "url",
        "collection-title",
        "publisher",
    }
    assert not invented & set(ref), sorted(invented & set(ref))
