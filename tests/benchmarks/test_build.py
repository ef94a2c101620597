"""benchmarks/build.py: the stage table read from a Snakemake log; benchmarks/compare_labels.py on two small
result trees."""

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


LOG = """Building DAG of jobs...
Execute 2 jobs...
[Tue Dec 15 02:45:04 2026]
localrule regime_map_tile:
    output: results/regimes/maps/fig8_set/tile_5.csv
    jobid: 43
    wildcards: map=fig8_set, tile=5
[Tue Dec 15 02:45:05 2026]
localrule regime_basins_figure:
    jobid: 7
[Tue Dec 15 02:45:12 2026]
Finished jobid: 43 (Rule: regime_map_tile)
1 of 3 steps (33%) done
[Tue Dec 15 02:45:13 2026]
localrule regime_map_tile:
    jobid: 44
[Tue Dec 15 02:45:20 2026]
Finished jobid: 7 (Rule: regime_basins_figure)
[Tue Dec 15 02:45:33 2026]
Finished jobid: 44 (Rule: regime_map_tile)
3 of 3 steps (100%) done
"""


def test_stage_times_sum_the_job_wall_times_per_stage():
    build = _load("build")
    jobs, wall = build.job_times(LOG)
    assert jobs == {43: ("regime_map_tile", 8.0), 7: ("regime_basins_figure", 15.0), 44: ("regime_map_tile", 20.0)}
    assert wall == 29.0
    st = build.stage_times(LOG)
    # regime_basins_figure is a figure, not a basin job (exact rule names, not prefixes)
    assert st == {"map tiles": (2, 28.0), "regime figures": (1, 15.0), "total (wall)": (3, 29.0)}
    assert build._stage("fig14d") == "paper figures" and build._stage("claims") == "other"


def _tree(root: Path, found, attractors, verdict):
    d = root / "results/regimes/maps/m"
    d.mkdir(parents=True)
    pts = pd.DataFrame(
        {
            "i": [0, 0, 1, 1],
            "j": [0, 1, 0, 1],
            "lam": [0.1] * 4,
            "A": [0.2] * 4,
            "found": found,
            "modulated_found": ["none"] * 4,
            "predicted": ["1P"] * 4,
            "max_periods": [10] * 4,
        }
    )
    pts.to_csv(d / "points.csv", index=False)
    tile = pd.DataFrame(
        {
            "i": [0, 0, 1, 1],
            "j": [0, 1, 0, 1],
            "ic": [0] * 4,
            "kind": ["rest"] * 4,
            "regime": ["periodic"] * 4,
            "escaped": [False] * 4,
        }
    )
    tile.to_csv(d / "tile_0.csv", index=False)
    b = root / "results/regimes/basins"
    b.mkdir(parents=True)
    pd.DataFrame({"u0": [0.0, 1.0], "du0": [0.0, 0.0], "attractor": attractors, "periods_total": [5, 6]}).to_csv(
        b / "c.csv", index=False
    )
    pd.DataFrame(
        {
            "map": ["m"],
            "variant": ["step_halved"],
            "trajectories": [4],
            "labels_changed": [0],
            "share_changed": [0.0],
            "points_class_changed": [0],
            "regular_modulated": [0],
            "regular_violations": [0],
            "p99_rel_change_depth_regular": [float("nan")],
            "p99_rel_change_period_regular": [float("nan")],
        }
    ).to_csv(root / "results/regimes/convergence.csv", index=False)
    (root / "CLAIMS.md").write_text(
        "| # | where | says | check | verdict | evidence | figure |\n|---|---|---|---|---|---|---|\n"
        f"| M1 | s | x | y | **{verdict}** | 9/10 | f.png |\n"
    )


def test_a_cell_counts_as_imports_only_if_it_only_imports():
    build = _load("build")
    assert build._imports_only("import numpy as np\nfrom sloshrom import figures as f\n")
    assert not build._imports_only("import sloshrom as s\np = s.Params(eps=0.05)\n")  # fig10-15's cell
    assert not build._imports_only("") and not build._imports_only("x = (")


def test_compare_labels_lists_changed_points_states_and_verdicts(tmp_path, capsys, monkeypatch):
    cmp = _load("compare_labels")
    _tree(tmp_path / "a", ["1P", "1P", "2P", "M"], ["periodic N=1", "smr"], "confirmed")
    _tree(tmp_path / "b", ["1P", "1P", "2P", "1P+M"], ["periodic N=1", "smr"], "refuted")
    monkeypatch.setattr("sys.argv", ["compare_labels.py", str(tmp_path / "a"), str(tmp_path / "b")])
    cmp.main()
    out = capsys.readouterr().out
    assert "map m: 4 points, labels (found, modulated_found) agree at 75.00%; 1 changed" in out
    assert "(1,1) lam=0.1000 A=0.2000: found M->1P+M" in out
    assert "basins c: 2 initial states, attractor agrees at 100.00%; 0 changed" in out
    assert "smallest agreement of a map or basin: 75.00%" in out
    assert "verdict changed: ['M1']" in out
    assert cmp.claim_verdicts(tmp_path / "a" / "CLAIMS.md") == {"M1": ("confirmed", "9/10")}


def test_the_job_specs_of_the_regime_benchmark_match_the_rules():
    reg = _load("regimes")
    cfg = reg.load_config()
    job, prm, threads, points = reg.job_call(cfg, "tile:smr_set:3")
    assert job == "regime_map_tile" and threads == 1 and prm["tile"] == 3 and prm["n_tiles"] == cfg["regimes"]["tiles"]
    assert points == len(range(3, cfg["regimes"]["maps"]["smr_set"]["n_lam"], cfg["regimes"]["tiles"])) * 100
    with pytest.raises(SystemExit, match="unknown job spec"):
        reg.job_call(cfg, "bogus")


def test_the_regime_benchmark_passes_the_keys_the_rules_pass():
    from sloshrom.pipeline import jobs

    reg = _load("regimes")
    assert list(jobs.REGIME_COMMON_KEYS) == reg.COMMON_KEYS


def _records(folder: Path, name: str, argv, parent, events, exit_=True, kernels=None, lock=9.0):
    lines = [{"event": "start", "pid": 1, "argv": argv, "parent": parent, "cwd": "/x", "time": 0.0}] + events
    if exit_:
        lines.append({"event": "exit", "lock_seconds": lock, "seconds": 20.0, "kernels": kernels or {}})
    (folder / name).write_text("".join(json.dumps(r) + "\n" for r in lines))


def _compile(kernel, seconds, own=None, nested=False, sig="(float64,)"):
    return {
        "event": "compile",
        "kernel": kernel,
        "signature": sig,
        "seconds": seconds,
        "self_seconds": seconds if own is None else own,
        "nested": nested,
        "failed": False,
    }


def test_a_process_is_labelled_by_its_job_or_the_notebook_its_parent_executes():
    build = _load("build")
    job = ["/c/src/sloshrom/pipeline/jobs.py", "regime_map_tile", "--params", "{}", "--outputs", "t_5.csv", "t_5.log"]
    assert build.job_label(job, ["bash"]) == "regime_map_tile t_5.csv"
    assert build.job_label(job[:4], []) == "regime_map_tile"
    kernel = ["/v/ipykernel_launcher.py", "-f", "/tmp/k.json"]
    papermill = ["/v/python", "-m", "sloshrom.pipeline.notebook", "notebooks/fig13.ipynb", "out/fig13.ipynb"]
    assert build.job_label(kernel, papermill) == "notebook notebooks/fig13.ipynb"
    assert build.job_label(["/t/try.py", "a", "b", "c"], ["bash"]) == "try.py a b"
    assert build.job_kind("regime_map_tile t_5.csv") == "regime_map_tile"


def test_the_compile_report_sums_per_kernel_job_and_kind_and_counts_repeats(tmp_path, capsys):
    build = _load("build")
    tile = ["/c/src/sloshrom/pipeline/jobs.py", "regime_map_tile", "--outputs"]
    # two tiles compile _ensemble (which compiles _rk4 inside it: 1 s of its 3 s), a third loads it from the cache
    nested = [_compile("m._rk4", 1.0, nested=True), _compile("m._ensemble", 3.0, own=2.0)]
    _records(tmp_path, "1.jsonl", tile + ["t_0.csv"], [], nested)
    _records(
        tmp_path,
        "2.jsonl",
        tile + ["t_1.csv"],
        [],
        [_compile("m._rk4", 1.5, nested=True), _compile("m._ensemble", 4.0, own=2.5)],
    )
    load = {"event": "load", "kernel": "m._ensemble", "signature": "(float64,)", "seconds": 0.5}
    _records(tmp_path, "3.jsonl", tile + ["t_2.csv"], [], [load], exit_=False)
    _records(tmp_path, "4.jsonl", ["/v/k.py"], ["p", "nb/fig3.ipynb"], [_compile("m._rk4", 0.7, sig="(int64,)")])
    procs = build.read_compilations(tmp_path)
    assert [p["label"] for p in procs] == [
        "regime_map_tile t_0.csv",
        "regime_map_tile t_1.csv",
        "regime_map_tile t_2.csv",
        "notebook nb/fig3.ipynb",
    ]
    assert procs[2]["lock_seconds"] is None and procs[0]["lock_seconds"] == 9.0
    s = build.compile_summary(procs)
    assert s["kernels"][("m._ensemble", "(float64,)")] == {
        "compiles": 2,
        "compile_s": 4.5,
        "jobs": 2,
        "loads": 1,
        "load_s": 0.5,
    }
    assert s["kernels"][("m._rk4", "(float64,)")] == {
        "compiles": 2,
        "compile_s": 2.5,
        "jobs": 2,
        "loads": 0,
        "load_s": 0.0,
    }
    assert s["kernels"][("m._rk4", "(int64,)")]["compiles"] == 1
    # a job's compile time counts its outermost compilations only (the nested _rk4 is inside _ensemble's 3 s)
    assert s["jobs"]["regime_map_tile t_0.csv"] == {
        "processes": 1,
        "compiles": 2,
        "compile_s": 3.0,
        "loads": 0,
        "load_s": 0.0,
        "lock_s": 9.0,
        "kernel_s": 0.0,
    }
    assert s["kinds"]["regime_map_tile"] == {
        "jobs": 3,
        "processes": 3,
        "compiles": 4,
        "compile_s": 7.0,
        "loads": 1,
        "load_s": 0.5,
        "lock_s": 18.0,
        "kernel_s": 0.0,
    }
    assert s["kinds"]["notebook"]["compile_s"] == 0.7
    t = s["total"]
    assert (t["processes"], t["compiles"], t["compile_s"], t["loads"], t["load_s"]) == (4, 5, 7.7, 1, 0.5)
    # the second compilation of each (kernel, signature) is a repeat: _ensemble 2.0 s, _rk4 (float64,) 1.0 s
    assert (t["repeat_compiles"], t["repeat_s"]) == (2, 3.0)
    build.print_compilations(procs)
    out = capsys.readouterr().out
    assert "5 compilations 7.7 s, 1 cache loads 0.5 s" in out and "another job: 2 (3.0 s)" in out


def test_the_kernel_floor_is_the_kernels_time_without_the_compiler_lock(tmp_path, capsys):
    """Each process's kernel seconds, less its compiler-lock seconds (the first calls compile or load inside the
    clock), summed: the build's floor; a process that ran no kernel adds nothing, even with lock seconds."""
    build = _load("build")
    tile = ["/c/src/sloshrom/pipeline/jobs.py", "regime_map_tile", "--outputs"]
    _records(tmp_path, "1.jsonl", tile + ["t_0.csv"], [], [], kernels={"r._ensemble": 50.0, "p._map": 2.0}, lock=4.0)
    _records(tmp_path, "2.jsonl", tile + ["t_1.csv"], [], [], kernels={"r._ensemble": 30.0}, lock=1.0)
    _records(tmp_path, "3.jsonl", ["/c/jobs.py", "claims", "--outputs", "c.csv"], [], [], lock=3.0)
    # lock seconds beyond the kernel seconds (a compile outside a clocked call) never make the floor negative
    _records(tmp_path, "4.jsonl", ["/c/jobs.py", "regime_basins", "--outputs", "b.csv"], [], [], kernels={"x": 1.0})
    procs = build.read_compilations(tmp_path)
    s = build.compile_summary(procs)
    assert s["kinds"]["regime_map_tile"]["kernel_s"] == 82.0
    assert s["total"]["kernel_s"] == 83.0 and s["total"]["run_s"] == (52.0 - 4.0) + (30.0 - 1.0)
    floor = build.kernel_floor(procs, baseline_wall=231.0)
    assert floor == {"run_s": 77.0, "kernel_s": 83.0, "bound": 3.0}
    build.print_compilations(procs)
    assert "integration kernels 83.0 s, 77.0 s of it running" in capsys.readouterr().out
    assert np.isnan(build.kernel_floor([], 100.0)["bound"])


def _job_block(t0: str, t1: str, rule: str, jobid: int, output: str | None) -> str:
    """One job of a Snakemake log, started at t0 and finished at t1 (hh:mm:ss)."""
    out = f"    output: {output}\n" if output else ""
    return (
        f"[Tue Dec 15 {t0} 2026]\nlocalrule {rule}:\n    input: x\n{out}    jobid: {jobid}\n"
        f"[Tue Dec 15 {t1} 2026]\nFinished jobid: {jobid} (Rule: {rule})\n"
    )


BUDGET_LOG = (
    "Building DAG of jobs...\n"
    + _job_block("02:45:00", "02:46:00", "regime_map_tile", 3, "results/regimes/maps/fig8_set/tile_5.csv")
    + _job_block("02:46:00", "02:46:30", "fig04", 2, "paper_figures/fig04.png, results/notebooks/executed/f.ipynb")
    + _job_block("02:46:30", "02:46:40", "all", 0, None)
)


def test_the_budget_splits_a_build_into_kernels_start_ups_and_the_rest(tmp_path, capsys):
    """100 s of build: 30 s of kernels (34 s less the 4 s of compiler lock), one Python job and one notebook job
    (a target rule with no output counts as neither); against 3x a 210 s baseline (70 s) the rest may take
    70 - 30 - 3 = 37 s of its 67 s."""
    build = _load("build")
    assert build.job_counts(BUDGET_LOG) == {"notebook": 1, "python": 1}
    tile = ["/c/src/sloshrom/pipeline/jobs.py", "regime_map_tile", "--outputs", "t_5.csv"]
    _records(tmp_path, "1.jsonl", tile, [], [], kernels={"regimes._ensemble": 34.0}, lock=4.0)
    procs = build.read_compilations(tmp_path)
    startup = {"python": 1.0, "notebook": 2.0}
    b = build.build_budget(BUDGET_LOG, procs, startup, baseline_wall=210.0)
    assert (b["wall"], b["target_s"], b["kernels"], b["startup"], b["rest"], b["rest_allowed"]) == (
        100.0,
        70.0,
        30.0,
        3.0,
        67.0,
        37.0,
    )
    assert b["rest_factor"] == 67.0 / 37.0
    build.print_budget(b, startup, "B x", "A y")
    out = capsys.readouterr().out
    assert "start-up of 1 notebook jobs at 2.00 s each" in out
    assert "for 3x A y: the rest may take 37 s, 1.8 times less than it does" in out
    # a target the kernels and start-ups alone exceed leaves nothing for the rest
    tight = build.build_budget(BUDGET_LOG, procs, startup, baseline_wall=210.0, target=7.0)
    assert tight["rest_allowed"] == 30.0 - 33.0 and tight["rest_factor"] == float("inf")
    build.print_budget(tight, startup, "B x", "A y")
    assert "for 7x A y: nothing is left for the rest" in capsys.readouterr().out


def test_the_budgets_of_a_kept_side_by_side_folder(tmp_path, capsys, monkeypatch):
    """--budget-only DIR: B's first build against 3x A's (its log's wall), from B's log and compile records."""
    build = _load("build")
    for key, log in (("A", _job_block("02:45:00", "02:48:30", "regime_map_tile", 1, "t.csv")), ("B", BUDGET_LOG)):
        (tmp_path / key / ".snakemake" / "log").mkdir(parents=True)
        (tmp_path / key / ".snakemake" / "log" / "2026-12-15T024500.0.snakemake.log").write_text(log)
    (tmp_path / "events-B" / "first").mkdir(parents=True)
    tile = ["/c/src/sloshrom/pipeline/jobs.py", "regime_map_tile", "--outputs", "t_5.csv"]
    _records(tmp_path / "events-B" / "first", "1.jsonl", tile, [], [], kernels={"e": 34.0}, lock=4.0)
    monkeypatch.setattr(build, "startup_seconds", lambda repo, env: {"python": 1.0, "notebook": 2.0})
    monkeypatch.setattr(build, "_short_head", lambda repo: repo.name.lower())
    build.budget_only(tmp_path)
    out = capsys.readouterr().out
    # A took 210 s: as in the budget test above, 37 s left for a rest of 67 s
    assert "budget of B b's build (100 s" in out and "for 3x A a: the rest may take 37 s, 1.8 times less" in out
    with pytest.raises(SystemExit, match="no Snakemake logs"):
        build.budget_only(tmp_path / "nothing")


@pytest.mark.slow
def test_the_start_ups_are_measured_in_the_checkout(tmp_path):
    """A Python job's imports and an executed one-cell notebook: positive, and the notebook (a kernel's start-up
    and papermill's) costs more than the imports alone."""
    build = _load("build")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    t = build.startup_seconds(ROOT, env, repeat=1)
    assert 0 < t["python"] < t["notebook"]


def test_the_output_digests_compare_the_csvs_of_two_builds(tmp_path):
    build = _load("build")
    for name, value in (("a", "1"), ("b", "2")):
        (tmp_path / name / "paper_figures").mkdir(parents=True)
        (tmp_path / name / "results/regimes/maps/m").mkdir(parents=True)
        (tmp_path / name / "paper_figures/fig3.csv").write_text("x\n1\n")
        (tmp_path / name / "paper_figures/fig3.png").write_text(value)  # not a CSV: not compared
        (tmp_path / name / "results/regimes/maps/m/points.csv").write_text(value)
    (tmp_path / "b/results/regimes/new.csv").write_text("")
    a, b = (build.output_digests(tmp_path / n) for n in "ab")
    assert sorted(a) == ["paper_figures/fig3.csv", "results/regimes/maps/m/points.csv"]
    assert build.compare_digests(a, b) == {
        "same": ["paper_figures/fig3.csv"],
        "different": ["results/regimes/maps/m/points.csv"],
        "only_a": [],
        "only_b": ["results/regimes/new.csv"],
    }


RECORDED = """
import numpy as np
from sloshrom.full import simulation
simulation._rk4(np.zeros(4), 0.0, 0.1, 3, 2, np.ones(6), np.zeros((3, 4)))
"""


@pytest.mark.slow
def test_the_library_records_a_compile_then_a_cache_load(tmp_path):
    """full.jit's SLOSHROM_JIT_EVENTS, read by the benchmark: a fresh cache compiles, the next process loads."""
    build = _load("build")
    env = {**os.environ, "SLOSHROM_JIT_EVENTS": str(tmp_path / "ev"), "NUMBA_CACHE_DIR": str(tmp_path / "nc")}
    env["PYTHONPATH"] = str(ROOT / "src")
    for _ in range(2):
        subprocess.run([sys.executable, "-c", RECORDED], env=env, check=True)
    first, second = build.read_compilations(tmp_path / "ev")
    assert [c["kernel"] for c in first["compiles"]] == ["sloshrom.full.simulation._rk4"] and not first["loads"]
    assert first["compiles"][0]["signature"].startswith("(array(float64, 1d, C), float64, float64, int64")
    assert [ld["kernel"] for ld in second["loads"]] == ["sloshrom.full.simulation._rk4"] and not second["compiles"]
    assert first["lock_seconds"] >= first["compiles"][0]["seconds"] > 0
    assert first["kernels"] == {}  # _rk4 called directly, not through simulate's clock


CLOCKED = """
from sloshrom.full import simulation
from sloshrom.model.params import Params
simulation.simulate(Params(eps=0.05, sigma=0.0, beta=1.0, k=4 / 3, lam=0.2, A=1.0), [0.1, 0, 0, 0], periods=50)
"""


@pytest.mark.slow
def test_the_library_records_the_seconds_inside_its_kernels(tmp_path):
    """The exit record holds kernel_clock's seconds: a simulation's _rk4, its first call's compilation included."""
    build = _load("build")
    env = {**os.environ, "SLOSHROM_JIT_EVENTS": str(tmp_path / "ev"), "NUMBA_CACHE_DIR": str(tmp_path / "nc")}
    env["PYTHONPATH"] = str(ROOT / "src")
    subprocess.run([sys.executable, "-c", CLOCKED], env=env, check=True)
    (proc,) = build.read_compilations(tmp_path / "ev")
    assert list(proc["kernels"]) == ["simulation._rk4"]
    assert proc["kernels"]["simulation._rk4"] >= proc["compiles"][0]["seconds"] > 0  # compiled inside the call


def test_run_together_reports_each_commands_wall_and_cpu_time(tmp_path):
    build = _load("build")
    busy = [sys.executable, "-c", "sum(i * i for i in range(3_000_000))"]
    idle = [sys.executable, "-c", "import time; time.sleep(1.0)"]
    out = build.run_together(
        {
            "busy": (busy, tmp_path, dict(os.environ), tmp_path / "b.out"),
            "idle": (idle, tmp_path, dict(os.environ), tmp_path / "i.out"),
        }
    )
    assert out["idle"][0] >= 1.0 and out["idle"][1] < 0.5 * out["idle"][0]  # it slept: little CPU
    assert out["busy"][1] > 0.05
    with pytest.raises(SystemExit, match="failed: bad"):
        build.run_together(
            {"bad": ([sys.executable, "-c", "raise SystemExit(3)"], tmp_path, dict(os.environ), tmp_path / "x")}
        )
