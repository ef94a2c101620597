"""Plotted series of the continued bifurcation curves of the averaged system (11) in (λ, A): Figs. 4, 6, 8
and the bifurcation atlas (notebooks/atlas_bifurcations.ipynb).

The curves themselves come from :func:`~sloshrom.averaged.continuation.bifurcation_curves` (arrays with
columns λ, A, N₀ for a fold curve and λ, A, N₀, ω, l₁ for a Hopf curve, in continuation order); this module
only decides what is drawn:

* :func:`join_curves` — several curves as one line with NaN breaks (:class:`~sloshrom.figures.plotting.Series`);
* :func:`split_by_l1` — a Hopf curve split by the sign of its first Lyapunov coefficient l₁
  (:mod:`~sloshrom.averaged.criticality`): l₁ > 0 subcritical, l₁ < 0 supercritical. Each run of points of
  one sign is one segment; where the sign changes between two continuation points, both series get the
  same junction point, linear in l₁ between them (only so that the line has no gap — the Bautin and
  fold–Hopf points themselves are located by :func:`~sloshrom.averaged.continuation.codim2_points`).
  Points where l₁ is NaN (not computable) belong to neither series;
* :func:`smr_threshold_curve` — A_cr,SMR (45) over λ, NaN where (45) is not defined;
* :func:`closed_form_deviation` — the distance of each continued point (λ, A) to the nearest closed-form
  value A(λ) ((16) for folds, :func:`fold_deviation`; (24) for Hopf points, :func:`hopf_deviation`): the
  second route of the figures; :func:`sampled_deviation` compares both ways at given dampings;
* :func:`atlas_series` — the plotted series of one panel of the atlas.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ..averaged.hopf import hopf_points_closed
from ..averaged.saddle_node import sn_forcing_closed
from ..averaged.slow_invariant_manifold import a_smr_critical
from ..model.params import ParameterError, Params, require
from . import plotting as pl

__all__ = [
    "LAM",
    "A",
    "L1",
    "CODIM2_STYLE",
    "join_curves",
    "split_by_l1",
    "smr_threshold_curve",
    "closed_form_deviation",
    "fold_deviation",
    "hopf_deviation",
    "sampled_deviation",
    "atlas_series",
]

#: columns of the continued curves (:class:`~sloshrom.averaged.continuation.BifurcationCurves`)
LAM, A, L1 = 0, 1, 4


def _nan_join(parts: Sequence[np.ndarray]) -> np.ndarray:
    out = []
    for i, q in enumerate(parts):
        if i:
            out.append(np.full((1, q.shape[1]), np.nan))
        out.append(q)
    return np.concatenate(out) if out else np.empty((0, 2))


def join_curves(curves: Sequence[np.ndarray], x: int = LAM, y: int = A) -> tuple[np.ndarray, np.ndarray]:
    """Columns ``x`` and ``y`` of ``curves`` as one line, a NaN break between curves (empty if none)."""
    xy = _nan_join([np.asarray(c, dtype=float)[:, [x, y]] for c in curves if len(c)])
    return xy[:, 0], xy[:, 1]


def _runs(c: np.ndarray, x: int, y: int):
    """Runs of consecutive points of one sign of l₁: list of (sign, (m, 2) array of (x, y))."""
    xy, l1 = c[:, [x, y]], c[:, L1]
    sign = np.where(np.isfinite(l1), np.sign(l1), 0.0)
    runs = []
    for i in range(len(c)):
        if sign[i] == 0.0:
            runs.append((0.0, []))
        elif runs and runs[-1][0] == sign[i]:
            runs[-1][1].append(xy[i])
        elif runs and runs[-1][0] == -sign[i]:  # sign change between points i-1 and i: shared junction
            t = l1[i - 1] / (l1[i - 1] - l1[i])
            j = xy[i - 1] + t * (xy[i] - xy[i - 1])
            runs[-1][1].append(j)
            runs.append((sign[i], [j, xy[i]]))
        else:
            runs.append((sign[i], [xy[i]]))
    return [(s, np.array(r)) for s, r in runs if s != 0.0 and r]


def split_by_l1(curves: Sequence[np.ndarray], x: int = LAM, y: int = A):
    """The Hopf curves ``curves`` (columns λ, A, N₀, ω, l₁) split by the sign of l₁:
    ``((x_sub, y_sub), (x_sup, y_sup))`` — subcritical where l₁ > 0, supercritical where l₁ < 0 — each one
    line with NaN breaks between runs and between curves (module docstring: junction points)."""
    parts = {1.0: [], -1.0: []}
    for c in curves:
        c = np.asarray(c, dtype=float)
        require(
            c.ndim == 2 and c.shape[1] > L1,
            "curves",
            c.shape,
            "arrays with columns lam, A, N0, omega, l1",
            "Hopf curves of bifurcation_curves",
        )
        for s, r in _runs(c, x, y):
            parts[s].append(r)
    out = []
    for s in (1.0, -1.0):
        xy = _nan_join(parts[s])
        out.append((xy[:, 0], xy[:, 1]))
    return out[0], out[1]


def smr_threshold_curve(p: Params, lam) -> tuple[np.ndarray, np.ndarray]:
    """(λ, A_cr,SMR(λ)) of (45) at the dampings ``lam`` (k of ``p``), NaN where (45) is not defined
    (:func:`~sloshrom.averaged.slow_invariant_manifold.a_smr_critical` raises ParameterError: k ≤ 0 or
    λ ≥ 1/√3). Where undefined, λ is NaN too (a line break)."""
    lam = np.asarray(lam, dtype=float)
    A_smr = np.full(lam.shape, np.nan)
    for i, l in enumerate(lam):
        try:
            A_smr[i] = a_smr_critical(p.replace(lam=float(l)))
        except ParameterError:
            pass
    return np.where(np.isnan(A_smr), np.nan, lam), A_smr


def closed_form_deviation(points: np.ndarray, closed: Callable[[float], np.ndarray]) -> np.ndarray:
    """For each continued point (λ, A) (rows of ``points``, columns λ, A), |A − A*| with A* the value of
    ``closed(λ)`` (an array of closed-form amplitudes at λ) nearest to A; inf where ``closed`` gives none."""
    pts = np.asarray(points, dtype=float)
    out = np.full(len(pts), np.inf)
    for i, (lam, A_) in enumerate(pts[:, :2]):
        vals = np.asarray(closed(float(lam)), dtype=float).ravel()
        if vals.size:
            out[i] = float(np.min(np.abs(vals - A_)))
    return out


def fold_deviation(p: Params, points: np.ndarray) -> np.ndarray:
    """:func:`closed_form_deviation` of continued fold points (λ, A) from the closed form (16)
    (:func:`~sloshrom.averaged.saddle_node.sn_forcing_closed`) at the ε, σ, β, k of ``p``."""
    return closed_form_deviation(points, lambda lam: sn_forcing_closed(p.replace(lam=lam)))


def hopf_deviation(p: Params, points: np.ndarray) -> np.ndarray:
    """:func:`closed_form_deviation` of continued Hopf points (λ, A) from the closed form (24)
    (:func:`~sloshrom.averaged.hopf.hopf_points_closed`; its roots may include neutral saddles, which are no
    Hopf points, so this is the distance of each continued point to the nearest root)."""
    return closed_form_deviation(points, lambda lam: hopf_points_closed(p.replace(lam=lam)))


def sampled_deviation(p: Params, curves, lam, kind: str) -> float:
    """Largest difference, over the dampings ``lam``, between the amplitudes A on the continued curves
    (``curves.fold_at``/``curves.hopf_at``, :class:`~sloshrom.averaged.continuation.BifurcationCurves`) and the
    closed form ((16) for ``kind="fold"``, (24) for ``"hopf"``), both ways: every continued point has a
    closed-form value within it, and (folds only) every closed-form value a continued point. inf where one
    side is empty and the other is not."""
    require(kind in ("fold", "hopf"), "kind", kind, '"fold" or "hopf"', "sampled_deviation")
    worst = 0.0
    for l in np.asarray(lam, dtype=float):
        q = p.replace(lam=float(l))
        cont = (curves.fold_at(l) if kind == "fold" else curves.hopf_at(l))[:, 0]
        closed = sn_forcing_closed(q) if kind == "fold" else hopf_points_closed(q)
        pairs = [(cont, closed)] + ([(closed, cont)] if kind == "fold" else [])
        for a, b in pairs:
            if a.size and not b.size:
                return float("inf")
            if a.size:
                worst = max(worst, float(np.max(np.min(np.abs(a[:, None] - b[None, :]), axis=1))))
    return worst


#: marker, label and legend text of the codimension-two points (kind of
#: :class:`~sloshrom.averaged.continuation.Codim2Point`)
CODIM2_STYLE = {
    "cusp": ("o", "C", "cusp (C)"),
    "bautin": ("D", "GH", "Bautin, $l_1 = 0$ (GH)"),
    "fold-hopf": ("s", "ZH", "fold–Hopf (ZH)"),
    "bogdanov-takens": ("P", "BT", "Bogdanov–Takens (BT)"),
}


def atlas_series(panel: str, curves, points, turn, lam_hopf_cr: float, smr, A_max: float, full=None) -> list:
    """The plotted series of one atlas panel in (λ, A) (x = λ, y = A):

    * ``curves`` (:class:`~sloshrom.averaged.continuation.BifurcationCurves`): the fold curves (black) and the
      Hopf curves split by the sign of l₁ (:func:`split_by_l1`: subcritical red dashed, supercritical blue
      solid);
    * ``points``: the codimension-two points (:data:`CODIM2_STYLE`); ``turn``: the λ-maximum of the Hopf set
      (a :class:`~sloshrom.averaged.continuation.Codim2Point`, or None) and ``lam_hopf_cr`` = λ_cr,H (25),
      drawn as a vertical line from 0 to ``A_max`` (NaN: not drawn);
    * ``smr`` = (λ, A_cr,SMR) of :func:`smr_threshold_curve` (green dash-dot);
    * ``full``: optional (fold, ns) DataFrames with columns lam, A of the full model (5) (wide translucent
      grey and orange lines under the curves of (11)).
    """
    out = []
    if full is not None:
        fold_full, ns_full = full
        if len(fold_full):
            out.append(
                pl.Series(
                    panel,
                    "full model fold",
                    fold_full["lam"],
                    fold_full["A"],
                    dict(color=pl.COLORS["grey"], lw=3.0, alpha=0.5, label="fold of the full model (5)"),
                )
            )
        if len(ns_full):
            out.append(
                pl.Series(
                    panel,
                    "full model Neimark-Sacker",
                    ns_full["lam"],
                    ns_full["A"],
                    dict(color="#ff7f0e", lw=3.0, alpha=0.5, label="Neimark–Sacker of the full model (5)"),
                )
            )
    x, y = join_curves(curves.fold)
    if x.size:
        out.append(pl.Series(panel, "fold", x, y, dict(color=pl.COLORS["black"], ls="-", label="fold (SN) of (11)")))
    (xs, ys), (xp, yp) = split_by_l1(curves.hopf)
    if xs.size:
        out.append(
            pl.Series(
                panel,
                "Hopf subcritical",
                xs,
                ys,
                dict(color=pl.COLORS["red"], ls="--", label=r"Hopf of (11), subcritical ($l_1 > 0$)"),
            )
        )
    if xp.size:
        out.append(
            pl.Series(
                panel,
                "Hopf supercritical",
                xp,
                yp,
                dict(color=pl.COLORS["blue"], ls="-", lw=1.8, label=r"Hopf of (11), supercritical ($l_1 < 0$)"),
            )
        )
    lam_s, A_s = smr
    if np.any(np.isfinite(A_s)):
        out.append(
            pl.Series(
                panel, "A_cr,SMR (45)", lam_s, A_s, dict(color=pl.COLORS["green"], ls="-.", label=r"$A_{cr,SMR}$ (45)")
            )
        )
    if np.isfinite(lam_hopf_cr):
        out.append(
            pl.Series(
                panel,
                "lambda_cr,H (25)",
                [lam_hopf_cr, lam_hopf_cr],
                [0.0, A_max],
                dict(color=pl.COLORS["grey"], ls=":", lw=1.0, label=rf"$\lambda_{{cr,H}}$ (25) = {lam_hopf_cr:.4f}"),
            )
        )
    if turn is not None:
        out.append(
            pl.Series(
                panel,
                "Hopf lambda max",
                [turn.lam],
                [turn.A],
                dict(
                    ls="none",
                    marker="v",
                    ms=6,
                    mfc="white",
                    color=pl.COLORS["red"],
                    label=r"largest $\lambda$ of the Hopf curve",
                ),
            )
        )
    for kind, (marker, _, text) in CODIM2_STYLE.items():
        pts = [q for q in points if q.kind == kind]
        if pts:
            out.append(
                pl.Series(
                    panel,
                    kind,
                    [q.lam for q in pts],
                    [q.A for q in pts],
                    dict(ls="none", marker=marker, ms=5, color=pl.COLORS["black"], label=text),
                )
            )
    return out
