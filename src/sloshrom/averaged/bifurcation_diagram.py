"""Frequency-response-type diagram N₀ versus A of the periodic solutions: Fig. 8.

The branch of fixed points of (11) is a graph over N₀ = |φ₂₀| (eq. (13)): A(N₀) = √F(N₀²)
exactly (:func:`~sloshrom.averaged.fixed_points.branch_forcing`), so sampling N₀ traces the whole branch,
through the folds, without continuation. Stability along it is decided by the eigenvalues of the
Jacobian (22) (:func:`~sloshrom.averaged.stability.is_stable`); the markers are the numerically located
saddle-nodes (:func:`~sloshrom.averaged.saddle_node.sn_points`) and Hopf points
(:func:`~sloshrom.averaged.hopf.hopf_points`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .hopf import hopf_points
from ..model.params import Params, require
from .fixed_points import branch_forcing, branch_phi2
from .saddle_node import sn_points
from .stability import is_stable

__all__ = ["BranchDiagram", "branch_diagram", "split_by_stability"]


@dataclass(frozen=True)
class BranchDiagram:
    """The branch (A(N₀), N₀) with a stability flag per sample, and the SN and Hopf points (A, N₀)."""

    N: np.ndarray
    A: np.ndarray
    stable: np.ndarray
    sn_A: np.ndarray
    sn_N: np.ndarray
    hopf_A: np.ndarray
    hopf_N: np.ndarray


def branch_diagram(p: Params, N_max: float, n_points: int, A_max: float | None = None) -> BranchDiagram:
    """Sample the fixed-point branch of (11) at damping p.lam on 0 < N₀ ≤ ``N_max`` (``n_points`` samples).

    With ``A_max``, samples with A(N₀) > ``A_max`` are set to NaN in both A and N (not drawn:
    the diagram is drawn for A ≤ A_max, a line break where it leaves that range); SN and Hopf
    points beyond it are dropped. The SN and Hopf points are added to the samples (so that the stable and
    unstable pieces meet exactly there) and reported separately; ``p.A`` is not used. Hopf points where
    λ > 0 only (at λ = 0 every point of the branch is neutral, see :func:`hopf_points`).
    """
    require(N_max > 0.0, "N_max", N_max, "N_max > 0", "branch of (13) sampled on 0 < N0 <= N_max")
    require(n_points >= 2, "n_points", n_points, "n_points >= 2", "branch of (13)")
    sn_A, sn_N = sn_points(p)
    hopf_A, hopf_N = hopf_points(p) if p.lam > 0.0 else (np.empty(0), np.empty(0))
    A_top = np.inf if A_max is None else A_max
    inside = lambda a, n: (a[(n <= N_max) & (a <= A_top)], n[(n <= N_max) & (a <= A_top)])  # noqa: E731
    sn_A, sn_N = inside(sn_A, sn_N)
    hopf_A, hopf_N = inside(hopf_A, hopf_N)
    N = np.unique(np.concatenate([np.linspace(N_max / n_points, N_max, n_points), sn_N, hopf_N]))
    A = branch_forcing(p, N)
    N, A = np.where(A <= A_top, N, np.nan), np.where(A <= A_top, A, np.nan)
    stable = is_stable(p, branch_phi2(p, np.nan_to_num(N)))
    return BranchDiagram(N=N, A=A, stable=stable, sn_A=sn_A, sn_N=sn_N, hopf_A=hopf_A, hopf_N=hopf_N)


def split_by_stability(d: BranchDiagram) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """((A, N) of the stable part, (A, N) of the unstable part), NaN between disjoint pieces.

    Each piece is extended by one sample into its neighbour so that solid and dashed lines meet
    (the sample shared is a bifurcation point when it is one of the inserted SN/Hopf samples).
    """
    out = []
    for flag in (True, False):
        mask = d.stable == flag
        grow = mask.copy()
        grow[1:] |= mask[:-1]
        grow[:-1] |= mask[1:]
        # an extended sample that joins two pieces of the same kind is fine; breaks are where grow is False
        A = np.where(grow, d.A, np.nan)
        N = np.where(grow, d.N, np.nan)
        out.append((A, N))
    return out[0], out[1]
