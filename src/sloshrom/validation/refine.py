"""Refined folds and Neimark–Sacker points of the full model's periodic branch (5).

:meth:`~sloshrom.full.periodic_orbits.FullBranch.folds` fits a parabola through three continuation steps and
:meth:`~sloshrom.full.periodic_orbits.FullBranch.neimark_sacker` interpolates |μ| − 1 linearly between two,
so both carry the error of the step (≈ 1e-3 relative at ds_max = 0.05): too coarse for a comparison with
AUTO-07p at 1e-4. Here each is refined from its bracketing steps, on the same RK4 period map
(:func:`~sloshrom.full.periodic_orbits.period_map`):

* Neimark–Sacker: Brent's method on g = max |μ| − 1 over the complex multipliers, along the branch between
  the two steps (parametrized by the secant, :func:`orbit_on_secant`; in A alone, Newton may land on the
  other orbit where the branch is steep near a fold);
* fold: Newton (scipy's hybrid method, finite-difference Jacobian) on the 5 equations Φ(y; A) − y = 0,
  det(M − I) = 0 in (y, A) — a real multiplier μ = 1 — from the middle step of the turn.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq, root

from ..full.periodic_orbits import FullBranch, full_branch, period_map, periodic_orbit
from ..full.simulation import SolverOptions
from ..model.params import Params

__all__ = ["orbit_on_secant", "ns_orbits", "refined_ns", "refined_folds", "refined_bifurcations"]


def _complex_modulus(mu) -> float:
    c = mu[np.abs(mu.imag) > 1e-12]
    return float(np.max(np.abs(c))) if c.size else np.nan


def orbit_on_secant(p: Params, z0, z1, s: float, options: SolverOptions | None = None):
    """The orbit of the branch between two continuation steps z0, z1 = (y, A): the solution of Φ(y; A) − y = 0
    on the hyperplane through (1 − s)z0 + s z1 normal to z1 − z0 (Newton, scipy's hybrid method), so that s
    parametrizes the branch between the steps even where it is steep in A. Returns (y, A, multipliers)."""
    z0, z1 = np.asarray(z0, dtype=float), np.asarray(z1, dtype=float)
    d = z1 - z0
    zs = (1.0 - s) * z0 + s * z1

    def F(z):
        Phi, _ = period_map(p.replace(A=abs(float(z[4]))), z[:4], options)
        return np.concatenate([Phi - z[:4], [d @ (z - zs)]])

    sol = root(F, zs, method="hybr", options={"xtol": 1e-14})
    z = sol.x
    _, M = period_map(p.replace(A=abs(float(z[4]))), z[:4], options)
    mu = np.linalg.eigvals(M)
    return z[:4], float(z[4]), mu[np.argsort(-np.abs(mu), kind="stable")]


def ns_orbits(p: Params, b: FullBranch, options: SolverOptions | None = None, xtol: float = 1e-13) -> list:
    """The Neimark–Sacker orbits of branch ``b`` (continuation order), each (A, y, multipliers): Brent's method
    on the secant parameter s of :func:`orbit_on_secant` between the two steps where a complex pair crosses
    |μ| = 1. Where g = max|μ_complex| − 1 jumps instead of crossing 0 (the complex pair reaches the real
    axis between the steps), A is NaN."""
    c = np.array([_complex_modulus(m) for m in b.multipliers]) - 1.0
    out = []
    for i in range(len(c) - 1):
        if not (np.isfinite(c[i]) and np.isfinite(c[i + 1]) and c[i] * c[i + 1] < 0):
            continue
        z0, z1 = np.append(b.y[i], b.A[i]), np.append(b.y[i + 1], b.A[i + 1])

        def g(s):
            return _complex_modulus(orbit_on_secant(p, z0, z1, s, options)[2]) - 1.0

        s = brentq(g, 0.0, 1.0, xtol=xtol, rtol=4 * np.finfo(float).eps)
        h = 1e-9
        jump = abs(g(max(s - h, 0.0))) > 1e-6 and abs(g(min(s + h, 1.0))) > 1e-6
        y, A, mu = orbit_on_secant(p, z0, z1, s, options)
        out.append((np.nan if jump else A, y, mu))
    return out


def refined_ns(p: Params, b: FullBranch, options: SolverOptions | None = None) -> np.ndarray:
    """A of every Neimark–Sacker point of branch ``b`` (continuation order), from :func:`ns_orbits`."""
    return np.array([A for A, _, _ in ns_orbits(p, b, options)])


def refined_folds(p: Params, b: FullBranch, options: SolverOptions | None = None) -> np.ndarray:
    """A of every fold of branch ``b`` (where dA changes sign), by Newton on Φ(y; A) − y = 0, det(M − I) = 0."""
    d = np.diff(b.A)
    out = []
    for i in range(len(d) - 1):
        if d[i] * d[i + 1] >= 0:
            continue

        def F(z):
            Phi, M = period_map(p.replace(A=abs(float(z[4]))), z[:4], options)
            return np.concatenate([Phi - z[:4], [np.linalg.det(M - np.eye(4))]])

        sol = root(F, np.concatenate([b.y[i + 1], [b.A[i + 1]]]), method="hybr", options={"xtol": 1e-13})
        out.append(float(sol.x[4]) if sol.success else np.nan)
    return np.array(out)


def refined_bifurcations(p: Params, A_max: float, options: SolverOptions | None = None) -> dict:
    """The full model's folds and Neimark–Sacker points at damping p.lam for 0 < A ≤ A_max: the branch of
    :func:`~sloshrom.full.periodic_orbits.full_branch` (``interpolated``: its own ``folds()`` and
    ``neimark_sacker()``) and the refined values (``folds``, ``ns``), each sorted."""
    b = full_branch(p, A_max, options)

    def keep(a):
        a = np.asarray(a, dtype=float)
        return np.sort(a[(a > 0) & (a <= A_max)])

    return {"folds": keep(refined_folds(p, b, options)), "ns": keep(refined_ns(p, b, options)),
            "interpolated_folds": keep(b.folds()), "interpolated_ns": keep(b.neimark_sacker()), "branch": b}
