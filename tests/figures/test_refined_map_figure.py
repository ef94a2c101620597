"""The refined regime map's plotted series (sloshrom.figures.study_figures.refined_map_series) and the cells style of
sloshrom.figures.plotting.draw: every fine node drawn once, in a cell of its own label."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pandas as pd
from matplotlib.collections import PolyCollection

from sloshrom.figures import plotting as pl
from sloshrom.figures.study_figures import refined_map_series


def _refined(levels=1):
    """A 3 x 3 uniform map with one differing corner node, refined once by hand (every node of the 5 x 5 fine grid
    in the lower-left quarter computed, the rest filled)."""
    rows = []
    for I in range(5):
        for J in range(5):
            uniform = I % 2 == 0 and J % 2 == 0
            if not (uniform or (I <= 2 and J <= 2)):
                continue
            odd = I == 0 and J == 0
            rows.append(
                {
                    "I": I,
                    "J": J,
                    "level": 0 if uniform else 1,
                    "lam": 0.1 + 0.1 * I / 2,
                    "A": 0.2 + 0.4 * J / 2,
                    "found": "2P" if odd else "1P",
                    "modulated_found": "none",
                    "agree": not odd,
                    "predicted": "1P",
                }
            )
    sim = pd.DataFrame(rows)
    pred = sim[sim["level"] == 0][["I", "J", "level", "lam", "A", "predicted"]]
    return sim, pred, {"levels": levels, "grid": [3, 3], "effective": [5, 5]}


def test_every_fine_node_is_in_exactly_one_drawn_cell_of_its_label():
    sim, pred, record = _refined()
    empty = pd.DataFrame(columns=["curve", "lam", "A"])
    series = refined_map_series(sim, pred, record, empty, empty)
    frame = pl.series_frame(series)
    found = [s for s in series if s.panel == "a" and s.name.startswith("found ")]
    area = sum(len(s.x) * int(re.search(r"side (\d+)", s.name).group(1)) ** 2 for s in found)
    assert area == 25  # the 5 x 5 fine grid, each node once
    two = [s for s in found if s.name.startswith("found 2P ")]
    assert len(two) == 1 and np.allclose(two[0].x, [0.1]) and np.allclose(two[0].y, [0.2])  # the one node (0, 0)
    assert np.allclose(two[0].style["cells"], (0.05, 0.2))  # one fine spacing in lam and in A
    hatched = [s for s in series if s.name.startswith("disagrees with (11) True")]
    assert len(hatched) == 1 and len(hatched[0].x) == 1
    assert set(frame["panel"]) == {"a", "b"}


def test_cells_are_drawn_as_rectangles_centred_on_the_points():
    fig, ax = pl.figure(1, 1)
    s = pl.Series("a", "cells", [1.0, 3.0], [2.0, 2.0], dict(cells=(2.0, 1.0), facecolor="r", label="c"))
    pl.draw(ax, pl.series_frame([s]), "a", [s])
    (coll,) = [c for c in ax.collections if isinstance(c, PolyCollection)]
    verts = coll.get_paths()[0].vertices[:4]
    assert np.allclose(sorted(map(tuple, verts)), [(0.0, 1.5), (0.0, 2.5), (2.0, 1.5), (2.0, 2.5)])
    assert coll.get_label() == "c" and len(coll.get_paths()) == 2
