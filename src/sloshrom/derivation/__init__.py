"""Machine-checked derivation of the paper, and its comparison with the printed equations.

* :mod:`.equations`, :mod:`.averaging`, :mod:`.periodic`, :mod:`.stability`, :mod:`.hopf`,
  :mod:`.multiple_scales`, :mod:`.slow_invariant_manifold` derive, with sympy and from the energies (1)–(3) on,
  every equation of sections 2–3 and Appendices A–E; no step uses a printed form.
* :mod:`.printed` holds the printed forms, each transcribed once under its number, as sympy;
  :mod:`.printed_latex` the same forms as the paper prints them (its LaTeX, copied verbatim).
* :mod:`.printed_vs_derived` compares them, one verdict per equation (:data:`~.printed_vs_derived.VERDICTS`).
* :mod:`.effects` computes what each difference does to the numbers, at the paper's
  parameter sets; :mod:`.errata` renders ERRATA.md from all that and numbers its errata E1, E2, …
  (:func:`.errata.errata_numbers`).

The derivation is cached (:mod:`.cache`): ``cached_derivation()`` returns a dict of sympy
objects keyed like ``"eq24.Omega_H"`` or ``"appC"``.
"""

from .cache import cached_derivation, derive_all

__all__ = ["cached_derivation", "derive_all"]
