"""The regime stage's jobs, this checkout's code against a baseline checkout's, side by side in one run.

    python benchmarks/regimes.py [--baseline-src DIR] [--repeat 2] [--jobs tile:smr_set:3 basins:fig12 ...]

Each job is run as the workflow runs it (``python -m sloshrom.pipeline.jobs <job> --params JSON``, the
parameters built from config.yaml as workflow/rules/regimes*.smk build them, ``NUMBA_NUM_THREADS`` = the
rule's threads), once per code version to compile (not timed), then ``--repeat`` times alternating the two
versions; the smallest wall time of each is kept (the least disturbed by other load). The baseline code is
``--baseline-src`` (a ``src/`` folder), by default a clone of git HEAD made in a temporary folder: on a
loaded machine only the ratios mean something, and both versions see the same load.

Jobs: ``tile:<map>:<t>`` (tile t of ``regimes: tiles``), ``basins:<case>``, ``convergence``. For each the
labels of the two outputs are compared (tile: the regime of every trajectory; basins: the attractor of every
initial state; convergence: the table). Then a map of n x n points is estimated at
(work time of the tile / its points) x n² + tiles x job start-up, per map on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from sloshrom.pipeline import config as pipeline_config  # noqa: E402
from sloshrom.studies import regime_cases  # noqa: E402

#: the keys of `regimes:` every simulation job reads
#: (sloshrom.pipeline.jobs.REGIME_COMMON_KEYS; a test keeps them equal)
COMMON_KEYS = ["steps_per_period", "horizon", "thresholds", "initial_states", "state_tol", "attraction_balls"]


def load_config() -> dict:
    """config.yaml read by the workflow's loader: strictly, validated, parameter sets resolved."""
    return pipeline_config.read_config(ROOT / "config.yaml")


def job_call(cfg: dict, spec: str) -> tuple[str, dict, int, int]:
    """(job name, parameters, threads, points) of a job spec ``tile:<map>:<t>``, ``basins:<case>``, ``convergence``."""
    reg = cfg["regimes"]
    common = {k: reg[k] for k in COMMON_KEYS if k in reg}
    kind, *rest = spec.split(":")
    if kind == "tile":
        name, tile = rest[0], int(rest[1])
        m = reg["maps"][name]
        prm = {"regimes": common, "name": name, "map": m, "tile": tile, "n_tiles": reg["tiles"]}
        cols = len(range(tile, m["n_lam"], reg["tiles"]))
        return "regime_map_tile", prm, 1, cols * m["n_A"]
    if kind == "basins":
        prm = {
            "regimes": {**common, "basins": reg["basins"]},
            **{s: cfg[s] for s in regime_cases.BASIN_SECTIONS},
            "case": rest[0],
        }
        return "regime_basins", prm, 1, reg["basins"]["n"] ** 2
    if kind == "convergence":
        prm = {"regimes": {**common, "maps": reg["maps"]}, "n": reg["convergence"]["n"]}
        return "regime_convergence", prm, 1, 6 * reg["convergence"]["n"] ** 2
    raise SystemExit(f"unknown job spec {spec!r}: tile:<map>:<t>, basins:<case> or convergence")


def run(src: Path, job: str, prm: dict, threads: int, outputs: list[Path]) -> tuple[float, float]:
    """(wall time of the job's process, its own "done in" time: the work without Python and import start-up)."""
    env = dict(os.environ, PYTHONPATH=str(src), NUMBA_NUM_THREADS=str(threads))
    cmd = [
        sys.executable,
        "-m",
        "sloshrom.pipeline.jobs",
        job,
        "--params",
        json.dumps(prm, sort_keys=True),
        "--inputs",
        "--outputs",
        *map(str, outputs),
    ]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if proc.returncode:
        raise SystemExit(f"{job} failed with {src}:\n{proc.stderr[-3000:]}")
    done = re.search(r"done in ([0-9.]+) s", proc.stderr)
    return dt, float(done.group(1)) if done else float("nan")


def compare(job: str, a: list[Path], b: list[Path]) -> str:
    """How the labels of the two versions' first outputs agree."""
    x, y = pd.read_csv(a[0]), pd.read_csv(b[0])
    if job == "regime_map_tile":
        x, y = (d.sort_values(["i", "j", "ic"]).reset_index(drop=True) for d in (x, y))
        note = ""
        if "escape" not in set(x["regime"]) and "escaped" in x:
            # a baseline from before issue 13 labelled an escaped run "irregular"; it is "escape" now
            relabel = x["escaped"].astype(bool) & (x["regime"] == "irregular")
            x.loc[relabel, "regime"] = "escape"
            note = f"; {int(relabel.sum())} escaped runs irregular -> escape (issue 13)"
        same = (x["regime"] == y["regime"]).mean()
        return (
            f"trajectory labels agree {same:.2%} ({int((x['regime'] != y['regime']).sum())} of {len(x)} differ)" + note
        )
    if job == "regime_basins":
        same = (x["attractor"] == y["attractor"]).mean()
        return f"attractors agree {same:.2%} ({int((x['attractor'] != y['attractor']).sum())} of {len(x)} differ)"
    cols = ["map", "variant", "labels_changed", "points_class_changed", "regular_violations"]
    return "convergence tables: " + (
        "same labels columns" if x[cols].equals(y[cols]) else f"differ:\n{x[cols]}\n{y[cols]}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--baseline-src", type=Path, help="src/ of the baseline code (default: a clone of git HEAD)")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument(
        "--jobs",
        nargs="+",
        default=["tile:smr_set:3", "tile:fig8_set:3", "tile:softening:3", "basins:fig12", "convergence"],
    )
    ap.add_argument("--n-estimate", type=int, default=400, help="grid size of the map whose time is estimated")
    args = ap.parse_args()
    cfg = load_config()
    with tempfile.TemporaryDirectory(prefix="sloshrom-bench-regimes-") as tmp:
        tmp = Path(tmp)
        base = args.baseline_src
        if base is None:
            subprocess.run(["git", "clone", "-q", str(ROOT), str(tmp / "head")], check=True)
            base = tmp / "head" / "src"
        versions = {"baseline": base, "this": ROOT / "src"}
        print(f"baseline code: {base}\nthis code:     {ROOT / 'src'}\n")
        print(
            f"{'job':22s} {'points':>7s} {'baseline s':>11s} {'this s':>8s} {'ratio':>6s} "
            f"{'work: baseline s':>16s} {'this s':>7s} {'ratio':>6s}   labels"
        )
        per_point = {}
        for spec in args.jobs:
            job, prm, threads, points = job_call(cfg, spec)
            outs = {
                v: [tmp / f"{v}_{spec.replace(':', '_')}_{k}.csv" for k in range(2 if job == "regime_basins" else 1)]
                for v in versions
            }
            best = {v: (float("inf"), float("inf")) for v in versions}
            for v, src in versions.items():  # compile (numba caches), not timed
                run(src, job, prm, threads, outs[v])
            for _ in range(args.repeat):
                for v, src in versions.items():
                    best[v] = min(best[v], run(src, job, prm, threads, outs[v]))
            (bw, bd), (tw, td) = best["baseline"], best["this"]
            print(
                f"{spec:22s} {points:7d} {bw:11.1f} {tw:8.1f} {bw / tw:6.2f} {bd:16.1f} {td:7.1f} {bd / td:6.2f}   "
                f"{compare(job, outs['baseline'], outs['this'])}"
            )
            if job == "regime_map_tile":
                per_point[spec.split(":")[1]] = {v: (best[v][1] / points, best[v][0] - best[v][1]) for v in versions}
        if per_point:
            n = args.n_estimate
            tiles = cfg["regimes"]["tiles"]
            print(f"\n{n} x {n} maps on 2 cores: (work per point x {n * n} points + {tiles} tiles x job start-up) / 2:")
            for name, t in per_point.items():
                est = {v: (w * n * n + tiles * s0) / 2 / 60 for v, (w, s0) in t.items()}
                print(f"  {name:12s} baseline {est['baseline']:6.1f} min   this {est['this']:6.1f} min")


if __name__ == "__main__":
    main()
