"""Shared fixtures: the paper's parameter sets, as config.yaml states them (section parameter_sets), and the
builds of the workflow that the end-to-end tests share."""

import fcntl
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

# One compilation of each numba kernel and one sympy derivation per test session, however many fresh
# checkouts its builds make: every such checkout would otherwise compile every kernel again (its cache lives
# beside its sources) and derive again (in its results/). Both caches are keyed by the hash of every source
# that can reach them (sloshrom.full.jit.KERNEL_SOURCES_KEY, sloshrom.derivation.cache.cache_key), so a
# checkout of other sources misses and computes its own: the outputs are the same bits. Set here, before
# numba is imported, in the process that starts the session; the xdist workers and every Snakemake run
# inherit it. A user's own NUMBA_CACHE_DIR or SLOSHROM_DERIVATION_CACHE is kept.
if "SLOSHROM_TEST_CACHES" not in os.environ:
    os.environ["SLOSHROM_TEST_CACHES"] = _CACHES = tempfile.mkdtemp(prefix="sloshrom-test-caches-")
    os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(_CACHES, "numba"))
    os.environ.setdefault("SLOSHROM_DERIVATION_CACHE", os.path.join(_CACHES, "derivation"))
else:
    _CACHES = None  # an xdist worker: the session's process made them

from sloshrom.pipeline.config import paper_params, read_config  # noqa: E402

# the tests run on every core (pytest-xdist), beside each other's builds: a slow example is no failure
settings.register_profile("sloshrom", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("sloshrom")

CONFIG = read_config()  # config.yaml of this checkout, validated, parameter sets filled in

#: Figs. 4, 6, 8, 10-12: k = 4/3, sigma = 5, eps = 0.05, beta = 5 (set fig6_8), at the point of Figs. 8b, 11
FIG8 = paper_params(CONFIG, "fig6_8", lam=0.4, A=1.62)
#: Figs. 9, 13, 15c: k = 4/3, sigma = 0, eps = 0.05, beta = 1 (set fig13), at the point of Fig. 13
FIG13 = paper_params(CONFIG, "fig13", lam=0.2, A=0.3)


@pytest.fixture
def fig8():
    return FIG8


@pytest.fixture
def fig13():
    return FIG13


def linear_system_matrix(p):
    """M of (5) with k = 0 written as y' = M y + (0, 0, eps*A*cos(tau), 0), y = (u, v, u', v'):
    an exact reference for the integrator and the Floquet routines (typed from (5), not from code)."""
    import numpy as np

    e = p.eps
    return np.array(
        [
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [-(1 + e * p.sigma) - e * e * p.beta, e * e * p.beta, -e * p.lam, e * p.lam],
            [e * p.beta, -e * p.beta, p.lam, -p.lam],
        ]
    )


# ------------------------------------------------------------------ builds shared by the whole test session
#
# The end-to-end tests read one build of the workflow with the CI overlay, made once per session however many
# pytest-xdist workers ask for it (the test command runs on every core: pyproject.toml, addopts). A test that
# must change a build works on a `cp -a` copy of it (copy_build), never on the shared one.

#: the CI overlay (coarse regime maps), merged as `snakemake --configfile config.yaml tests/config_ci.yaml`
CI_CONFIGS = ["config.yaml", "tests/config_ci.yaml"]
#: the build of the paper's figures (this stage alone); the full build continues it to the manifest
FIGURES_ARGS = ["-c2", "paper_figures", "--configfile", *CI_CONFIGS]
FULL_ARGS = ["-c2", "--configfile", *CI_CONFIGS, "--", "paper_figures/MANIFEST.json"]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
ROOT = Path(__file__).resolve().parents[1]


def _session_folder(tmp_path_factory) -> Path:
    """The temporary folder of this test session that all its xdist workers share (each worker's own basetemp is
    a folder ``popen-gwN`` in it); without xdist, the session's basetemp itself."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def made_once(tmp_path_factory, name: str, make) -> tuple[Path, dict]:
    """Folder ``name`` of the session, made by ``make(folder) -> dict`` (JSON) in the first worker that asks
    while the others wait for it (an exclusive ``flock``); (folder, what ``make`` returned). A failed ``make``
    fails every test that asks, with its message, and is not tried again."""
    base = _session_folder(tmp_path_factory)
    folder, state = base / name, base / f"{name}.json"
    with open(base / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if not state.exists():
            try:
                info = make(folder)
            except BaseException as exc:
                state.write_text(json.dumps({"error": f"{type(exc).__name__}: {exc}"}))
                raise
            state.write_text(json.dumps({"info": info}))
        done = json.loads(state.read_text())
    if "error" in done:
        pytest.fail(f"the shared build {name} failed (in the worker that made it):\n{done['error']}", pytrace=False)
    return folder, done["info"]


def build_env(repo: Path) -> dict:
    """The environment of a Snakemake run in checkout ``repo``: its own sources first on the path."""
    return {**os.environ, "PYTHONPATH": str(repo / "src")}


def copy_build(repo: Path, dest: Path) -> tuple[Path, dict]:
    """A ``cp -a`` copy of the build ``repo`` at ``dest`` (file times kept: Snakemake finds it up to date) and
    the environment of a run there."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run(["cp", "-a", str(repo), str(dest)], check=True)
    return dest, build_env(dest)


def _git_snapshot(repo: Path) -> None:
    """``repo`` as a fresh clone of this checkout: the files git tracks (as verify copies them), committed."""
    from sloshrom.provenance.verify import copy_sources

    repo.mkdir(parents=True)
    copy_sources(ROOT, repo)
    git = ["git", "-c", "user.name=ci", "-c", "user.email=ci@example.org", "-c", "commit.gpgsign=false"]
    for cmd in (["init", "-q"], ["add", "-A"], ["commit", "-qm", "snapshot"]):
        subprocess.run(git + cmd, cwd=repo, check=True)


def _make_figures_build(repo: Path) -> dict:
    _git_snapshot(repo)
    assert not list((repo / "paper_figures").glob("*.png"))
    run = subprocess.Popen(
        SNAKEMAKE + FIGURES_ARGS,
        cwd=repo,
        env=build_env(repo),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    out, err = run.communicate()
    assert run.returncode == 0, f"snakemake {' '.join(FIGURES_ARGS)} failed:\n{out[-3000:]}\n{err[-3000:]}"
    return {"pid": run.pid}


def _make_full_build(repo: Path, figures: Path) -> dict:
    copy_build(figures, repo)
    proc = subprocess.run(SNAKEMAKE + FULL_ARGS, cwd=repo, env=build_env(repo), capture_output=True, text=True)
    assert proc.returncode == 0, (
        f"snakemake {' '.join(FULL_ARGS)} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    )
    return {}


@pytest.fixture(scope="session")
def figures_build(tmp_path_factory):
    """A fresh clone of this checkout (the tracked files, committed) built with ``snakemake FIGURES_ARGS``:
    (checkout, {"pid": the Snakemake run's pid}).
    Read it only; copy_build it to change anything."""
    return made_once(tmp_path_factory, "figures_build", _make_figures_build)


def shared_full_build(tmp_path_factory) -> Path:
    """The full_build fixture's checkout, made once per session (and figures_build before it): for a
    session-wide build that needs it only after work of its own (test_slurm_cluster.py), which a fixture
    argument would make wait first."""
    figures, _ = made_once(tmp_path_factory, "figures_build", _make_figures_build)
    return made_once(tmp_path_factory, "full_build", lambda repo: _make_full_build(repo, figures))[0]


@pytest.fixture(scope="session")
def full_build(tmp_path_factory):
    """A copy of figures_build built on to ``paper_figures/MANIFEST.json`` (every output of the workflow,
    ``snakemake FULL_ARGS``): the checkout. Read it only; copy_build it to change anything."""
    return shared_full_build(tmp_path_factory)


def pytest_collection_modifyitems(config, items):
    """The test files that share a build first, then those with other slow tests, then the rest (each file's
    tests together, in their order): the long tests start at once, the short ones fill the cores at the end
    (the test command's workers take tests in this order, an idle one takes the rest of another's).

    With several workers, pytest-xdist's worksteal gives each an equal contiguous share of this order at the
    start, the first share to the first worker. A file marked ``waits`` (the one-node SLURM build: its jobs
    queue and poll, so its cores sit mostly idle) moves to the head of the last share: it runs from the start
    beside the first worker's builds instead of after them, where it was the last minutes of the test command
    on one core. (Only the order depends on that split; any split runs every test.)"""
    rank = {}
    for item in items:
        r = (
            0
            if {"figures_build", "full_build"} & set(item.fixturenames)
            else 1
            if item.get_closest_marker("slow")
            else 2
        )
        rank[item.module] = min(rank.get(item.module, 2), r)
    items.sort(key=lambda item: rank[item.module])  # stable: each file's order is kept
    waiting = [item for item in items if item.get_closest_marker("waits")]
    workers = int(getattr(config, "workerinput", {}).get("workercount", 1))
    if waiting and workers > 1:
        rest = [item for item in items if not item.get_closest_marker("waits")]
        head, left = 0, len(items)
        for i in range(workers - 1):  # worksteal's first split: each idle worker len(pending) // (workers left)
            share = left // (workers - i)
            head, left = head + share, left - share
        items[:] = rest[:head] + waiting + rest[head:]


_DERIVED = []


def pytest_collectstart(collector):
    """Before the first test file of tests/derivation is imported: the sympy derivation in its on-disk cache
    (sloshrom.derivation.cache). test_derivation_library.py derives at import, and the test command's workers
    import it at the same time: the first computes it under an exclusive lock, the others wait and read it."""
    if _DERIVED or not (isinstance(collector, pytest.Module) and collector.path.parent.name == "derivation"):
        return
    from sloshrom.derivation.cache import cache_path, cached_derivation

    lock = cache_path().with_suffix(".lock")
    lock.parent.mkdir(parents=True, exist_ok=True)
    with open(lock, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        cached_derivation()
    _DERIVED.append(True)


def pytest_unconfigure(config):
    """The session's caches go with it (only the process that made them removes them)."""
    if _CACHES:
        shutil.rmtree(_CACHES, ignore_errors=True)
