"""Response regimes of the full model (5)/(8), read off the slow envelope N(τ) = |φ₂| of (9).

The paper names four kinds of response (sections 3.1–3.2.2): periodic (a fixed point of the
averaged flow (11)), weakly quasi-periodic (a small regular modulation born in a Hopf bifurcation,
3.2.1), the strongly modulated response (SMR: relaxation-type jumps between a low and a high
amplitude, 3.2.2) — and, when none of these fits, the response is called *irregular* here.

The classifier works on the envelope after a transient, sampled twice per forcing period: each
sample is the mean of N over half a period (the third harmonic of w puts a 2ω ripple on N; the mean
over a half period removes it). Its statistics (:data:`STAT_FIELDS`):

* ``depth`` D = (N_max − N_min)/(N_max + N_min) over the window, and ``depth_first`` /
  ``depth_second`` over its two halves (a decaying transient has D₂ ≪ D₁);
* the modulation cycles: a cycle is counted each time N rises from below mid − range/4 to above
  mid + range/4 (hysteresis, so ripple does not count); ``period`` is the mean cycle length in
  forcing periods, ``period_cv`` its coefficient of variation (regularity), ``peak_cv`` the
  spread of the cycle maxima relative to the range;
* ``slope_ratio`` = max|ΔN| / mean|ΔN| between samples: π/2 for a sinusoidal modulation, large
  when the amplitude jumps (relaxation);
* ``lle``, the largest Lyapunov exponent of (5) over the window (from the variational equation),
  when the envelope comes from a simulation.

Decision rule (thresholds in :class:`RegimeThresholds`, stated in config.yaml):

1. *periodic*: the stroboscopic state stopped moving (``converged``), or D < ``periodic_depth``,
   or D < ``decaying_depth`` while the modulation decays (D₂ < ``decay_ratio``·D₁);
2. *smr*: D ≥ ``smr_depth`` and ``slope_ratio`` ≥ ``smr_slope_ratio`` (deep modulation with jumps);
3. *irregular*: fewer than ``min_cycles`` cycles, or ``period_cv`` > ``max_period_cv``, or
   ``peak_cv`` > ``max_peak_cv``, or ``lle`` > ``chaos_lle``;
4. *weak-qp* otherwise (a sustained, regular modulation that is not deep or has no jumps).

A run whose state leaves every bounded region (``escaped``: |y|∞ > ESCAPE of
:mod:`sloshrom.full.simulation`, possible only for softening k < 0) has no envelope statistics; it is
labelled *irregular* and flagged ``escaped`` in the tables.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

import numba
import numpy as np

from ..model.params import Params, require
from .kernels import jit
from .simulation import ESCAPE, INFO_FIELDS, SolverOptions, envelope_run

__all__ = [
    "REGIMES",
    "STAT_FIELDS",
    "RegimeThresholds",
    "RegimeHorizon",
    "TABLE_FIELDS",
    "envelope_statistics",
    "is_settled",
    "classify_statistics",
    "regime_statistics",
    "regime_statistics_many",
    "classify_regime",
]

#: The four regime labels, in the order of the codes used in tables (0, 1, 2, 3).
REGIMES = ("periodic", "weak-qp", "smr", "irregular")

#: Envelope statistics returned by :func:`envelope_statistics` (see module docstring).
STAT_FIELDS = ("mean", "min", "max", "depth", "depth_first", "depth_second", "cycles", "period",
               "period_cv", "peak_cv", "slope_ratio")


@jit()
def _parabolic_peak(x, i):
    # vertex of the parabola through x[i-1], x[i], x[i+1] (a sampled maximum is biased low)
    if i <= 0 or i >= x.size - 1:
        return x[i]
    a, b, c = x[i - 1], x[i], x[i + 1]
    den = a - 2.0 * b + c
    if den >= 0.0:
        return b
    d = 0.5 * (a - c) / den
    return b - 0.25 * (a - c) * d


@jit()
def _envelope_stats(x, samples_per_period, out):
    m = x.size
    lo = np.inf
    hi = -np.inf
    s = 0.0
    for i in range(m):
        lo = min(lo, x[i])
        hi = max(hi, x[i])
        s += x[i]
    out[0] = s / m
    out[1] = lo
    out[2] = hi
    out[3] = (hi - lo) / (hi + lo) if hi + lo > 0.0 else 0.0
    h = m // 2
    for part in range(2):
        a = x[part * h:(part + 1) * h] if part == 0 else x[h:]
        pl = np.inf
        ph = -np.inf
        for i in range(a.size):
            pl = min(pl, a[i])
            ph = max(ph, a[i])
        out[4 + part] = (ph - pl) / (ph + pl) if ph + pl > 0.0 else 0.0
    rng = hi - lo
    mid = 0.5 * (hi + lo)
    up = mid + 0.25 * rng
    down = mid - 0.25 * rng
    # cycles: rises from below `down` to above `up`; the crossing time of `up` is interpolated
    times = np.empty(m)
    peaks = np.empty(m)
    nc = 0
    armed = False
    best = -1
    for i in range(m):
        if x[i] < down:
            if armed is False and nc > 0 and best >= 0:
                peaks[nc - 1] = _parabolic_peak(x, best)
            armed = True
            best = -1
        elif armed and x[i] > up and i > 0:
            frac = (up - x[i - 1]) / (x[i] - x[i - 1])
            times[nc] = i - 1 + frac
            nc += 1
            armed = False
            best = i
        if not armed and best >= 0 and x[i] > x[best]:
            best = i
    # the maximum of the last cycle is kept only if the envelope went down again after it
    n_peaks = nc - 1 if nc > 0 else 0
    out[6] = max(nc - 1, 0)
    if nc >= 3 and rng > 0.0:
        d = np.diff(times[:nc])
        out[7] = d.mean() / samples_per_period
        out[8] = d.std() / d.mean()
    else:
        out[7] = np.nan
        out[8] = np.nan
    if n_peaks >= 2 and rng > 0.0:
        out[9] = peaks[:n_peaks].std() / rng
    else:
        out[9] = np.nan
    sd = 0.0
    md = 0.0
    for i in range(m - 1):
        dd = abs(x[i + 1] - x[i])
        sd += dd
        md = max(md, dd)
    out[10] = md / (sd / (m - 1)) if sd > 0.0 else 0.0


def envelope_statistics(x, samples_per_period: int = 2) -> dict:
    """Statistics :data:`STAT_FIELDS` of an envelope series ``x`` sampled ``samples_per_period`` times
    per forcing period (see the module docstring for their definitions).

    ``x`` is any real series (the half-period means of N = |φ₂| (9) from a simulation, or a
    constructed test signal); it must have at least 8 finite samples.
    """
    x = np.ascontiguousarray(x, dtype=float)
    require(x.ndim == 1 and x.size >= 8 and bool(np.all(np.isfinite(x))), "x", f"array of shape {x.shape}",
            "a 1-D finite series of >= 8 samples", "envelope N(tau) = |phi_2|, eq. (9)")
    out = np.empty(len(STAT_FIELDS))
    _envelope_stats(x, samples_per_period, out)
    return dict(zip(STAT_FIELDS, out.tolist()))


@dataclass(frozen=True)
class RegimeThresholds:
    """Thresholds of the decision rule (module docstring).

    The defaults are the values of config.yaml (``regimes: thresholds:``), where each is justified;
    tests/full/test_regimes.py checks them on constructed signals and on the figure cases.
    """

    periodic_depth: float = 1e-3
    decaying_depth: float = 0.02
    decay_ratio: float = 0.5
    settle_ratio: float = 0.9
    smr_depth: float = 0.25
    smr_slope_ratio: float = 2.0
    min_cycles: int = 3
    max_period_cv: float = 0.1
    max_peak_cv: float = 0.1
    chaos_lle: float = 2e-3

    @classmethod
    def from_mapping(cls, d) -> "RegimeThresholds":
        names = {f.name for f in fields(cls)}
        unknown = set(d) - names
        require(not unknown, "thresholds", sorted(unknown), f"keys among {sorted(names)}", "RegimeThresholds")
        return cls(**dict(d))

    def as_dict(self) -> dict:
        return asdict(self)


def is_settled(stats: dict, converged: bool = False, thresholds: RegimeThresholds | None = None) -> bool:
    """Whether the window shows a stationary response: converged, or a modulation depth that is
    tiny or the same (within the factor ``settle_ratio``) in both halves of the window."""
    t = thresholds or RegimeThresholds()
    if converged or stats["depth"] < t.periodic_depth:
        return True
    d1, d2 = stats["depth_first"], stats["depth_second"]
    return bool(min(d1, d2) >= t.settle_ratio * max(d1, d2))


def classify_statistics(stats: dict, converged: bool = False, lle: float = np.nan,
                        thresholds: RegimeThresholds | None = None) -> str:
    """The regime label (one of :data:`REGIMES`) from envelope statistics, by the decision rule of the
    module docstring. ``lle`` = NaN (a constructed signal) skips the Lyapunov test."""
    t = thresholds or RegimeThresholds()
    D = stats["depth"]
    if converged or D < t.periodic_depth:
        return "periodic"
    if D < t.decaying_depth and stats["depth_second"] < t.decay_ratio * stats["depth_first"]:
        return "periodic"
    if D >= t.smr_depth and stats["slope_ratio"] >= t.smr_slope_ratio:
        return "smr"
    irregular = (not stats["cycles"] >= t.min_cycles
                 or not stats["period_cv"] <= t.max_period_cv
                 or not stats["peak_cv"] <= t.max_peak_cv
                 or (np.isfinite(lle) and lle > t.chaos_lle))
    return "irregular" if irregular else "weak-qp"


@dataclass(frozen=True)
class RegimeHorizon:
    """Horizon of a classification run.

    ``transient`` forcing periods are discarded and the statistics taken over the next ``window``
    periods; the run stops earlier once the stroboscopic state moves by less than ``tol`` per period
    (a T-periodic response). A run whose window is not settled (:func:`is_settled`) is continued
    from its final state for another transient + window, at most ``extensions`` times. Defaults
    as in config.yaml (``regimes: horizon:``), where they are justified.
    """

    transient: int = 600
    window: int = 600
    tol: float = 1e-9
    extensions: int = 2

    def __post_init__(self):
        require(isinstance(self.transient, int) and self.transient >= 0, "transient", self.transient,
                "an integer >= 0", "regime classification horizon")
        require(isinstance(self.window, int) and self.window >= 8, "window", self.window,
                "an integer >= 8", "regime classification horizon")
        require(self.tol > 0.0, "tol", self.tol, "tol > 0", "stroboscopic convergence test")
        require(isinstance(self.extensions, int) and self.extensions >= 0, "extensions", self.extensions,
                "an integer >= 0", "regime classification horizon")

    @property
    def periods(self) -> int:
        return self.transient + self.window

    @classmethod
    def from_mapping(cls, d) -> "RegimeHorizon":
        return cls(**dict(d))


@jit()
def _window_stats(rec, n, n_transient, out):
    # statistics of the window after the transient; a run that converged earlier is summarized
    # by its last 20 periods (a constant envelope: depth ~ 0)
    if n > n_transient and 2 * (n - n_transient) >= 8:
        _envelope_stats(rec[2 * n_transient:2 * n], 2, out)
    elif 2 * n >= 8:
        _envelope_stats(rec[max(0, 2 * n - 40):2 * n], 2, out)
    else:
        out[:] = np.nan


@jit(parallel=True)
def _statistics_many(Y0, P, spp, n_periods, n_transient, tol, info, stats):
    for j in numba.prange(Y0.shape[0]):
        rec = np.empty(2 * n_periods)
        envelope_run(Y0[j], spp, n_periods, n_transient, P[j, 0], P[j, 1], P[j, 2], P[j, 3], P[j, 4], P[j, 5],
                     tol, rec, info[j])
        _window_stats(rec, int(info[j, 0]), n_transient, stats[j])


#: Columns of the table returned by :func:`regime_statistics_many`.
TABLE_FIELDS = INFO_FIELDS + STAT_FIELDS + ("periods_total", "passes", "settled", "escaped", "regime")


def _escaped(state) -> bool:
    state = np.asarray(state, dtype=float)
    return bool(not np.all(np.isfinite(state)) or np.max(np.abs(state)) > ESCAPE)


def _rows_to_dicts(info, stats):
    return [dict(zip(INFO_FIELDS + STAT_FIELDS, np.concatenate([a, b]).tolist())) for a, b in zip(info, stats)]


def regime_statistics_many(P, Y0, horizon: RegimeHorizon | None = None, options: SolverOptions | None = None,
                           thresholds: RegimeThresholds | None = None):
    """Statistics and regime of many trajectories of (5), in parallel on all numba threads.

    Parameters
    ----------
    P : array (m, 6)
        Rows (ε, σ, β, k, λ, A), one per trajectory (field order of :class:`Params`); each
        distinct row is validated as a :class:`Params`.
    Y0 : array (m, 4)
        Initial states (u0, v0, du0, dv0) of (5) at τ = 0.

    Returns
    -------
    pandas.DataFrame with :data:`TABLE_FIELDS`: the final state, ``periods_run`` of the last
    pass, ``periods_total`` over all passes, ``lle`` and the statistics of the last window.
    """
    import pandas as pd

    from .simulation import check_initial_state

    horizon = horizon or RegimeHorizon()
    options = options or SolverOptions()
    t = thresholds or RegimeThresholds()
    Y0 = np.ascontiguousarray(check_initial_state(Y0, many=True).reshape(-1, 4))
    P = np.ascontiguousarray(np.asarray(P, dtype=float).reshape(-1, 6))
    require(P.shape[0] == Y0.shape[0], "P", P.shape, f"({Y0.shape[0]}, 6): one row per initial state",
            "regime_statistics_many")
    for q in {tuple(r) for r in P.tolist()}:
        Params(*q)
    m = Y0.shape[0]
    info = np.empty((m, len(INFO_FIELDS)))
    stats = np.empty((m, len(STAT_FIELDS)))
    total = np.zeros(m)
    passes = np.zeros(m, dtype=int)
    todo = np.arange(m)
    start = Y0
    for _ in range(horizon.extensions + 1):
        inf = np.empty((todo.size, len(INFO_FIELDS)))
        st = np.empty((todo.size, len(STAT_FIELDS)))
        # each pass starts at a period end, where the forcing phase is again 0: restarting at tau = 0 is exact
        _statistics_many(np.ascontiguousarray(start), np.ascontiguousarray(P[todo]), options.steps_per_period,
                         horizon.periods, horizon.transient, horizon.tol, inf, st)
        info[todo], stats[todo] = inf, st
        total[todo] += inf[:, 0]
        passes[todo] += 1
        rows = _rows_to_dicts(inf, st)
        again = np.array([not is_settled(r, bool(r["converged"]), t) and not _escaped(i[3:7])
                          for r, i in zip(rows, inf)], dtype=bool)
        todo = todo[again]
        if todo.size == 0:
            break
        start = info[todo, 3:7]
    rows = _rows_to_dicts(info, stats)
    df = pd.DataFrame(rows, columns=list(INFO_FIELDS + STAT_FIELDS))
    df["converged"] = df["converged"].astype(bool)
    df["periods_total"] = total.astype(int)
    df["passes"] = passes
    esc = [_escaped(i[3:7]) for i in info]
    df["settled"] = [e or is_settled(r, bool(r["converged"]), t) for r, e in zip(rows, esc)]
    df["escaped"] = esc
    df["regime"] = ["irregular" if e else classify_statistics(r, bool(r["converged"]), r["lle"], t)
                    for r, e in zip(rows, esc)]
    return df


def regime_statistics(p: Params, y0, horizon: RegimeHorizon | None = None, options: SolverOptions | None = None,
                      thresholds: RegimeThresholds | None = None) -> tuple[dict, np.ndarray]:
    """One trajectory of (5) from ``y0``: (its row of :func:`regime_statistics_many` as a dict,
    the envelope record). The record holds the half-period means of N = |φ₂| (9), two per forcing
    period, from τ = 0 to the end of the last pass."""
    from .simulation import check_initial_state

    horizon = horizon or RegimeHorizon()
    options = options or SolverOptions()
    t = thresholds or RegimeThresholds()
    y = check_initial_state(y0).astype(float)
    records = []
    total = 0
    info = np.empty(len(INFO_FIELDS))
    stats = np.empty(len(STAT_FIELDS))
    for k in range(horizon.extensions + 1):
        rec = np.empty(2 * horizon.periods)
        envelope_run(y, options.steps_per_period, horizon.periods, horizon.transient, p.eps, p.sigma, p.beta,
                     p.k, p.lam, p.A, horizon.tol, rec, info)
        n = int(info[0])
        _window_stats(rec, n, horizon.transient, stats)
        records.append(rec[:2 * n])
        total += n
        d = dict(zip(INFO_FIELDS + STAT_FIELDS, np.concatenate([info, stats]).tolist()))
        if is_settled(d, bool(d["converged"]), t) or _escaped(info[3:7]):
            break
        y = info[3:7].copy()
    d["converged"] = bool(d["converged"])
    esc = _escaped(info[3:7])
    d.update(periods_total=total, passes=k + 1, settled=esc or is_settled(d, d["converged"], t), escaped=esc,
             regime="irregular" if esc else classify_statistics(d, d["converged"], d["lle"], t))
    return d, np.concatenate(records)


def classify_regime(p: Params, y0, periods: int | None = None, thresholds: RegimeThresholds | None = None,
                    options: SolverOptions | None = None) -> str:
    """Regime of the full model (5) started at ``y0 = (u0, v0, du0, dv0)``: one of :data:`REGIMES`.

    ``periods`` = None uses the default :class:`RegimeHorizon` (transient, window, extensions of
    config.yaml); an integer N runs exactly N periods: transient N // 2, window N − N // 2, no
    extension.
    """
    if periods is None:
        horizon = RegimeHorizon()
    else:
        require(int(periods) == periods and periods >= 16, "periods", periods, "an integer >= 16",
                "classify_regime: transient + window of the full model (5)")
        periods = int(periods)
        horizon = RegimeHorizon(transient=periods // 2, window=periods - periods // 2, extensions=0)
    return regime_statistics(p, y0, horizon, options, thresholds)[0]["regime"]
