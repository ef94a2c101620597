"""Wall time of the figure workflow: clean build, no-op rebuild, and where the time goes.

    python benchmarks/build.py [--target paper_figures] [--cores 2] [--repeat 3]
    python benchmarks/build.py --target all --baseline-log /tmp/baseline/.snakemake/log/<clean build>.snakemake.log
    python benchmarks/build.py --stages-only LOG [--baseline-log LOG]    # the stage table of a finished build

In a temporary copy of the repository (no outputs, no caches: what a fresh clone sees):

1. clean build ``snakemake -c<cores> <target>`` and a no-op rebuild (same command again);
2. baseline: a papermill run of an empty one-cell notebook with the same kernel — the fixed cost
   of one notebook job (papermill start-up, kernel start-up, shutdown), median of ``--repeat``;
3. split of each figure notebook's execution, from the per-cell durations papermill stores in the
   executed notebooks: imports cell, and computation + plotting + saving (all other cells).

Prints wall times and ratios against the baseline. A notebook job is papermill's time outside the cells
(kernel start and shutdown: about the baseline), the imports cell and the work. Targets on 2 cores
(issue 12): paper figures <= 25 s, no-op <= 3 s.

4. stage times of the clean build: every job's wall time (start to finish, from the Snakemake log, 1 s
   resolution) summed per stage (:data:`STAGES`: the regime map tiles, basins, convergence, merges, ...),
   the build's total, and beside them the same table of a baseline build's log (``--baseline-log``, e.g. a
   build of git HEAD on the same machine) and the numbers of issue 12 (:data:`ISSUE12`, a clean
   ``snakemake -c2`` on a quiet 2-core machine). Job times are wall times: on a loaded machine compare the
   ratios of two builds run side by side, not the seconds.
"""

from __future__ import annotations

import argparse
import json
import re
from collections import defaultdict
from datetime import datetime
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
IGNORE = shutil.ignore_patterns(
    ".git",
    ".venv",
    "venv",
    ".snakemake",
    "results",
    "__pycache__",
    "*.egg-info",
    ".pytest_cache",
    ".hypothesis",
    "*.png",
    "*.pdf",
    "*.csv",
    "report.html",
    "MANIFEST.json",
)


#: stage of a job, by rule name (a name ending in * matches as a prefix; the rest is "other")
STAGES = (
    ("map tiles", ("regime_map_tile",)),
    ("basins", ("regime_basins",)),
    ("convergence", ("regime_convergence",)),
    ("merges", ("regime_map_merge",)),
    ("boundaries", ("regime_map_boundaries",)),
    ("full model", ("regime_map_full_model",)),
    ("regime figures", ("regime_map_figure", "regime_basins_figure", "regime_averaged_vs_full_figure")),
    ("paper figures", ("fig*", "atlas", "errata_comparison")),
    # (two jobs since each shares a kernel among its notebooks; a job per notebook each, and for the HTML, before)
    ("notebook verdicts and HTML", ("notebook_verdicts*", "notebook_verdict", "render_notebook")),
)


def _stage(rule: str) -> str:
    for name, rules in STAGES:
        if any(rule == r or (r.endswith("*") and rule.startswith(r[:-1])) for r in rules):
            return name
    return "other"


#: issue 12's measurement of the build at 9457d06 (s; a clean `snakemake -c2` of everything, quiet 2 cores)
ISSUE12 = {
    "map tiles": 435,
    "basins": 200,
    "convergence": 83,
    "merges": 59,
    "boundaries": 25,
    "full model": 23,
    "regime figures": 21,
    "total (wall)": 695,
}

_STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
_START = re.compile(r"^(?:local)?rule (\w+):$")
_JOBID = re.compile(r"^\s+jobid: (\d+)$")
_FINISH = re.compile(r"^Finished jobid: (\d+) \(Rule: (\w+)\)$")


def job_times(log_text: str) -> tuple[dict[int, tuple[str, float]], float]:
    """({jobid: (rule, wall seconds)}, build wall seconds) from a Snakemake log: a job runs from the time
    stamp before its ``rule X:`` block to the one before its ``Finished jobid: N`` line."""
    stamp = None
    first = last = None
    starts, out, pending = {}, {}, None
    for line in log_text.splitlines():
        m = _STAMP.match(line)
        if m:
            stamp = datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
            first = first or stamp
            last = stamp
            continue
        m = _START.match(line)
        if m and stamp is not None:
            pending = (m.group(1), stamp)
            continue
        m = _JOBID.match(line)
        if m and pending is not None:
            starts[int(m.group(1))] = pending
            pending = None
            continue
        m = _FINISH.match(line)
        if m and int(m.group(1)) in starts:
            rule, t0 = starts[int(m.group(1))]
            out[int(m.group(1))] = (rule, (stamp - t0).total_seconds())
    return out, ((last - first).total_seconds() if first else float("nan"))


def stage_times(log_text: str) -> dict[str, tuple[int, float]]:
    """{stage: (jobs, summed job wall seconds)} of a Snakemake log (:data:`STAGES`), with "total (wall)"."""
    jobs, wall = job_times(log_text)
    out = defaultdict(lambda: [0, 0.0])
    for rule, dt in jobs.values():
        stage = _stage(rule)
        out[stage][0] += 1
        out[stage][1] += dt
    res = {name: tuple(out[name]) for name, _ in STAGES if name in out}
    if "other" in out:
        res["other"] = tuple(out["other"])
    res["total (wall)"] = (len(jobs), wall)
    return res


def print_stages(log_text: str, baseline_text: str | None = None) -> None:
    """The stage table of a build, beside a baseline build's and issue 12's numbers."""
    new = stage_times(log_text)
    base = stage_times(baseline_text) if baseline_text else {}
    print(f"{'stage':16s} {'jobs':>5s} {'this build s':>13s} {'baseline s':>11s} {'ratio':>6s} {'issue 12 s':>11s}")
    for name in list(new) + [n for n in base if n not in new]:
        n, t = new.get(name, (0, 0.0))
        bn, bt = base.get(name, (0, float("nan")))
        ratio = bt / t if t else float("nan")
        print(f"{name:16s} {n:5d} {t:13.0f} {bt:11.0f} {ratio:6.2f} {ISSUE12.get(name, float('nan')):11.0f}")
    print("(job times: wall time of each job summed per stage; jobs run 2 at a time on -c2; ratio = baseline / this)")


def _latest_log(repo: Path) -> str:
    logs = sorted((repo / ".snakemake" / "log").glob("*.snakemake.log"))
    return logs[0].read_text() if logs else ""


def timed(cmd, cwd, env=None) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"failed: {' '.join(map(str, cmd))}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return dt, proc


def _imports_only(source: str) -> bool:
    """Whether notebook cell ``source`` holds only import statements (and at least one)."""
    import ast

    try:
        body = ast.parse(source).body
    except SyntaxError:
        return False
    return bool(body) and all(isinstance(n, (ast.Import, ast.ImportFrom)) for n in body)


def empty_notebook(path: Path) -> None:
    nb = nbformat.v4.new_notebook(
        metadata={
            "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
            "language_info": {"name": "python"},
        }
    )
    nb.cells.append(nbformat.v4.new_code_cell("pass"))
    nbformat.write(nb, path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", default="paper_figures", help="Snakemake target (default: paper_figures)")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3, help="repetitions of the empty-notebook baseline")
    ap.add_argument("--baseline-log", type=Path, help="Snakemake log of a baseline build, for the stage table")
    ap.add_argument("--stages-only", type=Path, metavar="LOG", help="only print the stage table of this log")
    args = ap.parse_args()
    base_text = args.baseline_log.read_text() if args.baseline_log else None
    if args.stages_only:
        print_stages(args.stages_only.read_text(), base_text)
        return

    with tempfile.TemporaryDirectory(prefix="sloshrom-bench-") as tmp:
        repo = Path(tmp) / "sloshrom"
        shutil.copytree(ROOT, repo, ignore=IGNORE)
        env = None
        smk = [sys.executable, "-m", "snakemake", f"-c{args.cores}", args.target]

        clean, _ = timed(smk, repo, env)
        build_log = _latest_log(repo)  # the clean build's (the no-op run writes a second, later log)
        noop, proc = timed(smk, repo, env)
        assert "Nothing to be done" in proc.stdout + proc.stderr, "the second run was not a no-op"

        nb = Path(tmp) / "empty.ipynb"
        empty_notebook(nb)
        pm = [sys.executable, "-m", "papermill", "--no-progress-bar", "-k", "python3", str(nb), str(nb)]
        base = statistics.median(timed(pm, tmp)[0] for _ in range(args.repeat))

        rows = []
        # the figure rules' executed notebooks (the paper's figures and the atlas)
        for f in sorted((repo / "results" / "notebooks" / "executed").glob("*.ipynb")):
            meta = json.loads(f.read_text())
            code = [c for c in meta["cells"] if c["cell_type"] == "code"]
            durations = [c["metadata"].get("papermill", {}).get("duration") or 0.0 for c in code]
            # cells 0, 1: the parameters and papermill's injected ones; then a cell of imports only counts as
            # imports, any other as work (a cell that imports and computes, as fig10-15's, is work)
            imports = [_imports_only("".join(c["source"])) for c in code]
            total = meta["metadata"]["papermill"]["duration"]
            rows.append(
                (
                    f.stem,
                    total,
                    total - sum(durations),
                    sum(d for d, i in zip(durations[2:], imports[2:]) if i),
                    sum(d for d, i in zip(durations[2:], imports[2:]) if not i),
                )
            )

    n = len(rows)
    jobs, fixed, imports, work = (sum(r[k] for r in rows) for k in (1, 2, 3, 4))
    print(f"target {args.target!r} on {args.cores} cores, {n} notebooks")
    print(
        f"{'clean build':28s} {clean:7.1f} s   ({clean / base:5.1f} x empty notebook)   target <= 25 s (paper_figures)"
    )
    print(f"{'no-op rebuild':28s} {noop:7.1f} s   ({noop / base:5.1f} x empty notebook)   target <= 3 s")
    print(f"{'empty notebook (baseline)':28s} {base:7.2f} s   papermill + a fresh kernel's start-up + shutdown")
    print()
    print(
        f"{'notebook':34s} {'job s':>7s} {'fixed s':>8s} {'imports s':>10s} {'work s':>8s}"
        "   (job: papermill's duration; fixed: the part outside the cells)"
    )
    for name, total, fx, imp, wk in rows:
        print(f"{name:34s} {total:7.2f} {fx:8.2f} {imp:10.2f} {wk:8.2f}")
    print(f"{'sum':34s} {jobs:7.2f} {fixed:8.2f} {imports:10.2f} {work:8.2f}")
    print()
    print(f"notebook jobs              {jobs:6.1f} s = kernel start, shutdown and papermill + imports + work")
    print(
        f"  outside the cells         {fixed:6.1f} s = {fixed / jobs:5.1%}  (a fresh kernel each: about "
        f"{n * base:.0f} s)"
    )
    print(f"  imports in the notebooks  {imports:6.1f} s = {imports / jobs:5.1%}")
    print(f"  computation + plot + save {work:6.1f} s = {work / jobs:5.1%}")
    print(f"(the rest of the clean build: HTML rendering and Snakemake itself; {args.cores} jobs in parallel)")
    print()
    print_stages(build_log, base_text)


if __name__ == "__main__":
    main()
