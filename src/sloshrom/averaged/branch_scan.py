"""Root finding along the branch of periodic solutions, parametrized by N₀ = |φ₂₀|.

Shared by the numerical saddle-node and Hopf loci: a test function of the
Jacobian eigen-structure is evaluated on a grid of N₀ (the fixed-point branch of
(11) is a graph over N₀, eq. (13)), sign changes are bracketed and refined with
Brent's method, and grid points where |f| has a local minimum without a sign
change are refined by bounded minimization, so that two roots closer together
than the grid spacing (near a cusp) are not lost.
"""

from __future__ import annotations

import numpy as np

from ..model.params import Params
from .slow_flow import coefficients

#: Grid points along the branch; spacing ~ N_max/3000. Near-miss refinement makes
#: the result insensitive to it (tests/averaged/test_saddle_node.py halves and doubles it).
GRID_POINTS = 3000


def n_max(p: Params) -> float:
    """Upper end of the N₀ range scanned.

    Beyond Z = N₀² ≫ (size of the linear part of (22)) / |c₂₄| the cubic term
    dominates the Jacobian and no eigenvalue crosses the imaginary axis; 40 times
    that ratio is used.
    """
    c = coefficients(p)
    scale = 1.0 + max(abs(c.c11), abs(c.c12), abs(c.c21), abs(c.c22 + c.c23), abs(c.c22 - c.c23))
    return float(np.sqrt(40.0 * scale / abs(c.c24)))


def branch_roots(f, lo: float, hi: float, n: int = GRID_POINTS) -> list[float]:
    """All roots of the scalar function ``f`` (vectorized over N) on [lo, hi]."""
    from scipy.optimize import brentq, minimize_scalar  # here: scipy.optimize's import is ~0.4 s (issue 12)

    N = np.linspace(lo, hi, n)
    y = f(N)
    roots = []
    scalar = lambda x: float(f(np.array([x]))[0])  # noqa: E731
    for i in range(n - 1):
        if y[i] == 0.0:
            roots.append(N[i])
        elif y[i] * y[i + 1] < 0.0:
            roots.append(brentq(scalar, N[i], N[i + 1], xtol=1e-14, rtol=1e-14, maxiter=200))
    # near misses: |f| locally minimal on the grid with no sign change around it
    for i in range(1, n - 1):
        if y[i - 1] * y[i] > 0.0 and y[i] * y[i + 1] > 0.0 and abs(y[i]) < abs(y[i - 1]) and abs(y[i]) <= abs(y[i + 1]):
            sgn = np.sign(y[i])
            res = minimize_scalar(
                lambda x: sgn * scalar(x), bounds=(N[i - 1], N[i + 1]), method="bounded", options={"xatol": 1e-14}
            )
            if res.fun < 0.0:
                roots.append(brentq(scalar, N[i - 1], res.x, xtol=1e-14, rtol=1e-14, maxiter=200))
                roots.append(brentq(scalar, res.x, N[i + 1], xtol=1e-14, rtol=1e-14, maxiter=200))
    return sorted(roots)
