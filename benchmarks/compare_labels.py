"""Compare the regime labels of two result trees (two builds of the workflow), point by point.

    python benchmarks/compare_labels.py OLD NEW [--list 50]

OLD and NEW are checkouts with a finished build (their ``results/regimes/`` and ``CLAIMS.md``). Printed:

* every regime map (``maps/<map>/points.csv``): the share of grid points whose map labels agree — the class
  found (``found``: 1P, 2P+M, M, E, ...) and the modulated responses found (``modulated_found``) — and each
  changed point with the labels of its trajectories in both builds (from the tiles), so that the change can
  be explained;
* every basin plane (``basins/<case>.csv``): the share of initial states with the same attractor, and each
  changed state;
* the convergence table (``convergence.csv``) of both builds;
* the CLAIMS.md verdicts: every claim whose verdict changed (and how many evidence texts changed).

A baseline from before issue 13 labelled an escaped (unbounded) trajectory "irregular"; its escaped
trajectories are read as "escape" here (they were never counted as a modulated response of a map), and
their number is printed.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import pandas as pd

MAP_LABELS = ("found", "modulated_found")


def _tiles(root: Path, name: str) -> pd.DataFrame:
    files = sorted((root / "results/regimes/maps" / name).glob("tile_*.csv"))
    t = pd.concat([pd.read_csv(f) for f in files], ignore_index=True).sort_values(["i", "j", "ic"])
    if "escape" not in set(t["regime"]) and "escaped" in t:
        t.loc[t["escaped"].astype(bool) & (t["regime"] == "irregular"), "regime"] = "escape"
    return t


def compare_map(old: Path, new: Path, name: str, n_list: int) -> dict:
    """Agreement of the map labels of map ``name`` and the changed points."""
    a = pd.read_csv(old / "results/regimes/maps" / name / "points.csv").set_index(["i", "j"])
    b = pd.read_csv(new / "results/regimes/maps" / name / "points.csv").set_index(["i", "j"])
    assert a.index.equals(b.index), f"{name}: the two maps have different grids"
    changed = (a[list(MAP_LABELS)] != b[list(MAP_LABELS)]).any(axis=1)
    share = 1.0 - changed.mean()
    print(
        f"map {name}: {len(a)} points, labels (found, modulated_found) agree at {share:.2%}; "
        f"{int(changed.sum())} changed"
    )
    if changed.any():
        ta, tb = _tiles(old, name), _tiles(new, name)
        for i, j in list(a.index[changed])[:n_list]:
            ra, rb = a.loc[(i, j)], b.loc[(i, j)]
            ga = ta[(ta.i == i) & (ta.j == j)]
            gb = tb[(tb.i == i) & (tb.j == j)]
            traj = ", ".join(
                f"{k}:{x}->{y}" if x != y else f"{k}:{x}" for k, x, y in zip(ga["kind"], ga["regime"], gb["regime"])
            )
            print(
                f"  ({i},{j}) lam={ra['lam']:.4f} A={ra['A']:.4f}: found {ra['found']}->{rb['found']}, "
                f"modulated {ra['modulated_found']}->{rb['modulated_found']}, predicted {ra['predicted']}, "
                f"max periods {ra['max_periods']}->{rb['max_periods']}; trajectories {traj}"
            )
    return {"points": len(a), "changed": int(changed.sum()), "share": share}


def compare_basin(old: Path, new: Path, case: str, n_list: int) -> dict:
    a = pd.read_csv(old / "results/regimes/basins" / f"{case}.csv")
    b = pd.read_csv(new / "results/regimes/basins" / f"{case}.csv")
    changed = (a["attractor"] != b["attractor"]).to_numpy()
    share = 1.0 - changed.mean()
    names_a, names_b = sorted(set(a["attractor"])), sorted(set(b["attractor"]))
    print(
        f"basins {case}: {len(a)} initial states, attractor agrees at {share:.2%}; {int(changed.sum())} changed"
        + ("" if names_a == names_b else f"; attractor names {names_a} -> {names_b}")
    )
    cols = [c for c in a.columns[:2]]
    for k in list(changed.nonzero()[0])[:n_list]:
        print(
            f"  {cols[0]}={a[cols[0]][k]:.4f} {cols[1]}={a[cols[1]][k]:.4f}: {a['attractor'][k]} -> "
            f"{b['attractor'][k]} (periods {a['periods_total'][k]} -> {b['periods_total'][k]})"
        )
    return {"states": len(a), "changed": int(changed.sum()), "share": share}


def claim_verdicts(path: Path) -> dict[str, tuple[str, str]]:
    """{claim id: (verdict, evidence)} of a CLAIMS.md table."""
    out = {}
    for line in path.read_text().splitlines():
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if len(cells) >= 6 and cells[0] not in ("#", "---"):
            m = re.search(r"\*\*(.+?)\*\*", " | ".join(cells[3:5]))
            if m:
                verdict_cell = next(c for c in cells if c.startswith("**"))
                i = cells.index(verdict_cell)
                out[cells[0]] = (m.group(1), cells[i + 1] if i + 1 < len(cells) else "")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--list", type=int, default=50, help="changed points / states listed per map or case")
    args = ap.parse_args()
    worst = 1.0
    for d in sorted((args.old / "results/regimes/maps").iterdir()):
        if (d / "points.csv").exists():
            worst = min(worst, compare_map(args.old, args.new, d.name, args.list)["share"])
    for f in sorted((args.old / "results/regimes/basins").glob("*.csv")):
        if not f.stem.endswith("_shares"):
            worst = min(worst, compare_basin(args.old, args.new, f.stem, args.list)["share"])
    print(f"\nsmallest agreement of a map or basin: {worst:.2%} (issue 12 asks >= 99.5%)")
    for root in (args.old, args.new):
        print(f"\nconvergence.csv of {root}:")
        c = pd.read_csv(root / "results/regimes/convergence.csv")
        print(
            c[
                [
                    "map",
                    "variant",
                    "trajectories",
                    "labels_changed",
                    "share_changed",
                    "points_class_changed",
                    "regular_modulated",
                    "regular_violations",
                    "p99_rel_change_depth_regular",
                    "p99_rel_change_period_regular",
                ]
            ].to_string(index=False)
        )
    va, vb = claim_verdicts(args.old / "CLAIMS.md"), claim_verdicts(args.new / "CLAIMS.md")
    changed = [k for k in va if va[k][0] != vb.get(k, ("missing", ""))[0]]
    evidence = [k for k in va if k in vb and va[k][1] != vb[k][1]]
    print(
        f"\nCLAIMS.md: {len(va)} claims; verdict changed: {changed or 'none'}; "
        f"claims only in one file: {sorted(set(va) ^ set(vb)) or 'none'}; evidence text changed: {evidence or 'none'}"
    )
    for k in evidence:
        print(f"  {k}:\n    old: {va[k][1]}\n    new: {vb[k][1]}")


if __name__ == "__main__":
    main()
