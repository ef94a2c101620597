"""The refined regime maps of a finished build against brute force (benchmarks/refined_maps.py): the busiest window of
each map, 40 x 40 fine nodes computed one by one with the same seeds, at least 99.5 % equal labels. Skipped, saying
why, without a build (CI runs it after `snakemake -c2`)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow  # 3 x 1600 integrations, about a minute
MAPS = ("fig8_set", "smr_set", "softening")


def _benchmark():
    spec = importlib.util.spec_from_file_location("refined_maps_benchmark", ROOT / "benchmarks" / "refined_maps.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("name", MAPS)
def test_the_busiest_window_of_each_refined_map_matches_brute_force(name):
    refined = ROOT / "results" / "regimes" / "maps" / name / "refined.csv"
    if not refined.exists():
        pytest.skip(f"{refined.relative_to(ROOT)} is not built (snakemake -c2 {refined.relative_to(ROOT)})")
    bench = _benchmark()
    r = bench.map_check(name, bench.WINDOW, timed=False)
    assert r["nodes"] == bench.WINDOW**2 and r["label_changes_in_window"] > 0
    # the nodes the refinement computed are the same computation as brute force's: equal, all of them
    assert r["computed_equal"] == r["computed"]
    assert r["share_equal"] >= bench.MIN_SHARE, r
    # the verdict survives the tolerance (0.5 % of the window's labels may differ) halved and doubled
    assert r["passed_halved"] and r["passed_doubled"], r
