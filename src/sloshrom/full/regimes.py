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

A run whose state leaves every bounded region (``escaped``: |y|∞ > :data:`ESCAPE`, or not finite; possible
only for softening k < 0, past the barrier of the coupling potential) is no response regime at all and has no
meaningful envelope statistics: it is labelled *escape* (before the rule above is applied) and flagged
``escaped`` in the tables.

How the trajectories are integrated (:func:`regime_statistics_many`): LANES trajectories at a time in one
compiled loop (:func:`_ensemble`) whose lane loops LLVM vectorizes (AVX-512 on the reference machine), each
lane doing the operations of one run, so the table is the same bit for bit as one run per trajectory
(:func:`envelope_run` is that kernel with one trajectory; tests/full/test_regimes.py); the transient is run
without the tangent vector, the window with it. Given :class:`KnownOrbits`, a run also stops — as converged,
rule 1 — once its stroboscopic state enters the attraction ball of a Floquet-stable orbit
(:func:`~sloshrom.full.periodic_orbits.attraction_ball`): from there it provably converges to that orbit,
and the ball is small enough that a later window would read periodic as well, so no label changes
(measured on every map and basin: benchmarks/compare_labels.py).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import NamedTuple

import numba
import numpy as np

from ..model.params import Params, require
from .jit import jit, kernel_clock
from .rk4 import rk4_step, rk4_tangent_step
from .simulation import SolverOptions, param_row

__all__ = [
    "REGIMES",
    "ESCAPE_LABEL",
    "STAT_FIELDS",
    "RegimeThresholds",
    "RegimeHorizon",
    "TABLE_FIELDS",
    "envelope_statistics",
    "is_settled",
    "classify_statistics",
    "regime_statistics",
    "regime_statistics_many",
    "envelope_run",
    "INFO_FIELDS",
    "ESCAPE",
    "classify_regime",
]

#: The regime labels, in the order of the codes used in tables (0 ... 4): the four responses of the decision
#: rule, then ``"escape"`` for an unbounded trajectory (module docstring).
REGIMES = ("periodic", "weak-qp", "smr", "irregular", "escape")

#: The label of a trajectory that escaped to infinity (|y|∞ > ESCAPE).
ESCAPE_LABEL = "escape"

#: Envelope statistics returned by :func:`envelope_statistics` (see module docstring).
STAT_FIELDS = (
    "mean",
    "min",
    "max",
    "depth",
    "depth_first",
    "depth_second",
    "cycles",
    "period",
    "period_cv",
    "peak_cv",
    "slope_ratio",
)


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
        a = x[part * h : (part + 1) * h] if part == 0 else x[h:]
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
    require(
        x.ndim == 1 and x.size >= 8 and bool(np.all(np.isfinite(x))),
        "x",
        f"array of shape {x.shape}",
        "a 1-D finite series of >= 8 samples",
        "envelope N(tau) = |phi_2|, eq. (9)",
    )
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


def classify_statistics(
    stats: dict, converged: bool = False, lle: float = np.nan, thresholds: RegimeThresholds | None = None
) -> str:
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
    irregular = (
        not stats["cycles"] >= t.min_cycles
        or not stats["period_cv"] <= t.max_period_cv
        or not stats["peak_cv"] <= t.max_peak_cv
        or (np.isfinite(lle) and lle > t.chaos_lle)
    )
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
        require(
            isinstance(self.transient, int) and self.transient >= 0,
            "transient",
            self.transient,
            "an integer >= 0",
            "regime classification horizon",
        )
        require(
            isinstance(self.window, int) and self.window >= 8,
            "window",
            self.window,
            "an integer >= 8",
            "regime classification horizon",
        )
        require(self.tol > 0.0, "tol", self.tol, "tol > 0", "stroboscopic convergence test")
        require(
            isinstance(self.extensions, int) and self.extensions >= 0,
            "extensions",
            self.extensions,
            "an integer >= 0",
            "regime classification horizon",
        )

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
        _envelope_stats(rec[2 * n_transient : 2 * n], 2, out)
    elif 2 * n >= 8:
        _envelope_stats(rec[max(0, 2 * n - 40) : 2 * n], 2, out)
    else:
        out[:] = np.nan


# --------------------------------------------------------------------------------------------
# The envelope-record integrator: what the classification needs, without storing whole trajectories.
# --------------------------------------------------------------------------------------------

#: Layout of the ``info`` row of a run of the envelope integrator (:func:`envelope_run`, one row per trajectory).
INFO_FIELDS = ("periods_run", "converged", "lle", "u", "v", "du", "dv")

#: A run stops when max(|u|, |v|, |u'|, |v'|) exceeds this: an unbounded response (escape over the
#: barrier of a softening potential, k < 0), not a regime of a bounded attractor.
ESCAPE = 1e6

#: Trajectories integrated together by :func:`_ensemble`, one SIMD lane each (an AVX-512 register holds 8
#: doubles; of 8, 16, 32 and 64 lanes, 32 measured fastest: 4-5x the scalar kernel's trajectories per second).
LANES = 32

#: rec values (two per period) kept from before a segment's first period: the stats of a run that
#: converges within 4 periods of a segment's start are taken over its last 20 periods (_window_stats)
TAIL = 40


class Segment(NamedTuple):
    """Periods ``n_start`` .. ``n_stop`` − 1 of a pass (:func:`_ensemble`): ``spp`` RK4 steps per period,
    the statistics' window from ``n_transient`` on, the stroboscopic tolerance ``tol``; ``tangent``: carry the
    Lyapunov tangent vector (the window); ``mode``: the test against known orbits (0 none, 1 stop, 2 record)."""

    spp: int
    n_start: int
    n_stop: int
    n_transient: int
    tol: float
    tangent: bool
    mode: int


class Balls(NamedTuple):
    """The attraction balls of :class:`KnownOrbits` as the kernel takes them: ``ids`` (m, K) rows of the
    ball arrays per trajectory (-1: none), centre ``y``, W⁻¹ = ``winv_re`` + i ``winv_im``, ``radius``,
    ``prefilter``, ``tags``."""

    ids: np.ndarray
    y: np.ndarray
    winv_re: np.ndarray
    winv_im: np.ndarray
    radius: np.ndarray
    prefilter: np.ndarray
    tags: np.ndarray


class Outputs(NamedTuple):
    """What :func:`_ensemble` writes, one row per trajectory: ``info`` (:data:`INFO_FIELDS`), ``stats``
    (:data:`STAT_FIELDS`), ``going`` (1: reached the segment's end without stopping), ``tails`` (its last
    TAIL rec values, for the next segment; read at load), ``hit`` (ball tag, period; -1: none) and
    ``record`` (the half-period means of N, (m, 2·periods); or (0, 0): not kept)."""

    info: np.ndarray
    stats: np.ndarray
    going: np.ndarray
    tails: np.ndarray
    hit: np.ndarray
    record: np.ndarray


#: Rows of the lanes' float array X (:class:`Lanes`): the state (u, v, u̇, v̇), the state at the period's start,
#: the tangent vector (a, b, ȧ, ḃ), the parameters ε, σ, β, k, λ, the envelope sums of the period's two halves,
#: the Lyapunov sum; and the rows of the integer array I: the trajectory, its period count, its end (0: going on,
#: 1: stopped, 2: stopped as converged).
_U, _V, _DU, _DV, _U0, _V0, _DU0, _DV0, _TA, _TB, _TDA, _TDB, _E, _S, _B, _K, _LM, _S1, _S2, _LOG = range(20)
_TRAJ, _NN, _END = 0, 1, 2


class Lanes(NamedTuple):
    """The LANES trajectories in flight in :func:`_ensemble`, lane l in column l: X (rows ``_U`` …), I (rows
    ``_TRAJ``, ``_NN``, ``_END``), the forcing table F[i, l] = εA cos(i·h/2), and the rec values R[l] (two per
    period). Plain arrays, which the per-lane code indexes without touching reference counts (per period and lane,
    that would cost as much as the RK4 steps at 16 steps per period)."""

    X: np.ndarray
    I: np.ndarray
    F: np.ndarray
    R: np.ndarray


@jit()
def _new_lanes(spp, n_stop):
    # empty lanes for a segment up to period n_stop with spp RK4 steps per period
    return Lanes(
        np.empty((20, LANES)),
        np.empty((3, LANES), np.int64),
        np.empty((2 * spp + 1, LANES)),
        np.empty((LANES, 2 * n_stop)),
    )


@jit(inline="always")
def _lane_load(g, l, j, src, n_start):
    # put trajectory j into lane l: its state, tangent vector (1, 0, 0, 0), parameters, forcing table eps*A*cos
    # (eps*A first, then the cos: one rounding order for every run) and the rec values of the periods before
    # n_start; src = (Y0, P, the cos table, the tails of the previous segment)
    Y0, P, ctab, tails = src
    X = g.X
    X[_U, l], X[_V, l], X[_DU, l], X[_DV, l] = Y0[j, 0], Y0[j, 1], Y0[j, 2], Y0[j, 3]
    X[_TA, l], X[_TB, l], X[_TDA, l], X[_TDB, l] = 1.0, 0.0, 0.0, 0.0
    X[_E, l], X[_S, l], X[_B, l], X[_K, l], X[_LM, l] = P[j, 0], P[j, 1], P[j, 2], P[j, 3], P[j, 4]
    X[_LOG, l] = 0.0
    for i in range(ctab.size):
        g.F[i, l] = P[j, 0] * P[j, 5] * ctab[i]
    for i in range(max(0, 2 * n_start - TAIL), 2 * n_start):
        g.R[l, i] = tails[j, i - (2 * n_start - TAIL)]
    g.I[_TRAJ, l] = j
    g.I[_NN, l] = n_start
    g.I[_END, l] = 0


@jit(inline="always")
def _lane_move(g, l, k):
    # lane k -> lane l (compaction: the active lanes stay 0 .. na-1, so the SIMD loops run over them only)
    for i in range(g.X.shape[0]):
        g.X[i, l] = g.X[i, k]
    for i in range(g.F.shape[0]):
        g.F[i, l] = g.F[i, k]
    for i in range(2 * g.I[_NN, k]):
        g.R[l, i] = g.R[k, i]
    for i in range(g.I.shape[0]):
        g.I[i, l] = g.I[i, k]


@jit()
def _advance_period(X, F, na, spp, tangent):
    # one forcing period of RK4 steps (5) of lanes 0 .. na-1, and of the tangent vector by the variational
    # equation if `tangent`; S1, S2 accumulate N = |phi_2| (9) at the step nodes of each half period
    U, V, DU, DV, TA, TB, TDA, TDB = X[_U], X[_V], X[_DU], X[_DV], X[_TA], X[_TB], X[_TDA], X[_TDB]
    E, S, B, K, LM, S1, S2 = X[_E], X[_S], X[_B], X[_K], X[_LM], X[_S1], X[_S2]
    U0, V0, DU0, DV0 = X[_U0], X[_V0], X[_DU0], X[_DV0]
    h = 2.0 * np.pi / spp
    half = spp // 2
    for l in range(na):
        U0[l], V0[l], DU0[l], DV0[l] = U[l], V[l], DU[l], DV[l]
        S1[l] = 0.0
        S2[l] = 0.0
    for s in range(spp):
        f0r = F[2 * s]
        fhr = F[2 * s + 1]
        f1r = F[2 * s + 2]
        acc = S1 if s < half else S2
        # two copies of one loop body (with and without the tangent vector), so that no branch is left
        # inside the vectorized lane loops
        if tangent:
            for l in range(na):
                u, v, du, dv = U[l], V[l], DU[l], DV[l]
                acc[l] += np.sqrt((du - dv) * (du - dv) + (u - v) * (u - v))
                coef = (E[l], S[l], B[l], K[l], LM[l])
                (U[l], V[l], DU[l], DV[l]), r = rk4_step((f0r[l], fhr[l], f1r[l]), h, (u, v, du, dv), coef)
                TA[l], TB[l], TDA[l], TDB[l] = rk4_tangent_step(r, h, (TA[l], TB[l], TDA[l], TDB[l]), coef)
        else:
            for l in range(na):
                u, v, du, dv = U[l], V[l], DU[l], DV[l]
                acc[l] += np.sqrt((du - dv) * (du - dv) + (u - v) * (u - v))
                coef = (E[l], S[l], B[l], K[l], LM[l])
                (U[l], V[l], DU[l], DV[l]), r = rk4_step((f0r[l], fhr[l], f1r[l]), h, (u, v, du, dv), coef)


@jit(inline="always")
def _in_ball(balls, j, y):
    # the index of the first ball of trajectory j holding the stroboscopic state y, in the norm
    # |W^-1 (y - y*)|_2 (checked only where the cheaper |y - y*|_inf < prefilter); -1 if none
    for t in range(balls.ids.shape[1]):
        b = balls.ids[j, t]
        if b < 0:
            break
        x0, x1, x2, x3 = y[0] - balls.y[b, 0], y[1] - balls.y[b, 1], y[2] - balls.y[b, 2], y[3] - balls.y[b, 3]
        if max(abs(x0), abs(x1), abs(x2), abs(x3)) >= balls.prefilter[b]:
            continue
        nz2 = 0.0
        for r in range(4):
            wr, wi = balls.winv_re[b, r], balls.winv_im[b, r]
            zr = wr[0] * x0 + wr[1] * x1 + wr[2] * x2 + wr[3] * x3
            zi = wi[0] * x0 + wi[1] * x1 + wi[2] * x2 + wi[3] * x3
            nz2 += zr * zr + zi * zi
        if nz2 < balls.radius[b] * balls.radius[b]:
            return b
    return -1


@jit()
def _period_ends(X, I, R, na, seg, balls, hit):
    # lanes 0 .. na-1 at their period end: the record of the two half periods, the tangent vector's
    # renormalization and Lyapunov sum, then the stopping tests, whose outcome goes to I[_END] (0: go on,
    # 1: stop, 2: stop as converged); one call per period, so that no reference count is touched per lane
    half = seg.spp // 2
    for l in range(na):
        n = I[_NN, l]
        R[l, 2 * n] = X[_S1, l] / half
        R[l, 2 * n + 1] = X[_S2, l] / (seg.spp - half)
        I[_NN, l] = n + 1
        if seg.tangent:
            a, b, da, db = X[_TA, l], X[_TB, l], X[_TDA, l], X[_TDB, l]
            nrm = np.sqrt(a * a + b * b + da * da + db * db)
            X[_LOG, l] += np.log(nrm)
            X[_TA, l], X[_TB, l], X[_TDA, l], X[_TDB, l] = a / nrm, b / nrm, da / nrm, db / nrm
        u, v, du, dv = X[_U, l], X[_V, l], X[_DU, l], X[_DV, l]
        scale = 1.0 + max(abs(u), abs(v), abs(du), abs(dv))
        move = max(abs(u - X[_U0, l]), abs(v - X[_V0, l]), abs(du - X[_DU0, l]), abs(dv - X[_DV0, l]))
        j = I[_TRAJ, l]
        if not np.isfinite(move) or scale > ESCAPE:
            I[_END, l] = 1
        elif move < seg.tol * scale:
            I[_END, l] = 2
        elif seg.mode > 0 and hit[j, 0] < 0:
            k = _in_ball(balls, j, (u, v, du, dv))
            if k >= 0:
                hit[j, 0] = balls.tags[k]
                hit[j, 1] = n + 1
                if seg.mode == 1:
                    I[_END, l] = 2


@jit(inline="always")
def _finish(X, I, R, l, seg, out):
    # the trajectory of lane l stopped or reached the segment's end: its info, and its window statistics if it
    # stopped or the window ended, else its last TAIL rec values for the next segment; its record if kept
    j = I[_TRAJ, l]
    nd = I[_NN, l]
    stop = I[_END, l] > 0
    info = out.info
    info[j, 0] = nd
    info[j, 1] = 1.0 if I[_END, l] == 2 else 0.0
    n_tan = nd - seg.n_transient
    info[j, 2] = X[_LOG, l] / (n_tan * 2.0 * np.pi) if (seg.tangent and n_tan > 0) else np.nan
    info[j, 3], info[j, 4], info[j, 5], info[j, 6] = X[_U, l], X[_V, l], X[_DU, l], X[_DV, l]
    if stop or seg.tangent:
        out.going[j] = 0
        _window_stats(R[l], nd, seg.n_transient, out.stats[j])
    else:
        out.going[j] = 1
        for i in range(TAIL):
            q = 2 * nd - TAIL + i
            out.tails[j, i] = R[l, q] if q >= 0 else np.nan
    if out.record.shape[0] > 0:
        for i in range(2 * seg.n_start, 2 * nd):
            out.record[j, i] = R[l, i]


@jit(nogil=True)
def _ensemble(J, Y0, P, seg, balls, out):
    """Periods seg.n_start .. seg.n_stop − 1 (:class:`Segment`) of the trajectories J (rows of Y0, P; Y0 is
    the state at period n_start), LANES at a time (:class:`Lanes`), each lane with the arithmetic of one run
    (RK4 steps (5), forcing products, record means, stopping tests, tangent renormalization), the lane loops
    vectorized by LLVM (no reduction across lanes, no reordering): a trajectory's bits do not depend on its
    lane or on the others. ``seg.tangent``: carry the Lyapunov tangent vector (the window; it starts at
    (1, 0, 0, 0) at n_start = n_transient). A trajectory that stops (converged, escaped) or reaches n_stop
    gets its row of ``out`` (:class:`Outputs`).

    Known orbits (:class:`Balls`): with ``seg.mode`` > 0 trajectory j is tested at each period end against the
    attraction balls of its orbits (:func:`_in_ball`); inside one, hit[j] = (its tag, the period) and, for
    mode 1, the run stops as converged (mode 2: only recorded, the run goes on)."""
    g = _new_lanes(seg.spp, seg.n_stop)
    X, I, R, hit = g.X, g.I, g.R, out.hit
    h = 2.0 * np.pi / seg.spp
    ctab = np.empty(2 * seg.spp + 1)
    for i in range(2 * seg.spp + 1):
        ctab[i] = np.cos(0.5 * h * i)
    src = (Y0, P, ctab, out.tails)
    nxt = 0
    na = 0
    while na < LANES and nxt < J.size:
        _lane_load(g, na, J[nxt], src, seg.n_start)
        nxt += 1
        na += 1
    while na > 0:
        _advance_period(X, g.F, na, seg.spp, seg.tangent)
        _period_ends(X, I, R, na, seg, balls, hit)
        # lanes whose run ended: their results, then refill or compact
        l = 0
        while l < na:
            if I[_END, l] == 0 and I[_NN, l] < seg.n_stop:
                l += 1
                continue
            _finish(X, I, R, l, seg, out)
            if nxt < J.size:
                _lane_load(g, l, J[nxt], src, seg.n_start)
                nxt += 1
                l += 1
            else:
                na -= 1
                if l < na:
                    _lane_move(g, l, na)  # lane na (its period end done) is looked at next, as lane l


def _ensemble_threads(J, Y0, P, seg: Segment, balls: Balls, out: Outputs) -> None:
    """:func:`_ensemble` on the trajectories J split in interleaved chunks, one per numba thread
    (``NUMBA_NUM_THREADS``), run in Python threads: the kernel releases the GIL (nogil), so no parallel
    (parfor) version has to be compiled. A trajectory's result does not depend on its chunk. Its wall time goes
    to :func:`~sloshrom.full.jit.kernel_clock`."""
    chunks = max(1, min(numba.get_num_threads(), -(-J.size // LANES)))
    with kernel_clock("regimes._ensemble"):
        if chunks == 1:
            _ensemble(J, Y0, P, seg, balls, out)
            return
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(chunks) as pool:
            for f in [
                pool.submit(_ensemble, np.ascontiguousarray(J[c::chunks]), Y0, P, seg, balls, out)
                for c in range(chunks)
            ]:
                f.result()


@dataclass(frozen=True)
class KnownOrbits:
    """Attraction balls of Floquet-stable orbits (:class:`~sloshrom.full.periodic_orbits.AttractionBall`) that
    the trajectories of :func:`regime_statistics_many` are tested against: a trajectory whose stroboscopic
    state enters one of its balls is on that orbit (it converges to it), so its run stops there as converged
    (``on_orbit`` = the ball's tag in the table).

    ``ids`` (m, K): for each trajectory the rows of the ball arrays it is tested against (-1: none);
    ``y`` (n, 4), ``winv`` (n, 4, 4) complex, ``radius``, ``prefilter`` (n,), ``tags`` (n,) int.
    """

    ids: np.ndarray
    y: np.ndarray
    winv: np.ndarray
    radius: np.ndarray
    prefilter: np.ndarray
    tags: np.ndarray

    @classmethod
    def none(cls, m: int) -> "KnownOrbits":
        """No ball for any of m trajectories."""
        return cls.build([[]] * m)

    def balls(self, rows=slice(None)) -> Balls:
        """The kernel's form (:class:`Balls`) for the trajectories ``rows``."""
        return Balls(
            np.ascontiguousarray(self.ids[rows]),
            self.y,
            self.winv.real.copy(),
            self.winv.imag.copy(),
            self.radius,
            self.prefilter,
            self.tags,
        )

    @classmethod
    def build(cls, balls_per_trajectory) -> "KnownOrbits":
        """From one list of (tag, ball) pairs per trajectory (the same list object may be shared by the
        trajectories of one parameter point; each distinct list is stored once)."""
        rows, index, ids = [], {}, []
        for lst in balls_per_trajectory:
            key = id(lst)
            if key not in index:
                index[key] = list(range(len(rows), len(rows) + len(lst)))
                rows.extend(lst)
            ids.append(index[key])
        K = max([1] + [len(i) for i in ids])
        out = np.full((len(ids), K), -1, dtype=np.int64)
        for r, i in enumerate(ids):
            out[r, : len(i)] = i
        if not rows:
            return cls(
                out,
                np.zeros((0, 4)),
                np.zeros((0, 4, 4), complex),
                np.zeros(0),
                np.zeros(0),
                np.zeros(0, dtype=np.int64),
            )
        return cls(
            out,
            np.array([b.y for _, b in rows], dtype=float),
            np.array([b.winv for _, b in rows]),
            np.array([b.radius for _, b in rows]),
            np.array([b.prefilter for _, b in rows]),
            np.array([t for t, _ in rows], dtype=np.int64),
        )


#: Columns of the table returned by :func:`regime_statistics_many`.
TABLE_FIELDS = INFO_FIELDS + STAT_FIELDS + ("periods_total", "passes", "settled", "escaped", "on_orbit", "regime")


def _escaped(state) -> bool:
    state = np.asarray(state, dtype=float)
    return bool(not np.all(np.isfinite(state)) or np.max(np.abs(state)) > ESCAPE)


def _rows_to_dicts(info, stats):
    return [dict(zip(INFO_FIELDS + STAT_FIELDS, np.concatenate([a, b]).tolist())) for a, b in zip(info, stats)]


def _one_pass(Y0, P, seg: Segment, balls: Balls, out: Outputs) -> None:
    """Every trajectory (rows of Y0, P) over one pass of ``seg.n_stop`` periods (:func:`_ensemble`): the
    transient (``seg.n_transient`` periods) without the tangent vector, then the survivors over the window
    with it. Fills ``out``."""
    J = np.arange(Y0.shape[0], dtype=np.int64)
    if seg.n_transient > 0:
        _ensemble_threads(J, Y0, P, seg._replace(n_start=0, n_stop=seg.n_transient, tangent=False), balls, out)
        J = np.nonzero(out.going)[0].astype(np.int64)
        Y0 = np.ascontiguousarray(out.info[:, 3:7]).copy()
    if J.size:
        _ensemble_threads(J, Y0, P, seg._replace(n_start=seg.n_transient, tangent=True), balls, out)


def _outputs(m: int, n_periods: int, hit: np.ndarray, record: bool) -> Outputs:
    """Empty :class:`Outputs` for m trajectories over a pass of ``n_periods``; the record only if ``record``."""
    return Outputs(
        np.empty((m, len(INFO_FIELDS))),
        np.empty((m, len(STAT_FIELDS))),
        np.zeros(m, dtype=np.int64),
        np.full((m, TAIL), np.nan),
        hit,
        np.empty((m, 2 * n_periods) if record else (0, 0)),
    )


def envelope_run(
    p: Params, y0, periods: int, transient: int = 0, tol: float = 1e-9, options: SolverOptions | None = None
) -> tuple[dict, np.ndarray]:
    """One run of (5) from ``y0`` at τ = 0: the ensemble kernel :func:`_ensemble` with one lane (every table
    of :func:`regime_statistics_many` holds the same bits). RK4 (:func:`~sloshrom.full.rk4.rk4_step`) with
    h = 2π/steps_per_period; per half period the mean of N = |φ₂| (9) over the step nodes goes to the record.
    Stops at the first period end n ≥ 1 where the stroboscopic state moved by less than tol·(1 + |y|∞) (a
    T-periodic response; tol < 0: never), or where the state left the bounded region (|y|∞ > ESCAPE or not
    finite), else after ``periods``. From period ``transient`` on, a tangent vector (a, b, ȧ, ḃ), started at
    (1, 0, 0, 0), is carried along by the variational equation of (5)
    (:func:`~sloshrom.full.rk4.rk4_tangent_step`) and renormalized each period; the largest Lyapunov exponent
    ``lle`` is the mean log growth per unit τ.

    Returns (the row :data:`INFO_FIELDS` + :data:`STAT_FIELDS` as a dict, the record up to the stop)."""
    from .simulation import check_initial_state, check_periods

    options = options or SolverOptions()
    y = np.ascontiguousarray(check_initial_state(y0).reshape(1, 4))
    check_periods(periods, "an integer >= 1", "envelope_run: periods of (5) from tau = 0", integer=True)
    out = _outputs(1, int(periods), np.full((1, 2), -1, dtype=np.int64), True)
    seg = Segment(options.steps_per_period, 0, int(periods), int(transient), float(tol), False, 0)
    _one_pass(y, param_row(p).reshape(1, 6), seg, KnownOrbits.none(1).balls(), out)
    return _rows_to_dicts(out.info, out.stats)[0], out.record[0, : 2 * int(out.info[0, 0])]


def _passes(
    P,
    Y0,
    horizon: RegimeHorizon,
    options: SolverOptions,
    thresholds: RegimeThresholds,
    known: KnownOrbits,
    mode: int,
    record: bool = False,
):
    """Passes of the horizon over every trajectory: a trajectory whose window is not settled (and that did not
    escape) is continued from its final state, at most ``horizon.extensions`` times; each pass starts at a
    period end, where the forcing phase is again 0, so restarting at τ = 0 is exact. Returns (info, stats of
    the last pass, periods_total, passes, hit, records: per trajectory the list of its passes' records if
    ``record``)."""
    m = Y0.shape[0]
    hit = np.full((m, 2), -1, dtype=np.int64)
    info = np.empty((m, len(INFO_FIELDS)))
    stats = np.empty((m, len(STAT_FIELDS)))
    total = np.zeros(m)
    passes = np.zeros(m, dtype=int)
    records = [[] for _ in range(m)]
    todo = np.arange(m)
    start = Y0
    seg = Segment(
        options.steps_per_period,
        0,
        horizon.periods,
        horizon.transient,
        horizon.tol,
        False,
        mode if known.y.shape[0] else 0,
    )
    for _ in range(horizon.extensions + 1):
        out = _outputs(todo.size, horizon.periods, np.ascontiguousarray(hit[todo]), record)
        _one_pass(np.ascontiguousarray(start), np.ascontiguousarray(P[todo]), seg, known.balls(todo), out)
        info[todo], stats[todo], hit[todo] = out.info, out.stats, out.hit
        total[todo] += out.info[:, 0]
        passes[todo] += 1
        for r, j in enumerate(todo if record else ()):
            records[j].append(out.record[r, : 2 * int(out.info[r, 0])])
        rows = _rows_to_dicts(out.info, out.stats)
        again = np.array(
            [
                not is_settled(r, bool(r["converged"]), thresholds) and not _escaped(i[3:7])
                for r, i in zip(rows, out.info)
            ],
            dtype=bool,
        )
        todo = todo[again]
        if todo.size == 0:
            break
        start = info[todo, 3:7]
    return info, stats, total, passes, hit, records


def regime_statistics_many(
    P,
    Y0,
    horizon: RegimeHorizon | None = None,
    options: SolverOptions | None = None,
    thresholds: RegimeThresholds | None = None,
    known: KnownOrbits | None = None,
    mode: int = 1,
):
    """Statistics and regime of many trajectories of (5), in parallel on all numba threads.

    Parameters
    ----------
    P : array (m, 6)
        Rows (ε, σ, β, k, λ, A), one per trajectory (field order of :class:`Params`); each
        distinct row is validated as a :class:`Params`.
    Y0 : array (m, 4)
        Initial states (u0, v0, du0, dv0) of (5) at τ = 0.
    known : KnownOrbits, optional
        Attraction balls of stable orbits to test each trajectory against: a run that enters one stops
        there, converged (``mode`` = 1), or only records it and goes on (``mode`` = 2: the check that the
        stop changes no label, benchmarks/regimes.py).

    Returns
    -------
    pandas.DataFrame with :data:`TABLE_FIELDS`: the final state, ``periods_run`` of the last
    pass, ``periods_total`` over all passes, ``lle`` and the statistics of the last window,
    ``on_orbit`` (tag of the ball entered, -1 if none; with ``mode`` = 2 also ``on_orbit_period``, the
    period of the pass at which it entered).

    The trajectories are integrated LANES at a time in one compiled loop (:func:`_ensemble`): without
    ``known`` the table is the same, bit for bit, as one :func:`regime_statistics` call per trajectory.
    """
    import pandas as pd

    from .simulation import check_initial_state

    t = thresholds or RegimeThresholds()
    Y0 = np.ascontiguousarray(check_initial_state(Y0, many=True).reshape(-1, 4))
    P = np.ascontiguousarray(np.asarray(P, dtype=float).reshape(-1, 6))
    require(
        P.shape[0] == Y0.shape[0],
        "P",
        P.shape,
        f"({Y0.shape[0]}, 6): one row per initial state",
        "regime_statistics_many",
    )
    for q in {tuple(r) for r in P.tolist()}:
        Params(*q)
    m = Y0.shape[0]
    require(mode in (1, 2), "mode", mode, "1 (stop in a ball) or 2 (record only)", "regime_statistics_many")
    known = known if known is not None else KnownOrbits.none(m)
    require(known.ids.shape[0] == m, "known", known.ids.shape, f"ids for {m} trajectories", "regime_statistics_many")
    info, stats, total, passes, hit, _ = _passes(
        P, Y0, horizon or RegimeHorizon(), options or SolverOptions(), t, known, mode
    )
    rows = _rows_to_dicts(info, stats)
    df = pd.DataFrame(rows, columns=list(INFO_FIELDS + STAT_FIELDS))
    df["converged"] = df["converged"].astype(bool)
    df["periods_total"] = total.astype(int)
    df["passes"] = passes
    esc = [_escaped(i[3:7]) for i in info]
    df["settled"] = [e or is_settled(r, bool(r["converged"]), t) for r, e in zip(rows, esc)]
    df["escaped"] = esc
    df["on_orbit"] = hit[:, 0]
    if mode == 2:
        df["on_orbit_period"] = hit[:, 1]
    df["regime"] = [
        ESCAPE_LABEL if e else classify_statistics(r, bool(r["converged"]), r["lle"], t) for r, e in zip(rows, esc)
    ]
    return df


def regime_statistics(
    p: Params,
    y0,
    horizon: RegimeHorizon | None = None,
    options: SolverOptions | None = None,
    thresholds: RegimeThresholds | None = None,
) -> tuple[dict, np.ndarray]:
    """One trajectory of (5) from ``y0``: (its row of :func:`regime_statistics_many` as a dict,
    the envelope record). The record holds the half-period means of N = |φ₂| (9), two per forcing
    period, from τ = 0 to the end of the last pass."""
    from .simulation import check_initial_state

    t = thresholds or RegimeThresholds()
    y = check_initial_state(y0).reshape(1, 4)
    info, stats, total, passes, _, records = _passes(
        param_row(p).reshape(1, 6),
        y,
        horizon or RegimeHorizon(),
        options or SolverOptions(),
        t,
        KnownOrbits.none(1),
        1,
        True,
    )
    d = _rows_to_dicts(info, stats)[0]
    d["converged"] = bool(d["converged"])
    esc = _escaped(info[0, 3:7])
    d.update(
        periods_total=int(total[0]),
        passes=int(passes[0]),
        settled=esc or is_settled(d, d["converged"], t),
        escaped=esc,
        regime=ESCAPE_LABEL if esc else classify_statistics(d, d["converged"], d["lle"], t),
    )
    return d, np.concatenate(records[0])


def classify_regime(
    p: Params,
    y0,
    periods: int | None = None,
    thresholds: RegimeThresholds | None = None,
    options: SolverOptions | None = None,
) -> str:
    """Regime of the full model (5) started at ``y0 = (u0, v0, du0, dv0)``: one of :data:`REGIMES`.

    ``periods`` = None uses the default :class:`RegimeHorizon` (transient, window, extensions of
    config.yaml); an integer N runs exactly N periods: transient N // 2, window N − N // 2, no
    extension.
    """
    if periods is None:
        horizon = RegimeHorizon()
    else:
        from .simulation import check_periods

        allowed, equation = "an integer >= 16", "classify_regime: transient + window of the full model (5)"
        check_periods(periods, allowed, equation, integer=True)  # before int(): NaN would fail bare there
        require(periods >= 16, "periods", periods, allowed, equation)
        periods = int(periods)
        horizon = RegimeHorizon(transient=periods // 2, window=periods - periods // 2, extensions=0)
    return regime_statistics(p, y0, horizon, options, thresholds)[0]["regime"]
