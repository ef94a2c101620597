"""Saddle-node set (16), thresholds (17)-(18), existence (19)-(20); numerical locus vs closed forms."""

import numpy as np
import pytest

from sloshrom import ParameterError, a_sn_critical, fixed_points, lambda_sn_critical, sn_locus
from sloshrom.averaged.saddle_node import (
    cubic_discriminant,
    paper_a_sn_critical,
    sn_condition,
    sn_exists,
    sn_existence_polynomial,
    sn_existence_sigma_roots,
)
from sloshrom.studies.thresholds import lambda_sn_critical_numeric

from conftest import FIG8


def test_lambda_sn_critical_closed_form_and_numerical_agree_with_paper():
    closed = lambda_sn_critical(FIG8)
    numeric = lambda_sn_critical_numeric(FIG8)
    assert round(closed, 3) == 0.577 and round(numeric, 3) == 0.577
    # bisection to 1e-7 in lambda; the locus near the cusp is resolved by near-miss refinement
    assert abs(closed - numeric) < 1e-5


@pytest.mark.parametrize("lam", [0.05, 0.2, 0.4, 0.55])
def test_sn_locus_points_satisfy_eq16_and_the_discriminant(lam):
    p = FIG8.replace(lam=lam)
    loc = sn_locus(p)
    assert len(loc) == 2
    for A in loc:
        q = p.replace(A=A)
        # (16) and the discriminant are polynomials in A^2 with terms of size ~|scale|; compare relatively
        for f, h in [(sn_condition, 1e-6), (cubic_discriminant, 1e-6)]:
            scale = max(abs(f(q.replace(A=A * (1 + h)))), abs(f(q.replace(A=A * (1 - h)))))
            assert abs(f(q)) < 1e-3 * scale
            # and it changes sign across the point
            assert f(q.replace(A=A * (1 + h))) * f(q.replace(A=A * (1 - h))) < 0


def test_eq16_is_proportional_to_the_cubic_discriminant():
    rng = np.random.default_rng(5)
    for _ in range(20):
        p = FIG8.replace(lam=rng.uniform(0.01, 0.7), A=rng.uniform(0.05, 3))
        assert np.sign(sn_condition(p)) == -np.sign(cubic_discriminant(p)) or abs(cubic_discriminant(p)) < 1e-12


def test_number_of_fixed_points_follows_the_locus():
    p = FIG8.replace(lam=0.4)
    lo, hi = sn_locus(p)
    for A, n in [(0.5 * lo, 1), (lo * 1.001, 3), (0.5 * (lo + hi), 3), (hi * 0.999, 3), (hi * 1.001, 1)]:
        assert len(fixed_points(p.replace(A=A))) == n


def test_a_sn_critical_is_the_largest_A_on_the_locus():
    """(18) against the numerical locus: max over lambda of the upper SN amplitude (reached at the cusp)."""
    lams = np.linspace(0.01, lambda_sn_critical(FIG8) * (1 - 1e-9), 400)
    upper = max(sn_locus(FIG8.replace(lam=l)).max() for l in lams)
    assert upper == pytest.approx(a_sn_critical(FIG8), rel=1e-6)
    assert a_sn_critical(FIG8) == pytest.approx(paper_a_sn_critical(FIG8), rel=1e-14)  # S > 0 here


def test_printed_eq18_fails_where_sn_exists_with_negative_base():
    # eps*beta = 0, sigma < 0, k > 0: SN exists (Starosvetsky & Gendelman case) but (sigma - bb(sigma-1)) < 0
    p = FIG8.replace(sigma=-1.0, beta=0.0, lam=0.05)
    assert sn_exists(p) and len(sn_locus(p)) == 2
    with pytest.raises(ParameterError, match=r"sigma = -1\.0.*\(18\) as printed"):
        paper_a_sn_critical(p)
    lams = np.linspace(0.001, lambda_sn_critical(p) * (1 - 1e-9), 300)
    upper = max(sn_locus(p.replace(lam=l)).max() for l in lams)
    assert upper == pytest.approx(a_sn_critical(p), rel=1e-6)


def test_existence_polynomial_19_and_roots_20():
    for bb in [0.0, 0.25, 0.5, 2.0, 3.0]:
        s1, s2 = sn_existence_sigma_roots(bb)
        for sig in (s1, s2):
            p = FIG8.replace(sigma=sig if sig != 1.0 else 1.0, beta=bb / FIG8.eps)
            assert abs(sn_existence_polynomial(p)) < 1e-12
    rng = np.random.default_rng(9)
    for _ in range(200):
        p = FIG8.replace(
            sigma=rng.uniform(-5, 10), beta=rng.uniform(0, 40), k=rng.choice([-1, 1]) * rng.uniform(0.1, 3)
        )
        if p.sigma == 1.0:
            continue
        s = p.sigma / (1 - p.sigma) + p.beta_bar
        assert (sn_existence_polynomial(p) < 0) == (p.k * s < 0)


def test_existence_matches_numerical_locus():
    rng = np.random.default_rng(11)
    for _ in range(40):
        p = FIG8.replace(
            sigma=rng.uniform(-3, 8),
            beta=rng.uniform(0, 10),
            lam=rng.uniform(0.01, 0.8),
            k=rng.choice([-1, 1]) * rng.uniform(0.3, 3),
        )
        if abs(p.sigma - 1) < 1e-3:
            continue
        s = p.sigma / (1 - p.sigma) + p.beta_bar
        if abs(abs(s) / np.sqrt(3) - p.lam) < 1e-3:
            continue  # too close to the cusp for a yes/no comparison
        assert sn_exists(p) == (sn_locus(p).size == 2)


@pytest.mark.parametrize("n", [1500, 6000])
def test_locus_does_not_move_when_the_grid_is_halved_or_doubled(n):
    for lam in [0.1, 0.57]:
        p = FIG8.replace(lam=lam)
        assert np.allclose(sn_locus(p, grid_points=n), sn_locus(p), rtol=1e-10)


def test_bad_input_errors():
    with pytest.raises(ParameterError, match=r"sigma = 1\.0.*sigma != 1.*\(17\)"):
        lambda_sn_critical(FIG8.replace(sigma=1.0))
    with pytest.raises(ParameterError, match=r"k = 0\.0.*k != 0.*\(14\)"):
        lambda_sn_critical(FIG8.replace(k=0.0))
    with pytest.raises(ParameterError, match=r"sigma = 5\.0.*\(19\)"):
        lambda_sn_critical(FIG8.replace(k=-1.0))
    with pytest.raises(ParameterError, match=r"\(19\)"):
        a_sn_critical(FIG8.replace(k=-1.0))
    assert sn_locus(FIG8.replace(k=0.0)).size == 0
    assert sn_locus(FIG8.replace(lam=0.6)).size == 0


@pytest.mark.parametrize("changes", [dict(k=-1.0), dict(sigma=0.5), dict(sigma=2.0, beta=0.0, k=-1.0)])
def test_printed_eq18_refuses_where_no_saddle_node_exists_for_any_lambda(changes):
    """(18) as printed is A_SN,cr too: where k*s >= 0 (19) it refuses, as a_sn_critical does, though its
    base sigma - eps*beta*(sigma - 1) is positive there (so it used to return a number)."""
    p = FIG8.replace(**changes)
    s = p.sigma / (1 - p.sigma) + p.beta_bar
    assert p.k * s > 0 and p.sigma - p.beta_bar * (p.sigma - 1) > 0
    with pytest.raises(ParameterError, match=rf"sigma = {p.sigma!r}".replace(".", r"\.") + r".*\(19\).*no fold"):
        paper_a_sn_critical(p)
    with pytest.raises(ParameterError, match=r"\(19\)"):
        a_sn_critical(p)
    # independently: the numerical locus of (11) is empty at every damping
    for lam in np.concatenate([[0.0, 1e-3], np.linspace(0.01, 3.0, 40)]):
        assert sn_locus(p.replace(lam=float(lam))).size == 0


@pytest.mark.parametrize("changes", [{}, {"sigma": 0.5, "beta": 2.0, "k": -1.0}, {"sigma": 0.0, "beta": 1.0}])
def test_sn_points_at_zero_damping_match_the_closed_form_16(changes):
    # at lambda = 0 the branch meets A = 0 on the backbone, where phi_20 of (13) is 0/0: the numerical route
    # (Jacobian determinant along the branch) must still find that fold, A = 0 (16), and the upper one,
    # without a NaN (it used to stop in brentq, "the function value is NaN")
    from sloshrom.averaged.saddle_node import sn_forcing_closed, sn_points

    p = FIG8.replace(lam=0.0, **changes)
    A, N = sn_points(p)
    closed = sn_forcing_closed(p)
    assert np.all(np.isfinite(A)) and np.all(np.isfinite(N)) and len(A) == len(closed)
    # A from (13) at the root N: the root to 1e-14 (brentq), A = 0 to round-off of the backbone's q ~ 1e-16
    np.testing.assert_allclose(A, closed, rtol=1e-9, atol=1e-12)
