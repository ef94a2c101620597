"""Run the whole derivation once and cache the result.

The derivation (:func:`derive_all`) takes some tens of seconds of sympy; its
result, a dict of sympy objects, is pickled under a key made of the SHA-256 of
the source of every derivation module, the sympy version and the Python
version, so that any change of the algebra invalidates it. The cache lives in
``$SLOSHROM_DERIVATION_CACHE`` if set, else ``results/.derivation_cache`` in a
source checkout (never committed), else the system temporary directory.

The workflow computes it in one job (rule ``derivation``, ``python -m sloshrom.derivation
--output PATH``: :func:`main`), before the two jobs that read it (ERRATA.md and the errata
comparison figure), which would otherwise both compute it at once in a fresh checkout. The key is
computed without importing sympy, so that the Snakefile can name the file.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib.metadata
import os
import pickle
import sys
import tempfile
import time
from pathlib import Path

__all__ = [
    "derive_all",
    "cached_derivation",
    "cache_dir",
    "cache_key",
    "cache_path",
    "sympy_version",
    "DERIVATION_MODULES",
    "main",
]

#: the modules whose code makes the derivation, in the order they run
DERIVATION_MODULES = (
    "symbols",
    "algebra",
    "equations",
    "averaging",
    "periodic",
    "stability",
    "hopf",
    "multiple_scales",
    "slow_invariant_manifold",
    "cache",
)

_HERE = Path(__file__).resolve().parent
_MEMO: dict = {}


def derive_all() -> dict:
    """Run every derivation step, from the energies (1)–(3) to the SMR thresholds (45)."""
    from . import averaging
    from . import equations
    from . import hopf
    from . import multiple_scales
    from . import periodic
    from . import slow_invariant_manifold
    from . import stability

    D: dict = {}
    for mod in (equations, averaging, periodic, stability, hopf, multiple_scales, slow_invariant_manifold):
        mod.derive(D)
    return D


def sympy_version() -> str:
    """The installed sympy's version (from its package metadata: sympy is not imported)."""
    return importlib.metadata.version("sympy")


def cache_key() -> str:
    """Hash of the derivation sources, sympy and Python versions."""
    h = hashlib.sha256()
    for name in DERIVATION_MODULES:
        h.update((_HERE / f"{name}.py").read_bytes())
    h.update(sympy_version().encode())
    h.update(sys.version.split()[0].encode())
    return h.hexdigest()[:20]


def cache_dir() -> Path:
    """Where the pickled derivation is kept (see module docstring)."""
    env = os.environ.get("SLOSHROM_DERIVATION_CACHE")
    if env:
        return Path(env)
    root = _HERE.parents[2]
    if (root / "pyproject.toml").exists() and (root / "src" / "sloshrom").is_dir():
        return root / "results" / ".derivation_cache"
    return Path(tempfile.gettempdir()) / "sloshrom-derivation-cache"


def cache_path() -> Path:
    """The file of the pickled derivation of these sources: ``<cache_dir()>/derivation-<cache_key()>.pickle``."""
    return cache_dir() / f"derivation-{cache_key()}.pickle"


def cached_derivation(use_cache: bool = True, verbose: bool = False) -> dict:
    """The derivation dict, from memory, from the on-disk cache, or computed (and then stored)."""
    key = cache_key()
    if use_cache and key in _MEMO:
        return _MEMO[key]
    path = cache_path()
    if use_cache and path.exists():
        try:
            with path.open("rb") as fh:
                D = pickle.load(fh)
            _MEMO[key] = D
            return D
        except Exception:  # a corrupt or foreign cache file is recomputed, never trusted
            pass
    t0 = time.perf_counter()
    D = derive_all()
    if verbose:
        print(f"derivation computed in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    if use_cache:
        _store(D, path)
    _MEMO[key] = D
    return D


def _store(D: dict, path: Path) -> None:
    """Pickle the derivation ``D`` to ``path`` atomically (a temporary file beside it, then renamed)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    with tmp.open("wb") as fh:
        pickle.dump(D, fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(tmp, path)


def main(argv=None) -> int:
    """``python -m sloshrom.derivation --output PATH``: compute the derivation (or find it cached,
    :func:`cached_derivation`) and store it at PATH too, the file the workflow's rule ``derivation`` promises.
    PATH must be named as :func:`cache_path` names it (``derivation-<cache_key()>.pickle``), so that a rule
    naming another key (other sources) fails here instead of leaving a file of these sources under a wrong
    name; its folder may differ from :func:`cache_dir` (``$SLOSHROM_DERIVATION_CACHE`` set), and the jobs
    then find the derivation in theirs."""
    ap = argparse.ArgumentParser(
        prog="python -m sloshrom.derivation",
        description="Compute the sympy derivation (or find it cached) and store it at PATH.",
    )
    ap.add_argument("--output", required=True, help="where the rule expects the pickled derivation")
    a = ap.parse_args(argv)
    out, want = Path(a.output), cache_path()
    if out.name != want.name:
        print(
            f"error: the derivation of these sources is {want.name} (key of the sources, sympy and Python), "
            f"not {out.name}: the rule was planned for other sources; run Snakemake again",
            file=sys.stderr,
        )
        return 2
    D = cached_derivation(verbose=True)
    if out.resolve() != want.resolve():
        _store(D, out)
    print(out)
    return 0
