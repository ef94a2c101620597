"""Wall time of the figure workflow: clean build, no-op rebuild, and where the time goes.

    python benchmarks/build.py [--target paper_figures] [--cores 2] [--repeat 3]

In a temporary copy of the repository (no outputs, no caches: what a fresh clone sees):

1. clean build ``snakemake -c<cores> <target>`` and a no-op rebuild (same command again);
2. baseline: a papermill run of an empty one-cell notebook with the same kernel — the fixed cost
   of one notebook job (papermill start-up, kernel start-up, shutdown), median of ``--repeat``;
3. split of each figure notebook's execution, from the per-cell durations papermill stores in the
   executed notebooks: imports cell, and computation + plotting + saving (all other cells).

Prints wall times and ratios against the baseline. A notebook job costs about baseline + imports +
work; the kernel start-up share is (number of notebooks × baseline) / Σ(baseline + imports + work). Targets
on 2 cores: clean build <= 60 s, no-op <= 3 s.
"""
from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
IGNORE = shutil.ignore_patterns(".git", ".venv", "venv", ".snakemake", "results", "__pycache__", "*.egg-info",
                                ".pytest_cache", ".hypothesis", "*.png", "*.pdf", "*.csv", "report.html",
                                "MANIFEST.json")


def timed(cmd, cwd, env=None) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"failed: {' '.join(map(str, cmd))}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return dt, proc


def empty_notebook(path: Path) -> None:
    nb = nbformat.v4.new_notebook(metadata={
        "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
        "language_info": {"name": "python"}})
    nb.cells.append(nbformat.v4.new_code_cell("pass"))
    nbformat.write(nb, path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", default="paper_figures", help="Snakemake target (default: paper_figures)")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3, help="repetitions of the empty-notebook baseline")
    args = ap.parse_args()

    with tempfile.TemporaryDirectory(prefix="sloshrom-bench-") as tmp:
        repo = Path(tmp) / "sloshrom"
        shutil.copytree(ROOT, repo, ignore=IGNORE)
        env = None
        smk = [sys.executable, "-m", "snakemake", f"-c{args.cores}", args.target]

        clean, _ = timed(smk, repo, env)
        noop, proc = timed(smk, repo, env)
        assert "Nothing to be done" in proc.stdout + proc.stderr, "the second run was not a no-op"

        nb = Path(tmp) / "empty.ipynb"
        empty_notebook(nb)
        pm = [sys.executable, "-m", "papermill", "--no-progress-bar", "-k", "python3", str(nb), str(nb)]
        base = statistics.median(timed(pm, tmp)[0] for _ in range(args.repeat))

        rows = []
        for f in sorted((repo / "results" / "notebooks").glob("fig*.ipynb")):
            meta = json.loads(f.read_text())
            durations = [c["metadata"].get("papermill", {}).get("duration") or 0.0
                         for c in meta["cells"] if c["cell_type"] == "code"]
            # cell 0: parameters, cell 1: injected parameters, cell 2: imports, rest: work
            total = meta["metadata"]["papermill"]["duration"]
            rows.append((f.stem, total, durations[2], sum(durations[3:])))

    n = len(rows)
    jobs = sum(r[1] for r in rows)
    imports = sum(r[2] for r in rows)
    work = sum(r[3] for r in rows)
    print(f"target {args.target!r} on {args.cores} cores, {n} notebooks")
    print(f"{'clean build':28s} {clean:7.1f} s   ({clean / base:5.1f} x empty notebook)   target <= 60 s")
    print(f"{'no-op rebuild':28s} {noop:7.1f} s   ({noop / base:5.1f} x empty notebook)   target <= 3 s")
    print(f"{'empty notebook (baseline)':28s} {base:7.2f} s   papermill + kernel start-up + shutdown")
    print()
    print(f"{'notebook':34s} {'job s':>7s} {'imports s':>10s} {'work s':>8s}   (job: papermill's duration, kernel start included)")
    for name, total, imp, wk in rows:
        print(f"{name:34s} {total:7.2f} {imp:10.2f} {wk:8.2f}")
    print(f"{'sum':34s} {jobs:7.2f} {imports:10.2f} {work:8.2f}")
    print()
    startup = n * base
    cost = startup + imports + work
    print(f"notebook jobs, estimated   {cost:6.1f} s CPU = n x baseline + imports + work")
    print(f"  kernel/papermill start-up {startup:6.1f} s = {startup / cost:5.1%}")
    print(f"  imports in the notebooks  {imports:6.1f} s = {imports / cost:5.1%}")
    print(f"  computation + plot + save {work:6.1f} s = {work / cost:5.1%}")
    print(f"(the rest of the clean build: HTML rendering and Snakemake itself; {args.cores} jobs in parallel)")


if __name__ == "__main__":
    main()
