"""Pseudo-arclength continuation of a curve G(u) = 0, G: Rⁿ → Rⁿ⁻¹: the one engine of the library.

Keller's method (H. B. Keller, *Numerical solution of bifurcation and nonlinear eigenvalue problems*, 1977;
E. L. Allgower & K. Georg, *Numerical Continuation Methods*, 1990), laid out as BifurcationKit.jl's
``continuation``: one engine, and each curve a *problem* that brings its residual. It serves the fold and Hopf
curves of the averaged system (11) in (λ, A) (:mod:`sloshrom.averaged.continuation`) and the fold and
Neimark–Sacker curves and the periodic branch in A of the full model (5) (:mod:`sloshrom.full`).

A problem has ``G(u)`` (n − 1 equations), ``DG(u)`` ((n − 1) × n), ``refresh(u)``, which renews at an accepted
point the data the defining system is bordered or normalised with, and the attribute ``border`` holding those
data (the engine saves and restores it; ``refresh`` must rebind it, not change it in place). From a point u on
the curve with unit tangent t (DG(u) t = 0) and step h:

* predictor: the Euler step u_p = u + h t;
* corrector: Newton's method on H(v) = (G(v), tᵀ(v − u_p)) = 0, either until its step is small
  (‖Δv‖ ≤ tol (1 + ‖v‖), ``corrector="step"``) or its residual (max|H| < tol, ``"residual"``; with
  ``relative_tol``, max|H| < tol (1 + max|v|));
* acceptance: the corrector converged, the corrected point lies within ``max_correction``·h of the predictor
  and/or ``max_advance``·h of u, and (``min_cos``) the tangent turned by less than arccos(min_cos) (a larger
  turn may be a jump to another branch); otherwise h is halved, down to ``hmin``;
* tangent at the accepted point: the solution of [DG; tᵀ] t' = eₙ, normalised (``tangent="bordered"``), or the
  right singular vector of DG for its smallest singular value, oriented along t (``"svd"``);
* step growth: h ← min(grow·h, hmax) after a corrector of at most ``easy`` iterations;
* events: a problem-specific stop (its reason ends the curve, the point not kept); leaving the box
  lo ≤ u_i ≤ hi (``land_on_box``: the point where the step crosses the boundary first, solved with u_i fixed;
  else the point outside is kept and the curve ends); a closed curve (back within h of its start); the turning
  points in u_k (``turning_index`` = k), where t_k changes sign between two accepted points, located by a secant
  on the arclength s of the predictor, each trial corrected and its tangent taken with the bordering of the
  step before.

The averaged and the full model's curves used to have an engine each; the options below are the differences
between them, so that each keeps its floating-point operations (and its curves their bits).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "ContinuationOptions",
    "Path",
    "newton",
    "newton_residual",
    "tangent",
    "null_vector",
    "solve_with_fixed",
    "correct",
    "trace",
    "trace_both_ways",
]


@dataclass(frozen=True)
class ContinuationOptions:
    """The settings of :func:`trace` (module docstring). The defaults are those of the curves of (11)."""

    h0: float = 0.01  # first step
    hmin: float = 1e-9  # below it the curve ends ("step_too_small")
    hmax: float = 0.05  # largest step
    max_steps: int = 5000  # accepted steps (or every trial, count_rejected) before "max_steps"
    count_rejected: bool = False
    grow: float = 1.5  # step growth factor after an easy correction
    easy: int = 3  # at most this many corrector iterations count as easy
    corrector: str = "step"  # "step" or "residual" convergence test of Newton's method
    tol: float = 1e-11
    relative_tol: bool = False  # "residual": max|H| < tol (1 + max|v|), not max|H| < tol
    maxit: int = 8
    max_correction: float | None = 0.5  # ‖v − u_p‖ < max_correction·h + 1e-12
    max_advance: float | None = None  # ‖v − u‖ ≤ max_advance·h
    min_cos: float | None = 0.9  # tᵀt' > min_cos (t' at v with the step's border)
    tangent: str = "bordered"  # "bordered" or "svd"
    failures: tuple = ()  # exceptions of G, DG that count as a failed correction
    land_on_box: bool = True
    closed_curves: bool = True
    turning_index: int | None = None

    def __post_init__(self):
        if self.corrector not in ("step", "residual") or self.tangent not in ("bordered", "svd"):
            raise ValueError(
                f"corrector {self.corrector!r} (not 'step' or 'residual') or tangent "
                f"{self.tangent!r} (not 'bordered' or 'svd')"
            )


@dataclass
class Path:
    """The points of a traced curve in order (the start first), its turning points and why it ended."""

    points: list
    turns: list = field(default_factory=list)
    end: str = "max_steps"


def newton(H, DH, u, tol: float = 1e-12, maxit: int = 20):
    """Newton's method for H(u) = 0 (square), until ‖Δu‖ ≤ tol (1 + ‖u‖). Returns (u, converged, iterations)."""
    u = np.array(u, dtype=float)
    for it in range(1, maxit + 1):
        r = H(u)
        if not np.all(np.isfinite(r)):
            return u, False, it
        try:
            du = np.linalg.solve(DH(u), -r)
        except np.linalg.LinAlgError:
            return u, False, it
        u = u + du
        if not np.all(np.isfinite(u)):
            return u, False, it
        if np.linalg.norm(du) <= tol * (1.0 + np.linalg.norm(u)):
            return u, True, it
    return u, False, maxit


def newton_residual(H, DH, u, tol: float, maxit: int, relative: bool = False):
    """Newton's method for H(u) = 0 (square), until max|H(u)| < tol, or < tol (1 + max|u|) if ``relative``.
    Returns (u, converged, the number of Newton steps taken)."""
    z = np.array(u, dtype=float)
    for it in range(maxit):
        r = H(z)
        if not np.all(np.isfinite(r)):
            return z, False, it
        if np.max(np.abs(r)) < (tol * (1.0 + np.max(np.abs(z))) if relative else tol):
            return z, True, it
        z = z - np.linalg.solve(DH(z), r)
    return z, False, maxit


def tangent(D, t_prev):
    """The unit tangent t of the curve with Jacobian D ((n − 1) × n): [D; t_prevᵀ] t = eₙ, normalised."""
    A = np.vstack([D, t_prev])
    e = np.zeros(A.shape[0])
    e[-1] = 1.0
    t = np.linalg.solve(A, e)
    return t / np.linalg.norm(t)


def null_vector(D, ref=None):
    """The right singular vector of D for its smallest singular value (a unit null vector of D when D has
    full rank n − 1), oriented so that its product with ``ref`` is ≥ 0 if ``ref`` is given."""
    t = np.linalg.svd(D)[2][-1]
    return t if ref is None or t @ ref >= 0 else -t


def _tangent_of(problem, v, t, o: ContinuationOptions):
    D = problem.DG(v)
    return tangent(D, t) if o.tangent == "bordered" else null_vector(D, t)


def solve_with_fixed(problem, u, index: int, value: float, tol: float = 1e-13):
    """Newton's method (:func:`newton`) on the curve's G(u) = 0 with u[index] = value: the point of the curve
    with that coordinate. Returns (u, converged, iterations)."""
    e = np.zeros(len(u))
    e[index] = 1.0
    return newton(
        lambda v: np.append(problem.G(v), v[index] - value), lambda v: np.vstack([problem.DG(v), e]), u, tol=tol
    )


def correct(problem, up, t, o: ContinuationOptions):
    """The corrector: Newton's method on (G(v), tᵀ(v − u_p)) = 0 from the predictor u_p. Returns
    (v, converged, iterations); an exception of ``o.failures`` raised by G or DG is a failed correction."""

    def H(x):
        return np.append(problem.G(x), t @ (x - up))

    def DH(x):
        return np.vstack([problem.DG(x), t])

    try:
        if o.corrector == "step":
            return newton(H, DH, up, tol=o.tol, maxit=o.maxit)
        return newton_residual(H, DH, up, o.tol, o.maxit, o.relative_tol)
    except o.failures:
        return up, False, o.maxit


def _accepted(problem, u, t, h, o: ContinuationOptions):
    """(v, iterations) of the step h from u along t, or (None, iterations) if the step is rejected."""
    up = u + h * t
    v, ok, it = correct(problem, up, t, o)
    if not ok:
        return None, it
    if o.max_correction is not None and not np.linalg.norm(v - up) < o.max_correction * h + 1e-12:
        return None, it
    if o.max_advance is not None and np.linalg.norm(v - u) > o.max_advance * h:
        return None, it
    if o.min_cos is not None and not _tangent_of(problem, v, t, o) @ t > o.min_cos:
        return None, it
    return v, it


def _landing(problem, u, v, box):
    """The point where the step u → v leaves ``box`` ((index, lo, hi), ...) first, solved on the curve with
    that coordinate on the boundary (None if it stays inside; the unconverged point is not kept)."""
    crossing = None
    for idx, lo, hi in box:
        for bound, out in ((lo, v[idx] < lo), (hi, v[idx] > hi)):
            if out:
                s = (bound - u[idx]) / (v[idx] - u[idx])
                if crossing is None or s < crossing[0]:
                    crossing = (s, idx, bound)
    if crossing is None:
        return None
    s, idx, bound = crossing
    w, ok, _ = solve_with_fixed(problem, u + s * (v - u), idx, bound)
    return [w] if ok else []


def _outside(v, box) -> bool:
    return any(not (lo <= v[idx] <= hi) for idx, lo, hi in box)


def _turning_point(problem, u, t, h, v, f1, o: ContinuationOptions):
    """The turning point in u_k (k = o.turning_index) between u and the accepted v = u + h t (corrected),
    where t_k changes sign to f1: secant on the arclength s of the predictor u + s t (module docstring)."""
    k = o.turning_index
    s0, f0, s1 = 0.0, t[k], h
    w = v
    for _ in range(30):
        s = s1 - f1 * (s1 - s0) / (f1 - f0)
        w, ok, _ = correct(problem, u + s * t, t, o)
        if not ok:
            return v
        ft = _tangent_of(problem, w, t, o)[k]
        s0, f0, s1, f1 = s1, f1, s, ft
        if abs(ft) < 1e-12 or abs(s1 - s0) < 1e-12:
            break
    return w


def _turn(problem, step_border, step, v, tn, o: ContinuationOptions):
    """The turning point between u and v (``step`` = (u, t, h)) if t_k changes sign to tn_k, or None; located
    with ``step_border``, the border of the step (the one before ``refresh(v)``), then the new one is put back."""
    k = o.turning_index
    u, t, h = step
    if k is None or not t[k] * tn[k] < 0:
        return None
    new, problem.border = problem.border, step_border
    try:
        return _turning_point(problem, u, t, h, v, tn[k], o)
    finally:
        problem.border = new


def trace(problem, u0, t0, options: ContinuationOptions, box=(), stop=None) -> Path:
    """Pseudo-arclength continuation of ``problem`` (module docstring) from the point u0 along the unit tangent
    t0 until it leaves ``box`` ((index, lo, hi), ...), closes, ``stop(v)`` gives a reason, the step falls below
    ``options.hmin`` or ``options.max_steps`` is reached. Returns the :class:`Path`."""
    o = options
    u0 = np.asarray(u0, dtype=float)
    path = Path([u0.copy()])
    u, t, h = u0.copy(), t0, o.h0
    trials = accepted = 0
    while (trials if o.count_rejected else accepted) < o.max_steps:
        trials += 1
        v, it = _accepted(problem, u, t, h, o)
        if v is None:
            h *= 0.5
            if h < o.hmin:
                path.end = "step_too_small"
                return path
            continue
        accepted += 1
        reason = stop(v) if stop is not None else None
        if reason:
            path.end = reason
            return path
        landed = _landing(problem, u, v, box) if o.land_on_box else None
        if landed is not None:
            path.points += landed
            path.end = "left_range"
            return path
        step_border = problem.border
        problem.refresh(v)
        tn = _tangent_of(problem, v, t, o)
        turn = _turn(problem, step_border, (u, t, h), v, tn, o)
        if turn is not None:
            path.turns.append(turn)
        path.points.append(v.copy())
        u, t = v, tn
        if not o.land_on_box and _outside(v, box):
            path.end = "left_range"
            return path
        if o.closed_curves and len(path.points) > 5 and np.linalg.norm(u - u0) < h:
            path.points.append(u0.copy())
            path.end = "closed"
            return path
        if it <= o.easy:
            h = min(o.grow * h, o.hmax)
    return path


def trace_both_ways(problem, u0, t0, options: ContinuationOptions, box=()) -> np.ndarray:
    """The curve through u0 both ways (along t0, then along −t0 from the same border, unless the first way
    closed the curve), joined in order: the points along −t0 reversed, u0, those along t0 (rows)."""
    border = problem.border
    fwd = trace(problem, u0, t0, options, box).points
    problem.border = border
    if len(fwd) > 6 and np.linalg.norm(fwd[-1] - u0) < 1e-14:
        return np.array(fwd)  # closed
    bwd = trace(problem, u0, -t0, options, box).points
    return np.array(bwd[::-1] + fwd[1:])
