"""Fold and Neimark-Sacker points and curves of the full model (5), from their defining systems."""

import numpy as np
import pytest
from scipy.linalg import expm

from sloshrom import Params
from sloshrom.full.bifurcation_curves import (
    BifurcationPoint,
    bialternate,
    continue_curve,
    fold_points,
    fold_system,
    full_bifurcation_curves,
    lyapunov_from_jacobian,
    neimark_sacker_points,
    ns_criticality_by_simulation,
    ns_system,
    refine_point,
    strong_resonances,
)
from sloshrom.model.params import ParameterError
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
    c = (
        np.array(
            [
                np.max(np.abs(m[np.abs(m.imag) > 1e-12])) if np.any(np.abs(m.imag) > 1e-12) else np.nan
                for m in b.multipliers
            ]
        )
        - 1
    )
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


# ------------------------------------------------------------------------------------------------
# the batched evaluation of the defining systems gives the numbers of the one-point-at-a-time route
# ------------------------------------------------------------------------------------------------


def minors(M):
    """Reference ∧²M: each entry M_ik M_jl − M_il M_jk by a loop over the pairs i < j, k < l."""
    pairs = [(i, j) for i in range(4) for j in range(i + 1, 4)]
    return np.array([[M[i, k] * M[j, l] - M[i, l] * M[j, k] for (k, l) in pairs] for (i, j) in pairs])


def reference_system(p, kind, x, borders, lam=None):
    """(Φ − y, g) at one point x = (y, A[, λ]): a Params, a period map and a bordered solve for it alone."""
    lam = x[5] if lam is None else lam
    Phi, M = period_map(p.replace(A=abs(float(x[4])), lam=float(lam)), x[:4])
    K = M - np.eye(4) if kind == "fold" else minors(M) - np.eye(6)
    n = K.shape[0]
    J = np.zeros((n + 1, n + 1))
    J[:n, :n], J[:n, n], J[n, :n] = K, borders[0], borders[1]
    rhs = np.zeros(n + 1)
    rhs[n] = 1.0
    return np.concatenate([Phi - x[:4], [float(np.linalg.solve(J, rhs)[n])]]), M


def reference_jacobian(f, x):
    """Central differences column by column, h_j = 1e-6 (1 + |x_j|) (module docstring of bifurcation_curves)."""
    J = np.empty((5, len(x)))
    for j in range(len(x)):
        e = np.zeros(len(x))
        e[j] = 1e-6 * (1.0 + abs(x[j]))
        J[:, j] = (f(x + e) - f(x - e)) / (2 * e[j])
    return J


def reference_borders(kind, M):
    U, _, Vt = np.linalg.svd(M - np.eye(4) if kind == "fold" else minors(M) - np.eye(6))
    return U[:, -1], Vt[-1]


def null_vector(J, ref):
    t = np.linalg.svd(J)[2][-1]
    return t if t @ ref >= 0 else -t


def reference_continuation(p, kind, start, steps, ds=0.01, ds_max=0.03):
    """The pseudo-arclength path of continue_curve (predictor, corrector, step control; no turning-point
    secant, which does not move the path), every point evaluated alone: the points (y, A, λ) it accepts."""
    x = np.r_[start.y, start.A, start.lam]
    bd = reference_borders(kind, period_map(p.replace(A=abs(x[4]), lam=x[5]), x[:4])[1])
    f = lambda z, b: reference_system(p, kind, z, b)[0]  # noqa: E731
    t = null_vector(reference_jacobian(lambda w: f(w, bd), x), np.r_[np.zeros(5), 1.0])
    out, h = [x], ds
    for _ in range(steps):
        xp = x + h * t
        z, it, done = xp.copy(), 0, False
        for it in range(10):
            r = np.r_[f(z, bd), t @ (z - xp)]
            if np.max(np.abs(r)) < 1e-11:
                done = True
                break
            z = z - np.linalg.solve(np.vstack([reference_jacobian(lambda w: f(w, bd), z), t]), r)
        if not done or np.linalg.norm(z - x) > 3 * h:
            h *= 0.5
            continue
        bd = reference_borders(kind, period_map(p.replace(A=abs(z[4]), lam=z[5]), z[:4])[1])
        t = null_vector(reference_jacobian(lambda w: f(w, bd), z), t)
        x = z
        out.append(x)
        h = min(ds_max, h * 1.3) if it <= 3 else h
    return np.array(out)


def test_bialternate_of_a_stack_is_the_minors_of_each_matrix():
    """Entry ((i, j), (k, l)) of ∧²M is the minor M_ik M_jl − M_il M_jk, for one matrix and for each matrix of
    a stack, bit for bit (the same two products and one difference per entry)."""
    M = np.random.default_rng(3).normal(size=(5, 4, 4))
    S = bialternate(M)
    assert S.shape == (5, 6, 6)
    for i in range(5):
        assert np.array_equal(S[i], minors(M[i]))
        assert np.array_equal(bialternate(M[i]), minors(M[i]))


def test_defining_systems_are_those_of_one_point_alone(folds01, ns01):
    """fold_system and ns_system at the refined points (and 1e-3 off them, A < 0 mirrored): the same bits as
    the defining system built for that point alone (one Params, one period map, one bordered solve)."""
    for q, system in ((folds01[0], fold_system), (ns01[0], ns_system)):
        M = period_map(P01.replace(A=q.A), q.y)[1]
        borders = reference_borders(q.kind, M)
        for y, A in ((q.y, q.A), (q.y + 1e-3, -(q.A + 1e-3))):
            ref = reference_system(P01, q.kind, np.r_[y, A], borders, lam=P01.lam)[0]
            assert np.array_equal(system(P01, y, A, borders=borders), ref)


def test_refine_point_is_newton_on_the_one_point_system(folds01, ns01):
    """refine_point (batched Jacobian, kept period maps) takes the Newton steps of the defining system
    evaluated one point at a time, column by column: the same iterates, so the same point, bit for bit."""
    for q in (folds01[0], ns01[0]):
        y0, A0 = q.y + 1e-4, q.A + 1e-3
        x = np.r_[y0, A0]
        bd = reference_borders(q.kind, period_map(P01.replace(A=A0), y0)[1])
        f = lambda z: reference_system(P01, q.kind, z, bd, lam=P01.lam)[0]  # noqa: E731
        for _ in range(25):
            dx = np.linalg.solve(reference_jacobian(f, x), -f(x))
            x = x + dx
            if np.max(np.abs(dx)) < 1e-10 * (1 + np.max(np.abs(x))) and np.max(np.abs(f(x))) < 1e-11:
                break
        r = refine_point(P01, q.kind, y0, A0)
        assert r.converged
        assert np.array_equal(r.y, x[:4]) and r.A == abs(x[4])


@pytest.mark.parametrize("kind", ["fold", "ns"])
def test_continuation_path_is_that_of_the_one_point_system(kind, folds01, ns01):
    """continue_curve's first accepted points (λ free: the 6-unknown Jacobian, its A and λ columns) equal those
    of the same continuation with every point of the defining system evaluated alone, bit for bit."""
    start = (folds01 if kind == "fold" else ns01)[0]
    rows, _, _ = continue_curve(P01, kind, start, (0.05, 0.7), 2.5, max_steps=6, ds_max=0.005)
    got = np.array([[r["u"], r["v"], r["du"], r["dv"], r["A"], r["lam"]] for r in rows])
    ref = reference_continuation(P01, kind, start, 6, ds_max=0.005)
    assert len(got) == len(ref) > 3
    assert np.array_equal(got, ref)


def test_a_difference_step_to_negative_lambda_is_the_parameter_error_of_eq_6(folds01):
    """Continued from λ = 1e-7, the tangent's central difference in λ needs λ − h < 0: the ParameterError of
    Params (eq. 6) naming lam, as when every point made its own Params."""
    start = BifurcationPoint(**{**folds01[0].__dict__, "lam": 1e-7})
    with pytest.raises(ParameterError, match=r"lam = -.* need lam >= 0 \(eq. \(6\)"):
        continue_curve(P01, "fold", start, (1e-8, 0.7), 2.5, max_steps=1)
