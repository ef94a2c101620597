"""Verify built outputs against their provenance manifest by rebuilding them.

``python -m sloshrom.provenance.verify`` (from the repository root; ``sloshrom verify`` does the same):

1. checks that each file listed in ``paper_figures/MANIFEST.json`` is on disk with
   the recorded sha256 (a file edited after the build, or one an interrupted build
   deleted, is reported);
2. repeats the build's config merge (``config.yaml``, then each ``--configfile``
   overlay, then ``--config`` values, as the manifest records them,
   :func:`sloshrom.provenance.manifest.config_record`) from the files on disk, or from
   the recorded content where an overlay is no longer on disk, with the workflow's
   loader (:mod:`sloshrom.pipeline.config`: strict about duplicate keys, validated,
   each error naming its file), and reports which config sections changed since the
   build and the outputs they touch;
3. copies the repository's tracked files into a temporary directory, writes there the
   overlays it does not track, and runs the workflow there (``snakemake -c N`` with the
   same overlays), streaming Snakemake's progress to the console;
4. compares each rebuilt output with the one on disk: *identical* (same bytes);
   *numerically equal* (CSV files whose numbers agree within ``--rtol``, for
   platforms whose floating point differs); *differs*, naming the file, and for CSV
   files the column, row and largest deviation; or *missing*;
5. reports *stray* files: files under ``paper_figures/`` or ``results/`` that the
   manifest does not list, git does not track, and no rule of the workflow makes
   (``snakemake --list-untracked`` in the temporary copy), e.g. an output of a renamed
   figure or of an old config.

Exit status: 0 when every output is verified (identical or numerically equal) and nothing
above is reported; 1 when anything differs, is missing, changed or stray, or the rebuild
fails; 2 when verification cannot start (no readable manifest, a config file gone);
130 when interrupted. The temporary directory is removed in every case (unless ``--keep``),
and the checkout itself is never written to.
"""

from __future__ import annotations

import argparse
import hashlib
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..pipeline.config import ConfigError, load_schema, merge_layers, parse_config, resolve_config
from .manifest import ManifestError, load_manifest, section_hash, sha256_file

__all__ = [
    "Verdict",
    "VerifyError",
    "compare_files",
    "compare_csv",
    "config_changes",
    "copy_sources",
    "current_config",
    "stray_files",
    "rebuild_config_args",
    "run_streaming",
    "output_dirs",
    "verify",
    "main",
    "DEFAULT_RTOL",
    "OUTPUT_DIRS",
    "SCHEMA",
]

#: Relative tolerance for "numerically equal" CSV values: a few hundred ulps of
#: double precision, enough for a different libm/BLAS on smooth quantities;
#: long chaotic time histories may legitimately exceed it on another platform.
DEFAULT_RTOL = 1e-10

#: the workflow's config schema, relative to the checkout (the rebuild's config is validated against it)
SCHEMA = "workflow/schemas/config.schema.yaml"

#: the folders the workflow writes its outputs to (with the top folder of every file the manifest lists);
#: a file there that nothing makes is stray
OUTPUT_DIRS = ("paper_figures", "results")


class VerifyError(Exception):
    """Verification cannot start or continue; the message says why and what to do (exit status 2)."""


@dataclass(frozen=True)
class Verdict:
    path: str
    status: str  # "identical", "numerically equal", "differs", "missing"
    detail: str = ""

    def __str__(self) -> str:
        return f"{self.status:<18} {self.path}" + (f"  ({self.detail})" if self.detail else "")


def compare_csv(a, b, rtol: float = DEFAULT_RTOL) -> tuple[bool, str]:
    """Compare two CSV files value by value: (equal within rtol, description of the largest deviation).

    Leading ``#`` lines (the figure CSVs' description header, :func:`sloshrom.figures.plotting.save_figure`)
    must agree exactly; the data rows are compared column by column, numbers within ``rtol``.
    """
    ha = [line for line in Path(a).read_text().splitlines() if line.startswith("#")]
    hb = [line for line in Path(b).read_text().splitlines() if line.startswith("#")]
    if ha != hb:
        i = next((i for i, (x, y) in enumerate(zip(ha, hb)) if x != y), min(len(ha), len(hb)))
        x, y = (h[i] if i < len(h) else None for h in (ha, hb))
        return False, f"header line {i + 1} differs: {x!r} vs {y!r}"
    try:
        da, db = pd.read_csv(a, comment="#"), pd.read_csv(b, comment="#")
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        return False, f"not readable as CSV: {exc}".splitlines()[0]
    if list(da.columns) != list(db.columns):
        return False, f"columns differ: {list(da.columns)} vs {list(db.columns)}"
    if da.shape != db.shape:
        return False, f"shape differs: {da.shape} vs {db.shape}"
    worst = (0.0, None, None, None, None)
    for col in da.columns:
        x, y = da[col], db[col]
        if pd.api.types.is_numeric_dtype(x) and pd.api.types.is_numeric_dtype(y):
            x, y = x.to_numpy(float), y.to_numpy(float)
            nan_mismatch = np.isnan(x) != np.isnan(y)
            if nan_mismatch.any():
                i = int(np.flatnonzero(nan_mismatch)[0])
                return False, f"column {col!r}, row {i}: {x[i]!r} vs {y[i]!r}"
            scale = np.maximum(np.maximum(np.abs(x), np.abs(y)), np.finfo(float).tiny)
            dev = np.where(np.isnan(x), 0.0, np.abs(x - y) / scale)
            i = int(np.argmax(dev)) if dev.size else 0
            if dev.size and dev[i] > worst[0]:
                worst = (float(dev[i]), col, i, x[i], y[i])
        else:
            neq = (x.astype(str) != y.astype(str)).to_numpy()
            if neq.any():
                i = int(np.flatnonzero(neq)[0])
                return False, f"column {col!r}, row {i}: {x.iloc[i]!r} vs {y.iloc[i]!r}"
    dev, col, i, xv, yv = worst
    if col is None:
        return True, "all values equal"
    text = f"largest relative deviation {dev:.3g} in column {col!r}, row {i}: {xv!r} vs {yv!r}"
    return dev <= rtol, text


def compare_files(path: str, original: Path, rebuilt: Path, rtol: float = DEFAULT_RTOL) -> Verdict:
    """Verdict for one output: identical bytes, numerically equal CSV, differs, or missing (on disk or
    in the rebuild)."""
    if not original.is_file():
        return Verdict(
            path,
            "missing",
            "not on disk; the rebuild made it" if rebuilt.is_file() else "neither on disk nor made by the rebuild",
        )
    if not rebuilt.is_file():
        return Verdict(path, "missing", "not produced by the rebuild")
    if sha256_file(original) == sha256_file(rebuilt):
        return Verdict(path, "identical")
    if original.suffix == ".csv":
        ok, text = compare_csv(original, rebuilt, rtol)
        return Verdict(path, "numerically equal" if ok else "differs", text)
    return Verdict(path, "differs", "bytes differ")


def config_changes(manifest: dict, config: dict) -> dict[str, list[str]]:
    """Config sections whose values changed since the build → the outputs they touch.

    A section that is gone, or whose values cannot be hashed (NaN, inf), counts as changed.
    """
    touched: dict[str, list[str]] = {}
    for path, rec in manifest["files"].items():
        for sec, h in rec["config_sections"].items():
            try:
                same = sec in config and section_hash(config[sec]) == h
            except (TypeError, ValueError):  # NaN/inf or a value JSON cannot hold: not the built value
                same = False
            if not same:
                touched.setdefault(sec, []).append(path)
    return touched


def _source_text(repo: Path, rec: dict) -> tuple[str | None, str]:
    """Text of one recorded config source as it is now, and a note on where it came from.

    On disk if the file is there; else the content the manifest recorded (overlays given on the
    command line); else :class:`VerifyError`.
    """
    if rec["path"] is None:  # --config values
        return rec["content"], ""
    f = repo / rec["path"]
    if f.is_file():
        data = f.read_bytes()
        changed = hashlib.sha256(data).hexdigest() != rec["sha256"]
        return data.decode(), " (changed since the build)" if changed else ""
    if "content" in rec:
        return rec["content"], " (not on disk: its content recorded in the manifest is used)"
    raise VerifyError(
        f"config file {rec['path']} of the build is not on disk and the manifest does not hold "
        f"its content; restore it (git restore {rec['path']}) and rerun verify"
    )


def current_config(repo, records) -> tuple[dict, list[str], list[str | None]]:
    """Repeat the build's merge (the manifest's ``config_files``, in order) with today's files, read, merged
    and, where ``repo`` holds the workflow's schema, validated as the workflow does it
    (:mod:`sloshrom.pipeline.config`: a duplicate key, or a bad value, is a :class:`VerifyError` naming the
    file it came from): the merged config, one line per source (role, path, sections set, whether it
    changed), and each source's text (None for a discarded one)."""
    repo = Path(repo)
    layers, lines, texts = [], [], []
    try:
        for rec in records:
            if rec.get("replaced"):
                lines.append(f"config source {rec['path']} ({rec['role']}): discarded (--replace-workflow-config)")
                texts.append(None)
                continue
            text, note = _source_text(repo, rec)
            texts.append(text)
            label, name = (
                (rec["path"], f"config file {rec['path']}")
                if rec["path"] is not None
                else ("--config", "--config values")
            )
            layers.append((label, parse_config(text, name)))
            lines.append(
                f"config source {name.removeprefix('config file ')} ({rec['role']}; "
                f"sets {', '.join(rec['sections']) or 'nothing'}){note}"
            )
        config, sources = merge_layers(layers)
        if (repo / SCHEMA).is_file():
            resolve_config(config, load_schema(repo / SCHEMA), sources=sources)
    except ConfigError as exc:
        raise VerifyError("\n".join(exc.lines)) from None
    return config, lines, texts


def copy_sources(repo: Path, dest: Path, exclude=()) -> None:
    """Copy the sources of ``repo`` into ``dest``: the files git tracks (working-tree content).

    Outside a git checkout (an exported tree) every file but the environment, caches and the
    build outputs named in ``exclude`` (the manifest's files) is copied, so that Snakemake
    cannot take a stale output for up to date.
    """
    exclude = {str(Path(e)) for e in exclude}
    files = _tracked(repo)
    if files is None:
        skip = {".git", ".venv", "venv", ".snakemake", "results", "__pycache__"}
        files = [
            str(p.relative_to(repo))
            for p in repo.rglob("*")
            if p.is_file() and not (set(p.relative_to(repo).parts) & skip)
        ]
    for f in files:
        src = repo / f
        if src.is_file() and f not in exclude:
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f)


def _tracked(repo: Path) -> list[str] | None:
    """The files git tracks in ``repo`` (relative paths), or None outside a git checkout."""
    try:
        out = subprocess.run(["git", "-C", str(repo), "ls-files", "-z"], capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return [f for f in out.decode().split("\0") if f]


def rebuild_config_args(records, texts, dest: Path) -> list[str]:
    """Snakemake arguments repeating the build's merge in the copy ``dest``: ``--configfile`` with every
    command-line overlay in order (one ``dest`` lacks, being untracked or outside the checkout, is written
    into ``dest/.sloshrom-verify/`` with its ``texts`` entry, from the disk or the manifest), the
    ``--config`` values as a last overlay, and ``--replace-workflow-config`` if the build discarded
    config.yaml."""
    args, files = [], []
    own = dest / ".sloshrom-verify"
    for i, (rec, text) in enumerate(zip(records, texts)):
        if rec["role"] == "configfile":
            if rec.get("replaced"):
                args.append("--replace-workflow-config")
            continue
        target = dest / rec["path"] if rec["path"] is not None and not Path(rec["path"]).is_absolute() else None
        if target is None or not target.is_file():
            own.mkdir(exist_ok=True)
            name = Path(rec["path"]).name if rec["path"] is not None else "config-values.yaml"
            target = own / f"{i:02d}-{name}"
            target.write_text(text)
        files.append(str(target.relative_to(dest)))
    return args + (["--configfile", *files] if files else [])


def run_streaming(cmd, cwd, out, prefix: str = "  | ") -> int:
    """Run ``cmd`` in ``cwd``, copying its output (stdout and stderr) line by line to ``out`` as it comes,
    each line after ``prefix``; its exit status. Interrupted (Ctrl-C), the child is stopped before this
    returns, so that the caller can remove its directory."""
    proc = subprocess.Popen(
        cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace", bufsize=1
    )
    try:
        for line in proc.stdout:
            print(prefix + line.rstrip("\n"), file=out, flush=True)
        return proc.wait()
    finally:
        if proc.poll() is None:  # interrupted: stop snakemake (it cancels its jobs) before the caller cleans up
            proc.terminate()
            try:
                proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        proc.stdout.close()


def output_dirs(listed) -> list[str]:
    """The folders searched for stray files: OUTPUT_DIRS and the top folder of each file in ``listed``."""
    tops = {Path(p).parts[0] for p in listed if len(Path(p).parts) > 1}
    return sorted(set(OUTPUT_DIRS) | tops)


def _candidates(repo: Path, listed) -> list[str]:
    """Files under :func:`output_dirs` of ``repo`` that the manifest does not list and git does not track
    (hidden files and folders, caches, are skipped as Snakemake's --list-untracked skips them)."""
    tracked = set(_tracked(repo) or ())
    found = []
    for d in output_dirs(listed):
        for p in sorted((repo / d).rglob("*")) if (repo / d).is_dir() else ():
            rel = p.relative_to(repo)
            if (
                p.is_file()
                and not any(part.startswith(".") for part in rel.parts)
                and str(rel) not in listed
                and str(rel) not in tracked
            ):
                found.append(str(rel))
    return found


def stray_files(repo, listed, workdir, config_args) -> list[str]:
    """Stray files of ``repo``: under OUTPUT_DIRS, not in ``listed`` (the manifest), not tracked, and made
    by no rule of the workflow. Judged by ``snakemake --list-untracked`` in ``workdir``, a copy of the
    sources (an empty stand-in is created there for each candidate and removed after), so that nothing
    runs in the checkout itself."""
    repo, workdir = Path(repo), Path(workdir)
    candidates = _candidates(repo, set(listed))
    if not candidates:
        return []
    made = []
    try:
        for c in candidates:
            if not (workdir / c).exists():
                (workdir / c).parent.mkdir(parents=True, exist_ok=True)
                (workdir / c).touch()
                made.append(workdir / c)
        r = subprocess.run(
            [sys.executable, "-m", "snakemake", "--list-untracked", *config_args],
            cwd=workdir,
            capture_output=True,
            text=True,
        )
        if r.returncode != 0:
            raise VerifyError(
                "cannot look for stray outputs: snakemake --list-untracked failed:\n"
                + "\n".join(r.stderr.strip().splitlines()[-15:])
            )
        untracked = set(r.stdout.split("\n"))
    finally:
        for f in made:
            f.unlink(missing_ok=True)
    return [c for c in candidates if c in untracked]


def verify(
    repo=".",
    manifest="paper_figures/MANIFEST.json",
    rebuilt=None,
    cores: int = 2,
    rtol: float = DEFAULT_RTOL,
    keep: bool = False,
    out=sys.stdout,
) -> int:
    """Run the verification; print one line per finding and a last verdict line; return the exit status
    (0 = all verified, 1 = something reported, 2 = cannot verify; see the module docstring)."""
    repo = Path(repo).resolve()
    # the manifest names the checkout's files relative to it, and verify reads and writes inside it only
    if not (repo / manifest).resolve().is_relative_to(repo):
        raise VerifyError(
            f"--manifest {manifest} is outside the checkout {repo}: it must be a path inside --repo, relative "
            "to it (verify reads and writes in the checkout only)"
        )
    try:
        m = load_manifest(repo / manifest)
    except ManifestError as exc:
        raise VerifyError(str(exc)) from None
    records = m.get("config_files") or []
    problems: list[str] = []  # the findings, for the last line
    todo: list[str] = []  # what to do about them
    overlays = [r["path"] for r in records if r["role"] == "--configfile"]
    build = "snakemake -c2" + (f" --configfile {' '.join(overlays)}" if overlays else "")

    sw = m["software"]
    print(
        f"manifest: {manifest} (sloshrom {sw['version']}, commit {sw['commit']}"
        f"{' dirty' if sw['dirty'] else ''}; {len(m['files'])} outputs)",
        file=out,
    )

    # 1. the outputs on disk against their recorded hashes
    gone = changed = 0
    for path, rec in m["files"].items():
        f = repo / path
        if not f.is_file():
            print(f"missing on disk      {path}", file=out)
            gone += 1
        elif sha256_file(f) != rec["sha256"]:
            print(f"changed since build  {path}  (sha256 differs from the manifest)", file=out)
            changed += 1
    if gone:
        problems.append(f"{gone} missing on disk")
        todo.append(
            f"missing outputs (what an interrupted build leaves): snakemake --unlock (only if a run "
            f"was killed), then {build} --rerun-incomplete"
        )
    if changed:
        problems.append(f"{changed} changed since the build")
        todo.append(
            f"outputs edited after the build: restore them, or rebuild them with {build} --forcerun <their rule>"
        )

    # 2. the config: the build's merge repeated with today's files
    config, lines, texts = current_config(repo, records)
    for line in lines:
        print(line, file=out)
    touched = config_changes(m, config)
    if touched:
        sources = {
            sec: [r["path"] or "--config" for r in records if sec in r["sections"] and not r.get("replaced")]
            for sec in touched
        }
        for sec, paths in sorted(touched.items()):
            where = f" (set in {', '.join(sources[sec])})" if sources[sec] else " (in no config file now)"
            print(
                f"config section {sec!r} changed since the build{where}; it touches: {', '.join(sorted(paths))}",
                file=out,
            )
        problems.append(f"config section(s) {', '.join(sorted(touched))} changed since the build")
        todo.append(f"changed config: {build} rebuilds what the changed sections touch; or restore the config")
    else:
        print("config: unchanged since the build", file=out)

    # 3.-5. rebuild, compare, strays; the temporary directory goes in every case
    tmp = Path(tempfile.mkdtemp(prefix="sloshrom-verify-"))
    try:
        src = tmp / "checkout"
        src.mkdir()
        copy_sources(repo, src, exclude=[*m["files"], manifest])
        config_args = rebuild_config_args(records, texts, src)
        if rebuilt is None:
            cmd = [sys.executable, "-m", "snakemake", "-c", str(cores), *config_args, "--", manifest]
            print(f"rebuilding in {src}: snakemake {' '.join(cmd[3:])}", file=out, flush=True)
            rc = run_streaming(cmd, src, out)
            if rc != 0:
                print(
                    f"rebuild failed: snakemake exit status {rc} (its output above; "
                    "--keep keeps the temporary checkout)",
                    file=out,
                )
                for line in todo:
                    print(f"to do: {line}", file=out)
                print(f"verify: FAILED ({'; '.join([*problems, 'the rebuild failed'])})", file=out)
                return 1
            rebuilt_dir = src
        else:
            rebuilt_dir = Path(rebuilt).resolve()

        counts: dict[str, int] = {}
        unmade = 0
        for path in m["files"]:
            v = compare_files(path, repo / path, rebuilt_dir / path, rtol)
            counts[v.status] = counts.get(v.status, 0) + 1
            unmade += v.status == "missing" and not (rebuilt_dir / path).is_file()
            print(str(v), file=out)
        if counts.get("differs"):
            problems.append(f"{counts['differs']} differ from the rebuild")
        if unmade:
            problems.append(f"{unmade} not produced by the rebuild")
        print("summary: " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items())), file=out)

        strays = stray_files(repo, [*m["files"], manifest], src, config_args)
        for s in strays:
            print(
                f"stray                {s}  (not in the manifest, not tracked, made by no rule of the workflow)",
                file=out,
            )
        dirs = "/, ".join(output_dirs([*m["files"], manifest])) + "/"
        if strays:
            problems.append(f"{len(strays)} stray file(s) under {dirs}")
            todo.append("stray files: remove them (no rule of the workflow makes them, so nothing rebuilds them)")
        else:
            print(f"stray files: none under {dirs}", file=out)
    finally:
        if keep:
            print(f"kept the temporary checkout: {tmp}", file=out)
        else:
            shutil.rmtree(tmp, ignore_errors=True)

    if problems:
        for line in todo:
            print(f"to do: {line}", file=out)
        print(f"verify: FAILED ({'; '.join(problems)})", file=out)
        return 1
    print(
        f"verify: OK (all {len(m['files'])} outputs verified against the rebuild; config unchanged; no stray files)",
        file=out,
    )
    return 0


def published(repo, docs=None, all_stages: bool = False) -> int:
    """``--published``: the published copy ``docs`` (default ``repo/docs``) against the build in ``repo``
    (:func:`sloshrom.provenance.publish.check_published`), with no rebuild: 0 if docs/ is exactly what the
    build publishes and its manifest is from a clean build of this checkout's sources (HEAD's, all but
    docs/), 1 naming each stale, missing or extra file or the breach. What is not checked is printed as a
    note: a page of an optional stage not built here (with ``all_stages`` a failure), the git rule outside
    a git checkout."""
    from .publish import check_published

    notes: list[str] = []
    problems = check_published(repo, docs, notes, all_stages=all_stages)
    for line in problems:
        print(f"  {line}")
    for line in notes:
        print(f"  note: {line}")
    where = docs or f"{repo}/docs"
    unbuilt = sum(n.startswith("not built here") for n in notes)
    unchecked = f"; {unbuilt} page{'s' if unbuilt != 1 else ''} of an optional stage not built here, not checked"
    print(
        f"verify: {'FAILED' if problems else 'OK'} (published copy {where}: "
        f"{len(problems) or 'no'} difference{'s' if len(problems) != 1 else ''} from the build"
        f"{unchecked if unbuilt else ''})"
    )
    return 1 if problems else 0


def main(argv=None, prog: str = "python -m sloshrom.provenance.verify") -> int:
    """``python -m sloshrom.provenance.verify [options]``: :func:`verify`, its exit status; a reason and
    status 2 instead of a traceback when it cannot verify, 130 when interrupted. ``--published [DIR]``:
    :func:`published` instead (the published copy against this checkout's build)."""
    ap = argparse.ArgumentParser(
        prog=prog,
        description=__doc__.split("\n\n")[0],
        epilog="exit status: 0 verified, 1 something reported, 2 cannot verify, 130 interrupted",
    )
    ap.add_argument("--repo", default=".", help="repository root (default: .)")
    ap.add_argument("--manifest", default="paper_figures/MANIFEST.json", help="manifest path relative to --repo")
    ap.add_argument("--rebuilt", default=None, help="compare with an existing rebuild in this directory instead")
    ap.add_argument("--cores", type=int, default=2, help="cores for the rebuild (default: 2)")
    ap.add_argument("--rtol", type=float, default=DEFAULT_RTOL, help=f"CSV relative tolerance (default {DEFAULT_RTOL})")
    ap.add_argument("--keep", action="store_true", help="keep the temporary rebuild directory")
    ap.add_argument(
        "--published",
        nargs="?",
        const="",
        default=None,
        metavar="DIR",
        help="instead: check the published copy DIR (default: REPO/docs) against the build in "
        "--repo, without rebuilding (CI runs it after a build from scratch)",
    )
    ap.add_argument(
        "--all-stages",
        action="store_true",
        help="with --published: a page of an optional stage (docs/AUTO07P.md, `snakemake -c2 validation`) "
        "not built here fails the check instead of being noted (CI builds every stage first)",
    )
    a = ap.parse_args(argv)
    if a.all_stages and a.published is None:
        ap.error("--all-stages goes with --published")
    if a.published is not None:
        return published(a.repo, a.published or None, all_stages=a.all_stages)
    try:
        return verify(a.repo, a.manifest, a.rebuilt, a.cores, a.rtol, a.keep)
    except VerifyError as exc:
        for line in str(exc).splitlines():
            print(f"verify: cannot verify: {line}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("verify: interrupted; the temporary checkout was removed, the checkout is untouched", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
