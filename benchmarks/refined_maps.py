"""The refined regime maps against brute force, and what the refinement costs against the uniform map.

    python benchmarks/refined_maps.py [--maps fig8_set smr_set softening] [--window 40] [--time] [--json FILE]

For each map of config.yaml (``regimes: maps``), from the build's ``results/regimes/maps/<map>/points.csv`` and
``refined.csv``, ``refined_predicted.csv`` (rules regime_map_merge and regime_map_refine):

* **the check**: the window of ``--window`` × ``--window`` fine nodes with the most label changes of the refined map
  (its busiest boundary, :func:`sloshrom.numerics.quadtree.busiest_window`) computed node by node with the same
  seeds (:func:`sloshrom.studies.refined_maps.window_check`): the share of equal labels, which must be at least
  99.5 % (:data:`MIN_SHARE`), with the computed and the filled nodes apart;
* **the cost** (``--time``): the uniform map and its refinement computed again here, one after the other in this
  process on one core, so that both see the same machine: each refined map's cost (uniform map included) as a
  multiple of its uniform map's, and that of all the maps together, at most 3 (:data:`MAX_COST`; brute force on
  the fine grid costs about 4^L times the uniform map). The softening map's own multiple is the largest: its
  uniform grid is 30 × 30 (a cheap check of "no SMR for k < 0"), so that reaching the others' resolution takes 4
  levels (brute force: 240 times its uniform map).

Exit status 1 if a check fails. Not part of the workflow (``all``); tests/benchmarks/test_refined_maps_check.py runs the
check on a finished build.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from sloshrom.pipeline.config import read_config  # noqa: E402
from sloshrom.studies import refined_maps as rm  # noqa: E402
from sloshrom.studies.regime_maps import compute_tile, map_spec_from_config, summarize_points  # noqa: E402

#: the least share of equal labels in the busiest window (issue 26)
MIN_SHARE = 0.995
#: fine nodes per side of the brute-force window: 1600 integrations, about 15 s a map
WINDOW = 40
#: the largest cost of the refined map, uniform map included, as a multiple of the uniform map's
MAX_COST = 3.0


def map_check(name: str, window: int, timed: bool, root: Path = ROOT, cfg: dict | None = None) -> dict:
    """The check (and, with ``timed``, the cost) of map ``name`` of the build under ``root`` (its config.yaml, read
    strictly and validated as the workflow reads it, unless ``cfg`` gives it)."""
    cfg = read_config(root / "config.yaml") if cfg is None else cfg
    section = cfg["regimes"]["maps"][name]
    spec = map_spec_from_config(name, section, cfg["regimes"])
    levels = rm.refine_levels(section)
    d = root / "results" / "regimes" / "maps" / name
    simulated, predicted = pd.read_csv(d / "refined.csv"), pd.read_csv(d / "refined_predicted.csv")
    size = tuple(min(window, n) for n in rm.effective_shape(spec, levels))
    out = rm.window_check(spec, levels, simulated, predicted, size)
    out["passed_check"] = out["share_equal"] >= MIN_SHARE
    # the verdict with the allowed share of differing labels (0.5 %) halved and doubled
    out["passed_halved"] = out["share_equal"] >= 1.0 - (1.0 - MIN_SHARE) / 2
    out["passed_doubled"] = out["share_equal"] >= 1.0 - (1.0 - MIN_SHARE) * 2
    if timed:
        t0 = time.perf_counter()
        uniform = summarize_points(compute_tile(spec), spec.state_tol)
        t1 = time.perf_counter()
        again, _, record = rm.refine_map(spec, uniform, levels)
        t2 = time.perf_counter()
        out.update(
            seconds_uniform=round(t1 - t0, 1),
            seconds_refinement=round(t2 - t1, 1),
            cost=round((t2 - t0) / (t1 - t0), 3),
            nodes_computed=record["nodes_uniform"] + record["nodes_refined"],
            nodes_brute_force=record["nodes_brute_force"],
            same_as_build=bool(rm.label_of(again).tolist() == rm.label_of(simulated).tolist()),
        )
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--maps", nargs="*", default=None, help="maps of config.yaml (default: all)")
    ap.add_argument("--window", type=int, default=WINDOW, help="fine nodes per side of the brute-force window")
    ap.add_argument("--time", action="store_true", help="also time the uniform map and its refinement")
    ap.add_argument("--json", type=Path, default=None, help="write the results here as well")
    args = ap.parse_args(argv)
    if not 2 <= args.window <= 200:
        ap.error(f"--window {args.window}: between 2 and 200 nodes per side (40 000 integrations at most)")
    logging.basicConfig(level=logging.WARNING)
    cfg = read_config(ROOT / "config.yaml")
    names = args.maps or list(cfg["regimes"]["maps"])
    results = [map_check(n, args.window, args.time, cfg=cfg) for n in names]
    for r in results:
        line = (
            f"{r['map']:10s} L={r['levels']} window {r['window_size'][0]}x{r['window_size'][1]} at lam "
            f"{r['lam'][0]:.4f}..{r['lam'][1]:.4f}, A {r['A'][0]:.4f}..{r['A'][1]:.4f}: "
            f"{r['equal']}/{r['nodes']} equal ({r['share_equal']:.2%}; computed {r['computed_equal']}/{r['computed']},"
            f" filled {r['filled_equal']}/{r['filled']}; passes with 0.5 % of differing labels allowed: "
            f"{r['passed_check']}, halved {r['passed_halved']}, doubled {r['passed_doubled']})"
        )
        if "cost" in r:
            line += (
                f"; cost {r['cost']:.2f}x the uniform map ({r['seconds_uniform']:.0f} s + {r['seconds_refinement']:.0f}"
                f" s; {r['nodes_computed']} of {r['nodes_brute_force']} nodes)"
            )
        print(line)
    ok = all(r["passed_check"] for r in results)
    summary = {"maps": results}
    if args.time:
        uniform = sum(r["seconds_uniform"] for r in results)
        refined = sum(r["seconds_refinement"] for r in results)
        summary["cost_all_maps"] = round((uniform + refined) / uniform, 3)
        summary["passed_cost"] = summary["cost_all_maps"] <= MAX_COST
        ok = ok and summary["passed_cost"]
        print(
            f"all maps: {uniform:.0f} s uniform + {refined:.0f} s refinement = {summary['cost_all_maps']:.2f}x the "
            f"uniform maps (at most {MAX_COST:g}x)"
        )
    if args.json:
        args.json.write_text(json.dumps(summary, indent=1) + "\n")
    print("OK" if ok else f"FAILED: share >= {MIN_SHARE} in every window and, timed, cost <= {MAX_COST} required")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
