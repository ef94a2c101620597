"""Averaged system (11) vs full model (8) from the same initial state."""

import numpy as np
import pytest

from sloshrom import ParameterError, Params, fixed_points
from sloshrom.studies.averaged_vs_full import (
    EnvelopeCriterion,
    averaged_solution,
    compare_averaged_full,
    envelope_agreement,
    initial_amplitudes,
    modulation_period,
    period_error,
    relative_l2_error,
    transient_length,
)
from sloshrom.full.simulation import state_from_amplitudes

from conftest import FIG8, FIG13


def test_initial_amplitudes_invert_state_from_amplitudes():
    y = state_from_amplitudes(FIG8, 0.2 + 0.3j, -0.5 + 0.1j)
    a, b = initial_amplitudes(FIG8, y)
    assert abs(a - (0.2 + 0.3j)) < 1e-14 and abs(b - (-0.5 + 0.1j)) < 1e-14


def test_averaged_solution_stays_on_a_fixed_point():
    p = FIG8.replace(lam=0.6, A=1.0)
    f = fixed_points(p)[0]
    phi = averaged_solution(p, (f.phi1, f.phi2), np.linspace(0, 200, 11))
    assert np.max(np.abs(phi[1] - f.phi2)) < 1e-8


def test_averaging_error_vanishes_with_the_small_terms():
    """eps = 1e-3, k = 0: what (11) drops are the non-resonant e^{-2i tau} terms of (10), the largest
    being the damping term lam/2 conj(phi_2) e^{-2i tau}; the period-mean error of N must shrink
    in proportion to lam (measured ratio 9.7 for lam 0.01 -> 0.001; 7.5 for 0.1 -> 0.01, not yet
    asymptotic) and the two never part."""
    errs = []
    for lam in (0.01, 0.001):
        p = Params(eps=1e-3, sigma=0.0, beta=0.0, k=0.0, lam=lam, A=1.0)
        c = compare_averaged_full(p, (0, 0, 0.3, 0), 200, part_tol=0.05)
        assert np.isnan(c.part_period)
        errs.append(c.error.max())
    assert errs[0] < 0.005 and 8 < errs[0] / errs[1] < 12


def test_fig10_periodic_case_converges_to_the_same_state():
    c = compare_averaged_full(FIG8.replace(lam=0.6, A=1.0), (0, 0, 0, 0), 600, part_tol=0.1)
    s = c.summary()
    assert np.isnan(s["part_period"]) and s["final_error"] < 0.01


def test_parting_is_detected_for_fig13():
    """SMR: (11) and (8) both modulate, with different timing; they part and stay apart."""
    c = compare_averaged_full(FIG13, (0.29, -0.5, 0.9, -0.15), 400, part_tol=0.1)
    assert np.isfinite(c.part_period) and c.part_period < 400
    # the envelope criterion: both modulate, with periods within period_tol, but their phases drift apart
    s = c.summary()
    assert np.isfinite(s["mod_period_full"]) and np.isfinite(s["mod_period_avg"])
    assert s["phase_drift_cycles"] > 1 and s["rel_l2_error"] > s["l2_tol"] and not s["describes"]


def test_bad_arguments():
    with pytest.raises(ParameterError, match="part_tol"):
        compare_averaged_full(FIG13, (0, 0, 0, 0), 10, part_tol=0.0)
    with pytest.raises(ParameterError, match="tau"):
        averaged_solution(FIG13, (0j, 0j), np.array([1.0, 0.5]))


def test_figure_cases_are_the_time_history_figures():
    from sloshrom import Params
    from sloshrom.studies.regime_cases import FIGURE_CASE_SECTIONS, figure_cases

    from conftest import CONFIG

    cases = figure_cases(CONFIG)
    assert [c[0] for c in cases] == ["fig10", "fig11a", "fig11b", "fig12", "fig13", "fig14d", "fig15c"]
    assert FIGURE_CASE_SECTIONS == ("fig10", "fig11", "fig12", "fig13", "fig14d", "fig15c")
    by_name = {n: (p, y0) for n, p, y0 in cases}
    assert by_name["fig11b"] == (Params.from_mapping(CONFIG["fig11"]), CONFIG["fig11"]["y0_b"])
    assert by_name["fig13"][0] == Params(eps=0.05, sigma=0.0, beta=1.0, k=4 / 3, lam=0.2, A=0.3)


# --- the envelope criterion: transient, relative L2 error, modulation periods, one verdict ---------------

CRIT = EnvelopeCriterion()
SUMMARY_COLUMNS = {
    "transient_periods",
    "window_periods",
    "rel_l2_error",
    "mod_period_full",
    "mod_period_avg",
    "mod_period_error",
    "l2_tol",
    "period_tol",
    "describes",
    "describes_half",
    "describes_double",
}


def _beats(T, periods, mean=0.5, amp=0.2):
    n = np.arange(periods)
    return mean + amp * np.sin(2 * np.pi * n / T)


def test_a_transient_is_measured_and_not_counted():
    """A step transient (N_full 0.3 above its final value for 30 periods, the same as N_avg after): the
    transient is exactly those 30 periods and the error after it is 0, although the pointwise error
    reached 0.3 — three times l2_tol."""
    n = np.arange(300)
    N_avg = np.full(n.size, 0.5)
    N_full = N_avg + np.where(n < 30, 0.3, 0.0)
    a = envelope_agreement(N_full, N_avg, CRIT)
    assert a["transient_periods"] == 30 and a["window_periods"] == 270
    assert a["rel_l2_error"] == 0.0 and a["mod_period_error"] == 0.0
    assert np.isnan(a["mod_period_full"]) and np.isnan(a["mod_period_avg"])
    assert a["describes"] and a["describes_half"] and a["describes_double"]


def test_an_exponential_transient_ends_where_it_falls_below_the_settle_tolerance():
    """N = 0.5 + 0.3 e^{-n/20} cos(2πn/9): the band of the stationary final half is 0.5 ± settle_tol·0.5, which
    the decaying envelope enters for good before n = 20 ln(0.3/(settle_tol·0.5)) = 63.6."""
    n = np.arange(400)
    N_full = 0.5 + 0.3 * np.exp(-n / 20) * np.cos(2 * np.pi * n / 9)
    n_t = transient_length(N_full, CRIT.settle_tol, CRIT.stationary_tol)
    bound = 20 * np.log(0.3 / (CRIT.settle_tol * 0.5))
    assert bound - 9 <= n_t <= bound + 1  # the cosine lets the last excursion fall up to one of its periods early
    # what is left of the transient in the window is within the settle band
    assert np.max(np.abs(N_full[n_t:] - 0.5)) <= CRIT.settle_tol * 0.5 + 1e-12
    # capped so that at least half the record remains, even if the record never settles
    drift = np.linspace(0.2, 1.0, 400)
    assert transient_length(drift, CRIT.settle_tol, CRIT.stationary_tol) <= 200


def test_a_growing_modulation_is_transient_although_its_mean_has_settled():
    """A beat of period 7 about a fixed mean whose depth grows linearly to its final 0.2 over 100 periods: the
    running mean is settled from the start, the running range only once the depth is within settle_tol·rms
    of its final value (at 100 (1 - settle_tol·rms/0.4) periods, less one window)."""
    n = np.arange(500)
    N_full = 0.5 + 0.2 * np.minimum(n / 100, 1.0) * np.sin(2 * np.pi * n / 7)
    n_t = transient_length(N_full, CRIT.settle_tol, CRIT.stationary_tol)
    rms = np.sqrt(np.mean(N_full[250:] ** 2))
    assert 100 * (1 - CRIT.settle_tol * rms / 0.4) - 8 <= n_t <= 100


def test_modulation_periods_7_and_7_7_differ_by_a_tenth():
    a = envelope_agreement(_beats(7.0, 600), _beats(7.7, 600), CRIT)
    assert a["transient_periods"] <= 7
    assert abs(a["mod_period_full"] - 7.0) < 0.01 and abs(a["mod_period_avg"] - 7.7) < 0.01
    assert abs(a["mod_period_error"] - 0.1) < 0.002
    # the envelopes run out of phase within a few cycles: the L2 error is of the order of the modulation
    assert a["rel_l2_error"] > 0.3 and not a["describes"]


def test_phase_drift_fails_although_the_error_is_small_at_first_and_the_period_is_right():
    """Periods 7 and 7.07 (1 %, within period_tol): over 1000 periods the averaged modulation gains
    1000 (1/7 - 1/7.07) = 1.41 cycles. The pointwise error stays below 0.05 for the first 25 periods, and
    it never exceeds 0.1 for 20 periods in a row (it swings with the modulation), so the parting rule
    never fires; the L2 error over the window sees the drift."""
    Nf, Na = _beats(7.0, 1000), _beats(7.07, 1000)
    err = np.abs(Nf - Na)
    assert err[:25].max() < 0.05
    runs = np.diff(np.flatnonzero(np.diff(np.r_[0, err > 0.1, 0])))[::2]
    assert runs.max() < 20  # the 0.1-for-20-periods rule cannot see it
    a = envelope_agreement(Nf, Na, CRIT)
    assert a["mod_period_error"] < 0.02 and abs(a["phase_drift_cycles"] - 1.414) < 0.02
    assert a["rel_l2_error"] > 0.2 and not a["describes"] and not a["describes_double"]


def test_a_modulation_against_a_stationary_envelope_fails_on_the_period():
    """(11) beating with range 0.1 on a stationary N_full: the L2 error 0.07 is within l2_tol, but only one
    modulates, so the period error is inf and the envelope of (11) does not describe that of (8)."""
    Nf = np.full(500, 0.5)
    a = envelope_agreement(Nf, _beats(7.0, 500, amp=0.05), CRIT)
    assert a["rel_l2_error"] < CRIT.l2_tol
    assert np.isnan(a["mod_period_full"]) and abs(a["mod_period_avg"] - 7.0) < 0.01
    assert a["mod_period_error"] == np.inf and not a["describes"] and not a["describes_double"]


def test_halving_and_doubling_the_tolerances_marks_a_fragile_verdict():
    Nf = np.full(200, 0.5)
    a = envelope_agreement(Nf, 1.15 * Nf, CRIT)  # a constant offset: e_L2 0.15
    assert abs(a["rel_l2_error"] - 0.15) < 1e-12
    assert (a["describes_half"], a["describes"], a["describes_double"]) == (False, False, True)
    b = envelope_agreement(Nf, 1.07 * Nf, CRIT)  # e_L2 0.07: holds, but not at half the tolerance
    assert (b["describes_half"], b["describes"], b["describes_double"]) == (False, True, True)
    wide = envelope_agreement(Nf, 1.15 * Nf, EnvelopeCriterion(l2_tol=0.2))
    assert wide["describes"] and wide["l2_tol"] == 0.2


def test_relative_l2_error_and_period_error_formulas():
    assert relative_l2_error([3.0, 4.0], [3.0, 4.0]) == 0.0
    assert abs(relative_l2_error([3.0, 4.0], [0.0, 4.0]) - 3.0 / 5.0) < 1e-15
    assert period_error(np.nan, np.nan) == 0.0 and period_error(7.0, np.nan) == np.inf
    assert period_error(7.0, np.inf) == np.inf and abs(period_error(7.0, 7.7) - 0.1) < 1e-12


def test_modulation_period_of_stationary_and_of_too_slow_envelopes():
    assert np.isnan(modulation_period(np.full(100, 0.4), 0.01))
    # a decaying remainder at the start does not make a stationary envelope modulate
    n = np.arange(200)
    assert np.isnan(modulation_period(0.4 + 0.1 * np.exp(-n / 5) * np.cos(n), 0.01))
    # one hump in the window: it modulates, but its period cannot be measured
    assert modulation_period(0.5 + 0.2 * np.sin(np.pi * n / 200), 0.01) == np.inf


def test_criterion_comes_from_the_config_and_refuses_bad_tolerances():
    from conftest import CONFIG

    av = CONFIG["regimes"]["averaged_vs_full"]
    assert EnvelopeCriterion.from_mapping(av) == EnvelopeCriterion()  # the code's defaults are the config's
    for key in ("l2_tol", "period_tol", "settle_tol", "stationary_tol"):
        with pytest.raises(ParameterError, match=key):
            EnvelopeCriterion(**{key: 0.0})


def test_fig10_averaged_envelope_describes_the_full_model():
    """Fig. 10 (single stable periodic solution): after a transient of a few e-folding times of the slowest
    mode of (22) at the fixed point of (11) (measured 18 periods, 3.3 times 5.4), the envelopes of (11)
    and (8) agree to 0.2 % (L2), both stationary."""
    c = compare_averaged_full(FIG8.replace(lam=0.6, A=1.62), (0, 0, 0, 0), 300, part_tol=0.1)
    s = c.summary()
    assert SUMMARY_COLUMNS <= set(s)
    assert 0 < s["transient_periods"] < 60 and s["window_periods"] == 300 - s["transient_periods"]
    assert 1 < s["transient_periods"] / s["decay_periods"] < 6
    assert s["rel_l2_error"] < 0.01 and s["mod_period_error"] == 0.0
    assert s["describes"] and s["describes_half"] and s["describes_double"]
