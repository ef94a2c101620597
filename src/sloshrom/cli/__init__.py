"""The ``sloshrom`` command line (``[project.scripts]``; ``python -m sloshrom`` does the same).

It sits on top of every layer of the library and adds no mathematics: each subcommand prints what a
library function computes, at a parameter set given the same way everywhere (:mod:`.options`).

* ``sloshrom thresholds``: λ_cr,SN (17), λ_cr,H (25), A_cr,SMR (45), closed form and numerical route
  (:mod:`.threshold_report`);
* ``sloshrom fixed-points``, ``sloshrom loci``, ``sloshrom regime``: :mod:`.analysis`;
* ``sloshrom figure FIG --out DIR``: one figure's notebook into DIR (:mod:`.figure`);
* ``sloshrom verify``: :func:`sloshrom.provenance.verify.main`, its options passed on.

Modules: :mod:`.app` (parser, dispatch, errors), :mod:`.options`, :mod:`.threshold_report`,
:mod:`.analysis`, :mod:`.figure`.
"""

from .app import build_parser, main

__all__ = ["main", "build_parser"]
