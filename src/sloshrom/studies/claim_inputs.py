"""The computations the claim ledger (CLAIMS.md, :mod:`sloshrom.studies.claims`) reads, as job functions.

The ledger only reads result files; what it needs beyond the regime stage's results is computed here,
by jobs of :mod:`sloshrom.pipeline.jobs` (rules of ``workflow/rules/claims.smk``):

* :func:`fig8_branches` — for each damping of Fig. 8 (config ``fig08.lams``), the saddle-node and Hopf
  points of (11) on its fixed-point branch, and the folds and Neimark–Sacker points of the full model's
  periodic branch (claims F8a–c);
* :func:`case_sensitivity` — the regime label of every figure case re-decided with the SMR and
  regularity thresholds changed by ±:data:`SENSITIVITY` (the figure-case claims F10–F15c say when a
  label depends on that choice).

Each is ``f(prm, inputs) -> DataFrame`` (written as CSV by the job runner).
"""

from __future__ import annotations

import pandas as pd

from ..averaged.hopf import hopf_locus
from ..averaged.saddle_node import sn_locus
from ..full.periodic_orbits import full_model_bifurcations
from ..full.regimes import RegimeThresholds, classify_statistics
from ..model.params import Params
from .claims.tolerances import SENSITIVITY

__all__ = ["SENSITIVITY", "FIG8_CURVES", "fig8_branches", "case_sensitivity"]

#: the curves of :func:`fig8_branches`: SN and Hopf points of (11), folds and NS points of the full model
FIG8_CURVES = ("SN", "Hopf", "fold_full", "ns_full")


def fig8_branches(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """Bifurcation points along A at each damping λ of Fig. 8 (``prm["fig08"]``: ε, σ, β, k, ``lams``, ``A_max``).

    Rows (λ, curve, A), λ in the order of ``fig08.lams`` (the panels a, b, c), for 0 < A ≤ ``A_max``
    (the range Fig. 8 is drawn on): ``SN`` — the saddle-nodes of (11), roots of (16) at that λ
    (:func:`~sloshrom.averaged.saddle_node.sn_locus`); ``Hopf`` — the Hopf points of (11), condition (24)
    (:func:`~sloshrom.averaged.hopf.hopf_locus`); ``fold_full``, ``ns_full`` — the folds and
    Neimark–Sacker points of the periodic branch of the full model (8), by continuation from rest with
    Floquet multipliers (:func:`~sloshrom.full.periodic_orbits.full_model_bifurcations`; no averaging).
    """
    f8 = prm["fig08"]
    A_max = float(f8["A_max"])
    rows = []
    for lam in f8["lams"]:
        # A does not enter the loci (they are values of A); 1.0 only completes the parameter set
        p = Params.from_mapping(f8, lam=float(lam), A=1.0)
        full = full_model_bifurcations(p, A_max)
        curves = {"SN": sn_locus(p), "Hopf": hopf_locus(p), "fold_full": full["folds"], "ns_full": full["ns"]}
        rows += [(float(lam), name, float(a)) for name in FIG8_CURVES for a in sorted(curves[name])]
    return pd.DataFrame(rows, columns=["lam", "curve", "A"])


def case_sensitivity(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """The label of every figure case (``inputs[0]``: figure_cases.csv) with the thresholds
    ``prm["thresholds"]`` (config ``regimes.thresholds``) whose SMR depth and slope ratio and regularity
    limits (cycle-length and cycle-maximum variation) are scaled by 1 ∓ :data:`SENSITIVITY`.

    Rows (case, factor, regime), two per case. The envelope statistics are those of the file: only the
    decision rule of :func:`~sloshrom.full.regimes.classify_statistics` is re-applied, no simulation.
    """
    cases = pd.read_csv(inputs[0])
    thr = RegimeThresholds.from_mapping(prm["thresholds"])
    rows = []
    for _, case in cases.iterrows():
        st = case.to_dict()
        for factor in (1 - SENSITIVITY, 1 + SENSITIVITY):
            t = RegimeThresholds.from_mapping({**thr.as_dict(), "smr_depth": thr.smr_depth * factor,
                                               "smr_slope_ratio": thr.smr_slope_ratio * factor,
                                               "max_period_cv": thr.max_period_cv * factor,
                                               "max_peak_cv": thr.max_peak_cv * factor})
            rows.append((st["case"], factor, classify_statistics(st, bool(st["converged"]), st["lle"], t)))
    return pd.DataFrame(rows, columns=["case", "factor", "regime"])
