"""Shared figure style and deterministic save: the CSV is the plotted data; rebuilds are byte-identical."""
import hashlib

import matplotlib
import numpy as np
import pytest
from PIL import Image

from sloshrom import ParameterError
from sloshrom.figures import plotting as pl


def _series():
    x = np.linspace(0.0, 1.0, 7)
    y = np.sin(3 * x) + 1 / 3
    y_broken = y.copy()
    y_broken[3] = np.nan
    x_broken = np.where(np.isnan(y_broken), np.nan, x)
    return [
        pl.Series("a", "line", x, y, dict(color="k", label="line")),
        pl.Series("a", "broken", x_broken, y_broken, dict(color="r", ls="--", label="broken")),
        pl.Series("b", "points", [0.1, 0.2], [np.pi, np.e], dict(ls="none", marker="^")),
    ]


def _build(stem, dpi=200):
    series = _series()
    frame = pl.series_frame(series)
    fig, axes = pl.figure(1, 2)
    for ax, panel in zip(axes, "ab"):
        pl.draw(ax, frame, panel, series)
        ax.set_xlabel(pl.LABELS["A"])
    paths = pl.save_figure(fig, frame, stem, dpi, title="test figure",
                           axes_meaning={"a": ("x", "y"), "b": ("x", "y")}, notes=["a note"])
    matplotlib.pyplot.close(fig)
    return frame, paths


def test_segments_follow_nan_breaks_and_nans_are_not_written():
    frame = pl.series_frame(_series())
    broken = frame[frame["series"] == "broken"]
    assert len(broken) == 6 and broken["segment"].tolist() == [0, 0, 0, 1, 1, 1]
    assert not frame[["x", "y"]].isna().any().any()


def test_csv_round_trips_exactly_and_names_the_axes(tmp_path):
    frame, (png, pdf, csv) = _build(tmp_path / "fig")
    back = pl.read_figure_csv(csv)
    assert back.columns.tolist() == ["panel", "series", "segment", "x", "y"]
    assert np.array_equal(back["x"].to_numpy(), frame["x"].to_numpy())  # bit-exact floats
    assert np.array_equal(back["y"].to_numpy(), frame["y"].to_numpy())
    head = csv.read_text().splitlines()[:5]
    assert head[0] == "# test figure" and "# panel a: x = x; y = y" in head


def test_draw_plots_exactly_the_table(tmp_path):
    series = _series()
    frame = pl.series_frame(series)
    fig, ax = pl.figure()
    pl.draw(ax, frame, "a", series)
    lines = ax.get_lines()
    assert len(lines) == 3  # one line, the broken one in two segments
    drawn = np.concatenate([ln.get_ydata() for ln in lines])
    assert np.array_equal(np.sort(drawn), np.sort(frame[frame["panel"] == "a"]["y"].to_numpy()))
    matplotlib.pyplot.close(fig)


def test_rebuild_is_byte_identical_and_png_has_the_requested_dpi(tmp_path):
    _, first = _build(tmp_path / "one" / "fig", dpi=250)
    _, second = _build(tmp_path / "two" / "fig", dpi=250)
    digest = lambda p: hashlib.sha256(p.read_bytes()).hexdigest()  # noqa: E731
    assert [digest(p) for p in first] == [digest(p) for p in second]
    assert b"CreationDate" not in first[1].read_bytes()
    with Image.open(first[0]) as im:
        # PNG stores pixels per metre as an integer: 250 dpi = 9842.5 px/m, read back within 0.5 px/m = 0.0127 dpi
        assert im.info["dpi"] == pytest.approx((250, 250), abs=0.013)
        assert "Software" not in im.info


def test_bad_inputs(tmp_path):
    with pytest.raises(ParameterError, match="dpi"):
        _build(tmp_path / "x", dpi=100)
    with pytest.raises(ParameterError, match="same length"):
        pl.Series("a", "s", [1, 2], [1])
    with pytest.raises(ParameterError, match="finite"):
        pl.Series("a", "s", [1, np.inf], [1, 2])
    with pytest.raises(ParameterError, match="unique"):
        s = pl.Series("a", "s", [1], [1])
        pl.series_frame([s, s])
    frame = pl.series_frame(_series())
    fig, _ = pl.figure()
    with pytest.raises(ParameterError, match="every panel"):
        pl.save_figure(fig, frame, tmp_path / "y", 200, "t", axes_meaning={"a": ("x", "y")})
    matplotlib.pyplot.close(fig)
