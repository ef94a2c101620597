"""The verify command on a miniature workflow: identical, numerically equal, differs, config changes."""
import io
import subprocess
import sys
import textwrap

import pytest

from sloshrom.provenance.manifest import build_manifest, write_manifest
from sloshrom.provenance.verify import compare_csv, config_changes, verify

SNAKEFILE = textwrap.dedent('''
    configfile: "config.yaml"
    rule all:
        input: "out/a.csv", "out/b.csv"
    rule a:
        output: "out/a.csv"
        params: v=config["secA"]["v"]
        run:
            with open(output[0], "w") as f:
                f.write("x,y\\n")
                for i in range(5):
                    f.write(f"{i},{params.v * i / 3!r}\\n")
    rule b:
        output: "out/b.csv"
        params: w=config["secB"]["w"]
        run:
            with open(output[0], "w") as f:
                f.write("name,z\\nfoo," + repr(params.w) + "\\n")
''')


@pytest.fixture
def built(tmp_path):
    """A built miniature workflow with its manifest, as the real pipeline leaves it."""
    repo = tmp_path / "repo"
    repo.mkdir()
    (repo / "Snakefile").write_text(SNAKEFILE)
    (repo / "config.yaml").write_text("secA:\n  v: 1.5\nsecB:\n  w: 2.0\n")
    subprocess.run([sys.executable, "-m", "snakemake", "-c1", "--quiet"], cwd=repo, check=True, capture_output=True)
    config = {"secA": {"v": 1.5}, "secB": {"w": 2.0}}
    m = build_manifest([{"path": "out/a.csv", "notebook": "rule a", "sections": ["secA"]},
                        {"path": "out/b.csv", "notebook": "rule b", "sections": ["secB"]}], config, repo)
    m["config_files"] = ["config.yaml"]
    write_manifest(m, repo / "out" / "MANIFEST.json")
    # verify rebuilds "out/MANIFEST.json"; in the miniature workflow give it a rule that copies the original
    with open(repo / "Snakefile", "a") as f:
        f.write(textwrap.dedent('''
            rule manifest:
                input: "out/a.csv", "out/b.csv"
                output: "out/MANIFEST.json"
                shell: "echo '{{}}' > {output}"
        '''))
    # like the real repository: sources tracked in git, outputs untracked (verify copies tracked files only)
    git = ["git", "-c", "user.name=t", "-c", "user.email=t@example.org"]
    subprocess.run(git + ["init", "-q"], cwd=repo, check=True)
    subprocess.run(git + ["add", "Snakefile", "config.yaml"], cwd=repo, check=True)
    subprocess.run(git + ["commit", "-qm", "sources"], cwd=repo, check=True)
    return repo, m


def run(repo, **kw):
    buf = io.StringIO()
    rc = verify(repo, "out/MANIFEST.json", out=buf, cores=1, **kw)
    return rc, buf.getvalue()


@pytest.mark.slow
def test_clean_rebuild_verifies_identical(built):
    repo, _ = built
    rc, text = run(repo)
    assert rc == 0, text
    assert "identical          out/a.csv" in text and "identical          out/b.csv" in text
    assert "config: unchanged" in text


@pytest.mark.slow
def test_tampered_csv_value_is_detected_and_named(built):
    repo, _ = built
    f = repo / "out" / "a.csv"
    lines = f.read_text().splitlines()
    lines[3] = lines[3].split(",")[0] + ",999.0"  # row 2 of the data, column y
    f.write_text("\n".join(lines) + "\n")
    rc, text = run(repo)
    assert rc == 1
    assert "changed since build  out/a.csv" in text
    assert "differs            out/a.csv" in text and "column 'y', row 2" in text
    assert "identical          out/b.csv" in text


@pytest.mark.slow
def test_config_change_reports_exactly_the_figures_it_touches(built):
    repo, m = built
    (repo / "config.yaml").write_text("secA:\n  v: 1.5\nsecB:\n  w: 3.0\n")
    assert config_changes(m, {"secA": {"v": 1.5}, "secB": {"w": 3.0}}) == {"secB": ["out/b.csv"]}
    rc, text = run(repo)
    assert rc == 1
    assert "config section 'secB' changed since the build; it touches: out/b.csv" in text
    assert "config section 'secA'" not in text
    assert "identical          out/a.csv" in text and "differs            out/b.csv" in text


def test_numerically_equal_within_tolerance(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    a.write_text("t,x\n0,1.0\n1,2.0\n")
    b.write_text("t,x\n0,1.0000000000001\n1,2.0\n")
    ok, text = compare_csv(a, b, rtol=1e-10)
    assert ok and "column 'x', row 0" in text
    ok, text = compare_csv(a, b, rtol=1e-15)
    assert not ok
    c = tmp_path / "c.csv"
    c.write_text("t,y\n0,1.0\n1,2.0\n")
    ok, text = compare_csv(a, c)
    assert not ok and "columns differ" in text


def test_csv_description_header_is_compared_exactly(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    a.write_text("# Fig. X\n# agreement 97.6%\nt,x\n0,1.0\n")
    b.write_text("# Fig. X\n# agreement 97.5%\nt,x\n0,1.0\n")
    ok, text = compare_csv(a, b)
    assert not ok and "header line 2 differs" in text
    b.write_text(a.read_text().replace("1.0", "1.00000000000001"))
    ok, text = compare_csv(a, b)
    assert ok and "column 'x', row 0" in text


def test_config_files_merge_recursively_like_snakemake():
    from sloshrom.provenance.verify import merge_config

    base = {"regimes": {"tiles": 8, "maps": {"a": {"n": 100, "k": 1}}}, "fig08": {"N_max": 2.0}}
    over = {"regimes": {"tiles": 2, "maps": {"a": {"n": 8}}}}
    assert merge_config(base, over) == {"regimes": {"tiles": 2, "maps": {"a": {"n": 8, "k": 1}}},
                                        "fig08": {"N_max": 2.0}}


def test_exported_tree_without_git_copies_sources_but_not_outputs(tmp_path):
    from sloshrom.provenance.verify import copy_sources

    repo, dest = tmp_path / "repo", tmp_path / "dest"
    (repo / "paper_figures").mkdir(parents=True)
    (repo / "Snakefile").write_text("rule all:\n    input: []\n")
    (repo / "paper_figures" / "README.md").write_text("index\n")
    (repo / "paper_figures" / "f.csv").write_text("x\n1\n")
    (repo / "ERRATA.md").write_text("generated\n")
    dest.mkdir()
    copy_sources(repo, dest, exclude=["paper_figures/f.csv", "ERRATA.md"])
    assert (dest / "Snakefile").exists() and (dest / "paper_figures" / "README.md").exists()
    assert not (dest / "paper_figures" / "f.csv").exists() and not (dest / "ERRATA.md").exists()
