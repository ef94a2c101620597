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
    m = build_manifest(
        [{"path": "fig.csv", "notebook": "notebooks/fig01.ipynb", "sections": ["fig01", "figure_output"]}],
        config,
        tmp_path,
    )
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


def test_config_record_follows_snakemakes_merge_order(tmp_path):
    """config.yaml (the Snakefile's configfile) first, then each --configfile in order, then --config:
    an overlay adds to config.yaml, it does not replace it."""
    from sloshrom.provenance.manifest import config_record

    (tmp_path / "config.yaml").write_text("a: {x: 1}\nb: {y: 2}\n")
    (tmp_path / "tests").mkdir()
    (tmp_path / "tests" / "quick.yaml").write_text("b: {y: 3}\n")
    outside = tmp_path.parent / f"{tmp_path.name}-explore.yaml"
    outside.write_text("c: {z: 4}\n")
    try:
        rec = config_record(
            ["config.yaml"], [str(tmp_path / "tests" / "quick.yaml"), str(outside)], {"d": 5}, False, tmp_path
        )
    finally:
        outside.unlink()
    assert [(r["path"], r["role"], r["sections"]) for r in rec] == [
        ("config.yaml", "configfile", ["a", "b"]),
        ("tests/quick.yaml", "--configfile", ["b"]),  # inside the checkout: relative, so it moves with it
        (str(outside), "--configfile", ["c"]),  # outside: absolute
        (None, "--config", ["d"]),
    ]
    assert rec[0]["sha256"] == sha256_file(tmp_path / "config.yaml") and "content" not in rec[0]
    assert rec[1]["content"] == "b: {y: 3}\n" and rec[2]["content"] == "c: {z: 4}\n"
    assert rec[3]["content"] == "d: 5\n"
    assert not any(r["replaced"] for r in rec)
    replaced = config_record(["config.yaml"], [str(tmp_path / "tests" / "quick.yaml")], {}, True, tmp_path)
    assert [r["replaced"] for r in replaced] == [True, False]


def test_config_record_reads_strictly_as_the_workflow_does(tmp_path):
    """The manifest's record reads each config file with the one strict loader (sloshrom.pipeline.config): a
    key written twice is refused, naming the file and the line, as the workflow and verify refuse it."""
    from sloshrom.pipeline.config import ConfigError
    from sloshrom.provenance.manifest import config_record

    (tmp_path / "config.yaml").write_text("a:\n  x: 1\n  x: 2\n")
    with pytest.raises(ConfigError, match=r"config\.yaml, line 3: duplicate key 'x'"):
        config_record(["config.yaml"], [], {}, False, tmp_path)


def test_workflow_config_record_reads_the_runs_sources_in_snakemakes_order(tmp_path):
    """workflow.configfiles lists the --configfile files first, then the Snakefile's configfile."""
    from types import SimpleNamespace

    from sloshrom.provenance.manifest import workflow_config_record

    (tmp_path / "config.yaml").write_text("a: {x: 1}\n")
    (tmp_path / "quick.yaml").write_text("a: {x: 2}\n")
    workflow = SimpleNamespace(
        configfiles=["quick.yaml", "config.yaml"],
        overwrite_configfiles=["quick.yaml"],
        config_settings=SimpleNamespace(config={"b": 1}, replace_workflow_config=True),
    )
    rec = workflow_config_record(workflow, tmp_path)
    assert [(r["path"], r["role"], r["replaced"]) for r in rec] == [
        ("config.yaml", "configfile", True),
        ("quick.yaml", "--configfile", False),
        (None, "--config", False),
    ]


def test_old_or_broken_manifest_is_refused_with_the_remedy(tmp_path):
    from sloshrom.provenance.manifest import ManifestError

    f = tmp_path / "M.json"
    f.write_text('{"format": 1, "files": {}}')
    with pytest.raises(ManifestError, match=r"format = 1 .* need 2; rebuild it: snakemake"):
        load_manifest(f)
    f.write_text('{"format": 2, "fi')
    with pytest.raises(ManifestError, match="not a readable manifest"):
        load_manifest(f)
    with pytest.raises(ManifestError, match="no manifest at"):
        load_manifest(tmp_path / "none.json")
