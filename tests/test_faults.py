"""Fault scenarios, end to end, on a miniature copy of this workflow.

The miniature workflow is a copy of this checkout (every file git tracks or would track: no .venv,
results/, built figures or .snakemake/), committed to its own git repository, with the overlay
tests/configs/mini.yaml (coarse samples) and one added rule file that narrows the manifest to Figs. 2
and 5 (``use rule manifest`` of workflow/rules/provenance.smk, with the same script and config
record), so that a build of ``paper_figures/MANIFEST.json`` takes seconds. One uninterrupted build is
the reference; each scenario works on a ``cp -a`` copy of it and must end either in a build that is
byte-identical to the reference or in a precise, non-zero report - never in a traceback, a lost
output or a left-over temporary directory.

Scenarios: kill -9 mid-job (of Snakemake with its jobs, and of Snakemake alone), then recovery;
an interrupted rerun (Ctrl-C) followed by verify; two concurrent runs; a relocated checkout;
a tampered, a missing and a stray output; an overlay config outside the checkout.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from conftest import made_once

ROOT = Path(__file__).parents[1]
MINI = "tests/configs/mini.yaml"
TARGET = "paper_figures/MANIFEST.json"
FIGS = ("fig02", "fig05")
OUTPUTS = [f"paper_figures/{f}.{e}" for f in FIGS for e in ("png", "pdf", "csv")]
#: the figure whose job the interruptions hit, and its notebook (the executed copy is an output of the job)
VICTIM = "fig02"
VICTIM_NOTEBOOK = "fig02_modal_masses.ipynb"

#: narrows the manifest (and so verify's rebuild) to Figs. 2 and 5; added to the copy only
MINI_RULES = f"""# tests/test_faults.py: the manifest of Figs. 2 and 5 only (the miniature workflow)
MINI = {tuple(f"paper_figures/{f}." for f in FIGS)!r}


ruleorder: mini_manifest > manifest


use rule manifest as mini_manifest with:
    input:
        files=[e["path"] for e in manifest_entries() if e["path"].startswith(MINI)],
    params:
        entries=[e for e in manifest_entries() if e["path"].startswith(MINI)],
"""

pytestmark = pytest.mark.slow
TIMEOUT = 600  # seconds for any one command: a hang fails the test instead of the whole run


def snakemake(repo, *args):
    return subprocess.run(
        [sys.executable, "-m", "snakemake", *args], cwd=repo, capture_output=True, text=True, timeout=TIMEOUT
    )


def build_args(*extra, overlays=(MINI,)):
    return ["-c2", "--configfile", *overlays, *extra, "--", TARGET]


def verify_cli(repo, *args, tmpdir):
    """``python -m sloshrom.provenance.verify`` on ``repo`` with TMPDIR=``tmpdir``: (status, stdout, stderr)."""
    env = {**os.environ, "TMPDIR": str(tmpdir)}
    r = subprocess.run(
        [sys.executable, "-m", "sloshrom.provenance.verify", "--repo", str(repo), *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=TIMEOUT,
    )
    return r.returncode, r.stdout, r.stderr


def snapshot(repo):
    return {p: (repo / p).read_bytes() for p in [*OUTPUTS, TARGET]}


def no_traceback(*texts):
    for t in texts:
        assert "Traceback" not in t, t[-3000:]


class Run:
    """A background ``snakemake`` in its own process group; its output collected line by line."""

    def __init__(self, repo, *args):
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "snakemake", *args],
            cwd=repo,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )
        self.lines: list[str] = []
        self.reader = threading.Thread(target=lambda: self.lines.extend(self.proc.stdout), daemon=True)
        self.reader.start()

    @property
    def text(self):
        return "".join(self.lines)

    def wait(self):
        rc = self.proc.wait(timeout=TIMEOUT)
        self.reader.join(timeout=60)
        return rc

    def group_alive(self):
        try:
            os.killpg(self.proc.pid, 0)
        except ProcessLookupError:
            return False
        return True

    def stop(self):
        """Clean-up of a test that failed half-way: end this test's own process group."""
        if self.group_alive():
            os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait(timeout=60)


def wait_for(cond, what, run=None, timeout=TIMEOUT):
    t0 = time.monotonic()
    while not cond():
        if run is not None and run.proc.poll() is not None and not cond():
            raise AssertionError(f"snakemake ended before {what}:\n{run.text[-3000:]}")
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


def victim_executing(run, repo, since):
    """The victim's job is running and has begun executing its notebook: its runner is alive and has written
    the executed copy (papermill writes it at the start and after every cell), newer than ``since`` (the
    run's start; ``cp -a`` kept the old copy's time and Snakemake deleted it when the job began)."""

    def written():
        for p in (repo / "results").rglob(VICTIM_NOTEBOOK):
            try:
                if p.stat().st_mtime >= since:
                    return True
            except FileNotFoundError:
                pass
        return False

    return victim_running(run) and written()


def victim_running(run):
    """The victim's job is running: a process of ``run``'s group has the notebook as an argument (the job's
    runner; the shell around it has it inside its one command string)."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            if os.getpgid(int(pid)) != run.proc.pid:
                continue
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except (ProcessLookupError, FileNotFoundError, PermissionError):
            continue
        if any(a.endswith(b"notebooks/" + VICTIM_NOTEBOOK.encode()) for a in cmd):  # its own argument
            return True
    return False


def make_miniature(repo):
    """Make the miniature checkout at ``repo`` and build it without interruption: its outputs' bytes."""
    files = (
        subprocess.run(
            ["git", "-C", str(ROOT), "ls-files", "-z", "-co", "--exclude-standard"], capture_output=True, check=True
        )
        .stdout.decode()
        .split("\0")
    )
    for f in filter(None, files):
        if (ROOT / f).is_file():
            (repo / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / f, repo / f)
    (repo / "workflow/rules/mini.smk").write_text(MINI_RULES)
    with open(repo / "Snakefile", "a") as fh:
        fh.write('\n\ninclude: "workflow/rules/mini.smk"\n')
    git = ["git", "-c", "user.name=ci", "-c", "user.email=ci@example.org", "-c", "commit.gpgsign=false"]
    for cmd in (["init", "-q"], ["add", "-A"], ["commit", "-qm", "miniature workflow"]):
        subprocess.run(git + cmd, cwd=repo, check=True)
    r = snakemake(repo, *build_args())
    assert r.returncode == 0, r.stderr[-3000:]
    files = snapshot(repo)
    assert sorted(json.loads(files[TARGET])["files"]) == sorted(OUTPUTS)
    return files


def _make(repo):
    make_miniature(repo)
    return {}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """The miniature checkout, built once without interruption (once per session, for every xdist worker:
    conftest.py, made_once; read it only): (path, its outputs' bytes)."""
    repo, _ = made_once(tmp_path_factory, "faults", _make)
    return repo, snapshot(repo)


@pytest.fixture
def work(built, tmp_path):
    """A ``cp -a`` copy of the reference build for one scenario."""
    repo, _ = built
    dest = tmp_path / "checkout"
    subprocess.run(["cp", "-a", str(repo), str(dest)], check=True)
    return dest


@pytest.mark.parametrize("victims", ["snakemake and its jobs", "snakemake alone"])
def test_kill_9_mid_job_then_rerun_gives_the_uninterrupted_build(built, work, victims):
    _, reference = built
    since = time.time() - 1  # file times may lag the clock by a tick
    run = Run(work, *build_args("--forcerun", *FIGS))
    try:
        wait_for(lambda: victim_executing(run, work, since), f"the {VICTIM} job to execute its notebook", run)
        if victims == "snakemake alone":
            os.kill(run.proc.pid, signal.SIGKILL)  # its jobs live on as orphans and finish on their own
            assert run.wait() == -signal.SIGKILL
            wait_for(lambda: not run.group_alive(), "the orphaned jobs to end")
        else:
            os.killpg(run.proc.pid, signal.SIGKILL)
            assert run.wait() == -signal.SIGKILL
    finally:
        run.stop()
    # recovery as Snakemake prescribes it: each refusal names its cause and remedy, deletes nothing, and
    # following the remedies ends in the uninterrupted build. A kill -9 leaves the stale lock (--unlock)
    # and the job's files marked incomplete (--rerun-incomplete, unless a profile sets it).
    before = {p: (work / p).exists() for p in OUTPUTS}
    seen, extra, refusals = [], [], []
    for _ in range(4):
        r = snakemake(work, *build_args(*extra))
        if r.returncode == 0:
            break
        refusals.append(r.stderr)
        assert {p: (work / p).exists() for p in OUTPUTS} == before
        if "seem to be incomplete" in r.stderr:
            assert VICTIM_NOTEBOOK in r.stderr and "--rerun-incomplete" in r.stderr, r.stderr[-3000:]
            seen.append("incomplete")
            extra = ["--rerun-incomplete"]
        elif "Directory cannot be locked" in r.stderr:
            assert "--unlock" in r.stderr, r.stderr[-3000:]
            seen.append("lock")
            unlock = snakemake(work, "--unlock", "--configfile", MINI)
            assert unlock.returncode == 0, unlock.stderr[-3000:]
        else:
            raise AssertionError(f"refused for another reason:\n{r.stderr[-3000:]}")
    assert r.returncode == 0, r.stderr[-3000:]
    assert seen.count("lock") == 1  # a kill -9 always leaves the lock; the incomplete files are rerun
    # by themselves where the default profile (workflow/profiles/default) sets rerun-incomplete
    no_traceback(run.text, r.stderr, *refusals)
    assert snapshot(work) == reference


def test_interrupted_rerun_then_verify_reports_precisely(built, work, tmp_path):
    _, reference = built
    for _ in range(3):  # an interruption that came after the job's end did not interrupt it: again
        since = time.time() - 1
        run = Run(work, *build_args("--forcerun", VICTIM))
        try:
            wait_for(lambda: victim_executing(run, work, since), f"the {VICTIM} job to execute its notebook", run)
            os.killpg(run.proc.pid, signal.SIGINT)  # Ctrl-C in the terminal: the whole foreground group
            rc = run.wait()
        finally:
            run.stop()
        if rc != 0:
            break
    assert rc != 0, run.text[-3000:]
    gone = [p for p in OUTPUTS if not (work / p).exists()]
    assert gone == [f"paper_figures/{VICTIM}.{e}" for e in ("png", "pdf", "csv")], gone  # no partial file left
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    rc, out, err = verify_cli(work, tmpdir=tmpdir)
    no_traceback(out, err)
    assert rc == 1, out + err
    for p in gone:
        assert f"missing on disk      {p}\n" in out
        assert f"missing            {p}  (not on disk; the rebuild made it)" in out
    findings = [
        line
        for line in out.splitlines()
        if line.startswith(("missing on disk", "changed since", "differs", "stray   ", "config section"))
    ]
    assert sorted(findings) == sorted(f"missing on disk      {p}" for p in gone), out
    assert "verify: FAILED (3 missing on disk" in out.splitlines()[-1]
    assert f"then snakemake -c2 --configfile {MINI} --rerun-incomplete\n" in out  # the remedy, with the overlay
    assert list(tmpdir.glob("sloshrom-verify-*")) == []  # verify's temporary checkout is gone
    # the recovery verify names ends in the uninterrupted build
    r = snakemake(work, *build_args("--rerun-incomplete"))
    assert r.returncode == 0, r.stderr[-3000:]
    assert snapshot(work) == reference


def test_two_concurrent_runs_second_refused_first_completes(built, work):
    """The first run is held (SIGSTOP of Snakemake alone: its jobs go on) while the second starts, so that
    the two overlap however fast the machine; then it is resumed and must complete."""
    _, reference = built
    first = Run(work, *build_args("--forcerun", *FIGS))
    try:
        wait_for(lambda: any((work / ".snakemake/locks").glob("*.lock")), "the first run's lock", first)
        os.kill(first.proc.pid, signal.SIGSTOP)
        try:
            second = snakemake(work, *build_args())
        finally:
            os.kill(first.proc.pid, signal.SIGCONT)
        assert first.wait() == 0, first.text[-3000:]
    finally:
        first.stop()
    assert second.returncode != 0
    assert "Directory cannot be locked" in second.stderr and "no other Snakemake process" in second.stderr
    no_traceback(second.stderr, first.text)
    assert snapshot(work) == reference


def test_dry_run_of_the_built_checkout_has_nothing_to_do(built):
    repo, _ = built
    r = snakemake(repo, "-n", *build_args())
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout[-3000:]


def test_relocated_checkout_has_nothing_to_do(built, tmp_path):
    """A ``cp -a`` elsewhere is as up to date as the original: no rule's command, params or manifest
    record names the checkout's location (sloshrom.pipeline.commands: "$PWD"/src)."""
    repo, _ = built
    moved = tmp_path / "elsewhere" / "sloshrom"
    moved.parent.mkdir()
    subprocess.run(["cp", "-a", str(repo), str(moved)], check=True)
    r = snakemake(moved, "-n", *build_args())
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Nothing to be done" in r.stdout + r.stderr, (r.stdout + r.stderr)[-3000:]


def _tamper(repo):
    f = repo / "paper_figures/fig02.csv"
    lines = f.read_text().splitlines()
    header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    row = lines[header + 3].split(",")
    row[-1] = repr(float(row[-1]) * 1.5 + 1.0)
    lines[header + 3] = ",".join(row)
    f.write_text("\n".join(lines) + "\n")
    return ["changed since build  paper_figures/fig02.csv  (sha256 differs from the manifest)"], [
        "differs            paper_figures/fig02.csv  (",
        ", row 2:",
    ]


def _remove(repo):
    (repo / "paper_figures/fig05.pdf").unlink()
    return ["missing on disk      paper_figures/fig05.pdf"], [
        "missing            paper_figures/fig05.pdf  (not on disk; the rebuild made it)"
    ]


def _stray(repo):
    (repo / "paper_figures/fig99.png").write_bytes(b"an output of a figure that is gone")
    (repo / "results/regimes/old_map").mkdir(parents=True)
    (repo / "results/regimes/old_map/boundaries.csv").write_text("lam,A\n")
    return [], [
        "stray                paper_figures/fig99.png  (not in the manifest",
        "stray                results/regimes/old_map/boundaries.csv  (not in the manifest",
    ]


@pytest.mark.parametrize("fault", [_tamper, _remove, _stray], ids=["tampered", "missing", "stray"])
def test_tampered_missing_or_stray_output_is_reported(built, work, tmp_path, fault):
    """verify against the reference build (--rebuilt, the rebuild itself is tested with the overlay below)."""
    repo, _ = built
    expected_lines, expected_text = fault(work)
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    rc, out, err = verify_cli(work, "--rebuilt", str(repo), tmpdir=tmpdir)
    no_traceback(out, err)
    assert rc == 1, out + err
    findings = [
        line
        for line in out.splitlines()
        if line.startswith(("missing on disk", "changed since", "config section", "stray   "))
    ]
    assert [line for line in findings if not line.startswith("stray")] == expected_lines, out
    for text in expected_text:
        assert text in out, out
    assert "results/logs/fig02.log" not in out  # a log the workflow writes is no stray
    assert "verify: FAILED (" in out.splitlines()[-1]
    assert list(tmpdir.glob("sloshrom-verify-*")) == []


def test_overlay_build_verifies_and_a_tampered_output_is_found(built, work, tmp_path):
    overlay = tmp_path / "explore.yaml"  # outside the checkout, untracked: verify must use the recorded content
    overlay.write_text("fig05:\n  n_grid: 31  # coarser still\n")
    r = snakemake(work, *build_args(overlays=(MINI, str(overlay))))
    assert r.returncode == 0, r.stderr[-3000:]
    overlay.unlink()
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    rc, out, err = verify_cli(work, "--keep", tmpdir=tmpdir)
    no_traceback(out, err)
    assert rc == 0, out + err
    assert "config: unchanged since the build" in out
    assert f"config source {overlay} (--configfile; sets fig05) (not on disk: its content recorded" in out
    assert "  | " in out and "mini_manifest" in out  # the rebuild's progress, streamed
    assert f"summary: {len(OUTPUTS)} identical" in out and out.splitlines()[-1].startswith("verify: OK")
    kept = next(tmpdir.glob("sloshrom-verify-*")) / "checkout"
    try:
        _tamper(work)
        rc, out, err = verify_cli(work, "--rebuilt", str(kept), tmpdir=tmpdir)
        no_traceback(out, err)
        assert rc == 1
        assert "changed since build  paper_figures/fig02.csv" in out
        assert "differs            paper_figures/fig02.csv" in out
        assert "config: unchanged since the build" in out
    finally:
        shutil.rmtree(kept.parent)
