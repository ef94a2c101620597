"""``python -m sloshrom.pipeline.thresholds [config.yaml]``: the table of :func:`sloshrom.studies.thresholds.report`
at the paper's parameter sets as config.yaml states them (``errata: parameter_sets: fig6_8, fig13``, i.e.
the sets of ``parameter_sets`` with the λ, A at which the paper quotes them)."""

from __future__ import annotations

import sys

from ..model.params import Params
from ..studies.thresholds import report
from .config import read_config

__all__ = ["paper_sets", "main"]


def paper_sets(cfg: dict) -> dict[str, Params]:
    """The sets the thresholds are quoted at, from the resolved config: ``fig6_8`` and ``fig13``."""
    sets = cfg["errata"]["parameter_sets"]
    return {name: Params.from_mapping(sets[name]) for name in ("fig6_8", "fig13")}


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    print(report(paper_sets(read_config(argv[0] if argv else None))))


if __name__ == "__main__":  # pragma: no cover
    main()
