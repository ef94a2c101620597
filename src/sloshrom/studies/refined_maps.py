"""Regime maps refined along their boundaries: the labels of the (λ, A) grid with ``refine_levels`` halvings of
its spacing, computed only where neighbouring labels differ (:mod:`sloshrom.numerics.quadtree`).

A map's labels (:func:`~sloshrom.studies.regime_maps.summarize_points`: the class found, the modulated responses
found, and whether the class agrees with the prediction of (11)) change only across a few curves — the folds, the
Hopf and Neimark–Sacker curves, SMR onset. Starting from the uniform map (``points.csv``, the n_λ × n_A grid that the
claim ledger counts on), :func:`refine_map` computes, level by level, the nodes of every cell whose boundary nodes
carry more than one label, until the fine grid of (n − 1)·2^L + 1 nodes per axis is resolved along every boundary:
a boundary is located to one fine spacing, 1/((n − 1)·2^L) of each range (the *effective resolution*).

A computed node is the same computation as a grid point of the uniform map (:func:`~sloshrom.studies.regime_maps.
point_table`: the same initial states, horizon, solver and classifier); its random initial states are seeded by its
fine indices (:func:`seed_key`): a node of the uniform grid keeps the map's seed (its labels are the map's), any
other is seeded by (I, J, 2^L). The labels of the nodes not computed are those of the uniform cell around them
(:func:`~sloshrom.numerics.quadtree.fill`). :func:`brute_force_window` computes every node of a window with the
same seeds, so that it and the refined map differ only where the refinement's assumption fails.

The uniform map stays the ledger's: every share of CLAIMS.md is counted on ``points.csv``; the refined map is drawn
(the gallery's regime maps) and checked (:func:`window_check`, benchmarks/refined_maps.py).
"""

from __future__ import annotations

import logging
import time

import numpy as np
import pandas as pd

from ..numerics import quadtree
from .regime_maps import POINTS_PER_CALL, MapSpec, Progress, grid, map_spec_from_config, point_table, summarize_points

__all__ = [
    "LABEL_COLUMNS",
    "refine_levels",
    "effective_shape",
    "fine_axes",
    "seed_key",
    "label_of",
    "node_summaries",
    "refine_map",
    "fine_labels",
    "fine_image",
    "brute_force_window",
    "window_check",
    "refine_job",
]

log = logging.getLogger(__name__)

#: the columns of a point's summary whose change refines the map: what the figure draws (panel a: the class found
#: and the agreement with (11); panel b: the modulated responses found)
LABEL_COLUMNS = ("found", "modulated_found", "agree")

#: a cell with at least this many of its four edge neighbours refined is refined with its descendants
#: (:func:`~sloshrom.numerics.quadtree.refine`): 3, since a cell beside a boundary has one or two
CROWD = 3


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
    """The refinement label of each point's summary: its :data:`LABEL_COLUMNS` joined by ``|``."""
    return (
        summary["found"].astype(str)
        + "|"
        + summary["modulated_found"].astype(str)
        + "|"
        + summary["agree"].astype(bool).map({True: "agree", False: "differs"})
    )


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


def refine_map(spec: MapSpec, coarse: pd.DataFrame, levels: int) -> tuple[pd.DataFrame, dict]:
    """The refined map of ``spec`` from its uniform map ``coarse`` (the summaries of ``points.csv``): one row per
    computed node (the uniform grid's at level 0, then the nodes each level added), columns I, J, level and the
    summary's; and a record of the work: the nodes computed per level and round, the seconds, the effective shape."""
    f = 2**levels
    labels: dict[str, int] = {}

    def codes(summary):
        return np.array([labels.setdefault(k, len(labels)) for k in label_of(summary)], dtype=np.int64)

    c = coarse.sort_values(["i", "j"], kind="stable")
    grid_codes = np.full((spec.n_lam, spec.n_A), quadtree.UNKNOWN, dtype=np.int64)
    grid_codes[c["i"].to_numpy(), c["j"].to_numpy()] = codes(c)
    if (grid_codes == quadtree.UNKNOWN).any():
        raise ValueError(
            f"map {spec.name}: the uniform map has {len(c)} points, not the {spec.n_lam} x {spec.n_A} of its grid"
        )
    parts = [c.assign(I=c["i"] * f, J=c["j"] * f, level=0).drop(columns=["i", "j"])]
    rounds: list[dict] = []
    progress = Progress(f"refined map {spec.name}", 0)

    def label(nodes, lev):
        progress.total += len(nodes)
        s = node_summaries(spec, levels, nodes, progress)
        parts.append(s.assign(level=lev))
        return codes(s)

    def on_level(lev, rnd, n):
        rounds.append({"level": lev, "round": rnd, "nodes": int(n)})
        log.info("refined map %s: level %d round %d: %d nodes", spec.name, lev, rnd, n)

    t0 = time.perf_counter()
    quadtree.refine(grid_codes, levels, label, on_level, crowd=CROWD)
    seconds = time.perf_counter() - t0
    out = pd.concat(parts, ignore_index=True)
    first = ["I", "J", "level", "lam", "A"]
    out = out[first + [k for k in out.columns if k not in first]].sort_values(["I", "J"], kind="stable")
    shape = effective_shape(spec, levels)
    record = {
        "map": spec.name,
        "levels": levels,
        "grid": [spec.n_lam, spec.n_A],
        "effective": list(shape),
        "nodes_uniform": int(spec.n_lam * spec.n_A),
        "nodes_refined": int(len(out) - spec.n_lam * spec.n_A),
        "nodes_brute_force": int(shape[0] * shape[1]),
        "rounds": rounds,
    }
    log.info(
        "refined map %s: %d nodes computed beyond the uniform %d (brute force: %d) in %.0f s",
        spec.name,
        record["nodes_refined"],
        record["nodes_uniform"],
        record["nodes_brute_force"],
        seconds,
    )
    return out.reset_index(drop=True), record


def fine_labels(refined: pd.DataFrame, shape: tuple[int, int], levels: int) -> np.ndarray:
    """The refinement label (:func:`label_of`) of every node of the fine grid of the uniform ``shape`` (n_λ, n_A)
    refined ``levels`` times (an object array of :func:`~sloshrom.numerics.quadtree.fine_shape`): a computed node's
    own (the rows of ``refined``, :func:`refine_map`), any other the label of the uniform cell around it
    (:func:`~sloshrom.numerics.quadtree.fill`)."""
    keys = label_of(refined).to_numpy()
    names, inverse = np.unique(keys, return_inverse=True)
    code = np.full(quadtree.fine_shape(tuple(shape), levels), quadtree.UNKNOWN, dtype=np.int64)
    code[refined["I"].to_numpy(), refined["J"].to_numpy()] = inverse
    return names[quadtree.fill(code, levels)]


def fine_image(labels: np.ndarray, column: str) -> np.ndarray:
    """One of :data:`LABEL_COLUMNS` of :func:`fine_labels`' labels (``agree`` as bool)."""
    k = LABEL_COLUMNS.index(column)
    parts = np.vectorize(lambda s: s.split("|")[k], otypes=[object])(labels)
    return parts == "agree" if column == "agree" else parts


def brute_force_window(spec: MapSpec, levels: int, origin: tuple[int, int], size: tuple[int, int]) -> pd.DataFrame:
    """Every node of the fine grid's window ``size`` (nodes per axis) at ``origin`` (fine indices), computed as the
    refined map computes a node (:func:`node_summaries`, the same seeds): the brute-force reference."""
    I, J = np.meshgrid(
        np.arange(origin[0], origin[0] + size[0]), np.arange(origin[1], origin[1] + size[1]), indexing="ij"
    )
    nodes = np.stack([I.ravel(), J.ravel()], 1)
    return node_summaries(spec, levels, nodes, Progress(f"brute force window of {spec.name}", len(nodes)))


def window_check(spec: MapSpec, levels: int, refined: pd.DataFrame, size: tuple[int, int]) -> dict:
    """The refined map against brute force on the ``size`` window of the fine grid with the most label changes
    (:func:`~sloshrom.numerics.quadtree.busiest_window`): the share of its nodes whose labels are equal, apart at the
    nodes the refinement computed (the same computation: equal unless the integrator's lanes interfere) and at those
    it filled (the refinement's assumption)."""
    labels = fine_labels(refined, (spec.n_lam, spec.n_A), levels)
    origin = quadtree.busiest_window(labels, size)
    brute = brute_force_window(spec, levels, origin, size)
    lams, As = fine_axes(spec, levels)
    mine = labels[brute["I"].to_numpy(), brute["J"].to_numpy()]
    equal = mine == label_of(brute).to_numpy()
    computed = set(zip(refined["I"], refined["J"]))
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
        "label_changes_in_window": int(
            (
                labels[origin[0] : origin[0] + size[0], origin[1] : origin[1] + size[1]][1:]
                != labels[origin[0] : origin[0] + size[0], origin[1] : origin[1] + size[1]][:-1]
            ).sum()
        ),
    }


def refine_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, dict]:
    """The refined map (:func:`refine_map`) of map ``prm["name"]`` from its uniform map (``inputs[0]``: points.csv of
    rule regime_map_merge), at ``regimes: refine: levels: <map>`` levels: the computed nodes and the work's record."""
    spec = map_spec_from_config(prm["name"], prm["map"], prm["regimes"])
    return refine_map(spec, pd.read_csv(inputs[0]), refine_levels(prm["map"]))
