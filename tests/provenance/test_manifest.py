"""Provenance manifest: hashes, config section hashes, git state."""
import hashlib
import json

import pytest

from sloshrom import __version__
from sloshrom.provenance.manifest import build_manifest, load_manifest, section_hash, sha256_file, write_manifest


def test_sha256_matches_hashlib(tmp_path):
    f = tmp_path / "a.bin"
    data = bytes(range(256)) * 5000
    f.write_bytes(data)
    assert sha256_file(f) == hashlib.sha256(data).hexdigest()


def test_section_hash_ignores_key_order_and_sees_values():
    a = {"eps": 0.05, "lams": [0.6, 0.4], "k": 1.3333333333333333}
    b = {"k": 1.3333333333333333, "lams": [0.6, 0.4], "eps": 0.05}
    assert section_hash(a) == section_hash(b)
    assert section_hash(a) != section_hash({**a, "eps": 0.050000001})
    assert section_hash(a) != section_hash({**a, "lams": [0.4, 0.6]})


def test_manifest_records_files_sections_and_software(tmp_path):
    (tmp_path / "fig.csv").write_text("x,y\n1,2\n")
    config = {"fig01": {"a": 1}, "figure_output": {"dpi": 300}}
    m = build_manifest([{"path": "fig.csv", "notebook": "notebooks/fig01.ipynb", "sections": ["fig01", "figure_output"]}],
                       config, tmp_path)
    rec = m["files"]["fig.csv"]
    assert rec["sha256"] == sha256_file(tmp_path / "fig.csv")
    assert rec["config_sections"] == {"fig01": section_hash({"a": 1}), "figure_output": section_hash({"dpi": 300})}
    assert m["software"]["version"] == __version__
    assert m["software"]["commit"] is None  # tmp_path is no git checkout
    assert "numpy" in m["environment"]["packages"]
    write_manifest(m, tmp_path / "M.json")
    assert load_manifest(tmp_path / "M.json") == json.loads(json.dumps(m))


def test_unknown_section_is_refused(tmp_path):
    (tmp_path / "f.csv").write_text("x\n1\n")
    with pytest.raises(KeyError, match="fig99"):
        build_manifest([{"path": "f.csv", "notebook": "n", "sections": ["fig99"]}], {}, tmp_path)


def test_git_state_of_this_checkout():
    from pathlib import Path

    from sloshrom.provenance.manifest import git_state

    s = git_state(Path(__file__).parents[2])
    if s["commit"] is not None:
        assert len(s["commit"]) == 40 and isinstance(s["dirty"], bool)
