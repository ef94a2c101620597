"""Series of the continued bifurcation curves (sloshrom.figures.atlas): the split of a Hopf curve by the sign
of l1, the joins, the A_cr,SMR curve (45) and the distance to the closed forms."""

import math
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

import sloshrom as s
from sloshrom.averaged.hopf import hopf_points_closed
from sloshrom.averaged.saddle_node import sn_forcing_closed
from sloshrom.figures import atlas


def _points(x, y):
    ok = ~np.isnan(x)
    return {(float(a), float(b)) for a, b in zip(x[ok], y[ok])}


def _curve(l1):
    n = len(l1)
    lam = np.linspace(0.1, 0.1 * n, n)
    A = 1.0 + lam**2
    return np.column_stack([lam, A, np.ones(n), np.ones(n), l1])


def test_split_puts_positive_l1_in_subcritical_and_negative_in_supercritical():
    c = _curve([2.0, 1.0, -1.0, -3.0, 0.5, np.nan, 0.7, 0.9])
    (xs, ys), (xp, yp) = atlas.split_by_l1([c])
    sub, sup = _points(xs, ys), _points(xp, yp)
    pos = {(a, b) for a, b, l in zip(c[:, 0], c[:, 1], c[:, 4]) if l > 0}
    neg = {(a, b) for a, b, l in zip(c[:, 0], c[:, 1], c[:, 4]) if l < 0}
    assert pos <= sub and not pos & sup
    assert neg <= sup and not neg & sub
    # junctions (shared by both series) where l1 changes sign: linear zero of l1 between the two points
    shared = sub & sup
    assert len(shared) == 2
    lam_j = sorted(a for a, _ in shared)
    assert lam_j[0] == pytest.approx(0.2 + 0.1 * 1.0 / 2.0)
    assert lam_j[1] == pytest.approx(0.4 + 0.1 * 3.0 / 3.5)
    # the NaN point belongs to neither series; it breaks the subcritical line (3 segments: .., .., ..)
    assert (0.6, 1.36) not in {(round(a, 12), round(b, 12)) for a, b in sub | sup}
    breaks = np.isnan(xs)
    assert breaks.sum() == 2 and not breaks[0] and not breaks[-1]


def test_split_of_the_continued_hopf_curve_follows_l1():
    p = s.Params(eps=0.05, k=4.0 / 3.0, sigma=5.0, beta=5.0, lam=0.1, A=0.0)
    curves = s.bifurcation_curves(p, lam_max=1.0, A_max=5.0)
    H = np.concatenate(curves.hopf)
    assert (H[:, 4] > 0).any() and (H[:, 4] < 0).any()  # both kinds on this curve (Bautin point)
    (xs, ys), (xp, yp) = atlas.split_by_l1(curves.hopf)
    sub, sup = _points(xs, ys), _points(xp, yp)
    for lam, A, l1 in H[:, [0, 1, 4]]:
        assert ((lam, A) in sub) == (l1 > 0)
        assert ((lam, A) in sup) == (l1 < 0)


def test_join_curves_breaks_between_curves():
    a = np.array([[0.0, 1.0, 9.0], [1.0, 2.0, 9.0]])
    b = np.array([[5.0, 6.0, 9.0]])
    x, y = atlas.join_curves([a, b])
    assert np.array_equal(np.isnan(x), [False, False, True, False])
    assert x[[0, 1, 3]].tolist() == [0.0, 1.0, 5.0] and y[[0, 1, 3]].tolist() == [1.0, 2.0, 6.0]
    x, y = atlas.join_curves([a], x=1, y=0)
    assert x.tolist() == [1.0, 2.0] and y.tolist() == [0.0, 1.0]
    assert atlas.join_curves([])[0].size == 0


def test_smr_threshold_curve_is_45_where_defined_and_nan_elsewhere():
    p = s.Params(eps=0.05, k=4.0 / 3.0, sigma=0.0, beta=1.0, lam=0.2, A=0.0)
    lam = np.array([0.1, 0.3, 0.5, 1.0 / math.sqrt(3.0), 0.7])
    x, y = atlas.smr_threshold_curve(p, lam)
    for l, xi, yi in zip(lam[:3], x[:3], y[:3]):
        assert xi == l and yi == s.a_smr_critical(p.replace(lam=float(l)))
    assert np.isnan(x[3:]).all() and np.isnan(y[3:]).all()
    x, y = atlas.smr_threshold_curve(p.replace(k=-4.0 / 3.0), lam)  # softening: (45) nowhere defined
    assert np.isnan(y).all()


def test_closed_form_deviation_is_the_distance_to_the_nearest_closed_value():
    pts = np.array([[0.1, 1.0], [0.2, 2.5], [0.3, 0.0]])
    d = atlas.closed_form_deviation(pts, lambda lam: np.array([2.0, 3.0]) if lam < 0.25 else np.empty(0))
    assert d[0] == pytest.approx(1.0) and d[1] == pytest.approx(0.5) and d[2] == np.inf


def test_continued_curves_agree_with_the_closed_forms():
    p = s.Params(eps=0.05, k=4.0 / 3.0, sigma=5.0, beta=5.0, lam=0.1, A=0.0)
    curves = s.bifurcation_curves(p, lam_max=1.0, A_max=5.0)
    F, H = np.concatenate(curves.fold), np.concatenate(curves.hopf)
    dF = atlas.closed_form_deviation(F, lambda lam: sn_forcing_closed(p.replace(lam=lam)))
    dH = atlas.closed_form_deviation(H, lambda lam: hopf_points_closed(p.replace(lam=lam)))
    assert dF.max() < 1e-9 and dH.max() < 1e-9


def _fig6_8():
    p = s.Params(eps=0.05, k=4.0 / 3.0, sigma=5.0, beta=5.0, lam=0.1, A=0.0)
    return p, s.bifurcation_curves(p, lam_max=1.0, A_max=5.0)


def test_sampled_deviation_compares_both_ways_and_flags_a_missing_fold():
    p, curves = _fig6_8()
    lam = [0.05, 0.1, 0.2, 0.4, 0.6]
    assert atlas.sampled_deviation(p, curves, lam, "fold") < 1e-9
    assert atlas.sampled_deviation(p, curves, lam, "hopf") < 1e-9
    no_folds = SimpleNamespace(fold_at=lambda lam: np.empty((0, 2)), hopf_at=curves.hopf_at)
    assert atlas.sampled_deviation(p, no_folds, [0.1], "fold") == np.inf  # (16) has two folds at 0.1
    shifted = SimpleNamespace(fold_at=lambda lam: curves.fold_at(lam) + [1e-3, 0.0], hopf_at=curves.hopf_at)
    assert atlas.sampled_deviation(p, shifted, [0.1], "fold") == pytest.approx(1e-3, rel=1e-6)
    with pytest.raises(s.ParameterError):
        atlas.sampled_deviation(p, curves, [0.1], "cusp")


def test_atlas_series_draws_the_split_hopf_curve_and_the_points():
    p, curves = _fig6_8()
    points = s.codim2_points(p, curves)
    turn = s.hopf_lambda_max(p, curves)
    smr = atlas.smr_threshold_curve(p, np.linspace(0.01, 0.7, 50))
    series = {x.name: x for x in atlas.atlas_series("a", curves, points, turn, 0.268, smr, 2.5)}
    assert {
        "fold",
        "Hopf subcritical",
        "Hopf supercritical",
        "A_cr,SMR (45)",
        "lambda_cr,H (25)",
        "Hopf lambda max",
        "cusp",
        "bautin",
        "fold-hopf",
    } == set(series)
    H = np.concatenate(curves.hopf)
    sub = _points(series["Hopf subcritical"].x, series["Hopf subcritical"].y)
    sup = _points(series["Hopf supercritical"].x, series["Hopf supercritical"].y)
    assert {(a, b) for a, b, l in H[:, [0, 1, 4]] if l > 0} <= sub
    assert {(a, b) for a, b, l in H[:, [0, 1, 4]] if l < 0} <= sup
    assert series["bautin"].x.tolist() == [q.lam for q in points if q.kind == "bautin"]
    full = (pd.DataFrame({"lam": [0.1, 0.2], "A": [1.0, 1.1]}), pd.DataFrame())
    names = [x.name for x in atlas.atlas_series("a", curves, points, None, np.nan, smr, 2.5, full)]
    assert "full model fold" in names and "full model Neimark-Sacker" not in names
    assert "Hopf lambda max" not in names and "lambda_cr,H (25)" not in names
