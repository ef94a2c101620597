"""Averaged system (11) vs full model (8) from the same initial state."""

import numpy as np
import pytest

from sloshrom import ParameterError, Params, fixed_points
from sloshrom.studies.averaged_vs_full import averaged_solution, compare_averaged_full, initial_amplitudes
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
