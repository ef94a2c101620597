"""The verify command on a miniature workflow: identical, numerically equal, differs, config changes,
missing and stray outputs, overlay configs, a streamed rebuild, interruption; never a traceback, never a
temporary directory left behind."""

import hashlib
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import textwrap
import time

import pytest
import yaml

from sloshrom.provenance.manifest import build_manifest, config_record, write_manifest
from sloshrom.provenance.verify import compare_csv, config_changes, main, verify

SNAKEFILE = textwrap.dedent("""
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
""")


@pytest.fixture(scope="module")
def built_once(tmp_path_factory):
    """The miniature workflow built once for this file's tests (each gets its own copy: :func:`built`)."""
    return _build_miniature(tmp_path_factory.mktemp("miniature") / "repo")


@pytest.fixture
def built(built_once, tmp_path):
    """A built miniature workflow with its manifest, as the real pipeline leaves it: a ``cp -a`` copy of the
    one build (file times kept, so Snakemake finds it up to date), for this test alone to change."""
    template, m = built_once
    repo = tmp_path / "repo"
    subprocess.run(["cp", "-a", str(template), str(repo)], check=True)
    return repo, json.loads(json.dumps(m))


def _build_miniature(repo):
    repo.mkdir()
    (repo / "Snakefile").write_text(SNAKEFILE)
    (repo / "config.yaml").write_text("secA:\n  v: 1.5\nsecB:\n  w: 2.0\n")
    subprocess.run([sys.executable, "-m", "snakemake", "-c1", "--quiet"], cwd=repo, check=True, capture_output=True)
    config = {"secA": {"v": 1.5}, "secB": {"w": 2.0}}
    m = build_manifest(
        [
            {"path": "out/a.csv", "notebook": "rule a", "sections": ["secA"]},
            {"path": "out/b.csv", "notebook": "rule b", "sections": ["secB"]},
        ],
        config,
        repo,
    )
    m["config_files"] = config_record(["config.yaml"], [], {}, False, repo)
    write_manifest(m, repo / "out" / "MANIFEST.json")
    # verify rebuilds "out/MANIFEST.json"; in the miniature workflow give it a rule that copies the original
    with open(repo / "Snakefile", "a") as f:
        f.write(
            textwrap.dedent("""
            rule manifest:
                input: "out/a.csv", "out/b.csv"
                output: "out/MANIFEST.json"
                shell: "echo '{{}}' > {output}"
        """)
        )
    # like the real repository: sources tracked in git, outputs untracked (verify copies tracked files only)
    git = ["git", "-c", "user.name=t", "-c", "user.email=t@example.org"]
    subprocess.run(git + ["init", "-q"], cwd=repo, check=True)
    subprocess.run(git + ["add", "Snakefile", "config.yaml"], cwd=repo, check=True)
    subprocess.run(git + ["commit", "-qm", "sources"], cwd=repo, check=True)
    return repo, m


@pytest.fixture(autouse=True)
def own_tmpdir(tmp_path, monkeypatch):
    """verify's temporary directories go to a folder of this test, checked empty after it."""
    d = tmp_path / "tmpdir"
    d.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(d))
    yield d
    assert list(d.iterdir()) == [], "verify left its temporary directory behind"


def run(repo, **kw):
    buf = io.StringIO()
    rc = verify(repo, "out/MANIFEST.json", out=buf, cores=1, **kw)
    return rc, buf.getvalue()


def reference(repo, tmp_path):
    """An exact copy of the build, standing for a rebuild (``--rebuilt``)."""
    copy = tmp_path / "rebuilt"
    shutil.copytree(repo, copy, symlinks=True)
    return copy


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
    assert "config section 'secB' changed since the build (set in config.yaml); it touches: out/b.csv" in text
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


def with_overlay(repo, text):
    """The manifest of ``built`` recording a build with ``--configfile over.yaml`` holding ``text``. The record
    is made of an empty overlay, then given ``text`` (file, content, hash), as a manifest from someone else may
    be: the build's own reader (config_record) refuses a duplicate key as the workflow does."""
    (repo / "over.yaml").write_text("{}\n")
    m = json.loads((repo / "out" / "MANIFEST.json").read_text())
    m["config_files"] = config_record(["config.yaml"], ["over.yaml"], {}, False, repo)
    (repo / "over.yaml").write_text(text)
    m["config_files"][-1].update(
        content=text, sha256=hashlib.sha256(text.encode()).hexdigest(), sections=sorted(yaml.safe_load(text))
    )
    write_manifest(m, repo / "out" / "MANIFEST.json")


def test_a_duplicate_key_is_refused_naming_file_line_and_key(built, capsys):
    """As the workflow refuses it (sloshrom.pipeline.config); YAML would keep the last value silently."""
    repo, _ = built
    with_overlay(repo, "secB:\n  w: 2.0\n  w: 3.0\n")
    assert main(["--repo", str(repo), "--manifest", "out/MANIFEST.json"]) == 2
    err = capsys.readouterr().err
    assert err.splitlines() == [
        "verify: cannot verify: config file over.yaml, line 3: duplicate key 'w' (first "
        "written at line 2); YAML would silently keep only the last one - write each key once"
    ]


def test_a_bad_value_is_refused_naming_the_file_it_came_from(built, capsys):
    """Where the checkout holds the workflow's schema, the merged config is validated as the workflow
    validates it: the message names the key, its value, what is allowed, the rule and the file."""
    repo, _ = built
    (repo / "workflow" / "schemas").mkdir(parents=True)
    (repo / "workflow" / "schemas" / "config.schema.yaml").write_text(
        "type: object\nproperties:\n  secB:\n    type: object\n    properties:\n      w: {type: number, minimum: 0}\n"
    )
    with_overlay(repo, "secB:\n  w: -1.0\n")
    assert main(["--repo", str(repo), "--manifest", "out/MANIFEST.json"]) == 2
    err = capsys.readouterr().err
    assert err.splitlines() == [
        "verify: cannot verify: config key secB.w = -1.0 is invalid: -1.0 is less than the "
        "minimum of 0 (schema: properties/secB/properties/w/minimum; read by rule secB; "
        "set in over.yaml)"
    ]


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


def slow_rule_b(repo, seconds):
    """Rule b prints a marker, then works ``seconds`` more before writing its output."""
    snakefile = repo / "Snakefile"
    text = snakefile.read_text()
    assert text.count('f.write("name,z') == 1
    snakefile.write_text(
        text.replace(
            'f.write("name,z',
            f'print("marker: rule b is running", flush=True); __import__("time").sleep({seconds}); f.write("name,z',
        )
    )


@pytest.mark.slow
def test_changed_config_alone_fails_verification(built, tmp_path):
    """Outputs identical to the rebuild, but config.yaml changed since the build: not verified."""
    repo, _ = built
    rebuilt = reference(repo, tmp_path)
    (repo / "config.yaml").write_text("secA:\n  v: 1.5\nsecB:\n  w: 3.0\n")
    rc, text = run(repo, rebuilt=rebuilt)
    assert rc == 1, text
    assert "config section 'secB' changed since the build (set in config.yaml); it touches: out/b.csv" in text
    assert "config source config.yaml (configfile; sets secA, secB) (changed since the build)" in text
    assert text.splitlines()[-1] == "verify: FAILED (config section(s) secB changed since the build)"


@pytest.mark.slow
def test_missing_output_is_reported_without_a_traceback(built):
    repo, _ = built
    (repo / "out" / "a.csv").unlink()  # what an interrupted rerun leaves
    rc, text = run(repo)
    assert rc == 1, text
    assert "missing on disk      out/a.csv\n" in text
    assert "missing            out/a.csv  (not on disk; the rebuild made it)" in text
    assert "identical          out/b.csv" in text
    assert "verify: FAILED (1 missing on disk" in text
    assert (
        "to do: missing outputs (what an interrupted build leaves): snakemake --unlock (only if a run was "
        "killed), then snakemake -c2 --rerun-incomplete\n"
    ) in text


@pytest.mark.parametrize("where", ["absolute", "relative"])
def test_a_manifest_outside_the_checkout_is_refused_in_one_line(built, tmp_path, capsys, where):
    """A manifest outside --repo would have verify search for strays from its folder up (``/`` for an absolute
    path): refused before anything is read, naming the path, exit status 2, no traceback."""
    repo, _ = built
    outside = tmp_path / "elsewhere" / "MANIFEST.json"
    outside.parent.mkdir()
    shutil.copy(repo / "out" / "MANIFEST.json", outside)
    given = str(outside) if where == "absolute" else os.path.relpath(outside, repo)
    rc = main(["--repo", str(repo), "--manifest", given, "--rebuilt", str(reference(repo, tmp_path))])
    err = capsys.readouterr().err
    assert rc == 2 and "Traceback" not in err
    assert f"--manifest {given} is outside the checkout {repo.resolve()}: it must be a path inside --repo" in err
    assert len(err.strip().splitlines()) == 1, err


@pytest.mark.slow
def test_stray_output_is_reported(built, tmp_path):
    repo, _ = built
    (repo / "out" / "old.csv").write_text("x\n1\n")  # e.g. the output of a renamed rule
    rc, text = run(repo, rebuilt=reference(repo, tmp_path))
    assert rc == 1, text
    strays = [line for line in text.splitlines() if line.startswith("stray ")]
    assert strays == [
        "stray                out/old.csv  (not in the manifest, not tracked, made by no rule of the workflow)"
    ]
    assert text.splitlines()[-2:] == [
        "to do: stray files: remove them (no rule of the workflow makes them, so nothing rebuilds them)",
        "verify: FAILED (1 stray file(s) under out/, paper_figures/, results/)",
    ]


@pytest.mark.slow
def test_clean_verification_reports_no_strays_and_ok(built, tmp_path):
    repo, _ = built
    rc, text = run(repo, rebuilt=reference(repo, tmp_path))
    assert rc == 0, text
    assert "stray files: none" in text and text.splitlines()[-1].startswith("verify: OK (all 2 outputs")


@pytest.mark.slow
def test_overlay_outside_the_checkout_is_merged_as_snakemake_merges_it(built, tmp_path):
    """A build with --configfile OVERLAY (untracked, then deleted): the manifest records the merge
    config.yaml <- overlay, and verify repeats it from the recorded content; a tampered output is found."""
    repo, _ = built
    overlay = tmp_path / "explore.yaml"
    overlay.write_text("secB:\n  w: 7.0\n")
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "snakemake",
            "-c1",
            "--forcerun",
            "b",
            "--configfile",
            str(overlay),
            "--",
            "out/a.csv",
            "out/b.csv",
        ],
        cwd=repo,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    records = config_record(["config.yaml"], [str(overlay)], {}, False, repo)
    assert [(r["path"], r["role"], r["sections"]) for r in records] == [
        ("config.yaml", "configfile", ["secA", "secB"]),
        (str(overlay), "--configfile", ["secB"]),
    ]
    m = build_manifest(
        [
            {"path": "out/a.csv", "notebook": "rule a", "sections": ["secA"]},
            {"path": "out/b.csv", "notebook": "rule b", "sections": ["secB"]},
        ],
        {"secA": {"v": 1.5}, "secB": {"w": 7.0}},
        repo,
    )
    m["config_files"] = records
    write_manifest(m, repo / "out" / "MANIFEST.json")
    overlay.unlink()
    rc, text = run(repo)
    assert rc == 0, text
    assert "config: unchanged since the build" in text
    assert f"config source {overlay} (--configfile; sets secB) (not on disk: its content recorded" in text
    assert "identical          out/b.csv" in text
    f = repo / "out" / "b.csv"
    f.write_text(f.read_text().replace("7.0", "7.5"))
    rc, text = run(repo)
    assert rc == 1
    assert "changed since build  out/b.csv" in text and "differs            out/b.csv" in text
    assert "config: unchanged since the build" in text


class Timed(io.StringIO):
    """An output stream that records when each piece of text arrived."""

    def __init__(self):
        super().__init__()
        self.times = []

    def write(self, s):
        self.times.append((time.monotonic(), s))
        return super().write(s)


@pytest.mark.slow
def test_rebuild_is_streamed_while_it_runs(built):
    """Snakemake's output reaches the console during the rebuild, not after it."""
    repo, _ = built
    slow_rule_b(repo, 2)
    out = Timed()
    rc = verify(repo, "out/MANIFEST.json", out=out, cores=1)
    end = time.monotonic()
    assert rc == 0, out.getvalue()
    marker = [t for t, s in out.times if "marker: rule b is running" in s]
    assert marker and end - marker[0] > 1.5, out.getvalue()
    assert any(s.startswith("  | ") and "Finished" in s for _, s in out.times)


@pytest.mark.slow
def test_interrupted_verify_removes_its_temporary_directory(built, tmp_path):
    """Ctrl-C during the rebuild: exit status 130, a one-line message, no traceback, nothing left."""
    repo, _ = built
    slow_rule_b(repo, 8)
    tmpdir = tmp_path / "cli-tmp"
    tmpdir.mkdir()
    proc = subprocess.Popen(
        [
            sys.executable,
            "-u",
            "-m",
            "sloshrom.provenance.verify",
            "--repo",
            str(repo),
            "--manifest",
            "out/MANIFEST.json",
            "--cores",
            "1",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "TMPDIR": str(tmpdir)},
        start_new_session=True,
        # as in a terminal: a test run started in the background (`cmd &` of a
        # non-interactive shell, as CI may be) inherits SIGINT ignored, and Python
        # then keeps it ignored, so Ctrl-C would never reach verify
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    try:
        for line in proc.stdout:
            if "marker: rule b is running" in line:
                break
        assert list(tmpdir.iterdir()), "the rebuild runs in a temporary directory"
        os.killpg(proc.pid, signal.SIGINT)  # as Ctrl-C: the whole foreground group
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "verify: interrupted" in err
    assert list(tmpdir.glob("sloshrom-verify-*")) == []  # (an interrupted Snakemake may leave its own)


def test_missing_or_unreadable_manifest_is_a_clear_error(tmp_path, capsys):
    assert main(["--repo", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "verify: cannot verify: no manifest at" in err and "snakemake -c2 paper_figures/MANIFEST.json" in err
    (tmp_path / "paper_figures").mkdir()
    (tmp_path / "paper_figures" / "MANIFEST.json").write_text('{"format": 2, "fil')  # a write cut short
    assert main(["--repo", str(tmp_path)]) == 2
    assert "is not a readable manifest" in capsys.readouterr().err


def test_nan_in_a_changed_config_counts_as_changed():
    m = {"files": {"f.csv": {"config_sections": {"s": "0" * 64}}}}
    assert config_changes(m, {"s": {"x": float("nan")}}) == {"s": ["f.csv"]}
    assert config_changes(m, {}) == {"s": ["f.csv"]}
