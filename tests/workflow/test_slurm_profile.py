"""workflow/profiles/slurm: the cluster profile plans the same workflow (dry run, no cluster needed)."""

import re
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
PROFILE = ROOT / "workflow" / "profiles" / "slurm"


def test_profile_uses_the_slurm_executor_plugin():
    cfg = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert cfg["executor"] == "slurm"
    import snakemake_executor_plugin_slurm  # noqa: F401  (installed by the `cluster` extra)


def test_dry_run_with_the_profile_plans_every_tile_as_a_job(tmp_path):
    """`snakemake --profile workflow/profiles/slurm -n` must plan the regime stage with one job per
    tile of each map (config regimes: tiles), each with the profile's resources."""
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())["regimes"]
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "--profile", str(PROFILE), "-n", "--nolock", "--forceall", "regimes"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "Using profile" in out
    assert int(re.search(r"^regime_map_tile\s+(\d+)", out, re.M).group(1)) == len(cfg["maps"]) * cfg["tiles"]
    tile_job = re.search(r"rule regime_map_tile:(.*?)\n\n", out, re.S).group(1)
    assert "runtime=30" in tile_job and "mem_mb=2000" in tile_job and "cpus_per_task=1" in tile_job
