"""Fixed points of (11): residual of (12), the cubic (14) with Appendix A, and counts (property-based)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import fsolve

from sloshrom import Params, ParameterError, fixed_points, sn_locus
from sloshrom.averaged.fixed_points import alpha, amplitude_cubic, branch_forcing, fixed_point_residual
from sloshrom.averaged.saddle_node import cubic_discriminant
from sloshrom.averaged.slow_flow import averaged_rhs_real
from sloshrom.averaged.stability import jacobian_real

from conftest import FIG8


@pytest.mark.parametrize("A", [0.1, 1.0, 1.4, 1.62, 2.5])
@pytest.mark.parametrize("lam", [0.1, 0.4, 0.6])
def test_fixed_points_solve_eq12(lam, A):
    p = FIG8.replace(lam=lam, A=A)
    fps = fixed_points(p)
    assert len(fps) in (1, 3)
    for f in fps:
        assert fixed_point_residual(p, f.phi1, f.phi2) < 1e-12
        assert abs(f.N - abs(f.phi2)) < 1e-15 and abs(f.theta - np.angle(f.phi2)) < 1e-15
        # and the printed amplitude cubic (14) with Appendix A, relative to its largest term
        a1, a2, a3, a4 = alpha(p)
        scale = max(abs(a1 * f.Z), abs(a2 * f.Z**2), abs(a3 * f.Z**3), abs(a4))
        assert abs(amplitude_cubic(p, f.Z)) < 1e-12 * scale
    assert [f.N for f in fps] == sorted(f.N for f in fps)


def test_fixed_points_found_by_newton_from_random_starts_are_listed():
    """An independent route: fsolve on the real 4-D system (11) from many starts."""
    p = FIG8.replace(lam=0.4, A=1.62)
    listed = np.array([f.N for f in fixed_points(p)])
    assert len(listed) == 3
    rng = np.random.default_rng(1)
    found = set()
    for _ in range(200):
        y, info, ier, _ = fsolve(
            lambda y: averaged_rhs_real(0.0, y, p), rng.normal(scale=1.0, size=4), full_output=True, xtol=1e-13
        )
        if ier == 1 and np.max(np.abs(averaged_rhs_real(0.0, y, p))) < 1e-11:
            found.add(round(float(np.hypot(y[2], y[3])), 8))
    found = np.array(sorted(found))
    assert len(found) == 3
    assert np.allclose(found, listed, atol=1e-7)


def test_stability_from_eigenvalues():
    fps = fixed_points(FIG8.replace(lam=0.4, A=1.62))
    for f in fps:
        ev = np.linalg.eigvals(jacobian_real(FIG8, f.phi2))
        assert f.stable == bool(np.all(ev.real < 0))
    # the middle of three is a saddle: one real positive eigenvalue
    assert [f.stable for f in fps] == [True, False, True]
    assert np.sum(fps[1].eigenvalues.real > 0) == 1 and abs(fps[1].eigenvalues[0].imag) == 0.0


def test_branch_forcing_is_inverse_of_fixed_points():
    p = FIG8.replace(lam=0.4, A=1.62)
    for f in fixed_points(p):
        assert branch_forcing(p, f.N) == pytest.approx(p.A, rel=1e-13)


def test_sigma_equal_one_has_the_unique_fixed_point_phi2_iA():
    # (14) breaks at sigma = 1 (Appendix A), but (12) does not: phi20 = iA
    p = Params(eps=0.05, sigma=1.0, beta=5.0, k=4 / 3, lam=0.4, A=0.7)
    fps = fixed_points(p)
    assert len(fps) == 1 and abs(fps[0].phi2 - 0.7j) < 1e-13
    with pytest.raises(ParameterError, match=r"sigma = 1\.0.*sigma != 1.*\(14\), Appendix A"):
        alpha(p)


def test_k_zero_linear_model_has_one_fixed_point():
    p = FIG8.replace(k=0.0)
    fps = fixed_points(p)
    assert len(fps) == 1 and fixed_point_residual(p, fps[0].phi1, fps[0].phi2) < 1e-13


def test_unforced_undamped_circle_is_refused():
    with pytest.raises(ParameterError, match=r"A = 0\.0.*circle"):
        fixed_points(FIG8.replace(A=0.0, lam=0.0))


# --- property-based: counts inside and outside the saddle-node region ----------------------------------


@st.composite
def sn_params(draw):
    """Valid parameters with k*s < 0, s = sigma/(1-sigma) + eps*beta: SN exists for small lambda (19)."""
    eps = draw(st.floats(0.01, 0.2))
    case = draw(st.sampled_from(["hard, sigma > 1", "hard, sigma < 0", "soft, 0 < sigma < 1"]))
    if case == "hard, sigma > 1":
        k, sigma = draw(st.floats(0.2, 5.0)), draw(st.floats(1.2, 12.0))
    elif case == "hard, sigma < 0":
        k, sigma = draw(st.floats(0.2, 5.0)), draw(st.floats(-4.0, -0.2))  # 1 + eps*sigma > 0
    else:
        k, sigma = -draw(st.floats(0.2, 5.0)), draw(st.floats(0.1, 0.9))
    s0 = sigma / (1 - sigma)
    # k > 0 needs s < 0: keep eps*beta below 0.9|s0|; k < 0 (s0 > 0) admits any beta >= 0
    bb = draw(st.floats(0.0, 0.9 * abs(s0))) if k > 0 else draw(st.floats(0.0, 2.0))
    p = Params(eps=eps, sigma=sigma, beta=bb / eps, k=k, lam=0.1, A=1.0)
    s = s0 + p.beta_bar
    assert p.k * s < 0
    frac = draw(st.floats(0.05, 0.9))
    return p, s, frac


@settings(max_examples=60, deadline=None)
@given(sn_params(), st.floats(0.05, 0.95))
def test_three_fixed_points_strictly_inside_the_sn_region(args, where):
    p, s, frac = args
    q = p.replace(lam=frac * abs(s) / np.sqrt(3))
    lo, hi = sn_locus(q)
    A = lo + where * (hi - lo)
    fps = fixed_points(q.replace(A=A))
    assert len(fps) == 3
    assert cubic_discriminant(q.replace(A=A)) > 0
    for f in fps:
        assert fixed_point_residual(q.replace(A=A), f.phi1, f.phi2) < 1e-10


@settings(max_examples=60, deadline=None)
@given(sn_params(), st.floats(0.05, 0.95), st.sampled_from(["below", "above", "overdamped"]))
def test_one_fixed_point_outside_the_sn_region(args, where, side):
    p, s, frac = args
    if side == "overdamped":
        q = p.replace(lam=(1.1 + frac) * abs(s) / np.sqrt(3), A=0.1 + 3 * where)
        assert sn_locus(q).size == 0
    else:
        q = p.replace(lam=frac * abs(s) / np.sqrt(3))
        lo, hi = sn_locus(q)
        q = q.replace(A=where * lo if side == "below" else hi * (1.05 + where))
    fps = fixed_points(q)
    assert len(fps) == 1
    assert fixed_point_residual(q, fps[0].phi1, fps[0].phi2) < 1e-10
    if q.A > 0:
        assert cubic_discriminant(q) < 0


def test_undamped_unforced_linear_resonance_is_refused():
    """lam = 0, k = 0, s = sigma/(1-sigma) + eps*beta = 0 and A = 0: F(Z) = 0 for every Z, so every N0 is a
    fixed point of (11); fixed_points used to return N0 = 0 alone."""
    p = Params(eps=0.05, sigma=0.0, beta=0.0, k=0.0, lam=0.0, A=0.0)
    with pytest.raises(ParameterError, match=r"A = 0\.0.*lam = 0, k = 0.*\(13\)-\(14\).*non-isolated"):
        fixed_points(p)
    # independently: (12) holds on a whole plane of (phi1, phi2) = (phi1(phi2), phi2)
    from sloshrom.averaged.fixed_points import branch_phi1

    for phi2 in [0.3, 0.7 - 0.2j, 1.5j]:
        assert fixed_point_residual(p, complex(branch_phi1(p, phi2)), phi2) < 1e-15
    # with damping the only steady state of the unforced system is the rest state
    assert [f.N for f in fixed_points(p.replace(lam=0.1))] == [0.0]
