"""Equations of motion (5), the change of variables (7) and the transformed system (8)."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from sloshrom import Params
from sloshrom.model.equations_of_motion import (
    Xw_to_uv,
    acceleration_uv,
    rhs_uv,
    rhs_Xw,
    state_uv_to_Xw,
    state_Xw_to_uv,
    tangent_acceleration_uv,
    uv_to_Xw,
)

rng = np.random.default_rng(20261212)
P = [
    Params(eps=0.05, sigma=5, beta=5, k=4 / 3, lam=0.4, A=1.62),
    Params(eps=0.1, sigma=-0.2, beta=0.0, k=5.0, lam=0.4, A=0.3),
    Params(eps=0.3, sigma=1.0, beta=2.0, k=-1.0, lam=0.0, A=0.7),
]


def test_change_of_variables_round_trip():
    u, v = rng.normal(size=(2, 50))
    X, w = uv_to_Xw(u, v, 0.07)
    uu, vv = Xw_to_uv(X, w, 0.07)
    assert np.allclose(uu, u, atol=1e-15) and np.allclose(vv, v, atol=1e-15)


@pytest.mark.parametrize("p", P)
def test_eq8_is_eq5_in_new_coordinates(p):
    # (8) must be the image of (5) under (7): d/dt T(y) = T(f(y)) for linear T
    for _ in range(20):
        y = rng.normal(size=4)
        t = rng.uniform(0, 10)
        lhs = rhs_Xw(t, state_uv_to_Xw(y, p.eps), p)
        rhs = state_uv_to_Xw(rhs_uv(t, y, p), p.eps)
        assert np.allclose(lhs, rhs, rtol=1e-13, atol=1e-13)


def test_trajectories_agree_in_both_coordinates():
    p = P[0]
    y0 = np.array([0.0, 0.0, 0.5, 0.0])
    kw = dict(method="DOP853", rtol=1e-11, atol=1e-12, t_eval=np.linspace(0, 60, 31))
    a = solve_ivp(rhs_uv, (0, 60), y0, args=(p,), **kw)
    b = solve_ivp(rhs_Xw, (0, 60), state_uv_to_Xw(y0, p.eps), args=(p,), **kw)
    back = np.array([state_Xw_to_uv(col, p.eps) for col in b.y.T])
    assert np.max(np.abs(back - a.y.T)) < 1e-8


def test_energy_balance_of_unforced_undamped_system():
    # with A = lam = 0, (5) conserves the energy of (1), non-dimensionalized by M Omega^2
    p = Params(eps=0.05, sigma=5, beta=5, k=4 / 3, lam=0.0, A=0.0)

    def energy(y):
        u, v, du, dv = y
        e = p.eps
        return (
            0.5 * du**2
            + 0.5 * e * dv**2
            + 0.5 * (1 + e * p.sigma) * u**2
            + 0.5 * e**2 * p.beta * (u - v) ** 2
            + 0.25 * e * p.k * (u - v) ** 4
        )

    sol = solve_ivp(rhs_uv, (0, 200), [0.3, -0.4, 0.1, 0.8], args=(p,), method="DOP853", rtol=1e-12, atol=1e-12)
    E = np.array([energy(y) for y in sol.y.T])
    assert np.max(np.abs(E - E[0])) < 1e-9 * E[0]


@pytest.mark.parametrize("p", P)
def test_rhs_uv_is_velocity_and_acceleration_of_eq5(p):
    for _ in range(20):
        t, y = rng.uniform(0, 10), rng.normal(size=4)
        ddu, ddv = acceleration_uv(p.eps * p.A * np.cos(t), *y, p.eps, p.sigma, p.beta, p.k, p.lam)
        assert np.array_equal(rhs_uv(t, y, p), [y[2], y[3], ddu, ddv])


@pytest.mark.parametrize("p", P)
def test_variational_equation_is_the_jacobian_of_eq5(p):
    # the tangent accelerations are linear in the perturbation d: central differences are exact up
    # to O(dh^2) from the cubic term and round-off
    dh, args = 1e-6, (p.eps, p.sigma, p.beta, p.k, p.lam)
    for _ in range(20):
        y, d = rng.normal(size=(2, 4))
        fd = (
            np.array(acceleration_uv(0.3, *(y + dh * d), *args)) - np.array(acceleration_uv(0.3, *(y - dh * d), *args))
        ) / (2 * dh)
        assert np.allclose(tangent_acceleration_uv(y[0] - y[1], *d, *args), fd, rtol=1e-8, atol=1e-8)
