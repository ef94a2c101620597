"""The paper's three thresholds, each computed two independent ways.

* λ_cr,SN: closed form (17) vs. the damping at which the numerical saddle-node
  locus of (11) (:func:`~sloshrom.averaged.saddle_node.sn_locus`) becomes empty, by bisection;
* λ_cr,H: closed form (25) vs. the damping at which the eigenvalue-based Hopf
  locus (:func:`~sloshrom.averaged.hopf.hopf_locus`) becomes empty, by bisection;
* A_cr,SMR: closed form (45) vs. the smallest A at which (43) is solvable,
  found numerically (:func:`~sloshrom.averaged.slow_invariant_manifold.a_smr_critical_numeric`).

:func:`report` tabulates them for the paper's parameter sets (config.yaml, ``parameter_sets``:
``python -m sloshrom.pipeline.thresholds`` prints it). The workflow's job
(results/regimes/thresholds.json), which adds the full model's counterparts, is
:func:`sloshrom.studies.quoted_thresholds.thresholds_job` (apart, so that what imports this module does
not depend on the full model).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..averaged.hopf import hopf_locus, lambda_hopf_critical
from ..model.params import Params
from ..averaged.saddle_node import lambda_sn_critical, sn_locus
from ..averaged.slow_invariant_manifold import a_smr_critical, a_smr_critical_numeric

__all__ = ["lambda_where_empty", "lambda_sn_critical_numeric", "lambda_hopf_critical_numeric", "report"]


def lambda_where_empty(locus: Callable[[Params], np.ndarray], p: Params, lam_lo: float = 1e-3,
                       xtol: float = 1e-7) -> float:
    """Bisection for the damping λ at which ``locus(p.replace(lam=λ))`` becomes empty.

    Assumes the locus is non-empty at ``lam_lo`` and empty for all large λ
    (true for both loci: damping removes the folds and the Hopf points).
    """
    if locus(p.replace(lam=lam_lo)).size == 0:
        raise ValueError(f"lam = {lam_lo} is not allowed as the lower bracket: the locus is already empty there")
    lo, hi = lam_lo, 1.0
    while locus(p.replace(lam=hi)).size:
        lo, hi = hi, 2.0 * hi
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        if locus(p.replace(lam=mid)).size:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def lambda_sn_critical_numeric(p: Params) -> float:
    """λ at which :func:`~sloshrom.averaged.saddle_node.sn_locus` becomes empty (numerical λ_cr,SN)."""
    return lambda_where_empty(sn_locus, p)


def lambda_hopf_critical_numeric(p: Params) -> float:
    """λ at which :func:`~sloshrom.averaged.hopf.hopf_locus` becomes empty (numerical λ_cr,H)."""
    return lambda_where_empty(hopf_locus, p)


def report(sets) -> str:
    """A table of the three thresholds, closed form and numerical, with the paper's quoted value, at the
    paper's parameter sets ``sets["fig6_8"]`` (Figs. 6/8: λ and A do not enter λ_cr, λ is scanned) and
    ``sets["fig13"]`` (Fig. 13, whose λ enters A_cr,SMR), both :class:`Params`."""
    a, b = sets["fig6_8"], sets["fig13"]
    rows = [
        ("lambda_cr,SN", "(17)", 0.577, lambda_sn_critical(a), lambda_sn_critical_numeric(a), "bisection on sn_locus"),
        ("lambda_cr,H", "(25)", 0.268, lambda_hopf_critical(a), lambda_hopf_critical_numeric(a), "bisection on hopf_locus"),
        ("A_cr,SMR", "(45)", 0.176, a_smr_critical(b), a_smr_critical_numeric(b), "min A solving (43)"),
    ]
    lines = [f"{'threshold':<14}{'eq.':<6}{'paper':>7}{'closed form':>14}{'numerical':>14}  numerical route"]
    for name, eq, paper, closed, num, how in rows:
        lines.append(f"{name:<14}{eq:<6}{paper:>7.3f}{closed:>14.6f}{num:>14.6f}  {how}")
    return "\n".join(lines)
