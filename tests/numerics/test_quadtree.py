"""The boundary-adaptive quadtree (sloshrom.numerics.quadtree) on label functions known everywhere: the refined and
filled labels must equal the brute-force fine grid, at a cost that grows with the boundaries' length."""

from __future__ import annotations

import numpy as np
import pytest

from sloshrom.numerics import quadtree as q


def _plane(n: int, levels: int):
    """Fine-grid coordinates (x, y) in [0, 1]² of an n × n grid refined ``levels`` times."""
    N = q.fine_shape((n, n), levels)[0]
    x = np.linspace(0.0, 1.0, N)
    return np.meshgrid(x, x, indexing="ij")


def _run(truth: np.ndarray, levels: int, **kw):
    f = 2**levels
    calls = []

    def label(nodes, lev):
        calls.append((lev, len(nodes)))
        return truth[nodes[:, 0], nodes[:, 1]]

    code, level = q.refine(truth[::f, ::f].copy(), levels, label, **kw)
    return code, level, q.fill(code, levels), calls


def _disk_and_wave(n=50, levels=2):
    X, Y = _plane(n, levels)
    return ((X - 0.5) ** 2 + (Y - 0.4) ** 2 < 0.09).astype(np.int64) + 2 * (Y > 0.8 + 0.1 * np.sin(10 * X))


def test_fine_shape_is_n_minus_1_times_2_to_the_L_plus_1():
    assert q.fine_shape((100, 30), 2) == (397, 117)
    assert q.fine_shape((30, 30), 4) == (465, 465)
    assert q.fine_shape((7, 9), 0) == (7, 9)


@pytest.mark.parametrize("levels", [1, 2, 3])
def test_smooth_boundaries_are_reproduced_exactly_at_a_fraction_of_the_brute_force_cost(levels):
    truth = _disk_and_wave(40, levels)
    code, level, filled, calls = _run(truth, levels)
    assert np.array_equal(filled, truth)
    computed = int((code != q.UNKNOWN).sum())
    # the uniform 40 x 40 grid, then nodes along the circle and the wave only: well under the brute force's
    assert computed < 0.5 * truth.size
    assert set(np.unique(level)) <= set(range(-1, levels + 1))
    assert np.array_equal(code != q.UNKNOWN, level >= 0)
    # every computed node's label is the truth's
    assert np.array_equal(code[code != q.UNKNOWN], truth[code != q.UNKNOWN])


def test_the_cost_grows_with_the_boundary_length_not_the_area():
    """Halving the spacing once more about doubles the nodes a level adds along a curve (a curve crosses twice as
    many cells), against 4x for the brute force."""
    X, Y = _plane(40, 3)
    truth = ((X - 0.5) ** 2 + (Y - 0.45) ** 2 < 0.1).astype(np.int64)
    _, level, filled, _ = _run(truth, 3)
    assert np.array_equal(filled, truth)
    added = [int((level == lev).sum()) for lev in (1, 2, 3)]
    assert 1.5 < added[1] / added[0] < 2.6 and 1.5 < added[2] / added[1] < 2.6, added


def test_a_feature_between_the_uniform_nodes_is_missed_as_the_docstring_says():
    """The method's one assumption: a band narrower than the uniform spacing that touches no node of the uniform grid
    (|x - 0.5| < 0.02 between the nodes 9/19 and 10/19) is invisible to it; the brute-force check is there for
    that reason."""
    levels = 2
    X, Y = _plane(20, levels)
    truth = ((np.abs(X - 0.5) < 0.02) & (Y > 0.3)).astype(np.int64)
    code, _, filled, calls = _run(truth, levels)
    assert truth.sum() > 0 and calls == [] and not filled.any()


def test_a_speckled_region_is_computed_whole_and_crowd_5_would_miss_it():
    """Labels random from node to node inside a disk (a coexistence region): the crowded rule computes it whole; with
    crowd = 5 (never) the corners' agreement leaves some of it filled wrongly."""
    levels = 2
    X, Y = _plane(40, levels)
    rng = np.random.default_rng(7)
    inside = (X - 0.5) ** 2 + (Y - 0.5) ** 2 < 0.08
    truth = np.where(inside & (rng.random(X.shape) < 0.3), 1, 0).astype(np.int64)
    *_, filled, _ = _run(truth, levels)
    assert (filled != truth).mean() < 0.005
    *_, filled5, _ = _run(truth, levels, crowd=5)
    assert (filled5 != truth).mean() > 0.01


def test_a_speckle_that_thins_out_is_followed_to_its_edge_by_the_ring_and_the_descendants():
    """Speckle whose density falls from 35 % at the centre to 0 at r = 0.35 (a coexistence region fading out): the
    ring around the crowded cells and the crowded cells' descendants leave 0.51 % of the nodes wrong (isolated dots
    where the speckle is sparsest), computing a quarter of them; without the ring 1.19 % are, without the
    descendants 0.66 % (measured with each removed)."""
    levels = 2
    X, Y = _plane(60, levels)
    rng = np.random.default_rng(7)
    density = np.clip(0.35 * (1 - np.hypot(X - 0.5, Y - 0.5) / 0.35), 0, None)
    truth = (rng.random(X.shape) < density).astype(np.int64)
    *_, filled, calls = _run(truth, levels)
    assert (filled != truth).mean() < 0.006
    assert sum(n for _, n in calls) < 0.3 * truth.size


def test_a_speckle_at_the_grid_edge_counts_the_edge_as_its_own_neighbour():
    """A speckled strip along the edge x < 0.1 (15 %): a cell at the edge counts itself beyond the edge, so the
    strip is crowded as an inside region would be: 32 nodes wrong of 24 649 (45 with the edge counted as unmarked,
    measured)."""
    X, Y = _plane(40, 2)
    rng = np.random.default_rng(8)
    truth = ((X < 0.1) & (rng.random(X.shape) < 0.15)).astype(np.int64)
    *_, filled, _ = _run(truth, 2)
    assert (filled != truth).sum() <= 36


def test_uniform_labels_need_no_node():
    truth = np.full(q.fine_shape((10, 12), 2), 3, dtype=np.int64)
    code, _, filled, calls = _run(truth, 2)
    assert calls == [] and np.array_equal(filled, truth)


def test_bad_inputs_are_refused_in_one_line():
    with pytest.raises(ValueError, match="2-d integer grid"):
        q.refine(np.zeros((3,)), 1, lambda n, lev: n[:, 0])
    with pytest.raises(ValueError, match=">= 0"):
        q.refine(-np.ones((3, 3), dtype=int), 1, lambda n, lev: n[:, 0])
    with pytest.raises(ValueError, match="levels"):
        q.refine(np.zeros((3, 3), dtype=int), -1, lambda n, lev: n[:, 0])
    grid = np.zeros((3, 3), dtype=int)
    grid[1, 1] = 1
    with pytest.raises(ValueError, match="one integer >= 0 each"):
        q.refine(grid, 1, lambda n, lev: np.zeros(len(n) + 1, dtype=int))


def test_blocks_cover_every_node_once_with_its_label():
    truth = _disk_and_wave(30, 2)
    b = q.blocks(truth, 16)
    cover = np.zeros(truth.shape, dtype=int)
    image = np.full(truth.shape, -1)
    for i0, j0, side, lab in b:
        cover[i0 : i0 + side, j0 : j0 + side] += 1
        image[i0 : i0 + side, j0 : j0 + side] = lab
    assert (cover == 1).all() and np.array_equal(image, truth)
    assert set(b[:, 2].tolist()) <= {1, 2, 4, 8, 16} and len(b) < truth.size / 10


def test_busiest_window_finds_the_window_with_most_changes():
    image = np.zeros((60, 50), dtype=int)
    image[40:44, 10:14] = np.indices((4, 4)).sum(0) % 2  # a checkerboard patch
    i0, j0 = q.busiest_window(image, (8, 8))
    assert 40 - 7 <= i0 <= 40 and 10 - 7 <= j0 <= 10
    window = image[i0 : i0 + 8, j0 : j0 + 8]
    assert window.sum() == image.sum()
    with pytest.raises(ValueError, match="does not fit"):
        q.busiest_window(image, (61, 5))
