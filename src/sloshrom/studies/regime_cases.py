"""The cases the regime studies run, named once: the time-history figures of sections 4-5 and the
coexistence cases of the basin study. Used by the job functions and by the workflow's rule files
(sloshrom.pipeline.jobs, sloshrom.pipeline.rules), so that the two cannot disagree.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..model.params import Params

__all__ = ["FIGURE_CASE_SECTIONS", "BASIN_SECTIONS", "SWEEP_SIZES", "figure_cases", "basin_case_names", "basin_cases"]

#: config sections of the time-history figures (Figs. 10-13, 14d, 15c) that the figure-case and
#: averaged-vs-full jobs rerun; Fig. 11 gives two cases (initial states y0_a, y0_b)
FIGURE_CASE_SECTIONS = ("fig10", "fig11", "fig12", "fig13", "fig14d", "fig15c")

#: config sections the basin cases are read from (besides ``regimes: basins:``)
BASIN_SECTIONS = ("fig06", "fig11", "fig12")

#: the grids of config section ``sweep: sizes``: ``full`` (target ``sweep``, hours on 2 cores) and ``published``
#: (target ``sweep_published``, the gallery's figure, minutes); named here, beside the other names the workflow's
#: wildcards take, so that the Snakefile need not import the sweep (and numba with it) at every start
SWEEP_SIZES = ("full", "published")

_PICK = ("eps", "k", "sigma", "beta", "lam", "A")


def figure_cases(sections: Mapping, which: tuple = FIGURE_CASE_SECTIONS) -> list[tuple[str, Params, list]]:
    """(name, Params, y0) of every time-history figure (of ``which``, in their order), from ``sections`` (config
    section name -> values)."""
    out = []
    for fig in which:
        c = sections[fig]
        p = Params.from_mapping(c)
        if fig == "fig11":
            out += [("fig11a", p, c["y0_a"]), ("fig11b", p, c["y0_b"])]
        else:
            out.append((fig, p, c["y0"]))
    return out


def basin_case_names(n_fig6b_points: int) -> list[str]:
    """The basin cases: Figs. 11 and 12, the points 1..n of Fig. 6b, and the SMR-set coexistence case."""
    return ["fig11", "fig12", *(f"fig6b_point{n}" for n in range(1, n_fig6b_points + 1)), "smr_coexistence"]


def basin_cases(sections: Mapping) -> dict[str, dict]:
    """Parameters (eps, k, sigma, beta, lam, A) of every basin case, in the order of
    :func:`basin_case_names`, from the sections ``fig06``, ``fig11``, ``fig12`` and ``regimes``."""
    f6, f11, f12 = sections["fig06"], sections["fig11"], sections["fig12"]
    cases = {"fig11": {k: f11[k] for k in _PICK}, "fig12": {k: f12[k] for k in _PICK}}
    for n, A in enumerate(f6["A_points"], start=1):
        cases[f"fig6b_point{n}"] = {
            "eps": f6["eps"],
            "k": f6["k"],
            "sigma": f6["sigma"],
            "beta": f6["beta_points"],
            "lam": f6["lam_points"],
            "A": A,
        }
    cases["smr_coexistence"] = dict(sections["regimes"]["basins"]["smr_coexistence"])
    return cases
