"""Hopf bifurcations: the condition and frequency (24), the critical damping (25).

At μ = iΩ (Ω real, ≠ 0) the real and imaginary parts of (23) give
Ω⁴ − γ₂Ω² + γ₄ = 0 and Ω(γ₃ − γ₁Ω²) = 0, hence Ω_H² = γ₃/γ₁ and
γ₃² − γ₁γ₂γ₃ + γ₄γ₁² = 0 (24a), which is minus the Hurwitz determinant Δ₃.
With the derived γ's (24a) is a quadratic in Z = N²; the two roots merge where
its discriminant vanishes, which gives λ_H,cr (25).
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S

__all__ = ["derive", "GENERIC_GAMMA"]

GENERIC_GAMMA = sp.symbols("gamma_1:5", real=True)


def hopf_condition_generic(g1, g2, g3, g4):
    """(24a) in generic γ's, derived: P(iΩ) = 0 with Ω² = γ₃/γ₁, times γ₁²."""
    Om2 = g3 / g1
    return sp.expand((Om2**2 - g2 * Om2 + g4) * g1**2)


def derive(D: dict) -> None:
    """Add (24), (25) and the frequency to ``D`` (needs ``appC``)."""
    g1, g2, g3, g4 = GENERIC_GAMMA
    Pm = S.mu**4 + g1 * S.mu**3 + g2 * S.mu**2 + g3 * S.mu + g4
    at = sp.expand(Pm.subs(S.mu, sp.I * S.Omega))
    re, im = sp.re(at), sp.im(at)
    Om2 = sp.solve(sp.cancel(im / S.Omega), S.Omega**2)
    assert len(Om2) == 1
    D["eq24.Omega_squared_generic"] = Om2[0]  # γ₃/γ₁
    cond = sp.factor(sp.expand(re.subs(S.Omega**2, Om2[0]).subs(S.Omega**4, Om2[0] ** 2) * g1**2))
    D["eq24.condition_generic"] = sp.expand(cond)
    hurwitz = sp.Matrix([[g1, g3, 0], [1, g2, g4], [0, g1, g3]]).det()
    D["eq24.hurwitz_delta3"] = sp.expand(hurwitz)
    gam = D["appC"]
    sub = {g1: gam["gamma1"], g2: gam["gamma2"], g3: gam["gamma3"], g4: gam["gamma4"]}
    D["eq24.Omega_H"] = sp.sqrt(sp.factor(Om2[0].subs(sub)))
    cZ = sp.expand(sp.cancel(D["eq24.condition_generic"].subs(sub)).subs(S.N, sp.sqrt(S.Z)))
    D["eq24"] = cZ
    q = sp.Poly(sp.numer(sp.together(cZ)), S.Z)
    assert q.degree() == 2, "(24) is not quadratic in Z = N^2"
    a, b, c = q.all_coeffs()
    D["eq24.quadratic"] = (sp.factor(a), sp.factor(b), sp.factor(c))
    disc = sp.factor(b**2 - 4 * a * c)
    D["eq25.discriminant"] = disc
    # factors of the discriminant that depend on λ and may vanish for λ > 0
    roots = []
    for fac, _ in sp.factor_list(disc)[1]:
        if fac.has(S.lam):
            roots += [r for r in sp.solve(fac, S.lam**2) if r != 0]
    D["eq25.lambda_squared_roots"] = [sp.factor(r) for r in roots]
    D["eq25"] = [sp.sqrt(r) for r in D["eq25.lambda_squared_roots"]]
