"""The thresholds table at config.yaml's parameter sets, and the full model's Floquet frequency at the first
Neimark-Sacker point (FullBranch.first_neimark_sacker_frequency) on constructed branches."""

import math

import numpy as np
import pytest

from sloshrom.cli.threshold_report import paper_sets
from sloshrom.full.periodic_orbits import FullBranch
from sloshrom.studies.thresholds import report

from conftest import CONFIG, FIG8, FIG13


def _branch(A, mus):
    """A branch with multipliers ``mus`` (one row of 4 per point)."""
    mus = np.array(mus, dtype=complex)
    n = len(A)
    return FullBranch(A=np.array(A, float), N=np.zeros(n), multipliers=mus, y=np.zeros((n, 4)))


def _pair(r, theta):
    return [r * np.exp(1j * theta), r * np.exp(-1j * theta)]


def test_floquet_frequency_at_the_first_neimark_sacker_crossing():
    theta = 2 * np.pi * 0.07
    b = _branch(
        [0.1, 0.2, 0.3, 0.4],
        [
            [*_pair(0.95, theta), 0.5, 0.1],
            [*_pair(0.99, theta), 0.5, 0.1],  # last point before the crossing
            [*_pair(1.02, 1.1 * theta), 0.5, 0.1],
            [*_pair(0.97, 1.2 * theta), 0.5, 0.1],  # a second crossing, back: not the first
        ],
    )
    A, f = b.first_neimark_sacker_frequency()
    assert A == 0.2 and f == pytest.approx(0.07, rel=1e-12)
    assert b.neimark_sacker()[0] == pytest.approx(0.2 + 0.1 * (0.01 / 0.03))  # the same crossing, interpolated
    assert isinstance(A, float) and isinstance(f, float)


def test_the_critical_pair_is_the_complex_one_closest_to_the_unit_circle():
    b = _branch(
        [1.0, 2.0],
        [
            [1.2, *_pair(0.98, 0.5), *_pair(0.4, 2.0)[:1]],  # a real multiplier > 1 does not count
            [1.3, *_pair(1.01, 0.6), *_pair(0.4, 2.0)[:1]],
        ],
    )
    A, f = b.first_neimark_sacker_frequency()
    assert A == 1.0 and f == pytest.approx(0.5 / (2 * np.pi), rel=1e-12)


def test_on_a_crossing_back_the_pair_nearest_the_circle_is_taken_not_the_largest():
    # point 0: pairs at |mu| = 1.05 (angle 0.3) and 0.999 (angle 0.8); point 1: every pair inside the circle
    b = _branch([1.0, 2.0], [[*_pair(1.05, 0.3), *_pair(0.999, 0.8)], [*_pair(0.9, 0.3), *_pair(0.8, 0.8)]])
    A, f = b.first_neimark_sacker_frequency()
    assert A == 1.0 and f == pytest.approx(0.8 / (2 * np.pi), rel=1e-12)


def test_no_crossing_is_an_error():
    b = _branch([1.0, 2.0], [[*_pair(0.9, 0.5), 0.1, 0.2], [*_pair(0.8, 0.5), 0.1, 0.2]])
    with pytest.raises(ValueError, match="no Neimark-Sacker point"):
        b.first_neimark_sacker_frequency()


def test_the_table_uses_the_config_sets():
    sets = paper_sets(CONFIG)
    assert sets == {"fig6_8": FIG8, "fig13": FIG13}
    table = report(sets)
    assert "0.577350" in table and "0.268055" in table and "0.175950" in table
    # the Fig. 13 set's lambda enters A_cr,SMR (45): another lambda, another value
    assert "0.175950" not in report({"fig6_8": FIG8, "fig13": FIG13.replace(lam=0.3)})
    assert math.isclose(FIG13.lam, 0.2)
