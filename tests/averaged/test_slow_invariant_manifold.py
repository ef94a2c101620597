"""SIM (31)-(32), slow flow (33)-(37), regular fixed points (38)-(39), folded singularities and A_SMR (40)-(45)."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from sloshrom import ParameterError, a_smr_critical, fixed_points
from sloshrom.averaged.slow_invariant_manifold import (
    a_smr,
    a_smr_critical_numeric,
    folded_singularities,
    paper_rho,
    regular_fixed_points,
    rho,
    sim_curve,
    sim_folds,
    slow_flow_denominator,
    slow_flow_numerators,
    slow_flow_rhs,
    xi_matrix,
)

from conftest import FIG13


def test_a_smr_critical_closed_form_and_numerical_agree_with_paper():
    closed, numeric = a_smr_critical(FIG13), a_smr_critical_numeric(FIG13)
    assert round(closed, 3) == 0.176 and round(numeric, 3) == 0.176
    assert abs(closed - numeric) < 1e-9


@pytest.mark.parametrize("lam", [0.01, 0.1, 0.3, 0.5, 0.57])
@pytest.mark.parametrize("k", [0.5, 4 / 3, 5.0])
def test_a_smr_both_ways_over_parameters(lam, k):
    p = FIG13.replace(lam=lam, k=k)
    assert a_smr_critical_numeric(p) == pytest.approx(a_smr_critical(p), rel=1e-8)
    assert a_smr_critical(p) == pytest.approx(min(a_smr(p)), rel=1e-14)


def test_folds_are_extrema_of_the_sim_and_roots_of_g():
    lam, k = 0.2, 4 / 3
    N1, N2 = sim_folds(lam, k)
    p = FIG13
    for N in (N1, N2):
        assert abs(slow_flow_denominator(N, p)) < 1e-13
        h = 1e-6
        d = (sim_curve(N + h, lam, k) - sim_curve(N - h, lam, k)) / (2 * h)
        assert abs(d) < 1e-8
    # between the folds the SIM decreases (unstable middle branch), eq. (31)
    Ns = np.linspace(N1, N2, 50)[1:-1]
    assert np.all(np.diff(sim_curve(Ns, lam, k)) < 0)
    # numerically located extrema agree with (32)
    r = minimize_scalar(
        lambda N: sim_curve(N, lam, k), bounds=(N1 + 0.05, 2.0), method="bounded", options={"xatol": 1e-12}
    )
    assert r.x == pytest.approx(N2, abs=1e-6)


def test_slow_flow_36_solves_the_linear_system_34():
    """(36) against a direct numerical solve of (34) for D1 Phi, with G from (28) (corrected bracket)."""
    p = FIG13.replace(sigma=0.7)  # sigma != 0 so that every sigma term is exercised
    rng = np.random.default_rng(0)
    lam, k, s, A = p.lam, p.k, p.sigma, p.A
    for _ in range(10):
        N, th = rng.uniform(0.1, 1.5), rng.uniform(0, 2 * np.pi)
        Phi = N * np.exp(1j * th)
        G = -(1 + 1j * (1 - s) * (lam + 1j)) * Phi / 4 - 3 * k * (1 - s) / 16 * abs(Phi) ** 2 * Phi + 1j * A / 4
        # (lam + i)/2 D - (3ki/4)|Phi|^2 D - (3ki/8) Phi^2 conj(D) = G, as a real 2x2 system in D
        a = (lam + 1j) / 2 - 0.75j * k * abs(Phi) ** 2
        b = -0.375j * k * Phi**2
        M = np.array([[a.real + b.real, -a.imag + b.imag], [a.imag + b.imag, a.real - b.real]])
        D = np.linalg.solve(M, [G.real, G.imag])
        D = D[0] + 1j * D[1]
        dN = (D * np.exp(-1j * th)).real
        dth = (D * np.exp(-1j * th)).imag / N
        assert np.allclose(slow_flow_rhs(0, (N, th), p), [dN, dth], rtol=1e-11, atol=1e-13)


def test_det_xi_is_minus_A2_g():
    rng = np.random.default_rng(2)
    for _ in range(10):
        N = rng.uniform(0.1, 2)
        p = FIG13.replace(A=rng.uniform(0.1, 1))
        assert np.linalg.det(xi_matrix(N, p)) == pytest.approx(-(p.A**2) * slow_flow_denominator(N, p), rel=1e-12)


def test_rho_from_f2_and_printed_appendix_e():
    p = FIG13.replace(sigma=0.6)
    rng = np.random.default_rng(4)
    for _ in range(5):
        N, th = rng.uniform(0.2, 1.5), rng.uniform(0, 6)
        f1, f2 = slow_flow_numerators(N, th, p)
        lhs = xi_matrix(N, p) @ [np.cos(th), np.sin(th)]
        assert lhs[0] - rho(N, p)[0] == pytest.approx(f1, abs=1e-12)
        assert lhs[1] - rho(N, p)[1] == pytest.approx(N * f2, abs=1e-12)
    # the printed rho_2 lacks (1 - sigma) on N^5: equal at sigma = 0 only
    assert np.allclose(rho(0.8, FIG13), paper_rho(0.8, FIG13))
    assert not np.allclose(rho(0.8, p), paper_rho(0.8, p))


@pytest.mark.parametrize("A", [0.05, 0.3, 0.8])
@pytest.mark.parametrize("sigma", [0.0, 0.5, 3.0])
def test_regular_fixed_points_are_those_of_14_with_beta_zero(A, sigma):
    p = FIG13.replace(A=A, sigma=sigma)
    reg = regular_fixed_points(p)
    ref = np.array([f.N for f in fixed_points(p.replace(beta=0.0))])
    assert len(reg) == len(ref) and np.allclose(reg, ref, atol=1e-10)


def test_folded_singularities_zero_both_numerators():
    p = FIG13  # A = 0.3 > A_cr,SMR = 0.176: the lower fold carries two folded singularities
    fs = folded_singularities(p)
    assert len(fs) == 2
    for N0, th in fs:
        f1, f2 = slow_flow_numerators(N0, th, p)
        assert abs(f1) < 1e-12 and abs(f2) < 1e-12
    assert folded_singularities(p.replace(A=0.17)) == []


def test_bad_input_errors():
    with pytest.raises(ParameterError, match=r"k = -1\.0.*k > 0.*\(32\), \(41\)"):
        a_smr_critical(FIG13.replace(k=-1.0))
    with pytest.raises(ParameterError, match=r"k = 0\.0.*k > 0"):
        a_smr_critical(FIG13.replace(k=0.0))
    lam = 1 / math.sqrt(3)
    with pytest.raises(ParameterError, match=r"lam = 0\.577.*lam < 1/sqrt\(3\).*\(44\)"):
        a_smr_critical(FIG13.replace(lam=lam))
    with pytest.raises(ParameterError, match=r"lam = 0\.7"):
        sim_folds(0.7, 4 / 3)
    with pytest.raises(ParameterError, match=r"A = 0\.0.*\(38\)"):
        regular_fixed_points(FIG13.replace(A=0.0))


def test_sim_plane_puts_the_fixed_points_of_11_on_its_slow_manifold():
    """Fixed points from root finding of (14) lie on 4N^2|c22 + c23 - c24 N^2|^2 (sim_curve_averaged)."""
    from sloshrom.averaged.slow_invariant_manifold import sim_curve_averaged, sim_plane
    from conftest import FIG8

    for p in (FIG13, FIG8, FIG8.replace(lam=0.1, A=1.4)):
        for f in fixed_points(p):
            N, C4 = sim_plane(p, f.phi1, f.phi2)
            assert N == pytest.approx(f.N, rel=1e-14)
            assert C4 == pytest.approx(float(sim_curve_averaged(f.N, p)), rel=1e-9)


def test_slow_manifold_of_11_tends_to_the_sim_31():
    from sloshrom.averaged.slow_invariant_manifold import sim_curve_averaged

    N = np.linspace(0.0, 1.5, 31)
    for eps in (1e-2, 1e-4, 1e-6):
        p = FIG13.replace(eps=eps, sigma=0.0, beta=0.0)
        err = np.max(np.abs(sim_curve_averaged(N, p) - sim_curve(N, p.lam, p.k)))
        assert err < 40 * eps  # O(eps): the coefficients of (11) differ from those of (28) by O(eps)
    assert np.max(np.abs(sim_curve_averaged(N, FIG13) - sim_curve(N, 0.2, 4 / 3))) > 0.01  # but not at eps = 0.05


def test_sim_stability_is_the_sign_of_the_determinant_of_the_fast_flow_29():
    """Finite-difference Jacobian of D0 phi = C - [(lam/2 + i/2) phi - (3ki/8)|phi|^2 phi] at SIM points."""
    from sloshrom.averaged.slow_invariant_manifold import sim_stable

    lam, k = 0.2, 4 / 3
    N1, N2 = sim_folds(lam, k)

    def f(y):
        z = y[0] + 1j * y[1]
        r = -((lam / 2 + 0.5j) * z - 0.375j * k * abs(z) ** 2 * z)
        return np.array([r.real, r.imag])

    for N in np.linspace(0.05, 1.4, 28):
        y0, h = np.array([N * np.cos(0.3), N * np.sin(0.3)]), 1e-6
        J = np.column_stack([(f(y0 + h * e) - f(y0 - h * e)) / (2 * h) for e in np.eye(2)])
        stable = np.all(np.linalg.eigvals(J).real < 0)
        assert stable == bool(sim_stable(N, lam, k))
        assert stable == (not (N1 < N < N2))


def test_sim_folds_refuse_negative_damping():
    """sim_folds takes lambda as a bare number: lambda < 0 is outside (6) (and would make (44)-(45) negative)."""
    with pytest.raises(ParameterError, match=r"lam = -0\.1.*lam >= 0.*\(6\)"):
        sim_folds(-0.1, 4 / 3)
    with pytest.raises(ParameterError, match=r"lam = nan.*lam >= 0"):
        sim_folds(float("nan"), 4 / 3)
    # lambda = 0 is allowed: the folds of (31) at lambda = 0 are where d/dZ of Z(1 - 3kZ/4)^2 vanishes
    N1, N2 = sim_folds(0.0, 4 / 3)
    assert slow_flow_denominator(N1, FIG13.replace(lam=0.0)) == pytest.approx(0.0, abs=1e-12)
    assert slow_flow_denominator(N2, FIG13.replace(lam=0.0)) == pytest.approx(0.0, abs=1e-12)
