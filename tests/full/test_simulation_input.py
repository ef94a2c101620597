"""Bad input to the integrators of (5) (sloshrom.full.simulation): refused up front with the value, the
allowed range and the equation, before numba or the allocator sees it; a trajectory that leaves the
floating-point range is an error, never NaN samples."""

import numpy as np
import pytest

from sloshrom.full import simulation
from sloshrom.full.simulation import SolverOptions, simulate, simulate_many
from sloshrom.model.params import ParameterError, Params

P = Params(eps=0.05, sigma=5.0, beta=5.0, k=4 / 3, lam=0.4, A=1.62)


@pytest.mark.parametrize("y0", [np.zeros((2, 4)), np.zeros(3), np.zeros((1, 1, 4)), [[0, 0, 0, 0]]])
def test_simulate_takes_one_state_of_four(y0):
    with pytest.raises(ParameterError, match=r"y0 = .*shape.*initial conditions of eq\. \(5\)"):
        simulate(P, y0, 1)


def test_simulate_many_takes_rows_of_four():
    assert simulate_many(P, np.zeros((3, 4)), 1, SolverOptions(samples_per_period=4)).shape == (3, 5, 4)
    assert simulate_many(P, np.zeros(4), 1, SolverOptions(samples_per_period=4)).shape == (1, 5, 4)
    with pytest.raises(ParameterError, match=r"shape \(3, 2, 4\)"):
        simulate_many(P, np.zeros((3, 2, 4)), 1)
    with pytest.raises(ParameterError, match=r"shape \(0, 4\)"):
        simulate_many(P, np.zeros((0, 4)), 1)


@pytest.mark.parametrize("periods", [float("inf"), float("nan"), -1.0, 0, True, "10"])
def test_horizon_must_be_finite_and_positive(periods):
    with pytest.raises(ParameterError, match=r"periods = .*a finite number > 0.*tau = 2 pi \* periods"):
        simulate(P, (0, 0, 0, 0), periods)


def test_horizon_beyond_memory_is_refused_naming_the_gib(monkeypatch):
    # 1e9 periods at 32 samples a period: 32e9 samples x 32 bytes = 954 GiB (the number), refused
    # before any allocation whatever this machine's memory; the message names both sizes
    monkeypatch.setattr(simulation, "physical_memory", lambda: 24.0 * 2**30)
    with pytest.raises(ParameterError, match=r"fit in memory \(24\.0 GiB here\).*would need 954 GiB"):
        simulate(P, (0, 0, 0, 0), 1e9)
    # simulate_many counts every trajectory: 100 x 1e6 periods x 32 x 32 bytes = 95 GiB
    with pytest.raises(ParameterError, match=r"100 x 32000001 samples .*would need 95\.4 GiB"):
        simulate_many(P, np.zeros((100, 4)), 1e6)


def test_a_trajectory_leaving_the_float_range_is_an_error_not_nan():
    # A = 1e6: |w| ~ (A/k)^(1/3) ~ 90, stiffness k w^2 ~ 1e4, h*omega ~ 5 > 2.8, the RK4 stability bound
    with pytest.raises(FloatingPointError, match=r"no longer finite at tau = .*A=1000000\.0.*steps_per_period"):
        simulate(P.replace(A=1e6), (0, 0, 0, 0), 10)
    with pytest.raises(FloatingPointError, match=r"A=1000000\.0"):
        simulate_many([P, P.replace(A=1e6)], np.zeros((2, 4)), 10)
    # and a bounded run is untouched
    assert np.all(np.isfinite(simulate(P, (0, 0, 0.5, 0), 10).w))
