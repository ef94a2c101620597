"""The thresholds the paper quotes, as the workflow records them (results/regimes/thresholds.json): the
closed forms, the numerical routes on the averaged system (11) (:mod:`sloshrom.studies.thresholds`) and
the full model's counterparts, plus the Hopf frequency (24) against the full model's Floquet frequency at
its first Neimark–Sacker point.

The full model's counterpart of λ_cr,SN (17) / λ_cr,H (25) is the largest λ of its fold / Neimark–Sacker
curve, continued in (λ, A) on its defining system (:mod:`sloshrom.full.bifurcation_curves`); the older route,
bisection on λ of "the continued branch has a fold / an NS point" (:func:`~sloshrom.full.periodic_orbits.
full_model_critical_damping`, to ``regimes: full_model: xtol``), is kept beside it as a second route.
"""

from __future__ import annotations

from ..averaged.hopf import hopf_frequency, lambda_hopf_critical, paper_hopf_frequency
from ..averaged.saddle_node import lambda_sn_critical
from ..averaged.slow_invariant_manifold import a_smr_critical, a_smr_critical_numeric
from ..full.bifurcation_curves import full_bifurcation_curves, neimark_sacker_points
from ..full.periodic_orbits import full_model_critical_damping as crit
from ..full.simulation import SolverOptions
from ..model.params import Params
from .thresholds import lambda_hopf_critical_numeric, lambda_sn_critical_numeric

__all__ = ["thresholds_job"]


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
        "lambda_sn": {"closed": lambda_sn_critical(p8), "numerical_11": lambda_sn_critical_numeric(p8),
                      "full_model": curves8.lam_max_fold,
                      "full_model_bisection": crit(p8, "fold", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"],
                                                   opts)},
        "lambda_hopf": {"closed": lambda_hopf_critical(p8), "numerical_11": lambda_hopf_critical_numeric(p8),
                        "full_model": curves8.lam_max_ns,
                        "full_model_bisection": crit(p8, "ns", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"],
                                                     opts)},
        "lambda_hopf_smr_set": {
            "closed": lambda_hopf_critical(p13), "numerical_11": lambda_hopf_critical_numeric(p13),
            "full_model": curves13.lam_max_ns,
            "full_model_bisection": crit(p13, "ns", m13["A_max"], max(m13["lam_min"], fm["lam_min"]), m13["lam_max"],
                                         fm["xtol"], opts)},
        "a_smr": {"closed": a_smr_critical(p13), "numerical": a_smr_critical_numeric(p13), "lam": p13.lam},
        "params_fig8": p8.as_dict(), "params_fig13": p13.as_dict(), "xtol_full_model": fm["xtol"],
    }
    # the first Neimark-Sacker point of the Fig. 8c branch, located on its defining system (not between
    # continuation steps), and the frequency of its critical Floquet pair e^{±iθ}: θ/2π per forcing period
    p8c = p8.replace(lam=f8["lams"][2])
    ns = neimark_sacker_points(p8c, m8["A_max"], opts, criticality=False)[0]
    out["hopf_frequency"] = {"lam": p8c.lam, "A_ns_full": ns.A, "derived": hopf_frequency(p8c),
                             "printed": paper_hopf_frequency(p8c), "full_model_floquet": ns.frequency}
    return out
