"""Periodic orbits of the full model (5) and their Floquet multipliers."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from sloshrom import Params, fixed_points
from sloshrom.model.equations_of_motion import rhs_uv
from sloshrom.full.periodic_orbits import floquet_prediction, orbits_from_averaged, period_map, periodic_orbit

from conftest import FIG8, FIG13, linear_system_matrix


def test_monodromy_matches_finite_differences_of_the_period_map():
    p = FIG8.replace(lam=0.4, A=1.62)
    y = np.array([0.3, -0.4, 0.5, 0.2])
    _, M = period_map(p, y)
    h = 1e-6
    fd = np.column_stack([(period_map(p, y + h * e)[0] - period_map(p, y - h * e)[0]) / (2 * h) for e in np.eye(4)])
    assert np.allclose(M, fd, atol=1e-7, rtol=0)  # central differences: O(h^2) + round-off/h ~ 1e-9


def test_floquet_multipliers_of_the_linear_model_are_exact():
    """k = 0: the monodromy of y' = My + b cos t is exp(2 pi M), so mu = exp(2 pi eig M)."""
    p = Params(eps=0.05, sigma=5.0, beta=5.0, k=0.0, lam=0.4, A=1.0)
    M = linear_system_matrix(p)
    orb = periodic_orbit(p, np.zeros(4))
    exact = np.linalg.eigvals(expm(2 * np.pi * M))
    assert orb.converged
    assert np.allclose(np.sort_complex(orb.multipliers), np.sort_complex(exact), atol=1e-7)


def test_orbit_is_periodic_for_an_independent_integrator():
    p = FIG8.replace(lam=0.6, A=1.0)
    orb = periodic_orbit(p, np.zeros(4))
    s = solve_ivp(rhs_uv, (0, 2 * np.pi), orb.y, args=(p,), method="DOP853", rtol=1e-12, atol=1e-13)
    assert orb.converged and orb.stable
    assert np.max(np.abs(s.y[:, -1] - orb.y)) < 1e-6  # RK4 (128 steps/period) vs exact period map


def test_three_orbits_in_the_bistable_zone_of_fig11():
    p = FIG8.replace(lam=0.4, A=1.62)
    orbits = orbits_from_averaged(p)
    assert len(orbits) == 3 and all(o is not None for _, o in orbits)
    assert [o.stable for _, o in orbits] == [True, False, True]
    # the saddle loses stability through a real multiplier > 1 (the saddle-node branch, 3.1.1)
    mid = orbits[1][1]
    assert mid.multipliers[0].real > 1 and abs(mid.multipliers[0].imag) < 1e-12
    assert floquet_prediction(p)["floquet_predicted"] == "2P"


@pytest.mark.slow
def test_fig12_lower_orbit_is_stable_in_the_full_model_although_11_calls_it_unstable():
    """Fig. 12 (lam = 0.1, A = 1.4): the lower fixed point of (11) is past its Hopf point (a
    complex pair with Re = +0.007), but the periodic orbit of (5) next to it has Floquet exponents
    with Re < 0. Independent check: DOP853 from 1% off the orbit returns to it (its basin is small:
    from 5% off, the run jumps to the upper response)."""
    p = FIG8.replace(lam=0.1, A=1.4)
    f = fixed_points(p)[0]
    assert not f.stable and f.eigenvalues[0].real > 0 and abs(f.eigenvalues[0].imag) > 0.1
    orb = orbits_from_averaged(p)[0][1]
    assert orb.stable and orb.exponents[0].real < 0
    y0 = orb.y * 1.01
    s = solve_ivp(
        rhs_uv, (0, 2 * np.pi * 1500), y0, args=(p,), method="DOP853", rtol=1e-10, atol=1e-12, t_eval=[2 * np.pi * 1500]
    )
    assert np.max(np.abs(s.y[:, -1] - orb.y)) < 1e-3


def test_smr_set_has_no_stable_orbit_at_fig13():
    pred = floquet_prediction(FIG13)
    assert pred["n_orbits"] == 1 and pred["floquet_predicted"] == "M" and pred["max_multiplier"] > 1


def test_full_model_folds_are_near_the_saddle_nodes_of_11():
    """lam = 0.4 (Fig. 8b): the continued branch of the full model turns back within O(eps) of the
    saddle-nodes of (11) (sn_locus, from the Jacobian of (11): an independent route); between its
    folds it has a saddle part (a real multiplier > 1), and no Neimark-Sacker point."""
    from sloshrom import sn_locus
    from sloshrom.full.periodic_orbits import full_model_bifurcations

    p = FIG8.replace(lam=0.4)
    r = full_model_bifurcations(p, 2.5)
    lo, hi = sn_locus(p)
    assert len(r["folds"]) == 2 and r["unstable_real"]
    assert abs(r["folds"][0] - lo) < 0.05 and abs(r["folds"][1] - hi) < 0.05
    assert r["ns"].size == 0


def test_continued_branch_is_made_of_periodic_orbits():
    """Every point of the branch is a fixed point of the period map (checked by DOP853 for three
    of them, an independent integrator) and the branch passes both folds of Fig. 11's curve."""
    from sloshrom.full.periodic_orbits import full_branch

    p = FIG8.replace(lam=0.4)
    b = full_branch(p, 2.5)
    assert b.A[0] == 0 and np.sum(np.diff(b.A) < 0) > 0  # it turns back
    assert b.A[-1] >= 2.5 and np.all(b.A[:-1] < 2.5)  # it ends at its first orbit with A >= A_max
    for i in (len(b.A) // 4, len(b.A) // 2, 3 * len(b.A) // 4):
        q = p.replace(A=float(b.A[i]))
        s = solve_ivp(rhs_uv, (0, 2 * np.pi), b.y[i], args=(q,), method="DOP853", rtol=1e-12, atol=1e-13)
        assert np.max(np.abs(s.y[:, -1] - b.y[i])) < 1e-6
        mu = np.linalg.eigvals(period_map(q, b.y[i])[1])  # the multipliers are those of this orbit
        assert np.allclose(b.multipliers[i], mu[np.argsort(-np.abs(mu))], rtol=0, atol=1e-8)
    assert len(full_branch(p, 0.0).A) == 1  # the rest state is already at A_max = 0


def test_full_model_critical_damping_brackets_and_is_near_eq25():
    from sloshrom import lambda_hopf_critical
    from sloshrom.full.periodic_orbits import full_model_critical_damping

    lam = full_model_critical_damping(FIG13, "ns", 1.0, 0.05, 0.6, xtol=1e-2)
    assert abs(lam - lambda_hopf_critical(FIG13)) < 0.05  # O(eps) apart
    with pytest.raises(Exception, match="bracket"):
        full_model_critical_damping(FIG13, "ns", 1.0, 0.58, 0.6)


def test_attraction_ball_is_inside_the_basin_and_contracts():
    """States on the boundary of the ball (random directions, |W^-1 x| = radius) converge to the orbit under
    the period map, and their distance |W^-1 (y - y*)| never grows (the contraction the radius is built
    on); and the radius obeys the depth cap |W| radius <= periodic_depth N* / (2 sqrt 2), so inside the ball
    |phi_2 - phi_2*| stays below periodic_depth N* / 2 (a window there reads periodic)."""
    from sloshrom import SolverOptions
    from sloshrom.full.periodic_orbits import BALL_SAFETY, attraction_ball

    p = FIG8.replace(lam=0.4, A=1.62)
    o = SolverOptions(128, 1)
    for n, orb in orbits_from_averaged(p, o):
        if orb is None or not orb.stable:
            assert attraction_ball(p, orb, o) is None
            continue
        b = attraction_ball(p, orb, o)
        assert 0 < b.radius and b.rho == pytest.approx(np.max(np.abs(orb.multipliers)))
        assert b.radius * np.linalg.norm(np.linalg.inv(b.winv), 2) <= 1e-3 * abs(orb.phi2) / (2 * np.sqrt(2)) + 1e-15
        assert 0 < BALL_SAFETY < 1
        rng = np.random.default_rng(n)
        for _ in range(6):
            x = rng.standard_normal(4)
            x *= b.radius / np.linalg.norm(b.winv @ x)
            y = orb.y + x
            d = [np.linalg.norm(b.winv @ x)]
            for _ in range(60):
                y = period_map(p, y, o)[0]
                d.append(np.linalg.norm(b.winv @ (y - orb.y)))
            assert all(d1 <= d0 * (1 + 1e-9) for d0, d1 in zip(d, d[1:]))
            assert d[-1] < d[0] * ((1 + b.rho) / 2) ** 30
