"""The pseudo-arclength engine (sloshrom.numerics.continuation) on curves with closed-form answers: the unit
circle x² + y² = 1 (turning points in x at x = ±1, a closed curve) and the fold curve of x³ − x + a = 0 (turning
points in a at x = ±1/√3, a = ±2/(3√3); the box a ∈ [−1, 1] reached at the roots of x³ − x ± 1)."""

import numpy as np
import pytest

from sloshrom.numerics.continuation import (
    ContinuationOptions,
    newton,
    null_vector,
    solve_with_fixed,
    tangent,
    trace,
    trace_both_ways,
)

#: the settings of the averaged curves (the defaults) and of the full model's curves (continue_curve)
AVERAGED = ContinuationOptions(h0=0.01, hmax=0.05)
FULL = ContinuationOptions(
    h0=0.01,
    hmin=1e-6,
    hmax=0.03,
    max_steps=2000,
    count_rejected=True,
    grow=1.3,
    corrector="residual",
    maxit=10,
    max_correction=None,
    max_advance=3.0,
    min_cos=None,
    tangent="svd",
    land_on_box=False,
    closed_curves=False,
)
A_FOLD = 2.0 / (3.0 * np.sqrt(3.0))


class Problem:
    """A curve G(u) = 0 with nothing to renew (``border`` None); counts the calls of G."""

    def __init__(self, G, DG):
        self._G, self._DG, self.border, self.calls = G, DG, None, 0

    def G(self, u):
        self.calls += 1
        return self._G(u)

    def DG(self, u):
        return self._DG(u)

    def refresh(self, u):
        pass


def circle():
    return Problem(lambda u: np.array([u[0] ** 2 + u[1] ** 2 - 1.0]), lambda u: np.array([[2 * u[0], 2 * u[1]]]))


def cubic():
    """x³ − x + a = 0 in u = (x, a)."""
    return Problem(lambda u: np.array([u[0] ** 3 - u[0] + u[1]]), lambda u: np.array([[3 * u[0] ** 2 - 1.0, 1.0]]))


def real_root(a):
    """The real root of x³ − x + a for |a| > 2/(3√3) (one real root)."""
    r = np.roots([1.0, 0.0, -1.0, a])
    return float(r[np.argmin(np.abs(r.imag))].real)


@pytest.mark.parametrize("options", [AVERAGED, FULL], ids=["averaged", "full"])
def test_circle_turning_points_in_x_are_at_x_pm_1(options):
    o = ContinuationOptions(**{**options.__dict__, "turning_index": 0, "closed_curves": False, "max_steps": 200})
    path = trace(circle(), [0.0, 1.0], np.array([1.0, 0.0]), o)
    P = np.array(path.points)
    assert np.max(np.abs(np.hypot(P[:, 0], P[:, 1]) - 1.0)) < 1e-10  # every point on the circle
    turns = [float(t[0]) for t in path.turns]
    assert len(turns) >= 2 and turns[0] > 0  # clockwise from (0, 1): x = 1 first
    assert np.allclose(turns, [(-1.0) ** i for i in range(len(turns))], atol=1e-12, rtol=0)  # then -1, 1, ...
    assert max(abs(float(t[1])) for t in path.turns) < 1e-6  # at y = 0


def test_circle_is_closed_once_around():
    path = trace(circle(), [0.0, 1.0], np.array([1.0, 0.0]), AVERAGED)
    assert path.end == "closed" and np.array_equal(path.points[-1], [0.0, 1.0])
    angles = np.unwrap([np.arctan2(y, x) for x, y in path.points])
    assert abs(abs(angles[-1] - angles[0]) - 2 * np.pi) < 1e-9  # one full turn, clockwise from (0, 1)
    assert np.all(np.diff(angles) < 0)
    steps = np.linalg.norm(np.diff(np.array(path.points[:-1]), axis=0), axis=1)
    assert np.allclose(steps[:4], 0.01 * 1.5 ** np.arange(4), rtol=1e-3)  # grows by 1.5 from h0 (the chords ~ h)
    assert np.allclose(steps[4:], steps[4], rtol=1e-9) and steps[4] < 0.0501  # up to hmax = 0.05


@pytest.mark.parametrize("options", [AVERAGED, FULL], ids=["averaged", "full"])
def test_fold_of_the_cubic_is_at_a_pm_2_over_3_sqrt3(options):
    o = ContinuationOptions(**{**options.__dict__, "turning_index": 1})
    box = ((1, -1.0, 1.0),)
    for direction in (1.0, -1.0):  # from one end of the S in the box to the other
        x0 = real_root(1.0) if direction > 0 else real_root(-1.0)
        u0 = np.array([x0, x0 - x0**3])
        t0 = null_vector(cubic().DG(u0), np.array([direction, 0.0]))
        path = trace(cubic(), u0, t0, o, box)
        assert path.end == "left_range"
        x, a = np.array(path.points).T
        assert np.max(np.abs(x**3 - x + a)) < 1e-10
        assert sorted(round(float(t[1]), 12) for t in path.turns) == sorted(
            round(s * A_FOLD, 12) for s in (1.0, -1.0)
        )  # both folds, to 1e-12
        for t in path.turns:
            assert abs(abs(t[0]) - 1 / np.sqrt(3)) < 1e-6
        if o.land_on_box:  # the last point on the boundary a = ±1, at its root
            assert abs(abs(a[-1]) - 1.0) < 1e-13 and abs(x[-1] - real_root(a[-1])) < 1e-10
        else:  # the first point outside is kept
            assert abs(a[-1]) > 1.0 and np.all(np.abs(a[:-1]) <= 1.0)


def test_both_ways_is_the_curve_in_order_through_the_start():
    box = ((1, -1.0, 1.0),)
    U = trace_both_ways(cubic(), np.array([0.0, 0.0]), np.array([1.0, 1.0]) / np.sqrt(2), AVERAGED, box)
    assert np.all(np.diff(U[:, 0]) > 0)  # x increases along the whole S-shaped curve
    assert abs(U[0, 1] - 1.0) < 1e-13 and abs(U[-1, 1] + 1.0) < 1e-13
    assert any(np.array_equal(u, [0.0, 0.0]) for u in U)


def test_stop_event_ends_the_curve_before_the_point():
    path = trace(circle(), [0.0, 1.0], np.array([1.0, 0.0]), AVERAGED, stop=lambda u: "x<0" if u[0] < 0 else None)
    assert path.end == "x<0" and all(u[0] >= 0 for u in path.points) and path.points[-1][1] < 0


def test_max_steps_counts_accepted_or_every_trial():
    class Stubborn(Problem):  # the corrector fails on every second call: half the trials are rejected
        def G(self, u):
            self.calls += 1
            if self.calls % 7 == 0:
                return np.array([np.nan])
            return self._G(u)

    p = Stubborn(circle()._G, circle()._DG)
    accepted = trace(p, [0.0, 1.0], np.array([1.0, 0.0]), ContinuationOptions(max_steps=10, closed_curves=False))
    assert accepted.end == "max_steps" and len(accepted.points) == 11
    p = Stubborn(circle()._G, circle()._DG)
    trials = trace(p, [0.0, 1.0], np.array([1.0, 0.0]), ContinuationOptions(**{**FULL.__dict__, "max_steps": 10}))
    assert trials.end == "max_steps" and len(trials.points) < 11


def test_relative_residual_tolerance_scales_with_the_point():
    """On the circle |u|²/R − R = 0 of radius R = 1000 the residual is computed to about 1e-13 (the rounding of
    values ~R), so max|H| < 1e-15 is out of reach but max|H| < 1e-15 (1 + max|u|) ~ 1e-12 is not."""
    R, tol = 1000.0, 1e-15
    big = Problem(lambda u: np.array([(u[0] ** 2 + u[1] ** 2) / R - R]), lambda u: np.array([2 * u / R]))
    o = {**FULL.__dict__, "h0": 1.0, "hmax": 50.0, "tol": tol, "closed_curves": True}
    path = trace(big, [0.0, R], np.array([1.0, 0.0]), ContinuationOptions(**{**o, "relative_tol": True}))
    P = np.array(path.points)
    assert path.end == "closed" and len(P) > 100  # once around, 2πR/50 steps at least
    res = np.abs((P[:, 0] ** 2 + P[:, 1] ** 2) / R - R)
    assert np.all(res < tol * (1.0 + np.max(np.abs(P), axis=1))) and np.max(res) > tol  # relative, not absolute
    assert np.max(np.abs(np.hypot(P[:, 0], P[:, 1]) - R)) < 1e-11 * R
    absolute = trace(big, [0.0, R], np.array([1.0, 0.0]), ContinuationOptions(**o))
    assert absolute.end == "step_too_small"


def test_failed_corrections_halve_the_step_down_to_hmin():
    class Outside(Exception):
        pass

    def G(u):
        raise Outside

    o = ContinuationOptions(failures=(Outside,), h0=0.01, hmin=1e-3)
    path = trace(Problem(G, circle()._DG), [0.0, 1.0], np.array([1.0, 0.0]), o)
    assert path.end == "step_too_small" and len(path.points) == 1
    with pytest.raises(Outside):  # an exception not declared a failure is the caller's
        trace(Problem(G, circle()._DG), [0.0, 1.0], np.array([1.0, 0.0]), ContinuationOptions())


def test_newton_tangent_and_fixed_coordinate():
    u, ok, _ = newton(lambda x: np.array([x[0] ** 2 - 2.0]), lambda x: np.array([[2 * x[0]]]), [1.0])
    assert ok and abs(u[0] - np.sqrt(2)) < 1e-15
    D = np.array([[2 * 0.6, 2 * 0.8]])  # circle at (0.6, 0.8)
    t = tangent(D, np.array([1.0, 0.0]))
    assert np.allclose(t, [0.8, -0.6], atol=1e-15)
    assert np.allclose(null_vector(D, np.array([-1.0, 0.0])), [-0.8, 0.6], atol=1e-15)
    u, ok, _ = solve_with_fixed(cubic(), np.array([1.3, -1.0]), 1, -1.0)
    assert ok and abs(u[0] - real_root(-1.0)) < 1e-14


def test_unknown_corrector_or_tangent_is_refused():
    with pytest.raises(ValueError, match="corrector"):
        ContinuationOptions(corrector="secant")
    with pytest.raises(ValueError, match="tangent"):
        ContinuationOptions(tangent="qr")
