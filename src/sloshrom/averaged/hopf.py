"""Hopf bifurcations of the periodic solutions: eqs. (23)–(25), Appendix C.

Two independent routes:

* closed form: the Hopf condition (24), γ₃² − γ₁γ₂γ₃ + γ₄γ₁² = 0, is a quadratic
  in Z = N₀² (:func:`hopf_points_closed`); its double root gives λ_H,cr (25);
* numerical: along the fixed-point branch of (11), the eigenvalues of the
  Jacobian are computed and the points where a complex pair crosses the
  imaginary axis are located (:func:`hopf_locus`) — no use of (23)–(25).

Errata (see ERRATA.md): the text gives Ω_H² = γ₁/γ₃; from (23) at μ = iΩ it is
γ₃/γ₁. (24) prints Ω_H = ½√(ε(1+εσ)/(1+ε)); with γ₁, γ₃ of Appendix C (which
hold) it is ½√(ε(1+εσ²)/(1+ε)). Appendix C's γ₂ is misprinted
(:mod:`sloshrom.averaged.stability`); (25) nevertheless holds, so it was derived from a
correct γ₂.
"""

from __future__ import annotations

import math

import numpy as np

from .branch_scan import branch_roots, n_max
from ..model.params import Params, require
from .fixed_points import branch_F, branch_phi2
from .stability import characteristic_coefficients, eigenvalues, paper_characteristic_coefficients

__all__ = [
    "hopf_condition",
    "hopf_frequency",
    "hopf_linear_coefficient",
    "paper_hopf_frequency",
    "hopf_points_closed",
    "lambda_hopf_critical",
    "hopf_locus",
    "hopf_points",
]


def hopf_condition(p: Params, N, printed: bool = False):
    """Left-hand side of (24), γ₃² − γ₁γ₂γ₃ + γ₄γ₁², at N₀ = N.

    ``printed=True`` uses Appendix C as printed (misprinted γ₂).
    """
    gammas = paper_characteristic_coefficients if printed else characteristic_coefficients
    g1, g2, g3, g4 = gammas(p, N)
    return g3 * g3 - g1 * g2 * g3 + g4 * g1 * g1


def hopf_linear_coefficient(p: Params) -> float:
    """u = εβ(1+ε) + εσ − 1, which fixes the sign of the roots of (24) in Z = N₀².

    Dividing (24) by −γ₁²·ε(1+εσ)²/(16(1+ε)²) (γ₁ = λ(1+ε) ≠ 0) leaves, with y = k(1+ε)Z,

        (27/16)y² + 3u·y + u² + λ²(1+ε)² = 0.

    Its discriminant is (9/4)(u² − 3λ²(1+ε)²): real roots iff λ ≤ |u|/(√3(1+ε)) = λ_H,cr (25).
    Their product (16/27)(u² + λ²(1+ε)²) is positive and their sum −16u/9 has the sign of −u,
    so Z = y/(k(1+ε)) > 0 needs k·u < 0: only then has the fixed-point branch of (11) Hopf
    points (two, for 0 < λ < λ_H,cr). For k·u > 0 both roots are negative and for u = 0
    complex, at every λ > 0.
    """
    return p.beta_bar * (1.0 + p.eps) + p.eps * p.sigma - 1.0


def _require_hopf_set(p: Params, what: str) -> float:
    """Refuse parameter sets whose branch of (11) has no Hopf point for any λ > 0; return u."""
    require(p.k != 0.0, "k", p.k, "k != 0", "eq. (24): with k = 0 the Jacobian (22) is constant along the branch")
    u = hopf_linear_coefficient(p)
    where = "negative (or complex, for lambda > |u|/(sqrt(3)(1 + eps)))" if p.k * u > 0.0 else "complex"
    require(
        p.k * u < 0.0,
        "k",
        p.k,
        "k*(eps*beta*(1 + eps) + eps*sigma - 1) < 0",
        "eqs. (24), (25)",
        f"here eps*beta*(1 + eps) + eps*sigma - 1 = {u:g} (eps = {p.eps:g}, sigma = {p.sigma:g}, "
        f"beta = {p.beta:g}), so k*u = {p.k * u:g}: the roots N0^2 of (24) are {where} for every "
        f"lambda > 0 and the fixed-point branch of (11) has no Hopf point, hence no {what}",
    )
    return u


def hopf_frequency(p: Params) -> float:
    """Ω_H = √(γ₃/γ₁) = ½√(ε(1+εσ²)/(1+ε)), from (23) at μ = ±iΩ_H (24, corrected).

    The imaginary part a pair of eigenvalues of (22) has wherever it is on the imaginary axis
    with λ > 0, i.e. the frequency of every Hopf point of (11). It depends on ε and σ only (not
    on k, β, λ, A) and is returned for every parameter set, also where the branch has no Hopf
    point (k = 0, k·(εβ(1+ε) + εσ − 1) ≥ 0 or λ ≥ λ_H,cr; see :func:`lambda_hopf_critical`,
    which refuses those sets): it is then the frequency √(γ₃/γ₁) a Hopf point would have.
    """
    return 0.5 * math.sqrt(p.eps * (1.0 + p.eps * p.sigma**2) / (1.0 + p.eps))


def paper_hopf_frequency(p: Params) -> float:
    """Ω_H as printed in (24): ½√(ε(1+εσ)/(1+ε)) (every parameter set, as :func:`hopf_frequency`)."""
    return 0.5 * math.sqrt(p.eps * (1.0 + p.eps * p.sigma) / (1.0 + p.eps))


def _hopf_quadratic(p: Params, printed: bool = False):
    """Coefficients (a, b, c) of (24) as a Z-polynomial a Z² + b Z + c (Z = N₀²).

    Obtained by evaluating (24) at three Z values; (24) is exactly quadratic in Z
    because γ₁, γ₃ do not depend on N₀ and γ₂, γ₄ are quadratic in Z.
    """
    Z = np.array([0.0, 1.0, 2.0])
    y = hopf_condition(p, np.sqrt(Z), printed=printed)
    c = y[0]
    a = 0.5 * (y[2] - 2 * y[1] + y[0])
    b = y[1] - y[0] - a
    return a, b, c


def hopf_points_closed(p: Params, printed: bool = False) -> np.ndarray:
    """Forcing amplitudes A at the Hopf points from the closed-form condition (24) (sorted).

    The real positive roots Z of the quadratic (24) give A = A(√Z) by (13).
    ``printed=True`` uses the misprinted Appendix C.
    """
    require(p.lam > 0.0, "lam", p.lam, "lam > 0", "eq. (24): gamma_1 = gamma_3 = 0 at lambda = 0")
    a, b, c = _hopf_quadratic(p, printed)
    roots = np.roots([a, b, c]) if a != 0.0 else (np.array([-c / b]) if b != 0.0 else np.empty(0))
    Z = np.array([r.real for r in np.atleast_1d(roots) if abs(r.imag) <= 1e-12 * max(1.0, abs(r)) and r.real > 0.0])
    return np.sort(np.sqrt(branch_F(p, Z)))


def lambda_hopf_critical(p: Params) -> float:
    """λ_H,cr = (1/√3)|εβ + (εσ − 1)/(1 + ε)| (25): the largest damping with Hopf points.

    It is where the two roots of (24) in N₀² coincide; for 0 < λ < λ_H,cr they are positive and
    distinct (two Hopf points) only where k·(εβ(1+ε) + εσ − 1) < 0 (:func:`hopf_linear_coefficient`).

    Raises
    ------
    ParameterError
        k = 0 (no Hopf point: the Jacobian (22) does not depend on N₀); k·(εβ(1+ε) + εσ − 1) ≥ 0
        (the roots of (24) are negative or complex for every λ > 0: no Hopf point for any damping).
    """
    _require_hopf_set(p, "critical damping lambda_H,cr")
    return abs(p.beta_bar + (p.eps * p.sigma - 1.0) / (1.0 + p.eps)) / math.sqrt(3.0)


def _pair_sum_product(ev: np.ndarray) -> np.ndarray:
    """Re ∏_{i<j}(μᵢ + μⱼ) over the 4 eigenvalues (last axis): zero iff some μᵢ = −μⱼ."""
    out = np.ones(ev.shape[:-1], dtype=complex)
    for i in range(4):
        for j in range(i + 1, 4):
            out = out * (ev[..., i] + ev[..., j])
    return out.real


def hopf_points(p: Params, grid_points: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(A, N₀) of every point of the fixed-point branch of (11) where a complex pair of
    eigenvalues is on the imaginary axis, at damping p.lam; sorted by A.

    Computed from the eigenvalues of the Jacobian along the branch: the test
    function ∏_{i<j}(μᵢ + μⱼ) vanishes where μᵢ = −μⱼ; of its roots, those where
    the pair is complex (μ = ±iΩ, Ω ≠ 0) are Hopf points, the others (real ±ν,
    neutral saddles) are discarded. Independent of (23)–(25). ``p.A`` is not
    used. The points may lie on any branch, also on the saddle branch between
    the two saddle-nodes, where they do not change the stability flag.

    Raises
    ------
    ParameterError
        λ = 0: the trace of (22) is −λ(1+ε) = 0 and eigenvalues come in ±μ pairs,
        so every centre-type point would count.
    """
    require(
        p.lam > 0.0,
        "lam",
        p.lam,
        "lam > 0",
        "eq. (22): at lambda = 0 the eigenvalues come in pairs +-mu along the whole branch",
    )
    if p.k == 0.0:
        return np.empty(0), np.empty(0)

    def test(N):
        return _pair_sum_product(eigenvalues(p, branch_phi2(p, N)))

    kw = {} if grid_points is None else {"n": grid_points}
    hopf = []
    for N in branch_roots(test, 0.0, n_max(p), **kw):
        ev = eigenvalues(p, branch_phi2(p, N))
        i, j = min(((i, j) for i in range(4) for j in range(i + 1, 4)), key=lambda ij: abs(ev[ij[0]] + ev[ij[1]]))
        omega = abs(ev[i].imag)
        if omega > 1e-8 * max(1.0, np.max(np.abs(ev))) and abs(ev[i].real) < 1e-6:
            hopf.append(N)
    N = np.asarray(hopf)
    A = np.sqrt(branch_F(p, N * N))
    order = np.argsort(A)
    return A[order], N[order]


def hopf_locus(p: Params, grid_points: int | None = None) -> np.ndarray:
    """Forcing amplitudes A at which a fixed point of (11) has a pair of eigenvalues crossing the
    imaginary axis, at damping p.lam (sorted; empty if none). See :func:`hopf_points`."""
    return hopf_points(p, grid_points)[0]
