"""The averaged system (11) against the full model (8), from the same initial state.

Section 4 compares "the analytical predictions of the modulation envelope of the averaged system
with numerical simulations of the full equations of motion (8)". Here both are integrated from one
state: the full model (5) (≡ (8) by (7)) by RK4 (:func:`~sloshrom.full.simulation.simulate`), the
averaged system (11) by DOP853 at rtol 1e-10 from the complex amplitudes (9) of the same initial
state. Compared is the envelope N = |φ₂| averaged over each forcing period (the mean removes the
fast e^{±2iτ} terms of (10) that (11) drops by construction), so the error

    e_n = |⟨N⟩_full(n) − ⟨N⟩_(11)(n)|,   n = forcing period,

measures what averaging misses, not the ripple it removes by design. The two *part* at the first
period that starts a run of at least ``persist`` periods with e_n > ``part_tol`` (config.yaml
``regimes: averaged_vs_full``); shorter excursions (an initial state off the slow manifold of (11)
gives one at the start) are reported by their maximum only. The fast ripple itself (max − min of N within a
period, full model) is reported as the scale of what (11) averages out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from ..model.equations_of_motion import state_uv_to_Xw
from ..model.params import Params, require
from ..full.simulation import SolverOptions, simulate
from ..averaged.slow_flow import averaged_rhs_real, complex_amplitudes, to_complex, to_real

__all__ = [
    "initial_amplitudes",
    "averaged_solution",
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
    """

    period: np.ndarray
    N_full: np.ndarray
    N_avg: np.ndarray
    ripple: np.ndarray
    error: np.ndarray
    part_period: float
    part_tol: float
    persist: int

    def summary(self) -> dict:
        """Scalars for tables: parting period, error before it, final error, median ripple."""
        before = self.error[: int(self.part_period)] if np.isfinite(self.part_period) else self.error
        return {
            "part_period": self.part_period,
            "max_error_before_part": float(before.max()) if before.size else float("nan"),
            "final_error": float(np.mean(self.error[-max(1, len(self.error) // 10) :])),
            "median_ripple": float(np.median(self.ripple)),
            "part_tol": self.part_tol,
            "persist": self.persist,
        }


def _first_run(mask: np.ndarray, length: int) -> float:
    """First index starting ``length`` consecutive True values of ``mask`` (NaN if none)."""
    run = 0
    for i, m in enumerate(mask):
        run = run + 1 if m else 0
        if run >= length:
            return float(i - length + 1)
    return float("nan")


def compare_averaged_full(
    p: Params,
    y0,
    periods: int,
    part_tol: float,
    persist: int = 20,
    options: SolverOptions | None = None,
    samples_per_period: int = 32,
) -> AveragingComparison:
    """Integrate (5) and (11) from ``y0`` over ``periods`` forcing periods and compare their envelopes.

    ``samples_per_period`` samples of each solution enter every period mean (rectangle rule on a
    uniform grid: exact for the trigonometric ripple of degree below it).
    """
    require(
        isinstance(periods, (int, np.integer)) and periods >= 1,
        "periods",
        periods,
        "an integer >= 1",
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
    )


def averaged_vs_full_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Workflow job (sloshrom.pipeline.jobs): :func:`compare_averaged_full` for every figure case
    (:func:`~sloshrom.studies.regime_cases.figure_cases`): the series of all cases and one summary row per case."""
    from .regime_cases import figure_cases

    reg = prm["regimes"]
    av = reg["averaged_vs_full"]
    options = SolverOptions(steps_per_period=reg["steps_per_period"], samples_per_period=1)
    series, summary = [], []
    for name, p, y0 in figure_cases(prm):
        c = compare_averaged_full(p, y0, av["periods"], av["part_tol"], av["persist"], options)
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
