"""Continuation of the fold and Hopf curves in (λ, A) and their codimension-two points
(sloshrom.averaged.continuation): normal forms with exact answers, then (11) against the closed forms
(17), (18), (24), (25) and the numerical sn_points."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from sloshrom import ParameterError, a_sn_critical, lambda_hopf_critical, lambda_sn_critical
from sloshrom.averaged.continuation import (
    VectorField,
    bifurcation_curves,
    codim2_points,
    continue_fold,
    continue_hopf,
    cusp_point,
    fold_residual,
    hopf_lambda_max,
    hopf_residual,
    hopf_start,
    hopf_turning_points,
    locate_codim2,
    refine_fold,
    refine_hopf,
)
from sloshrom.averaged.criticality import hopf_criticality
from sloshrom.averaged.hopf import hopf_condition, hopf_frequency, hopf_points_closed
from sloshrom.averaged.saddle_node import sn_condition, sn_points
from sloshrom.averaged.stability import characteristic_coefficients, eigenvalues

from conftest import FIG8, FIG13

BOX = ((-1.0, 1.0), (-1.0, 1.0))


def _kinds(points):
    return sorted(q.kind for q in points)


# --- normal forms ------------------------------------------------------------------------------------


def _cusp_nf():
    """x' = β1 + β2 x − x³, y' = −y: fold where β2 = 3x², β1 = −2x³; cusp at (0, 0)."""
    return VectorField(
        2,
        lambda y, a: np.array([a[0] + a[1] * y[0] - y[0] ** 3, -y[1]]),
        lambda y, a: np.array([[a[1] - 3 * y[0] ** 2, 0.0], [0.0, -1.0]]),
        lambda y, a: np.array([[1.0, y[0]], [0.0, 0.0]]),
    )


def test_cusp_normal_form():
    vf = _cusp_nf()
    x = 0.4
    u0 = refine_fold(vf, [x + 0.01, 0.0], (-2 * x**3, 3 * x**2 + 0.02), fix_index=0)
    assert u0 is not None and abs(u0[2] + 2 * x**3) < 1e-14
    c = continue_fold(vf, u0, BOX)
    # the fold curve passes through the cusp (both branches x > 0 and x < 0 are traced)
    assert c.u[:, 0].min() < -0.3 and c.u[:, 0].max() > 0.3
    assert np.allclose(c.u[:, 2], -2 * c.u[:, 0] ** 3, atol=1e-12) and np.allclose(
        c.u[:, 3], 3 * c.u[:, 0] ** 2, atol=1e-12
    )
    pts = locate_codim2([c], [])
    assert _kinds(pts) == ["cusp"]
    assert abs(pts[0].lam) < 1e-12 and abs(pts[0].A) < 1e-12


def test_cusp_normal_form_in_sheared_coordinates():
    """The cusp normal form with a coupling ξ1ξ2 that vanishes on the equilibria (ξ2 = 0), seen through
    x = Tξ with a non-orthogonal T, so that the left and right null vectors differ (w ∦ v) and B is not
    proportional to ξ1: the cusp is still at (0, 0) and the fold curve is unchanged."""
    T = np.array([[1.0, 0.7], [-0.4, 1.3]])
    Ti = np.linalg.inv(T)
    base = VectorField(
        2,
        lambda y, a: np.array([a[0] + a[1] * y[0] - y[0] ** 3 + 0.8 * y[0] * y[1], -y[1]]),
        lambda y, a: np.array([[a[1] - 3 * y[0] ** 2 + 0.8 * y[1], 0.8 * y[0]], [0.0, -1.0]]),
        lambda y, a: np.array([[1.0, y[0]], [0.0, 0.0]]),
    )
    vf = VectorField(
        2,
        lambda x, a: T @ base.f(Ti @ x, a),
        lambda x, a: T @ base.jac(Ti @ x, a) @ Ti,
        lambda x, a: T @ base.jac_par(Ti @ x, a),
    )
    x = -0.3
    u0 = refine_fold(vf, T @ [x, 0.0], (-2 * x**3, 3 * x**2), fix_index=0)
    c = continue_fold(vf, u0, BOX)
    xi = c.u[:, :2] @ Ti.T
    assert np.allclose(c.u[:, 2], -2 * xi[:, 0] ** 3, atol=1e-12) and np.allclose(
        c.u[:, 3], 3 * xi[:, 0] ** 2, atol=1e-12
    )
    pts = locate_codim2([c], [])
    assert _kinds(pts) == ["cusp"]
    assert abs(pts[0].lam) < 1e-12 and abs(pts[0].A) < 1e-12 and np.allclose(pts[0].state, 0.0, atol=1e-10)


def test_turning_points_of_a_hopf_curve():
    """z' = (β1 − g(β2) + i)z − z|z|², g(β2) = β2³ − 0.75β2: Hopf curve β1 = g(β2), turning in β1 where
    g' = 0, i.e. at β2 = ∓0.5 (β1 = ±0.25)."""

    def f(y, a):
        z = complex(y[0], y[1])
        r = (a[0] - a[1] ** 3 + 0.75 * a[1] + 1j) * z - z * abs(z) ** 2
        return np.array([r.real, r.imag])

    def jac(y, a):
        z = complex(y[0], y[1])
        dz = (a[0] - a[1] ** 3 + 0.75 * a[1] + 1j) - 2 * abs(z) ** 2
        dzb = -z * z
        return np.array([[dz.real + dzb.real, -dz.imag + dzb.imag], [dz.imag + dzb.imag, dz.real - dzb.real]])

    def jac_par(y, a):
        d = -3 * a[1] ** 2 + 0.75
        return np.array([[y[0], d * y[0]], [y[1], d * y[1]]])

    def djac_par(y, a, v):  # (∂J/∂β1) v, (∂J/∂β2) v; the default central difference is O(h²) off for g cubic
        return np.stack([v, (-3 * a[1] ** 2 + 0.75) * v], axis=1)

    vf = VectorField(2, f, jac, jac_par, djac_par=djac_par)
    u0 = refine_hopf(vf, hopf_start(vf, [0.0, 0.0], (0.0, 0.0)), fix_index=1)
    c = continue_hopf(vf, u0, BOX)
    assert np.allclose(c.data[:, 0], c.data[:, 1] ** 3 - 0.75 * c.data[:, 1], atol=1e-12)
    turns = sorted(hopf_turning_points(c, 0), key=lambda t: t.A)
    assert len(turns) == 2
    assert turns[0].A == pytest.approx(-0.5, abs=1e-10) and turns[0].lam == pytest.approx(0.25, abs=1e-12)
    assert turns[1].A == pytest.approx(0.5, abs=1e-10) and turns[1].lam == pytest.approx(-0.25, abs=1e-12)


def _bt_nf(s=1.0):
    """x' = y, y' = β1 + β2 x + x² + s x y: fold β2² = 4β1 at x = −β2/2; BT at (0, 0)."""
    return VectorField(
        2,
        lambda y, a: np.array([y[1], a[0] + a[1] * y[0] + y[0] ** 2 + s * y[0] * y[1]]),
        lambda y, a: np.array([[0.0, 1.0], [a[1] + 2 * y[0] + s * y[1], s * y[0]]]),
        lambda y, a: np.array([[0.0, 0.0], [1.0, y[0]]]),
    )


@pytest.mark.parametrize("s", [1.0, -1.0])
def test_bogdanov_takens_normal_form(s):
    vf = _bt_nf(s)
    b2 = 0.5
    u0 = refine_fold(vf, [-b2 / 2 + 0.01, 0.0], (b2 * b2 / 4, b2), fix_index=1)
    c = continue_fold(vf, u0, BOX)
    assert np.allclose(c.u[:, 3] ** 2, 4 * c.u[:, 2], atol=1e-12)
    pts = locate_codim2([c], [])
    assert _kinds(pts) == ["bogdanov-takens"]  # a = <w, B(v,v)> = 2 != 0 all along: no cusp
    assert abs(pts[0].lam) < 1e-12 and abs(pts[0].A) < 1e-12


def _fold_hopf_nf():
    """x' = β1 − x², (y, z) a Hopf oscillator with parameter β2 (l1 = −1): fold β1 = 0, Hopf β2 = 0
    (x = ±√β1); fold–Hopf at (0, 0), where the Hopf curve also turns back in β1."""

    def f(u, a):
        x, y, z = u
        r = y * y + z * z
        return np.array([a[0] - x * x, a[1] * y - z - y * r, y + a[1] * z - z * r])

    def jac(u, a):
        x, y, z = u
        return np.array(
            [
                [-2 * x, 0, 0],
                [0, a[1] - 3 * y * y - z * z, -1 - 2 * y * z],
                [0, 1 - 2 * y * z, a[1] - y * y - 3 * z * z],
            ]
        )

    return VectorField(3, f, jac, lambda u, a: np.array([[1.0, 0.0], [0.0, u[1]], [0.0, u[2]]]))


def test_fold_hopf_normal_form():
    vf = _fold_hopf_nf()
    u0 = refine_hopf(vf, hopf_start(vf, [0.5, 0, 0], (0.25, 0.01)), fix_index=0)
    assert u0 is not None and abs(u0[3 * 3]) == pytest.approx(1.0) and abs(u0[-1]) < 1e-13
    c = continue_hopf(vf, u0, BOX)
    assert np.allclose(c.data[:, 1], 0.0, atol=1e-12) and np.allclose(c.data[:, 4], -1.0, rtol=1e-8)
    pts = locate_codim2([], [c])
    assert _kinds(pts) == ["fold-hopf"]
    assert abs(pts[0].lam) < 1e-12 and abs(pts[0].A) < 1e-12 and pts[0].omega == pytest.approx(1.0)
    turns = hopf_turning_points(c, 0)
    assert len(turns) == 1 and abs(turns[0].lam) < 1e-10


def _bautin_nf(s=-1.0):
    """z' = (β1 + i)z + β2 z|z|² + s z|z|⁴: Hopf curve β1 = 0 with l1 = β2; Bautin at (0, 0)."""

    def f(y, a):
        z = complex(y[0], y[1])
        r = (a[0] + 1j) * z + a[1] * z * abs(z) ** 2 + s * z * abs(z) ** 4
        return np.array([r.real, r.imag])

    def jac(y, a):
        z = complex(y[0], y[1])
        dz = (a[0] + 1j) + 2 * a[1] * abs(z) ** 2 + 3 * s * abs(z) ** 4
        dzb = a[1] * z * z + 2 * s * z * z * abs(z) ** 2
        return np.array([[dz.real + dzb.real, -dz.imag + dzb.imag], [dz.imag + dzb.imag, dz.real - dzb.real]])

    def jac_par(y, a):
        z = complex(y[0], y[1])
        return np.array([[y[0], (z * abs(z) ** 2).real], [y[1], (z * abs(z) ** 2).imag]])

    return VectorField(2, f, jac, jac_par)


@pytest.mark.parametrize("s, tol", [(0.0, 1e-12), (-1.0, 1e-7)])
def test_bautin_normal_form(s, tol):
    """B, C by VectorField's default central differences of J: exact to round-off for the cubic part
    (s = 0: the Bautin point at (0, 0) to 1e-12); the quintic term s z|z|⁴ adds an O(h²) ≈ 1e-8 error to l1."""
    vf = _bautin_nf(s)
    u0 = refine_hopf(vf, hopf_start(vf, [0.0, 0.0], (0.01, -0.5)), fix_index=1)
    c = continue_hopf(vf, u0, BOX)
    assert np.allclose(c.data[:, 0], 0.0, atol=1e-12)
    assert np.allclose(c.data[:, 4], c.data[:, 1], atol=10 * tol)  # l1 = β2 along the curve
    pts = locate_codim2([], [c])
    assert _kinds(pts) == ["bautin"]
    assert abs(pts[0].lam) < 1e-12 and abs(pts[0].A) < tol


# --- the averaged system (11) ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def fig8_curves():
    return bifurcation_curves(FIG8)


@pytest.fixture(scope="module")
def fig8_codim2(fig8_curves):
    return codim2_points(FIG8, fig8_curves)


@pytest.fixture(scope="module")
def fig13_curves():
    return bifurcation_curves(FIG13)


def test_fig8_has_one_fold_curve_and_one_hopf_curve(fig8_curves):
    assert len(fig8_curves.fold) == 1 and len(fig8_curves.hopf) == 1
    fold, hopf = fig8_curves.fold[0], fig8_curves.hopf[0]
    assert fold.shape[1] == 3 and hopf.shape[1] == 5
    # both ends of both curves are on the boundary λ = lam_min (the fold curve turns back at the cusp)
    assert np.allclose([fold[0, 0], fold[-1, 0], hopf[0, 0], hopf[-1, 0]], 1e-3, atol=1e-14)


def test_fig8_cusp_is_eq17_eq18(fig8_codim2):
    cusps = [q for q in fig8_codim2 if q.kind == "cusp"]
    assert len(cusps) == 1
    assert cusps[0].lam == pytest.approx(lambda_sn_critical(FIG8), abs=1e-8)
    assert cusps[0].A == pytest.approx(a_sn_critical(FIG8), abs=1e-8)


def test_fig8_cusp_is_the_lambda_turning_point_of_the_fold_curve(fig8_curves, fig8_codim2):
    cusp = next(q for q in fig8_codim2 if q.kind == "cusp")
    lam = fig8_curves.fold[0][:, 0]
    assert lam.max() <= cusp.lam + 1e-12 and lam.max() > cusp.lam - 1e-3


@pytest.mark.parametrize("lam", [0.02, 0.1, 0.2, 0.26])
def test_fig8_hopf_points_from_continuation_are_eq24(fig8_curves, lam):
    got = fig8_curves.hopf_at(lam)
    closed = hopf_points_closed(FIG8.replace(lam=lam))
    assert len(got) == len(closed) == 2
    assert np.allclose(got[:, 0], closed, rtol=0, atol=1e-8)


@pytest.mark.parametrize("lam", [0.02, 0.1, 0.3, 0.5, 0.57])
def test_fig8_fold_points_from_continuation_are_sn_points(fig8_curves, lam):
    """sn_points refines N0 with Brent to 1e-14, so A agrees to ~1e-12; 1e-9 is asserted."""
    got = fig8_curves.fold_at(lam)
    A, N = sn_points(FIG8.replace(lam=lam))
    assert len(got) == len(A) == 2
    assert np.allclose(got[:, 0], A, rtol=0, atol=1e-9) and np.allclose(got[:, 1], N, rtol=0, atol=1e-9)


def test_fig8_hopf_lambda_max_is_eq25(fig8_curves):
    """The λ-turning point of the Hopf curve is λ_H,cr (25) (to round-off), and it is a Hopf point of a
    node-type fixed point (γ₄ > 0: the two other eigenvalues have negative real parts), so (25) is indeed
    the largest λ with Hopf points, as the paper says."""
    t = hopf_lambda_max(FIG8, fig8_curves)
    assert t.lam == pytest.approx(lambda_hopf_critical(FIG8), abs=1e-10)
    assert fig8_curves.hopf[0][:, 0].max() <= t.lam + 1e-12
    g4 = characteristic_coefficients(FIG8.replace(lam=t.lam), t.N)[3]
    assert g4 > 0
    ev = eigenvalues(FIG8.replace(lam=t.lam), complex(t.state[2], t.state[3]))
    assert np.sum(np.abs(ev.real) < 1e-10) == 2 and np.all(np.sort(ev.real)[:2] < 0)


def test_fig8_fold_hopf_and_bautin(fig8_codim2):
    """Computed: one fold–Hopf point (λ ≈ 0.24952, A ≈ 1.64877) and one Bautin point (λ ≈ 0.26569,
    A ≈ 1.63217); no Bogdanov–Takens point (γ₃ = ελ(1+εσ²)/4 > 0 for λ > 0)."""
    assert _kinds(fig8_codim2) == ["bautin", "cusp", "fold-hopf"]
    zh = next(q for q in fig8_codim2 if q.kind == "fold-hopf")
    ba = next(q for q in fig8_codim2 if q.kind == "bautin")
    p = FIG8.replace(lam=zh.lam)
    ev = eigenvalues(p, complex(zh.state[2], zh.state[3]))
    assert np.min(np.abs(ev)) < 1e-10  # a zero eigenvalue
    assert np.min(np.abs(ev - 1j * hopf_frequency(p))) < 1e-10  # and ±iΩ_H
    assert np.min(np.abs(sn_points(p)[0] - zh.A)) < 1e-8  # on the fold curve (sn_points)
    assert np.min(np.abs(hopf_points_closed(p) - zh.A)) < 1e-8  # and on the Hopf set (24)
    assert np.min(np.abs(hopf_points_closed(FIG8.replace(lam=ba.lam)) - ba.A)) < 1e-8
    # Bautin: the Hopf point next to it changes criticality across ba.lam (l1 changes sign there)
    kinds = []
    for dl in (-2e-3, 2e-3):
        q = FIG8.replace(lam=ba.lam + dl)
        near = min(hopf_criticality(q), key=lambda h: abs(h.A - ba.A))
        kinds.append(near.kind)
    assert sorted(kinds) == ["subcritical", "supercritical"]


def test_fig13_has_no_fold_and_a_bautin_point(fig13_curves):
    """Fig. 13 set: k·(σ/(1−σ) + εβ) > 0, so no fold (19); one Hopf curve, whose λ-maximum is (25), and one
    Bautin point (λ ≈ 0.18699, A ≈ 0.89321)."""
    assert fig13_curves.fold == [] and len(fig13_curves.hopf) == 1
    pts = codim2_points(FIG13, fig13_curves)
    assert _kinds(pts) == ["bautin"]
    b = pts[0]
    assert np.min(np.abs(hopf_points_closed(FIG13.replace(lam=b.lam)) - b.A)) < 1e-8  # on the Hopf set (24)
    kinds = [
        min(hopf_criticality(FIG13.replace(lam=b.lam + dl)), key=lambda h: abs(h.A - b.A)).kind for dl in (-2e-3, 2e-3)
    ]
    assert sorted(kinds) == ["subcritical", "supercritical"]  # l1 changes sign
    assert hopf_lambda_max(FIG13, fig13_curves).lam == pytest.approx(lambda_hopf_critical(FIG13), abs=1e-10)


def _curve_points(curves_attr):
    return np.concatenate(curves_attr, axis=0)


@settings(max_examples=40, deadline=None)
@given(i=st.integers(0, 10**6))
def test_random_fold_curve_points_satisfy_the_fold_conditions(fig8_curves, i):
    """F = 0 and det J = 0 (σ_min(J)/σ_max(J) < 1e-10) at continued points, and (16) vanishes relative to
    its size under a 1e-6 relative change of A."""
    c = fig8_curves.fold_curves[0]
    u = c.u[i % len(c.u)]
    vf = c.vf
    y, a = u[:4], u[4:6]
    assert np.max(np.abs(vf.f(y, a))) < 1e-12
    assert fold_residual(vf, y, a) < 1e-10
    q = FIG8.replace(lam=a[0], A=a[1])
    scale = max(abs(sn_condition(q.replace(A=a[1] * (1 + 1e-6)))), abs(sn_condition(q.replace(A=a[1] * (1 - 1e-6)))))
    assert abs(sn_condition(q)) < 1e-3 * scale


@settings(max_examples=40, deadline=None)
@given(i=st.integers(0, 10**6))
def test_random_hopf_curve_points_satisfy_the_hopf_conditions(fig8_curves, i):
    """F = 0, ±iω eigenvalues with ω = Ω_H = √(γ₃/γ₁), and the Hurwitz condition (24) relative to its terms."""
    c = fig8_curves.hopf_curves[0]
    u = c.u[i % len(c.u)]
    vf = c.vf
    y, om, a = u[:4], u[12], u[13:15]
    assert np.max(np.abs(vf.f(y, a))) < 1e-12
    assert hopf_residual(vf, y, a, om) < 1e-10
    q = FIG8.replace(lam=a[0], A=a[1])
    assert om == pytest.approx(hopf_frequency(q), rel=1e-10)
    N = vf.amplitude(y)
    g1, g2, g3, g4 = characteristic_coefficients(q, N)
    assert abs(hopf_condition(q, N)) < 1e-10 * (g3 * g3 + abs(g1 * g2 * g3) + abs(g4 * g1 * g1))


def test_meaningless_parameters_raise():
    with pytest.raises(ParameterError, match=r"k = 0.0.*k != 0.*\(14\)"):
        bifurcation_curves(FIG8.replace(k=0.0))
    with pytest.raises(ParameterError, match=r"sigma = 1.0.*sigma != 1"):
        bifurcation_curves(FIG8.replace(sigma=1.0))
    with pytest.raises(ParameterError, match=r"lam_min, lam_max.*0 < lam_min < lam_max"):
        bifurcation_curves(FIG8, lam_max=0.0005)
    with pytest.raises(ParameterError, match=r"A_max.*A_max > 0"):
        bifurcation_curves(FIG8, A_max=0.0)
    with pytest.raises(ParameterError, match=r"lam_max.*\(24\)-\(25\)"):
        hopf_lambda_max(FIG8, lam_max=0.2)
    with pytest.raises(ParameterError, match=r"sigma = 0.0.*\(19\)"):
        cusp_point(FIG13)  # Fig. 13 set: no fold at all
    with pytest.raises(ParameterError, match=r"lam_max, A_max.*\(17\)-\(18\)"):
        cusp_point(FIG8, lam_max=0.5)
    c = cusp_point(FIG8)
    assert c.lam == pytest.approx(lambda_sn_critical(FIG8), abs=1e-8) and c.A == pytest.approx(
        a_sn_critical(FIG8), abs=1e-8
    )


def test_a_set_without_hopf_points_has_no_hopf_curve():
    """Softening k = −4/3 at the Fig. 13 (σ, β, ε): k·u > 0 in (24), so (11) has no Hopf point for any λ
    (lambda_hopf_critical refuses); the continuation finds no Hopf curve and no Hopf-type codim-2 point,
    while the fold curve (k·s < 0, (19)) and its cusp (17), (18) are there."""
    p = FIG13.replace(k=-FIG13.k)
    with pytest.raises(ParameterError):
        lambda_hopf_critical(p)
    c = bifurcation_curves(p)
    assert c.hopf == [] and len(c.fold) == 1
    pts = codim2_points(p, c)
    assert _kinds(pts) == ["cusp"]
    assert pts[0].lam == pytest.approx(lambda_sn_critical(p), abs=1e-10)
    assert pts[0].A == pytest.approx(a_sn_critical(p), abs=1e-10)


# --- the path the engine takes for (11) ---------------------------------------------------------------


def reference_trace(sys, u0, t0, box, h0=0.01, hmin=1e-9, hmax=0.05):
    """The pseudo-arclength rules of the curves of (11), written out: Euler predictor, Newton until the step is
    below 1e-11 (1 + |v|) (8 iterations), a step kept if the correction is < h/2 and the tangent (bordered
    solve) turns by less than arccos 0.9, else halved; the box boundary landed on with that coordinate fixed;
    the border renewed at every kept point; h grown by 1.5 up to hmax after at most 3 iterations."""

    def tangent(D, t):
        s = np.linalg.solve(np.vstack([D, t]), np.r_[np.zeros(len(D)), 1.0])
        return s / np.linalg.norm(s)

    def newton(H, DH, x, tol, maxit):
        for it in range(1, maxit + 1):
            dx = np.linalg.solve(DH(x), -H(x))
            x = x + dx
            if np.linalg.norm(dx) <= tol * (1.0 + np.linalg.norm(x)):
                return x, True, it
        return x, False, maxit

    us, u, t, h = [u0], u0, t0, h0
    while True:
        up = u + h * t
        v, ok, it = newton(
            lambda x: np.append(sys.G(x), t @ (x - up)), lambda x: np.vstack([sys.DG(x), t]), up, 1e-11, 8
        )
        if not (ok and np.linalg.norm(v - up) < 0.5 * h + 1e-12 and tangent(sys.DG(v), t) @ t > 0.9):
            h *= 0.5
            assert h >= hmin
            continue
        out = [
            ((b - u[i]) / (v[i] - u[i]), i, b)
            for i, lo, hi in box
            for b in (lo, hi)
            if (v[i] < lo if b == lo else v[i] > hi)
        ]
        if out:
            s, i, b = min(out)
            e = np.eye(len(u))[i]
            w, ok, _ = newton(
                lambda x: np.append(sys.G(x), x[i] - b), lambda x: np.vstack([sys.DG(x), e]), u + s * (v - u), 1e-13, 20
            )
            return us + [w] * ok
        us.append(v)
        sys.refresh(v)
        t, u = tangent(sys.DG(v), t), v
        h = min(1.5 * h, hmax) if it <= 3 else h


def test_fold_curve_of_eq11_is_the_path_of_the_written_out_rules():
    """The fold curve of (11) at the Fig. 6/8 set, as bifurcation_curves traces it (both ways from its start at
    λ = λ_SN,cr/2), equals the path of :func:`reference_trace`, bit for bit."""
    from sloshrom.averaged.defining_systems import SlowFlowField, fold_points_at, fold_system_at

    vf = SlowFlowField(FIG8)
    lam0 = 0.5 * lambda_sn_critical(FIG8)
    u0 = fold_points_at(vf, lam0)[0]
    box = [(4, 1e-3, 1.0), (5, 0.0, 5.0)]
    t0 = np.linalg.svd(fold_system_at(vf, u0).DG(u0))[2][-1]
    t0 = t0 / np.linalg.norm(t0)
    fwd = reference_trace(fold_system_at(vf, u0), u0, t0, box)
    bwd = reference_trace(fold_system_at(vf, u0), u0, -t0, box)
    ref = np.array(bwd[::-1] + fwd[1:])
    got = continue_fold(vf, u0, ((1e-3, 1.0), (0.0, 5.0))).u
    assert got.shape == ref.shape and len(ref) > 50
    assert np.array_equal(got, ref)
    assert np.array_equal(bifurcation_curves(FIG8).fold_curves[0].u, ref)
