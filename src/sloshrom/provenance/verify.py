"""Verify built outputs against their provenance manifest by rebuilding them.

``python -m sloshrom.provenance.verify`` (from the repository root):

1. checks that each file listed in ``paper_figures/MANIFEST.json`` is on disk with
   the recorded sha256 (a file edited after the build is reported);
2. reports which config sections changed since the build, and the outputs they
   touch (and no others);
3. copies the repository's tracked files into a temporary directory and runs the
   workflow there (``snakemake -c N <manifest>`` with the config files the
   manifest records);
4. compares each rebuilt output with the one on disk: *identical* (same bytes);
   *numerically equal* (CSV files whose numbers agree within ``--rtol``, for
   platforms whose floating point differs); or *differs*, naming the file, and
   for CSV files the column, row and largest deviation.

The exit status is 1 if anything *differs* (or is missing), else 0.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from .manifest import load_manifest, section_hash, sha256_file

__all__ = ["Verdict", "compare_files", "compare_csv", "config_changes", "copy_sources", "load_config", "merge_config", "verify", "main",
           "DEFAULT_RTOL"]

#: Relative tolerance for "numerically equal" CSV values: a few hundred ulps of
#: double precision, enough for a different libm/BLAS on smooth quantities;
#: long chaotic time histories may legitimately exceed it on another platform.
DEFAULT_RTOL = 1e-10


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
        return False, f"header line {i + 1} differs: {ha[i] if i < len(ha) else None!r} vs {hb[i] if i < len(hb) else None!r}"
    da, db = pd.read_csv(a, comment="#"), pd.read_csv(b, comment="#")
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
    """Verdict for one output: identical bytes, numerically equal CSV, differs, or missing."""
    if not rebuilt.exists():
        return Verdict(path, "missing", "not produced by the rebuild")
    if sha256_file(original) == sha256_file(rebuilt):
        return Verdict(path, "identical")
    if original.suffix == ".csv":
        ok, text = compare_csv(original, rebuilt, rtol)
        return Verdict(path, "numerically equal" if ok else "differs", text)
    return Verdict(path, "differs", "bytes differ")


def config_changes(manifest: dict, config: dict) -> dict[str, list[str]]:
    """Config sections whose values changed since the build → the outputs they touch."""
    touched: dict[str, list[str]] = {}
    for path, rec in manifest["files"].items():
        for sec, h in rec["config_sections"].items():
            if sec not in config or section_hash(config[sec]) != h:
                touched.setdefault(sec, []).append(path)
    return touched


def merge_config(base: dict, overlay: dict) -> dict:
    """Merge ``overlay`` into ``base`` recursively, as Snakemake merges several ``--configfile``s."""
    out = dict(base)
    for key, value in overlay.items():
        out[key] = merge_config(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


def load_config(repo, config_files) -> dict:
    """The workflow's config from ``config_files`` (relative to ``repo``), later files overriding earlier ones."""
    config: dict = {}
    for f in config_files:
        with open(Path(repo) / f) as fh:
            config = merge_config(config, yaml.safe_load(fh) or {})
    return config


def copy_sources(repo: Path, dest: Path, exclude=()) -> None:
    """Copy the sources of ``repo`` into ``dest``: the files git tracks (working-tree content).

    Outside a git checkout (an exported tree) every file but the environment, caches and the
    build outputs named in ``exclude`` (the manifest's files) is copied, so that Snakemake
    cannot take a stale output for up to date.
    """
    exclude = {str(Path(e)) for e in exclude}
    try:
        files = subprocess.run(["git", "-C", str(repo), "ls-files", "-z"], capture_output=True, check=True
                               ).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):
        skip = {".git", ".venv", "venv", ".snakemake", "results", "__pycache__"}
        files = [str(p.relative_to(repo)) for p in repo.rglob("*")
                 if p.is_file() and not (set(p.relative_to(repo).parts) & skip)]
    for f in filter(None, files):
        src = repo / f
        if src.is_file() and f not in exclude:
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f)


def verify(repo=".", manifest="paper_figures/MANIFEST.json", rebuilt=None, cores: int = 2,
           rtol: float = DEFAULT_RTOL, keep: bool = False, out=sys.stdout) -> int:
    """Run the verification; print one line per output; return the exit status (0 = all verified)."""
    repo = Path(repo).resolve()
    mpath = repo / manifest
    m = load_manifest(mpath)
    config_files = m.get("config_files", ["config.yaml"])
    status = 0

    print(f"manifest: {manifest} (sloshrom {m['software']['version']}, commit {m['software']['commit']}"
          f"{' dirty' if m['software']['dirty'] else ''})", file=out)
    for path, rec in m["files"].items():
        f = repo / path
        if not f.exists():
            print(f"missing on disk      {path}", file=out)
            status = 1
        elif sha256_file(f) != rec["sha256"]:
            print(f"changed since build  {path}  (sha256 differs from the manifest)", file=out)
            status = 1

    touched = config_changes(m, load_config(repo, config_files))
    if touched:
        for sec, paths in sorted(touched.items()):
            print(f"config section {sec!r} changed since the build; it touches: {', '.join(sorted(paths))}", file=out)
    else:
        print("config: unchanged since the build", file=out)

    tmp = None
    if rebuilt is None:
        tmp = Path(tempfile.mkdtemp(prefix="sloshrom-verify-"))
        copy_sources(repo, tmp, exclude=[*m["files"], manifest])
        cmd = [sys.executable, "-m", "snakemake", "-c", str(cores), "--configfile", *config_files, "--", manifest]
        print(f"rebuilding in {tmp}: {' '.join(cmd[2:])}", file=out, flush=True)
        r = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stderr[-4000:], file=out)
            print("rebuild failed", file=out)
            return 1
        rebuilt = tmp
    rebuilt = Path(rebuilt)

    counts: dict[str, int] = {}
    for path in m["files"]:
        v = compare_files(path, repo / path, rebuilt / path, rtol)
        counts[v.status] = counts.get(v.status, 0) + 1
        print(str(v), file=out)
        if v.status in ("differs", "missing"):
            status = 1
    print("summary: " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items())), file=out)
    if tmp is not None and not keep:
        shutil.rmtree(tmp, ignore_errors=True)
    return status


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sloshrom.provenance.verify", description=__doc__.split("\n\n")[0])
    ap.add_argument("--repo", default=".", help="repository root (default: .)")
    ap.add_argument("--manifest", default="paper_figures/MANIFEST.json", help="manifest path relative to --repo")
    ap.add_argument("--rebuilt", default=None, help="compare with an existing rebuild in this directory instead")
    ap.add_argument("--cores", type=int, default=2, help="cores for the rebuild (default: 2)")
    ap.add_argument("--rtol", type=float, default=DEFAULT_RTOL, help=f"CSV relative tolerance (default {DEFAULT_RTOL})")
    ap.add_argument("--keep", action="store_true", help="keep the temporary rebuild directory")
    a = ap.parse_args(argv)
    return verify(a.repo, a.manifest, a.rebuilt, a.cores, a.rtol, a.keep)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
