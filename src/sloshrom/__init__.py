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

from importlib import import_module

from ._version import __version__

#: public name -> the module that defines it. The package imports nothing else at ``import sloshrom``: each
#: name is imported on first use (PEP 562 module ``__getattr__``), so a notebook that needs only
#: :class:`Params` and the closed forms does not pay for numba's and scipy's import (~0.6 s, about 29 % of
#: a figure notebook's run).
_LAZY = {
    "Params": "sloshrom.model.params",
    "ParameterError": "sloshrom.model.params",
    "FixedPoint": "sloshrom.averaged.fixed_points",
    "fixed_points": "sloshrom.averaged.fixed_points",
    "lambda_sn_critical": "sloshrom.averaged.saddle_node",
    "a_sn_critical": "sloshrom.averaged.saddle_node",
    "sn_locus": "sloshrom.averaged.saddle_node",
    "lambda_hopf_critical": "sloshrom.averaged.hopf",
    "hopf_locus": "sloshrom.averaged.hopf",
    "a_smr_critical": "sloshrom.averaged.slow_invariant_manifold",
    "bifurcation_curves": "sloshrom.averaged.continuation",
    "codim2_points": "sloshrom.averaged.continuation",
    "hopf_lambda_max": "sloshrom.averaged.continuation",
    "hopf_criticality": "sloshrom.averaged.criticality",
    "simulate": "sloshrom.full.simulation",
    "SimulationResult": "sloshrom.full.simulation",
    "SolverOptions": "sloshrom.full.simulation",
    "classify_regime": "sloshrom.full.regimes",
}

#: the layers (subpackages), imported on first attribute access too
_SUBPACKAGES = (
    "numerics",
    "model",
    "averaged",
    "full",
    "studies",
    "figures",
    "provenance",
    "derivation",
    "pipeline",
    "validation",
)


def __getattr__(name: str):
    """``sloshrom.X`` for a public name X: imported from its module on first use, then cached here."""
    module = _LAZY.get(name)
    if module is None:
        if name in _SUBPACKAGES:
            # ``sloshrom.full.simulation`` etc. after a bare ``import sloshrom``, as when this file imported them
            return import_module(f"{__name__}.{name}")
        raise AttributeError(f"module 'sloshrom' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_LAZY))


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
