"""The reduced equation (26) with Appendix D, and the multiple-scales hierarchy (27)–(30).

(26): the second equation of the derived (11) is solved for φ₁, differentiated,
and φ₁' eliminated with the first equation, all with φ₁(τ), φ₂(τ) as functions
and the derived c_ij; the coefficients c̄₁…c̄₅ are read off the result
(Appendix D) and the derivative terms are checked to be a total derivative
d/dτ(c̄₁φ₂ + c̄₂|φ₂|²φ₂).

(27)–(28): with d/dτ = D₀ + εD₁ and φ₂ = φ₂(T₀, T₁) *not* expanded, the
exact coefficients c̄ᵢ(ε) are Taylor-expanded in ε at fixed σ, β, λ, k, A
(``expansion="paper"``), and the coefficients of ε⁰ and ε¹ of (26) are the
O(1) and O(ε) equations. The alternative ``expansion="uniform"`` keeps c̄₁, c̄₂
whole in the O(1) operator and c̄₃/ε, c̄₄/ε, c̄₅ whole in the O(ε) forcing
(the distinguished limit εσ, εβ = O(1)); it is not the paper's and serves to
measure what the truncation drops.
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S
from .algebra import taylor

__all__ = ["derive", "T0", "T1"]

T0, T1 = sp.symbols("T_0 T_1", real=True)


def _reduce_to_phi2(D):
    tau = S.tau
    p1, p2, p2c = (sp.Function(n)(tau) for n in ("p1", "p2", "p2c"))
    rhs1 = D["eq11.phi1"].subs({S.phi1: p1, S.phi2: p2})
    rhs2 = D["eq11.phi2"].subs({S.phi1: p1, S.phi2: p2, S.phi2c: p2c})
    # φ₁ from the second of (11), then its derivative from the first
    phi1_of = sp.solve(sp.Eq(sp.diff(p2, tau), rhs2), p1)[0]
    second = sp.diff(rhs2, tau).subs(sp.diff(p1, tau), rhs1).subs(p1, phi1_of)
    eq = sp.expand(sp.diff(p2, tau, 2) - second)  # (26) as residual = 0
    # read off c̄ᵢ: coefficients of φ₂', φ₂²φ̄₂', φ₂, |φ₂|²φ₂ and the constant
    d1, dd, d1c = sp.symbols("d1 dd d1c")
    e = eq.subs(sp.diff(p2, tau, 2), dd).subs({sp.diff(p2, tau): d1, sp.diff(p2c, tau): d1c})
    x, xc = sp.symbols("x xc")
    e = sp.expand(e.subs({p2: x, p2c: xc}))
    P = sp.Poly(e, dd, d1, d1c, x, xc)
    co = lambda *m: sp.factor(sp.cancel(P.coeff_monomial(sp.Mul(*m))))  # noqa: E731
    cb = {
        "cb1": co(d1),
        "cb2": co(x**2, d1c),
        "cb3": -co(x),
        "cb4": -co(x**2, xc),
        "cb5": sp.factor(-co(1) / (S.eps * S.A / 2)),
    }
    total_derivative = sp.cancel(co(x, xc, d1) - 2 * cb["cb2"]) == 0 and co(dd) == 1
    leftover = sp.expand(
        e
        - (
            dd
            + cb["cb1"] * d1
            + cb["cb2"] * (2 * x * xc * d1 + x**2 * d1c)
            - cb["cb3"] * x
            - cb["cb4"] * x**2 * xc
            - S.eps * S.A / 2 * cb["cb5"]
        )
    )
    return eq, cb, total_derivative and sp.cancel(leftover) == 0, (p2, p2c)


def hierarchy(cb: dict, expansion: str = "paper"):
    """O(1) and O(ε) equations of (26) under (27), for φ₂ = f(T₀, T₁), f̄ = fc(T₀, T₁).

    ``expansion="paper"``: c̄ᵢ Taylor-expanded in ε at fixed σ, β, λ, k, A.
    ``expansion="uniform"``: c̄₁, c̄₂ kept whole at O(1); c̄₃/ε, c̄₄/ε, c̄₅ whole at O(ε).
    """
    f, fc = sp.Function(S.PHI2)(T0, T1), sp.Function(S.PHI2C)(T0, T1)
    if expansion == "paper":
        c1 = taylor(cb["cb1"], S.eps, 1)
        c2 = taylor(cb["cb2"], S.eps, 1)
        c3 = taylor(cb["cb3"], S.eps, 1)
        c4 = taylor(cb["cb4"], S.eps, 1)
        c5 = taylor(cb["cb5"], S.eps, 0)
        assert c3[0] == 0 and c4[0] == 0, "c3, c4 are not O(eps)"
        o1_lin, o1_cub = c1[0], c2[0]
        e_lin, e_cub = c1[1], c2[1]
        g3, g4, g5 = c3[1], c4[1], c5[0]
    elif expansion == "uniform":
        o1_lin, o1_cub = cb["cb1"], cb["cb2"]
        e_lin = e_cub = sp.Integer(0)
        g3, g4, g5 = sp.cancel(cb["cb3"] / S.eps), sp.cancel(cb["cb4"] / S.eps), cb["cb5"]
    else:
        raise ValueError(f"expansion = {expansion!r} is not allowed: need 'paper' or 'uniform'")
    cube = f**2 * fc
    D0 = lambda g: sp.diff(g, T0)  # noqa: E731
    D1 = lambda g: sp.diff(g, T1)  # noqa: E731
    order1 = D0(D0(f)) + D0(o1_lin * f + o1_cub * cube)
    orderE = (
        2 * D0(D1(f))
        + D0(e_lin * f + e_cub * cube)
        + D1(o1_lin * f + o1_cub * cube)
        - (g3 * f + g4 * cube + S.A / 2 * g5)
    )
    coeffs = dict(o1_lin=o1_lin, o1_cub=o1_cub, e_lin=e_lin, e_cub=e_cub, g3=g3, g4=g4, g5=g5)
    return sp.expand(order1), sp.expand(orderE), coeffs, (f, fc)


def derive(D: dict) -> None:
    """Add (26), Appendix D, (27)–(30) to ``D`` (needs ``eq11.*``, ``appB``)."""
    eq, cb, ok, (p2, p2c) = _reduce_to_phi2(D)
    D["eq26"] = eq
    D["appD.derived"] = cb
    D["eq26.is_of_the_printed_form"] = ok
    # Appendix D in terms of c_ij, evaluated with the derived c_ij: compared in compare.py
    D["eq26.functions"] = (p2, p2c)

    # the exact ε-dependence: the full equation (26) with d/dτ = D₀ + εD₁, expanded in ε
    f, fc = sp.Function(S.PHI2)(T0, T1), sp.Function(S.PHI2C)(T0, T1)
    Dt = lambda g: sp.diff(g, T0) + S.eps * sp.diff(g, T1)  # noqa: E731
    full = (
        Dt(Dt(f))
        + Dt(cb["cb1"] * f + cb["cb2"] * f**2 * fc)
        - (cb["cb3"] * f + cb["cb4"] * f**2 * fc + S.eps * S.A / 2 * cb["cb5"])
    )
    e0, e1 = taylor(full, S.eps, 1)
    D["eq28.taylor_of_26"] = (sp.expand(e0), sp.expand(e1))

    o1, oe, co, _ = hierarchy(cb, "paper")
    D["eq28.O1"], D["eq28.Oeps"], D["eq28.coefficients"] = o1, oe, co
    u1, ue, uco, _ = hierarchy(cb, "uniform")
    D["eq28.uniform.O1"], D["eq28.uniform.Oeps"], D["eq28.uniform.coefficients"] = u1, ue, uco

    # (29): the O(1) equation is D₀ of [D₀φ₂ + c̄₁⁽⁰⁾φ₂ + c̄₂⁽⁰⁾|φ₂|²φ₂]; (30) its stationary points
    inner = sp.diff(f, T0) + co["o1_lin"] * f + co["o1_cub"] * f**2 * fc
    D["eq29.inner"] = sp.expand(inner)
    D["eq29.is_T0_derivative"] = sp.expand(sp.diff(inner, T0) - o1) == 0
    Phi, Phic = sp.symbols("Phi \\bar{\\Phi}")
    D["eq30"] = sp.expand((co["o1_lin"] * Phi + co["o1_cub"] * Phi**2 * Phic))  # = C(T₁)
    D["eq30.uniform"] = sp.expand((uco["o1_lin"] * Phi + uco["o1_cub"] * Phi**2 * Phic))
    D["eq30.Phi"] = (Phi, Phic)
