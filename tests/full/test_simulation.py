"""Integrator of (5): exact linear solution, DOP853 cross-check, fourth-order convergence, envelope."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from sloshrom import ParameterError, Params, SolverOptions, simulate
from sloshrom.model.equations_of_motion import rhs_uv
from sloshrom.full.simulation import simulate_many

from conftest import FIG8, FIG13, linear_system_matrix

Y13 = (0.29, -0.5, 0.9, -0.15)  # Fig. 13 initial conditions


def test_linear_case_against_exact_solution():
    """k = 0: (5) is linear, y' = My + b cos t, solved exactly by the matrix exponential."""
    p = Params(eps=0.05, sigma=5.0, beta=5.0, k=0.0, lam=0.4, A=1.0)
    e = p.eps
    M = linear_system_matrix(p)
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
    ref = solve_ivp(
        rhs_uv, (0, r.tau[-1]), Y13, args=(FIG13,), method="DOP853", rtol=1e-12, atol=1e-12, t_eval=r.tau[::8]
    )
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
    with pytest.raises(ParameterError, match=r"periods = 0.*a finite number > 0"):
        simulate(FIG13, Y13, 0)
    with pytest.raises(ParameterError, match=r"samples_per_period = 7.*divisor"):
        SolverOptions(128, 7)


# ---- envelope-record kernel (the regime maps' integrator) -------------------------------------

from sloshrom.full.regimes import envelope_run  # noqa: E402
from sloshrom.full.simulation import state_from_amplitudes  # noqa: E402
from sloshrom.averaged.slow_flow import complex_amplitudes  # noqa: E402
from sloshrom.model.equations_of_motion import state_uv_to_Xw  # noqa: E402


def _run(p, y0, periods, transient=0, spp=128, tol=-1.0):  # tol < 0: never stop early
    row, rec = envelope_run(p, y0, periods, transient, tol, SolverOptions(spp, 1))
    return rec, row


def test_envelope_kernel_same_trajectory_as_simulate():
    """Same RK4 steps; the kernel takes cos from a table on the step grid, simulate() accumulates
    t += h: the two differ by round-off only (measured 1e-12 over 200 periods of Fig. 13)."""
    rec, info = _run(FIG13, Y13, 200)
    r = simulate(FIG13, Y13, 200, SolverOptions(128, 128))
    assert info["periods_run"] == 200 and not info["converged"]
    assert np.allclose(
        [info[k] for k in ("u", "v", "du", "dv")], [r.u[-1], r.v[-1], r.du[-1], r.dv[-1]], atol=1e-9, rtol=0
    )
    # rec = means of N = |phi_2| over the 64 step nodes of each half period (left end points)
    N = r.envelope()[:-1].reshape(-1, 2, 64).mean(axis=2).ravel()
    assert np.allclose(rec, N, atol=1e-9, rtol=0)


def test_envelope_kernel_stops_on_a_periodic_response():
    """Fig. 10 (lam = 0.6): one stable periodic solution. The run stops once the stroboscopic
    state moves less than tol per period; the state reached is then a fixed point of the period
    map, checked against a DOP853 period at rtol 1e-12 (independent integrator)."""
    p = FIG8.replace(lam=0.6, A=1.0)
    rec, info = _run(p, (0, 0, 0, 0), 3000, tol=1e-10)
    assert info["converged"] == 1.0 and info["periods_run"] < 3000
    y = np.array([info[k] for k in ("u", "v", "du", "dv")])
    one = solve_ivp(rhs_uv, (0, 2 * np.pi), y, args=(p,), method="DOP853", rtol=1e-12, atol=1e-13)
    # the RK4 period map differs from the exact one by its truncation error (~1e-7 at 128 steps)
    assert np.max(np.abs(one.y[:, -1] - y)) < 1e-6


def test_lyapunov_exponent_of_the_linear_model_is_the_spectral_abscissa():
    """k = 0: the variational equation is the homogeneous part of (5), d' = Md. The kernel starts
    d = e1 at the end of the transient and renormalizes every period, so its estimate is exactly
    log|exp(MT) e1| / T (matrix exponential, an independent route) up to the RK4 error; and for
    T -> infinity that tends to max Re eig(M)."""
    p = Params(eps=0.05, sigma=5.0, beta=5.0, k=0.0, lam=0.4, A=1.0)
    M = linear_system_matrix(p)
    _, info = _run(p, Y13, 1000, transient=200)
    T = 800 * 2 * np.pi
    finite_time = np.log(np.linalg.norm(expm(M * T) @ np.array([1.0, 0, 0, 0]))) / T
    assert info["lle"] == pytest.approx(finite_time, abs=1e-8)  # RK4 at h = 2pi/128: measured 3e-10
    assert info["lle"] == pytest.approx(np.max(np.linalg.eigvals(M).real), abs=2e-4)  # O(1/T)


def test_state_from_amplitudes_inverts_eq9():
    p = FIG8
    for tau in (0.0, 1.3):
        y = state_from_amplitudes(p, 0.3 - 0.2j, -0.7 + 0.4j, tau)
        X, w, dX, dw = state_uv_to_Xw(y, p.eps)
        phi1, phi2 = complex_amplitudes(tau, X, w, dX, dw)
        assert abs(phi1 - (0.3 - 0.2j)) < 1e-14 and abs(phi2 - (-0.7 + 0.4j)) < 1e-14
