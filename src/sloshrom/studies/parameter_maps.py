"""Bifurcation sets in parameter planes: Figs. 4–7 (eqs. (16)–(20), (24)–(25)).

* :func:`sn_zone_closed` — the saddle-node contour of (16) on the (A, λ) plane, from the closed
  form (:func:`~sloshrom.averaged.saddle_node.sn_forcing_closed`), Fig. 4;
* :func:`loci_over_lambda` — the numerical SN and Hopf loci of (11)
  (:func:`~sloshrom.averaged.saddle_node.sn_points`, :func:`~sloshrom.averaged.hopf.hopf_points`) over a damping
  grid refined towards the numerically located cusp, Fig. 6;
* :func:`critical_map` — a closed-form threshold ((17), (18) or (25)) over the (σ, β̄) plane,
  masked where it does not exist, Figs. 5 and 7; :func:`isolines` extracts its level curves;
* :func:`horn` — joins the lower and upper branch of a locus into one curve through its cusp.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import contourpy
import numpy as np

from ..averaged.hopf import hopf_points
from ..model.params import ParameterError, Params, require
from ..averaged.saddle_node import sn_forcing_closed, sn_points

__all__ = [
    "cusp_grid",
    "sn_zone_closed",
    "Loci",
    "loci_over_lambda",
    "lambda_where_locus_ends",
    "horn",
    "critical_map",
    "isolines",
]


def cusp_grid(lam_lo: float, lam_cusp: float, n: int) -> np.ndarray:
    """``n`` dampings from ``lam_lo`` to ``lam_cusp`` (both included), denser towards the cusp.

    λ = λ_c − (λ_c − λ_lo)(1 − t)², t uniform on [0, 1]: the two branches of a fold locus
    separate like (λ_c − λ)^{1/2} or faster near the cusp, so a uniform grid in t resolves it.
    """
    require(n >= 2, "n", n, "n >= 2", "damping grid of a locus")
    require(lam_cusp > lam_lo, "lam_cusp", lam_cusp, f"lam_cusp > lam_lo = {lam_lo}", "damping grid of a locus")
    t = np.linspace(0.0, 1.0, n)
    lam = lam_cusp - (lam_cusp - lam_lo) * (1.0 - t) ** 2
    lam[0] = lam_lo  # exactly, not up to round-off
    return lam


def sn_zone_closed(p: Params, lam) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper SN forcing A₁(λ) ≤ A₂(λ) of (16) at each damping ``lam`` (NaN where none).

    Between them (14) has three positive roots (three periodic solutions), outside one
    (section 3.1.1; the sign of the discriminant of (14)). At the cusp λ = λ_SN,cr (17)
    A₁ = A₂ = A_SN,cr (18).
    """
    lam = np.asarray(lam, dtype=float)
    lo, hi = np.full(lam.shape, np.nan), np.full(lam.shape, np.nan)
    for i, l in enumerate(lam.flat):
        A = sn_forcing_closed(p.replace(lam=float(l)))
        if A.size == 2:
            lo.flat[i], hi.flat[i] = A
    return lo, hi


@dataclass(frozen=True)
class Loci:
    """SN and Hopf loci of (11) on the (A, λ) plane at fixed (ε, σ, β, k).

    ``sn_lo``/``sn_hi`` (and ``hopf_lo``/``hopf_hi``) are the smaller/larger A of the two points
    at damping ``lam_sn[i]`` (``lam_hopf[i]``); ``lam_*`` run from the smallest damping to the
    last damping (found by bisection) at which the locus still has two points.
    """

    lam_sn: np.ndarray
    sn_lo: np.ndarray
    sn_hi: np.ndarray
    lam_hopf: np.ndarray
    hopf_lo: np.ndarray
    hopf_hi: np.ndarray


def lambda_where_locus_ends(
    points: Callable[[Params], tuple[np.ndarray, np.ndarray]], p: Params, lam_lo: float, lam_hi: float, xtol: float
) -> float:
    """Largest damping in [lam_lo, lam_hi] at which ``points(p)`` still returns two points (bisection).

    Returns ``lam_hi`` if there are two points there, ``nan`` if already fewer at ``lam_lo``.
    """
    count = lambda l: points(p.replace(lam=l))[0].size  # noqa: E731
    if count(lam_lo) < 2:
        return float("nan")
    if count(lam_hi) >= 2:
        return lam_hi
    lo, hi = lam_lo, lam_hi
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if count(mid) >= 2 else (lo, mid)
    return lo


def _locus(points, p: Params, lam_lo: float, lam_hi: float, n: int, xtol: float):
    lam_end = lambda_where_locus_ends(points, p, lam_lo, lam_hi, xtol)
    if not np.isfinite(lam_end):
        return np.empty(0), np.empty(0), np.empty(0)
    lam = cusp_grid(lam_lo, lam_end, n) if lam_end > lam_lo else np.array([lam_lo])
    lo, hi = np.empty(lam.size), np.empty(lam.size)
    for i, l in enumerate(lam):
        A = points(p.replace(lam=float(l)))[0]
        require(
            A.size == 2,
            "lam",
            float(l),
            "two locus points below the cusp",
            "SN/Hopf locus of (11)",
            f"found {A.size}: {A}; refine xtol or grid_points",
        )
        lo[i], hi[i] = A
    return lam, lo, hi


def loci_over_lambda(p: Params, lam_lo: float, lam_hi: float, n: int, grid_points: int, xtol: float = 1e-5) -> Loci:
    """Numerical SN (:func:`sn_points`) and Hopf (:func:`hopf_points`) loci of (11) for λ in [lam_lo, lam_hi].

    For each locus the damping at which its two points merge (the cusp, λ_SN,cr or λ_H,cr)
    is found by bisection to ``xtol`` on the number of points — not from (17) or (25) — and
    ``n`` dampings from ``lam_lo`` to it are sampled with :func:`cusp_grid`. ``grid_points`` is
    the branch grid of the root search (see :mod:`sloshrom.averaged.branch_scan`).
    """
    sn = lambda q: sn_points(q, grid_points)  # noqa: E731
    hopf = lambda q: hopf_points(q, grid_points)  # noqa: E731
    return Loci(*_locus(sn, p, lam_lo, lam_hi, n, xtol), *_locus(hopf, p, lam_lo, lam_hi, n, xtol))


def horn(lam: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One curve (A, λ) along the lower branch up to the cusp and back along the upper branch."""
    ok = np.isfinite(lo) & np.isfinite(hi)
    lam, lo, hi = lam[ok], lo[ok], hi[ok]
    return np.concatenate([lo, hi[::-1]]), np.concatenate([lam, lam[::-1]])


def critical_map(
    threshold: Callable[[Params], float], base: Params, sigma: np.ndarray, beta_bar: np.ndarray
) -> np.ndarray:
    """``threshold(base with σ, β = β̄/ε)`` on the grid ``sigma`` × ``beta_bar`` (shape (len(β̄), len(σ))).

    Where the threshold does not exist — the library raises :class:`ParameterError`, e.g. no
    saddle-node by (19), or σ = 1 — the entry is NaN (masked; the figures say so).
    """
    out = np.full((len(beta_bar), len(sigma)), np.nan)
    for i, bb in enumerate(beta_bar):
        for j, s in enumerate(sigma):
            try:
                out[i, j] = threshold(base.replace(sigma=float(s), beta=float(bb) / base.eps))
            except ParameterError:
                pass
    return out


def isolines(x: np.ndarray, y: np.ndarray, z: np.ndarray, level: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """Level curves z(x, y) = ``level`` (marching squares, contourpy) as a list of (x, y) polylines.

    NaN entries of ``z`` are masked: no curve crosses a masked cell.
    """
    gen = contourpy.contour_generator(x, y, np.ma.masked_invalid(z), line_type="Separate")
    return [(seg[:, 0].copy(), seg[:, 1].copy()) for seg in gen.lines(level)]
