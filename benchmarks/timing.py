"""Timing helper shared by the benchmarks (run as scripts from the repository root: ``python benchmarks/X.py``,
which puts this folder on sys.path)."""

from __future__ import annotations

import time


def best_of(f, n: int = 3):
    """(smallest wall time of ``n`` calls of ``f``, the last call's result): the minimum is the time least
    disturbed by other load on the machine."""
    t, out = [], None
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        t.append(time.perf_counter() - t0)
    return min(t), out
