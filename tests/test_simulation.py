"""Integrator of (5): exact linear solution, DOP853 cross-check, fourth-order convergence, envelope."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from sloshrom import ParameterError, Params, SolverOptions, simulate
from sloshrom.equations_of_motion import rhs_uv
from sloshrom.simulation import simulate_many

from conftest import FIG8, FIG13

Y13 = (0.29, -0.5, 0.9, -0.15)  # Fig. 13 initial conditions


def test_linear_case_against_exact_solution():
    """k = 0: (5) is linear, y' = My + b cos t, solved exactly by the matrix exponential."""
    p = Params(eps=0.05, sigma=5.0, beta=5.0, k=0.0, lam=0.4, A=1.0)
    e = p.eps
    M = np.array([[0, 0, 1, 0], [0, 0, 0, 1],
                  [-(1 + e * p.sigma) - e * e * p.beta, e * e * p.beta, -e * p.lam, e * p.lam],
                  [e * p.beta, -e * p.beta, p.lam, -p.lam]])
    b = np.array([0, 0, e * p.A, 0])
    Y = np.linalg.solve(1j * np.eye(4) - M, b)  # particular solution Re(Y e^{it})
    y0 = np.array(Y13)
    # global RK4 error ~ C h^4 T: measured 1.6e-6 at the default h = 2pi/128 over 20 periods, /256 at h/4
    for steps, tol in [(128, 5e-6), (512, 2e-8)]:
        r = simulate(p, y0, periods=20, options=SolverOptions(steps, 32))
        for i in range(0, len(r.tau), 37):
            t = r.tau[i]
            exact = expm(M * t) @ (y0 - Y.real) + (Y * np.exp(1j * t)).real
            assert np.allclose([r.u[i], r.v[i], r.du[i], r.dv[i]], exact, atol=tol, rtol=0)


def test_against_dop853_on_fig13_run():
    r = simulate(FIG13, Y13, periods=1000)
    ref = solve_ivp(rhs_uv, (0, r.tau[-1]), Y13, args=(FIG13,), method="DOP853", rtol=1e-12, atol=1e-12,
                    t_eval=r.tau[::8])
    err = np.max(np.abs(ref.y.T - np.column_stack([r.u, r.v, r.du, r.dv])[::8]))
    assert err < 1e-4  # SolverOptions docstring: measured 2e-5


def test_fourth_order_convergence():
    p = FIG8.replace(lam=0.4, A=1.62)
    ref = simulate(p, Y13, 50, SolverOptions(1024, 32))
    errs = []
    for n in (64, 128):
        r = simulate(p, Y13, 50, SolverOptions(n, 32))
        errs.append(np.max(np.abs(r.w - ref.w)))
    assert 10 < errs[0] / errs[1] < 22  # 2^4 = 16


def test_envelope_of_a_harmonic_is_its_amplitude():
    # unforced, undamped, linear, eps -> decoupled: w oscillates at unit frequency with constant amplitude
    p = Params(eps=1e-9, sigma=0.0, beta=0.0, k=0.0, lam=0.0, A=0.0)
    r = simulate(p, (0.3, 0.0, 0.0, 0.0), 5)
    # u, v both nearly harmonic, w = u - v; eq. (9): |phi_2|^2 = w'^2 + w^2
    assert np.allclose(r.envelope(), np.hypot(r.dw, r.w))
    assert np.ptp(r.envelope1()) < 1e-6


def test_simulate_many_equals_simulate():
    Y0 = np.array([Y13, (0, 0, 0, 0), (0, 0, 0.5, 0)])
    out = simulate_many(FIG13, Y0, 20)
    for j, y0 in enumerate(Y0):
        r = simulate(FIG13, y0, 20)
        assert np.array_equal(out[j], np.column_stack([r.u, r.v, r.du, r.dv]))


def test_coordinates_of_eq7():
    r = simulate(FIG13, Y13, 2)
    assert np.allclose(r.X, r.u + FIG13.eps * r.v) and np.allclose(r.w, r.u - r.v)
    assert r.tau[0] == 0.0 and r.tau[-1] == pytest.approx(4 * np.pi)


def test_bad_input_errors():
    with pytest.raises(ParameterError, match=r"y0 = .*finite"):
        simulate(FIG13, (0, 0, np.nan, 0), 10)
    with pytest.raises(ParameterError, match=r"periods = 0.*periods > 0"):
        simulate(FIG13, Y13, 0)
    with pytest.raises(ParameterError, match=r"samples_per_period = 7.*divisor"):
        SolverOptions(128, 7)
