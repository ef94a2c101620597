"""Hopf condition (24), frequency, closed form (25), and the eigenvalue route."""
import numpy as np
import pytest

from sloshrom import ParameterError, fixed_points, hopf_locus, lambda_hopf_critical
from sloshrom.averaged.hopf import hopf_frequency, hopf_points, hopf_points_closed, paper_hopf_frequency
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
