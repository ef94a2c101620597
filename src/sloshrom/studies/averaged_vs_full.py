"""The averaged system (11) against the full model (8), from the same initial state.

Section 4 compares "the analytical predictions of the modulation envelope of the averaged system
with numerical simulations of the full equations of motion (8)". Here both are integrated from one
state: the full model (5) (≡ (8) by (7)) by RK4 (:func:`~sloshrom.full.simulation.simulate`), the
averaged system (11) by DOP853 at rtol 1e-10 from the complex amplitudes (9) of the same initial
state. Compared is the envelope N = |φ₂| averaged over each forcing period (the mean removes the
fast e^{±2iτ} terms of (10) that (11) drops by construction),

    N_full(n) = ⟨|φ₂|⟩_(8) over τ ∈ [2πn, 2π(n+1)),   N_avg(n) = ⟨|φ₂|⟩_(11) over the same period,

so that what is compared is what averaging misses, not the ripple it removes by design.

**The criterion** (:func:`envelope_agreement`, config.yaml ``regimes: averaged_vs_full``), one rule
for every case, over the P periods of the record:

1. *Transient* n_t (:func:`transient_length`): the full envelope has settled from the first period
   after which every running window of N_full — its mean and its range over w periods, w the
   modulation period of the final half of the record rounded up (1 for a stationary envelope) —
   lies within the band those running statistics span over the final half, widened by
   ``settle_tol``·rms(N_full over the final half). The transient is measured, not held against (11);
   it is at most P/2 by construction (every window inside the final half lies in the band), so at
   least half the record remains as the comparison window n ∈ [n_t, P). As a check against the
   model's own time scale, ``decay_periods`` = 1/(2π μ) is the e-folding time in periods of the
   slowest mode of the linearisation (22) of (11) at the stable fixed point the full envelope
   settles on (μ = smallest |Re| of its eigenvalues, of order ελ/2 — 0.002 to 0.03 at the figure
   cases — as the φ₁ mode is damped only through its O(ε) coupling to φ₂); NaN when the envelope
   modulates. The measured transients are 1.5 to 3.3 such times where the envelope decays onto its
   fixed point (Figs. 10, 11b, 12), 8 at Fig. 11a, whose envelope first lingers near the saddle of (11).
2. *Envelope error* over the window: e_L2 = ‖N_full − N_avg‖₂ / ‖N_full‖₂ (sums over the window's
   periods). It sees a constant offset, a wrong modulation depth and — unlike a pointwise threshold
   held for a number of periods — a phase drift of a modulation: two modulations of period T whose
   periods differ by δT drift by W·δT/T² cycles over W periods, and e_L2 grows with the drift.
3. *Modulation period* of each envelope over the window (:func:`modulation_period`): the mean
   spacing of its maxima (those of prominence at least half its range, located to a fraction of a
   period by a parabola through the three period means around each); NaN when the envelope is
   stationary (its range over the final half of the window at most ``stationary_tol``·rms: the
   state it keeps, not what is left of the transient), inf when it modulates with fewer than two
   maxima in the window. The error e_T = |T_avg − T_full| / T_full; 0 when both are stationary, inf
   when only one modulates (or a period cannot be measured).
4. *Verdict*: the envelope of (11) describes that of (8) when e_L2 ≤ ``l2_tol`` and e_T ≤
   ``period_tol``; ``describes_half`` / ``describes_double`` repeat it with both tolerances halved /
   doubled, so that a verdict that depends on the tolerance's constant can be marked fragile.

*Why these tolerances* (defaults l2_tol = period_tol = 0.1 = 2ε at ε = 0.05): first-order averaging,
the step from (10) to (11), promises an error O(ε) on times O(1/ε), and uniformly in time near a
hyperbolic stable fixed point of (11) (its attraction stops the error from growing); a relative error of the envelope
and of its modulation frequency of order ε is therefore all (11) can be asked for, and 2 stands for
the unknown constant of the O(ε). The promise is weaker here than the theorem's: the terms (11)
drops from (10) are O(1) in the φ₂ equation (the paper: "the averaging method cannot be considered
as rigorous"), and at the Fig. 6/8 set the effective small parameters εσ = εβ = 0.25; the half and
double verdicts show where that matters. For a modulated response the window is many times 1/ε,
so e_L2 ≤ l2_tol asks the two modulations to stay in phase over the whole window — the requirement
that the envelope of (11) describe the time history of (8), not only its period and depth.

The older pointwise rule is kept for the tables that read it: the two *part* at the first period
that starts a run of at least ``persist`` periods with |N_full − N_avg| > ``part_tol``. The fast
ripple itself (max − min of N within a period, full model) is reported as the scale of what (11)
averages out.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.signal import find_peaks

from ..model.equations_of_motion import state_uv_to_Xw
from ..model.params import Params, require
from ..full.simulation import SolverOptions, simulate
from ..averaged.fixed_points import fixed_points
from ..averaged.slow_flow import averaged_rhs_real, complex_amplitudes, to_complex, to_real

__all__ = [
    "initial_amplitudes",
    "averaged_solution",
    "EnvelopeCriterion",
    "modulation_period",
    "transient_length",
    "relative_l2_error",
    "period_error",
    "envelope_agreement",
    "fixed_point_decay_periods",
    "AveragingComparison",
    "compare_averaged_full",
    "averaged_vs_full_job",
]


def initial_amplitudes(p: Params, y0, tau: float = 0.0) -> tuple[complex, complex]:
    """(φ₁, φ₂) of (9) for the state ``y0 = (u, v, u̇, v̇)`` of (5) at time τ."""
    X, w, dX, dw = state_uv_to_Xw(np.asarray(y0, dtype=float), p.eps)
    phi1, phi2 = complex_amplitudes(tau, X, w, dX, dw)
    return complex(phi1), complex(phi2)


def averaged_solution(p: Params, phi0, tau, rtol: float = 1e-10) -> np.ndarray:
    """Solution (φ₁(τ), φ₂(τ)) of the averaged system (11) from ``phi0`` at τ = 0, at the times
    ``tau`` (increasing, from 0); DOP853 at ``rtol`` (atol = rtol·1e-2). Shape (2, len(tau)) complex."""
    tau = np.asarray(tau, dtype=float)
    require(
        tau.ndim == 1 and tau.size >= 1 and tau[0] >= 0 and bool(np.all(np.diff(tau) > 0)),
        "tau",
        f"array of shape {tau.shape}",
        "increasing times >= 0",
        "integration of the averaged system (11)",
    )
    sol = solve_ivp(
        averaged_rhs_real,
        (0.0, float(tau[-1])),
        to_real(phi0),
        args=(p,),
        method="DOP853",
        rtol=rtol,
        atol=rtol * 1e-2,
        t_eval=tau,
    )
    require(sol.success, "p", p, "parameters for which (11) can be integrated", "eq. (11)", sol.message)
    return to_complex(sol.y)


@dataclass(frozen=True)
class EnvelopeCriterion:
    """Tolerances of the envelope criterion (module docstring; config ``regimes: averaged_vs_full``).

    Attributes
    ----------
    l2_tol : float
        Largest relative L2 error ‖N_full − N_avg‖₂/‖N_full‖₂ over the window (default 2ε at ε = 0.05:
        first-order averaging is accurate to O(ε) over times O(1/ε)).
    period_tol : float
        Largest relative error |T_avg − T_full|/T_full of the modulation periods (same reason).
    settle_tol : float
        Relative widening (× rms of N_full over the final half) of the band of running statistics
        that ends the transient; a quarter of l2_tol, so that what is left of the transient in the
        window takes at most a quarter of the L2 budget.
    stationary_tol : float
        An envelope whose range over the window is at most this × its rms is stationary (no
        modulation): 1 %, well below l2_tol, so an ignored modulation cannot decide the verdict.
    """

    l2_tol: float = 0.1
    period_tol: float = 0.1
    settle_tol: float = 0.025
    stationary_tol: float = 0.01

    def __post_init__(self):
        for name in ("l2_tol", "period_tol", "settle_tol", "stationary_tol"):
            value = getattr(self, name)
            require(bool(np.isfinite(value)) and value > 0, name, value, f"{name} > 0", "envelope criterion")

    @classmethod
    def from_mapping(cls, m) -> EnvelopeCriterion:
        """The criterion from config section ``regimes: averaged_vs_full`` (other keys ignored)."""
        return cls(**{k: float(m[k]) for k in ("l2_tol", "period_tol", "settle_tol", "stationary_tol")})

    def describes(self, rel_l2: float, period_err: float, scale: float = 1.0) -> bool:
        """The verdict: e_L2 ≤ scale·l2_tol and e_T ≤ scale·period_tol (a NaN error fails)."""
        return bool(rel_l2 <= scale * self.l2_tol and period_err <= scale * self.period_tol)


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x)))) if x.size else float("nan")


def _is_stationary(x: np.ndarray, stationary_tol: float) -> bool:
    """Range of ``x`` at most ``stationary_tol`` × its rms (an empty or zero series is stationary)."""
    return bool(x.size == 0 or np.ptp(x) <= stationary_tol * _rms(x))


def modulation_period(N, stationary_tol: float) -> float:
    """Modulation period, in forcing periods, of the period means ``N`` of an envelope: the mean spacing
    of its maxima; NaN if the envelope is stationary, inf if it modulates with fewer than two maxima.

    Stationary: the range of the final half of ``N`` is at most ``stationary_tol`` × its rms — the state
    the envelope keeps decides, so that what is left of a decaying transient at the start of ``N`` does
    not count as a modulation. Maxima are those of prominence ≥ half the range (the slow modulation's,
    not a wiggle on it), each placed between samples by the parabola through its three period means;
    the spacing is (last − first)/(count − 1), so the placement error is divided by the cycle count.
    """
    x = np.asarray(N, dtype=float)
    if _is_stationary(x[x.size // 2 :], stationary_tol):
        return float("nan")
    peaks, _ = find_peaks(x, prominence=0.5 * np.ptp(x))
    if peaks.size < 2:
        return float("inf")
    ym, y0, yp = x[peaks - 1], x[peaks], x[peaks + 1]
    curv = ym - 2.0 * y0 + yp
    shift = np.where(curv < 0, 0.5 * (ym - yp) / np.where(curv < 0, curv, -1.0), 0.0)
    t = peaks + np.clip(shift, -0.5, 0.5)
    return float((t[-1] - t[0]) / (t.size - 1))


def _running_stats(x: np.ndarray, w: int) -> tuple[np.ndarray, np.ndarray]:
    """Mean and range of every window of ``w`` consecutive values of ``x`` (index: first value)."""
    v = np.lib.stride_tricks.sliding_window_view(x, w)
    return v.mean(axis=1), np.ptp(v, axis=1)


def transient_length(N_full, settle_tol: float, stationary_tol: float) -> int:
    """Periods n_t of the transient of the full model's period means ``N_full`` (module docstring, 1.).

    The reference is the final half of the record (P periods). Its running windows of w periods —
    w = ⌈modulation period of the reference⌉, 1 if it is stationary, P/8 if its period is longer than
    it shows — span a band of means and a band of ranges; both are widened by ``settle_tol`` × the rms
    of the reference. n_t is the first period after which every window starting at n ≥ n_t lies in
    both bands: from n_t on, the envelope is in the state it keeps to the end of the record, to within
    the tolerance. Windows inside the final half lie in the bands by construction, so n_t ≤ P/2.
    """
    x = np.asarray(N_full, dtype=float)
    P = x.size
    ref = x[P // 2 :]
    T = modulation_period(ref, stationary_tol)
    w = 1 if np.isnan(T) else (max(1, ref.size // 4) if np.isinf(T) else min(ref.size, int(np.ceil(T))))
    m, r = _running_stats(x, w)
    m_ref, r_ref = _running_stats(ref, w)
    tol = settle_tol * _rms(ref)
    inside = (m >= m_ref.min() - tol) & (m <= m_ref.max() + tol) & (r >= r_ref.min() - tol) & (r <= r_ref.max() + tol)
    outside = np.flatnonzero(~inside)
    return min(P // 2, int(outside[-1]) + 1) if outside.size else 0


def relative_l2_error(N_full, N_avg) -> float:
    """e_L2 = ‖N_full − N_avg‖₂ / ‖N_full‖₂ over the given periods (inf if N_full vanishes there)."""
    a, b = np.asarray(N_full, dtype=float), np.asarray(N_avg, dtype=float)
    norm = float(np.linalg.norm(a))
    return float(np.linalg.norm(a - b)) / norm if norm > 0 else float("inf")


def period_error(T_full: float, T_avg: float) -> float:
    """e_T = |T_avg − T_full|/T_full; 0 if both are stationary (NaN), inf if only one is or a period
    could not be measured (inf)."""
    stat_f, stat_a = np.isnan(T_full), np.isnan(T_avg)
    if stat_f and stat_a:
        return 0.0
    if stat_f or stat_a or not (np.isfinite(T_full) and np.isfinite(T_avg)):
        return float("inf")
    return abs(T_avg - T_full) / T_full


def envelope_agreement(N_full, N_avg, criterion: EnvelopeCriterion) -> dict:
    """The envelope criterion (module docstring) on the period means of (8) and (11): transient,
    window, e_L2, modulation periods, e_T, the drift in modulation cycles over the window, and the
    verdicts at the tolerances, at half and at double them."""
    Nf, Na = np.asarray(N_full, dtype=float), np.asarray(N_avg, dtype=float)
    require(
        Nf.shape == Na.shape and Nf.ndim == 1 and Nf.size >= 4,
        "N_full, N_avg",
        f"shapes {Nf.shape}, {Na.shape}",
        "two 1-D series of the same length >= 4",
        "envelope criterion",
    )
    c = criterion
    n_t = transient_length(Nf, c.settle_tol, c.stationary_tol)
    wf, wa = Nf[n_t:], Na[n_t:]
    e2 = relative_l2_error(wf, wa)
    Tf, Ta = modulation_period(wf, c.stationary_tol), modulation_period(wa, c.stationary_tol)
    eT = period_error(Tf, Ta)
    drift = wf.size * abs(1.0 / Ta - 1.0 / Tf) if np.isfinite(Tf) and np.isfinite(Ta) else float("nan")
    return {
        "transient_periods": n_t,
        "window_periods": int(wf.size),
        "rel_l2_error": e2,
        "mod_period_full": Tf,
        "mod_period_avg": Ta,
        "mod_period_error": eT,
        "phase_drift_cycles": float(drift),
        "l2_tol": c.l2_tol,
        "period_tol": c.period_tol,
        "describes": c.describes(e2, eT),
        "describes_half": c.describes(e2, eT, 0.5),
        "describes_double": c.describes(e2, eT, 2.0),
    }


def fixed_point_decay_periods(p: Params, N_settled: float, tol: float) -> float:
    """1/(2π μ): e-folding time, in forcing periods, of the slowest mode of the linearisation (22) of
    (11) at its stable fixed point with |φ₂₀| within ``tol`` of ``N_settled`` (μ: the smallest |Re|
    of its eigenvalues); NaN if there is none. The time scale the transient of a periodic response
    should be a few of."""
    near = [f for f in fixed_points(p) if f.stable and abs(f.N - N_settled) <= tol]
    if not near:
        return float("nan")
    f = min(near, key=lambda f: abs(f.N - N_settled))
    return float(1.0 / (2.0 * np.pi * np.min(np.abs(f.eigenvalues.real))))


@dataclass(frozen=True)
class AveragingComparison:
    """Period means of N = |φ₂| from the full model and from (11), one value per forcing period.

    Attributes
    ----------
    period : numpy.ndarray
        Forcing-period index n (the mean covers τ ∈ [2πn, 2π(n+1))).
    N_full, N_avg : numpy.ndarray
        ⟨|φ₂|⟩ over the period: full model (5)/(8), averaged system (11).
    ripple : numpy.ndarray
        max − min of |φ₂| within the period in the full model (what (11) averages out).
    error : numpy.ndarray
        |N_full − N_avg|.
    part_period : float
        First n starting a run of >= persist periods with error > part_tol (NaN: they never part).
    part_tol : float
    persist : int
    criterion : EnvelopeCriterion
        Tolerances of the envelope criterion (:func:`envelope_agreement`).
    decay_periods : float
        :func:`fixed_point_decay_periods` at the level the full envelope settles on (NaN: it modulates,
        or no stable fixed point of (11) lies within l2_tol of it).
    """

    period: np.ndarray
    N_full: np.ndarray
    N_avg: np.ndarray
    ripple: np.ndarray
    error: np.ndarray
    part_period: float
    part_tol: float
    persist: int
    criterion: EnvelopeCriterion = field(default_factory=EnvelopeCriterion)
    decay_periods: float = float("nan")

    def summary(self) -> dict:
        """Scalars for tables: the parting rule's (parting period, error before it, final error, median
        ripple) and the envelope criterion's (:func:`envelope_agreement`, with ``decay_periods``)."""
        before = self.error[: int(self.part_period)] if np.isfinite(self.part_period) else self.error
        return {
            "part_period": self.part_period,
            "max_error_before_part": float(before.max()) if before.size else float("nan"),
            "final_error": float(np.mean(self.error[-max(1, len(self.error) // 10) :])),
            "median_ripple": float(np.median(self.ripple)),
            "part_tol": self.part_tol,
            "persist": self.persist,
            **envelope_agreement(self.N_full, self.N_avg, self.criterion),
            "decay_periods": self.decay_periods,
        }


def _first_run(mask: np.ndarray, length: int) -> float:
    """First index starting ``length`` consecutive True values of ``mask`` (NaN if none)."""
    run = 0
    for i, m in enumerate(mask):
        run = run + 1 if m else 0
        if run >= length:
            return float(i - length + 1)
    return float("nan")


def _settled_decay_periods(p: Params, N_full: np.ndarray, c: EnvelopeCriterion) -> float:
    """:func:`fixed_point_decay_periods` at the mean of N_full after its transient, if that is stationary."""
    window = N_full[transient_length(N_full, c.settle_tol, c.stationary_tol) :]
    if not np.isnan(modulation_period(window, c.stationary_tol)):
        return float("nan")
    level = float(np.mean(window[window.size // 2 :]))
    return fixed_point_decay_periods(p, level, c.l2_tol * level)


def compare_averaged_full(
    p: Params,
    y0,
    periods: int,
    part_tol: float,
    persist: int = 20,
    options: SolverOptions | None = None,
    samples_per_period: int = 32,
    *,
    criterion: EnvelopeCriterion | None = None,
) -> AveragingComparison:
    """Integrate (5) and (11) from ``y0`` over ``periods`` forcing periods and compare their envelopes.

    ``samples_per_period`` samples of each solution enter every period mean (rectangle rule on a
    uniform grid: exact for the trigonometric ripple of degree below it). ``criterion``: tolerances of
    the envelope criterion (default :class:`EnvelopeCriterion`).
    """
    require(
        isinstance(periods, (int, np.integer)) and periods >= 4,
        "periods",
        periods,
        "an integer >= 4",
        "averaged-vs-full horizon",
    )
    require(part_tol > 0, "part_tol", part_tol, "part_tol > 0", "averaged-vs-full parting threshold")
    require(
        isinstance(persist, (int, np.integer)) and persist >= 1,
        "persist",
        persist,
        "an integer >= 1",
        "averaged-vs-full parting: periods the error must stay above part_tol",
    )
    criterion = criterion or EnvelopeCriterion()
    options = options or SolverOptions()
    opts = SolverOptions(options.steps_per_period, samples_per_period)
    r = simulate(p, y0, periods, opts)
    Nf = r.envelope()[:-1].reshape(periods, samples_per_period)
    phi = averaged_solution(p, initial_amplitudes(p, y0), r.tau[:-1])
    Na = np.abs(phi[1]).reshape(periods, samples_per_period)
    N_full, N_avg = Nf.mean(axis=1), Na.mean(axis=1)
    err = np.abs(N_full - N_avg)
    return AveragingComparison(
        period=np.arange(periods),
        N_full=N_full,
        N_avg=N_avg,
        ripple=Nf.max(axis=1) - Nf.min(axis=1),
        error=err,
        part_period=_first_run(err > part_tol, persist),
        part_tol=float(part_tol),
        persist=int(persist),
        criterion=criterion,
        decay_periods=_settled_decay_periods(p, N_full, criterion),
    )


def averaged_vs_full_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Workflow job (sloshrom.pipeline.jobs): :func:`compare_averaged_full` for every figure case
    (:func:`~sloshrom.studies.regime_cases.figure_cases`): the series of all cases and one summary row per
    case (the parting rule's columns and the envelope criterion's, :meth:`AveragingComparison.summary`)."""
    from .regime_cases import figure_cases

    reg = prm["regimes"]
    av = reg["averaged_vs_full"]
    criterion = EnvelopeCriterion.from_mapping(av)
    options = SolverOptions(steps_per_period=reg["steps_per_period"], samples_per_period=1)
    series, summary = [], []
    for name, p, y0 in figure_cases(prm):
        c = compare_averaged_full(p, y0, av["periods"], av["part_tol"], av["persist"], options, criterion=criterion)
        series.append(
            pd.DataFrame(
                {
                    "case": name,
                    "period": c.period,
                    "N_full": c.N_full,
                    "N_avg": c.N_avg,
                    "error": c.error,
                    "ripple": c.ripple,
                }
            )
        )
        summary.append({"case": name, **c.summary()})
    return pd.concat(series, ignore_index=True), pd.DataFrame(summary)
