"""One figure style for every figure of the paper, and a deterministic save of PNG, PDF and CSV.

Every notebook builds its plotted data as a :class:`Series` list (one entry per drawn line or
marker set), turns it into one tidy table with :func:`series_frame`, draws *from that table*
with :func:`draw`, and writes the figure and the table with :func:`save_figure`. So the CSV is
exactly what is drawn, and a figure can be redrawn from its CSV alone.

CSV layout (one row per plotted point)::

    panel, series, segment, x, y

``panel`` names the axes (e.g. ``"a"``), ``series`` the line or marker set, ``segment`` numbers the
unbroken pieces of a line (a new segment starts where the line is interrupted, e.g. where the
stability of a branch changes). The meaning of ``x`` and ``y`` per panel is written in ``#``
comment lines at the top of the file (read with ``pandas.read_csv(path, comment="#")``).

Reproducibility: the same inputs give byte-identical files — PNG without the ``Software`` tag,
PDF without ``CreationDate``, SVG with a fixed hash salt, floats written with Python's shortest
round-trip repr, ``\\n`` line ends.

Notebooks: :func:`figure` makes a figure that pyplot does not manage, so nothing draws or shows it behind
the notebook's back (the inline backend would render it twice at the end of the cell: once for pyplot's
redraw, once with a tight bounding box for the display, ~0.3-0.8 s a figure). A notebook shows the
figure by displaying what :func:`save_figure` returns (:class:`SavedFigure`): the saved PNG itself,
scaled to screen resolution (:class:`Preview`).
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib
from matplotlib.figure import Figure
import numpy as np
import pandas as pd

from ..model.params import require

__all__ = [
    "STYLE",
    "LABELS",
    "COLORS",
    "LINESTYLES",
    "Series",
    "series_frame",
    "draw",
    "use_style",
    "figure",
    "save_figure",
    "Preview",
    "SavedFigure",
    "read_figure_csv",
]

#: rcParams shared by every figure (applied by :func:`figure`).
STYLE = {
    "figure.dpi": 100,
    "font.size": 9,
    "axes.labelsize": 10,
    "axes.titlesize": 10,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "axes.grid": False,
    "lines.linewidth": 1.3,
    "lines.markersize": 7,
    "legend.frameon": False,
    "mathtext.fontset": "dejavuserif",
    "font.family": "DejaVu Serif",
    "savefig.bbox": "tight",
    "savefig.pad_inches": 0.05,
    "pdf.fonttype": 42,
    "svg.hashsalt": "sloshrom",
    "path.simplify": False,  # draw every point that is in the CSV
}

#: Axis labels in the paper's symbols.
LABELS = {
    "A": r"$A$",
    "lam": r"$\lambda$",
    "N": r"$N$",
    "N0": r"$N_0 = |\varphi_{20}|$",
    "sigma": r"$\sigma$",
    "beta_bar": r"$\bar{\beta} = \varepsilon\beta$",
    "tau": r"$\tau$",
    "w": r"$w$",
    "u": r"$u$",
    "v": r"$v$",
    "C2": r"$4|C(T_1)|^2$",
    "h_over_R": r"$h/R$",
    "mass_ratio": r"$m_n/m_F$",
}

#: Colours named by the paper's captions ("red", "blue", "black") and two neutrals.
COLORS = {"red": "#d62728", "blue": "#1f4fb4", "black": "#000000", "grey": "#7f7f7f", "green": "#2a8a2a"}

#: Line styles named by the paper's captions.
LINESTYLES = {"solid": "-", "dashed": "--", "dashdot": "-.", "dotted": ":"}


@dataclass
class Series:
    """One drawn line or marker set: points (x, y) on axes ``panel``.

    ``x``/``y`` may contain NaN only as explicit line breaks: each NaN-free run becomes one
    ``segment`` of the CSV (the NaNs themselves are not written). ``style`` holds matplotlib
    keyword arguments (not written to the CSV).
    """

    panel: str
    name: str
    x: np.ndarray
    y: np.ndarray
    style: dict = field(default_factory=dict)

    def __post_init__(self):
        self.x = np.asarray(self.x, dtype=float).ravel()
        self.y = np.asarray(self.y, dtype=float).ravel()
        require(
            self.x.shape == self.y.shape,
            "x, y",
            (self.x.shape, self.y.shape),
            "arrays of the same length",
            f"plotted series {self.panel}/{self.name}",
        )
        require(
            bool(np.all(np.isnan(self.x) == np.isnan(self.y))),
            "x, y",
            f"{self.panel}/{self.name}",
            "NaN at the same places in x and y (a NaN marks a line break)",
            f"plotted series {self.panel}/{self.name}",
        )
        require(
            bool(np.all(np.isfinite(self.x[~np.isnan(self.x)])) and np.all(np.isfinite(self.y[~np.isnan(self.y)]))),
            "x, y",
            f"{self.panel}/{self.name}",
            "finite values",
            f"plotted series {self.panel}/{self.name}",
        )


def _segments(s: Series) -> np.ndarray:
    """Segment number of each point (NaN points get -1)."""
    ok = ~np.isnan(s.x)
    starts = ok & ~np.concatenate([[False], ok[:-1]])
    seg = np.cumsum(starts) - 1
    return np.where(ok, seg, -1)


def series_frame(series: list[Series]) -> pd.DataFrame:
    """The tidy table ``panel, series, segment, x, y`` of every plotted point (NaN breaks dropped)."""
    names = [(s.panel, s.name) for s in series]
    require(len(set(names)) == len(names), "series", names, "unique (panel, name) pairs", "figure CSV")
    parts = []
    for s in series:
        seg = _segments(s)
        keep = seg >= 0
        parts.append(
            pd.DataFrame({"panel": s.panel, "series": s.name, "segment": seg[keep], "x": s.x[keep], "y": s.y[keep]})
        )
    return pd.concat(parts, ignore_index=True)


def draw(ax, frame: pd.DataFrame, panel: str, series: list[Series]) -> None:
    """Draw the rows of ``frame`` that belong to ``panel``, one matplotlib call per segment.

    Styles come from ``series`` (matched by name); a label is attached to the first segment only. A style with
    ``cells=(width, height)`` draws each point as the centre of a filled rectangle of that size in data units (a
    map's uniform cells: exact tiles, where square markers, sized in points, leave gaps or overlap); its other keys
    are those of :class:`matplotlib.collections.PolyCollection` (``facecolor``, ``hatch``, ``label``, ...).
    """
    styles = {s.name: s.style for s in series if s.panel == panel}
    sub = frame[frame["panel"] == panel]
    for name, style in styles.items():
        rows = sub[sub["series"] == name]
        if "cells" in style:
            _draw_cells(ax, rows["x"].to_numpy(), rows["y"].to_numpy(), style)
            continue
        for j, (_, seg) in enumerate(rows.groupby("segment", sort=True)):
            kw = dict(style)
            if j > 0:
                kw.pop("label", None)
            ax.plot(seg["x"].to_numpy(), seg["y"].to_numpy(), **kw)


def _draw_cells(ax, x: np.ndarray, y: np.ndarray, style: dict) -> None:
    """Rectangles of size ``style["cells"]`` centred at (x, y), as one PolyCollection (antialiasing off, so that
    neighbouring cells meet without a seam)."""
    from matplotlib.collections import PolyCollection

    kw = dict(style)
    w, h = kw.pop("cells")
    dx, dy = np.array([-1, 1, 1, -1]) * w / 2, np.array([-1, -1, 1, 1]) * h / 2
    verts = np.stack([x[:, None] + dx, y[:, None] + dy], axis=2)
    kw.setdefault("linewidths", 0)
    kw.setdefault("antialiased", False)
    ax.add_collection(PolyCollection(verts, **kw))


def use_style() -> None:
    """Apply :data:`STYLE` to matplotlib's global rcParams (each notebook is its own process)."""
    matplotlib.rcParams.update(STYLE)


def figure(nrows: int = 1, ncols: int = 1, width: float = 6.4, height: float = 3.6, **kw):
    """A new figure in the shared style: ``(fig, axes)`` like :func:`matplotlib.pyplot.subplots` (``kw``:
    its ``sharex``, ``sharey``, ``squeeze``, ``width_ratios``, ``height_ratios``, ``subplot_kw``,
    ``gridspec_kw``), constrained layout.

    The figure is not registered with pyplot (module docstring): no backend draws or displays it
    implicitly, and it needs no ``pyplot.close``. A notebook shows it by displaying the result of
    :func:`save_figure`.
    """
    use_style()
    fig = Figure(figsize=(width, height), layout="constrained")
    return fig, fig.subplots(nrows, ncols, **kw)


def _header(title: str, axes_meaning: dict[str, tuple[str, str]], notes: list[str]) -> str:
    lines = [f"# {title}", "# columns: panel, series, segment, x, y (one row per plotted point)"]
    for panel, (xm, ym) in axes_meaning.items():
        lines.append(f"# panel {panel}: x = {xm}; y = {ym}")
    lines += [f"# {n}" for n in notes]
    return "\n".join(lines) + "\n"


def save_figure(
    fig,
    frame: pd.DataFrame,
    stem,
    dpi: int,
    title: str,
    axes_meaning: dict[str, tuple[str, str]],
    notes: list[str] | None = None,
) -> SavedFigure:
    """Write ``stem``.png (``dpi``), ``stem``.pdf and ``stem``.csv, byte-reproducibly.

    ``axes_meaning`` maps each panel of ``frame`` to the meaning of its (x, y) (symbol and
    equation), written as the CSV header together with ``title`` and ``notes``.
    Returns the three paths (a :class:`SavedFigure`: a list that a notebook displays as the saved PNG).
    Each file's layout is the constrained layout its own ``savefig`` computes (the PDF's starts from where
    the PNG's left it); no layout pass runs before, so the files do not depend on whether or how often the
    figure was drawn for display (it never is: the figures are not pyplot's).
    """
    require(
        isinstance(dpi, (int, np.integer)) and dpi >= 200,
        "dpi",
        dpi,
        "an integer >= 200",
        "figure output: PNG at >= 200 dpi",
    )
    missing = sorted(set(frame["panel"]) - set(axes_meaning))
    require(
        not missing,
        "axes_meaning",
        sorted(axes_meaning),
        f"an entry for every panel (missing {missing})",
        "figure CSV header",
    )
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    png, pdf, csv = (stem.with_suffix(s) for s in (".png", ".pdf", ".csv"))
    use_style()
    fig.savefig(png, dpi=dpi, metadata={"Software": None})
    fig.savefig(pdf, metadata={"CreationDate": None})
    buf = io.StringIO()
    buf.write(_header(title, axes_meaning, notes or []))
    frame.to_csv(buf, index=False, lineterminator="\n")
    csv.write_text(buf.getvalue(), encoding="utf-8", newline="")
    return SavedFigure([png, pdf, csv], dpi)


@dataclass(frozen=True)
class Preview:
    """A saved PNG as a notebook shows it: the file ``png`` (written at ``dpi``) scaled to the screen
    resolution ``figure.dpi`` of :data:`STYLE`, the size the inline backend showed a figure at. IPython
    displays it through :meth:`_repr_png_`; no figure is drawn again, and the 300-dpi file itself is not
    embedded (the executed notebooks are published)."""

    png: Path
    dpi: int

    def _repr_png_(self) -> bytes:
        from PIL import Image  # matplotlib's own dependency (its PNG writer)

        with Image.open(self.png) as im:
            scale = STYLE["figure.dpi"] / self.dpi
            # each pixel the mean of the saved pixels it covers (3 x 3 at 300 dpi); as small as the inline
            # backend's own image, where a sharper filter's ringing made it ~1.5 times larger
            small = im.resize((max(1, round(im.width * scale)), max(1, round(im.height * scale))), Image.Resampling.BOX)
        if small.mode == "RGBA" and small.getchannel("A").getextrema()[0] == 255:
            small = small.convert("RGB")  # opaque: the alpha channel carries nothing
        buf = io.BytesIO()
        small.save(buf, format="png")
        return buf.getvalue()

    def __repr__(self) -> str:
        return f"{self.png.as_posix()} ({self.dpi} dpi), shown at {STYLE['figure.dpi']} dpi"


class SavedFigure(list):
    """The paths ``[png, pdf, csv]`` written by :func:`save_figure` (a list), displayed by IPython as the
    saved PNG (:class:`Preview`): a notebook cell ending in ``pl.save_figure(...)`` shows the figure."""

    def __init__(self, paths, dpi: int):
        super().__init__(paths)
        self.dpi = int(dpi)

    @property
    def preview(self) -> Preview:
        """The PNG (first path) at screen resolution."""
        return Preview(self[0], self.dpi)

    def _repr_png_(self) -> bytes:
        return self.preview._repr_png_()


def read_figure_csv(path) -> pd.DataFrame:
    """Read a figure CSV written by :func:`save_figure` (the ``#`` header is skipped)."""
    return pd.read_csv(path, comment="#")
