"""Periodic solutions and their saddle-nodes: (12)–(20), Appendix A.

From the derived fixed-point equations (12): the first is solved for φ₁₀ and
substituted in the second, which then reads φ₂₀·W(Z) + r = 0 with Z = |φ₂₀|²;
its modulus squared is the amplitude equation (13), Z|W(Z)|² = |r|², a cubic
in Z (14) whose coefficients, scaled so that α₃ = 9k²/16 as printed, are the
derived Appendix A.

Saddle-nodes (15)–(20): (16) is compared with the discriminant of (14) in
generic coefficients α₁…α₄; λ_SN,cr (17) and A_SN,cr (18) are derived at the
cusp (the double root of (15), where three fixed points merge), and again by the
paper's own route (the discriminant of (16) as a polynomial in A², resp. in
λ²); the existence condition (19) is Z_cusp > 0, i.e. A_SN,cr² > 0.
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S

__all__ = ["derive", "GENERIC_ALPHA", "sn_condition_generic"]

#: generic coefficients of the cubic (14), for identities that hold for any α
GENERIC_ALPHA = sp.symbols("alpha_1:5")
_Zg = sp.Symbol("Z_g")


def sn_condition_generic(a1, a2, a3, a4):
    """(15) at the common root Z₀ of (14) and (15), times the square of its denominator.

    3·(14) − Z·(15) = α₂Z² + 2α₁Z + 3α₄; eliminating Z² with (15) leaves the linear
    equation (2α₂² − 6α₁α₃)Z + α₁α₂ − 9α₃α₄ = 0, whose root Z₀ = u/d is put in (15).
    """
    z = sp.Symbol("z")
    cubic = a3 * z**3 + a2 * z**2 + a1 * z + a4
    quad = sp.expand(3 * cubic - z * sp.diff(cubic, z))  # α₂z² + 2α₁z + 3α₄
    lin = sp.expand(3 * a3 * quad - a2 * sp.diff(cubic, z))  # degree 1 in z
    u, d = -lin.coeff(z, 0), lin.coeff(z, 1)
    return sp.expand(sp.diff(cubic, z).subs(z, u / d) * d**2)


def derive(D: dict) -> None:
    """Add (13)–(20) and Appendix A to ``D`` (needs ``eq12`` from :mod:`.averaging`)."""
    f1, f2 = D["eq12"]
    phi10 = sp.solve(f1, S.phi1)[0]
    g = sp.expand(f2.subs(S.phi1, phi10))
    r = g.subs({S.phi2: 0, S.phi2c: 0})
    W = sp.expand(sp.expand((g - r) / S.phi2).subs(S.phi2c, S.Z / S.phi2))
    assert not W.has(S.phi2), "(12) is not of the form phi20*W(|phi20|^2) + r"
    Wc = S.conj(W)
    P = sp.Poly(sp.expand(S.Z * W * Wc - r * S.conj(r)), S.Z)
    lead = P.LC()
    scale = sp.Rational(9, 16) * S.k**2 / lead
    a3, a2, a1, a0 = [sp.factor(sp.cancel(c * scale)) for c in P.all_coeffs()]
    D["eq13.phi10"] = sp.factor(phi10)  # φ₁₀ in terms of φ₂₀, from the first of (12)
    D["eq13.W"], D["eq13.r"] = sp.collect(W, S.Z), sp.factor(r)
    D["eq13.phi20"] = sp.factor(-r / W)  # φ₂₀ = −r/W(Z): the fixed point of amplitude √Z
    D["eq13.theta0"] = None  # θ₀ = arg φ₂₀; numeric only
    D["eq13"] = sp.expand(sp.cancel((S.Z * W * Wc - r * S.conj(r)) * scale))  # (13) as Z·|W|² − |r|², scaled
    D["appA"] = {"alpha1": a1, "alpha2": a2, "alpha3": a3, "alpha4": a0}
    cubic = a3 * S.Z**3 + a2 * S.Z**2 + a1 * S.Z + a0
    D["eq14"] = cubic
    D["eq15"] = sp.diff(cubic, S.Z)

    g1, g2, g3, g4 = GENERIC_ALPHA
    generic = g3 * _Zg**3 + g2 * _Zg**2 + g1 * _Zg + g4
    disc = sp.discriminant(generic, _Zg)
    D["eq16.discriminant_generic"] = disc
    D["eq16.generic"] = sp.factor(sn_condition_generic(g1, g2, g3, g4))
    D["eq16.ratio_to_discriminant"] = sp.factor(sp.cancel(D["eq16.generic"] / disc))
    D["eq16.resultant_generic"] = sp.factor(sp.resultant(generic, sp.diff(generic, _Zg), _Zg))
    al = {g1: a1, g2: a2, g3: a3, g4: a0}
    D["eq16"] = sp.factor(D["eq16.generic"].subs(al))  # the SN condition in the parameters
    D["eq16.discriminant"] = sp.factor(disc.subs(al))

    # cusp: (15) has a double root Z* (disc of (15) = 0) ⇒ λ_SN,cr; Z* = −α₂/(3α₃)
    d15 = sp.factor(sp.discriminant(sp.diff(generic, _Zg), _Zg))
    D["eq17.cusp_condition_generic"] = d15  # −4(3α₁α₃ − α₂²)
    lam2 = sp.solve(sp.numer(sp.together(d15.subs(al))), S.lam**2)
    lam2 = [sp.factor(x) for x in lam2 if x != 0]
    assert len(lam2) == 1
    D["eq17.lambda_squared"] = lam2[0]
    D["eq17"] = sp.sqrt(lam2[0])
    Zc = sp.factor(-a2 / (3 * a3))
    D["eq17.Z_cusp"] = Zc
    A2 = sp.solve(sp.numer(sp.together(cubic.subs(S.Z, Zc).subs(S.lam**2, lam2[0]))), S.A**2)
    A2 = [sp.factor(x) for x in A2 if x != 0]
    assert len(A2) == 1
    D["eq18.A_squared"] = A2[0]
    D["eq18"] = sp.sqrt(A2[0])

    # the paper's routes: discriminant of (16) in α₄ (∝ A²) and in α₁ (= λ² + const)
    p16 = D["eq16.generic"]
    D["eq17.paper_route"] = sp.factor(sp.discriminant(p16, g4).subs(al))
    D["eq18.paper_route"] = sp.factor(sp.discriminant(p16, g1).subs(al))

    # (19): SN exists for small λ iff Z* > 0 (three positive roots merge there), i.e. A_SN,cr² > 0;
    # the sign of Z* is that of −k s = −k S/(1−σ), i.e. of −k(1−σ)S, a quadratic in σ
    bb = sp.Symbol("\\bar{\\beta}", nonnegative=True)
    S_ = S.sigma + S.eps * S.beta * (1 - S.sigma)
    D["eq19.Zcusp_sign_check"] = sp.factor(sp.cancel(Zc * (1 - S.sigma) ** 2 / (-(1 - S.sigma) * S_ / S.k)))
    poly19 = sp.expand((S.k * (1 - S.sigma) * S_).subs(S.eps * S.beta, bb))
    D["eq19"] = sp.collect(poly19, S.sigma)  # SN exists ⇔ this < 0
    D["eq19.beta_bar"] = bb
    D["eq20"] = sorted(sp.solve(poly19, S.sigma), key=sp.default_sort_key)
