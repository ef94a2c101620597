"""Time histories of the full model and their slow evolution on the SIM plane: Figs. 10–13, 14d, 15c.

Section 4 of the paper compares the slow dynamics predicted by the averaged system (11) and the
SIM (31) with simulations of the full equations of motion (8). :func:`time_history` integrates
(5) (equivalent to (8) by (7)) with :func:`~sloshrom.full.simulation.simulate`, and reduces the
trajectory to its slow part on the SIM plane (N, 4|C|²)
(:func:`~sloshrom.averaged.slow_invariant_manifold.trajectory_on_sim`); the steady states of (11)
(:func:`~sloshrom.averaged.fixed_points.fixed_points`) and the SIM (31) are added for reference.
:func:`time_history_series` turns it into the plotted series of one run (see
:mod:`sloshrom.figures.plotting`), :func:`draw_time_history` draws them.

:func:`time_history_figure` is the whole figure of one notebook (Figs. 10–13, 14d, 15c): it runs
:func:`time_history` once per initial state, draws each run as one column (time history above, SIM
plane below), writes ``<output_stem>.png/.pdf/.csv`` and returns a :class:`TimeHistoryFigure`
(the runs, the plotted table, the figure and a printable summary).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from matplotlib.figure import Figure
import numpy as np
import pandas as pd

from ..model.params import Params, require
from ..averaged.fixed_points import FixedPoint, fixed_points
from .plotting import COLORS, LABELS, Preview, SavedFigure, Series, draw, figure, save_figure, series_frame
from ..full.simulation import SolverOptions, simulate
from ..averaged.slow_invariant_manifold import sim_curve, sim_curve_averaged, sim_plane, trajectory_on_sim

__all__ = [
    "TimeHistory",
    "time_history",
    "time_history_series",
    "draw_time_history",
    "sim_range",
    "TimeHistoryFigure",
    "time_history_figure",
]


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


def time_history(
    p: Params, y0, periods: int, steps_per_period: int, samples_per_period: int, slow_samples_per_period: int
) -> TimeHistory:
    """Integrate (5) from ``y0 = (u0, v0, du0, dv0)`` over ``periods`` forcing periods (RK4, numba).

    ``w = u − v`` (7) is kept at ``samples_per_period`` samples per period; the slow evolution
    N = |⟨φ₂⟩|, 4|⟨C⟩|² (moving means over one period, see
    :func:`~sloshrom.averaged.slow_invariant_manifold.trajectory_on_sim`) at ``slow_samples_per_period``
    (a divisor of ``samples_per_period``).
    """
    require(
        isinstance(slow_samples_per_period, (int, np.integer))
        and slow_samples_per_period >= 1
        and samples_per_period % slow_samples_per_period == 0,
        "slow_samples_per_period",
        slow_samples_per_period,
        f"a positive divisor of samples_per_period = {samples_per_period}",
        "subsampling of the period means",
    )
    require(
        isinstance(periods, (int, np.integer)) and periods >= 1,
        "periods",
        periods,
        "an integer >= 1",
        "time history of (5)",
    )
    r = simulate(
        p, y0, periods, SolverOptions(steps_per_period=steps_per_period, samples_per_period=samples_per_period)
    )
    t, N, C4 = trajectory_on_sim(r, samples_per_period, samples_per_period // slow_samples_per_period)
    fps = fixed_points(p)
    fixed_C4 = np.array([sim_plane(p, f.phi1, f.phi2)[1] for f in fps])
    return TimeHistory(
        params=p, y0=tuple(float(v) for v in y0), tau=r.tau, w=r.w, t_slow=t, N=N, C4=C4, fixed=fps, fixed_C4=fixed_C4
    )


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
        Series(
            pt,
            "N",
            th.t_slow,
            th.N,
            dict(color=COLORS["red"], lw=1.2, label=r"envelope $N = |\langle\varphi_2\rangle|$"),
        ),
        Series(ps, "SIM (31)", simN, simC, dict(color=COLORS["black"], lw=1.2, label=r"SIM (31), $\varepsilon \to 0$")),
        Series(
            ps,
            "SIM of (11)",
            avgN,
            avgC,
            dict(color=COLORS["grey"], lw=1.0, ls="--", label=r"slow manifold of (11) at this $\varepsilon$"),
        ),
        Series(
            ps,
            "slow trajectory",
            th.N,
            th.C4,
            dict(color=COLORS["red"], lw=0.6, label="simulation of (8), period means"),
        ),
    ]
    for stable in (True, False):
        sel = [i for i, f in enumerate(th.fixed) if f.stable == stable]
        if sel:
            out.append(
                Series(
                    ps,
                    "stable fixed points of (11)" if stable else "unstable fixed points of (11)",
                    [th.fixed[i].N for i in sel],
                    th.fixed_C4[sel],
                    dict(
                        ls="none",
                        marker="o",
                        ms=5,
                        mec=COLORS["black"],
                        mfc=COLORS["black"] if stable else "white",
                        label=("stable" if stable else "unstable") + " periodic solution, (11)",
                    ),
                )
            )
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


#: what the CSV header says the x and y of the two panels of a run are (``prefix + "time"``, ``prefix + "sim"``)
AXES_MEANING = {
    "time": (
        "tau, normalized time",
        "w = u - v (7) [series w]; envelope N = |<phi_2>|, one-period moving mean [series N]",
    ),
    "sim": (
        "N = |<phi_2>|",
        "4|C|^2, C = c21 <phi_1> + eps A/2 [slow trajectory, fixed points]; SIM (31) [series SIM (31)]",
    ),
}


@dataclass(frozen=True)
class TimeHistoryFigure:
    """What :func:`time_history_figure` made: the runs (by panel prefix), every plotted series, the
    table they were drawn from (= the CSV), the matplotlib figure and the paths PNG, PDF, CSV."""

    runs: dict[str, TimeHistory]
    series: list[Series]
    frame: pd.DataFrame
    figure: Figure
    paths: SavedFigure

    @property
    def preview(self) -> Preview:
        """The saved PNG as a notebook shows it (:class:`~sloshrom.figures.plotting.Preview`): display
        ``result.preview`` rather than ``result.figure``, which would draw the figure once more."""
        return self.paths.preview

    @property
    def summary(self) -> str:
        """Per run: the initial state, the steady states of (11) with their stability, and the
        envelope N over the last tenth of the run (min, max, final value)."""
        lines = []
        for pre, th in self.runs.items():
            lines.append(
                f"run {pre!r}: y0 = {th.y0}; steady states of (11): "
                + ", ".join(f"N = {f.N:.4f} ({'stable' if f.stable else 'unstable'})" for f in th.fixed)
            )
            last = th.N[-len(th.N) // 10 :]
            lines.append(
                f"   envelope N over the last 10% of the run: min {last.min():.4f}, "
                f"max {last.max():.4f}; final {th.N[-1]:.4f}"
            )
        return "\n".join(lines)


def _check_y0(prefix: str, y0) -> None:
    try:
        arr = np.asarray(y0, dtype=float)
    except (TypeError, ValueError):
        arr = None
    ok = arr is not None and arr.shape == (4,) and bool(np.all(np.isfinite(arr)))
    require(ok, f"y0 of run {prefix!r}", y0, "four finite numbers [u0, v0, du0/dtau, dv0/dtau]", "initial state of (5)")


def time_history_figure(
    p: Params,
    runs: Mapping[str, Sequence[float]],
    *,
    periods: int,
    steps_per_period: int,
    samples_per_period: int,
    slow_samples_per_period: int,
    title: str,
    output_stem,
    dpi: int,
    labels: Mapping[str, str] | None = None,
) -> TimeHistoryFigure:
    """Simulate, draw and save one time-history figure; the notebooks of Figs. 10–13, 14d, 15c call it.

    Parameters
    ----------
    p : Params
        The model parameters (ε, σ, β, k, λ, A), e.g. ``Params.from_mapping(...)`` of a config section.
    runs : mapping
        Panel prefix → initial state ``y0 = (u0, v0, du0/dτ, dv0/dτ)``, one column of the figure per
        run, in this order. The prefix names the run's two panels in the CSV (``prefix + "time"``,
        ``prefix + "sim"``): ``{"": y0}`` for a single run, ``{"a_": y0_a, "b_": y0_b}`` for two.
    periods, steps_per_period, samples_per_period, slow_samples_per_period : int
        As in :func:`time_history`, the same for every run.
    title : str
        The figure's name, e.g. ``"Fig. 13: strongly modulated response"``; the CSV header's first
        line is this title followed by the values of ``p``.
    output_stem : str or Path
        The figure is written to ``<output_stem>.png`` (``dpi``), ``.pdf`` and ``.csv``
        (:func:`~sloshrom.figures.plotting.save_figure`).
    dpi : int
        PNG resolution (>= 200).
    labels : mapping, optional
        Panel prefix → title of the run's column (drawn above its time-history panel); default none.

    Returns
    -------
    TimeHistoryFigure
        The runs, series, table, figure and paths. The figure is not managed by pyplot
        (:func:`~sloshrom.figures.plotting.figure`): a notebook shows the saved PNG by displaying
        ``.preview``.

    Raises
    ------
    ParameterError
        Naming the bad value: ``p`` not a :class:`Params`, no runs, a ``y0`` that is not four finite
        numbers, a label for an unknown run, an empty title, ``dpi`` < 200, or a numerical setting
        that :func:`time_history` rejects.
    """
    require(isinstance(p, Params), "p", p, "a sloshrom Params", "parameters (6) of the time history")
    require(
        isinstance(runs, Mapping) and len(runs) >= 1 and all(isinstance(k, str) for k in runs),
        "runs",
        runs,
        "a non-empty mapping panel prefix (str) -> y0",
        "time-history figure",
    )
    for pre, y0 in runs.items():
        _check_y0(pre, y0)
    labels = dict(labels or {})
    unknown = sorted(set(labels) - set(runs))
    require(
        not unknown,
        "labels",
        labels,
        f"keys among the run prefixes {list(runs)} (unknown: {unknown})",
        "time-history figure",
    )
    require(isinstance(title, str) and title != "", "title", title, "a non-empty string", "figure CSV header")
    require(
        isinstance(dpi, (int, np.integer)) and not isinstance(dpi, bool) and dpi >= 200,
        "dpi",
        dpi,
        "an integer >= 200",
        "figure output (PNG resolution)",
    )

    done = {
        pre: time_history(p, y0, periods, steps_per_period, samples_per_period, slow_samples_per_period)
        for pre, y0 in runs.items()
    }
    series = [x for pre, th in done.items() for x in time_history_series(th, pre)]
    frame = series_frame(series)
    ncols = len(done)
    fig, axes = figure(2, ncols, width=4.5 if ncols == 1 else 4.2 * ncols, height=5.4, squeeze=False)
    for j, pre in enumerate(done):
        draw_time_history(axes[0, j], axes[1, j], frame, series, pre, labels.get(pre, ""))
    meaning = {pre + panel: m for pre in done for panel, m in AXES_MEANING.items()}
    paths = save_figure(
        fig,
        frame,
        output_stem,
        dpi,
        title=f"{title}; eps = {p.eps}, k = {p.k}, sigma = {p.sigma}, beta = {p.beta}, lambda = {p.lam}, A = {p.A}",
        axes_meaning=meaning,
        notes=[
            f"RK4, {steps_per_period} steps per forcing period, {periods} periods; "
            f"w kept at {samples_per_period} samples per period",
            f"envelope and SIM-plane points: moving means of phi_1, phi_2 (9) over one forcing period, "
            f"{slow_samples_per_period} per period",
        ],
    )
    return TimeHistoryFigure(runs=done, series=series, frame=frame, figure=fig, paths=paths)
