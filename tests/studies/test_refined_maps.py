"""Refined regime maps (sloshrom.studies.refined_maps): the fine grid, the seeds, and a small map refined against
brute force on the full model (5)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from sloshrom.full.regimes import RegimeHorizon
from sloshrom.numerics import quadtree
from sloshrom.studies import refined_maps as rm
from sloshrom.studies.regime_maps import MapSpec, compute_tile, grid, initial_conditions, summarize_points

from conftest import FIG13


def spec(**kw):
    # the SMR set across its Hopf curve and SMR onset at small A: labels change inside this window
    base = dict(
        name="t",
        base=FIG13,
        lam_min=0.15,
        lam_max=0.45,
        n_lam=4,
        A_min=0.15,
        A_max=0.45,
        n_A=4,
        horizon=RegimeHorizon(150, 150, 1e-9, 0),
    )
    base.update(kw)
    return MapSpec(**base)


@pytest.fixture(scope="module")
def small():
    # a 4 x 4 map integrated and refined once: about 10 s; the tests that use it are marked slow
    s = spec()
    uniform = summarize_points(compute_tile(s), s.state_tol)
    sim, pred, record = rm.refine_map(s, uniform, 1)
    return s, uniform, sim, pred, record


def test_the_fine_grid_holds_the_uniform_grid_at_every_2_to_the_L_th_node():
    s = spec(lam_min=0.1, lam_max=0.7, n_lam=7, A_min=0.3, A_max=2.9, n_A=5)
    lams, As = rm.fine_axes(s, 2)
    assert (len(lams), len(As)) == rm.effective_shape(s, 2) == (25, 17)
    g_lam, g_A = grid(s)
    assert np.array_equal(lams[::4], g_lam) and np.array_equal(As[::4], g_A)  # the same bits: the same points
    assert np.allclose(np.diff(lams), 0.6 / 24) and np.allclose(np.diff(As), 2.6 / 16)


def test_seeds_keep_the_uniform_maps_at_its_nodes_and_differ_elsewhere():
    assert rm.seed_key(8, 12, 2) == (2, 3)
    assert rm.seed_key(9, 12, 2) == (9, 12, 4) != rm.seed_key(9, 12, 1)
    s = spec()
    p = s.base.replace(lam=0.2, A=0.3)
    at_node = initial_conditions(s, p, 8, 12, seed_key=rm.seed_key(8, 12, 2))
    uniform = initial_conditions(s, p, 2, 3)
    assert all(np.array_equal(a, b) for (_, a), (_, b) in zip(at_node, uniform))
    between = initial_conditions(s, p, 9, 12, seed_key=rm.seed_key(9, 12, 2))
    assert not np.array_equal(between[1][1], uniform[1][1])  # the first random state


def test_labels_join_the_drawn_columns():
    df = pd.DataFrame({"found": ["1P", "1P+M"], "modulated_found": ["none", "smr"], "agree": [True, False]})
    assert rm.label_of(df).tolist() == ["1P|none|agree", "1P+M|smr|differs"]
    images = {
        "found": np.array([["1P", "M"]], dtype=object),
        "modulated_found": np.array([["none", "smr"]], dtype=object),
        "agree": np.array([[True, False]]),
    }
    assert rm.label_image(images).tolist() == [["1P|none|agree", "M|smr|differs"]]


@pytest.mark.slow
def test_the_refined_map_keeps_the_uniform_map_and_adds_nodes_only_between_differing_labels(small):
    s, uniform, sim, pred, record = small
    f = 2
    u = uniform.sort_values(["i", "j"])
    for q in (sim, pred):
        at0 = q[q["level"] == 0].sort_values(["I", "J"])
        assert len(at0) == s.n_lam * s.n_A
        assert np.array_equal(at0["I"].to_numpy(), u["i"].to_numpy() * f)
        assert at0["predicted"].tolist() == u["predicted"].tolist()
    assert rm.label_of(sim[sim["level"] == 0].sort_values(["I", "J"])).tolist() == rm.label_of(u).tolist()
    assert record["nodes_uniform"] == 16 and record["nodes_refined"] == len(sim) - 16 > 0
    assert record["nodes_predicted"] == len(pred) - 16 > 0
    assert record["effective"] == [7, 7] and record["nodes_brute_force"] == 49
    # the uniform map's labels change inside this window, not everywhere: some cells are refined, not all
    labels = np.full((4, 4), "", dtype=object)
    labels[u["i"], u["j"]] = rm.label_of(u).to_numpy()
    mixed = (labels[:-1, :-1] != labels[1:, :-1]) | (labels[:-1, :-1] != labels[:-1, 1:])
    mixed |= (labels[1:, 1:] != labels[1:, :-1]) | (labels[1:, 1:] != labels[:-1, 1:])
    assert mixed.any() and not mixed.all()


@pytest.mark.slow
def test_the_predicted_quadtree_is_the_analysis_at_its_nodes(small):
    """The class (11) predicts at a predicted-quadtree node is analytic_prediction's there; at the integrated nodes it
    is the summary's own (the same function)."""
    s, _, sim, pred, _ = small
    pred = pred[pred["level"] > 0]
    again = rm.node_predictions(s, 1, pred[["I", "J"]].to_numpy())
    assert again["predicted"].tolist() == pred["predicted"].tolist()
    sim = sim[sim["level"] > 0]
    assert rm.node_predictions(s, 1, sim[["I", "J"]].to_numpy())["predicted"].tolist() == sim["predicted"].tolist()


@pytest.mark.slow
def test_the_refined_map_equals_brute_force_over_the_whole_small_map(small):
    """Every node of the 7 x 7 fine grid computed directly, with the same seeds: the refined map's integrated nodes
    are the same computation (equal labels), and its filled ones agree with brute force here."""
    s, _, sim, pred, _ = small
    check = rm.window_check(s, 1, sim, pred, (7, 7))
    assert check["window_origin"] == [0, 0] and check["nodes"] == 49
    assert check["computed_equal"] == check["computed"] == len(sim)
    assert check["share_equal"] == 1.0


@pytest.mark.slow
def test_the_refinement_needs_the_whole_uniform_map(small):
    s, uniform, *_ = small
    with pytest.raises(ValueError, match="not the 4 x 4 of its grid"):
        rm.refine_map(s, uniform.iloc[:-1], 1)


@pytest.mark.slow
def test_fine_images_fill_what_was_not_computed(small):
    s, _, sim, pred, _ = small
    images = rm.fine_images(sim, pred, (s.n_lam, s.n_A), 1)
    labels = rm.label_image(images)
    assert labels.shape == (7, 7) and all(isinstance(x, str) and x.count("|") == 2 for x in labels.ravel())
    got = labels[sim["I"].to_numpy(), sim["J"].to_numpy()]
    assert got.tolist() == rm.label_of(sim).tolist()
    assert np.array_equal(images["agree"], images["found"] == images["predicted"])
    # a node not integrated lies in a uniform cell: its simulated labels are those of the cell's corners
    missing = np.ones((7, 7), dtype=bool)
    missing[sim["I"], sim["J"]] = False
    for I, J in zip(*np.nonzero(missing)):
        i0, j0 = (I // 2) * 2, (J // 2) * 2
        corners = {images["found"][min(i0 + a, 6), min(j0 + b, 6)] for a in (0, 2) for b in (0, 2)}
        assert images["found"][I, J] in corners


@pytest.mark.slow
def test_refine_job_reads_its_levels_from_the_map_section(tmp_path, small):
    s, uniform, _, _, record = small
    path = tmp_path / "points.csv"
    uniform.to_csv(path, index=False)
    section = {
        "eps": s.base.eps,
        "sigma": s.base.sigma,
        "beta": s.base.beta,
        "k": s.base.k,
        "lam_min": s.lam_min,
        "lam_max": s.lam_max,
        "n_lam": s.n_lam,
        "A_min": s.A_min,
        "A_max": s.A_max,
        "n_A": s.n_A,
        "refine_levels": 1,
    }
    regimes = {
        "steps_per_period": s.options.steps_per_period,
        "horizon": {"transient": 150, "window": 150, "tol": 1e-9, "extensions": 0},
        "thresholds": s.thresholds.as_dict(),
        "initial_states": {"n_random": s.n_random, "seed": s.seed, "box": list(s.ic_box), "fixed_points": True},
        "state_tol": s.state_tol,
        "attraction_balls": True,
    }
    *_, rec = rm.refine_job({"name": "t", "map": section, "regimes": regimes}, [str(path)])
    assert rec == record and rm.refine_levels(section) == 1
    assert quadtree.fine_shape((4, 4), 1) == tuple(rec["effective"])
