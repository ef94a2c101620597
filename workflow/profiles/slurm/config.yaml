# Snakemake profile: run the workflow on a SLURM cluster through snakemake-executor-plugin-slurm
# (pip install -e ".[cluster]"). From the repository root, on a login node with a shared filesystem:
#
#   snakemake --profile workflow/profiles/slurm                  # every target, each job via sbatch
#   snakemake --profile workflow/profiles/slurm -n               # dry run (what tests/workflow/test_slurm_profile.py checks)
#   snakemake --profile workflow/profiles/slurm --default-resources slurm_account=ACC slurm_partition=PART
#
# The regime maps are split into `regimes: tiles` jobs per map (config.yaml); on a cluster raise
# `tiles` (e.g. 50) to spread a map over many nodes: each tile is an independent job of one core, and
# column i of a map belongs to tile i mod tiles, so any tiling gives the same map. A finer map is a config
# change too: `n_lam: 400` and `n_A: 400` under `regimes: maps: <map>` (16 times the points; with
# `tiles: 50` a tile holds 8 columns of 400 points, about as much work as a tile of today's 100 x 100 map
# with 8 tiles: well inside the runtime below; benchmarks/regimes.py estimates the time of a map).
# Account and partition are cluster-specific: pass them as above or add them under
# default-resources here (slurm_account, slurm_partition). Runtimes are minutes.
executor: slurm
jobs: 100                      # jobs queued or running at once
latency-wait: 60               # shared filesystems show outputs late
retries: 1
rerun-incomplete: true
printshellcmds: true
default-resources:
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
set-threads:
  regime_basins: 2
  regime_convergence: 2
set-resources:
  regime_map_tile:
    runtime: 30
    mem_mb: 2000
  regime_basins:
    runtime: 30
    cpus_per_task: 2
