"""Complex amplitudes (9), the exact slow flow (10) and the averaged system (11)."""

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from sloshrom import Params
from sloshrom.model.equations_of_motion import rhs_Xw
from sloshrom.averaged.slow_flow import (
    averaged_rhs_complex,
    averaged_rhs_real,
    complex_amplitudes,
    exact_slow_flow_rhs,
    to_complex,
    to_real,
)

rng = np.random.default_rng(7)
P = Params(eps=0.05, sigma=5, beta=5, k=4 / 3, lam=0.4, A=1.62)


def test_exact_slow_flow_reproduces_eq8():
    """(10) as derived is (8) written in the variables (9): integrate both and compare."""
    y0 = np.array([0.1, -0.3, 0.2, 0.4])  # (X, w, X', w') at t = 0
    T = np.linspace(0, 40, 41)
    a = solve_ivp(rhs_Xw, (0, 40), y0, args=(P,), method="DOP853", rtol=1e-12, atol=1e-13, t_eval=T)
    phi0 = complex_amplitudes(0.0, *y0)

    def f(t, z):
        d = exact_slow_flow_rhs(t, (z[0] + 1j * z[1], z[2] + 1j * z[3]), P)
        return [d[0].real, d[0].imag, d[1].real, d[1].imag]

    b = solve_ivp(f, (0, 40), to_real(phi0), method="DOP853", rtol=1e-12, atol=1e-13, t_eval=T)
    phi1, phi2 = complex_amplitudes(T, *a.y)
    assert np.max(np.abs(phi1 - (b.y[0] + 1j * b.y[1]))) < 1e-8
    assert np.max(np.abs(phi2 - (b.y[2] + 1j * b.y[3]))) < 1e-8


@pytest.mark.parametrize("trial", range(5))
def test_averaging_eq10_over_a_period_gives_eq11(trial):
    """The mean of (10) over t in [0, 2pi] at frozen (phi1, phi2) is (11): independent quadrature."""
    phi = rng.normal(size=2) + 1j * rng.normal(size=2)
    mean = []
    for i in range(2):
        re = quad(lambda t: exact_slow_flow_rhs(t, phi, P)[i].real, 0, 2 * np.pi, epsabs=1e-13, limit=200)[0]
        im = quad(lambda t: exact_slow_flow_rhs(t, phi, P)[i].imag, 0, 2 * np.pi, epsabs=1e-13, limit=200)[0]
        mean.append((re + 1j * im) / (2 * np.pi))
    assert np.allclose(mean, averaged_rhs_complex(0.0, phi, P), atol=1e-12)


def test_real_and_complex_forms_agree():
    for _ in range(10):
        y = rng.normal(size=4)
        assert np.allclose(to_real(averaged_rhs_complex(0.0, to_complex(y), P)), averaged_rhs_real(0.0, y, P))
        assert np.allclose(to_real(to_complex(y)), y)


def test_printed_eq11_term_by_term():
    """(11) transcribed from the paper, independently of the c_ij of Appendix B."""
    e, s, lam, k, A = P.eps, P.sigma, P.lam, P.k, P.A
    eta = (1 + e * s) / (1 + e) + P.beta * (1 + e)
    for _ in range(5):
        p1, p2 = rng.normal(size=2) + 1j * rng.normal(size=2)
        d1 = e * A / 2 - 1j * e * (1 - s) / (2 * (1 + e)) * p1 + 1j * e * (1 + e * s) / (2 * (1 + e)) * p2
        d2 = (
            e * A / 2
            - 0.5j * (1 - e * eta) * p2
            - lam * (1 + e) / 2 * p2
            + 1j * (1 + e * s) / (2 * (1 + e)) * p1
            + 3j * k * (1 + e) / 8 * abs(p2) ** 2 * p2
        )
        assert np.allclose(averaged_rhs_complex(0.0, (p1, p2), P), [d1, d2], atol=1e-14)


def test_period_average_removes_the_fast_harmonics_of_10():
    """A moving one-period mean of a + b e^{-2i tau} + c e^{-4i tau} + slow drift is a + drift exactly."""
    from sloshrom.averaged.slow_flow import period_average

    S = 16
    tau = 2 * np.pi / S * np.arange(10 * S + 1)
    a, b, c = 0.3 - 0.2j, 0.7 + 0.1j, -0.05j
    z = a + b * np.exp(-2j * tau) + c * np.exp(-4j * tau)
    t, m = period_average(tau, z, S)
    assert len(m) == len(tau) - S + 1
    assert np.allclose(m, a, atol=1e-14)
    assert np.allclose(t, tau[: len(m)] + np.pi - np.pi / S)
    # a linear drift averages to its value at the window centre
    t2, m2 = period_average(tau, 0.01 * tau, S, stride=4)
    assert np.allclose(m2, 0.01 * t2, atol=1e-14) and np.allclose(np.diff(t2), 4 * 2 * np.pi / S)
    with pytest.raises(ValueError, match="uniform spacing"):
        period_average(tau**1.01, z, S)
