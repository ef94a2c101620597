"""Wall time of the figure workflow: clean build, no-op rebuild, and where the time goes.

    python benchmarks/build.py [--target paper_figures] [--cores 2] [--repeat 3]
    python benchmarks/build.py --target all --baseline-log /tmp/baseline/.snakemake/log/<clean build>.snakemake.log
    python benchmarks/build.py --stages-only LOG [--baseline-log LOG]    # the stage table of a finished build
    python benchmarks/build.py --side-by-side COMMIT_A COMMIT_B [--forceall] [--workdir DIR]
    python benchmarks/build.py --budget-only DIR     # the budgets of a side-by-side run kept in DIR
    python benchmarks/build.py --compilations-only FOLDER       # the compile report of a folder of records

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
5. where the build's numba time goes: every job's kernel compilations (kernel, signature, seconds) and loads
   from the on-disk cache, recorded by the library itself (``SLOSHROM_JIT_EVENTS``, :mod:`sloshrom.full.jit`:
   one JSON-lines file per process, here in a folder outside the build's checkout) and summed per kernel and
   signature, per job and per job kind (:func:`compile_summary`); a signature compiled in more than one job is
   compiled again because the on-disk cache did not have it yet (two jobs at once) or could not use it. The same
   records hold each process's seconds inside the integration kernels (:func:`sloshrom.full.jit.kernel_clock`):
   the floor (:func:`kernel_floor`) that no change but to the kernels (or to the steps they take) can lower.

``--side-by-side A B``: fresh clones of commits A and B (``git clone`` of this checkout), each built with
``snakemake -c1`` at the same time (so that both see the same machine: this machine drifts by up to 2x within
minutes), then (``--forceall``) both rebuilt at the same time; prints both times and the ratio A / B, the stage
tables (A as the baseline), the compile report of each (a commit before the record has none), and whether the
two builds' CSVs (``paper_figures/*.csv``, ``results/regimes/**/*.csv``) are the same bytes. Each clone has
its own numba cache (NUMBA_CACHE_DIR is removed from the builds' environment: each commit's default, inside
its checkout) and its own derivation cache.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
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


#: the library's variable naming the folder of its compile records (sloshrom.full.jit.EVENTS_ENV; not imported:
#: the builds measured run other checkouts' code)
EVENTS_ENV = "SLOSHROM_JIT_EVENTS"


def job_label(argv: list[str], parent: list[str]) -> str:
    """The job a process belongs to, from its command line and its parent's: a job of
    ``sloshrom.pipeline.jobs`` (``<job> <first output>``), or the notebook a papermill job executes in the
    process (a kernel's parent is the papermill command, which names the notebook), else the command."""
    if len(argv) > 1 and argv[0].replace("\\", "/").endswith("pipeline/jobs.py"):
        outputs = argv[argv.index("--outputs") + 1 :] if "--outputs" in argv else []
        return f"{argv[1]} {outputs[0]}" if outputs else argv[1]
    for cmd in (argv, parent):
        notebooks = [a for a in cmd if a.endswith(".ipynb")]
        if notebooks:
            return f"notebook {notebooks[0]}"
    return " ".join([Path(argv[0]).name if argv else "?"] + argv[1:3])


def job_kind(label: str) -> str:
    """The kind of a :func:`job_label`: the job's name, or ``notebook``."""
    return label.split(" ", 1)[0]


def read_compilations(folder: Path) -> list[dict]:
    """The compile records of ``folder`` (one JSON-lines file per process, :mod:`sloshrom.full.jit`), one dict per
    process: ``label`` (:func:`job_label`), ``compiles`` and ``loads`` (the record lines), ``lock_seconds`` and
    ``seconds`` (from the exit line; None if the process did not exit normally: a notebook's kernel, which its
    papermill job ends, has none, so the per-job lock seconds leave out the notebooks; their loads are recorded),
    ``kernels`` ({kernel: seconds inside the integration kernels}, :func:`sloshrom.full.jit.kernel_seconds`, from
    the exit line: empty for a notebook's kernel and for a commit before the clock)."""
    out = []
    for f in sorted(Path(folder).glob("*.jsonl")):
        lines = [json.loads(line) for line in f.read_text().splitlines() if line.strip()]
        start = next((r for r in lines if r["event"] == "start"), {})
        end = next((r for r in lines if r["event"] == "exit"), {})
        out.append(
            {
                "label": job_label(start.get("argv", []), start.get("parent", [])),
                "compiles": [r for r in lines if r["event"] == "compile"],
                "loads": [r for r in lines if r["event"] == "load"],
                "lock_seconds": end.get("lock_seconds"),
                "seconds": end.get("seconds"),
                "kernels": end.get("kernels") or {},
            }
        )
    return out


def _job_counts() -> dict:
    """The counters of one job in :func:`compile_summary`, at zero."""
    return dict.fromkeys(("processes", "compiles", "loads"), 0) | dict.fromkeys(
        ("compile_s", "load_s", "lock_s", "kernel_s"), 0.0
    )


def compile_summary(processes: list[dict]) -> dict:
    """Aggregates of :func:`read_compilations`:

    - ``kernels``: {(kernel, signature): {"compiles", "compile_s" (own seconds, without the kernels compiled
      inside it), "jobs" (processes that compiled it), "loads", "load_s"}};
    - ``jobs``: {label: {"processes", "compiles", "compile_s" (outermost compilations only, so nothing counts
      twice), "loads", "load_s", "lock_s" (seconds inside numba's compiler lock: compiles, loads, cache
      writes), "kernel_s" (seconds inside the integration kernels, their first calls' compiles and loads
      included)}}; ``kinds``: the same per :func:`job_kind`, with ``jobs``;
    - ``total``: the sums, with ``repeat_compiles`` and ``repeat_s``: compilations of a (kernel, signature)
      beyond its first (and their own seconds), the time a build that compiled each signature once would save,
      and ``run_s``: the kernel seconds without the compiler lock's (compiles and loads) of the processes that
      ran a kernel, the integration itself (:func:`kernel_floor`).
    """
    kernels = defaultdict(lambda: {"compiles": 0, "compile_s": 0.0, "jobs": set(), "loads": 0, "load_s": 0.0})
    jobs = defaultdict(_job_counts)
    own = defaultdict(list)
    run_s = 0.0
    for i, p in enumerate(processes):
        j = jobs[p["label"]]
        j["processes"] += 1
        j["lock_s"] += p["lock_seconds"] or 0.0
        spent = sum(p.get("kernels", {}).values())
        j["kernel_s"] += spent
        if spent:
            # a kernel's first call compiles or loads it inside the clock; what else the lock held only lowers this
            run_s += max(0.0, spent - (p["lock_seconds"] or 0.0))
        for c in p["compiles"]:
            k = kernels[(c["kernel"], c["signature"])]
            k["compiles"] += 1
            k["compile_s"] += c["self_seconds"]
            k["jobs"].add(i)
            own[(c["kernel"], c["signature"])].append(c["self_seconds"])
            j["compiles"] += 1
            if not c["nested"]:
                j["compile_s"] += c["seconds"]
        for ld in p["loads"]:
            k = kernels[(ld["kernel"], ld["signature"])]
            k["loads"] += 1
            k["load_s"] += ld["seconds"]
            j["loads"] += 1
            j["load_s"] += ld["seconds"]
    kinds = defaultdict(lambda: {"jobs": 0, **_job_counts()})
    for label, j in jobs.items():
        kind = kinds[job_kind(label)]
        kind["jobs"] += 1
        for key, v in j.items():
            kind[key] += v
    repeats = [sorted(v)[:-1] for v in own.values()]  # all but the slowest compilation of each signature
    total = {
        "processes": len(processes),
        "compiles": sum(k["compiles"] for k in kernels.values()),
        "compile_s": sum(j["compile_s"] for j in jobs.values()),
        "loads": sum(k["loads"] for k in kernels.values()),
        "load_s": sum(k["load_s"] for k in kernels.values()),
        "lock_s": sum(j["lock_s"] for j in jobs.values()),
        "repeat_compiles": sum(len(r) for r in repeats),
        "repeat_s": sum(sum(r) for r in repeats),
        "kernel_s": sum(j["kernel_s"] for j in jobs.values()),
        "run_s": run_s,
    }
    for k in kernels.values():
        k["jobs"] = len(k["jobs"])
    return {"kernels": dict(kernels), "jobs": dict(jobs), "kinds": dict(kinds), "total": total}


def print_compilations(processes: list[dict], most: int = 15) -> None:
    """The compile report of a build (:func:`compile_summary`)."""
    s = compile_summary(processes)
    t = s["total"]
    if not processes:
        print("no compile records (a commit before sloshrom.full.jit's SLOSHROM_JIT_EVENTS, or no kernel used)")
        return
    print(
        f"numba: {t['processes']} processes; {t['compiles']} compilations {t['compile_s']:.1f} s, "
        f"{t['loads']} cache loads {t['load_s']:.1f} s, {t['lock_s']:.1f} s in the compiler lock; "
        f"compilations of a signature already compiled in another job: {t['repeat_compiles']} "
        f"({t['repeat_s']:.1f} s); integration kernels {t['kernel_s']:.1f} s, {t['run_s']:.1f} s of it running"
    )
    print(f"{'kernel (signature)':80s} {'compiles':>8s} {'jobs':>5s} {'own s':>7s} {'loads':>6s} {'load s':>7s}")
    rows, others = [], defaultdict(int)
    for (kernel, sig), k in sorted(s["kernels"].items(), key=lambda kv: -kv[1]["compile_s"]):
        if kernel.startswith("sloshrom."):
            rows.append((f"{kernel.removeprefix('sloshrom.full.')} {sig}", k))
        else:  # numba's own implementations (np.diff, str, ...), compiled inside a kernel: one row
            for key, v in k.items():
                others[key] = max(others[key], v) if key == "jobs" else others[key] + v  # jobs: at least
            others["signatures"] += 1
    if others:
        rows.append((f"numba's implementations used by the kernels ({others.pop('signatures')} signatures)", others))
    for name, k in rows:
        name = name if len(name) <= 80 else name[:77] + "..."
        print(f"{name:80s} {k['compiles']:8d} {k['jobs']:5d} {k['compile_s']:7.1f} {k['loads']:6d} {k['load_s']:7.1f}")
    print()
    head = f"{'compiles':>8s} {'compile s':>9s} {'loads':>6s} {'load s':>7s} {'lock s':>7s}"
    print(f"{'job kind':34s} {'jobs':>5s} {head} {'kernels s':>9s}")
    for kind, k in sorted(s["kinds"].items(), key=lambda kv: -kv[1]["lock_s"]):
        print(
            f"{kind:34s} {k['jobs']:5d} {k['compiles']:8d} {k['compile_s']:9.1f} {k['loads']:6d} "
            f"{k['load_s']:7.1f} {k['lock_s']:7.1f} {k['kernel_s']:9.1f}"
        )
    print()
    print(f"{'job (the ' + str(most) + ' with most compile time)':60s} {head}")
    for label, j in sorted(s["jobs"].items(), key=lambda kv: -kv[1]["lock_s"])[:most]:
        name = label if len(label) <= 60 else label[:57] + "..."
        print(
            f"{name:60s} {j['compiles']:8d} {j['compile_s']:9.1f} {j['loads']:6d} {j['load_s']:7.1f} {j['lock_s']:7.1f}"
        )
    print(
        "(own s: without the kernels compiled inside; lock s: numba's compiler lock: compiles, loads, cache writes;"
        " kernels s: inside the integration kernels, sloshrom.full.jit.kernel_clock, first calls' compiles and loads"
        " included; a notebook's kernel records none)"
    )


def kernel_floor(processes: list[dict], baseline_wall: float) -> dict:
    """What the integration kernels alone cost a build (:func:`compile_summary`'s ``run_s``: their seconds without
    the compiler lock's), and the largest ratio ``baseline_wall`` / wall any build that runs these kernels on one
    core could reach: at ``-c1`` the jobs run one after another, so its wall time is at least ``run_s`` whatever is
    done to the rest (start-up, set-up, figures). Notebook kernels are not counted, so ``run_s`` is a lower bound
    and the ratio an upper one. {"run_s", "kernel_s", "bound"} (bound NaN without records)."""
    t = compile_summary(processes)["total"]
    run_s = t["run_s"]
    return {"run_s": run_s, "kernel_s": t["kernel_s"], "bound": baseline_wall / run_s if run_s else float("nan")}


_OUTPUT = re.compile(r"^\s+output: (.*)$")


def job_counts(log_text: str) -> dict[str, int]:
    """{"notebook": jobs that execute a notebook (an output in results/notebooks/executed/), "python": the other
    jobs that ran a command} of a Snakemake log (target rules with no output, such as ``all``, not counted)."""
    out, rule = {"notebook": 0, "python": 0}, None
    for line in log_text.splitlines():
        m = _START.match(line)
        if m:
            rule = m.group(1)
            continue
        m = _OUTPUT.match(line)
        if m and rule is not None:
            out["notebook" if "results/notebooks/executed/" in m.group(1) else "python"] += 1
            rule = None
    return out


#: the least a job of each kind does before its own work (:func:`startup_seconds`): a Python job starts the
#: interpreter and imports the package's job runner (every job imports at least the package; a computing job also
#: numpy, scipy, pandas and numba, about 1 s more, not counted); a notebook job is papermill executing a one-cell
#: notebook whose cell imports the figure layer (every figure notebook's first cell does at least that)
STARTUP_COMMANDS = {
    "python": ["-c", "import sloshrom.pipeline.jobs"],
    "notebook": "import sloshrom.figures.plotting",
}


def startup_seconds(repo: Path, env: dict, repeat: int = 3) -> dict[str, float]:
    """{"python", "notebook"}: the median wall seconds of :data:`STARTUP_COMMANDS` in checkout ``repo`` (its
    library, ``env``), ``repeat`` times each, run after the builds (on a quieter machine than theirs: a lower
    bound of what each job paid)."""
    py = [timed([sys.executable, *STARTUP_COMMANDS["python"]], repo, env)[0] for _ in range(repeat)]
    with tempfile.TemporaryDirectory() as tmp:
        nb = Path(tmp) / "startup.ipynb"
        empty_notebook(nb, STARTUP_COMMANDS["notebook"])
        cmd = [sys.executable, "-m", "papermill", "--no-progress-bar", "-k", "python3", str(nb), str(nb)]
        book = [timed(cmd, repo, env)[0] for _ in range(repeat)]
    return {"python": statistics.median(py), "notebook": statistics.median(book)}


def build_budget(log_text: str, processes: list[dict], startup: dict[str, float], baseline_wall: float, target=3.0):
    """Where a build's wall time at -c1 (jobs one after another) goes, against ``target`` times faster than
    ``baseline_wall``: the integration kernels (:func:`kernel_floor`), the start-up of its jobs
    (:func:`job_counts` times :func:`startup_seconds`), and the rest (set-up, figures, files, HTML, sympy), with
    how far the rest would have to shrink. {"wall", "target_s", "kernels", "jobs", "startup", "rest",
    "rest_allowed", "rest_factor", "target"} (rest_factor: rest / rest_allowed, inf when nothing is left for it)."""
    _, wall = job_times(log_text)
    jobs = job_counts(log_text)
    kernels = kernel_floor(processes, baseline_wall)["run_s"]
    start = sum(jobs[k] * startup[k] for k in jobs)
    rest = wall - kernels - start
    target_s = baseline_wall / target
    allowed = target_s - kernels - start
    return {
        "wall": wall,
        "target_s": target_s,
        "kernels": kernels,
        "jobs": jobs,
        "startup": start,
        "rest": rest,
        "rest_allowed": allowed,
        "rest_factor": rest / allowed if allowed > 0 else float("inf"),
        "target": target,
    }


def print_budget(b: dict, startup: dict[str, float], name: str, baseline: str) -> None:
    """The table of :func:`build_budget`."""
    j = b["jobs"]
    rows = [
        ("integration kernels (compiles and loads excluded)", b["kernels"]),
        *(
            (f"start-up of {j[kind]} {kind} jobs at {startup[kind]:.2f} s each", j[kind] * startup[kind])
            for kind in ("python", "notebook")
        ),
        ("the rest: imports, set-up of points, figures, files, HTML, sympy, Snakemake", b["rest"]),
    ]
    print(f"budget of {name}'s build ({b['wall']:.0f} s, jobs one after another) against {b['target_s']:.0f} s:")
    for what, sec in rows:
        print(f"  {what:76s} {sec:7.0f} s")
    allowed = b["rest_allowed"]
    verdict = (
        f"the rest may take {allowed:.0f} s, {b['rest_factor']:.1f} times less than it does"
        if allowed > 0
        else "nothing is left for the rest"
    )
    print(
        f"  for {b['target']:g}x {baseline}: {verdict} (start-ups measured after the builds, on a quieter machine: "
        "lower bounds)"
    )


def print_budget_of(i: int, log: Path, events: Path, startup: dict, first_a: float, names: dict) -> None:
    """The budget of B's build ``i`` (0: the first build, 1: the rebuild) of a side-by-side run, from its Snakemake
    ``log`` and compile records ``events``, against issue 26's targets: a first build 3x faster than A's first
    build ``first_a`` (s), a rebuild 3.5x."""
    budget = build_budget(log.read_text(), read_compilations(events), startup, first_a, 3.5 if i else 3.0)
    print_budget(budget, startup, names["B"], names["A"])


def _short_head(repo: Path) -> str:
    out = subprocess.run(["git", "-C", str(repo), "rev-parse", "--short", "HEAD"], check=True, capture_output=True)
    return out.stdout.decode().strip()


def budget_only(workdir: Path) -> None:
    """The budgets of a finished ``--side-by-side ... --workdir DIR`` run (its clones A, B, their logs and B's
    compile records), with the start-ups measured again now in B's clone; A's first build's wall time from its
    Snakemake log."""
    logs = {k: sorted((workdir / k / ".snakemake" / "log").glob("*.snakemake.log")) for k in "AB"}
    if not (logs["A"] and logs["B"]):
        sys.exit(f"{workdir}: no Snakemake logs of the clones A and B (a --side-by-side --workdir folder?)")
    names = {k: f"{k} {_short_head(workdir / k)}" for k in "AB"}
    startup = startup_seconds(workdir / "B", build_env(workdir / "B", workdir / "events-startup"))
    first_a = job_times(logs["A"][0].read_text())[1]
    for i, (log, run) in enumerate(zip(logs["B"], ("first", "rebuild"))):
        print(f"{'first build' if i == 0 else 'rebuild (--forceall)'}:")
        print_budget_of(i, log, workdir / "events-B" / run, startup, first_a, names)


def output_digests(repo: Path) -> dict[str, str]:
    """{path: sha256} of a build's CSVs: ``paper_figures/*.csv`` and ``results/regimes/**/*.csv``."""
    files = sorted(repo.glob("paper_figures/*.csv")) + sorted(repo.glob("results/regimes/**/*.csv"))
    return {f.relative_to(repo).as_posix(): hashlib.sha256(f.read_bytes()).hexdigest() for f in files}


def compare_digests(a: dict[str, str], b: dict[str, str]) -> dict[str, list[str]]:
    """{"same", "different", "only_a", "only_b"}: the paths of two :func:`output_digests`."""
    return {
        "same": sorted(p for p in a.keys() & b.keys() if a[p] == b[p]),
        "different": sorted(p for p in a.keys() & b.keys() if a[p] != b[p]),
        "only_a": sorted(a.keys() - b.keys()),
        "only_b": sorted(b.keys() - a.keys()),
    }


def clone_at(commit: str, dest: Path) -> str:
    """A fresh clone of this checkout at ``commit`` (committed files only: no outputs, no caches); its hash."""
    subprocess.run(["git", "clone", "-q", str(ROOT), str(dest)], check=True)
    subprocess.run(["git", "-C", str(dest), "checkout", "-q", commit], check=True)
    return subprocess.run(
        ["git", "-C", str(dest), "rev-parse", "--short", "HEAD"], check=True, capture_output=True, text=True
    ).stdout.strip()


def build_env(repo: Path, events: Path) -> dict[str, str]:
    """The environment of a build of ``repo``: its own library first, no shared caches (NUMBA_CACHE_DIR and
    sloshrom's cache variables removed: each commit's default is inside its checkout), compile records to
    ``events``."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR" and not k.startswith("SLOSHROM_")}
    env["PYTHONPATH"] = str(repo / "src")
    env[EVENTS_ENV] = str(events)
    return env


def run_together(jobs: dict[str, tuple[list, Path, dict, Path]]) -> dict[str, tuple[float, float]]:
    """Start every ``name: (cmd, cwd, env, output file)`` at once; {name: (wall seconds, CPU seconds)} when all
    have ended (exits with the output's tail if one failed). CPU seconds: user + system of the command and the
    descendants it waited for (``os.wait4``), less sensitive than wall time to what else loads the machine."""
    procs, t0, out = {}, time.perf_counter(), {}
    for name, (cmd, cwd, env, log) in jobs.items():
        with open(log, "w") as f:
            procs[name] = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=f, stderr=subprocess.STDOUT)
    codes = {}
    while len(out) < len(procs):
        for name, p in procs.items():
            if name in out:
                continue
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                codes[name] = os.waitstatus_to_exitcode(status)
                out[name] = (time.perf_counter() - t0, usage.ru_utime + usage.ru_stime)
                print(f"  {name}: {out[name][0]:.0f} s, {out[name][1]:.0f} s CPU (exit {codes[name]})", flush=True)
        time.sleep(0.2)
    for name, code in codes.items():
        if code != 0:
            sys.exit(f"failed: {name}\n{jobs[name][3].read_text()[-3000:]}")
    return out


def side_by_side(commit_a: str, commit_b: str, workdir: Path, forceall: bool, cores: int = 1) -> None:
    """Build fresh clones of two commits at the same time and report both (module docstring)."""
    names, repos, events = {}, {}, {}
    for key, commit in (("A", commit_a), ("B", commit_b)):
        repos[key] = workdir / key
        events[key] = workdir / f"events-{key}"
        names[key] = f"{key} {clone_at(commit, repos[key])}"
    smk = [sys.executable, "-m", "snakemake", f"-c{cores}"]
    runs = {"first build": [], "rebuild (--forceall)": ["--forceall"]}
    times = {}
    for run, extra in runs.items():
        if extra and not forceall:
            continue
        print(f"{run}: both at once, snakemake -c{cores} {' '.join(extra)}", flush=True)
        jobs = {}
        for key in repos:
            ev = events[key] / run.split()[0]
            jobs[key] = (smk + extra, repos[key], build_env(repos[key], ev), workdir / f"{key}-{run.split()[0]}.out")
        times[run] = run_together(jobs)
    print()
    print(f"{'build':30s} {names['A']:>14s} {names['B']:>14s} {'ratio A/B':>9s}")
    for run, t in times.items():
        for i, what in enumerate(("wall s", "CPU s")):
            a, b = t["A"][i], t["B"][i]
            print(f"{run + ', ' + what:30s} {a:14.0f} {b:14.0f} {a / b:9.2f}")
    # the least each job paid before its work, measured now that the machine is quieter (B's library)
    startup = startup_seconds(repos["B"], build_env(repos["B"], workdir / "events-startup"))
    for i, run in enumerate(times):
        logs = {k: sorted((repos[k] / ".snakemake" / "log").glob("*.snakemake.log")) for k in repos}
        print(f"\n{run}: stages of {names['B']} (baseline: {names['A']})")
        print_stages(logs["B"][i].read_text(), logs["A"][i].read_text())
        for key in repos:
            print(f"\n{run}: compilations of {names[key]}")
            print_compilations(read_compilations(events[key] / run.split()[0]))
        processes = read_compilations(events["B"] / run.split()[0])
        floor = kernel_floor(processes, times[run]["A"][0])
        print(
            f"\n{run}: {names['B']} spent {floor['run_s']:.0f} s in its integration kernels (compiles and loads "
            f"excluded; {floor['kernel_s']:.0f} s with them): at -c1 no build running them can be faster than "
            f"{floor['bound']:.2f}x {names['A']}'s {times[run]['A'][0]:.0f} s"
        )
        print()
        print_budget_of(i, logs["B"][i], events["B"] / run.split()[0], startup, times["first build"]["A"][0], names)
    cmp = compare_digests(output_digests(repos["A"]), output_digests(repos["B"]))
    print(
        f"\nCSV outputs: {len(cmp['same'])} the same bytes, {len(cmp['different'])} different, "
        f"{len(cmp['only_a'])} only in A, {len(cmp['only_b'])} only in B"
    )
    for p in cmp["different"][:20]:
        print(f"  differs: {p}")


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


def empty_notebook(path: Path, source: str = "pass") -> None:
    nb = nbformat.v4.new_notebook(
        metadata={
            "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
            "language_info": {"name": "python"},
        }
    )
    nb.cells.append(nbformat.v4.new_code_cell(source))
    nbformat.write(nb, path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", default="paper_figures", help="Snakemake target (default: paper_figures)")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3, help="repetitions of the empty-notebook baseline")
    ap.add_argument("--baseline-log", type=Path, help="Snakemake log of a baseline build, for the stage table")
    ap.add_argument("--stages-only", type=Path, metavar="LOG", help="only print the stage table of this log")
    ap.add_argument("--compilations-only", type=Path, metavar="FOLDER", help="only print the compile report")
    ap.add_argument("--side-by-side", nargs=2, metavar=("COMMIT_A", "COMMIT_B"), help="build two commits at once")
    ap.add_argument("--forceall", action="store_true", help="with --side-by-side: then rebuild both at once")
    ap.add_argument("--workdir", type=Path, help="with --side-by-side: keep the clones here (default: a temp folder)")
    ap.add_argument("--budget-only", type=Path, metavar="WORKDIR", help="only the budgets of a side-by-side folder")
    args = ap.parse_args()
    if args.budget_only:
        budget_only(args.budget_only)
        return
    if args.compilations_only:
        print_compilations(read_compilations(args.compilations_only))
        return
    if args.side_by_side:
        if args.workdir:
            args.workdir.mkdir(parents=True, exist_ok=False)
            side_by_side(*args.side_by_side, args.workdir, args.forceall)
        else:
            with tempfile.TemporaryDirectory(prefix="sloshrom-sbs-") as tmp:
                side_by_side(*args.side_by_side, Path(tmp), args.forceall)
        return
    base_text = args.baseline_log.read_text() if args.baseline_log else None
    if args.stages_only:
        print_stages(args.stages_only.read_text(), base_text)
        return

    with tempfile.TemporaryDirectory(prefix="sloshrom-bench-") as tmp:
        repo = Path(tmp) / "sloshrom"
        shutil.copytree(ROOT, repo, ignore=IGNORE)
        events = Path(tmp) / "compilations"
        env = build_env(repo, events)
        smk = [sys.executable, "-m", "snakemake", f"-c{args.cores}", args.target]

        clean, _ = timed(smk, repo, env)
        build_log = _latest_log(repo)  # the clean build's (the no-op run writes a second, later log)
        processes = read_compilations(events)  # the clean build's (the no-op run compiles nothing)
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
    print()
    print_compilations(processes)


if __name__ == "__main__":
    main()
