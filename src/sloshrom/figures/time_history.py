"""Time histories of the full model and their slow evolution on the SIM plane: Figs. 10–13, 14d, 15c.

Section 4 of the paper compares the slow dynamics predicted by the averaged system (11) and the
SIM (31) with simulations of the full equations of motion (8). :func:`time_history` integrates
(5) (equivalent to (8) by (7)) with :func:`~sloshrom.full.simulation.simulate`, and reduces the
trajectory to its slow part on the SIM plane (N, 4|C|²)
(:func:`~sloshrom.averaged.slow_invariant_manifold.trajectory_on_sim`); the steady states of (11)
(:func:`~sloshrom.averaged.fixed_points.fixed_points`) and the SIM (31) are added for reference.
:func:`time_history_series` turns it into the plotted series of one run (see
:mod:`sloshrom.figures.plotting`), :func:`draw_time_history` draws them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.params import Params, require
from ..averaged.fixed_points import FixedPoint, fixed_points
from .plotting import COLORS, LABELS, Series, draw
from ..full.simulation import SolverOptions, simulate
from ..averaged.slow_invariant_manifold import sim_curve, sim_curve_averaged, sim_plane, trajectory_on_sim

__all__ = ["TimeHistory", "time_history", "time_history_series", "draw_time_history", "sim_range"]


@dataclass(frozen=True)
class TimeHistory:
    """One run of (5): fast samples (τ, w), slow samples (τ_j, N_j, 4|C_j|²), steady states of (11)."""

    params: Params
    y0: tuple
    tau: np.ndarray
    w: np.ndarray
    t_slow: np.ndarray
    N: np.ndarray
    C4: np.ndarray
    fixed: list[FixedPoint]
    fixed_C4: np.ndarray


def time_history(p: Params, y0, periods: int, steps_per_period: int, samples_per_period: int,
                 slow_samples_per_period: int) -> TimeHistory:
    """Integrate (5) from ``y0 = (u0, v0, du0, dv0)`` over ``periods`` forcing periods (RK4, numba).

    ``w = u − v`` (7) is kept at ``samples_per_period`` samples per period; the slow evolution
    N = |⟨φ₂⟩|, 4|⟨C⟩|² (moving means over one period, see
    :func:`~sloshrom.averaged.slow_invariant_manifold.trajectory_on_sim`) at ``slow_samples_per_period``
    (a divisor of ``samples_per_period``).
    """
    require(isinstance(slow_samples_per_period, (int, np.integer)) and slow_samples_per_period >= 1
            and samples_per_period % slow_samples_per_period == 0, "slow_samples_per_period",
            slow_samples_per_period, f"a positive divisor of samples_per_period = {samples_per_period}",
            "subsampling of the period means")
    require(isinstance(periods, (int, np.integer)) and periods >= 1, "periods", periods, "an integer >= 1",
            "time history of (5)")
    r = simulate(p, y0, periods, SolverOptions(steps_per_period=steps_per_period,
                                               samples_per_period=samples_per_period))
    t, N, C4 = trajectory_on_sim(r, samples_per_period, samples_per_period // slow_samples_per_period)
    fps = fixed_points(p)
    fixed_C4 = np.array([sim_plane(p, f.phi1, f.phi2)[1] for f in fps])
    return TimeHistory(params=p, y0=tuple(float(v) for v in y0), tau=r.tau, w=r.w, t_slow=t, N=N, C4=C4,
                       fixed=fps, fixed_C4=fixed_C4)


def sim_range(th: TimeHistory, curve, n_points: int = 600, margin: float = 1.15) -> tuple[np.ndarray, np.ndarray]:
    """``curve(N)`` (a SIM) on 0 ≤ N ≤ N_top, with NaN where 4|C|² exceeds the plotted range.

    N_top and the cut are ``margin`` times the largest N and 4|C|² of the slow trajectory and
    of the steady states, so the curve spans the drawn window and no point lies outside it.
    """
    fixed_N = np.array([f.N for f in th.fixed])
    N_top = margin * max(np.max(th.N), np.max(fixed_N, initial=0.0))
    C_top = margin * max(np.max(th.C4), np.max(th.fixed_C4, initial=0.0))
    N = np.linspace(0.0, N_top, n_points)
    C = curve(N)
    keep = C <= C_top
    return np.where(keep, N, np.nan), np.where(keep, C, np.nan)


def time_history_series(th: TimeHistory, prefix: str) -> list[Series]:
    """Series of one run: panel ``prefix + "time"`` (w and N versus τ) and ``prefix + "sim"``
    (slow trajectory on (N, 4|C|²), the SIM (31), the slow manifold of (11) at the run's ε
    (:func:`~sloshrom.averaged.slow_invariant_manifold.sim_curve_averaged`), the steady states of (11):
    filled = stable)."""
    pt, ps = prefix + "time", prefix + "sim"
    p = th.params
    simN, simC = sim_range(th, lambda N: sim_curve(N, p.lam, p.k))
    avgN, avgC = sim_range(th, lambda N: sim_curve_averaged(N, p))
    out = [
        Series(pt, "w", th.tau, th.w, dict(color=COLORS["blue"], lw=0.25, label=r"$w(\tau)$, eq. (8)")),
        Series(pt, "N", th.t_slow, th.N, dict(color=COLORS["red"], lw=1.2,
                                             label=r"envelope $N = |\langle\varphi_2\rangle|$")),
        Series(ps, "SIM (31)", simN, simC, dict(color=COLORS["black"], lw=1.2, label=r"SIM (31), $\varepsilon \to 0$")),
        Series(ps, "SIM of (11)", avgN, avgC, dict(color=COLORS["grey"], lw=1.0, ls="--",
                                                   label=r"slow manifold of (11) at this $\varepsilon$")),
        Series(ps, "slow trajectory", th.N, th.C4, dict(color=COLORS["red"], lw=0.6,
                                                          label="simulation of (8), period means")),
    ]
    for stable in (True, False):
        sel = [i for i, f in enumerate(th.fixed) if f.stable == stable]
        if sel:
            out.append(Series(ps, "stable fixed points of (11)" if stable else "unstable fixed points of (11)",
                              [th.fixed[i].N for i in sel], th.fixed_C4[sel],
                              dict(ls="none", marker="o", ms=5, mec=COLORS["black"],
                                   mfc=COLORS["black"] if stable else "white",
                                   label=("stable" if stable else "unstable") + " periodic solution, (11)")))
    return out


def draw_time_history(ax_time, ax_sim, frame, series: list[Series], prefix: str, title: str = "") -> None:
    """Draw the two panels of one run from the figure table ``frame`` (see :mod:`sloshrom.figures.plotting`)."""
    draw(ax_time, frame, prefix + "time", series)
    draw(ax_sim, frame, prefix + "sim", series)
    ax_time.set_xlabel(LABELS["tau"])
    ax_time.set_ylabel(LABELS["w"] + r", $N$")
    ax_sim.set_xlabel(LABELS["N"])
    ax_sim.set_ylabel(LABELS["C2"])
    ax_time.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=1, fontsize=7, borderaxespad=0.2)
    ax_sim.legend(loc="best", fontsize=7, frameon=True, framealpha=0.9)
    if title:
        ax_time.set_title(title, loc="left")
