"""Shared figure style and deterministic save: the CSV is the plotted data; rebuilds are byte-identical."""

import hashlib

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
    paths = pl.save_figure(
        fig, frame, stem, dpi, title="test figure", axes_meaning={"a": ("x", "y"), "b": ("x", "y")}, notes=["a note"]
    )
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


def test_figure_is_not_managed_by_pyplot():
    """Issue 12: a pyplot figure is drawn twice more by a notebook's inline backend at the end of the cell
    (pyplot's redraw and the tight-bbox display); the figures of pl.figure are drawn only when saved."""
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    fig, axes = pl.figure(1, 2, sharey=True)
    assert plt.get_fignums() == before and len(axes) == 2
    assert axes[0].get_shared_y_axes().joined(axes[0], axes[1])  # pyplot.subplots' keywords reach the axes
    assert fig.get_layout_engine() is not None and fig.dpi == pl.STYLE["figure.dpi"]


def test_saved_figure_is_the_paths_and_displays_as_the_png_at_screen_resolution(tmp_path):
    _, paths = _build(tmp_path / "fig", dpi=300)
    assert paths == [tmp_path / "fig.png", tmp_path / "fig.pdf", tmp_path / "fig.csv"]
    assert paths.preview == pl.Preview(tmp_path / "fig.png", 300) and "shown at 100 dpi" in repr(paths.preview)
    import io

    shown = paths._repr_png_()
    with Image.open(io.BytesIO(shown)) as im, Image.open(paths[0]) as saved:
        scale = pl.STYLE["figure.dpi"] / 300
        assert im.size == (round(saved.width * scale), round(saved.height * scale))
        assert im.mode == "RGB"  # opaque figure: no alpha channel in the notebook
    assert len(shown) < paths[0].stat().st_size  # the 300-dpi file itself is not what a notebook embeds


def test_preview_pixel_is_the_mean_of_the_saved_pixels_it_covers(tmp_path):
    """The notebook shows the saved image itself, box-averaged to 100 dpi, not another drawing."""
    import io

    rng = np.random.default_rng(0)
    saved = rng.integers(0, 256, size=(6, 9, 3), dtype=np.uint8)  # 2 x 3 blocks of 3 x 3 pixels "at 300 dpi"
    Image.fromarray(saved, "RGB").convert("RGBA").save(tmp_path / "f.png")
    with Image.open(io.BytesIO(pl.Preview(tmp_path / "f.png", 300)._repr_png_())) as im:
        shown = np.asarray(im, dtype=float)
    assert shown.shape == (2, 3, 3)
    mean = saved.astype(float).reshape(2, 3, 3, 3, 3).mean(axis=(1, 3))
    assert np.abs(shown - mean).max() <= 1.0  # PIL rounds in fixed point
