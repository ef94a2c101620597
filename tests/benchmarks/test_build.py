"""benchmarks/build.py: the stage table read from a Snakemake log; benchmarks/compare_labels.py on two small
result trees."""

import importlib.util
from pathlib import Path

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
