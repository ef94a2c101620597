"""Time histories of (5)/(8) and their slow evolution on the SIM plane (Figs. 10-13, 14d, 15c)."""
import numpy as np
import pytest

from sloshrom import ParameterError, a_smr_critical
from sloshrom.figures.plotting import series_frame
from sloshrom.figures.time_history import time_history, time_history_series

from conftest import FIG8, FIG13


def _stable_N(th):
    return sorted(f.N for f in th.fixed if f.stable)


def test_single_periodic_solution_is_reached_fig10():
    """lambda = 0.6 > lambda_SN,cr: from rest the envelope settles on the one fixed point of (11)."""
    th = time_history(FIG8.replace(lam=0.6), [0, 0, 0, 0], 600, 128, 16, 4)
    (N0,) = _stable_N(th)
    tail = th.N[-len(th.N) // 5:]
    assert np.ptp(tail) < 1e-4  # steady: no modulation left
    # averaging (11) is accurate to O(eps) = 5 %; measured 0.05 %
    assert tail[-1] == pytest.approx(N0, rel=0.01)


def test_two_initial_conditions_end_on_the_two_stable_states_fig11():
    p = FIG8.replace(lam=0.4, A=1.62)
    a = time_history(p, [0, 0, 0, 0], 1000, 128, 16, 4)
    b = time_history(p, [0, 0, 0.5, 0], 1000, 128, 16, 4)
    lo, hi = _stable_N(a)
    assert a.N[-1] == pytest.approx(lo, rel=0.03) and b.N[-1] == pytest.approx(hi, rel=0.03)
    for th in (a, b):
        assert np.ptp(th.N[-400:]) < 1e-4


def test_strongly_modulated_response_fig13():
    assert FIG13.A > a_smr_critical(FIG13)
    th = time_history(FIG13, [0.29, -0.5, 0.9, -0.15], 400, 128, 16, 4)
    late = th.N[len(th.N) // 2:]
    assert late.max() > 1.0 and late.min() < 0.2  # relaxation between the two stable branches of the SIM
    assert not any(f.stable for f in th.fixed)


def test_step_halving_does_not_move_the_result():
    coarse = time_history(FIG13, [0.29, -0.5, 0.9, -0.15], 200, 128, 16, 4)
    fine = time_history(FIG13, [0.29, -0.5, 0.9, -0.15], 200, 256, 16, 4)
    assert np.array_equal(coarse.tau, fine.tau)
    # RK4 error at h = 2 pi/128 over 200 periods of the SMR (sensitive: relaxation jumps) stays < 1e-3
    assert np.max(np.abs(coarse.N - fine.N)) < 1e-3
    assert np.max(np.abs(coarse.w - fine.w)) < 1e-3


def test_series_cover_both_panels_and_stay_in_the_drawn_window():
    th = time_history(FIG8.replace(lam=0.4, A=1.62), [0, 0, 0.5, 0], 200, 128, 16, 4)
    frame = series_frame(time_history_series(th, "b_"))
    assert set(frame["panel"]) == {"b_time", "b_sim"}
    sim = frame[frame["panel"] == "b_sim"]
    traj = sim[sim["series"] == "slow trajectory"]
    assert len(traj) == len(th.N) and len(frame[frame["series"] == "w"]) == len(th.w) == 200 * 16 + 1
    for name in ("SIM (31)", "SIM of (11)"):
        curve = sim[sim["series"] == name]
        assert curve["y"].max() <= 1.15 * max(traj["y"].max(), th.fixed_C4.max()) + 1e-12


def test_bad_subsampling():
    with pytest.raises(ParameterError, match="slow_samples_per_period"):
        time_history(FIG13, [0, 0, 0, 0], 10, 128, 16, 3)
