"""Saddle-node bifurcations of the periodic solutions: eqs. (15)–(20).

Closed forms (the paper's) and the locus of system (11) computed numerically
(:func:`sn_locus`), which the tests compare.

Errata (see ERRATA.md):

* (18) needs an absolute value: A_SN,cr = (4/9)√(2/|k(σ−1)|)·|σ − εβ(σ−1)|^{3/2};
  as printed, (σ − εβ(σ−1))^{3/2} is not real where SN does exist with
  σ − εβ(σ−1) < 0 (e.g. εβ = 0, σ < 0, k > 0). :func:`paper_a_sn_critical`
  keeps the printed form.
* (19) lacks σ in its middle term: k(β̄−1)σ² + k(1−2β̄)σ + kβ̄ < 0, which is
  k·s·(1−σ)² < 0 with s = σ/(1−σ) + εβ.
* The text after (20), "k < 0, β̄ > 1: σ < 0 or σ > β̄/(β̄−1)", should read σ < 1.
"""

from __future__ import annotations

import math

import numpy as np

from .branch_scan import branch_roots, n_max
from ..model.params import Params, require
from .fixed_points import alpha, branch_F, branch_phi2
from .stability import jacobian_real

__all__ = [
    "sn_condition",
    "cubic_discriminant",
    "sn_exists",
    "sn_existence_polynomial",
    "sn_existence_sigma_roots",
    "lambda_sn_critical",
    "sn_possible",
    "a_sn_critical",
    "paper_a_sn_critical",
    "sn_locus",
    "sn_points",
    "sn_forcing_closed",
]


def sn_condition(p: Params) -> float:
    """Left-hand side of (16): zero on the saddle-node set.

    3α₃(α₁α₂ − 9α₃α₄)² + 2α₂(α₁α₂ − 9α₃α₄)(6α₁α₃ − 2α₂²) + α₁(6α₁α₃ − 2α₂²)².
    It is (15) evaluated at the common root Z₀ = (α₁α₂ − 9α₃α₄)/(6α₁α₃ − 2α₂²) of
    (14) and (15), times (6α₁α₃ − 2α₂²)².
    """
    a1, a2, a3, a4 = alpha(p)
    u = a1 * a2 - 9 * a3 * a4
    d = 6 * a1 * a3 - 2 * a2 * a2
    return 3 * a3 * u * u + 2 * a2 * u * d + a1 * d * d


def cubic_discriminant(p: Params) -> float:
    """Discriminant of the cubic (14): > 0 three real roots, < 0 one (section 3.1.1)."""
    a1, a2, a3, a4 = alpha(p)
    a, b, c, d = a3, a2, a1, a4
    return 18 * a * b * c * d - 4 * b**3 * d + b * b * c * c - 4 * a * c**3 - 27 * a * a * d * d


def _s(p: Params) -> float:
    require(p.sigma != 1.0, "sigma", p.sigma, "sigma != 1", "eqs. (17)-(19): s = sigma/(1 - sigma) + eps*beta")
    return p.sigma / (1.0 - p.sigma) + p.beta_bar


def sn_existence_polynomial(p: Params) -> float:
    """Left-hand side of (19), corrected: k(β̄−1)σ² + k(1−2β̄)σ + kβ̄ (< 0 ⇔ SN exists for small λ)."""
    bb, s = p.beta_bar, p.sigma
    return p.k * ((bb - 1) * s * s + (1 - 2 * bb) * s + bb)


def sn_existence_sigma_roots(beta_bar: float) -> tuple[float, float]:
    """Roots (20) of the polynomial (19) in σ: σ₁ = 1, σ₂ = β̄/(β̄ − 1)."""
    if beta_bar == 1.0:
        raise ValueError(
            "beta_bar = 1 is not allowed: need beta_bar != 1 (eq. (20): sigma_2 = beta_bar/(beta_bar - 1))"
        )
    return 1.0, beta_bar / (beta_bar - 1.0)


def sn_possible(p: Params) -> bool:
    """Whether (11) has saddle-node points at some damping: k ≠ 0, σ ≠ 1 and k·s < 0 (19), s = σ/(1−σ) + εβ."""
    return p.k != 0.0 and p.sigma != 1.0 and p.k * _s(p) < 0.0


def sn_exists(p: Params) -> bool:
    """Whether (11) has saddle-node points at damping p.lam: k·s < 0 (19) and λ < λ_SN,cr (17)."""
    if p.k == 0.0 or p.sigma == 1.0:
        return False
    s = _s(p)
    return p.k * s < 0.0 and p.lam < abs(s) / math.sqrt(3.0)


def lambda_sn_critical(p: Params) -> float:
    """λ_SN,cr = (1/√3)|σ/(1−σ) + εβ| (17): the largest damping with saddle-nodes.

    Raises
    ------
    ParameterError
        σ = 1 (17 divides by 1 − σ); k = 0 (14 is linear, no saddle-node);
        k·s ≥ 0 (no saddle-node for any λ, condition (19)).
    """
    s = _s(p)
    require(
        p.k != 0.0, "k", p.k, "k != 0", "eqs. (14)-(16): with k = 0 the cubic (14) is linear and has no saddle-node"
    )
    require(
        p.k * s < 0.0,
        "sigma",
        p.sigma,
        "k*(sigma/(1-sigma) + eps*beta) < 0",
        "eq. (19)",
        f"here k*s = {p.k * s:g}: the periodic branch has no fold for any lambda",
    )
    return abs(s) / math.sqrt(3.0)


def a_sn_critical(p: Params) -> float:
    """A_SN,cr = (4/9)√(2/|k(σ−1)|)·|σ − εβ(σ−1)|^{3/2} (18, with the absolute value restored).

    The largest forcing amplitude with a saddle-node; it is reached at the cusp
    λ = λ_SN,cr. Same error conditions as :func:`lambda_sn_critical`.
    """
    lambda_sn_critical(p)  # validates sigma, k and existence (19)
    S = p.sigma - p.beta_bar * (p.sigma - 1.0)
    return 4.0 / 9.0 * math.sqrt(2.0 / abs(p.k * (p.sigma - 1.0))) * abs(S) ** 1.5


def paper_a_sn_critical(p: Params) -> float:
    """(18) exactly as printed: (4/9)√(2/|k(σ−1)|)·(σ − εβ(σ−1))^{3/2}.

    Raises
    ------
    ParameterError
        σ = 1 or k = 0 (1/|k(σ−1)|); k·s ≥ 0 (no saddle-node for any λ, (19), as in
        :func:`a_sn_critical`); σ − εβ(σ−1) < 0, where the printed power has no real value.
    """
    require(p.sigma != 1.0, "sigma", p.sigma, "sigma != 1", "eq. (18): 1/|k(sigma - 1)|")
    require(p.k != 0.0, "k", p.k, "k != 0", "eq. (18): 1/|k(sigma - 1)|")
    lambda_sn_critical(p)  # existence (19): the printed (18) too is the largest A of a saddle-node
    S = p.sigma - p.beta_bar * (p.sigma - 1.0)
    require(
        S >= 0.0,
        "sigma",
        p.sigma,
        "sigma - eps*beta*(sigma - 1) >= 0",
        "eq. (18) as printed: (sigma - eps*beta*(sigma-1))^(3/2)",
        f"here it is {S:g}",
    )
    return 4.0 / 9.0 * math.sqrt(2.0 / abs(p.k * (p.sigma - 1.0))) * S**1.5


def sn_points(p: Params, grid_points: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(A, N₀) of the saddle-nodes of (11) at damping p.lam, sorted by A (empty if none).

    Computed numerically, not from (16)–(18): along the branch of fixed points
    (parametrized by N₀, eq. 13) the determinant of the real Jacobian of (11)
    changes sign where a real eigenvalue crosses zero; those N₀ are bracketed
    and refined (Brent), and A = A(N₀). ``p.A`` is not used.
    """
    if p.k == 0.0:
        return np.empty(0), np.empty(0)

    def det(N):
        # at λ = 0 the branch meets A = 0 where S + (3k/4)(1 − σ)N² = 0 (the backbone of the free oscillation):
        # φ₂₀ = A/(λ(1 − σ) − i(...)) (13) is 0/0 there, its phase undefined; at A = 0 (11) is invariant under
        # φ → φe^{iθ}, so the determinant of (22) takes the same value at every phase, e.g. φ₂₀ = N. Not at
        # N = 0, the trivial state, which is no fold of the branch (Z₀ > 0, as in (16)): NaN, no root, there
        with np.errstate(invalid="ignore", divide="ignore"):
            phi2 = branch_phi2(p, N)
            return np.linalg.det(jacobian_real(p, np.where(np.isfinite(phi2) | (N == 0.0), phi2, N)))

    kw = {} if grid_points is None else {"n": grid_points}
    N = np.asarray(branch_roots(det, 0.0, n_max(p), **kw))
    A = np.sqrt(branch_F(p, N * N))
    order = np.argsort(A)
    return A[order], N[order]


def sn_locus(p: Params, grid_points: int | None = None) -> np.ndarray:
    """Forcing amplitudes A at which (11) has a saddle-node at damping p.lam (sorted; empty if none).

    Numerical, from the Jacobian of (11); see :func:`sn_points`.
    """
    return sn_points(p, grid_points)[0]


def sn_forcing_closed(p: Params) -> np.ndarray:
    """Forcing amplitudes A of the saddle-nodes at damping p.lam from the closed form (16) (sorted).

    (16) is quadratic in x = α₁α₂ − 9α₃α₄ (α₄ = −A²/(1−σ)² is the only A-dependent
    coefficient, Appendix A): 3α₃x² + 2α₂d·x + α₁d² = 0 with d = 6α₁α₃ − 2α₂², so
    x = d(−α₂ ± √(α₂² − 3α₁α₃))/(3α₃), α₄ = (α₁α₂ − x)/(9α₃) and A = |1 − σ|√(−α₄) for the
    roots with α₄ ≤ 0 whose double root Z₀ = x/d of (14)–(15) is positive (a fold of the
    physical branch N₀ = √Z₀; where k·s > 0, cf. (19), the double root is negative). Real roots
    need α₂² ≥ 3α₁α₃, i.e. λ ≤ λ_SN,cr (17); there are then two values, equal at the cusp
    (A = A_SN,cr (18)); at λ = 0 the lower one is A = 0. ``p.A`` is not used. Independent of
    the numerical :func:`sn_locus`, which the tests compare.

    Raises
    ------
    ParameterError
        σ = 1 (Appendix A) or k = 0 (α₃ = 0: (14) is not cubic).
    """
    require(p.k != 0.0, "k", p.k, "k != 0", "eq. (16): alpha_3 = 9k^2/16 must not vanish")
    a1, a2, a3, _ = alpha(p.replace(A=0.0))
    disc = a2 * a2 - 3.0 * a1 * a3
    d = 6.0 * a1 * a3 - 2.0 * a2 * a2
    if disc < 0.0 or d == 0.0:
        return np.empty(0)
    x = d * (-a2 + np.array([-1.0, 1.0]) * math.sqrt(disc)) / (3.0 * a3)
    a4 = (a1 * a2 - x) / (9.0 * a3)
    # alpha_4 = 0 (A = 0, at lambda = 0) comes out as +-round-off of the size of a1*a2/a3
    tol = 64.0 * np.finfo(float).eps * abs(a1 * a2) / (9.0 * a3)
    keep = (a4 <= tol) & (x / d > 0.0)
    return np.sort(abs(1.0 - p.sigma) * np.sqrt(np.maximum(-a4[keep], 0.0)))
