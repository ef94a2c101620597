"""Jacobian (22), characteristic polynomial (23) with Appendix C, and where stability changes."""

import numpy as np
import pytest

from sloshrom import fixed_points
from sloshrom.averaged.hopf import hopf_points
from sloshrom.averaged.saddle_node import sn_points
from sloshrom.averaged.fixed_points import branch_phi2
from sloshrom.averaged.slow_flow import averaged_rhs_real, to_real
from sloshrom.averaged.stability import (
    characteristic_coefficients,
    eigenvalues,
    jacobian_complex,
    jacobian_real,
    paper_characteristic_coefficients,
)

from conftest import FIG8, FIG13

rng = np.random.default_rng(3)
PS = [FIG8, FIG8.replace(lam=0.1, beta=0.0), FIG13, FIG8.replace(sigma=-2.0, k=-1.0, eps=0.2)]


@pytest.mark.parametrize("p", PS)
def test_analytic_jacobian_equals_finite_differences(p):
    for _ in range(5):
        y = rng.normal(size=4)
        J = jacobian_real(p, y[2] + 1j * y[3])
        h = 1e-6
        fd = np.column_stack(
            [(averaged_rhs_real(0, y + h * e, p) - averaged_rhs_real(0, y - h * e, p)) / (2 * h) for e in np.eye(4)]
        )
        # central differences: error O(h^2 * f''') ~ 1e-12, plus round-off 1e-16/h ~ 1e-10
        assert np.max(np.abs(J - fd)) < 1e-8


@pytest.mark.parametrize("p", PS)
def test_complex_form_22_has_the_same_eigenvalues(p):
    for f in fixed_points(p):
        a = np.linalg.eigvals(jacobian_complex(p, f.phi2))
        b = np.linalg.eigvals(jacobian_real(p, f.phi2))
        # match each eigenvalue to its nearest counterpart (sorting is fragile for conjugate pairs)
        assert max(np.min(np.abs(b - z)) for z in a) < 1e-12
        assert max(np.min(np.abs(a - z)) for z in b) < 1e-12


@pytest.mark.parametrize("p", PS)
def test_characteristic_coefficients_are_those_of_the_jacobian(p):
    """gamma_i of (23), derived, against numpy's characteristic polynomial of the numeric Jacobian."""
    for N in [0.0, 0.3, 0.9, 1.7]:
        phi2 = N * np.exp(1j * rng.uniform(0, 2 * np.pi))
        ref = np.poly(jacobian_real(p, phi2))[1:]
        got = np.array(characteristic_coefficients(p, N))
        assert np.allclose(got, ref, rtol=1e-10, atol=1e-13)


def test_printed_appendix_c_differs_in_gamma2_only():
    p = FIG8
    d = np.array(characteristic_coefficients(p, 1.0)) - np.array(paper_characteristic_coefficients(p, 1.0))
    assert np.allclose(d[[0, 2, 3]], 0, atol=1e-15) and abs(d[1]) > 1e-2
    # the two misprints (eps*sigma^2 vs eps^2*sigma; eps^2*sigma vs eps^2*sigma^2) vanish at sigma = 0
    q = FIG13
    assert np.allclose(characteristic_coefficients(q, 0.7), paper_characteristic_coefficients(q, 0.7), atol=1e-15)


@pytest.mark.parametrize("lam", [0.1, 0.2, 0.4, 0.5])
def test_unstable_count_changes_exactly_at_sn_and_hopf_points(lam):
    """Walk the branch in N: the number of eigenvalues with Re > 0 changes by one at each SN point,
    by two at each Hopf point, and nowhere else; the stable flag changes only at such points."""
    p = FIG8.replace(lam=lam)
    N = np.linspace(1e-3, 3.0, 30001)
    ev = eigenvalues(p, branch_phi2(p, N))
    n_unstable = np.sum(ev.real > 0, axis=-1)
    jumps = np.flatnonzero(n_unstable[1:] != n_unstable[:-1])
    N_jump = 0.5 * (N[jumps] + N[jumps + 1])
    step = np.abs(n_unstable[jumps + 1] - n_unstable[jumps])
    _, N_sn = sn_points(p)
    _, N_h = hopf_points(p)
    dN = N[1] - N[0]
    expected = sorted([(n, 1) for n in N_sn] + [(n, 2) for n in N_h])
    assert len(expected) == len(jumps)
    for (n_exp, s_exp), n_got, s_got in zip(expected, N_jump, step):
        assert abs(n_exp - n_got) <= dN and s_exp == s_got
    stable = n_unstable == 0
    flips = 0.5 * (N[1:] + N[:-1])[stable[1:] != stable[:-1]]
    assert all(np.min(np.abs(np.array([e for e, _ in expected]) - f)) <= dN for f in flips)


def test_eigenvalues_sorted_by_real_part():
    ev = eigenvalues(FIG8, 0.9 + 0.1j)
    assert np.all(np.diff(ev.real) <= 0)


def test_real_and_complex_jacobian_at_fixed_point_state_vector():
    f = fixed_points(FIG8)[0]
    y = to_real((f.phi1, f.phi2))
    assert np.allclose(averaged_rhs_real(0, y, FIG8), 0, atol=1e-12)
