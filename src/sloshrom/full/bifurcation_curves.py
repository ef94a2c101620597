"""Fold and Neimark–Sacker curves of the full model (5) in the (λ, A) plane, by defining systems.

:func:`~sloshrom.full.periodic_orbits.full_branch` locates the folds and Neimark–Sacker (NS) points of
the branch of 2π-periodic orbits of (5) by interpolation between continuation steps. Here each point is
the solution of a *defining system* for the RK4 period map Φ(y; A, λ) of (5) and its monodromy
matrix M = ∂Φ/∂y (variational equation of (5), :func:`~sloshrom.full.periodic_orbits.period_map`):

* fold (a multiplier μ = +1, the full model's saddle-node of 3.1.1): unknowns (y ∈ R⁴, A) at fixed λ,
  Φ(y; A) − y = 0 and g_fold = 0, where g_fold is the minimally augmented test function of M − I:
  the last component s of the solution of [[M − I, b], [cᵀ, 0]] (v, s) = (0, 1), which vanishes
  exactly when M − I is singular (b, c: the singular vectors of M − I at the starting guess);
* NS (a complex pair μ = e^{±iθ}, the full model's Hopf point of 3.2.1): the same with M − I replaced
  by M ⊙ M − I, where M ⊙ M = ∧²M is the 6×6 bialternate (second exterior) product whose
  eigenvalues are the products μᵢμⱼ (i < j): it is singular iff μᵢμⱼ = 1, i.e. a pair on |μ| = 1
  (NS) or a real pair μ, 1/μ (a neutral saddle, rejected afterwards by checking that the pair is
  complex). θ = |arg μ| of that pair, θ/2π the frequency per forcing period.

Both systems are square at fixed λ (5 equations, 5 unknowns) and solved by Newton's method
(:func:`fold_points`, :func:`neimark_sacker_points`, from the interpolated guesses of ``full_branch``);
with λ free they define curves, continued by pseudo-arclength (:func:`full_bifurcation_curves`, with the
library's one engine :mod:`sloshrom.numerics.continuation`, as the curves of (11) are), through their
turning points in λ, whose largest λ are the full model's counterparts of λ_SN,cr (17) and λ_H,cr (25).

Derivatives. The residuals (Φ − y and g) are evaluated exactly (to RK4 round-off); the Jacobian of
the defining system is formed by central differences with the step h = 1e-6 (1 + |x_j|) in each
unknown x_j: truncation O(h²) ≈ 1e-12 and round-off O(1e-16/h) ≈ 1e-10 relative. A Jacobian error of
that size changes only Newton's convergence rate (still ~1e-10 contraction per step), never the
solution, which is fixed by the exactly evaluated residual; the continuation tangent inherits a
~1e-10 error, immaterial for a predictor.

Cost. A continuation step needs ~14 period maps per Newton iteration (the point and the 2·6 points of
the central differences); the period maps are the work, and everything around them (the parameter
checks of (6), the bordered solves for g, the bialternate products) is done for all points of a
Jacobian at once (``_DefiningSystem``), in the same floating-point operations as one point at a time:
the curves are the same bits (benchmarks/full_curves.py compares both timings and the results).

Criticality of NS points: the first Lyapunov coefficient of the NS bifurcation of the map Φ,
Kuznetsov, *Elements of Applied Bifurcation Theory* (3rd ed.): the planar coefficient of §4.7 in the
n-dimensional, coordinate-free form of §5.4 (equation numbers not checked against the book here; the
implementation is tested on a map with a known normal form):

    d = ½ Re{ e^{−iθ} [ ⟨p, C(q,q,q̄)⟩ + 2⟨p, B(q,(I − M)⁻¹B(q,q̄))⟩
                        + ⟨p, B(q̄,(e^{2iθ}I − M)⁻¹B(q,q))⟩ ] },

Mq = e^{iθ}q, Mᵀp = e^{−iθ}p, ⟨p, q⟩ = p̄ᵀq = 1, B and C the second and third derivatives of Φ at the
fixed point, here finite differences of the exact monodromy M(y) (B(x, z) = DM(y)[x] z,
C(x, x, z) = D²M(y)[x, x] z). d < 0: supercritical, a stable invariant closed curve (a torus of (5))
is born on the side where the orbit is unstable; d > 0: subcritical.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np
import pandas as pd

from ..model.params import ParameterError, Params, require
from ..numerics.continuation import ContinuationOptions, null_vector, trace
from .periodic_orbits import complex_abs_max, full_branch, period_map
from .simulation import SolverOptions

__all__ = [
    "bialternate",
    "fold_system",
    "ns_system",
    "BifurcationPoint",
    "refine_point",
    "fold_points",
    "neimark_sacker_points",
    "lyapunov_from_jacobian",
    "ns_lyapunov_coefficient",
    "ns_criticality_by_simulation",
    "BifurcationCurves",
    "continue_curve",
    "full_bifurcation_curves",
    "strong_resonances",
    "distance_to_averaged",
]

_PAIRS = list(combinations(range(4), 2))
# the pairs (i, j), i < j, as two columns of indices: _PI[a], _PJ[a] are the i and j of pair a
_PI, _PJ = (np.array(c)[:, None] for c in zip(*_PAIRS))


def bialternate(M: np.ndarray) -> np.ndarray:
    """∧²M (= M ⊙ M): the 6×6 matrix of the 2×2 minors of M, rows/columns indexed by pairs i < j;
    its eigenvalues are μᵢμⱼ (i < j) for the eigenvalues μ of M. Entry ((i, j), (k, l)) is
    M_ik M_jl − M_il M_jk; a stack of matrices (..., 4, 4) gives the stack (..., 6, 6)."""
    M = np.asarray(M, dtype=float)
    I, J = _PI, _PJ  # rows: pair (i, j); the transposes index the column pair (k, l)
    return M[..., I, I.T] * M[..., J, J.T] - M[..., I, J.T] * M[..., J, I.T]


def _borders(K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    U, _, Vt = np.linalg.svd(K)
    return U[:, -1].copy(), Vt[-1].copy()


def _augmented(K: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """g for each matrix of the stack K (m, n, n): the last component s of the solution of
    [[K, b], [cᵀ, 0]] (v, s) = (0, 1) (module docstring), all m bordered systems in one stacked solve
    (LAPACK's gesv on each, as one at a time: the same numbers)."""
    m, n = K.shape[0], K.shape[1]
    J = np.zeros((m, n + 1, n + 1))
    J[:, :n, :n], J[:, :n, n], J[:, n, :n] = K, b, c
    rhs = np.zeros((m, n + 1, 1))
    rhs[:, n, 0] = 1.0
    return np.linalg.solve(J, rhs)[:, n, 0]


def _test_matrix(kind: str, M: np.ndarray) -> np.ndarray:
    """M − I (fold) or ∧²M − I (NS) of a monodromy matrix M or of a stack of them."""
    return M - np.eye(4) if kind == "fold" else bialternate(M) - np.eye(6)


class _DefiningSystem:
    """The fold or NS defining system of (5) (module docstring), G(x) = (Φ(y; A, λ) − y, g), at points
    x = (y, A, λ) ∈ R⁶, or x = (y, A) ∈ R⁵ at the fixed damping ``lam``; A < 0 is mirrored (A ≥ 0, eq. 6).

    The period maps Φ, M (:func:`~sloshrom.full.periodic_orbits.period_map`) are the cost; this class saves
    the bookkeeping around them, not arithmetic: every number is the result of the same floating-point
    operations as when the points are evaluated one at a time, so the continuation's answers are the same
    bits. It evaluates the 2·len(x) points of a central-difference Jacobian together and solves their
    bordered systems for g in one stacked call; and it keeps the period map of the last single point, which
    Newton's method evaluates again (refine_point) and the continuation needs for the point it accepted."""

    def __init__(self, p: Params, kind: str, options: SolverOptions | None, lam: float | None = None):
        self.p, self.kind, self.lam = p, kind, lam
        self.options = options or SolverOptions()
        self._last: tuple | None = None

    def _at(self, A, lam) -> Params:
        # p at (A, λ), A mirrored (A >= 0, eq. 6); Params checks the values (λ < 0 is its ParameterError)
        return self.p.replace(A=abs(float(A)), lam=float(lam))

    def _maps(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # (Φ, M) at each row of X, in row order (a ParameterError names the first invalid row, as before)
        Phi, M = np.empty((len(X), 4)), np.empty((len(X), 4, 4))
        for i, x in enumerate(X):
            Phi[i], M[i] = period_map(self._at(x[4], x[5] if len(x) == 6 else self.lam), x[:4], self.options)
        return Phi, M

    def _system(self, X, Phi, M, borders) -> np.ndarray:
        return np.column_stack([Phi - X[:, :4], _augmented(_test_matrix(self.kind, M), *borders)])

    def maps(self, x) -> tuple[np.ndarray, np.ndarray]:
        """(Φ(y), M(y)) at the point x (the last point's are kept)."""
        x = np.asarray(x)
        key = (x.tobytes(), x.dtype.str, len(x))
        if self._last is None or self._last[0] != key:
            Phi, M = self._maps(x[None, :])
            self._last = (key, Phi[0], M[0])
        return self._last[1], self._last[2]

    def residual(self, x, borders) -> tuple[np.ndarray, np.ndarray]:
        """(G(x), M) at the point x, g bordered by ``borders`` = (b, c)."""
        x = np.asarray(x)
        Phi, M = self.maps(x)
        return self._system(x[None, :], Phi[None], M[None], borders)[0], M

    def jacobian(self, x, borders) -> np.ndarray:
        """∂G/∂x (5 × len(x)) by central differences with the step h_j = 1e-6 (1 + |x_j|) in each unknown
        (module docstring), its 2·len(x) points x ± h_j e_j evaluated together."""
        n = len(x)
        h = 1e-6 * (1.0 + np.abs(x))
        E = np.diag(h)
        X = np.stack([x + E, x - E], axis=1).reshape(2 * n, n)  # x + h_j e_j, x - h_j e_j, j = 0, 1, ...
        F = self._system(X, *self._maps(X), borders)
        return np.ascontiguousarray(((F[0::2] - F[1::2]) / (2 * h)[:, None]).T)


def fold_system(p: Params, y, A: float, options=None, borders=None) -> np.ndarray:
    """(Φ(y; A) − y, g_fold) at damping p.lam (borders from M − I at (y, A) unless given)."""
    system, x = _DefiningSystem(p, "fold", options, lam=p.lam), np.r_[y, A]
    borders = borders or _borders(_test_matrix("fold", system.maps(x)[1]))
    return system.residual(x, borders)[0]


def ns_system(p: Params, y, A: float, options=None, borders=None) -> np.ndarray:
    """(Φ(y; A) − y, g_NS) at damping p.lam (g_NS of ∧²M − I; borders at (y, A) unless given)."""
    system, x = _DefiningSystem(p, "ns", options, lam=p.lam), np.r_[y, A]
    borders = borders or _borders(_test_matrix("ns", system.maps(x)[1]))
    return system.residual(x, borders)[0]


def _critical_pair(M: np.ndarray) -> tuple[complex, float]:
    """The multiplier μ (Im ≥ 0) of the pair with μᵢμⱼ closest to 1, and min|μᵢμⱼ − 1|."""
    mu = np.linalg.eigvals(M)
    i, j = min(_PAIRS, key=lambda ij: abs(mu[ij[0]] * mu[ij[1]] - 1))
    m = mu[i] if mu[i].imag >= 0 else mu[j]
    return complex(m), float(abs(mu[i] * mu[j] - 1))


@dataclass(frozen=True)
class BifurcationPoint:
    """A fold or NS point of the 2π-periodic orbits of (5), solved from its defining system.

    ``theta`` = |arg μ| of the critical pair (NS; 0 for a fold), ``complex_pair``: the critical pair is
    complex (a true NS point, not a neutral saddle), ``residual``: ‖Φ(y) − y‖∞, ``det``: the
    determinant det(M − I) (fold) or det(∧²M − I) (NS) at the solution, ``multipliers``: eigenvalues
    of M, ``A_guess``: the interpolated value of :class:`~sloshrom.full.periodic_orbits.FullBranch`,
    ``lyapunov``: the NS coefficient d (:func:`ns_lyapunov_coefficient`), ``criticality``."""

    kind: str
    lam: float
    A: float
    N: float
    y: np.ndarray
    theta: float
    complex_pair: bool
    residual: float
    g: float
    det: float
    multipliers: np.ndarray
    converged: bool
    A_guess: float = np.nan
    lyapunov: float = np.nan
    criticality: str = ""

    @property
    def on_saddle(self) -> bool:
        """The orbit has a multiplier |μ| > 1 besides the critical pair (an NS point of a saddle orbit,
        e.g. on the middle branch between the folds): no stable torus is born there, whatever d."""
        a = np.abs(self.multipliers)
        return bool(np.sum(a > 1 + 1e-6) > 0)

    @property
    def frequency(self) -> float:
        """θ/2π: cycles of the modulation per forcing period."""
        return self.theta / (2 * np.pi)


def _orbit_numbers(kind: str, x, M) -> dict:
    """A, N, θ and whether the critical pair is complex, of the orbit x = (y, A, ...) with monodromy M."""
    m, _ = _critical_pair(M) if kind == "ns" else (1.0 + 0j, 0.0)
    y = x[:4]
    return {
        "A": abs(float(x[4])),
        "N": float(np.hypot(y[2] - y[3], y[0] - y[1])),
        "theta": abs(float(np.angle(m))),
        "complex_pair": bool(abs(m.imag) > 1e-8),
    }


def _point(system: _DefiningSystem, x, borders, ok, A_guess=np.nan):
    kind, lam = system.kind, system.lam
    G, M = system.residual(x, borders)
    mu = np.linalg.eigvals(M)
    mu = mu[np.argsort(-np.abs(mu), kind="stable")]
    return BifurcationPoint(
        kind=kind,
        lam=float(lam),
        **_orbit_numbers(kind, x, M),
        y=x[:4].copy(),
        residual=float(np.max(np.abs(G[:4]))),
        g=float(G[4]),
        det=float(np.linalg.det(_test_matrix(kind, M))),
        multipliers=mu,
        converged=ok,
        A_guess=float(A_guess),
    )


def refine_point(
    p: Params, kind: str, y_guess, A_guess: float, options=None, tol: float = 1e-11, max_iter: int = 25
) -> BifurcationPoint:
    """Newton's method on the fold or NS defining system at damping p.lam, from (y_guess, A_guess)."""
    require(kind in ("fold", "ns"), "kind", kind, '"fold" or "ns"', "defining system of a bifurcation of (5)")
    x = np.r_[np.asarray(y_guess, float), float(A_guess)]
    system = _DefiningSystem(p, kind, options, lam=p.lam)
    borders = _borders(_test_matrix(kind, system.maps(x)[1]))
    ok = False
    for _ in range(max_iter):
        G = system.residual(x, borders)[0]  # at the iterate of the test below: its kept period map
        if not np.all(np.isfinite(G)):
            break
        dx = np.linalg.solve(system.jacobian(x, borders), -G)
        x = x + dx
        small = np.max(np.abs(dx)) < 1e-10 * (1 + np.max(np.abs(x)))
        if small and np.max(np.abs(system.residual(x, borders)[0])) < tol:
            ok = True
            break
    return _point(system, x, borders, ok, A_guess)


def _guesses(b, kind, A_max):
    A_int = b.folds() if kind == "fold" else b.neimark_sacker()
    out = []
    for a in A_int:
        if not (0 < a <= A_max):
            continue
        # the branch point nearest the interpolated A at the corresponding turn / crossing
        if kind == "fold":
            d = np.diff(b.A)
            turns = [i + 1 for i in range(len(d) - 1) if d[i] * d[i + 1] < 0]
            i = min(turns, key=lambda t: abs(b.A[t] - a))
        else:
            c = np.array([complex_abs_max(m) for m in b.multipliers]) - 1.0
            cross = [j for j in range(len(c) - 1) if np.isfinite(c[j] * c[j + 1]) and c[j] * c[j + 1] < 0]
            j = min(cross, key=lambda t: abs(b.A[t] - a))
            i = j if abs(c[j]) < abs(c[j + 1]) else j + 1
        out.append((b.y[i], float(b.A[i]), float(a)))
    return out


def _points(p, kind, A_max, options, branch, criticality=False):
    # the fold / NS points of fold_points / neimark_sacker_points from the branch full_branch(p, A_max, options),
    # which the caller may share between the two kinds
    pts = []
    for y, A, a_int in _guesses(branch, kind, A_max):
        q = refine_point(p, kind, y, A, options)
        extra = {"A_guess": a_int}
        if kind == "ns" and criticality and q.converged and q.complex_pair:
            d, _ = ns_lyapunov_coefficient(p.replace(A=q.A), q.y, options)
            extra.update(lyapunov=d, criticality="supercritical" if d < 0 else "subcritical")
        pts.append(BifurcationPoint(**{**q.__dict__, **extra}))
    return sorted(pts, key=lambda q: q.A)


def fold_points(p: Params, A_max: float, options: SolverOptions | None = None) -> list[BifurcationPoint]:
    """The folds of the branch of 2π-periodic orbits of (5) at damping p.lam, 0 < A ≤ A_max, each solved
    from the fold defining system (Φ(y; A) − y = 0, M − I singular) by Newton from the interpolated
    fold of :func:`~sloshrom.full.periodic_orbits.full_branch`; sorted by A."""
    return _points(p, "fold", A_max, options, full_branch(p, A_max, options))


def lyapunov_from_jacobian(Mf, y, h: float = 1e-4) -> tuple[float, complex]:
    """(d, c): the NS coefficient d of Kuznetsov §5.4 (module docstring) of a map with Jacobian
    ``Mf(z)`` at its fixed point y with a critical pair e^{±iθ}, from finite differences of the exact
    Jacobian with step h along the unit eigenvectors (B: central first differences, truncation O(h²);
    C: second differences, truncation O(h²) ≈ 1e-8, round-off O(1e-16/h²) ≈ 1e-8); c = the bracket
    ⟨p,C(q,q,q̄)⟩ + 2⟨p,B(q,(I−M)⁻¹B(q,q̄))⟩ + ⟨p,B(q̄,(e^{2iθ}I−M)⁻¹B(q,q))⟩."""
    y = np.asarray(y, float)
    M0 = Mf(y)
    n = len(y)
    mu, V = np.linalg.eig(M0)
    i = int(np.argmin(np.where(mu.imag > 0, np.abs(np.abs(mu) - 1), np.inf)))
    lam0 = mu[i]
    q = V[:, i] / np.linalg.norm(V[:, i])
    mul, W = np.linalg.eig(M0.T)
    k = int(np.argmin(np.abs(mul - np.conj(lam0))))
    pv = W[:, k]
    pv = pv / np.conj(np.vdot(pv, q))  # <p, q> = conj(p)^T q = 1

    def dM(x):  # DM(y)[x], complex-linear in x
        r = lambda a: (Mf(y + h * a) - Mf(y - h * a)) / (2 * h)  # noqa: E731
        return r(x.real) + 1j * r(x.imag)

    def d2(a, b):  # D²M(y)[a, b] for real a, b, by polarization of second differences
        s = lambda c: (Mf(y + h * c) - 2 * M0 + Mf(y - h * c)) / (h * h)  # noqa: E731
        return 0.25 * (s(a + b) - s(a - b))

    qr, qi = q.real, q.imag
    C = (d2(qr, qr) - d2(qi, qi) + 2j * d2(qr, qi)) @ np.conj(q)
    Bqq = dM(q) @ q
    Bqqb = dM(q) @ np.conj(q)
    I = np.eye(n)
    c = (
        np.vdot(pv, C)
        + 2 * np.vdot(pv, dM(q) @ np.linalg.solve(I - M0, Bqqb))
        + np.vdot(pv, dM(np.conj(q)) @ np.linalg.solve(lam0**2 * I - M0, Bqq))
    )
    return float(0.5 * np.real(np.conj(lam0) / abs(lam0) * c)), complex(c)


def ns_lyapunov_coefficient(
    p: Params, y, options: SolverOptions | None = None, h: float = 1e-4
) -> tuple[float, complex]:
    """(d, c) of :func:`lyapunov_from_jacobian` for the period map Φ of (5) at p (A = p.A), its Jacobian
    being the monodromy M(y) of the variational equation of (5)."""
    return lyapunov_from_jacobian(lambda z: period_map(p, z, options)[1], y, h)


def neimark_sacker_points(
    p: Params, A_max: float, options: SolverOptions | None = None, criticality: bool = True
) -> list[BifurcationPoint]:
    """The NS points of the branch of 2π-periodic orbits of (5) at damping p.lam, 0 < A ≤ A_max, each
    solved from the NS defining system (Φ(y; A) − y = 0, ∧²M − I singular with a complex critical pair)
    by Newton from the interpolated crossing of :func:`~sloshrom.full.periodic_orbits.full_branch`;
    with θ and (``criticality``) the coefficient d of :func:`ns_lyapunov_coefficient`; sorted by A."""
    return _points(p, "ns", A_max, options, full_branch(p, A_max, options), criticality)


def ns_criticality_by_simulation(
    p: Params,
    point: BifurcationPoint,
    dA: float,
    periods: int = 3000,
    amplitude: float = 1e-4,
    options: SolverOptions | None = None,
) -> dict:
    """The numerical check of an NS point's criticality: at A = point.A + dA (the side where the orbit
    is unstable, |μ| > 1), start on the periodic orbit of (5) perturbed by ``amplitude`` along the real
    part of the critical eigenvector, integrate (5) (:func:`~sloshrom.full.simulation.simulate`) and
    follow the stroboscopic distance from the orbit. Supercritical: it saturates at a small modulation
    (a torus, amplitude ~ √dA); subcritical: it leaves (here, to another periodic response).

    Returns a dict: A, mu_abs (|μ| of the critical pair at A), dist (max-norm stroboscopic distance
    at periods 0, periods/6, ..., periods), final_N (|φ₂| at the end), left (final distance > 0.1),
    verdict ("subcritical" if it left, else "supercritical")."""
    from .periodic_orbits import periodic_orbit
    from .simulation import simulate

    q = p.replace(lam=point.lam, A=point.A + dA)
    orb = periodic_orbit(q, point.y, options)
    mu, V = np.linalg.eig(period_map(q, orb.y, options)[1])
    i = int(np.argmax(np.where(np.abs(mu.imag) > 1e-12, np.abs(mu), -1)))
    v = V[:, i].real / np.linalg.norm(V[:, i].real)
    o = options or SolverOptions()
    s = simulate(q, orb.y + amplitude * v, periods, o)
    Y = np.column_stack([s.u, s.v, s.du, s.dv])[:: o.samples_per_period]
    dist = np.max(np.abs(Y - orb.y), axis=1)
    left = bool(dist[-1] > 0.1)
    return {
        "A": q.A,
        "mu_abs": float(np.abs(mu[i])),
        "dist": dist[:: max(1, periods // 6)].tolist(),
        "final_N": float(np.hypot(Y[-1, 2] - Y[-1, 3], Y[-1, 0] - Y[-1, 1])),
        "left": left,
        "verdict": "subcritical" if left else "supercritical",
    }


# ------------------------------------------------------------------------------------------------
# two-parameter continuation in (lambda, A)
# ------------------------------------------------------------------------------------------------


class _CurveProblem:
    """The fold / NS defining system with λ free as a continuation problem (:mod:`sloshrom.numerics.continuation`):
    G = (Φ − y, g) at x = (y, A, λ) bordered with ``border`` = (b, c), renewed at each accepted point from the
    singular vectors of M − I or ∧²M − I there; the monodromies of the accepted points are kept for their rows."""

    def __init__(self, system: _DefiningSystem, x):
        self.system = system
        self.monodromy = {}
        self.refresh(x)

    def G(self, x):
        return self.system.residual(x, self.border)[0]

    def DG(self, x):
        return self.system.jacobian(x, self.border)

    def refresh(self, x):
        M = self.system.maps(x)[1]  # kept from the corrector's last residual at x
        self.monodromy[x.tobytes()] = M
        self.border = _borders(_test_matrix(self.system.kind, M))

    def pair_turned_real(self, x):
        """The reason to stop at x where the critical pair of an NS curve is real (θ → 0: a 1:1 resonance where
        the NS curve meets a fold; θ → π: 1:2), else None."""
        m, _ = _critical_pair(self.system.maps(x)[1])
        if abs(m.imag) < 1e-8:
            return "pair_turned_real(theta=0:1:1)" if m.real > 0 else "pair_turned_real(theta=pi:1:2)"
        return None

    def row(self, x) -> dict:
        """The row of the accepted point x: curve, lam, A, N, theta, complex_pair, u, v, du, dv."""
        kind, y = self.system.kind, x[:4]
        return {
            "curve": kind,
            "lam": float(x[5]),
            **_orbit_numbers(kind, x, self.monodromy[x.tobytes()]),
            "u": y[0],
            "v": y[1],
            "du": y[2],
            "dv": y[3],
        }


def continue_curve(
    p: Params,
    kind: str,
    start: BifurcationPoint,
    lam_range,
    A_max: float,
    options: SolverOptions | None = None,
    *,
    ds: float = 0.01,
    ds_min: float = 1e-6,
    ds_max: float = 0.03,
    max_steps: int = 2000,
    direction: float = 1.0,
):
    """Pseudo-arclength continuation (:func:`sloshrom.numerics.continuation.trace`) of the fold / NS defining
    system with λ free, in x = (y, A, λ) ∈ R⁶, from ``start``: Euler predictor along the null vector of the 5×6
    Jacobian (its right singular vector, oriented along the previous one), Newton corrector with the
    arclength condition until the residual is below 1e-11 (at most 10 iterations; a point outside (6), λ < 0,
    is a failed correction), a step accepted if it advances at most 3·ds; the bordering vectors are renewed at
    each accepted point. ``max_steps`` counts every trial step. Stops outside lam_range or 0 < A ≤ A_max, or
    (NS) where the critical pair turns real (θ → 0: a 1:1 resonance where the NS curve meets a fold; θ → π:
    1:2). ``direction`` orients the first tangent (+1: towards larger λ).

    Returns (rows, lam_turns, end): rows of dicts (curve, lam, A, N, theta, complex_pair, u, v, du,
    dv); λ at each turning point in λ (located where the λ-component of the tangent changes sign, by a secant
    on the arclength); the reason the continuation stopped."""
    require(
        lam_range[0] > 0,
        "lam_range",
        tuple(lam_range),
        "lam_range[0] > 0",
        "continuation of a bifurcation of (5) in lambda (central differences in lambda need lambda > 0)",
    )
    x = np.r_[start.y, start.A, start.lam]
    problem = _CurveProblem(_DefiningSystem(p, kind, options), x)
    t = null_vector(problem.DG(x), np.r_[np.zeros(5), direction])
    steps = ContinuationOptions(
        h0=ds,
        hmin=ds_min,
        hmax=ds_max,
        max_steps=max_steps,
        count_rejected=True,
        grow=1.3,
        corrector="residual",
        tol=1e-11,
        maxit=10,
        max_correction=None,
        max_advance=3.0,
        min_cos=None,
        tangent="svd",
        failures=(ParameterError,),
        land_on_box=False,
        closed_curves=False,
        turning_index=5,
    )
    # 0 < A as a closed interval of floats: A >= the smallest positive float
    box = ((5, lam_range[0], lam_range[1]), (4, np.nextafter(0.0, 1.0), A_max))
    path = trace(problem, x, t, steps, box, stop=problem.pair_turned_real if kind == "ns" else None)
    return [problem.row(z) for z in path.points], [float(z[5]) for z in path.turns], path.end


@dataclass
class BifurcationCurves:
    """The fold and NS curves of the 2π-periodic orbits of (5) in (λ, A) (:func:`full_bifurcation_curves`).

    ``fold``, ``ns``: DataFrames (curve, lam, A, N[, theta, complex_pair], u, v, du, dv: the orbit's
    state at τ = 0) in continuation order (both directions from the start, joined; points inside
    lam_range and 0 < A ≤ A_max); ``lam_max_fold``, ``lam_max_ns``: the largest λ on each curve
    (a turning point in λ, located as in :func:`continue_curve`; NaN if none was passed);
    ``ends``: why each continuation stopped; ``start``: the refined starting points."""

    fold: pd.DataFrame
    ns: pd.DataFrame
    lam_max_fold: float
    lam_max_ns: float
    ends: dict = field(default_factory=dict)
    start: dict = field(default_factory=dict)


def _both_ways(p, kind, start, lam_range, A_max, options, **kw):
    up, tu, eu = continue_curve(p, kind, start, lam_range, A_max, options, direction=1.0, **kw)
    dn, td, ed = continue_curve(p, kind, start, lam_range, A_max, options, direction=-1.0, **kw)
    df = pd.DataFrame(dn[::-1] + up[1:])
    inside = df["lam"].between(*lam_range) & (df["A"] > 0) & (df["A"] <= A_max)
    df = df[inside].reset_index(drop=True)
    if kind == "fold":
        df = df.drop(columns=["theta", "complex_pair"])
    return df, tu + td, (ed, eu)


def _passes_through(df: pd.DataFrame, lam: float, A: float, rtol: float = 1e-3) -> bool:
    """Whether the traced curve ``df`` (continuation order) crosses λ = ``lam`` at A within rtol·(1 + A)."""
    if len(df) < 2:
        return False
    lam_c, A_c = df["lam"].to_numpy(), df["A"].to_numpy()
    for i in range(len(df) - 1):
        d0, d1 = lam_c[i] - lam, lam_c[i + 1] - lam
        if d0 == 0.0 and abs(A_c[i] - A) <= rtol * (1 + A):
            return True
        if d0 * d1 < 0:
            a = A_c[i] + (A_c[i + 1] - A_c[i]) * d0 / (d0 - d1)
            if abs(a - A) <= rtol * (1 + A):
                return True
    return False


def full_bifurcation_curves(
    p: Params,
    lam_range=(0.05, 0.7),
    A_max: float = 2.5,
    options: SolverOptions | None = None,
    lam_start: float | None = None,
    **continuation,
) -> BifurcationCurves:
    """The full model's fold and Neimark–Sacker curves in (λ, A), by pseudo-arclength continuation of
    their defining systems (module docstring) from the points of the branch at λ = ``lam_start``
    (default: lam_range[0] + 0.05), in both directions, through turning points in λ, within lam_range and
    0 < A ≤ A_max: from the first fold / NS point in A, and from every further one that no curve traced
    so far passes through (column ``segment`` numbers the curves). The largest λ on the curves is the
    full model's counterpart of λ_SN,cr (17) (fold) and λ_H,cr (25) (NS)."""
    lam0 = lam_range[0] + 0.05 if lam_start is None else lam_start
    q = p.replace(lam=float(lam0))
    out, lam_max, ends, starts = {}, {}, {}, {}
    branch = full_branch(q, A_max, options)  # the branch at lam_start, for both kinds of point
    for kind in ("fold", "ns"):
        pts = [s for s in _points(q, kind, A_max, options, branch) if s.converged]
        if not pts:
            out[kind], lam_max[kind], ends[kind] = pd.DataFrame(), np.nan, ("no_point_at_lam_start",)
            continue
        starts[kind] = pts[0]
        # every point at lam_start starts a curve unless a curve traced from an earlier one passes through
        # it (two folds joined at the cusp are one curve; a cusp outside lam_range leaves two)
        frames, all_turns, all_ends = [], [], []
        for s in pts:
            if any(_passes_through(df, lam0, s.A) for df in frames):
                continue
            df, turns, e = _both_ways(p, kind, s, lam_range, A_max, options, **continuation)
            frames.append(df.assign(segment=len(frames)))
            all_turns += list(turns)
            all_ends.append(e)
        out[kind] = pd.concat(frames, ignore_index=True)
        ends[kind] = all_ends[0] if len(all_ends) == 1 else tuple(all_ends)
        lam_max[kind] = max(all_turns) if all_turns else np.nan
    return BifurcationCurves(
        fold=out["fold"], ns=out["ns"], lam_max_fold=lam_max["fold"], lam_max_ns=lam_max["ns"], ends=ends, start=starts
    )


def strong_resonances(ns: pd.DataFrame, qs=(1, 2, 3, 4)) -> pd.DataFrame:
    """Points of an NS curve (DataFrame of :func:`full_bifurcation_curves`) where θ = 2π/q (1:q
    resonances), by linear interpolation between continuation points; empty if θ never reaches them
    (q = 1, θ = 0, and q = 2, θ = π, also end the continuation: see ``BifurcationCurves.ends``)."""
    rows = []
    if ns.empty:
        return pd.DataFrame(columns=["q", "lam", "A", "theta"])
    th = ns["theta"].to_numpy()
    for q in qs:
        target = 2 * np.pi / q if q > 1 else 0.0
        d = th - target
        for i in range(len(d) - 1):
            if d[i] == 0 or d[i] * d[i + 1] < 0:
                s = d[i] / (d[i] - d[i + 1]) if d[i] != d[i + 1] else 0.0
                rows.append(
                    {
                        "q": q,
                        "lam": ns["lam"].iat[i] + s * (ns["lam"].iat[i + 1] - ns["lam"].iat[i]),
                        "A": ns["A"].iat[i] + s * (ns["A"].iat[i + 1] - ns["A"].iat[i]),
                        "theta": target,
                    }
                )
    return pd.DataFrame(rows, columns=["q", "lam", "A", "theta"])


def distance_to_averaged(p: Params, lams, A_max: float = 2.5, options: SolverOptions | None = None) -> pd.DataFrame:
    """At each λ of ``lams``: the full model's refined folds and NS points (A, in order of A) against the
    saddle-nodes (:func:`~sloshrom.averaged.saddle_node.sn_points`) and Hopf points
    (:func:`~sloshrom.averaged.hopf.hopf_points`) of (11), paired in order of A: ΔA = A_full − A_(11)
    and ΔA/A_(11)."""
    from ..averaged.hopf import hopf_points
    from ..averaged.saddle_node import sn_points

    rows = []
    for lam in lams:
        q = p.replace(lam=float(lam))
        branch = full_branch(q, A_max, options)  # shared by fold_points and neimark_sacker_points
        for kind, full, avg in (
            ("fold", _points(q, "fold", A_max, options, branch), sn_points(q)[0]),
            ("ns", _points(q, "ns", A_max, options, branch), hopf_points(q)[0]),
        ):
            fa = [s.A for s in full if s.converged and (kind == "fold" or s.complex_pair)]
            avg = [a for a in avg if a <= A_max]
            for i in range(max(len(fa), len(avg))):
                af = fa[i] if i < len(fa) else np.nan
                aa = avg[i] if i < len(avg) else np.nan
                rows.append(
                    {
                        "lam": float(lam),
                        "kind": kind,
                        "index": i,
                        "A_full": af,
                        "A_averaged": aa,
                        "dA": af - aa,
                        "dA_rel": (af - aa) / aa,
                    }
                )
    return pd.DataFrame(rows)
