"""Bifurcation sets in parameter planes (Figs. 4-7): closed-form SN zone, numerical loci, threshold maps."""

import math

import numpy as np
import pytest

from sloshrom import a_sn_critical, fixed_points, hopf_locus, lambda_hopf_critical, lambda_sn_critical, sn_locus
from sloshrom.averaged.hopf import hopf_points_closed
from sloshrom.studies.parameter_maps import critical_map, cusp_grid, horn, isolines, loci_over_lambda, sn_zone_closed

from conftest import FIG8


def test_cusp_grid_ends_and_clusters():
    lam = cusp_grid(0.1, 0.5, 11)
    assert lam[0] == 0.1 and lam[-1] == 0.5
    assert np.all(np.diff(lam) > 0) and np.all(np.diff(np.diff(lam)) < 0)  # denser towards the cusp


@pytest.mark.parametrize("lam", [0.0, 0.05, 0.3, 0.57])
def test_closed_form_zone_is_the_numerical_locus(lam):
    """(16) solved for A (closed form) against the folds of the Jacobian of (11) (numerical)."""
    p = FIG8.replace(lam=lam)
    lo, hi = sn_zone_closed(p, [lam])
    # at lambda = 0 the lower SN sits at A = 0 (a double root of (14) at N0^2 = -S/a with zero forcing);
    # the numerical locus at lambda = 1e-12 puts it at A ~ 4e-12 (A_SN,lower is proportional to lambda)
    num = sn_locus(p.replace(lam=max(lam, 1e-12)))
    assert [lo[0], hi[0]] == pytest.approx(num.tolist(), rel=1e-7, abs=1e-10)


def test_zone_counts_periodic_solutions():
    """Inside (A1, A2) the cubic (14) has three positive roots, outside one (root finding, independent)."""
    p = FIG8.replace(lam=0.2)
    (lo,), (hi,) = sn_zone_closed(p, [0.2])
    for A, n in [(0.5 * lo, 1), (lo * 1.01, 3), (0.5 * (lo + hi), 3), (hi * 0.99, 3), (hi * 1.2, 1)]:
        assert len(fixed_points(p.replace(A=A))) == n


def test_zone_closes_at_the_cusp_17_18():
    lam_cr = lambda_sn_critical(FIG8)
    lo, hi = sn_zone_closed(FIG8, [lam_cr * (1 - 1e-9), lam_cr * (1 + 1e-6)])
    assert lo[0] == pytest.approx(a_sn_critical(FIG8), rel=1e-3) and hi[0] == pytest.approx(
        a_sn_critical(FIG8), rel=1e-3
    )
    assert np.isnan(lo[1]) and np.isnan(hi[1])


def test_horn_joins_the_branches():
    x, y = horn(np.array([0.0, 0.1, 0.2]), np.array([1.0, 2.0, np.nan]), np.array([5.0, 4.0, np.nan]))
    assert x.tolist() == [1.0, 2.0, 4.0, 5.0] and y.tolist() == [0.0, 0.1, 0.1, 0.0]


@pytest.mark.parametrize("beta", [0.0, 5.0, 10.0])
def test_numerical_loci_end_at_17_and_25_and_match_24(beta):
    p = FIG8.replace(beta=beta)
    L = loci_over_lambda(p, 0.002, 1.0, 8, 1000, xtol=1e-6)
    # the cusps are found by bisection on the number of points, not from the closed forms
    assert L.lam_sn[-1] == pytest.approx(lambda_sn_critical(p), abs=2e-5)
    assert L.lam_hopf[-1] == pytest.approx(lambda_hopf_critical(p), abs=2e-5)
    # away from the cusp, the eigenvalue route agrees with the closed-form Hopf condition (24)
    for lam, a, b in zip(L.lam_hopf[:-2], L.hopf_lo[:-2], L.hopf_hi[:-2]):
        assert [a, b] == pytest.approx(hopf_points_closed(p.replace(lam=lam)).tolist(), rel=1e-6)
        assert [a, b] == pytest.approx(hopf_locus(p.replace(lam=lam)).tolist(), rel=1e-9)  # grid independence
    assert np.all(L.sn_lo <= L.sn_hi) and np.all(L.hopf_lo <= L.hopf_hi)


def test_critical_map_masks_where_no_saddle_node():
    sig = np.array([-2.0, 0.5, 1.0, 5.0])
    bb = np.array([0.0, 0.25])
    base = FIG8.replace(beta=0.0)
    m = critical_map(lambda_sn_critical, base, sig, bb)
    # (17) by hand: |sigma/(1-sigma) + beta_bar|/sqrt(3) where k*s < 0 (k > 0: s < 0)
    for i, b in enumerate(bb):
        for j, s in enumerate(sig):
            if s == 1.0 or s / (1 - s) + b >= 0:
                assert np.isnan(m[i, j])
            else:
                assert m[i, j] == pytest.approx(abs(s / (1 - s) + b) / math.sqrt(3), rel=1e-14)
    assert m[1, 3] == pytest.approx(1 / math.sqrt(3), rel=1e-14)  # the Fig. 6/8 set


def test_isolines_of_a_plane_and_masking():
    x = np.linspace(0.0, 1.0, 21)
    y = np.linspace(0.0, 1.0, 11)
    z = x[None, :] + y[:, None]
    ((lx, ly),) = isolines(x, y, z, 1.0)
    assert np.allclose(lx + ly, 1.0, atol=1e-12) and len(lx) > 5
    z[:, x > 0.5] = np.nan
    for lx, ly in isolines(x, y, z, 1.0):
        assert np.all(lx <= 0.5 + 1e-12)
