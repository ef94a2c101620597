"""Boundary-adaptive labelling of a plane: a quadtree on a uniform grid, refined only where labels change.

A labelled map (a regime map: an integer label at each node of an n_x × n_y grid) changes its label only across a
few curves. :func:`refine` computes the labels of the fine grid with ``levels`` halvings of the spacing, (n − 1)·2^L
+ 1 nodes per axis, at the nodes that a boundary can pass between:

* Level ℓ = 1 … L looks at the cells of side s = 2^(L−ℓ+1) fine steps whose four corners are computed. A cell is
  *mixed* when the computed nodes of its closed boundary (corners, and the edge midpoints that neighbouring cells
  computed) carry more than one label; its edge midpoints and centre are then computed. Computing them can show a
  change on an edge of a neighbouring cell whose corners agree (a boundary that crosses one edge twice): that cell
  becomes mixed as well, and so on until no cell of the level changes — the refinement follows a boundary along
  its length, not only where it crosses a corner.
* A cell with at least ``crowd`` (3) of its four edge neighbours refined is refined as well, mixed or not. Along a
  boundary a cell has one or two refined neighbours; three or four mean a region where labels change from node to
  node (a regime map's coexistence region, where some random initial states find a second response and others
  do not): there the corners' agreement says nothing about the inside, and such a *crowded* cell's descendants
  are refined at every level below, whatever their corners: the region is computed whole, with a ring of one
  cell (its eight neighbours) around it at each level, where its sparse changes at the edge lie.
* A cell that is never mixed is *uniform*: :func:`fill` gives its uncomputed nodes the label of its corners
  (the finest uniform cell containing a node decides). A feature that lies wholly inside a coarse cell and touches
  none of its computed nodes is missed: that is the method's one assumption, checked against a brute-force
  computation of the busiest window (:func:`busiest_window`; sloshrom.studies.refined_maps).

The cost grows with the boundaries' length: each level computes about three nodes per mixed cell, and a curve
crosses about twice as many cells at each level, against 4^L times the nodes for the brute-force fine grid.

:func:`blocks` compresses a label image into aligned uniform squares (an image quadtree), the plotted form of a
refined map.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["fine_shape", "refine", "fill", "blocks", "busiest_window", "UNKNOWN", "CROWD"]

#: the label of a node not computed
UNKNOWN = -1

#: a cell with at least this many of its four edge neighbours refined is crowded (module docstring): 3, since a
#: cell beside a boundary has one or two
CROWD = 3


def fine_shape(shape: tuple[int, int], levels: int) -> tuple[int, int]:
    """Nodes per axis of the grid ``shape`` refined ``levels`` times: (n − 1)·2^L + 1 each."""
    f = 2**levels
    return tuple((n - 1) * f + 1 for n in shape)


def _cell_nodes(code: np.ndarray, s: int) -> tuple[np.ndarray, ...]:
    """The labels of the corners (4), edge midpoints (4) and centre of every cell of side ``s`` (fine steps), each
    an array over the cells (lower-left corners at multiples of s)."""
    h = s // 2
    nx, ny = code.shape
    lo_x, lo_y = slice(0, nx - 1, s), slice(0, ny - 1, s)
    hi_x, hi_y = slice(s, None, s), slice(s, None, s)
    mid_x, mid_y = slice(h, None, s), slice(h, None, s)
    corners = (code[lo_x, lo_y], code[hi_x, lo_y], code[lo_x, hi_y], code[hi_x, hi_y])
    edges = (code[mid_x, lo_y], code[mid_x, hi_y], code[lo_x, mid_y], code[hi_x, mid_y])
    return corners, edges, code[mid_x, mid_y]


def _mixed(corners, edges) -> tuple[np.ndarray, np.ndarray]:
    """(cells whose four corners are computed, cells whose computed boundary nodes carry more than one label)."""
    c = np.stack(corners)
    ready = np.all(c != UNKNOWN, axis=0)
    b = np.concatenate([c, np.stack(edges)])
    known = b != UNKNOWN
    big = np.iinfo(b.dtype).max
    lo = np.where(known, b, big).min(axis=0)
    hi = np.where(known, b, UNKNOWN).max(axis=0)
    return ready, ready & (hi != lo)


def _marked_neighbours(marked: np.ndarray) -> np.ndarray:
    """How many of each cell's four edge neighbours are ``marked`` (beyond the grid's edge, the cell itself: a region
    that reaches the edge is crowded as inside)."""
    m = np.pad(marked.astype(np.int64), 1, mode="edge")
    return m[:-2, 1:-1] + m[2:, 1:-1] + m[1:-1, :-2] + m[1:-1, 2:]


def _dilated(cells: np.ndarray) -> np.ndarray:
    """``cells`` and their eight neighbours."""
    m = np.pad(cells, 1)
    out = np.zeros_like(cells)
    for dx in (0, 1, 2):
        for dy in (0, 1, 2):
            out |= m[dx : dx + cells.shape[0], dy : dy + cells.shape[1]]
    return out


def _children(cells: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """The cells of the level below (``shape``) whose parent is in ``cells``."""
    return np.repeat(np.repeat(cells, 2, axis=0), 2, axis=1)[: shape[0], : shape[1]]


def refine(
    coarse: np.ndarray,
    levels: int,
    label: Callable[[np.ndarray, int], np.ndarray],
    on_level: Callable[[int, int, int], None] | None = None,
    crowd: int = CROWD,
) -> tuple[np.ndarray, np.ndarray]:
    """The labels of the fine grid (:func:`fine_shape`) computed where a boundary may pass (module docstring).

    ``coarse``: the integer labels (≥ 0) of the uniform grid; ``label(nodes, level)``: the labels at fine-grid
    nodes (an m × 2 integer array of fine indices (I, J), sorted; node (I, J) lies at fraction I/(n_x − 1)/2^L of
    the first axis) that ``level`` adds. Returns (``code``: the fine grid's labels, :data:`UNKNOWN` where not
    computed; ``level``: the level at which each node was computed, −1 where not). ``on_level(level, round,
    nodes)`` is told each round's count.
    ``crowd``: a cell with at least this many of its four edge neighbours refined is refined too (module
    docstring; 5 never)."""
    coarse = np.asarray(coarse)
    if coarse.ndim != 2 or min(coarse.shape) < 2 or not np.issubdtype(coarse.dtype, np.integer):
        raise ValueError(f"coarse labels: shape {coarse.shape}, dtype {coarse.dtype}; need a 2-d integer grid >= 2 x 2")
    if coarse.min() < 0:
        raise ValueError(f"coarse labels: {coarse.min()} < 0; labels are integers >= 0 ({UNKNOWN} marks unknown)")
    if not (isinstance(levels, int) and levels >= 0):
        raise ValueError(f"levels = {levels!r}; need an integer >= 0")
    f = 2**levels
    code = np.full(fine_shape(coarse.shape, levels), UNKNOWN, dtype=np.int64)
    level = np.full(code.shape, -1, dtype=np.int64)
    code[::f, ::f] = coarse
    level[::f, ::f] = 0
    crowded = None
    for lev in range(1, levels + 1):
        s = f >> (lev - 1)
        h = s // 2
        done, ringed = None, False
        for rnd in range(code.size):  # at most one round per cell: each round marks a new cell or stops
            corners, edges, _ = _cell_nodes(code, s)
            ready, mixed = _mixed(corners, edges)
            if done is None:
                done = np.zeros_like(mixed)
                # the children of a crowded cell of the level above are crowded: refined whatever their corners
                crowded = ready & _children(crowded, mixed.shape) if lev > 1 else np.zeros_like(mixed)
            crowded |= ready & (_marked_neighbours(done | mixed) >= crowd)
            new = (mixed | crowded) & ~done
            if not new.any() and not ringed:
                # once the level has settled, the ring of cells around the crowded ones is crowded too (once): the
                # sparse changes at a crowded region's edge lie there, in cells whose corners happen to agree
                ringed = True
                crowded |= ready & _dilated(crowded)
                new = crowded & ~done
            if not new.any():
                break
            done |= new
            a, b = np.nonzero(new)
            x0, y0 = a * s, b * s
            cand = np.concatenate(
                [
                    np.stack([x0 + h, y0], 1),
                    np.stack([x0 + h, y0 + s], 1),
                    np.stack([x0, y0 + h], 1),
                    np.stack([x0 + s, y0 + h], 1),
                    np.stack([x0 + h, y0 + h], 1),
                ]
            )
            cand = np.unique(cand, axis=0)  # sorted by (I, J): the order does not depend on the rounds' history
            cand = cand[code[cand[:, 0], cand[:, 1]] == UNKNOWN]
            if len(cand):
                got = np.asarray(label(cand, lev), dtype=np.int64)
                if got.shape != (len(cand),) or (got < 0).any():
                    raise ValueError(f"label(): {got.shape} labels for {len(cand)} nodes; need one integer >= 0 each")
                code[cand[:, 0], cand[:, 1]] = got
                level[cand[:, 0], cand[:, 1]] = lev
            if on_level is not None:
                on_level(lev, rnd, len(cand))
    return code, level


def fill(code: np.ndarray, levels: int) -> np.ndarray:
    """Every node's label: a computed node keeps its own; any other takes the label of a uniform cell (corners
    computed, all computed boundary nodes alike) of :func:`refine` containing it. Two uniform cells containing a
    node agree on it: where they touch, the nodes of one's edge are computed boundary nodes of the other."""
    out = code.copy()
    f = 2**levels
    for lev in range(levels):  # cells of side 2^L ... 2 (side 1 has no inside)
        s = f >> lev
        corners, edges, _ = _cell_nodes(code, s)
        ready, mixed = _mixed(corners, edges)
        uniform = ready & ~mixed
        for a, b in zip(*np.nonzero(uniform)):
            x0, y0 = a * s, b * s
            sub = out[x0 : x0 + s + 1, y0 : y0 + s + 1]
            free = code[x0 : x0 + s + 1, y0 : y0 + s + 1] == UNKNOWN
            sub[free] = corners[0][a, b]
    if (out == UNKNOWN).any():
        raise ValueError(f"fill: {(out == UNKNOWN).sum()} nodes in no uniform cell (not the output of refine?)")
    return out


def blocks(image: np.ndarray, largest: int) -> np.ndarray:
    """An image of labels as aligned uniform squares: rows (i0, j0, side, label), each square's nodes
    i0 … i0 + side − 1, j0 … j0 + side − 1 all labelled ``label``; sides are powers of two ≤ ``largest``, every node
    in exactly one square, the largest square first (a greedy image quadtree)."""
    image = np.asarray(image)
    nx, ny = image.shape
    taken = np.zeros(image.shape, dtype=bool)
    rows = []
    b = 1 << max(int(largest), 1).bit_length() - 1
    while b >= 1:
        mx, my = nx // b, ny // b
        if mx and my:
            v = image[: mx * b, : my * b].reshape(mx, b, my, b)
            t = taken[: mx * b, : my * b].reshape(mx, b, my, b)
            same = (v == v[:, :1, :, :1]).all(axis=(1, 3)) & ~t.any(axis=(1, 3))
            for a, c in zip(*np.nonzero(same)):
                rows.append((a * b, c * b, b, int(v[a, 0, c, 0])))
                taken[a * b : (a + 1) * b, c * b : (c + 1) * b] = True
        b //= 2
    return np.array(rows, dtype=np.int64).reshape(-1, 4)


def busiest_window(image: np.ndarray, size: tuple[int, int]) -> tuple[int, int]:
    """The lower-left node (i0, j0) of the ``size`` window of ``image`` with the most neighbouring pairs of
    different labels (the first such window in (i0, j0) order)."""
    image = np.asarray(image)
    wx, wy = size
    if not (1 <= wx <= image.shape[0] and 1 <= wy <= image.shape[1]):
        raise ValueError(f"window {size} does not fit the image {image.shape}")
    change = np.zeros(image.shape, dtype=np.int64)
    change[:-1, :] += image[1:, :] != image[:-1, :]
    change[:, :-1] += image[:, 1:] != image[:, :-1]
    c = np.pad(change.cumsum(0).cumsum(1), ((1, 0), (1, 0)))
    # sum over the window's pairs inside it: the last row/column's pairs point outside and are not counted
    x1, y1 = np.arange(wx - 1, image.shape[0]), np.arange(wy - 1, image.shape[1])
    tot = (
        c[x1[:, None], y1[None, :]]
        - c[x1[:, None] - (wx - 1), y1[None, :]]
        - c[x1[:, None], y1[None, :] - (wy - 1)]
        + c[x1[:, None] - (wx - 1), y1[None, :] - (wy - 1)]
    )
    a, b = np.unravel_index(int(np.argmax(tot)), tot.shape)
    return int(a), int(b)
