"""The regime sweep: the full model (5) over the (σ, β) plane at fixed λ and A, against (45) and the SIM's folds.

No figure of the paper varies the detuning σ and the coupling β of (6) for the full model: the regime maps
(:mod:`sloshrom.studies.regime_maps`) vary (λ, A) at the paper's sets. Section 3.2.2 predicts SMR from the slow
invariant manifold (31) alone: its folds exist for λ < 1/√3 (32) and SMR needs A > A_crit,SMR(λ, k) (45), neither
of which involves σ or β (they enter only at higher order in ε). So at fixed (λ, A) the analysis predicts SMR
possible over the whole (σ, β) plane or nowhere; the sweep shows where the full model has it.

At each grid point (σ_i, β_j) the point's trajectories are those of a regime-map point (the same initial states,
horizon, classifier and attraction balls, :func:`~sloshrom.studies.regime_maps.point_table`), with the
parameters of (6) of config section ``sweep`` (``parameter_set``'s ε and k, its λ and A) and σ, β from the grid.
The points are split into tiles of σ columns (column i belongs to tile i mod n_tiles), each an independent job
of one core: on a cluster, ``sweep: tiles`` jobs at once. Before any tile starts, the job ``sweep_estimate``
logs the time the whole sweep should take (:func:`sweep_estimate`), from the per-point cost of the regime maps
(:data:`~sloshrom.studies.regime_maps.SECONDS_PER_POINT`, 8 ms): a sweep point costs as much, measured 7.3 ms
(20 x 20 points of this sweep at config.yaml's horizon, one tile, 2.9 s of integration on one core).
"""

from __future__ import annotations

import json
import logging
import math
import os
import resource
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..model.params import Params, require
from .regime_cases import SWEEP_SIZES
from .regime_maps import (
    LAMBDA_SMR_MAX,
    Ensemble,
    SECONDS_PER_POINT,
    Progress,
    ensemble_settings,
    point_table,
    read_tiles,
    summarize_points,
    tile_cost,
)

__all__ = [
    "SIZES",
    "SweepSpec",
    "sweep_size",
    "sweep_spec_from_config",
    "measure_job",
    "measured_record",
    "sweep_grid",
    "sweep_columns",
    "sweep_estimate",
    "duration_text",
    "describe_estimate",
    "compute_sweep_tile",
    "sweep_points",
    "sweep_scores",
    "estimate_job",
    "tile_job",
    "merge_job",
]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SweepSpec(Ensemble):
    """The sweep: ``base`` (ε, k, λ, A of (6); its σ, β replaced at each point), the (σ, β) grid, and the
    trajectories' settings of a regime map (:class:`~sloshrom.studies.regime_maps.Ensemble`)."""

    name: str
    base: Params
    sigma_min: float
    sigma_max: float
    n_sigma: int
    beta_min: float
    beta_max: float
    n_beta: int

    def __post_init__(self):
        require(
            self.sigma_min < self.sigma_max and 1.0 + self.base.eps * self.sigma_min > 0.0,
            "sigma_min, sigma_max",
            (self.sigma_min, self.sigma_max),
            f"sigma_min < sigma_max and 1 + eps*sigma_min > 0 (eps = {self.base.eps})",
            "regime sweep grid (eq. 6: Omega = omega_1/sqrt(1 + eps*sigma))",
        )
        require(
            0.0 <= self.beta_min < self.beta_max,
            "beta_min, beta_max",
            (self.beta_min, self.beta_max),
            "0 <= beta_min < beta_max",
            "regime sweep grid (eq. 6: eps*beta = (omega_2/omega_1)^2 (1 + eps*sigma) >= 0)",
        )
        require(
            self.n_sigma >= 2 and self.n_beta >= 2,
            "n_sigma, n_beta",
            (self.n_sigma, self.n_beta),
            ">= 2 each",
            "regime sweep grid",
        )


#: the grids of config section ``sweep: sizes`` (:data:`sloshrom.studies.regime_cases.SWEEP_SIZES`)
SIZES = SWEEP_SIZES


def sweep_size(section: dict, size: str) -> dict:
    """Config section ``sweep`` at grid ``size`` of :data:`SIZES`: the plane's keys with that grid's ``n_sigma``,
    ``n_beta`` and ``tiles`` (``sweep: sizes: <size>``), without ``sizes``."""
    require(size in SIZES, "size", size, f"one of {', '.join(SIZES)}", "regime sweep (config sweep: sizes)")
    return {**{k: v for k, v in section.items() if k != "sizes"}, **section["sizes"][size]}


def sweep_spec_from_config(section: dict, common: dict) -> SweepSpec:
    """A :class:`SweepSpec` from config.yaml: ``section`` = ``sweep:`` as resolved (ε and k filled in from its
    ``parameter_set``) at one grid (:func:`sweep_size`), ``common`` = ``regimes:`` (the trajectories' settings every
    map shares)."""
    base = Params.from_mapping(section, sigma=section["sigma_min"], beta=section["beta_min"])
    return SweepSpec(
        name="sweep",
        base=base,
        **{k: section[k] for k in ("sigma_min", "sigma_max", "n_sigma", "beta_min", "beta_max", "n_beta")},
        **ensemble_settings(common),
    )


def sweep_grid(spec: SweepSpec) -> tuple[np.ndarray, np.ndarray]:
    """The σ and β values of the sweep (inclusive linear grids)."""
    sigmas = np.linspace(spec.sigma_min, spec.sigma_max, spec.n_sigma)
    return sigmas, np.linspace(spec.beta_min, spec.beta_max, spec.n_beta)


def sweep_columns(spec: SweepSpec, tile: int, n_tiles: int) -> np.ndarray:
    """σ-column indices of ``tile`` (0-based) of ``n_tiles``: i ≡ tile (mod n_tiles), as the regime maps' λ columns."""
    require(isinstance(n_tiles, int) and n_tiles >= 1, "n_tiles", n_tiles, "an integer >= 1", "regime sweep tiling")
    require(
        isinstance(tile, int) and 0 <= tile < n_tiles, "tile", tile, f"0 <= tile < {n_tiles}", "regime sweep tiling"
    )
    return np.arange(tile, spec.n_sigma, n_tiles)


def sweep_estimate(spec: SweepSpec, n_tiles: int, cores: int = 2, seconds_per_point: float = SECONDS_PER_POINT) -> dict:
    """What the sweep will cost, before it starts: its points, the one-core time at ``seconds_per_point``
    (:func:`~sloshrom.studies.regime_maps.tile_cost`, with its upper bound if every trajectory runs the whole
    horizon), and the wall time on ``cores`` cores and on ``n_tiles`` cores, one tile each, the largest tile
    deciding (its σ columns: ⌈n_sigma/n_tiles⌉)."""
    require(isinstance(cores, int) and cores >= 1, "cores", cores, "an integer >= 1", "regime sweep estimate")
    points = spec.n_sigma * spec.n_beta
    cost = tile_cost(spec, points, seconds_per_point)
    largest_tile = math.ceil(spec.n_sigma / min(n_tiles, spec.n_sigma)) * spec.n_beta
    return {
        "points": points,
        "tiles": n_tiles,
        "seconds_per_point": seconds_per_point,
        "one_core_seconds": cost.seconds,
        "one_core_seconds_max": cost.seconds_max,
        "cores": cores,
        "wall_seconds_on_cores": cost.seconds / min(cores, n_tiles),
        "wall_seconds_one_core_per_tile": largest_tile * seconds_per_point,
        "table_gib": cost.gib,
    }


def duration_text(seconds: float) -> str:
    """``seconds`` in hours (one decimal) from an hour up, else in minutes: how the estimate states a time."""
    return f"{seconds / 3600:.1f} h" if seconds >= 3600 else f"{seconds / 60:.1f} min"


def describe_estimate(e: dict) -> str:
    """One line of :func:`sweep_estimate`'s numbers, in hours and minutes (:func:`duration_text`)."""
    hm = duration_text
    # on as many cores as tiles the second figure would repeat the first
    per_tile = (
        f", {hm(e['wall_seconds_one_core_per_tile'])} on {e['tiles']} cores (one tile each)"
        if e["tiles"] != e["cores"]
        else " (one tile each)"
    )
    return (
        f"sweep: {e['points']} points in {e['tiles']} tiles, about {hm(e['one_core_seconds'])} on one core "
        f"({e['seconds_per_point'] * 1e3:.0f} ms per point, measured), {hm(e['wall_seconds_on_cores'])} on "
        f"{e['cores']} cores{per_tile}; "
        f"at most {hm(e['one_core_seconds_max'])} on one core if every trajectory runs the whole horizon"
    )


def compute_sweep_tile(spec: SweepSpec, tile: int = 0, n_tiles: int = 1) -> pd.DataFrame:
    """Every trajectory of the σ columns of ``tile``: the table of
    :func:`~sloshrom.studies.regime_maps.point_table` (i indexes σ, j indexes β; its lam, A are the sweep's) with
    the columns sigma and beta. One ensemble call per σ column, a progress line after each."""
    sigmas, betas = sweep_grid(spec)
    cols = sweep_columns(spec, tile, n_tiles)
    label = f"sweep tile {tile + 1}/{n_tiles}"
    cost = tile_cost(spec, len(cols) * len(betas))
    log.info("%s: %s", label, cost.describe())
    cost.refuse_if_too_large(label)
    progress = Progress(label, len(cols) * len(betas))
    parts = []
    for i in cols:
        points = [(int(i), j, spec.base.replace(sigma=float(sigmas[i]), beta=float(b))) for j, b in enumerate(betas)]
        df = point_table(spec, points)
        df.insert(2, "sigma", sigmas[df["i"].to_numpy()])
        df.insert(3, "beta", betas[df["j"].to_numpy()])
        parts.append(df)
        progress.advance(len(points))
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


def sweep_points(traj: pd.DataFrame, spec: SweepSpec) -> pd.DataFrame:
    """One row per (σ, β) point (:func:`~sloshrom.studies.regime_maps.summarize_points`), with its sigma, beta and
    ``sim_folds`` (λ < 1/√3, (32)); ``smr_possible`` is the prediction of (45) (A > A_crit,SMR), the same at every
    point of the plane."""
    pts = summarize_points(traj, spec.state_tol)
    sigmas, betas = sweep_grid(spec)
    pts.insert(2, "sigma", sigmas[pts["i"].to_numpy()])
    pts.insert(3, "beta", betas[pts["j"].to_numpy()])
    pts["sim_folds"] = spec.base.lam < LAMBDA_SMR_MAX
    return pts


def sweep_scores(pts: pd.DataFrame) -> dict:
    """The sweep against section 3.2.2: the points where SMR was found, where (45) predicts it possible, and the
    shares of the plane each way (count, of, share), with the found classes counted."""

    def share(mask, among=None):
        among = np.ones(len(pts), dtype=bool) if among is None else np.asarray(among, dtype=bool)
        n, k = int(among.sum()), int((np.asarray(mask, dtype=bool) & among).sum())
        return {"score": k / n if n else math.nan, "count": k, "of": n}

    return {
        "smr_found": share(pts["smr_found"]),
        "smr_possible_45": share(pts["smr_possible"] & pts["sim_folds"]),
        "smr_found_where_possible": share(pts["smr_found"], pts["smr_possible"] & pts["sim_folds"]),
        "smr_found_where_impossible": share(pts["smr_found"], ~(pts["smr_possible"] & pts["sim_folds"])),
        "agreement": share(pts["agree"]),
        "found_counts": {k: int(v) for k, v in pts["found"].value_counts().sort_index().items()},
    }


def measure_job(run, *args) -> tuple[object, dict]:
    """``run(*args)`` and what it took, measured by this process: wall and CPU seconds
    (``time.perf_counter``, ``time.process_time``), its start and end (Unix time, for the span of many jobs), its
    peak resident memory (``getrusage``, MB) and the CPUs it was allowed to run on (``sched_getaffinity``)."""
    t0, c0, start = time.perf_counter(), time.process_time(), time.time()
    out = run(*args)
    rec = {
        "wall_seconds": time.perf_counter() - t0,
        "cpu_seconds": time.process_time() - c0,
        "start": start,
        "end": time.time(),
        "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "cpus_allowed": len(os.sched_getaffinity(0)),
    }
    return out, rec


def measured_record(estimate: dict, scores: dict, tiles: list[dict]) -> dict:
    """What the sweep took, from the records its tile jobs measured (:func:`measure_job`): the sum of their wall
    and CPU times (the core time the sweep used: one core per tile), the span from the first start to the last
    end (the wall time the sweep took with its tiles run side by side), the largest peak memory of a tile and the
    CPUs a tile could use; beside them the size (points, tiles, trajectories) and the estimate made before it
    started. Only the values under ``measured`` change from one build to the next."""
    return {
        "points": estimate["points"],
        "tiles": estimate["tiles"],
        "trajectories": scores["trajectories"],
        "estimate_one_core_seconds": estimate["one_core_seconds"],
        "seconds_per_point_estimate": estimate["seconds_per_point"],
        "measured": {
            "tile_wall_seconds_sum": sum(t["wall_seconds"] for t in tiles),
            "tile_cpu_seconds_sum": sum(t["cpu_seconds"] for t in tiles),
            "tile_wall_seconds_max": max(t["wall_seconds"] for t in tiles),
            "span_seconds": max(t["end"] for t in tiles) - min(t["start"] for t in tiles),
            "tile_max_rss_mb": max(t["max_rss_mb"] for t in tiles),
            "cpus_allowed_per_tile": max(t["cpus_allowed"] for t in tiles),
            "seconds_per_point": sum(t["wall_seconds"] for t in tiles) / estimate["points"],
        },
    }


def _section(prm: dict) -> dict:
    return {**prm["sweep"], **prm["size"]}


def _spec(prm: dict) -> SweepSpec:
    return sweep_spec_from_config(_section(prm), prm["regimes"])


def estimate_job(prm: dict, inputs: list[str]) -> dict:
    """The estimate of the whole sweep at its grid (:func:`sweep_estimate`), logged (one line) before any tile
    starts."""
    e = sweep_estimate(_spec(prm), prm["size"]["tiles"], prm["sweep"]["estimate_cores"])
    log.info("%s", describe_estimate(e))
    return e


def tile_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, dict]:
    """Trajectories of tile ``prm["tile"]`` of the grid's ``tiles`` (:func:`compute_sweep_tile`), and what the job
    took (:func:`measure_job`)."""
    df, rec = measure_job(compute_sweep_tile, _spec(prm), prm["tile"], prm["size"]["tiles"])
    return df, {"tile": prm["tile"], "points": int(df[["i", "j"]].drop_duplicates().shape[0]), **rec}


def merge_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, dict, dict]:
    """The tiles ``inputs`` (the estimate, the tiles' CSVs, their measured records) merged: the points
    (:func:`sweep_points`), the scores (:func:`sweep_scores`) with the trajectory count and the trajectory-periods
    integrated, and what the sweep took (:func:`measured_record`)."""
    spec = _spec(prm)
    estimate = json.loads(open(next(f for f in inputs if f.endswith("estimate.json"))).read())
    traj = read_tiles([f for f in inputs if f.endswith(".csv")])
    pts = sweep_points(traj, spec)
    scores = sweep_scores(pts)
    scores["trajectories"] = int(len(traj))
    scores["trajectory_periods"] = int(traj["periods_run"].sum())
    tiles = [json.loads(open(f).read()) for f in inputs if "/measured/" in f]
    return pts, scores, measured_record(estimate, scores, tiles)
