"""Dodge's modal masses of a cylindrical tank (Fig. 2): zeros of J1', limits, convergence of m0."""

import numpy as np
import pytest
from scipy.special import jvp

from sloshrom import ParameterError
from sloshrom.model.linear_sloshing import bessel_j1p_zeros, fixed_mass_ratio, fixed_mass_tail_bound, modal_mass_ratios


def test_zeros_of_j1_prime_are_zeros_and_match_the_tabulated_values():
    xi = bessel_j1p_zeros(50)
    assert np.max(np.abs(jvp(1, xi))) < 1e-12
    # Dodge (NASA SP-106) / Abramson tabulate 1.841, 5.331, 8.536 (4 decimals: 1.8412, 5.3314, 8.5363)
    assert np.round(xi[:3], 4).tolist() == [1.8412, 5.3314, 8.5363]
    assert np.all(np.diff(xi) > 0)


@pytest.mark.parametrize("h_over_d", [0.1, 0.3, 0.5, 1.0, 2.0])
def test_first_mode_matches_dodge_table_6_1(h_over_d):
    """SP-106 Table 6.1: m1 = mT (d/(4.4 h)) tanh(3.68 h/d), d = 2R (constants rounded to 2-3 digits)."""
    table = (1.0 / (4.4 * h_over_d)) * np.tanh(3.68 * h_over_d)
    ours = modal_mass_ratios(2.0 * h_over_d, 1)[0]
    # rounding of 2 xi_1 = 3.6824 to 3.68 and of xi_1 (xi_1^2 - 1) = 4.4005 to 4.4: relative change < 1e-3
    assert ours == pytest.approx(table, rel=1e-3)


def test_shallow_limit_all_liquid_sloshes():
    """h -> 0: m_n/m_F -> 2/(xi_n^2 - 1) and sum_n 1/(j'_{1,n}^2 - 1) = 1/2 (Rayleigh-type sum), so m0 -> 0."""
    h = 1e-6
    m = modal_mass_ratios(np.array([h]), 5)[:, 0]
    xi = bessel_j1p_zeros(5)
    assert np.allclose(m, 2.0 / (xi * xi - 1.0), rtol=1e-9)
    M = 20000
    assert abs(fixed_mass_ratio(h, M)) <= fixed_mass_tail_bound(M)


def test_deep_limit_almost_no_liquid_sloshes():
    assert fixed_mass_ratio(100.0, 2000) > 0.99
    # m1 R/h -> 2/(xi (xi^2 - 1)) for h >> R
    xi1 = bessel_j1p_zeros(1)[0]
    assert modal_mass_ratios(100.0, 1)[0] * 100.0 == pytest.approx(2.0 / (xi1 * (xi1**2 - 1)), rel=1e-12)


def test_modal_masses_decrease_with_mode_number_at_every_depth():
    h = np.linspace(0.02, 6.0, 300)
    m = modal_mass_ratios(h, 10)
    assert np.all(np.diff(m, axis=0) < 0)
    assert np.all(m > 0)


def test_m0_truncation_converges_within_the_tail_bound():
    h = np.array([0.02, 0.1, 1.0, 4.0])
    for M in (10, 100, 2000):
        change = np.abs(fixed_mass_ratio(h, M) - fixed_mass_ratio(h, 2 * M))
        assert np.all(change <= fixed_mass_tail_bound(M))


def test_tail_bound_holds():
    xi = bessel_j1p_zeros(200000)
    terms = 2.0 / (xi * xi - 1.0)  # the largest possible m_n/m_F (tanh x <= x)
    for M in (1, 3, 10, 100, 2000):
        # terms beyond 200000 add < 2/((pi^2 - 4/9)(199999.5)) < 1.1e-6
        assert terms[M:].sum() + 1.1e-6 <= fixed_mass_tail_bound(M)


def test_bad_input():
    with pytest.raises(ParameterError, match="h_over_R"):
        modal_mass_ratios([0.5, 0.0], 3)
    with pytest.raises(ParameterError, match="n_modes"):
        bessel_j1p_zeros(0)
