"""The cluster path run for real: a one-node SLURM cluster (sloshrom.pipeline.slurm) and the workflow through it.

One build, made once per session (``made_once``): a fresh copy of this checkout builds the regime stage's maps
and the (sigma, beta) sweep at reduced size (config.yaml + tests/config_ci.yaml + tests/configs/slurm.yaml) with
``--profile workflow/profiles/slurm`` on the cluster, the partition from ``SBATCH_PARTITION``, and one running
map-tile job is killed with ``scancel`` (Snakemake's retry submits it again). Then a job broken on purpose fails on
the cluster. The local reference is a copy of the session's full build (conftest.py: shared_full_build, whose maps
are at this config) carried on to the sweep with ``-c2``. The tests read what these runs left: every job went
through sbatch (the Snakemake log's "SLURM jobid" lines: the cluster has no accounting, so ``sacct`` shows
nothing), the outputs are the local build's bytes, the cancelled job was retried and left nothing half-written,
and a failed job names its SLURM log and shows the end of its log.

Skipped, with the reason, where slurm-wlm or munge is missing or the tests do not run as root (CI installs them:
.ci/run). Measured here (2 cores): the whole module in about 4 minutes, beside the session's full build.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
import yaml

from sloshrom.pipeline import rules as pipeline_rules
from sloshrom.pipeline import slurm
from sloshrom.pipeline.config import read_configs
from sloshrom.provenance.verify import copy_sources

from conftest import build_env, copy_build, made_once, shared_full_build

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
CONFIGS = ["config.yaml", "tests/config_ci.yaml", "tests/configs/slurm.yaml"]
#: polling the cluster with squeue (no accounting, so no sacct), from 2 s after a submission
CLUSTER_ARGS = [
    "--profile",
    "workflow/profiles/slurm",
    "--jobs",
    "4",
    "--slurm-status-command",
    "squeue",
    "--slurm-init-seconds-before-status-checks",
    "2",
]

pytestmark = [
    pytest.mark.slow,
    pytest.mark.waits,
    pytest.mark.skipif(slurm.missing() is not None, reason=f"no one-node SLURM cluster here: {slurm.missing()}"),
]


def build_config() -> dict:
    """The config of the builds, resolved (config.yaml and the overlays of CONFIGS, merged as Snakemake does)."""
    return read_configs([ROOT / c for c in CONFIGS[1:]], ROOT / CONFIGS[0])[1]


def targets() -> list[str]:
    """The regime maps' points and scores (every tile, every merge) and the sweep's outputs, at the test config."""
    cfg = build_config()
    maps = pipeline_rules.regime_maps(cfg)
    return [f"results/regimes/maps/{m}/{f}" for m in maps for f in ("points.csv", "scores.json")] + list(
        pipeline_rules.SWEEP_TARGETS
    )


def _fresh_copy(dest: Path) -> Path:
    copy_sources(ROOT, dest)
    return dest


def _results(repo: Path) -> dict[str, bytes]:
    """Every file under results/ but the logs and what the sweep's jobs measured (their times differ from run to
    run: results/sweep/<size>/measured/, measured.json): relative path -> bytes."""
    base = repo / "results"
    return {
        str(p.relative_to(repo)): p.read_bytes()
        for p in sorted(base.rglob("*"))
        if p.is_file()
        and "logs" not in p.relative_to(base).parts[:1]
        and not ({"measured", "measured.json"} & set(p.relative_to(base).parts))
    }


def _squeue(env) -> list[tuple[str, str, str]]:
    out = subprocess.run(
        ["squeue", "--states=all", "--noheader", "--format=%i|%T|%k"], capture_output=True, text=True, env=env
    ).stdout
    return [tuple(line.split("|", 2)) for line in out.splitlines() if line.count("|") == 2]


def _kill_one_running_tile(proc, env, timeout: float = 300.0) -> tuple[str, list]:
    """scancel the first regime-map tile job seen RUNNING (after a second of running); (its job id, the squeue
    rows seen then)."""
    t0, first_seen = time.monotonic(), {}
    while time.monotonic() - t0 < timeout and proc.poll() is None:
        rows = _squeue(env)
        for jobid, state, comment in rows:
            if state == "RUNNING" and comment.startswith("rule_regime_map_tile"):
                first_seen.setdefault(jobid, time.monotonic())
                if time.monotonic() - first_seen[jobid] >= 1.0:
                    subprocess.run(["scancel", jobid], check=True, env=env)
                    return jobid, rows
        time.sleep(0.2)
    raise AssertionError(f"no running regime_map_tile job to cancel within {timeout:.0f} s")


def _make_builds(folder: Path, tmp_path_factory) -> dict:
    folder.mkdir(parents=True)
    info, tgt = {"targets": targets()}, targets()
    state = Path(tempfile.mkdtemp(prefix="slurm-", dir="/tmp"))  # short: munged's socket path is at most 108 bytes
    t0 = time.monotonic()
    env = slurm.up(state)
    info["cluster_up_s"] = time.monotonic() - t0
    try:
        cluster = _fresh_copy(folder / "cluster")
        cenv = {**build_env(cluster), **env, "SBATCH_PARTITION": slurm.PARTITION}
        t0 = time.monotonic()
        run = subprocess.Popen(
            SNAKEMAKE + CLUSTER_ARGS + ["--configfile", *CONFIGS, "--", *tgt],
            cwd=cluster,
            env=cenv,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        info["killed"], info["squeue_at_kill"] = _kill_one_running_tile(run, env)
        out, _ = run.communicate(timeout=900)
        info["cluster_s"] = time.monotonic() - t0
        info["cluster_rc"], info["cluster_out"] = run.returncode, out
        info["squeue_after"] = _squeue(env)

        # a job broken on purpose, on the cluster: the sweep's estimate raises
        broken = folder / "broken"
        shutil.copytree(cluster, broken, symlinks=True)
        module = broken / "src" / "sloshrom" / "studies" / "regime_sweep.py"
        module.write_text(
            module.read_text().replace(
                '    e = sweep_estimate(_spec(prm), prm["size"]["tiles"], prm["sweep"]["estimate_cores"])\n',
                '    raise RuntimeError("broken on purpose by test_slurm_cluster")\n',
            )
        )
        proc = subprocess.run(
            SNAKEMAKE
            + CLUSTER_ARGS
            + ["--retries", "0", "--configfile", *CONFIGS, "--", pipeline_rules.SWEEP_ESTIMATE],
            cwd=broken,
            env={**build_env(broken), **env},
            capture_output=True,
            text=True,
        )
        info["broken_rc"], info["broken_out"] = proc.returncode, proc.stdout + proc.stderr
    finally:
        slurm.down(state)
        shutil.rmtree(state, ignore_errors=True)

    # the local reference: the session's full build (its maps are at this config: tests/configs/slurm.yaml sets
    # only the sweep's grid), on to the targets with -c2, which builds the sweep. Asked for after the cluster
    # build, so that the cluster (waiting on its queue) runs beside the full build instead of waiting for it.
    local, local_env = copy_build(shared_full_build(tmp_path_factory), folder / "local")
    t0 = time.monotonic()
    proc = subprocess.run(
        SNAKEMAKE + ["-c2", "--configfile", *CONFIGS, "--", *tgt],
        cwd=local,
        env=local_env,
        capture_output=True,
        text=True,
    )
    info["local_s"] = time.monotonic() - t0
    assert proc.returncode == 0, f"local build failed:\n{proc.stderr[-3000:]}"
    info["local_rules"] = sorted(set(re.findall(r"^(?:local)?rule (\w+):", proc.stdout + proc.stderr, re.M)))
    print(json.dumps({k: v for k, v in info.items() if k.endswith("_s")}))
    return info


@pytest.fixture(scope="module")
def builds(tmp_path_factory):
    """(folder with the copies local/, cluster/, broken/; what the runs printed and took)."""
    return made_once(tmp_path_factory, "slurm_builds", lambda folder: _make_builds(folder, tmp_path_factory))


def _submissions(out: str) -> list[tuple[str, str]]:
    """(Snakemake job id, SLURM job id) of every "Job N has been submitted with SLURM jobid M" line."""
    return re.findall(r"Job (\d+) has been submitted with SLURM jobid (\d+)", out)


def test_the_cluster_build_succeeds_with_every_job_through_sbatch(builds):
    folder, info = builds
    out = info["cluster_out"]
    assert info["cluster_rc"] == 0, out[-3000:]
    rules = re.findall(r"^rule (\w+):", out, re.M)
    subs = _submissions(out)
    # every job (and the cancelled one's retry) was submitted: no job ran on the login node
    assert len(subs) == len(rules) >= 13, (len(subs), len(rules))
    assert {"regime_map_tile", "regime_map_merge", "sweep_estimate", "sweep_tile", "sweep_merge"} <= set(rules)
    assert "Using profiles workflow/profiles/slurm" in out
    # the partition came from the environment (SBATCH_PARTITION), as the resources show
    assert f"slurm_partition={slurm.PARTITION}" in out


def test_the_cluster_outputs_are_the_local_builds_bytes(builds):
    folder, info = builds
    local, cluster = _results(folder / "local"), _results(folder / "cluster")
    # the local build holds every stage (the session's full build); the cluster's build, these targets only
    assert set(cluster) <= set(local), sorted(set(cluster) - set(local))
    for t in info["targets"]:
        # what the sweep's jobs measured exists on both, but its times differ (not compared)
        assert t in cluster or (t.endswith("measured.json") and (folder / "cluster" / t).is_file()), t
    differ = [p for p in cluster if local[p] != cluster[p]]
    assert not differ, f"differ from the local -c2 build: {differ}"
    # the reference's maps came from the full build, its sweep from -c2 on top of it
    assert "sweep_tile" in info["local_rules"] and "regime_map_tile" not in info["local_rules"], info["local_rules"]


def test_a_cancelled_job_is_retried_and_leaves_nothing_half_written(builds):
    folder, info = builds
    out, killed = info["cluster_out"], info["killed"]
    assert f"SLURM-job '{killed}' failed, SLURM status is: 'CANCELLED'" in out
    # the cancelled job's SLURM log is kept, and named
    log = next(iter((folder / "cluster" / "results" / "logs" / "slurm").rglob(f"{killed}.log")))
    assert str(log.relative_to(folder / "cluster")) in out.replace(str(folder / "cluster") + "/", "")
    # its rule was submitted again (one more submission than jobs planned) and succeeded (test above: same bytes)
    planned = int(re.search(r"^total\s+(\d+)", out, re.M).group(1))
    assert len(_submissions(out)) == planned + 1
    # nothing half-written: no temporary file of an atomic write, no output Snakemake marks incomplete
    cluster = folder / "cluster"
    assert not [p for p in (cluster / "results").rglob("*") if p.name.endswith(".tmp")]
    incomplete = cluster / ".snakemake" / "incomplete"
    assert not incomplete.exists() or not list(incomplete.rglob("*"))


def test_a_failed_job_names_its_slurm_log_and_shows_its_last_lines(builds):
    folder, info = builds
    out = info["broken_out"]
    assert info["broken_rc"] != 0
    slurm_log = re.search(r"log: (\S*results/logs/slurm/rule_sweep_estimate/\S+\.log)", out)
    assert slurm_log, out[-3000:]
    assert Path(slurm_log.group(1)).is_file()
    # the end of the job's log is on the console: the exception that failed it
    assert "RuntimeError: broken on purpose by test_slurm_cluster" in out


def test_the_sweep_logs_its_estimate_before_any_tile_starts(builds):
    folder, info = builds
    out = info["cluster_out"]
    est = json.loads((folder / "cluster" / pipeline_rules.SWEEP_ESTIMATE).read_text())
    cfg = build_config()["sweep"]["sizes"]["full"]
    assert est["points"] == cfg["n_sigma"] * cfg["n_beta"] and est["tiles"] == cfg["tiles"]
    log = (folder / "cluster" / "results" / "logs" / "sweep" / "full" / "estimate.log").read_text()
    assert re.search(r"sweep: \d+ points in \d+ tiles, about .* on one core", log)
    # the estimate job was submitted before the first sweep tile
    order = re.findall(r"^rule (sweep_estimate|sweep_tile):", out, re.M)
    assert order[0] == "sweep_estimate"


def test_the_cluster_conf_is_removed_and_the_daemons_stopped(builds):
    assert not slurm.SYSTEM_CONF.exists() or not slurm.SYSTEM_CONF.read_text().startswith(slurm.MARKER)
    assert slurm.node_state() == ""
    assert yaml.safe_load((ROOT / "workflow" / "profiles" / "slurm" / "config.yaml").read_text())["slurm-logdir"] == (
        "results/logs/slurm"
    )
