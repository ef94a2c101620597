"""Plotted series of the regime studies (:mod:`sloshrom.studies`): the regime maps, the basins of attraction
and the averaged-vs-full comparison, as :class:`~sloshrom.figures.plotting.Series` whose CSV holds exactly the
plotted data. The studies compute; this module only decides what is drawn and how.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..numerics.quadtree import blocks
from ..studies.basins import basin_shares
from ..studies.refined_maps import fine_images
from . import plotting as pl

__all__ = [
    "CLASS_COLORS",
    "MODULATED_COLORS",
    "map_series",
    "refined_map_series",
    "sweep_series",
    "basin_series",
    "comparison_series",
]

#: Marker colours of the found classes and of the modulated-response types (figures).
CLASS_COLORS = {
    "1P": "#9ecae1",
    "2P": "#3182bd",
    "3P": "#08306b",
    "1P+M": "#fd8d3c",
    "2P+M": "#d94801",
    "3P+M": "#7f2704",
    "M": "#31a354",
    "E": "#bdbdbd",
}
MODULATED_COLORS = {
    "none": "#e0e0e0",
    "weak-qp": "#1f78b4",
    "smr": "#e31a1c",
    "irregular": "#6a3d9a",
    "smr+weak-qp": "#ff7f00",
    "irregular+smr": "#8c2d04",
    "irregular+weak-qp": "#9e9ac8",
    "irregular+smr+weak-qp": "#000000",
}


def map_series(
    points: pd.DataFrame,
    boundaries: pd.DataFrame,
    full_model: pd.DataFrame,
    marker_size: float = 2.0,
    x: str = "lam",
    y: str = "A",
):
    """Plotted series of a regime map (:mod:`sloshrom.figures.plotting`): panel ``a`` = class found per grid
    point (``x`` marks disagreement with (11)), panel ``b`` = modulated response found; both with
    the SN, Hopf and A_SMR curves of the analysis and the fold / Neimark–Sacker points of the full model (curves in
    (λ, A)). The grid's axes are the columns ``x`` and ``y`` of ``points`` (the sweep's: σ, β)."""
    series = []
    for cls in sorted(set(points["found"]), key=lambda c: (c not in CLASS_COLORS, c)):
        d = points[points["found"] == cls]
        series.append(
            pl.Series(
                "a",
                f"found {cls}",
                d[x],
                d[y],
                dict(ls="none", marker="s", ms=marker_size, mew=0, color=CLASS_COLORS.get(cls, "#777777"), label=cls),
            )
        )
    bad = points[~points["agree"].astype(bool)]
    series.append(
        pl.Series(
            "a",
            "disagrees with (11)",
            bad[x],
            bad[y],
            dict(ls="none", marker="x", ms=marker_size * 0.9, mew=0.4, color="k", label="found ≠ (11)"),
        )
    )
    for mod in sorted(set(points["modulated_found"]), key=lambda m: (m != "none", m)):
        d = points[points["modulated_found"] == mod]
        color = MODULATED_COLORS.get(mod, "#ff7f00")
        series.append(
            pl.Series(
                "b",
                f"modulated {mod}",
                d[x],
                d[y],
                dict(ls="none", marker="s", ms=marker_size, mew=0, color=color, label=mod),
            )
        )
    return series + _curve_series(boundaries, full_model)


def _curve_series(boundaries: pd.DataFrame, full_model: pd.DataFrame) -> list:
    """The SN, Hopf and A_SMR curves of the analysis and the full model's folds and NS points, on both panels."""
    series = []
    styles = {
        "SN": dict(ls="none", marker=".", ms=2.2, color="k", label="SN of (11)"),
        "Hopf": dict(ls="none", marker=".", ms=2.2, color="#b2182b", label="Hopf of (11)"),
        "A_SMR": dict(ls="-", lw=1.2, color="#f781bf", label=r"$A_{crit,SMR}$ (45)"),
        "fold_full": dict(ls="none", marker="^", ms=2.6, mfc="none", mew=0.6, color="k", label="fold of (8)"),
        "ns_full": dict(ls="none", marker="o", ms=2.6, mfc="none", mew=0.6, color="#b2182b", label="NS of (8)"),
    }
    curves = pd.concat([boundaries, full_model], ignore_index=True)
    for panel in "ab":
        for name, style in styles.items():
            d = curves[curves["curve"] == name].sort_values("lam")
            if len(d):
                series.append(pl.Series(panel, name, d["lam"], d["A"], dict(style)))
    return series


def _block_series(panel, name, image, lams, As, largest, style, listed_first):
    """Series of the uniform squares of ``image`` (:func:`~sloshrom.numerics.quadtree.blocks`), one per label and
    side: ``<name> <label> (side n)`` with the squares' centres, each drawn as a cell n fine spacings wide
    (:func:`~sloshrom.figures.plotting.draw`, ``cells``). ``style(label)``: the style of a label's cells; the labels
    in ``listed_first`` (those with a colour of their own) come first, each group in name order."""
    values = sorted(set(image.ravel().tolist()), key=lambda v: (isinstance(v, str) and v not in listed_first, str(v)))
    codes = {v: n for n, v in enumerate(values)}
    b = blocks(np.vectorize(codes.get, otypes=[np.int64])(image), largest)
    dl, da = (lams[-1] - lams[0]) / (len(lams) - 1), (As[-1] - As[0]) / (len(As) - 1)
    out = []
    for v in values:
        mine = b[b[:, 3] == codes[v]]
        for n, side in enumerate(sorted(set(mine[:, 2].tolist()), reverse=True)):
            sq = mine[mine[:, 2] == side]
            kw = dict(style(v), cells=(side * dl, side * da))
            if n:
                kw.pop("label", None)
            x = lams[0] + (sq[:, 0] + (side - 1) / 2) * dl
            y = As[0] + (sq[:, 1] + (side - 1) / 2) * da
            out.append(pl.Series(panel, f"{name} {v} (side {side})", x, y, kw))
    return out


def refined_map_series(
    simulated: pd.DataFrame, predicted: pd.DataFrame, record: dict, boundaries: pd.DataFrame, full_model: pd.DataFrame
):
    """Plotted series of a refined regime map (:mod:`sloshrom.studies.refined_maps`: the nodes of its two quadtrees,
    refined.csv and refined_predicted.csv; ``record``: its refined.json):
    as :func:`map_series`, on the fine grid of effective resolution ``record["effective"]``, drawn as the uniform
    squares of each label (series ``found <class> (side n)``, ``disagrees with (11) True (side n)``, ``modulated
    <types> (side n)``: the centres of cells n fine spacings wide, every fine node in exactly one; hatched where
    the class found differs from (11))."""
    levels = int(record["levels"])
    images = fine_images(simulated, predicted, record["grid"], levels)
    uniform = simulated[simulated["level"] == 0]
    lams = np.linspace(uniform["lam"].min(), uniform["lam"].max(), images["found"].shape[0])
    As = np.linspace(uniform["A"].min(), uniform["A"].max(), images["found"].shape[1])
    largest = 4 * 2**levels  # four cells of the uniform grid

    def square(color, label):
        return dict(facecolor=color, label=label)

    series = _block_series(
        "a",
        "found",
        images["found"],
        lams,
        As,
        largest,
        lambda c: square(CLASS_COLORS.get(c, "#777777"), c),
        CLASS_COLORS,
    )
    disagree = ~images["agree"]
    if disagree.any():
        crosses = _block_series(
            "a",
            "disagrees with (11)",
            disagree,
            lams,
            As,
            largest,
            lambda v: dict(facecolor="none", edgecolor="k", hatch="xxxx", linewidths=0, label="found ≠ (11)"),
            {},
        )
        # only the cells where it disagrees are hatched
        series += [s for s in crosses if " True " in s.name]
    series += _block_series(
        "b",
        "modulated",
        images["modulated_found"],
        lams,
        As,
        largest,
        lambda m: square(MODULATED_COLORS.get(m, "#ff7f00"), m),
        MODULATED_COLORS,
    )
    return series + _curve_series(boundaries, full_model)


def sweep_series(points: pd.DataFrame, marker_size: float = 2.0, mark: tuple | None = None):
    """Plotted series of the regime sweep over (σ, β) (:mod:`sloshrom.studies.regime_sweep`): the regime map's
    panels (:func:`map_series` on the σ, β columns; no curve, since (45) and (32) do not depend on σ, β) and, on
    both, the parameter set it sweeps from, ``mark`` = (name, σ, β), as a star."""
    empty = pd.DataFrame(columns=["curve", "lam", "A"])
    series = map_series(points, empty, empty, marker_size, x="sigma", y="beta")
    if mark is not None and mark[1] is not None:
        name, sig, bet = mark
        style = dict(ls="none", marker="*", ms=9, mfc="white", mec="k", mew=0.8, label=f"{name} set")
        series += [pl.Series(panel, f"{name} set", [sig], [bet], dict(style)) for panel in "ab"]
    return series


# ---------------------------------------------------------------- workflow jobs (sloshrom.pipeline.jobs)
# prm: {"name": map name, "map": regimes: maps: <name>, "regimes": the keys of regimes: every job reads, ...}


def basin_series(df: pd.DataFrame, panel: str, axes: tuple, marker_size: float = 2.0):
    """Plotted series of one basin plane (:mod:`sloshrom.figures.plotting`): one marker set per attractor,
    labelled with its share."""
    palette = ["#3182bd", "#fd8d3c", "#31a354", "#e31a1c", "#6a3d9a", "#8c564b", "#17becf"]
    shares = basin_shares(df)
    out = []
    for n, (a, sh) in enumerate(zip(shares["attractor"], shares["share"])):
        d = df[df["attractor"] == a]
        color = {"weak-qp": "#1f78b4", "smr": "#e31a1c", "irregular": "#6a3d9a", "escape": "#969696"}.get(
            a, palette[n % len(palette)]
        )
        out.append(
            pl.Series(
                panel,
                a,
                d[axes[0]],
                d[axes[1]],
                dict(
                    ls="none",
                    marker="s",
                    ms=marker_size,
                    mew=0,
                    color=color,
                    label=f"{a.replace(' (Floquet-stable orbit)', '')}: {sh:.1%}",
                ),
            )
        )
    return out


def comparison_series(series: pd.DataFrame, case: str, periods: int | None = None):
    """Plotted series (:mod:`sloshrom.figures.plotting`) of one case of the comparison table written by the
    workflow (columns case, period, N_full, N_avg, error): panel ``case``, the two envelopes and
    their difference, over the first ``periods`` periods (all if None)."""
    d = series[series["case"] == case]
    if periods is not None:
        d = d[d["period"] < periods]
    x = d["period"].to_numpy() + 0.5
    return [
        pl.Series(case, "N_full", x, d["N_full"], dict(color="k", lw=0.9, label="(8): ⟨N⟩ per period")),
        pl.Series(case, "N_avg", x, d["N_avg"], dict(color="#e31a1c", lw=0.9, ls="--", label="(11)")),
        pl.Series(case, "error", x, d["error"], dict(color="#1f78b4", lw=0.7, label="|difference|")),
    ]
