"""The paper's three thresholds, each computed two independent ways, and the workflow's record of them.

* λ_cr,SN: closed form (17) vs. the damping at which the numerical saddle-node
  locus of (11) (:func:`~sloshrom.averaged.saddle_node.sn_locus`) becomes empty, by bisection;
* λ_cr,H: closed form (25) vs. the damping at which the eigenvalue-based Hopf
  locus (:func:`~sloshrom.averaged.hopf.hopf_locus`) becomes empty, by bisection;
* A_cr,SMR: closed form (45) vs. the smallest A at which (43) is solvable,
  found numerically (:func:`~sloshrom.averaged.slow_invariant_manifold.a_smr_critical_numeric`).

:func:`report` tabulates them for the paper's parameter sets (config.yaml, ``parameter_sets``;
``sloshrom thresholds`` prints it). :func:`thresholds_job` is the workflow's record of them
(results/regimes/thresholds.json), with the full model's counterparts and the Hopf frequency (24)
against the full model's Floquet frequency at its first Neimark–Sacker point.

The full model's counterpart of λ_cr,SN (17) / λ_cr,H (25) is the largest λ of its fold / Neimark–Sacker
curve, continued in (λ, A) on its defining system (:mod:`sloshrom.full.bifurcation_curves`); the older route,
bisection on λ of "the continued branch has a fold / an NS point" (:func:`~sloshrom.full.periodic_orbits.
full_model_critical_damping`, to ``regimes: full_model: xtol``), is kept beside it as a second route.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..averaged.hopf import hopf_frequency, hopf_locus, lambda_hopf_critical, paper_hopf_frequency
from ..averaged.saddle_node import lambda_sn_critical, sn_locus
from ..averaged.slow_invariant_manifold import a_smr_critical, a_smr_critical_numeric
from ..full.bifurcation_curves import full_bifurcation_curves, neimark_sacker_points
from ..full.periodic_orbits import full_model_critical_damping as crit
from ..full.simulation import SolverOptions
from ..model.params import Params

__all__ = [
    "lambda_where_empty",
    "lambda_sn_critical_numeric",
    "lambda_hopf_critical_numeric",
    "report",
    "thresholds_job",
]


def lambda_where_empty(
    locus: Callable[[Params], np.ndarray], p: Params, lam_lo: float = 1e-3, xtol: float = 1e-7
) -> float:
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
        (
            "lambda_cr,H",
            "(25)",
            0.268,
            lambda_hopf_critical(a),
            lambda_hopf_critical_numeric(a),
            "bisection on hopf_locus",
        ),
        ("A_cr,SMR", "(45)", 0.176, a_smr_critical(b), a_smr_critical_numeric(b), "min A solving (43)"),
    ]
    lines = [f"{'threshold':<14}{'eq.':<6}{'paper':>7}{'closed form':>14}{'numerical':>14}  numerical route"]
    for name, eq, paper, closed, num, how in rows:
        lines.append(f"{name:<14}{eq:<6}{paper:>7.3f}{closed:>14.6f}{num:>14.6f}  {how}")
    return "\n".join(lines)


def thresholds_job(prm: dict, inputs: list[str]) -> dict:
    """Workflow job (sloshrom.pipeline.jobs): the quoted thresholds — closed forms, numerical routes on (11)
    and the full model's counterparts — at the Fig. 8 set (config ``fig08``) and the Fig. 13 set
    (``fig13``), with the Hopf frequency (24) against the full model's Floquet frequency at its first
    Neimark–Sacker point on the Fig. 8c branch."""
    reg = prm["regimes"]
    opts = SolverOptions(steps_per_period=reg["steps_per_period"], samples_per_period=1)
    f8 = prm["fig08"]
    p8 = Params.from_mapping(f8, lam=f8["lams"][1], A=1.0)
    f13 = prm["fig13"]
    p13 = Params.from_mapping(f13)
    m8, m13 = reg["maps"]["fig8_set"], reg["maps"]["smr_set"]
    fm = reg["full_model"]
    curves8 = full_bifurcation_curves(p8, (m8["lam_min"], m8["lam_max"]), m8["A_max"], opts)
    curves13 = full_bifurcation_curves(p13, (max(m13["lam_min"], fm["lam_min"]), m13["lam_max"]), m13["A_max"], opts)
    out = {
        "lambda_sn": {
            "closed": lambda_sn_critical(p8),
            "numerical_11": lambda_sn_critical_numeric(p8),
            "full_model": curves8.lam_max_fold,
            "full_model_bisection": crit(p8, "fold", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"], opts),
        },
        "lambda_hopf": {
            "closed": lambda_hopf_critical(p8),
            "numerical_11": lambda_hopf_critical_numeric(p8),
            "full_model": curves8.lam_max_ns,
            "full_model_bisection": crit(p8, "ns", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"], opts),
        },
        "lambda_hopf_smr_set": {
            "closed": lambda_hopf_critical(p13),
            "numerical_11": lambda_hopf_critical_numeric(p13),
            "full_model": curves13.lam_max_ns,
            "full_model_bisection": crit(
                p13, "ns", m13["A_max"], max(m13["lam_min"], fm["lam_min"]), m13["lam_max"], fm["xtol"], opts
            ),
        },
        "a_smr": {"closed": a_smr_critical(p13), "numerical": a_smr_critical_numeric(p13), "lam": p13.lam},
        "params_fig8": p8.as_dict(),
        "params_fig13": p13.as_dict(),
        "xtol_full_model": fm["xtol"],
    }
    # the first Neimark-Sacker point of the Fig. 8c branch, located on its defining system (not between
    # continuation steps), and the frequency of its critical Floquet pair e^{±iθ}: θ/2π per forcing period
    p8c = p8.replace(lam=f8["lams"][2])
    ns = neimark_sacker_points(p8c, m8["A_max"], opts, criticality=False)[0]
    out["hopf_frequency"] = {
        "lam": p8c.lam,
        "A_ns_full": ns.A,
        "derived": hopf_frequency(p8c),
        "printed": paper_hopf_frequency(p8c),
        "full_model_floquet": ns.frequency,
    }
    return out
