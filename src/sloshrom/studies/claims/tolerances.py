"""The verdicts of the claim ledger and the tolerances that decide them (stated in CLAIMS.md).

A module of constants only, so that jobs which need a tolerance (the convergence check) do not depend
on the rest of the ledger.
"""

from __future__ import annotations

__all__ = [
    "VERDICTS",
    "CONFIRMED",
    "REFUTED",
    "DEPENDS",
    "NOT_CHECKABLE",
    "MAP_AGREEMENT",
    "THRESHOLD_DIGITS",
    "SENSITIVITY",
    "CONVERGENCE_LABELS",
    "CONVERGENCE_STATS",
    "CONVERGENCE_DEPTH_ATOL",
    "BIFURCATION_LAMBDA_TOL",
]

CONFIRMED = "confirmed"
REFUTED = "refuted"
DEPENDS = "depends on initial conditions"
NOT_CHECKABLE = "not checkable"
VERDICTS = (CONFIRMED, REFUTED, DEPENDS, NOT_CHECKABLE)

#: a map-wide claim is confirmed when at least this share of the relevant grid points agrees
MAP_AGREEMENT = 0.9
#: a quoted threshold is confirmed when the computed value rounds to it at the quoted digits
THRESHOLD_DIGITS = 3
#: relative change of the SMR / regularity thresholds for the label-sensitivity check of figure cases
#: (applied by the job :func:`sloshrom.studies.claim_inputs.case_sensitivity`)
SENSITIVITY = 0.2
#: stated tolerances of the convergence check: share of map labels that may change under step halving
#: or horizon doubling, and relative change of depth / period of regular modulated responses
CONVERGENCE_LABELS = 0.01
CONVERGENCE_STATS = 1e-2
#: absolute part of the depth tolerance (small modulations next to a Neimark-Sacker point drift slowly)
CONVERGENCE_DEPTH_ATOL = 5e-3
#: the claims on the bifurcation structure (B*): two dampings agree (λ_cr,H (25) and the turning point of the
#: continued Hopf curve of (11), both solved to ~1e-13), and an interval reaches a damping, within this
BIFURCATION_LAMBDA_TOL = 1e-8
