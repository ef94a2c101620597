"""Convergence check of the regime maps: the map classification repeated with the RK4 step halved and
with the horizon (transient and window) doubled, on a coarse n x n grid of each map set
(results/regimes/convergence.csv, read by the claim ledger and quoted in config.yaml's NUM choices).

A statistic of a regular modulated trajectory holds when |change| <= CONVERGENCE_STATS*|value|
(+ CONVERGENCE_DEPTH_ATOL for the depth: small modulations near a bifurcation drift slowly; the period is
in forcing periods), with the tolerances of :mod:`sloshrom.studies.claims.tolerances`.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .claims.tolerances import CONVERGENCE_DEPTH_ATOL, CONVERGENCE_STATS
from .regime_maps import Progress, compute_tile, map_spec_from_config, summarize_points

__all__ = ["CONVERGENCE_MAPS", "variants", "compare_tables", "convergence_job"]

#: the map sets checked
CONVERGENCE_MAPS = ("fig8_set", "smr_set")


def variants(reg: dict) -> dict[str, dict]:
    """The ``regimes:`` settings compared: nominal, step halved, horizon doubled."""
    return {
        "nominal": reg,
        "step_halved": dict(reg, steps_per_period=2 * reg["steps_per_period"]),
        "horizon_doubled": dict(
            reg,
            horizon=dict(
                reg["horizon"], transient=2 * reg["horizon"]["transient"], window=2 * reg["horizon"]["window"]
            ),
        ),
    }


def compare_tables(base: pd.DataFrame, t: pd.DataFrame, chaos_lle: float, state_tol: float) -> dict:
    """How the trajectory table ``t`` of a variant differs from the nominal one ``base`` (same points, same
    initial states, same order)."""
    changed = base["regime"].to_numpy() != t["regime"].to_numpy()
    same_mod = (base["regime"] == t["regime"]).to_numpy() & (base["regime"] != "periodic").to_numpy()
    regular = same_mod & (base["lle"].to_numpy() <= chaos_lle) & (t["lle"].to_numpy() <= chaos_lle)

    def rel(col, mask, q=100.0):
        if not mask.any():
            return math.nan
        a, b = base[col].to_numpy()[mask], t[col].to_numpy()[mask]
        return float(np.nanpercentile(np.abs(b - a) / np.abs(a), q))

    def violations(mask):
        a, b = base.loc[mask], t.loc[mask]
        bad_d = np.abs(b["depth"] - a["depth"]) > CONVERGENCE_STATS * np.abs(a["depth"]) + CONVERGENCE_DEPTH_ATOL
        bad_t = np.abs(b["period"] - a["period"]) > CONVERGENCE_STATS * np.abs(a["period"])
        return int((bad_d | bad_t).sum())

    pts_b = summarize_points(base, state_tol)
    pts_t = summarize_points(t, state_tol)
    return {
        "trajectories": len(base),
        "labels_changed": int(changed.sum()),
        "share_changed": float(changed.mean()),
        "points_class_changed": int((pts_b["found"] != pts_t["found"]).sum()),
        "points": len(pts_b),
        "regular_modulated": int(regular.sum()),
        "regular_violations": violations(regular),
        "p99_rel_change_depth_regular": rel("depth", regular, 99.0),
        "p99_rel_change_period_regular": rel("period", regular, 99.0),
        "max_rel_change_depth_regular": rel("depth", regular),
        "max_rel_change_period_regular": rel("period", regular),
        "chaotic_modulated": int((same_mod & ~regular).sum()),
        "max_rel_change_depth_chaotic": rel("depth", same_mod & ~regular),
        "changed_lam_max": float(base["lam"][changed].max()) if changed.any() else math.nan,
    }


def convergence_job(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """Workflow job (sloshrom.pipeline.jobs): map labels on an ``prm["n"]`` x ``prm["n"]`` grid of each map
    set of :data:`CONVERGENCE_MAPS`, nominal against step halved and horizon doubled; one row per map and
    variant."""
    reg = prm["regimes"]
    rows = []
    vs = variants(reg)
    progress = Progress("convergence", len(CONVERGENCE_MAPS) * len(vs) * prm["n"] ** 2)
    for name in CONVERGENCE_MAPS:
        m = dict(reg["maps"][name], n_lam=prm["n"], n_A=prm["n"])
        tables = {v: compute_tile(map_spec_from_config(name, m, r), 0, 1, progress) for v, r in vs.items()}
        for v in ("step_halved", "horizon_doubled"):
            rows.append(
                {
                    "map": name,
                    "variant": v,
                    **compare_tables(tables["nominal"], tables[v], reg["thresholds"]["chaos_lle"], reg["state_tol"]),
                }
            )
    return pd.DataFrame(rows)
