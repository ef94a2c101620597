"""The thresholds the paper quotes, as the workflow records them (results/regimes/thresholds.json): the
closed forms, the numerical routes on the averaged system (11) (:mod:`sloshrom.studies.thresholds`) and
the full model's counterparts by continuation (:mod:`sloshrom.full.periodic_orbits`), plus the Hopf
frequency (24) against the full model's Floquet frequency at its first Neimark–Sacker point.
"""

from __future__ import annotations

from ..averaged.hopf import hopf_frequency, lambda_hopf_critical, paper_hopf_frequency
from ..averaged.saddle_node import lambda_sn_critical
from ..averaged.slow_invariant_manifold import a_smr_critical, a_smr_critical_numeric
from ..full.periodic_orbits import full_model_bifurcations, full_model_critical_damping as crit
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
    out = {
        "lambda_sn": {"closed": lambda_sn_critical(p8), "numerical_11": lambda_sn_critical_numeric(p8),
                      "full_model": crit(p8, "fold", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"], opts)},
        "lambda_hopf": {"closed": lambda_hopf_critical(p8), "numerical_11": lambda_hopf_critical_numeric(p8),
                        "full_model": crit(p8, "ns", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"], opts)},
        "lambda_hopf_smr_set": {
            "closed": lambda_hopf_critical(p13), "numerical_11": lambda_hopf_critical_numeric(p13),
            "full_model": crit(p13, "ns", m13["A_max"], max(m13["lam_min"], 0.05), m13["lam_max"], fm["xtol"], opts)},
        "a_smr": {"closed": a_smr_critical(p13), "numerical": a_smr_critical_numeric(p13), "lam": p13.lam},
        "params_fig8": p8.as_dict(), "params_fig13": p13.as_dict(), "xtol_full_model": fm["xtol"],
    }
    p8c = p8.replace(lam=f8["lams"][2])
    branch = full_model_bifurcations(p8c, m8["A_max"], opts)["branch"]
    A_ns, freq = branch.first_neimark_sacker_frequency()
    out["hopf_frequency"] = {"lam": p8c.lam, "A_ns_full": A_ns, "derived": hopf_frequency(p8c),
                             "printed": paper_hopf_frequency(p8c), "full_model_floquet": freq}
    return out
