"""Basins of attraction of the full model (5) on a plane of initial states.

For the cases where the paper claims coexisting responses (Fig. 11: A = 1.62, λ = 0.4; the marked
points 2 and 3 of Fig. 6b; Fig. 12), a square grid of initial states on a plane of two of
(u0, v0, u̇0, v̇0) — the other two held fixed — is integrated and each trajectory labelled by the
attractor it reaches:

* a periodic response, identified by its terminal stroboscopic amplitude φ₂ = ẇ + iw (9) at
  τ = 2πn: trajectories closer than ``state_tol`` reach the same response; each response is
  named ``"periodic N=<|φ₂| over the last period mean>"`` and matched to the nearest periodic
  orbit of (5) found from the fixed points of (11) (:mod:`sloshrom.full.periodic_orbits`);
* otherwise its regime (``"weak-qp"``, ``"smr"``, ``"irregular"``, :mod:`sloshrom.full.regimes`);
  modulated attractors of one type are not told apart.

The share of each attractor is the fraction of the grid's initial states that reach it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..model.params import Params, require
from ..full.regimes import KnownOrbits, RegimeHorizon, RegimeThresholds, regime_statistics_many
from ..full.simulation import SolverOptions
from .regime_maps import Progress

__all__ = ["BasinSpec", "basin_spec_from_config", "initial_state_plane", "compute_basins", "basin_shares", "basins_job"]

AXES = ("u0", "v0", "du0", "dv0")


@dataclass(frozen=True)
class BasinSpec:
    """A basin computation: parameters, the plane of initial states and the solver.

    ``axes`` names the two varied coordinates among (u0, v0, du0, dv0); ``fixed`` gives all four
    values, of which the two of ``axes`` are replaced by the grid.
    """

    name: str
    params: Params
    axes: tuple
    x_range: tuple
    y_range: tuple
    n: int
    fixed: tuple = (0.0, 0.0, 0.0, 0.0)
    state_tol: float = 0.05
    attraction_balls: bool = True
    horizon: RegimeHorizon = field(default_factory=RegimeHorizon)
    options: SolverOptions = field(default_factory=SolverOptions)
    thresholds: RegimeThresholds = field(default_factory=RegimeThresholds)

    def __post_init__(self):
        require(
            len(self.axes) == 2 and all(a in AXES for a in self.axes) and self.axes[0] != self.axes[1],
            "axes",
            self.axes,
            f"two different names among {AXES}",
            "basin plane of initial states of (5)",
        )
        require(self.n >= 2, "n", self.n, "n >= 2", "basin grid")
        require(len(self.fixed) == 4, "fixed", self.fixed, "four values (u0, v0, du0, dv0)", "basin plane")


def basin_spec_from_config(name: str, case: dict, common: dict) -> BasinSpec:
    """A :class:`BasinSpec` from config.yaml ``regimes: basins: cases: <name>`` and ``regimes:``."""
    p = Params.from_mapping(case)
    b = common["basins"]
    return BasinSpec(
        name=name,
        params=p,
        axes=tuple(b["axes"]),
        x_range=tuple(b["x_range"]),
        y_range=tuple(b["y_range"]),
        n=b["n"],
        fixed=tuple(b["fixed"]),
        state_tol=common["state_tol"],
        attraction_balls=common.get("attraction_balls", True),
        horizon=RegimeHorizon.from_mapping(common["horizon"]),
        options=SolverOptions(steps_per_period=common["steps_per_period"], samples_per_period=1),
        thresholds=RegimeThresholds.from_mapping(common["thresholds"]),
    )


def initial_state_plane(spec: BasinSpec) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(x, y, Y0): the grid values of the two axes (flattened, x fastest) and the initial states."""
    xs = np.linspace(*spec.x_range, spec.n)
    ys = np.linspace(*spec.y_range, spec.n)
    X, Y = np.meshgrid(xs, ys)
    Y0 = np.tile(np.asarray(spec.fixed, dtype=float), (X.size, 1))
    Y0[:, AXES.index(spec.axes[0])] = X.ravel()
    Y0[:, AXES.index(spec.axes[1])] = Y.ravel()
    return X.ravel(), Y.ravel(), Y0


#: initial states per call of the ensemble integrator: a progress line after each (the results do not depend on it)
CHUNK = 1000


def compute_basins(spec: BasinSpec, mode: int = 1, progress: Progress | None = None) -> pd.DataFrame:
    """One row per initial state: x, y (the plane), the regime table of
    :func:`~sloshrom.full.regimes.regime_statistics_many`, phi2_re/phi2_im (terminal φ₂), attractor.

    With ``spec.attraction_balls``, a trajectory stops as soon as its stroboscopic state enters the attraction
    ball (:func:`~sloshrom.full.periodic_orbits.attraction_ball`) of one of the Floquet-stable orbits found
    from the fixed points of (11): it is provably on that orbit (``on_orbit``: the index of the fixed point
    it was found from). ``mode`` = 2 only records the entry and runs on (the check of benchmarks/regimes.py).
    Progress (initial states done) goes to ``progress`` (a :class:`~sloshrom.studies.regime_maps.Progress`).
    """
    from ..full.periodic_orbits import attraction_ball, orbits_from_averaged

    x, y, Y0 = initial_state_plane(spec)
    p = spec.params
    P = np.tile([p.eps, p.sigma, p.beta, p.k, p.lam, p.A], (len(Y0), 1))
    found = orbits_from_averaged(p, spec.options)
    if spec.attraction_balls:
        balls = [(n, attraction_ball(p, o, spec.options, spec.thresholds.periodic_depth)) for n, o in found]
        balls = [(n, b) for n, b in balls if b is not None]
    progress = progress or Progress(f"basins {spec.name}", len(Y0))
    parts = []
    for a in range(0, len(Y0), CHUNK):
        b = min(a + CHUNK, len(Y0))
        known = KnownOrbits.build([balls] * (b - a)) if spec.attraction_balls else None
        parts.append(regime_statistics_many(P[a:b], Y0[a:b], spec.horizon, spec.options, spec.thresholds, known, mode))
        progress.advance(b - a)
    df = pd.concat(parts, ignore_index=True)
    df.insert(0, spec.axes[1], y)
    df.insert(0, spec.axes[0], x)
    z = (df["du"] - df["dv"]).to_numpy() + 1j * (df["u"] - df["v"]).to_numpy()
    df["phi2_re"], df["phi2_im"] = z.real, z.imag
    orbits = [o for _, o in found if o is not None and o.stable]
    labels = np.array(df["regime"], dtype=object)
    per = np.nonzero(labels == "periodic")[0]
    reps: list[tuple[complex, str]] = []
    for idx in per:
        for rep, name in reps:
            if abs(z[idx] - rep) <= spec.state_tol:
                labels[idx] = name
                break
        else:
            members = per[np.abs(z[per] - z[idx]) <= spec.state_tol]
            N = float(df["mean"].to_numpy()[members].mean())
            name = f"periodic N={N:.3f}"
            if orbits:
                d = min(abs(o.phi2 - z[idx]) for o in orbits)
                name += " (Floquet-stable orbit)" if d <= spec.state_tol else " (no orbit found from (11))"
            reps.append((z[idx], name))
            labels[idx] = name
    df["attractor"] = labels
    return df


def basin_shares(df: pd.DataFrame) -> pd.DataFrame:
    """Share of the initial states reaching each attractor (sorted by share, then name)."""
    counts = df["attractor"].value_counts()
    out = pd.DataFrame({"attractor": counts.index, "count": counts.to_numpy()})
    out["share"] = out["count"] / len(df)
    return out.sort_values(["share", "attractor"], ascending=[False, True], ignore_index=True)


def basins_job(prm: dict, inputs: list[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Workflow job (sloshrom.pipeline.jobs): the basins of case ``prm["case"]`` (one of
    :func:`~sloshrom.studies.regime_cases.basin_case_names`) and their shares, with the case's parameters."""
    import logging
    import time

    from .regime_cases import basin_cases

    case = prm["case"]
    spec = basin_spec_from_config(case, basin_cases(prm)[case], prm["regimes"])
    t0 = time.perf_counter()
    df = compute_basins(spec)
    logging.getLogger(__name__).info("basins %s: %d initial states in %.0f s", case, len(df), time.perf_counter() - t0)
    sh = basin_shares(df)
    sh.insert(0, "case", case)
    for k, v in spec.params.as_dict().items():
        sh[k] = v
    return df, sh
