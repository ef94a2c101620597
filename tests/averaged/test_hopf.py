"""Hopf condition (24), frequency, closed form (25), and the eigenvalue route."""

import numpy as np
import pytest
from hypothesis import assume, event, given, settings
from hypothesis import strategies as st

from sloshrom import ParameterError, Params, fixed_points, hopf_locus, lambda_hopf_critical
from sloshrom.averaged.hopf import (
    hopf_frequency,
    hopf_linear_coefficient,
    hopf_points,
    hopf_points_closed,
    paper_hopf_frequency,
)
from sloshrom.averaged.fixed_points import branch_phi2
from sloshrom.averaged.stability import eigenvalues
from sloshrom.studies.thresholds import lambda_hopf_critical_numeric

from conftest import FIG8


def test_lambda_hopf_critical_closed_form_and_numerical_agree_with_paper():
    closed = lambda_hopf_critical(FIG8)
    numeric = lambda_hopf_critical_numeric(FIG8)
    assert round(closed, 3) == 0.268 and round(numeric, 3) == 0.268
    assert abs(closed - numeric) < 1e-5


@pytest.mark.parametrize("beta", [0.0, 5.0, 10.0])
@pytest.mark.parametrize("frac", [0.1, 0.5, 0.9, 0.99])
def test_eigenvalue_route_equals_corrected_eq24(beta, frac):
    p = FIG8.replace(beta=beta)
    p = p.replace(lam=frac * lambda_hopf_critical(p))
    num, closed = hopf_locus(p), hopf_points_closed(p)
    assert len(num) == 2 and np.allclose(num, closed, rtol=1e-8)


def test_no_hopf_above_lambda_critical():
    p = FIG8.replace(lam=1.01 * lambda_hopf_critical(FIG8))
    assert hopf_locus(p).size == 0 and hopf_points_closed(p).size == 0


def test_printed_appendix_c_misses_the_hopf_points():
    """With gamma_2 as printed, (24) has no positive root at the Fig. 8b set; the eigenvalues do cross."""
    p = FIG8.replace(lam=0.1)
    assert hopf_locus(p).size == 2
    assert hopf_points_closed(p, printed=True).size == 0


def test_hopf_frequency_is_the_imaginary_part_at_the_crossing():
    for lam in [0.1, 0.2]:
        p = FIG8.replace(lam=lam)
        for N in hopf_points(p)[1]:
            ev = eigenvalues(p, branch_phi2(p, N))
            pair = ev[np.argmin(np.abs(ev.real))]
            assert abs(pair.real) < 1e-9
            assert abs(pair.imag) == pytest.approx(hopf_frequency(p), rel=1e-9)
    assert abs(hopf_frequency(FIG8) - paper_hopf_frequency(FIG8)) > 0.04  # sigma vs sigma^2 in (24): 0.164 vs 0.122


def test_bad_input_errors():
    with pytest.raises(ParameterError, match=r"lam = 0\.0.*lam > 0.*\(22\)"):
        hopf_locus(FIG8.replace(lam=0.0))
    with pytest.raises(ParameterError, match=r"lam = 0\.0.*\(24\)"):
        hopf_points_closed(FIG8.replace(lam=0.0))
    with pytest.raises(ParameterError, match=r"k = 0\.0.*k != 0.*\(24\)"):
        lambda_hopf_critical(FIG8.replace(k=0.0))
    assert hopf_locus(FIG8.replace(k=0.0)).size == 0


def test_stability_flag_flips_across_a_hopf_point_on_the_lower_branch():
    p = FIG8.replace(lam=0.1)
    A, N = hopf_points(p)

    # the first Hopf point (A = 1.369 here) lies on the lower branch, which is stable below it
    def nearest(a):
        return min(fixed_points(p.replace(A=a)), key=lambda f: abs(f.N - N[0]))

    assert nearest(A[0] * (1 - 1e-4)).stable and not nearest(A[0] * (1 + 1e-4)).stable


# --- where (24) has no positive root N0^2 for any lambda: lambda_hopf_critical refuses ------------------
# (24)/(-gamma_1^2 eps (1+eps sigma)^2 / (16 (1+eps)^2)) = (27/16) y^2 + 3u y + u^2 + lam^2 (1+eps)^2, y = k(1+eps)Z,
# u = eps*beta*(1+eps) + eps*sigma - 1: roots of one sign (product > 0), sum -16u/9, so Z > 0 needs k*u < 0.


#: dampings scanned by the numerical checks: every lambda_H,cr of the sets below is < 3
LAM_GRID = np.concatenate([np.geomspace(1e-3, 0.05, 8), np.linspace(0.06, 3.0, 40)])

NO_HOPF = {
    "k>0, u>0": Params(eps=0.2, sigma=3.0, beta=5.0, k=1.0, lam=0.1, A=0.0),  # u = 0.8
    "k<0, u<0 (softening set)": Params(eps=0.05, sigma=0.0, beta=1.0, k=-4 / 3, lam=0.1, A=0.0),  # u = -0.9475
    "u = 0": Params(eps=0.5, sigma=2.0, beta=0.0, k=1.0, lam=0.1, A=0.0),  # eps*sigma = 1 exactly
    "Fig. 6/8 set, beta_bar = 1": FIG8.replace(beta=20.0),  # u = 0.3025
}


def _hopf_lambdas(p, grid=LAM_GRID):
    """The dampings of ``grid`` at which the eigenvalue route finds a Hopf point (no use of (24)-(25))."""
    return [l for l in grid if hopf_locus(p.replace(lam=float(l))).size]


@pytest.mark.parametrize("name", list(NO_HOPF))
def test_lambda_hopf_critical_refuses_where_the_hopf_set_is_empty_for_every_lambda(name):
    p = NO_HOPF[name]
    assert p.k * hopf_linear_coefficient(p) >= 0.0
    with pytest.raises(
        ParameterError,
        match=rf"k = {p.k!r}".replace(".", r"\.")
        + r".*k\*\(eps\*beta\*\(1 \+ eps\) \+ eps\*sigma - 1\) < 0 \(eqs\. \(24\), \(25\)\)"
        rf".*sigma = {p.sigma:g}.*no Hopf point",
    ):
        lambda_hopf_critical(p)
    # independently: no eigenvalue pair of (22) on the imaginary axis anywhere on the branch, at any lambda
    assert _hopf_lambdas(p) == []
    # and the closed-form roots of (24) are not positive either
    assert all(hopf_points_closed(p.replace(lam=float(l))).size == 0 for l in LAM_GRID)


@pytest.mark.parametrize("name", ["k>0, u>0", "k<0, u<0 (softening set)"])
def test_flipping_the_sign_of_k_gives_hopf_points_up_to_lambda_critical(name):
    """The refusal is the sign condition, not a property of |k| or |u|: with -k the same set has Hopf points."""
    p = NO_HOPF[name].replace(k=-NO_HOPF[name].k)
    lc = lambda_hopf_critical(p)
    assert lc == pytest.approx(abs(hopf_linear_coefficient(p)) / (np.sqrt(3) * (1 + p.eps)), rel=1e-14)
    assert hopf_locus(p.replace(lam=0.5 * lc)).size == 2 and hopf_locus(p.replace(lam=1.01 * lc)).size == 0


def test_paper_sets_keep_lambda_hopf_critical():
    """Figs. 6-8 (0.268), 13 and 14d: k*u < 0, the value of (25) is returned unchanged."""
    fig14d = Params(eps=0.1, sigma=-0.2, beta=0.0, k=5.0, lam=0.1, A=0.0)
    for p, printed in [(FIG8, 0.268), (FIG8.replace(sigma=0.0, beta=1.0), None), (fig14d, None)]:
        lc = lambda_hopf_critical(p)
        assert lc == abs(p.beta_bar + (p.eps * p.sigma - 1.0) / (1.0 + p.eps)) / np.sqrt(3.0)
        assert printed is None or round(lc, 3) == printed
        assert hopf_locus(p.replace(lam=0.9 * lc)).size == 2


def _numerical_lambda_critical(p):
    """Largest damping with a Hopf point, from the eigenvalue route alone: last grid point with a Hopf point,
    then bisection to 1e-7 between it and the next grid point. None if no grid point has one."""
    found = _hopf_lambdas(p)
    if not found:
        return None
    lo = found[-1]
    i = int(np.searchsorted(LAM_GRID, lo))
    assert i + 1 < len(LAM_GRID), "lambda grid too short"
    hi = LAM_GRID[i + 1]
    while hi - lo > 1e-7:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if hopf_locus(p.replace(lam=mid)).size else (lo, mid)
    return 0.5 * (lo + hi)


@settings(max_examples=25, deadline=None, derandomize=True)
@given(
    eps=st.floats(0.02, 0.3),
    sigma=st.floats(-3.0, 8.0),
    beta=st.floats(0.0, 10.0),
    k=st.floats(0.2, 3.0),
    k_sign=st.sampled_from([-1.0, 1.0]),
)
def test_lambda_hopf_critical_raises_exactly_where_the_numerical_hopf_set_is_empty(eps, sigma, beta, k, k_sign):
    """Over random sets: (25) raises iff the eigenvalue route finds no Hopf point at any lambda of LAM_GRID,
    and otherwise equals the largest such lambda (bisection, 1e-7) to 1e-5.

    Margin for the grid resolution: sets whose (25) value |eps*beta + (eps*sigma - 1)/(1 + eps)|/sqrt(3) is
    below 2e-3 (twice the first grid point) are skipped, since a grid cannot see a Hopf set that short."""
    p = Params(eps=eps, sigma=sigma, beta=beta, k=k_sign * k, lam=0.1, A=0.0)
    formula = abs(eps * beta + (eps * sigma - 1.0) / (1.0 + eps)) / np.sqrt(3.0)
    assume(formula > 2e-3)
    numeric = _numerical_lambda_critical(p)
    event("no Hopf point at any lambda" if numeric is None else "Hopf points up to lambda_cr")
    if numeric is None:
        with pytest.raises(ParameterError, match=r"\(24\), \(25\)"):
            lambda_hopf_critical(p)
    else:
        assert lambda_hopf_critical(p) == pytest.approx(numeric, abs=1e-5)
