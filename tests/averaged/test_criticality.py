"""First Lyapunov coefficient (Kuznetsov's formula) on normal forms with exact answers, and the criticality
of the Hopf points of (11) (sloshrom.averaged.criticality)."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from sloshrom import ParameterError
from sloshrom.averaged.defining_systems import SlowFlowField, VectorField
from sloshrom.averaged.criticality import (
    complexify2,
    complexify3,
    critical_eigenvectors,
    first_lyapunov_coefficient,
    hopf_criticality,
)
from sloshrom.averaged.hopf import hopf_frequency, hopf_points_closed
from sloshrom.averaged.slow_flow import averaged_rhs_real
from sloshrom.averaged.stability import characteristic_coefficients, jacobian_real

from conftest import FIG8, FIG13

finite = dict(allow_nan=False, allow_infinity=False)


def _cubic_z_form(c1):
    """Real trilinear form of z ↦ c1 z² z̄ on (Re z, Im z): D³ = 2c1(z_u z_v z̄_w + z_u z̄_v z_w + z̄_u z_v z_w)."""

    def c(u, v, w):
        zu, zv, zw = (complex(x[0], x[1]) for x in (u, v, w))
        h = 2 * c1 * (zu * zv * np.conj(zw) + zu * np.conj(zv) * zw + np.conj(zu) * zv * zw)
        return np.array([h.real, h.imag])

    return c


@settings(max_examples=40, deadline=None)
@given(om=st.floats(0.1, 5.0, **finite), re=st.floats(-3, 3, **finite), im=st.floats(-3, 3, **finite))
def test_hopf_normal_form_l1_is_re_c1_over_omega(om, re, im):
    """z' = iωz + c1 z|z|² in (Re z, Im z): l1 = Re(c1)/ω."""
    c1 = complex(re, im)
    J = np.array([[0.0, -om], [om, 0.0]])
    l1 = first_lyapunov_coefficient(J, lambda u, v: np.zeros(2, complex), complexify3(_cubic_z_form(c1)), om)
    assert l1 == pytest.approx(re / om, rel=1e-10, abs=1e-12)


@pytest.mark.parametrize("seed", range(5))
def test_embedded_rotated_normal_form_in_4d(seed):
    """The planar normal form plus two stable directions with quadratic terms that are not fed back
    (x3' = -x3 + x1², x4' = -2x4 + x1x2: B maps into the stable directions, which p annihilates, and B of a
    stable direction is zero), seen in orthogonally rotated coordinates: l1 = Re(c1)/ω (an orthogonal change
    of coordinates keeps ⟨q, q⟩, hence l1). Exercises the n-D eigenvector and solve steps."""
    rng = np.random.default_rng(seed)
    om, c1 = rng.uniform(0.3, 2), complex(*rng.normal(size=2))
    Q, _ = np.linalg.qr(rng.normal(size=(4, 4)))
    J0 = np.zeros((4, 4))
    J0[:2, :2] = [[0, -om], [om, 0]]
    J0[2, 2], J0[3, 3] = -1.0, -2.0
    cz = _cubic_z_form(c1)

    def b0(u, v):  # D² of (0, 0, x1², x1 x2)
        return np.array([0.0, 0.0, 2 * u[0] * v[0], u[0] * v[1] + u[1] * v[0]])

    def c0(u, v, w):
        return np.concatenate([cz(u[:2], v[:2], w[:2]), [0.0, 0.0]])

    J = Q @ J0 @ Q.T
    B = complexify2(lambda u, v: Q @ b0(Q.T @ u, Q.T @ v))
    C = complexify3(lambda u, v, w: Q @ c0(Q.T @ u, Q.T @ v, Q.T @ w))
    assert first_lyapunov_coefficient(J, B, C, om) == pytest.approx(c1.real / om, rel=1e-10)


@pytest.mark.parametrize("seed", range(8))
def test_planar_quadratic_cubic_system_matches_guckenheimer_holmes(seed):
    """x' = -ωy + f, y' = ωx + g with random quadratic and cubic f, g: l1 = a/ω with a of
    Guckenheimer & Holmes (3.4.11), an independent formula in the partial derivatives of f, g."""
    rng = np.random.default_rng(100 + seed)
    om = rng.uniform(0.5, 2.0)
    a20, a11, a02, a30, a21, a12, a03 = rng.normal(size=7)
    b20, b11, b02, b30, b21, b12, b03 = rng.normal(size=7)
    fxx, fxy, fyy, fxxx, fxxy, fxyy, fyyy = 2 * a20, a11, 2 * a02, 6 * a30, 2 * a21, 2 * a12, 6 * a03
    gxx, gxy, gyy, gxxx, gxxy, gxyy, gyyy = 2 * b20, b11, 2 * b02, 6 * b30, 2 * b21, 2 * b12, 6 * b03

    def b(u, v):
        bf = fxx * u[0] * v[0] + fxy * (u[0] * v[1] + u[1] * v[0]) + fyy * u[1] * v[1]
        bg = gxx * u[0] * v[0] + gxy * (u[0] * v[1] + u[1] * v[0]) + gyy * u[1] * v[1]
        return np.array([bf, bg])

    def c(u, v, w):
        def t(d3):
            xxx, xxy, xyy, yyy = d3
            return (
                xxx * u[0] * v[0] * w[0]
                + xxy * (u[0] * v[0] * w[1] + u[0] * v[1] * w[0] + u[1] * v[0] * w[0])
                + xyy * (u[0] * v[1] * w[1] + u[1] * v[0] * w[1] + u[1] * v[1] * w[0])
                + yyy * u[1] * v[1] * w[1]
            )

        return np.array([t((fxxx, fxxy, fxyy, fyyy)), t((gxxx, gxxy, gxyy, gyyy))])

    a = (fxxx + fxyy + gxxy + gyyy) / 16 + (fxy * (fxx + fyy) - gxy * (gxx + gyy) - fxx * gxx + fyy * gyy) / (16 * om)
    J = np.array([[0.0, -om], [om, 0.0]])
    assert first_lyapunov_coefficient(J, complexify2(b), complexify3(c), om) == pytest.approx(a / om, rel=1e-10)


@pytest.mark.parametrize("beta2", [-1.5, -0.2, 0.3, 2.0])
def test_bautin_normal_form_l1_is_beta2(beta2):
    """z' = (β1 + i)z + β2 z|z|² + s z|z|⁴ at β1 = 0: l1 = β2 (derivatives by the default finite differences
    of VectorField, which are exact to round-off for the cubic part; the quintic term is O(h⁴))."""
    s = -1.0

    def f(y, a):
        z = complex(y[0], y[1])
        r = (a[0] + 1j) * z + a[1] * z * abs(z) ** 2 + s * z * abs(z) ** 4
        return np.array([r.real, r.imag])

    def jac(y, a, h=1e-7):
        return np.stack([(f(y + h * e, a) - f(y - h * e, a)) / (2 * h) for e in np.eye(2)], axis=1)

    def jac_exact(y, a):
        z = complex(y[0], y[1])
        # d/dz and d/dz̄ of the right-hand side
        dz = (a[0] + 1j) + 2 * a[1] * abs(z) ** 2 + 3 * s * abs(z) ** 4
        dzb = a[1] * z * z + 2 * s * z * z * abs(z) ** 2
        return np.array([[dz.real + dzb.real, -dz.imag + dzb.imag], [dz.imag + dzb.imag, dz.real - dzb.real]])

    vf = VectorField(2, f, jac_exact, lambda y, a: np.zeros((2, 2)))
    y0, a0 = np.zeros(2), (0.0, beta2)
    l1 = first_lyapunov_coefficient(vf.jac(y0, a0), vf.B_at(y0, a0), vf.C_at(y0, a0), 1.0)
    assert l1 == pytest.approx(beta2, rel=1e-6)
    assert np.allclose(jac(np.array([0.3, -0.2]), a0), jac_exact(np.array([0.3, -0.2]), a0), atol=1e-6)


def test_critical_eigenvectors_normalisation():
    rng = np.random.default_rng(7)
    om = 1.3
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    J = Q @ np.array([[0, -om, 0], [om, 0, 0], [0, 0, -1.0]]) @ Q.T
    q, p = critical_eigenvectors(J, om)
    assert np.allclose(J @ q, 1j * om * q) and np.allclose(J.T @ p, -1j * om * p)
    assert np.vdot(p, q) == pytest.approx(1.0) and np.vdot(q, q).real == pytest.approx(0.5)


# --- the averaged system (11) ----------------------------------------------------------------------


@pytest.mark.parametrize("p", [FIG8, FIG13])
def test_slow_flow_field_is_eq11_with_exact_derivatives(p):
    """f, J of SlowFlowField are (11) and (22); B, C agree with central differences of the library's (22)."""
    vf = SlowFlowField(p)
    rng = np.random.default_rng(3)
    for _ in range(5):
        y, lam, A = rng.normal(size=4), rng.uniform(0, 1), rng.uniform(0, 2)
        q = p.replace(lam=lam, A=A)
        assert np.allclose(vf.f(y, (lam, A)), averaged_rhs_real(0.0, y, q), rtol=1e-13, atol=1e-14)
        assert np.allclose(vf.jac(y, (lam, A)), jacobian_real(q, complex(y[2], y[3])), rtol=1e-13, atol=1e-14)
        u, v, w = rng.normal(size=(3, 4))
        h = 1e-5
        jr = lambda x: jacobian_real(q, complex(x[2], x[3]))  # noqa: E731
        fd_b = (jr(y + h * u) - jr(y - h * u)) @ v / (2 * h)
        assert np.allclose(vf.hess(y, (lam, A), u, v), fd_b, rtol=1e-7, atol=1e-9)
        fd_c = (vf.hess(y + h * w, (lam, A), u, v) - vf.hess(y - h * w, (lam, A), u, v)) / (2 * h)
        assert np.allclose(vf.third(y, (lam, A), u, v, w), fd_c, rtol=1e-7, atol=1e-9)
        fd_l = (averaged_rhs_real(0, y, q.replace(lam=lam + h)) - averaged_rhs_real(0, y, q.replace(lam=lam - h))) / (
            2 * h
        )
        fd_a = (averaged_rhs_real(0, y, q.replace(A=A + h)) - averaged_rhs_real(0, y, q.replace(A=A - h))) / (2 * h)
        assert np.allclose(vf.jac_par(y, (lam, A)), np.stack([fd_l, fd_a], 1), rtol=1e-7, atol=1e-9)


def test_hopf_criticality_fig8_lambda_01():
    """Fig. 6/8 set at λ = 0.1 (Fig. 8c): both Hopf points of (11) are subcritical (l1 > 0); A equals (24),
    ω equals Ω_H = √(γ₃/γ₁), and l1 equals the value from finite-difference B, C of the library's (11)."""
    p = FIG8.replace(lam=0.1)
    pts = hopf_criticality(p)
    assert len(pts) == 2
    assert np.allclose([h.A for h in pts], hopf_points_closed(p), rtol=1e-10)
    assert all(h.omega == pytest.approx(hopf_frequency(p), rel=1e-12) for h in pts)
    assert [h.kind for h in pts] == ["subcritical", "subcritical"]
    # the upper one is on the saddle branch (γ₄ < 0: one positive real eigenvalue besides ±iω)
    assert [h.saddle for h in pts] == [False, True]
    for h in pts:
        g4 = characteristic_coefficients(p, h.N)[3]
        assert (g4 < 0) == h.saddle and np.prod(h.other_eigenvalues).real * h.omega**2 == pytest.approx(g4, rel=1e-8)
    assert all(h.l1 > 0 for h in pts)
    # independent derivatives: default (finite-difference) B, C of a VectorField built on the library's (11)
    fdf = VectorField(
        4,
        lambda y, a: averaged_rhs_real(0, y, p.replace(lam=a[0], A=a[1])),
        lambda y, a: jacobian_real(p.replace(lam=a[0], A=a[1]), complex(y[2], y[3])),
        lambda y, a: np.zeros((4, 2)),
    )
    for h in pts:
        a = (p.lam, h.A)
        l1_fd = first_lyapunov_coefficient(fdf.jac(h.state, a), fdf.B_at(h.state, a), fdf.C_at(h.state, a), h.omega)
        assert h.l1 == pytest.approx(l1_fd, rel=1e-6)


def test_hopf_criticality_fig13_lambda_01():
    """Fig. 13 set at λ = 0.1: the lower Hopf point is supercritical, the upper subcritical."""
    pts = hopf_criticality(FIG13.replace(lam=0.1))
    assert [h.kind for h in pts] == ["supercritical", "subcritical"]
    assert np.allclose([h.A for h in pts], hopf_points_closed(FIG13.replace(lam=0.1)), rtol=1e-10)


def test_hopf_criticality_rejects_meaningless_parameters():
    with pytest.raises(ParameterError, match=r"k = 0.0.*k != 0.*\(24\)"):
        hopf_criticality(FIG8.replace(k=0.0))
    with pytest.raises(ParameterError, match=r"lam = 0.0.*lam > 0"):
        hopf_criticality(FIG8.replace(lam=0.0))
    with pytest.raises(ParameterError, match="omega"):
        first_lyapunov_coefficient(np.zeros((2, 2)), None, None, 0.0)
    assert hopf_criticality(FIG8.replace(lam=0.3)) == []  # above λ_H,cr (25) = 0.268: none


@pytest.mark.parametrize(
    "p, dA, kind", [(FIG13.replace(lam=0.1), 0.002, "supercritical"), (FIG8.replace(lam=0.1), 0.005, "subcritical")]
)
def test_criticality_agrees_with_integration_of_eq11(p, dA, kind):
    """Independent of l1: integrate (11) just past the lower Hopf point (A = A_H + dA, where the fixed point
    is unstable). Supercritical: the orbit settles on a small cycle (amplitude O(√dA), here < 0.1, and it does
    not return to the fixed point); subcritical: it leaves the neighbourhood (jumps to a distant state)."""
    from scipy.integrate import solve_ivp

    from sloshrom.averaged.fixed_points import fixed_points
    from sloshrom.averaged.slow_flow import to_real

    h = hopf_criticality(p)[0]
    assert h.kind == kind
    q = p.replace(A=h.A + dA)
    fp = min(fixed_points(q), key=lambda f: abs(f.N - h.N))
    growth = fp.eigenvalues.real.max()
    assert growth > 0  # the fixed point is unstable on this side
    y0 = to_real((fp.phi1, fp.phi2)) + 1e-4 * np.array([1.0, 0.0, 1.0, 0.0])
    T = 30.0 / growth
    sol = solve_ivp(averaged_rhs_real, (0, T), y0, args=(q,), rtol=1e-8, atol=1e-11, dense_output=True)
    Y = sol.sol(np.linspace(0.8 * T, T, 2000))
    dev = np.abs(Y[2] + 1j * Y[3] - fp.phi2)
    if kind == "supercritical":
        assert 1e-3 < dev.max() < 0.1
    else:
        assert dev.min() > 0.5
