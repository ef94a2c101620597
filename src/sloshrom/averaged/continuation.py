"""Two-parameter bifurcation structure of the averaged system (11) in the plane (λ, A): the public API.

The paper obtains the fold (saddle-node) set from the discriminant (16) of the amplitude cubic (14), with
its cusp (17)–(18), and the Hopf set from the Hurwitz condition (24) on the coefficients γᵢ (23) of the
Jacobian (22), with the largest damping (25). Here both sets are computed directly, as curves in (λ, A),
by pseudo-arclength continuation (:mod:`sloshrom.numerics.continuation`) of the fold and Hopf defining
systems of :mod:`~sloshrom.averaged.defining_systems` on the real 4-D state y = (Re φ₁, Im φ₁, Re φ₂, Im φ₂)
of (11) plus the two parameters (λ, A) — without (14)–(25), which the tests then compare. The
codimension-two points on them (cusp, Bautin, fold–Hopf, Bogdanov–Takens) and the turning points in λ of
the Hopf curves come from :mod:`~sloshrom.averaged.codim2`, the first Lyapunov coefficients l₁ of the Hopf
curves from :mod:`~sloshrom.averaged.criticality`.

The curves are followed for λ ∈ [lam_min, lam_max], A ∈ [0, A_max]; lam_min > 0 because at λ = 0 (11) is
degenerate (γ₁ = γ₃ = 0: the eigenvalues come in pairs ±μ, so the Hopf set fills whole intervals of the
branch, and at A = 0 the lower fold meets a circle of equilibria).

:func:`continue_fold` and :func:`continue_hopf` work for any smooth two-parameter
:class:`~sloshrom.averaged.defining_systems.VectorField`. The names of the defining systems, of the
codimension-two detection and :func:`~sloshrom.numerics.continuation.newton` are importable from here too.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..model.params import Params, require
from ..numerics.continuation import ContinuationOptions, newton, null_vector, solve_with_fixed, trace_both_ways
from .codim2 import Codim2Point, hopf_turning_points, locate_codim2
from .criticality import l1_at
from .defining_systems import (
    Curve,
    SlowFlowField,
    VectorField,
    fold_points_at,
    fold_residual,
    fold_system_at,
    hopf_points_at,
    hopf_residual,
    hopf_start,
    hopf_system_at,
    refine_fold,
    refine_hopf,
)
from .hopf import hopf_linear_coefficient, lambda_hopf_critical
from .saddle_node import lambda_sn_critical, sn_exists

__all__ = [
    "BifurcationCurves",
    "continue_fold",
    "continue_hopf",
    "bifurcation_curves",
    "codim2_points",
    "cusp_point",
    "hopf_lambda_max",
    # defined in defining_systems, codim2 and numerics.continuation, importable from here as before
    "VectorField",
    "SlowFlowField",
    "Curve",
    "Codim2Point",
    "newton",
    "fold_residual",
    "hopf_residual",
    "refine_fold",
    "refine_hopf",
    "hopf_start",
    "locate_codim2",
    "hopf_turning_points",
    "fold_points_at",
    "hopf_points_at",
]


def _par_index(vf, kind):
    return vf.n if kind == "fold" else 3 * vf.n + 1


def _box(vf, kind, par_box):
    i = _par_index(vf, kind)
    return [(i, par_box[0][0], par_box[0][1]), (i + 1, par_box[1][0], par_box[1][1])]


def _fold_columns(vf, U):
    n = vf.n
    return np.array([[u[n], u[n + 1], vf.amplitude(u[:n])] for u in U])


def _hopf_columns(vf, U):
    n = vf.n
    rows = []
    for u in U:
        y, om, a = u[:n], u[3 * n], u[3 * n + 1 :]
        rows.append([a[0], a[1], vf.amplitude(y), om, l1_at(vf, y, a, om)])
    return np.array(rows)


def _both_ways(sys, u0, box, options: ContinuationOptions) -> np.ndarray:
    # both ways from u0 along the (normalised) null vector of the curve's Jacobian and its opposite
    t0 = null_vector(sys.DG(u0))
    return trace_both_ways(sys, u0, t0 / np.linalg.norm(t0), options, box)


def continue_fold(vf: VectorField, u0, par_box, h0=0.01, hmin=1e-9, hmax=0.05, max_steps=5000) -> Curve:
    """Continue the fold curve through the fold point u0 = (y, α₁, α₂) (e.g. from
    :func:`~sloshrom.averaged.defining_systems.refine_fold`) in both directions until it leaves ``par_box`` =
    ((α₁ lo, hi), (α₂ lo, hi)), landing on its boundary; passes through cusps. Steps h0 ≤ hmax, down to hmin."""
    u0 = np.asarray(u0, float)
    options = ContinuationOptions(h0=h0, hmin=hmin, hmax=hmax, max_steps=max_steps)
    U = _both_ways(fold_system_at(vf, u0), u0, _box(vf, "fold", par_box), options)
    return Curve("fold", U, _fold_columns(vf, U), vf)


def continue_hopf(vf: VectorField, u0, par_box, h0=0.01, hmin=1e-9, hmax=0.05, max_steps=5000) -> Curve:
    """Continue the Hopf curve through u0 = (y, a, b, ω, α₁, α₂) (from
    :func:`~sloshrom.averaged.defining_systems.hopf_start`, :func:`~sloshrom.averaged.defining_systems.refine_hopf`)
    in both directions until it leaves ``par_box``, as :func:`continue_fold`."""
    u0 = np.asarray(u0, float)
    options = ContinuationOptions(h0=h0, hmin=hmin, hmax=hmax, max_steps=max_steps)
    U = _both_ways(hopf_system_at(vf, u0), u0, _box(vf, "hopf", par_box), options)
    return Curve("hopf", U, _hopf_columns(vf, U), vf)


@dataclass
class BifurcationCurves:
    """Fold and Hopf curves of (11) in (λ, A) at fixed (ε, σ, β, k).

    ``fold``: list of arrays with columns (λ, A, N₀); ``hopf``: list of arrays with columns
    (λ, A, N₀, ω, l₁). ``fold_curves``/``hopf_curves`` keep the full continuation data (:class:`Curve`).
    """

    params: Params
    fold: list
    hopf: list
    fold_curves: list = field(repr=False)
    hopf_curves: list = field(repr=False)
    lam_range: tuple
    A_max: float

    def fold_at(self, lam: float) -> np.ndarray:
        """(A, N₀) of the fold points on the continued curves at damping ``lam`` (Newton at fixed λ from the
        bracketing curve points), sorted by A."""
        return _points_at(self.fold_curves, lam, "fold")

    def hopf_at(self, lam: float) -> np.ndarray:
        """(A, N₀) of the Hopf points on the continued curves at damping ``lam``, sorted by A."""
        return _points_at(self.hopf_curves, lam, "hopf")


def _points_at(curves, lam, kind):
    rows = []
    for c in curves:
        vf = c.vf
        pi = _par_index(vf, kind)
        L = c.u[:, pi]
        for i in range(len(L) - 1):
            if (L[i] - lam) * (L[i + 1] - lam) <= 0.0 and L[i] != L[i + 1]:
                s = (lam - L[i]) / (L[i + 1] - L[i])
                u = c.u[i] + s * (c.u[i + 1] - c.u[i])
                sys = fold_system_at(vf, u) if kind == "fold" else hopf_system_at(vf, u)
                u, ok, _ = solve_with_fixed(sys, u, pi, lam)
                if ok:
                    rows.append((u[pi + 1], vf.amplitude(u[: vf.n])))
    out = []
    for a, n in sorted(rows):  # a λ equal to a stored point is bracketed by two segments
        if not out or abs(a - out[-1][0]) > 1e-10 * (1.0 + abs(a)) or abs(n - out[-1][1]) > 1e-10 * (1.0 + abs(n)):
            out.append((a, n))
    return np.array(out).reshape(-1, 2)


def _require_nonlinear(p: Params, what: str):
    require(p.k != 0.0, "k", p.k, "k != 0", f"eqs. (14), (24): with k = 0, (11) is linear and has no {what}")
    require(
        p.sigma != 1.0,
        "sigma",
        p.sigma,
        "sigma != 1",
        "eqs. (13)-(14), Appendix A: the fixed-point branch divides by 1 - sigma",
    )


def _on_curves(curves, kind, lam, A, tol=1e-7):
    """Whether (λ, A) is a point of one of ``curves`` (Newton at fixed λ from the bracketing points)."""
    pts = _points_at(curves, lam, kind)
    return bool(np.any(np.abs(pts[:, 0] - A) <= tol * (1.0 + abs(A))))


def bifurcation_curves(
    p: Params, lam_max: float = 1.0, A_max: float = 5.0, lam_min: float = 1e-3, h_max: float = 0.05
) -> BifurcationCurves:
    """Fold and Hopf curves of the averaged system (11) in the plane (λ, A), λ ∈ [lam_min, lam_max],
    A ∈ [0, A_max], at the ε, σ, β, k of ``p`` (``p.lam``, ``p.A`` are not used).

    Fold curve: minimally augmented system (F = 0, g = 0); Hopf curve: standard extended system
    (F = 0, Jq = iωq, q̄₀ᵀq = 1); module docstring. Starting points: the numerical fold points
    :func:`~sloshrom.averaged.saddle_node.sn_points` at λ = λ_SN,cr (17)/2 and the Hopf points
    :func:`~sloshrom.averaged.hopf.hopf_points` at λ = λ_H,cr (25)/2 (capped at lam_max), refined by
    Newton; each curve is followed both ways with adaptive pseudo-arclength steps (through the cusp, where
    the two fold branches meet, and through the λ-turning point of the Hopf curve) until it leaves the box.
    A start already on a traced curve is skipped.

    Raises
    ------
    ParameterError
        k = 0 or σ = 1 ((14), (24): no fold and no Hopf point); an empty or invalid box.
    """
    _require_nonlinear(p, "fold or Hopf point")
    require(
        0.0 < lam_min < lam_max,
        "lam_min, lam_max",
        (lam_min, lam_max),
        "0 < lam_min < lam_max",
        "continuation box in lambda (eq. (22): lambda = 0 is degenerate)",
    )
    require(A_max > 0.0, "A_max", A_max, "A_max > 0", "continuation box in A (eq. (6): A >= 0)")
    vf = SlowFlowField(p)
    box = ((lam_min, lam_max), (0.0, A_max))
    folds, hopfs = [], []
    if sn_exists(p.replace(lam=0.0)):
        lam0 = min(0.5 * lambda_sn_critical(p), 0.5 * (lam_min + lam_max))
        for u in fold_points_at(vf, lam0):
            if u[5] > A_max or _on_curves(folds, "fold", u[4], u[5]):
                continue
            folds.append(continue_fold(vf, u, box, hmax=h_max))
    # (24): Hopf points exist (for 0 < lambda < (25)) only where k*u < 0; elsewhere there is no Hopf curve
    lam0 = (
        min(0.5 * lambda_hopf_critical(p), 0.5 * (lam_min + lam_max))
        if p.k != 0.0 and p.k * hopf_linear_coefficient(p) < 0.0
        else 0.0
    )
    if lam0 > 0.0:
        for u in hopf_points_at(vf, lam0):
            if u[14] > A_max or _on_curves(hopfs, "hopf", u[13], u[14]):
                continue
            hopfs.append(continue_hopf(vf, u, box, hmax=h_max))
    return BifurcationCurves(
        params=p,
        fold=[c.data for c in folds],
        hopf=[c.data for c in hopfs],
        fold_curves=folds,
        hopf_curves=hopfs,
        lam_range=(lam_min, lam_max),
        A_max=A_max,
    )


def codim2_points(p: Params, curves: BifurcationCurves | None = None, **kw) -> list[Codim2Point]:
    """Codimension-two points of (11) on the curves of :func:`bifurcation_curves` (computed with ``kw`` if not
    given): cusp ((17), (18)), Bautin (l₁ = 0), fold–Hopf (0, ±iω), Bogdanov–Takens (none for λ > 0, since
    γ₃ of (23) is ελ(1+εσ²)/4 > 0), each solved by Newton on its own defining system to ~1e-13.
    Sorted by (kind, λ)."""
    curves = bifurcation_curves(p, **kw) if curves is None else curves
    pts = locate_codim2(curves.fold_curves, curves.hopf_curves)
    return sorted(pts, key=lambda q: (q.kind, q.lam))


def cusp_point(p: Params, curves: BifurcationCurves | None = None, **kw) -> Codim2Point:
    """The cusp of the fold curve of (11), located by Newton on (F = 0, g = 0, ⟨w, B(v, v)⟩ = 0); compare
    (17), (18).

    Raises
    ------
    ParameterError
        no fold for any λ (k·(σ/(1−σ) + εβ) ≥ 0, condition (19)); the cusp outside the box (λ > lam_max
        or A > A_max, (17)-(18)).
    """
    _require_nonlinear(p, "fold")
    lambda_sn_critical(p)  # existence only (raises by (19)); the cusp itself comes from the continuation
    curves = bifurcation_curves(p, **kw) if curves is None else curves
    cusps = [q for q in locate_codim2(curves.fold_curves, []) if q.kind == "cusp"]
    require(
        bool(cusps),
        "lam_max, A_max",
        (curves.lam_range[1], curves.A_max),
        "a box containing the cusp of the fold curve",
        "eqs. (17)-(18)",
    )
    return cusps[0]


def hopf_lambda_max(p: Params, curves: BifurcationCurves | None = None, **kw) -> Codim2Point:
    """The largest λ of the Hopf set of (11): the turning point in λ of the Hopf curves with the largest λ
    (Newton on the Hopf extended system plus t_λ = 0), to compare with λ_H,cr (25).

    Raises
    ------
    ParameterError
        no Hopf curve turns back in λ inside the box ((24), (25)).
    """
    curves = bifurcation_curves(p, **kw) if curves is None else curves
    turns = [t for c in curves.hopf_curves for t in hopf_turning_points(c, 0)]
    require(
        bool(turns),
        "lam_max",
        curves.lam_range[1],
        "a box containing the turning point of a Hopf curve",
        "eqs. (24)-(25)",
        "no Hopf curve turns back in lambda inside the box",
    )
    return max(turns, key=lambda t: t.lam)
