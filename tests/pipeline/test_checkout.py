"""sloshrom.pipeline.checkout: a checkout that cannot be written is found before any job, with what to do
instead; no target may lie outside the checkout. (The read-only checkout end to end:
tests/workflow/test_guarantees.py.)"""

from __future__ import annotations

import os

from sloshrom.pipeline import checkout


def test_a_writable_checkout_has_nothing_to_report(tmp_path):
    (tmp_path / "results").mkdir()
    assert checkout.unwritable(tmp_path) == []


def test_an_unwritable_checkout_or_folder_is_reported(tmp_path, monkeypatch):
    """os.access mocked: as root, chmod does not make a folder unwritable."""
    (tmp_path / ".snakemake").mkdir()
    (tmp_path / "results").mkdir()
    denied = {str(tmp_path), str(tmp_path / ".snakemake")}
    real = os.access
    monkeypatch.setattr(checkout.os, "access", lambda p, mode: str(p) not in denied and real(p, mode))
    assert checkout.unwritable(tmp_path) == [str(tmp_path), str(tmp_path / ".snakemake")]
    denied = {str(tmp_path / "results")}
    assert checkout.unwritable(tmp_path) == [str(tmp_path / "results")]


def test_the_message_says_what_to_do_instead(tmp_path):
    msg = checkout.read_only_message(tmp_path, [str(tmp_path)])
    assert f"this checkout cannot be written: {tmp_path}" in msg
    assert f"cp -a {tmp_path} ~/sloshrom && cd ~/sloshrom && snakemake -c2" in msg
    assert "not with --directory elsewhere" in msg and "Nothing was run or written" in msg


def test_paths_outside_the_checkout_are_found(tmp_path):
    inside = ["paper_figures/fig02.png", "results/regimes/maps/a/../b/points.csv", str(tmp_path / "CLAIMS.md")]
    bad = ["results/regimes/maps/../../../../x/points.csv", "/tmp/x/boundaries.csv", "../sibling/f"]
    assert checkout.outside(inside + bad, tmp_path) == bad
