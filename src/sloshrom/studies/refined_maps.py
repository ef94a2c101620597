"""Regime maps refined along their boundaries: the labels of the (λ, A) grid with ``refine_levels`` halvings of
its spacing, computed only where neighbouring labels differ (:mod:`sloshrom.numerics.quadtree`).

A map's labels change only across a few curves — the folds, the Hopf and Neimark–Sacker curves, SMR onset. Starting
from the uniform map (``points.csv``, the n_λ × n_A grid that the claim ledger counts on), :func:`refine_map` refines
two quadtrees, each level by level where the computed nodes of a cell carry more than one label, until the fine grid
of (n − 1)·2^L + 1 nodes per axis is resolved along every boundary: a boundary is located to one fine spacing,
1/((n − 1)·2^L) of each range (the *effective resolution*).

* The *simulated* labels (:data:`SIMULATED`: the class found and the modulated responses found,
  :func:`~sloshrom.studies.regime_maps.summarize_points`): a node is the same computation as a grid point of the
  uniform map (:func:`~sloshrom.studies.regime_maps.point_table`: the same initial states, horizon, solver and
  classifier), its random initial states seeded by its fine indices (:func:`seed_key`: a node of the uniform grid
  keeps the map's seed, any other is seeded by (I, J, 2^L)).
* The *predicted* class of (11) (:func:`~sloshrom.studies.regime_maps.analytic_prediction`: its stable fixed points,
  a few milliseconds a node, no integration), refined along the SN and Hopf loci of (11) on its own: the simulated
  quadtree does not integrate along curves where only the prediction changes.

A node's agreement (the class found equal to the one predicted) is read from the two; the labels of the nodes a
quadtree did not compute are those of the uniform cell around them (:func:`~sloshrom.numerics.quadtree.fill`).
:func:`brute_force_window` computes every node of a window with the same seeds, so that it and the refined map
differ only where the refinement's assumption fails.

The uniform map stays the ledger's: every share of CLAIMS.md is counted on ``points.csv``; the refined map is drawn
(the gallery's regime maps) and checked (:func:`window_check`, benchmarks/refined_maps.py).
"""

from __future__ import annotations

import logging
import time

import numpy as np
import pandas as pd

from ..numerics import quadtree
from .regime_maps import (
    POINTS_PER_CALL,
    MapSpec,
    Progress,
    analytic_prediction,
    grid,
    map_spec_from_config,
    point_table,
    summarize_points,
)

__all__ = [
    "SIMULATED",
    "LABEL_COLUMNS",
    "refine_levels",
    "effective_shape",
    "fine_axes",
    "seed_key",
    "label_of",
    "node_summaries",
    "refine_map",
    "node_predictions",
    "fine_images",
    "label_image",
    "brute_force_window",
    "window_check",
    "refine_job",
]

log = logging.getLogger(__name__)

#: the columns of a point's summary whose change refines the simulated quadtree (panel a of the figure: the class
#: found; panel b: the modulated responses found)
SIMULATED = ("found", "modulated_found")
#: the columns of a node's label as drawn and checked: the simulated ones and the agreement with (11)
LABEL_COLUMNS = (*SIMULATED, "agree")


def refine_levels(section: dict) -> int:
    """The halvings of a map's spacing: its ``refine_levels`` (config ``regimes: maps: <map>``)."""
    return int(section["refine_levels"])


def effective_shape(spec: MapSpec, levels: int) -> tuple[int, int]:
    """Nodes per axis of the refined map: (n_λ − 1)·2^L + 1, (n_A − 1)·2^L + 1."""
    return quadtree.fine_shape((spec.n_lam, spec.n_A), levels)


def fine_axes(spec: MapSpec, levels: int) -> tuple[np.ndarray, np.ndarray]:
    """The λ and A of the fine grid's nodes: linear over each range, the uniform grid's own values
    (:func:`~sloshrom.studies.regime_maps.grid`) at its nodes (every 2^L-th), so that those are the same points."""
    f = 2**levels
    nl, na = effective_shape(spec, levels)
    lams, As = np.linspace(spec.lam_min, spec.lam_max, nl), np.linspace(spec.A_min, spec.A_max, na)
    lams[::f], As[::f] = grid(spec)
    return lams, As


def seed_key(I: int, J: int, levels: int) -> tuple[int, ...]:
    """The seed of fine node (I, J)'s random initial states (after the config's seed): (i, j) at the uniform grid's
    node (i, j) = (I, J)/2^L (the map's own), else (I, J, 2^L)."""
    f = 2**levels
    return (I // f, J // f) if (I % f == 0 and J % f == 0) else (int(I), int(J), f)


def label_of(summary: pd.DataFrame) -> pd.Series:
    """The label of each point's summary as drawn and checked: its :data:`LABEL_COLUMNS` joined by ``|``."""
    agree = summary["agree"].astype(bool).map({True: "agree", False: "differs"})
    return _simulated_of(summary) + "|" + agree


def _simulated_of(summary: pd.DataFrame) -> pd.Series:
    """The :data:`SIMULATED` columns of each row joined by ``|``."""
    return summary[list(SIMULATED)].astype(str).agg("|".join, axis=1)


def node_summaries(spec: MapSpec, levels: int, nodes: np.ndarray, progress: Progress | None = None) -> pd.DataFrame:
    """The summaries (:func:`~sloshrom.studies.regime_maps.summarize_points`) of fine ``nodes`` (m × 2 indices I, J),
    each computed as a grid point of the uniform map with its :func:`seed_key`: columns I, J and the summary's
    (its i, j are the fine indices here), in the order of ``nodes``."""
    lams, As = fine_axes(spec, levels)
    parts = []
    nodes = np.asarray(nodes, dtype=np.int64).reshape(-1, 2)
    for k0 in range(0, len(nodes), POINTS_PER_CALL):
        block = nodes[k0 : k0 + POINTS_PER_CALL]
        points = [(int(I), int(J), spec.base.replace(lam=float(lams[I]), A=float(As[J]))) for I, J in block]
        keys = [seed_key(int(I), int(J), levels) for I, J in block]
        traj = point_table(spec, points, seed_keys=keys)
        parts.append(summarize_points(traj.sort_values(["i", "j", "ic"], kind="stable"), spec.state_tol))
        if progress is not None:
            progress.advance(len(block))
    if not parts:
        return pd.DataFrame()
    out = pd.concat(parts, ignore_index=True).rename(columns={"i": "I", "j": "J"})
    order = {(int(I), int(J)): n for n, (I, J) in enumerate(nodes)}
    return out.iloc[np.argsort([order[(int(I), int(J))] for I, J in zip(out["I"], out["J"])], kind="stable")]


def node_predictions(spec: MapSpec, levels: int, nodes: np.ndarray) -> pd.DataFrame:
    """The class (11) predicts at fine ``nodes`` (:func:`~sloshrom.studies.regime_maps.analytic_prediction`, no
    integration): columns I, J, lam, A, predicted, in the order of ``nodes``."""
    lams, As = fine_axes(spec, levels)
    nodes = np.asarray(nodes, dtype=np.int64).reshape(-1, 2)
    rows = [
        (int(I), int(J), float(lams[I]), float(As[J]))
        + (analytic_prediction(spec.base.replace(lam=float(lams[I]), A=float(As[J])))["predicted"],)
        for I, J in nodes
    ]
    return pd.DataFrame(rows, columns=["I", "J", "lam", "A", "predicted"])


def _quadtree(c: pd.DataFrame, levels: int, key, compute, name: str, rounds: list) -> list[pd.DataFrame]:
    """One quadtree of :func:`refine_map` from the uniform rows ``c`` (i, j and the columns ``key`` reads):
    ``key(rows)`` the label of each row, ``compute(nodes)`` the rows of new fine nodes; the rows each level added."""
    labels: dict[str, int] = {}

    def codes(rows):
        return np.array([labels.setdefault(k, len(labels)) for k in key(rows)], dtype=np.int64)

    grid_codes = np.zeros((c["i"].max() + 1, c["j"].max() + 1), dtype=np.int64)
    grid_codes[c["i"].to_numpy(), c["j"].to_numpy()] = codes(c)
    parts = []

    def label(nodes, lev):
        rows = compute(nodes)
        parts.append(rows.assign(level=lev))
        return codes(rows)

    def on_level(lev, rnd, n):
        rounds.append({"quadtree": name, "level": lev, "round": rnd, "nodes": int(n)})
        log.info("refined map, %s labels: level %d round %d: %d nodes", name, lev, rnd, n)

    quadtree.refine(grid_codes, levels, label, on_level)
    return parts


def refine_map(spec: MapSpec, coarse: pd.DataFrame, levels: int) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """The refined map of ``spec`` from its uniform map ``coarse`` (the summaries of ``points.csv``; module
    docstring): the nodes of the simulated quadtree (I, J, level and the summary's columns) and of the predicted one
    (I, J, level, lam, A, predicted), each with the uniform grid's nodes at level 0, then the nodes each level added,
    in (I, J) order; and a record of the work: the nodes computed per quadtree, level and round."""
    f = 2**levels
    c = coarse.sort_values(["i", "j"], kind="stable")
    ij = set(zip(c["i"].tolist(), c["j"].tolist()))
    if (
        len(c) != spec.n_lam * spec.n_A
        or len(ij) != len(c)
        or not ij <= {(i, j) for i in range(spec.n_lam) for j in range(spec.n_A)}
    ):
        raise ValueError(
            f"map {spec.name}: the uniform map has {len(c)} points, not the {spec.n_lam} x {spec.n_A} of its grid"
        )
    uniform = c.assign(I=c["i"] * f, J=c["j"] * f, level=0).drop(columns=["i", "j"])
    rounds: list[dict] = []
    progress = Progress(f"refined map {spec.name}", 0)

    def simulate(nodes):
        progress.total += len(nodes)
        return node_summaries(spec, levels, nodes, progress)

    t0 = time.perf_counter()
    simulated = _quadtree(c, levels, _simulated_of, simulate, "simulated", rounds)
    t1 = time.perf_counter()
    predicted = _quadtree(
        c,
        levels,
        lambda rows: rows["predicted"].astype(str),
        lambda nodes: node_predictions(spec, levels, nodes),
        "predicted",
        rounds,
    )
    t2 = time.perf_counter()
    first = ["I", "J", "level", "lam", "A"]
    sim = pd.concat([uniform, *simulated], ignore_index=True)
    sim = sim[first + [k for k in sim.columns if k not in first]].sort_values(["I", "J"], kind="stable")
    pred = pd.concat([uniform[[*first, "predicted"]], *predicted], ignore_index=True).sort_values(["I", "J"])
    shape = effective_shape(spec, levels)
    record = {
        "map": spec.name,
        "levels": levels,
        "grid": [spec.n_lam, spec.n_A],
        "effective": list(shape),
        "nodes_uniform": int(spec.n_lam * spec.n_A),
        "nodes_refined": int(len(sim) - len(uniform)),
        "nodes_predicted": int(len(pred) - len(uniform)),
        "nodes_brute_force": int(shape[0] * shape[1]),
        "rounds": rounds,
    }
    log.info(
        "refined map %s: %d nodes integrated beyond the uniform %d (brute force: %d) in %.0f s, %d predicted in %.0f s",
        spec.name,
        record["nodes_refined"],
        record["nodes_uniform"],
        record["nodes_brute_force"],
        t1 - t0,
        record["nodes_predicted"],
        t2 - t1,
    )
    return sim.reset_index(drop=True), pred.reset_index(drop=True), record


def _filled(rows: pd.DataFrame, key: pd.Series, shape: tuple[int, int], levels: int) -> np.ndarray:
    names, inverse = np.unique(key.to_numpy(), return_inverse=True)
    code = np.full(quadtree.fine_shape(tuple(shape), levels), quadtree.UNKNOWN, dtype=np.int64)
    code[rows["I"].to_numpy(), rows["J"].to_numpy()] = inverse
    return names[quadtree.fill(code, levels)]


def fine_images(
    simulated: pd.DataFrame, predicted: pd.DataFrame, shape: tuple[int, int], levels: int
) -> dict[str, np.ndarray]:
    """The labels of every node of the fine grid of the uniform ``shape`` (n_λ, n_A) refined ``levels`` times
    (arrays of :func:`~sloshrom.numerics.quadtree.fine_shape`), from the two quadtrees of :func:`refine_map`:
    ``found``, ``modulated_found`` (``simulated``), ``predicted`` (``predicted``, and at every integrated node that
    node's own) and ``agree`` (found = predicted); a computed node's own, any other that of the uniform cell around
    it (:func:`~sloshrom.numerics.quadtree.fill`)."""
    both = _filled(simulated, _simulated_of(simulated), shape, levels)
    split = np.vectorize(lambda x: tuple(x.split("|")), otypes=[object, object])(both)
    pred = _filled(predicted, predicted["predicted"].astype(str), shape, levels)
    pred[simulated["I"].to_numpy(), simulated["J"].to_numpy()] = simulated["predicted"].astype(str).to_numpy()
    return {"found": split[0], "modulated_found": split[1], "predicted": pred, "agree": split[0] == pred}


def label_image(images: dict[str, np.ndarray]) -> np.ndarray:
    """The label (:func:`label_of`) of every node from :func:`fine_images`."""
    agree = np.where(images["agree"], "agree", "differs").astype(object)
    return images["found"] + "|" + images["modulated_found"] + "|" + agree


def brute_force_window(spec: MapSpec, levels: int, origin: tuple[int, int], size: tuple[int, int]) -> pd.DataFrame:
    """Every node of the fine grid's window ``size`` (nodes per axis) at ``origin`` (fine indices), computed as the
    refined map computes a node (:func:`node_summaries`, the same seeds): the brute-force reference."""
    I, J = np.meshgrid(
        np.arange(origin[0], origin[0] + size[0]), np.arange(origin[1], origin[1] + size[1]), indexing="ij"
    )
    nodes = np.stack([I.ravel(), J.ravel()], 1)
    return node_summaries(spec, levels, nodes, Progress(f"brute force window of {spec.name}", len(nodes)))


def window_check(
    spec: MapSpec, levels: int, simulated: pd.DataFrame, predicted: pd.DataFrame, size: tuple[int, int]
) -> dict:
    """The refined map against brute force on the ``size`` window of the fine grid with the most label changes
    (:func:`~sloshrom.numerics.quadtree.busiest_window`): the share of its nodes whose labels are equal, apart at the
    nodes the refinement integrated (the same computation: equal unless the integrator's lanes interfere) and at
    those it filled (the refinement's assumption)."""
    labels = label_image(fine_images(simulated, predicted, (spec.n_lam, spec.n_A), levels))
    origin = quadtree.busiest_window(labels, size)
    brute = brute_force_window(spec, levels, origin, size)
    lams, As = fine_axes(spec, levels)
    mine = labels[brute["I"].to_numpy(), brute["J"].to_numpy()]
    window = labels[origin[0] : origin[0] + size[0], origin[1] : origin[1] + size[1]]
    equal = mine == label_of(brute).to_numpy()
    computed = set(zip(simulated["I"], simulated["J"]))
    was = np.array([(int(i), int(j)) in computed for i, j in zip(brute["I"], brute["J"])])
    return {
        "map": spec.name,
        "levels": levels,
        "window_origin": list(origin),
        "window_size": list(size),
        "lam": [float(lams[origin[0]]), float(lams[origin[0] + size[0] - 1])],
        "A": [float(As[origin[1]]), float(As[origin[1] + size[1] - 1])],
        "nodes": int(len(brute)),
        "equal": int(equal.sum()),
        "share_equal": float(equal.mean()),
        "computed": int(was.sum()),
        "computed_equal": int(equal[was].sum()),
        "filled": int((~was).sum()),
        "filled_equal": int(equal[~was].sum()),
        "label_changes_in_window": int((window[1:] != window[:-1]).sum()),
    }


def refine_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """The refined map (:func:`refine_map`) of map ``prm["name"]`` from its uniform map (``inputs[0]``: points.csv of
    rule regime_map_merge), at its ``refine_levels``: the two quadtrees' nodes and the work's record."""
    spec = map_spec_from_config(prm["name"], prm["map"], prm["regimes"])
    return refine_map(spec, pd.read_csv(inputs[0]), refine_levels(prm["map"]))
