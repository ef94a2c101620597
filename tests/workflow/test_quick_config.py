"""The quick-mode overlay workflow/configs/quick.yaml (README, "Quick mode"): it validates merged onto
config.yaml, coarsens only what it says, and changes no parameter of the paper."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml

from sloshrom.pipeline.config import load_schema, resolve_config

ROOT = Path(__file__).resolve().parents[2]
QUICK = ROOT / "workflow" / "configs" / "quick.yaml"
BASE = yaml.safe_load((ROOT / "config.yaml").read_text())


def _leaves(d, prefix=()):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from _leaves(v, prefix + (k,))
        else:
            yield prefix + (k,), v


def _merged():
    # Snakemake's merge of a --configfile: key by key, the overlay winning (snakemake.utils.update_config)
    from snakemake.utils import update_config

    import copy

    cfg = copy.deepcopy(BASE)
    update_config(cfg, yaml.safe_load(QUICK.read_text()))
    return cfg


def test_the_overlay_validates_and_only_coarsens_numerical_settings():
    quick = yaml.safe_load(QUICK.read_text())
    cfg = resolve_config(_merged(), load_schema())
    # every value the overlay sets is a numerical setting: no parameter set, no lambda, A, eps, ...
    for path, value in _leaves(quick):
        assert path[-1] not in {"parameter_set", "eps", "sigma", "beta", "k", "lam", "A", "y0", "thresholds"}, path
    assert "parameter_sets" not in quick
    # grids coarser than the paper's, and every map still split into whole lambda columns
    for name, m in cfg["regimes"]["maps"].items():
        assert m["n_lam"] * m["n_A"] < BASE["regimes"]["maps"][name]["n_lam"] * BASE["regimes"]["maps"][name]["n_A"]
        assert cfg["regimes"]["tiles"] <= m["n_lam"]
    assert cfg["regimes"]["basins"]["n"] < BASE["regimes"]["basins"]["n"]


def test_snakemake_plans_the_whole_workflow_with_it():
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--nolock", "--configfile", str(QUICK.relative_to(ROOT))],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-3000:]
    # the overlay's tiles per map (config.yaml: 8), one job each
    assert "regime_map_tile" in out
    line = next(l for l in out.splitlines() if l.startswith("regime_map_tile"))
    tiles = yaml.safe_load(QUICK.read_text())["regimes"]["tiles"]
    assert tiles < BASE["regimes"]["tiles"] and int(line.split()[-1]) == tiles * len(BASE["regimes"]["maps"]), line
