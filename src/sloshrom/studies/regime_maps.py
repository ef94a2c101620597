"""Regime maps: the full model (5) integrated over a (λ, A) plane, against the analysis of section 3.

At every grid point the full model is started from several initial states — the tank at rest,
``n_random`` seeded random states, one state on each fixed point of the averaged system (11),
stable or not (mapped to (5) by (9) and (7), see :func:`~sloshrom.full.simulation.state_from_amplitudes`),
and one near each *stable* periodic orbit of (5) found by Newton from those fixed points
(:mod:`sloshrom.full.periodic_orbits`) — so that every periodic response the analysis predicts is
tried directly, whether or not its basin contains the rest state — and each trajectory is
classified by :mod:`sloshrom.full.regimes`.

What the analysis predicts at a point (:func:`analytic_prediction`):

* the number of stable fixed points of (11) (eqs. (12)–(14), stability from (22)): ``"1P"`` or
  ``"2P"`` (one or two coexisting stable periodic responses), ``"M"`` when none is stable (a
  modulated response: weak quasi-periodic after a Hopf bifurcation, or SMR);
* ``"+M"`` added when some fixed point has lost stability to an oscillatory mode only (every
  eigenvalue of (22) with positive real part is complex: an unstable focus past a Hopf point,
  3.2.1), around which the analysis expects the limit cycle of a weakly quasi-periodic response
  — a Hopf point on the saddle branch (a real positive eigenvalue as well) gives a saddle cycle
  and predicts nothing observable;
* whether SMR is possible: λ < 1/√3 and A > A_crit,SMR(λ, k) (45).

What the simulation finds at a point (:func:`summarize_points`): the number of distinct periodic
responses (terminal stroboscopic amplitudes φ₂ closer than ``state_tol`` are one response) and
whether any modulated response (weak-qp, smr, irregular) was reached; written ``"1P"``, ``"2P"``,
``"M"``, or ``"1P+M"``, ``"2P+M"`` for coexistence of periodic and modulated responses; ``"E"`` when
every trajectory escaped to infinity (softening k < 0; escaped runs are counted apart, never as a
modulated response).

Agreement scores (:func:`agreement_scores`):

* ``agreement``: share of points where the found class equals the predicted class (e.g. three
  fixed points with two stable ⇔ two coexisting periodic responses found and nothing else);
* ``agreement_floquet``: the same against the class predicted by the periodic orbits of the full
  model itself and their Floquet multipliers (:func:`~sloshrom.full.periodic_orbits.floquet_prediction`),
  which separates what the averaging (11) gets wrong from what any local analysis misses
  (coexisting modulated responses, subcritical Hopf points);
* ``periodic_existence``: share where "a periodic response is found" ⇔ "(11) has a stable fixed point";
* ``bistability_found``: among points with two stable fixed points, share where two periodic
  responses were found;
* ``smr_necessary``: among points where SMR was found, share with A > A_crit,SMR (the claim
  "A > A_crit,SMR is needed for SMR");
* ``smr_found_where_possible``: among points with A > A_crit,SMR, share where SMR was found.

Grid points are split into tiles of λ columns (column i belongs to tile i mod n_tiles) so that a
workflow can compute the tiles as independent jobs (:func:`compute_tile`) and merge them. Each block of at most
:data:`POINTS_PER_CALL` points of a λ column is one call of the ensemble integrator
(:func:`~sloshrom.full.regimes.regime_statistics_many`), with the attraction balls of the stable orbits of each
point (a run that enters one is on that orbit and stops), and a progress line (:class:`Progress`) follows every
block, at most every few seconds. Before it starts, a tile logs its estimated time and memory (:func:`tile_cost`)
and refuses to start if its table cannot fit in the machine's memory.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..averaged.hopf import hopf_locus
from ..model.params import ParameterError, Params, require
from ..averaged.fixed_points import fixed_points
from ..full.periodic_orbits import attraction_ball, floquet_prediction, orbits_from_averaged
from ..full.regimes import KnownOrbits, RegimeHorizon, RegimeThresholds, regime_statistics_many
from ..averaged.saddle_node import sn_locus
from ..full.simulation import SolverOptions, state_from_amplitudes
from ..averaged.slow_invariant_manifold import a_smr_critical

__all__ = [
    "Ensemble",
    "MapSpec",
    "map_spec_from_config",
    "ensemble_settings",
    "grid",
    "tile_columns",
    "initial_conditions",
    "analytic_prediction",
    "Progress",
    "POINTS_PER_CALL",
    "TileCost",
    "tile_cost",
    "available_gib",
    "compute_tile",
    "point_table",
    "summarize_points",
    "read_tiles",
    "agreement_scores",
    "analytic_boundaries",
    "LAMBDA_SMR_MAX",
    "tile_job",
    "merge_job",
    "boundaries_job",
    "full_model_job",
    "figure_cases_job",
]

log = logging.getLogger(__name__)

#: λ above which the SIM (31) has no folds (32), hence no SMR by section 3.2.2: 1/√3.
LAMBDA_SMR_MAX = 1.0 / math.sqrt(3.0)

MODULATED = ("weak-qp", "smr", "irregular")

#: Relative perturbation of a state started near a stable periodic orbit of (5).
ORBIT_KICK = 1e-3


@dataclass(frozen=True, kw_only=True)
class Ensemble:
    """The trajectories at a grid point (:func:`initial_conditions`, :func:`point_table`): ``n_random`` random
    initial states in the half-widths ``ic_box`` of (u0, v0, du0, dv0), those of grid point (i, j) from
    ``numpy.random.default_rng([seed, i, j])`` (so they do not depend on the tiling), the fixed points of (11) and
    the orbits found from them (``fixed_point_ics``), the attraction balls, the state tolerance, the horizon, the
    solver and the classifier's thresholds. Shared by the regime maps (:class:`MapSpec`) and the sweep
    (:class:`~sloshrom.studies.regime_sweep.SweepSpec`); keyword-only, after each one's own fields."""

    n_random: int = 2
    seed: int = 0
    ic_box: tuple = (1.0, 1.0, 1.0, 1.0)
    fixed_point_ics: bool = True
    attraction_balls: bool = True
    state_tol: float = 0.05
    horizon: RegimeHorizon = field(default_factory=RegimeHorizon)
    options: SolverOptions = field(default_factory=SolverOptions)
    thresholds: RegimeThresholds = field(default_factory=RegimeThresholds)


@dataclass(frozen=True)
class MapSpec(Ensemble):
    """One regime map: the fixed parameters, the (λ, A) grid, and its trajectories' settings (:class:`Ensemble`).

    ``base`` holds ε, σ, β, k (its λ, A are replaced at each grid point).
    """

    name: str
    base: Params
    lam_min: float
    lam_max: float
    n_lam: int
    A_min: float
    A_max: float
    n_A: int

    def __post_init__(self):
        require(
            0.0 <= self.lam_min < self.lam_max,
            "lam_min, lam_max",
            (self.lam_min, self.lam_max),
            "0 <= lam_min < lam_max",
            "regime map grid (lambda >= 0, eq. 6)",
        )
        require(
            0.0 <= self.A_min < self.A_max,
            "A_min, A_max",
            (self.A_min, self.A_max),
            "0 <= A_min < A_max",
            "regime map grid (A >= 0, eq. 6)",
        )
        require(self.n_lam >= 2 and self.n_A >= 2, "n_lam, n_A", (self.n_lam, self.n_A), ">= 2 each", "regime map grid")
        require(self.n_random >= 0, "n_random", self.n_random, ">= 0", "regime map initial states")
        require(
            len(self.ic_box) == 4 and all(b >= 0 for b in self.ic_box),
            "ic_box",
            self.ic_box,
            "four half-widths >= 0 for (u0, v0, du0, dv0)",
            "regime map initial states",
        )


def map_spec_from_config(name: str, section: dict, common: dict) -> MapSpec:
    """A :class:`MapSpec` from config.yaml: ``section`` = ``regimes: maps: <name>``, ``common`` =
    ``regimes:`` (horizon, solver, thresholds, initial states shared by all maps)."""
    base = Params.from_mapping(section, lam=section["lam_min"], A=section["A_min"])
    return MapSpec(
        name=name,
        base=base,
        lam_min=section["lam_min"],
        lam_max=section["lam_max"],
        n_lam=section["n_lam"],
        A_min=section["A_min"],
        A_max=section["A_max"],
        n_A=section["n_A"],
        **ensemble_settings(common),
    )


def ensemble_settings(common: dict) -> dict:
    """The settings of the trajectories at a grid point, from config ``regimes:`` (shared by every map and by the
    sweep, :mod:`sloshrom.studies.regime_sweep`): the initial states (:func:`initial_conditions`), the state
    tolerance, the attraction balls, the horizon, the RK4 steps per period of (5) and the classifier thresholds."""
    return {
        "n_random": common["initial_states"]["n_random"],
        "seed": common["initial_states"]["seed"],
        "ic_box": tuple(common["initial_states"]["box"]),
        "fixed_point_ics": common["initial_states"]["fixed_points"],
        "attraction_balls": common.get("attraction_balls", True),
        "state_tol": common["state_tol"],
        "horizon": RegimeHorizon.from_mapping(common["horizon"]),
        "options": SolverOptions(steps_per_period=common["steps_per_period"], samples_per_period=1),
        "thresholds": RegimeThresholds.from_mapping(common["thresholds"]),
    }


def grid(spec: MapSpec) -> tuple[np.ndarray, np.ndarray]:
    """The λ and A values of the map (inclusive linear grids)."""
    return np.linspace(spec.lam_min, spec.lam_max, spec.n_lam), np.linspace(spec.A_min, spec.A_max, spec.n_A)


def tile_columns(spec: MapSpec, tile: int, n_tiles: int) -> np.ndarray:
    """λ-column indices of ``tile`` (0-based) out of ``n_tiles``: i ≡ tile (mod n_tiles), which
    spreads the expensive (modulated) region over all tiles."""
    require(isinstance(n_tiles, int) and n_tiles >= 1, "n_tiles", n_tiles, "an integer >= 1", "regime map tiling")
    require(isinstance(tile, int) and 0 <= tile < n_tiles, "tile", tile, f"0 <= tile < {n_tiles}", "regime map tiling")
    return np.arange(tile, spec.n_lam, n_tiles)


def initial_conditions(
    spec: MapSpec, p: Params, i: int, j: int, fps=None, orbits=None, seed_key: tuple | None = None
) -> list[tuple[str, np.ndarray]]:
    """(kind, y0) of the trajectories at grid point (i, j): ``"rest"``, ``"random"`` ×
    ``n_random`` (seeded by (seed, i, j), or (seed, *seed_key) where given: the refined maps' nodes between the
    grid's, :mod:`sloshrom.studies.refined_maps`), ``"fp<n>"`` on the n-th fixed point of (11) (sorted by N),
    and ``"orbit<n>"`` near the periodic orbit of (5) that Newton found from it, if that orbit is
    stable (``orbits``: the list of :func:`~sloshrom.full.periodic_orbits.orbits_from_averaged`,
    computed if not given)."""
    out = [("rest", np.zeros(4))]
    rng = np.random.default_rng([spec.seed, *((i, j) if seed_key is None else seed_key)])
    box = np.asarray(spec.ic_box, dtype=float)
    for _ in range(spec.n_random):
        out.append(("random", rng.uniform(-box, box)))
    if spec.fixed_point_ics:
        fps = fixed_points(p) if fps is None else fps
        for n, f in enumerate(fps):
            out.append((f"fp{n}", state_from_amplitudes(p, f.phi1, f.phi2)))
        orbits = orbits_from_averaged(p, spec.options, fps) if orbits is None else orbits
        for n, o in orbits:
            if o is not None and o.stable:
                # a relative kick of ORBIT_KICK, so that the run tests attraction, not just the fixed point
                kick = ORBIT_KICK * (1.0 + np.max(np.abs(o.y))) * rng.standard_normal(4)
                out.append((f"orbit{n}", o.y + kick))
    return out


def _oscillatory_unstable(ev: np.ndarray) -> bool:
    """Unstable, and only through complex eigenvalues (an unstable focus past a Hopf point)."""
    unstable = ev[ev.real > 0.0]
    return bool(unstable.size and np.all(np.abs(unstable.imag) > 1e-12))


def analytic_prediction(p: Params, fps=None) -> dict:
    """What section 3 predicts at p: fixed points of (11) and their stability, the class
    ``"1P"``/``"2P"``/``"M"`` (``"+M"`` for an unstable focus, see module docstring), and
    A_crit,SMR (45) (NaN where λ ≥ 1/√3 or k ≤ 0: section 3.2.2 admits no SMR there)."""
    fps = fixed_points(p) if fps is None else fps
    n_stable = sum(f.stable for f in fps)
    oscillatory = sum(_oscillatory_unstable(f.eigenvalues) for f in fps)
    a_smr = a_smr_critical(p) if (p.k > 0 and p.lam < LAMBDA_SMR_MAX) else math.nan
    predicted = "M" if n_stable == 0 else f"{n_stable}P" + ("+M" if oscillatory else "")
    return {
        "n_fixed": len(fps),
        "n_stable": n_stable,
        "n_oscillatory_unstable": oscillatory,
        "predicted": predicted,
        "a_smr": a_smr,
        "smr_possible": bool(np.isfinite(a_smr) and p.A > a_smr),
    }


#: grid points per call of the ensemble integrator (a λ column is split into blocks of at most this many): the
#: canonical maps' columns (100 points, 0.5-0.8 s each on one core) are one block, as before
POINTS_PER_CALL = 100

#: measured cost of a map point on one core (the canonical build, 8 tiles of each 100 x 100 map: fig8_set 4.8 ms,
#: smr_set 8.0 ms per point, setup of the point's fixed points and orbits included), and of one trajectory-period
#: of the ensemble integrator at 128 steps per period (2.5-5.3 us; 5.3 us taken): for estimates, not decisions
SECONDS_PER_POINT = 8.0e-3
SECONDS_PER_TRAJECTORY_PERIOD = 5.3e-6
#: bytes per trajectory of a tile's table (about 60 float64 columns), and the factor for the copies pandas makes
#: while it concatenates and writes it
BYTES_PER_TRAJECTORY = 60 * 8
TABLE_COPIES = 3


@dataclass(frozen=True)
class TileCost:
    """What a tile will cost, estimated before it starts (:func:`tile_cost`): its points and trajectories (at most
    one per initial state: rest, the random states, three fixed points and three orbits), the time on one core
    (``seconds``: as the canonical maps measured per point; ``seconds_max``: every trajectory running the whole
    horizon) and the memory of its table (``gib``), against the machine's (``available_gib``)."""

    points: int
    trajectories: int
    seconds: float
    seconds_max: float
    gib: float
    available_gib: float
    seconds_per_point: float = SECONDS_PER_POINT

    def describe(self) -> str:
        return (
            f"{self.points} points, at most {self.trajectories} trajectories: about {self.seconds:.0f} s on one core "
            f"(measured {self.seconds_per_point * 1e3:.1f} ms per point), at most {self.seconds_max:.0f} s; "
            f"table about {self.gib:.2f} GiB of {self.available_gib:.1f} GiB"
        )

    def refuse_if_too_large(self, label: str) -> None:
        """Refuse (ParameterError, one line naming the GiB) a tile whose table cannot fit in the machine's memory."""
        if self.gib > self.available_gib:
            raise ParameterError(
                f"{label}: {self.points} points need about {self.gib:.1f} GiB for the tile's table, more than the "
                f"{self.available_gib:.1f} GiB of this machine: use fewer points (regimes: maps: n_lam, n_A) or "
                "more tiles (regimes: tiles)"
            )


def available_gib() -> float:
    """The machine's physical memory in GiB (os.sysconf), or infinity where it cannot be read."""
    import os

    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE") / 2**30
    except (ValueError, OSError, AttributeError):
        return math.inf


def tile_cost(spec: MapSpec, points: int, seconds_per_point: float = SECONDS_PER_POINT) -> TileCost:
    """The estimated cost of ``points`` grid points of map ``spec`` (:class:`TileCost`; a
    :class:`~sloshrom.studies.regime_sweep.SweepSpec` too: its initial states and horizon), from the measured costs
    ``seconds_per_point`` (default :data:`SECONDS_PER_POINT`), :data:`SECONDS_PER_TRAJECTORY_PERIOD` and
    :data:`BYTES_PER_TRAJECTORY`."""
    per_point = 1 + spec.n_random + (6 if spec.fixed_point_ics else 0)
    h = spec.horizon
    periods = (h.transient + h.window) * (1 + h.extensions)  # each extension reruns transient + window
    trajectories = points * per_point
    return TileCost(
        points=points,
        trajectories=trajectories,
        seconds=points * seconds_per_point,
        seconds_max=trajectories * periods * SECONDS_PER_TRAJECTORY_PERIOD,
        gib=trajectories * BYTES_PER_TRAJECTORY * TABLE_COPIES / 2**30,
        available_gib=available_gib(),
        seconds_per_point=seconds_per_point,
    )


class Progress:
    """Progress of a long regime job, as lines ``<label>: <done>/<total> points (p %), <t> s elapsed, ETA <s> s``
    on this module's logger (in a workflow job: stderr, which the regime rules show on the console and write
    to the log), at most every ``every`` seconds and at the end."""

    def __init__(self, label: str, total: int, every: float = 5.0):
        self.label, self.total, self.every = label, int(total), float(every)
        self.done = 0
        self.t0 = self.last = time.perf_counter()

    def advance(self, n: int) -> None:
        self.done += int(n)
        now = time.perf_counter()
        if now - self.last >= self.every or self.done >= self.total:
            elapsed = now - self.t0
            eta = elapsed * (self.total - self.done) / self.done if self.done else math.nan
            log.info(
                "%s: %d/%d points (%.0f %%), %.0f s elapsed, ETA %.0f s",
                self.label,
                self.done,
                self.total,
                100.0 * self.done / max(self.total, 1),
                elapsed,
                eta,
            )
            self.last = now


def compute_tile(
    spec: MapSpec, tile: int = 0, n_tiles: int = 1, progress: Progress | None = None, ball_mode: int = 1
) -> pd.DataFrame:
    """Every trajectory of the λ columns of ``tile``: one row per (grid point, initial state).

    Columns: i, j, lam, A, ic (index at the point), kind, u0, v0, du0, dv0, the prediction of
    :func:`analytic_prediction`, the table of :func:`~sloshrom.full.regimes.regime_statistics_many`,
    and the terminal stroboscopic amplitude φ₂ = ẇ + iw (τ = 2πn, eq. 9) as phi2_re, phi2_im with
    the index (fp_match) and distance (fp_dist) of the nearest fixed point of (11); for a trajectory whose
    final state is not finite (it escaped) these are NaN and fp_match is -1.

    With ``spec.attraction_balls`` a trajectory stops once it enters the attraction ball
    (:func:`~sloshrom.full.periodic_orbits.attraction_ball`) of a Floquet-stable orbit of its point
    (``on_orbit``: the index of the fixed point of (11) the orbit was found from); ``ball_mode`` = 2 only
    records the entry (:func:`~sloshrom.full.regimes.regime_statistics_many`). Progress (points done of
    the tile's) goes to ``progress`` (default: a :class:`Progress` labelled with the map and tile).
    """
    lams, As = grid(spec)
    cols = tile_columns(spec, tile, n_tiles)
    label = f"map {spec.name} tile {tile + 1}/{n_tiles}"
    cost = tile_cost(spec, len(cols) * len(As))
    log.info("%s: %s", label, cost.describe())
    cost.refuse_if_too_large(label)
    progress = progress or Progress(label, len(cols) * len(As))
    parts = []
    # a column is integrated in blocks of at most POINTS_PER_CALL points: one ensemble call each, so that progress
    # is reported after every block whatever the grid's shape (each trajectory is one lane: the same bits)
    blocks = [(i, j0) for i in cols for j0 in range(0, len(As), POINTS_PER_CALL)]
    for i, j0 in blocks:
        points = [
            (i, j, spec.base.replace(lam=float(lams[i]), A=float(As[j])))
            for j in range(j0, min(j0 + POINTS_PER_CALL, len(As)))
        ]
        parts.append(point_table(spec, points, ball_mode))
        progress.advance(len(points))
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


def point_table(spec: MapSpec, points, ball_mode: int = 1, seed_keys=None) -> pd.DataFrame:
    """Every trajectory of ``points`` (a list of (i, j, :class:`~sloshrom.model.params.Params`)), integrated by
    one call of the ensemble integrator (:func:`~sloshrom.full.regimes.regime_statistics_many`): the rows and
    columns of :func:`compute_tile`, the initial states and solver settings from ``spec`` (a :class:`MapSpec`, or
    a :class:`~sloshrom.studies.regime_sweep.SweepSpec`, whose points vary other parameters of (6)); the random
    states of each point seeded by its ``seed_keys`` entry where given (:func:`initial_conditions`)."""
    rows, P, Y0, fp_phi, balls = [], [], [], [], []
    seed_keys = [None] * len(points) if seed_keys is None else list(seed_keys)
    for (i, j, p), seed_key in zip(points, seed_keys, strict=True):
        fps = fixed_points(p)
        orbits = orbits_from_averaged(p, spec.options, fps) if spec.fixed_point_ics else []
        pred = analytic_prediction(p, fps)
        pred.update(floquet_prediction(p, orbits=[o for _, o in orbits if o is not None]))
        # the attraction balls of the point's stable orbits, tagged with the fixed point each came from
        here = (
            [
                (n, b)
                for n, b in (
                    (n, attraction_ball(p, o, spec.options, spec.thresholds.periodic_depth))
                    for n, o in orbits
                    if o is not None and o.stable
                )
                if b is not None
            ]
            if spec.attraction_balls
            else []
        )
        phi = np.array([f.phi2 for f in fps])
        for ic, (kind, y0) in enumerate(initial_conditions(spec, p, i, j, fps, orbits, seed_key)):
            rows.append(
                {
                    "i": i,
                    "j": j,
                    "lam": p.lam,
                    "A": p.A,
                    "ic": ic,
                    "kind": kind,
                    "u0": y0[0],
                    "v0": y0[1],
                    "du0": y0[2],
                    "dv0": y0[3],
                    **pred,
                }
            )
            P.append((p.eps, p.sigma, p.beta, p.k, p.lam, p.A))
            Y0.append(y0)
            fp_phi.append(phi)
            balls.append(here)
    res = regime_statistics_many(
        np.array(P), np.array(Y0), spec.horizon, spec.options, spec.thresholds, KnownOrbits.build(balls), ball_mode
    )
    df = pd.concat([pd.DataFrame(rows), res], axis=1)
    # a trajectory that escaped (softening k < 0) ends at no finite state: no φ₂, no nearest fixed point
    # (NaN, fp_match -1), rather than the NaN of inf arithmetic and the index 0 that argmin gives it
    finite = np.isfinite(df[["u", "v", "du", "dv"]].to_numpy()).all(axis=1)
    phi2 = np.full(len(df), np.nan + 1j * np.nan)
    phi2[finite] = (df["du"] - df["dv"]).to_numpy()[finite] + 1j * (df["u"] - df["v"]).to_numpy()[finite]
    match = np.array([int(np.argmin(np.abs(f - z))) if ok else -1 for f, z, ok in zip(fp_phi, phi2, finite)], dtype=int)
    df["phi2_re"], df["phi2_im"] = phi2.real, phi2.imag
    df["fp_match"] = match
    df["fp_dist"] = [float(np.abs(f[m] - z)) if m >= 0 else np.nan for f, m, z in zip(fp_phi, match, phi2)]
    return df


def _distinct(points: np.ndarray, tol: float) -> int:
    """Number of clusters of complex ``points`` with single-linkage distance ``tol``."""
    reps: list[complex] = []
    for z in points:
        if all(abs(z - r) > tol for r in reps):
            reps.append(z)
    return len(reps)


def summarize_points(traj: pd.DataFrame, state_tol: float) -> pd.DataFrame:
    """One row per grid point: prediction, what was found, and whether they agree (module docstring)."""
    # one pass over numpy columns: the rows of each point in table order, as groupby(["i", "j"]) gives them
    # (a Python loop over pandas groups took ~2 ms a point, most of a merge job's time)
    t = traj.sort_values(["i", "j"], kind="stable")
    ij = t[["i", "j"]].to_numpy()
    starts = np.flatnonzero(np.r_[True, np.any(ij[1:] != ij[:-1], axis=1)])
    ends = np.r_[starts[1:], len(t)]
    escaped_all = (t["escaped"].astype(bool) if "escaped" in t else pd.Series(False, index=t.index)).to_numpy()
    regime = t["regime"].to_numpy()
    phi2 = (t["phi2_re"] + 1j * t["phi2_im"]).to_numpy()
    settled = t["settled"].astype(bool).to_numpy()
    periods = t["periods_total"].to_numpy()
    first_cols = [
        "lam",
        "A",
        "n_fixed",
        "n_stable",
        "n_oscillatory_unstable",
        "predicted",
        "n_orbits",
        "n_stable_orbits",
        "floquet_predicted",
        "max_multiplier",
        "a_smr",
        "smr_possible",
    ]
    firsts = t[first_cols].iloc[starts].to_dict("records")
    out = []
    for a, b, first in zip(starts, ends, firsts):
        escaped = escaped_all[a:b]
        reg = regime[a:b]
        n_per = _distinct(phi2[a:b][(reg == "periodic") & ~escaped], state_tol)
        modulated = sorted(set(reg[~escaped]) & set(MODULATED))
        found = "M" if n_per == 0 else f"{n_per}P" + ("+M" if modulated else "")
        if n_per == 0 and not modulated:
            found = "E"  # every trajectory escaped (unbounded response, softening k < 0)
        out.append(
            {
                "i": ij[a, 0],
                "j": ij[a, 1],
                "lam": first["lam"],
                "A": first["A"],
                "n_fixed": first["n_fixed"],
                "n_stable": first["n_stable"],
                "n_oscillatory_unstable": first["n_oscillatory_unstable"],
                "predicted": first["predicted"],
                "n_orbits": first["n_orbits"],
                "n_stable_orbits": first["n_stable_orbits"],
                "floquet_predicted": first["floquet_predicted"],
                "max_multiplier": first["max_multiplier"],
                "a_smr": first["a_smr"],
                "smr_possible": first["smr_possible"],
                "n_trajectories": int(b - a),
                "n_periodic_found": n_per,
                "modulated_found": "+".join(modulated) if modulated else "none",
                "smr_found": "smr" in modulated,
                "found": found,
                "agree": found == first["predicted"],
                "agree_floquet": found == first["floquet_predicted"],
                "n_unsettled": int((~settled[a:b]).sum()),
                "n_escaped": int(escaped.sum()),
                "max_periods": int(periods[a:b].max()),
            }
        )
    return pd.DataFrame(out)


def agreement_scores(points: pd.DataFrame) -> dict:
    """The scores of the module docstring, each with its numerator and denominator."""

    def share(mask, among=None):
        among = np.ones(len(points), dtype=bool) if among is None else np.asarray(among, dtype=bool)
        n = int(among.sum())
        k = int((np.asarray(mask, dtype=bool) & among).sum())
        return {"score": k / n if n else math.nan, "count": k, "of": n}

    p = points
    return {
        "agreement": share(p["agree"]),
        "agreement_floquet": share(p["agree_floquet"]),
        "periodic_existence": share((p["n_periodic_found"] >= 1) == (p["n_stable"] >= 1)),
        "bistability_found": share(p["n_periodic_found"] >= 2, p["n_stable"] == 2),
        "smr_necessary": share(p["smr_possible"], p["smr_found"]),
        "smr_found_where_possible": share(p["smr_found"], p["smr_possible"]),
    }


def analytic_boundaries(spec: MapSpec, n: int = 200) -> pd.DataFrame:
    """The analytic curves over the map: SN (:func:`~sloshrom.averaged.saddle_node.sn_locus`), Hopf
    (:func:`~sloshrom.averaged.hopf.hopf_locus`) of (11) and A_crit,SMR (45), at ``n`` values of λ.
    Columns: curve (``"SN"``, ``"Hopf"``, ``"A_SMR"``), lam, A."""
    rows = []
    for lam in np.linspace(max(spec.lam_min, 1e-3), spec.lam_max, n):
        p = spec.base.replace(lam=float(lam))
        rows += [("SN", lam, a) for a in sn_locus(p)]
        rows += [("Hopf", lam, a) for a in hopf_locus(p)]
        if p.k > 0 and lam < LAMBDA_SMR_MAX:
            rows.append(("A_SMR", lam, a_smr_critical(p)))
    return pd.DataFrame(rows, columns=["curve", "lam", "A"])


def _job_spec(prm: dict) -> MapSpec:
    return map_spec_from_config(prm["name"], prm["map"], prm["regimes"])


def tile_job(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """Trajectories of tile ``prm["tile"]`` of ``prm["n_tiles"]`` of the map (:func:`compute_tile`)."""
    return compute_tile(_job_spec(prm), prm["tile"], prm["n_tiles"])


def read_tiles(paths: list[str]) -> pd.DataFrame:
    """The trajectories of the tile files ``paths`` (:func:`tile_job`) in one table, in (i, j, ic) order: the
    order in which :func:`summarize_points` meets the trajectories of a point (it counts distinct periodic
    responses in that order)."""
    return pd.concat([pd.read_csv(f) for f in paths], ignore_index=True).sort_values(["i", "j", "ic"])


def merge_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, dict]:
    """The tiles ``inputs`` merged (:func:`read_tiles`): the points (:func:`summarize_points`) and the agreement
    scores with the trajectory counts."""
    spec = _job_spec(prm)
    traj = read_tiles(inputs)
    pts = summarize_points(traj, spec.state_tol)
    scores = agreement_scores(pts)
    scores["trajectories"] = int(len(traj))
    scores["unsettled_trajectories"] = int((~traj["settled"].astype(bool)).sum())
    scores["regime_counts"] = {k: int(v) for k, v in traj["regime"].value_counts().sort_index().items()}
    return pts, scores


def boundaries_job(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """The analytic curves drawn over the map (:func:`analytic_boundaries`)."""
    return analytic_boundaries(_job_spec(prm), prm["regimes"]["boundaries_n_lam"])


def full_model_job(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """The full model's fold and Neimark–Sacker curves over the map's (λ, A) range, continued on their
    defining systems with no averaging (:func:`~sloshrom.full.bifurcation_curves.full_bifurcation_curves`,
    largest step ``regimes: full_model: ds_max``): one row per continuation point with A ≥ A_min."""
    from ..full.bifurcation_curves import full_bifurcation_curves

    spec = _job_spec(prm)
    fm = prm["regimes"]["full_model"]
    t0 = time.perf_counter()
    curves = full_bifurcation_curves(
        spec.base, (max(spec.lam_min, 1e-3), spec.lam_max), spec.A_max, spec.options, ds_max=fm["ds_max"]
    )
    # a set may have no such curve in the range (an empty table, as the softening map's folds)
    rows = [
        (name, float(lam), float(A))
        for name, df in (("fold_full", curves.fold), ("ns_full", curves.ns))
        if len(df)
        for lam, A in zip(df["lam"], df["A"])
        if A >= spec.A_min
    ]
    log.info(
        "full model %s: %d fold and %d Neimark-Sacker points in %.0f s",
        spec.name,
        len(curves.fold),
        len(curves.ns),
        time.perf_counter() - t0,
    )
    return pd.DataFrame(rows, columns=["curve", "lam", "A"])


def figure_cases_job(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """Every time-history figure case (:func:`~sloshrom.studies.regime_cases.figure_cases`) classified on the full
    model, with the predictions of the analysis (:func:`analytic_prediction`) and of the Floquet
    multipliers (:func:`~sloshrom.full.periodic_orbits.floquet_prediction`)."""
    from ..full.regimes import STAT_FIELDS, regime_statistics
    from .regime_cases import figure_cases

    reg = prm["regimes"]
    horizon = RegimeHorizon.from_mapping(reg["horizon"])
    thr = RegimeThresholds.from_mapping(reg["thresholds"])
    rows = []
    for name, p, y0 in figure_cases(prm):
        options = SolverOptions(steps_per_period=reg["steps_per_period"], samples_per_period=1)
        d, _ = regime_statistics(p, y0, horizon, options, thr)
        row = {"case": name, **p.as_dict(), "u0": y0[0], "v0": y0[1], "du0": y0[2], "dv0": y0[3]}
        row.update({k: d[k] for k in ("regime", "settled", "converged", "periods_total", "lle") + STAT_FIELDS})
        row.update(analytic_prediction(p))
        row.update(floquet_prediction(p, SolverOptions(steps_per_period=reg["steps_per_period"], samples_per_period=1)))
        rows.append(row)
        log.info("figure case %s: %s", name, d["regime"])
    return pd.DataFrame(rows)
