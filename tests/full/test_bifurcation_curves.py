"""Fold and Neimark-Sacker points and curves of the full model (5), from their defining systems."""
import numpy as np
import pytest
from scipy.linalg import expm

from sloshrom import Params
from sloshrom.full.bifurcation_curves import (bialternate, fold_points, fold_system, full_bifurcation_curves,
                                              lyapunov_from_jacobian, neimark_sacker_points,
                                              ns_criticality_by_simulation, ns_system, strong_resonances)
from sloshrom.full.periodic_orbits import full_branch, period_map
from sloshrom.full.simulation import SolverOptions

from conftest import FIG8, linear_system_matrix

P01 = FIG8.replace(lam=0.1)  # the Fig. 6/8 set at lam = 0.1 (Fig. 12)


@pytest.fixture(scope="module")
def ns01():
    return neimark_sacker_points(P01, 2.5)


@pytest.fixture(scope="module")
def folds01():
    return fold_points(P01, 2.5)


def test_fold_points_solve_their_defining_system(folds01):
    """Phi(y) - y = 0 and M - I singular: a multiplier equal to 1, det(M - I) = 0."""
    assert len(folds01) == 2 and all(f.converged for f in folds01)
    for f in folds01:
        Phi, M = period_map(P01.replace(A=f.A), f.y)
        assert np.max(np.abs(Phi - f.y)) < 1e-12
        assert abs(np.linalg.det(M - np.eye(4))) < 1e-10
        assert np.min(np.abs(np.linalg.eigvals(M) - 1)) < 1e-9
        assert np.max(np.abs(fold_system(P01, f.y, f.A))) < 1e-12
        assert abs(f.A - f.A_guess) < 5e-3  # the parabola of FullBranch.folds is close


def test_ns_points_solve_their_defining_system(ns01):
    """Phi(y) - y = 0 and a complex pair on |mu| = 1: det(M (.) M - I) = 0, mu = exp(+-i theta)."""
    assert len(ns01) == 2 and all(q.converged and q.complex_pair for q in ns01)
    for q in ns01:
        Phi, M = period_map(P01.replace(A=q.A), q.y)
        assert np.max(np.abs(Phi - q.y)) < 1e-12
        assert abs(np.linalg.det(bialternate(M) - np.eye(6))) < 1e-10
        mu = np.linalg.eigvals(M)
        crit = mu[np.argmin(np.abs(mu - np.exp(1j * q.theta)))]
        assert abs(crit - np.exp(1j * q.theta)) < 1e-9
        assert np.max(np.abs(ns_system(P01, q.y, q.A))) < 1e-12


def test_refined_ns_point_lies_in_the_bracket_of_the_branch(ns01):
    """The first NS point of the lower branch at lam = 0.1 lies between the two continuation points of
    full_branch across which max|mu| of the complex pair crosses 1."""
    b = full_branch(P01, 2.5)
    c = np.array([np.max(np.abs(m[np.abs(m.imag) > 1e-12])) if np.any(np.abs(m.imag) > 1e-12) else np.nan
                  for m in b.multipliers]) - 1
    j = next(i for i in range(len(c) - 1) if c[i] * c[i + 1] < 0)
    assert b.A[j] < ns01[0].A < b.A[j + 1]
    assert b.A[j + 1] - b.A[j] < 0.05  # a bracket, not the whole branch


def test_bialternate_and_test_functions_on_the_linear_model():
    """k = 0: M = exp(2 pi L) with L of (5) (conftest.linear_system_matrix), so the eigenvalues of
    M (.) M are the products mu_i mu_j of the exact multipliers; undamped (lam = 0) all four
    multipliers lie on |mu| = 1, so the NS test function vanishes at every A; damped it does not."""
    for lam in (0.0, 0.3):
        p = Params(eps=0.05, sigma=5.0, beta=5.0, k=0.0, lam=lam, A=0.7)
        exact = np.linalg.eigvals(expm(2 * np.pi * linear_system_matrix(p)))
        _, M = period_map(p, np.zeros(4))
        prod = np.array([exact[i] * exact[j] for i in range(4) for j in range(i + 1, 4)])
        assert np.allclose(np.sort_complex(np.linalg.eigvals(bialternate(M))), np.sort_complex(prod), atol=1e-8)
        y = np.linalg.solve(np.eye(4) - M, period_map(p, np.zeros(4))[0])  # the linear model's orbit
        g = ns_system(p, y, p.A)
        assert np.max(np.abs(g[:4])) < 1e-12
        assert (abs(g[4]) < 1e-8) if lam == 0 else (abs(g[4]) > 1e-3)
        assert abs(fold_system(p, y, p.A)[4]) > 1e-3  # no multiplier 1 in the linear model


def test_lyapunov_coefficient_on_a_map_with_known_normal_form():
    """z -> e^{i theta}(z + c z^2 zbar + 0.3 z w), w -> w/2 + |z|^2 (w is slaved, w ~ 2|z|^2): the
    effective cubic coefficient is c + 0.6, and d = 2 Re(c + 0.6) with unit eigenvectors (|z|^2 = 2|x|^2
    in real coordinates)."""
    th = 1.0

    def F(x, c):
        z = x[0] + 1j * x[1]
        zn = np.exp(1j * th) * (z + c * z * z * np.conj(z) + 0.3 * z * x[2])
        return np.array([zn.real, zn.imag, 0.5 * x[2] + abs(z) ** 2])

    def J(x, c):
        return np.column_stack([(F(x + 1e-6 * e, c) - F(x - 1e-6 * e, c)) / 2e-6 for e in np.eye(3)])

    for c in (-0.7 + 0.2j, -0.5 - 1j):
        d, _ = lyapunov_from_jacobian(lambda x: J(x, c), np.zeros(3), h=1e-3)
        assert abs(d - 2 * (c.real + 0.6)) < 1e-6


def test_first_ns_point_at_lam_01_is_subcritical(ns01):
    """Normal form: d > 0; a run just past it (dA = 0.004, |mu| = 1.009) from 1e-4 off the orbit
    leaves it for the upper response (distance O(1)) instead of settling on a small torus."""
    q = ns01[0]
    assert q.criticality == "subcritical" and q.lyapunov > 1
    r = ns_criticality_by_simulation(P01, q, dA=0.004, periods=1500)
    assert r["mu_abs"] > 1 and r["left"] and r["final_N"] > 1.0


def test_step_halving_moves_the_points_little(ns01, folds01):
    """steps_per_period 128 -> 256: fold and NS points move by < 1e-5 in A (measured 4e-7), theta by < 1e-5."""
    o = SolverOptions(steps_per_period=256)
    f2, n2 = fold_points(P01, 2.5, o), neimark_sacker_points(P01, 2.5, o, criticality=False)
    assert max(abs(a.A - b.A) for a, b in zip(folds01, f2)) < 1e-5
    assert max(abs(a.A - b.A) for a, b in zip(ns01, n2)) < 1e-5
    assert max(abs(a.theta - b.theta) for a, b in zip(ns01, n2)) < 1e-5


def test_two_parameter_curves_and_their_largest_lambda():
    """Both curves, continued from lam = 0.1, turn back in lam; every computed point solves its defining
    system; the largest lam of the NS curve is near the ledger's 0.291 (bisection, T1f) and O(eps) from
    (25); that of the fold curve O(eps) from (17). No strong resonance on the NS curve (theta ~ 1 rad)."""
    from sloshrom import lambda_hopf_critical, lambda_sn_critical

    r = full_bifurcation_curves(P01, (0.05, 0.7), 2.5, lam_start=0.1)
    assert abs(r.lam_max_ns - 0.2911) < 1e-3 and abs(r.lam_max_ns - lambda_hopf_critical(P01)) < 0.05
    assert abs(r.lam_max_fold - lambda_sn_critical(P01)) < 0.01
    assert r.ns["lam"].max() <= r.lam_max_ns + 1e-9 and r.fold["lam"].max() <= r.lam_max_fold + 1e-9
    for kind, df in (("fold", r.fold), ("ns", r.ns)):
        for i in range(0, len(df), max(1, len(df) // 8)):
            row = df.iloc[i]
            p = P01.replace(lam=float(row.lam), A=float(row.A))
            Phi, M = period_map(p, row[["u", "v", "du", "dv"]].to_numpy(float))
            y = row[["u", "v", "du", "dv"]].to_numpy(float)
            assert np.max(np.abs(Phi - y)) < 1e-10
            K = M - np.eye(4) if kind == "fold" else bialternate(M) - np.eye(6)
            assert np.min(np.linalg.svd(K)[1]) < 1e-9
    assert r.ns["complex_pair"].all()
    assert strong_resonances(r.ns).empty


@pytest.mark.slow
def test_continuation_turning_points_do_not_depend_on_the_step():
    a = full_bifurcation_curves(P01, (0.05, 0.7), 2.5, lam_start=0.1)
    b = full_bifurcation_curves(P01, (0.05, 0.7), 2.5, lam_start=0.1, ds_max=0.005)
    assert abs(a.lam_max_ns - b.lam_max_ns) < 1e-8 and abs(a.lam_max_fold - b.lam_max_fold) < 1e-8
