"""Strongly modulated response: the slow invariant manifold and its slow flow, eqs. (26)–(45).

Multiple scales on (26) with T₀ = τ, T₁ = ετ (27)–(28) give, at O(1), the
slow invariant manifold (SIM) (29)–(31)

    Z(λ² + (1 − 3kZ/4)²) = 4|C|²,    Z = N² = |Φ|²,                    (31)

with folds (32) at Z₁,₂ = (8 ± 4√(1 − 3λ²))/(9k), and, at O(ε), the slow flow
on it (33)–(37) in (N, θ), Φ = N e^{iθ}. Its fixed points are regular (38)–(39)
or folded singularities (40)–(43); SMR needs A > A_crit,SMR (44)–(45).

The slow flow is the ε → 0 limit with σ, λ, k, A of order one: β does not enter
(it multiplies D₀ terms that vanish on the SIM), so the regular fixed points
(39) are those of (14) with β = 0 — "the same α_i as (14)" holds only for β = 0.

Errata (see ERRATA.md):

* (33) and G in (35): the bracket (1 + i(1−σ))(λ + i) should be 1 + i(1−σ)(λ + i)
  as in (28), and G lacks the factor Φ after |Φ|²; (36) holds as printed, so the
  slip has no effect.
* Appendix E: ρ₂ lacks the factor (1−σ) on its N⁵ term: ρ₂ = (27k²(1−σ)/16)N⁵ − …;
  (42) prints N₀² for N₀⁵ and also lacks (1−σ). No effect at σ = 0 (Fig. 13, 15c).
* (43): cos(θ₀ − γ₀) = λN₀ / (A√((1 − 3kN₀²/4)² + λ²)); as printed the A is
  missing and θ₀ + γ₀ stands for θ₀ − γ₀. (44)–(45) follow from the corrected form.
"""

from __future__ import annotations

import math

import numpy as np

from ..model.params import Params, require

__all__ = [
    "sim_curve",
    "sim_folds",
    "slow_flow_numerators",
    "slow_flow_denominator",
    "slow_flow_rhs",
    "xi_matrix",
    "rho",
    "paper_rho",
    "regular_fixed_points",
    "folded_singularities",
    "a_smr",
    "a_smr_critical",
    "a_smr_critical_numeric",
    "sim_stable",
    "sim_curve_averaged",
    "sim_plane",
    "trajectory_on_sim",
]


def sim_curve(N, lam: float, k: float):
    """4|C(T₁)|² on the SIM at amplitude N, eq. (31): N²(λ² + (1 − 3kN²/4)²)."""
    Z = np.asarray(N, dtype=float) ** 2
    q = 1.0 - 0.75 * k * Z
    return Z * (lam * lam + q * q)


def _check_folds(lam: float, k: float) -> None:
    require(lam >= 0.0, "lam", lam, "lam >= 0", "eq. (6): lambda = c/(m Omega), c >= 0; (44)-(45) are linear in lambda")
    require(
        k > 0.0,
        "k",
        k,
        "k > 0",
        "eqs. (32), (41): the folds Z_1,2 = (8 +- 4 sqrt(1 - 3 lambda^2))/(9k) are positive only for hardening k > 0",
    )
    require(
        lam < 1.0 / math.sqrt(3.0),
        "lam",
        lam,
        f"lam < 1/sqrt(3) = {1 / math.sqrt(3):.6f}",
        "eqs. (32), (41), (44): sqrt(1 - 3 lambda^2) must be real for the SIM to fold",
    )


def sim_folds(lam: float, k: float) -> tuple[float, float]:
    """Fold amplitudes (N₁, N₂), N₁ < N₂, of the SIM: eqs. (32) and (41).

    Raises :class:`ParameterError` if k ≤ 0 or λ ≥ 1/√3 (no real folds), or λ < 0 (eq. 6).
    """
    _check_folds(lam, k)
    q = math.sqrt(1.0 - 3.0 * lam * lam)
    return math.sqrt((8.0 - 4.0 * q) / (9.0 * k)), math.sqrt((8.0 + 4.0 * q) / (9.0 * k))


def slow_flow_denominator(N, p: Params):
    """g̃(N) = λ² + 1 − 3kN² + (27k²/16)N⁴; the paper's g(N) in (37) is 2g̃ (36)."""
    Z = np.asarray(N, dtype=float) ** 2
    return p.lam**2 + 1.0 - 3.0 * p.k * Z + 27.0 / 16.0 * p.k**2 * Z * Z


def slow_flow_numerators(N, theta, p: Params):
    """Numerators f₁(N, θ), f₂(N, θ) of the slow flow (36)–(37)."""
    N = np.asarray(N, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    k, lam, A, sig = p.k, p.lam, p.A, p.sigma
    f1 = -0.75 * k * A * c * N * N - lam * N + lam * A * s + A * c
    f2 = (
        -27.0 / 16.0 * k * k * (1 - sig) * N**4
        + 0.75 * k * (1 - 4 * sig) * N * N
        + 2.25 * k * A * s * N
        + (sig - lam * lam * (1 - sig))
        + (lam * A * c - A * s) / N
    )
    return f1, f2


def slow_flow_rhs(t: float, y, p: Params) -> np.ndarray:
    """Slow flow on the SIM (36): d(N, θ)/dT₁ = (f₁, f₂)/g, g = 2g̃; ``y = (N, θ)``."""
    N, theta = y
    f1, f2 = slow_flow_numerators(N, theta, p)
    g = 2.0 * slow_flow_denominator(N, p)
    return np.array([f1 / g, f2 / g])


def xi_matrix(N, p: Params) -> np.ndarray:
    """Matrix ξ of (38), Appendix E: ξ (cos θ, sin θ)ᵀ = ρ is f₁ = f₂ = 0."""
    Z = float(N) ** 2
    return np.array([[p.A * (1 - 0.75 * p.k * Z), p.lam * p.A], [p.lam * p.A, -p.A * (1 - 2.25 * p.k * Z)]])


def rho(N, p: Params) -> np.ndarray:
    """Right-hand side ρ of (38), derived from f₂ = 0: ρ₂ = (27k²(1−σ)/16)N⁵ − (3k/4)(1−4σ)N³ − (σ − λ²(1−σ))N."""
    N = float(N)
    k, s, lam = p.k, p.sigma, p.lam
    return np.array(
        [lam * N, 27.0 / 16.0 * k * k * (1 - s) * N**5 - 0.75 * k * (1 - 4 * s) * N**3 - (s - lam * lam * (1 - s)) * N]
    )


def paper_rho(N, p: Params) -> np.ndarray:
    """ρ of Appendix E as printed (no (1−σ) on the N⁵ term of ρ₂)."""
    N = float(N)
    k, s, lam = p.k, p.sigma, p.lam
    return np.array(
        [lam * N, 27.0 / 16.0 * k * k * N**5 - 0.75 * k * (1 - 4 * s) * N**3 - (s - lam * lam * (1 - s)) * N]
    )


def regular_fixed_points(p: Params, n_grid: int = 4000) -> np.ndarray:
    """Amplitudes N of the regular fixed points of the slow flow, (38)–(39), sorted.

    Solves (cos θ, sin θ) = ξ⁻¹ρ and cos²θ + sin²θ = 1 for N numerically (det ξ =
    −A²g̃(N) ≠ 0 is required; the folds are excluded), independently of (39).
    """
    require(p.A > 0.0, "A", p.A, "A > 0", "eq. (38): det(xi) = -A^2 g(N)/2 vanishes at A = 0")
    from scipy.optimize import brentq  # here, not at module level: scipy.optimize's import is ~0.4 s (issue 12)

    def h(N):
        cs = np.linalg.solve(xi_matrix(N, p), rho(N, p))
        return cs @ cs - 1.0

    Nmax = 2.0 * math.sqrt(p.A + 1.0) + 4.0 / math.sqrt(abs(p.k)) if p.k != 0 else 4.0 * (p.A + 1.0)
    grid = np.linspace(1e-6, Nmax, n_grid)
    g = slow_flow_denominator(grid, p)
    vals = np.array([h(N) if abs(gi) > 1e-12 else np.nan for N, gi in zip(grid, g)])
    out = []
    for i in range(n_grid - 1):
        a, b = vals[i], vals[i + 1]
        # a sign change across a fold (g = 0) is a pole of h, not a root
        if np.isfinite(a) and np.isfinite(b) and a * b < 0 and g[i] * g[i + 1] > 0:
            out.append(brentq(h, grid[i], grid[i + 1], xtol=1e-14))
    return np.array(sorted(out))


def folded_singularities(p: Params) -> list[tuple[float, float]]:
    """Folded singularities (N₀, θ₀) of the slow flow: f₁ = 0 on a fold g = 0, eqs. (40)–(43).

    θ₀ solves cos(θ₀ − γ₀) = λN₀/(A√((1 − 3kN₀²/4)² + λ²)) with
    cos γ₀ ∝ 1 − 3kN₀²/4, sin γ₀ ∝ λ (43, corrected); empty where |rhs| > 1.
    """
    out = []
    for N0 in sim_folds(p.lam, p.k):
        a, b = 1.0 - 0.75 * p.k * N0 * N0, p.lam
        R = math.hypot(a, b)
        if p.A == 0.0:
            continue
        rhs = p.lam * N0 / (p.A * R)
        if abs(rhs) <= 1.0:
            gamma0 = math.atan2(b, a)
            d = math.acos(rhs)
            out.extend((N0, float(np.mod(gamma0 + sgn * d, 2 * np.pi))) for sgn in (1.0, -1.0))
    return out


def a_smr(p: Params) -> tuple[float, float]:
    """A_SMR1,2 = λ√(2/|k|)·√((2 ± √(1−3λ²))/(1 + 3λ² ∓ √(1−3λ²))) (44), at the folds N₀ of (41).

    The first value belongs to the upper fold (+), the second to the lower (−).
    """
    _check_folds(p.lam, p.k)
    q = math.sqrt(1.0 - 3.0 * p.lam**2)
    pre = p.lam * math.sqrt(2.0 / abs(p.k))
    return (
        pre * math.sqrt((2.0 + q) / (1.0 + 3.0 * p.lam**2 - q)),
        pre * math.sqrt((2.0 - q) / (1.0 + 3.0 * p.lam**2 + q)),
    )


def a_smr_critical(p: Params) -> float:
    """A_crit,SMR = λ√(2/|k|)·√((2 − √(1−3λ²))/(1 + 3λ² + √(1−3λ²))) (45).

    Uses p.lam and p.k only. Raises :class:`ParameterError` if k ≤ 0 or
    λ ≥ 1/√3, where the folds (41) are not real.
    """
    _check_folds(p.lam, p.k)
    q = math.sqrt(1.0 - 3.0 * p.lam**2)
    return p.lam * math.sqrt(2.0 / abs(p.k)) * math.sqrt((2.0 - q) / (1.0 + 3.0 * p.lam**2 + q))


def a_smr_critical_numeric(p: Params) -> float:
    """The smallest A at which (43) is solvable, found numerically (independent of (44)–(45)).

    For each fold N₀ — a root of g̃(N) = 0 found by Brent's method between the
    minimum of g̃ and its ends — the smallest A for which f₁(N₀, θ; A) = 0 has a
    solution θ is found by Brent's method on A ↦ max_θ f₁(N₀, θ; A), the maximum
    taken by bounded scalar minimization over θ. The smaller of the two is returned.
    """
    _check_folds(p.lam, p.k)
    from scipy.optimize import brentq, minimize_scalar  # here: scipy.optimize's import is ~0.4 s (issue 12)

    gt = lambda N: float(slow_flow_denominator(N, p))  # noqa: E731
    Nmin = minimize_scalar(gt, bounds=(0.0, 4.0 / math.sqrt(p.k)), method="bounded", options={"xatol": 1e-13}).x
    folds = [brentq(gt, 0.0, Nmin, xtol=1e-15), brentq(gt, Nmin, 4.0 / math.sqrt(p.k), xtol=1e-15)]

    def best(N0, A):
        f = lambda th: -float(slow_flow_numerators(N0, th, p.replace(A=A))[0])  # noqa: E731
        grid = np.linspace(0.0, 2.0 * np.pi, 73)
        th0 = grid[np.argmin([f(t) for t in grid])]
        r = minimize_scalar(f, bounds=(th0 - 0.1, th0 + 0.1), method="bounded", options={"xatol": 1e-12})
        return -r.fun

    out = []
    for N0 in folds:
        hi = 1.0
        while best(N0, hi) < 0.0:
            hi *= 2.0
        out.append(brentq(lambda A: best(N0, A), 0.0, hi, xtol=1e-13))
    return min(out)


def sim_stable(N, lam: float, k: float) -> np.ndarray:
    """True on the branches of the SIM (31) that attract the fast flow (29): g̃(N) > 0 (and λ > 0).

    Linearizing D₀φ₂ = C − [(λ/2 + i/2)φ₂ − (3ki/8)|φ₂|²φ₂] (29) at a point Φ of the SIM gives a
    real 2×2 Jacobian with trace −λ and determinant g̃(N)/4, g̃ = λ² + 1 − 3kN² + (27k²/16)N⁴
    (the derivative of (31) in Z, cf. (32), (40)): the outer branches (g̃ > 0) are stable nodes or
    foci, the middle branch between the folds (g̃ < 0) consists of saddles.
    """
    Z = np.asarray(N, dtype=float) ** 2
    g = lam * lam + 1.0 - 3.0 * k * Z + 27.0 / 16.0 * k * k * Z * Z
    return (g > 0.0) & (lam > 0.0)


def sim_plane(p: Params, phi1, phi2) -> tuple[np.ndarray, np.ndarray]:
    """Coordinates (N, 4|C|²) of the SIM plane (Fig. 9) for amplitudes (φ₁, φ₂) of (9)/(11).

    N = |φ₂|. C is the right-hand side of (29): comparing the φ₂-equation of (11),
    φ₂' = c₂₁φ₁ − (c₂₂ + c₂₃)φ₂ + c₂₄|φ₂|²φ₂ + εA/2, with (29),
    D₀φ₂ = C − [(λ/2 + i/2)φ₂ − (3ki/8)|φ₂|²φ₂], gives C = c₂₁φ₁ + εA/2 (Appendix B
    coefficients; c₂₁ → i/2 as ε → 0, so 4|C|² ≈ |φ₁|² for small εA). On the slow manifold
    (D₀φ₂ = 0) the point lies on the SIM (31) up to the O(ε) and O(εβ) differences between
    the coefficients of (11) and those of (28)–(29).
    """
    from .slow_flow import coefficients

    c = coefficients(p)
    C = c.c21 * np.asarray(phi1, dtype=complex) + 0.5 * p.eps * p.A
    return np.abs(np.asarray(phi2)), 4.0 * np.abs(C) ** 2


def trajectory_on_sim(result, samples_per_period: int, stride: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The slow evolution of a simulated trajectory of (5)/(8) on the SIM plane: (τ, N, 4|C|²).

    φ₁, φ₂ of (9) are averaged over a moving window of one forcing period
    (:func:`~sloshrom.averaged.slow_flow.period_average`, which removes the fast e^{−2iτ} terms of (10))
    and mapped by :func:`sim_plane`; every ``stride``-th window is kept, at its centre time.
    ``samples_per_period`` is the sampling of ``result`` (a
    :class:`~sloshrom.full.simulation.SimulationResult`). N(τ) is then the slow envelope |⟨φ₂⟩|.
    """
    from .slow_flow import period_average

    phi1, phi2 = result.phi()
    t, a1 = period_average(result.tau, phi1, samples_per_period, stride)
    _, a2 = period_average(result.tau, phi2, samples_per_period, stride)
    N, C4 = sim_plane(result.params, a1, a2)
    return t, N, C4


def sim_curve_averaged(N, p: Params):
    """4|C|² on the slow manifold of the averaged system (11) itself, without the ε → 0 limit of (28).

    Setting φ₂' = 0 in the φ₂-equation of (11) with C = c₂₁φ₁ + εA/2 (see :func:`sim_plane`)
    gives C = (c₂₂ + c₂₃ − c₂₄N²)φ₂, so 4|C|² = 4N²|c₂₂ + c₂₃ − c₂₄N²|² (Appendix B). As ε → 0,
    c₂₂ → λ/2, c₂₃ → i/2, c₂₄ → 3ki/8 and this tends to the SIM (31). At finite ε the two differ
    by O(ε(1 + |σ| + β)) in the coefficients, which the bracket c₂₃ − c₂₄N² amplifies near the
    folds (e.g. εσ = εβ = 0.25 for Figs. 10–12). The fixed points of (11) lie on this curve
    exactly.
    """
    from .slow_flow import coefficients

    c = coefficients(p)
    Z = np.asarray(N, dtype=float) ** 2
    return 4.0 * Z * np.abs(c.c22 + c.c23 - c.c24 * Z) ** 2
