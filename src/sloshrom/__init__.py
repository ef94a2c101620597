"""sloshrom — replication of M. Farid & O. V. Gendelman, *Response regimes in equivalent
mechanical model of moderately nonlinear liquid sloshing*.

Public API (the names code outside the package uses):

* :class:`Params` — the parameter object (ε, σ, β, k, λ, A), eq. (6);
* closed-form thresholds: :func:`lambda_sn_critical` (17), :func:`a_sn_critical` (18),
  :func:`lambda_hopf_critical` (25), :func:`a_smr_critical` (45);
* :func:`fixed_points` — steady states of the averaged system (11) with stability, (12)–(14), (22);
* numerical loci of (11): :func:`sn_locus`, :func:`hopf_locus`;
* the two-parameter bifurcation structure of (11): :func:`bifurcation_curves` (fold and Hopf curves in
  (λ, A) by pseudo-arclength continuation), :func:`codim2_points` (cusp, Bautin, fold–Hopf,
  Bogdanov–Takens), :func:`hopf_lambda_max` (the largest λ of the Hopf set, against (25)),
  :func:`hopf_criticality` (first Lyapunov coefficient l₁ of each Hopf point at p.lam);
* :func:`simulate` — the full equations of motion (5);
* :func:`classify_regime` — the response regime of (5) from an initial state (periodic, weak-qp,
  smr, irregular), :mod:`~sloshrom.full.regimes`.

Each concept has its own module: :mod:`~sloshrom.model.equations_of_motion` (5)–(8),
:mod:`~sloshrom.averaged.slow_flow` (9)–(11), :mod:`~sloshrom.averaged.fixed_points` (12)–(14),
:mod:`~sloshrom.averaged.stability` (22)–(23), :mod:`~sloshrom.averaged.saddle_node` (15)–(20),
:mod:`~sloshrom.averaged.hopf` (24)–(25), :mod:`~sloshrom.averaged.slow_invariant_manifold` (26)–(45),
:mod:`~sloshrom.full.simulation`.
"""

from ._version import __version__
from .averaged.continuation import bifurcation_curves, codim2_points, hopf_lambda_max
from .averaged.criticality import hopf_criticality
from .averaged.hopf import hopf_locus, lambda_hopf_critical
from .model.params import Params, ParameterError
from .averaged.fixed_points import FixedPoint, fixed_points
from .full.regimes import classify_regime
from .averaged.saddle_node import a_sn_critical, lambda_sn_critical, sn_locus
from .full.simulation import SimulationResult, SolverOptions, simulate
from .averaged.slow_invariant_manifold import a_smr_critical

__all__ = [
    "__version__",
    "Params",
    "ParameterError",
    "FixedPoint",
    "fixed_points",
    "lambda_sn_critical",
    "a_sn_critical",
    "lambda_hopf_critical",
    "a_smr_critical",
    "sn_locus",
    "hopf_locus",
    "bifurcation_curves",
    "codim2_points",
    "hopf_lambda_max",
    "hopf_criticality",
    "simulate",
    "classify_regime",
    "SimulationResult",
    "SolverOptions",
]
