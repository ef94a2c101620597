"""The slow invariant manifold and the slow flow on it: (31)–(45), Appendix E.

Starting from the derived O(1) and O(ε) equations (:mod:`.multiple_scales`):

* (31) is |C|² = |c̄₁⁽⁰⁾Φ + c̄₂⁽⁰⁾|Φ|²Φ|² from (30), times 4; (32) its extrema in Z = N²;
* (33) is the O(ε) equation on the SIM (D₀Φ = 0); (34) its split into
  P·D₁Φ + Q·D₁Φ̄ = G; (35) the solution of (34) with its conjugate;
* (36) is (35) in polar form Φ = Ne^{iθ}, with e^{iθ} kept as a symbol so that
  every comparison is an exact identity of Laurent polynomials;
* (38)/Appendix E are the coefficients of cos θ, sin θ in the numerators f₁ and
  N·f₂ of (36)–(37); (39) is cos²θ + sin²θ = 1 eliminated from (38);
* (40)–(43): folded singularities, where g(N) = 0 and the augmented matrix
  [ξ | ρ] has rank one; (43) is the first row of (38) in amplitude–phase form;
  (44) is the least A for which (43) is solvable at each fold (41); (45) the
  smaller of the two.

:func:`slow_flow` does the same for any set of hierarchy coefficients: with the
``uniform`` ones of :mod:`.multiple_scales` it gives the SIM, its folds and
the SMR threshold without the paper's truncation in ε, used to measure it.
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S
from .multiple_scales import T1, hierarchy

__all__ = ["derive", "slow_flow", "ETH", "C2", "sim_lhs", "conj_eth"]

ETH = sp.Symbol("e_theta")  # e^{iθ}
C2 = sp.Symbol("C2", nonnegative=True)  # |C(T₁)|²
_cos = (ETH + 1 / ETH) / 2
_sin = (ETH - 1 / ETH) / (2 * sp.I)


def conj_eth(expr):
    """Complex conjugate of an expression in ETH with real parameters and N: ETH ↦ 1/ETH, i ↦ −i."""
    return sp.sympify(expr).xreplace({ETH: 1 / ETH}).xreplace({sp.I: -sp.I})


def trig_coefficients(expr):
    """(a, p, q) with expr = a + p cos θ + q sin θ, for an expression linear in e^{±iθ}."""
    e = sp.expand(expr)
    cp = e.coeff(ETH, 1)
    cm = e.coeff(ETH, -1)
    a = sp.expand(e - cp * ETH - cm / ETH)
    assert not a.has(ETH), "not linear in cos, sin"
    return sp.factor(a), sp.factor(sp.expand(cp + cm)), sp.factor(sp.expand(sp.I * (cp - cm)))


def sim_lhs(co: dict):
    """|c̄₁Φ + c̄₂|Φ|²Φ|² = Z |c̄₁ + c̄₂Z|² in Z = N² (the SIM is this = |C|²)."""
    w = co["o1_lin"] + co["o1_cub"] * S.Z
    return sp.expand(S.Z * w * S.conj(w))


def slow_flow(co: dict, cb: dict, expansion: str):
    """The slow flow on the SIM for hierarchy coefficients ``co``: (33)–(38) and the fold data.

    Returns a dict with the O(ε) equation on the SIM, P, Q, G of (34), D₁Φ (35),
    N', θ' (36), the common denominator, and the ξ, ρ of (38) (rows: f₁ and N·f₂,
    normalized as in the paper: g = 2(λ² + 1 − 3kN² + (27k²/16)N⁴) at the
    paper's order).
    """
    _, oe, _, (f, fc) = hierarchy(cb, expansion)
    Phi, Phic = sp.Function("Phi")(T1), sp.Function(S.PHIC)(T1)
    on_sim = sp.expand(oe.subs({f: Phi, fc: Phic}).doit())
    d, dc, x, xc = sp.symbols("d dc x xc")
    e = on_sim.subs({sp.diff(Phi, T1): d, sp.diff(Phic, T1): dc}).subs({Phi: x, Phic: xc})
    e = sp.expand(e)
    P, Q = sp.expand(e.coeff(d)), sp.expand(e.coeff(dc))
    G = sp.expand(-(e - P * d - Q * dc))
    # (35): P d + Q dc = G and its conjugate (x ↔ xc, i ↦ −i)
    cj = lambda z: S.conj(z.xreplace({x: S.phi2, xc: S.phi2c})).xreplace({S.phi2: x, S.phi2c: xc})  # noqa: E731
    # Cramer's rule for [[P, Q], [Q̄, P̄]]·(d, d̄) = (G, Ḡ)
    D1Phi = sp.cancel((G * cj(P) - Q * cj(G)) / (P * cj(P) - Q * cj(Q)))
    # (36): Φ = N e^{iθ}; N' = Re(e^{−iθ}D₁Φ), θ' = Im(e^{−iθ}D₁Φ)/N
    polar = {x: S.N * ETH, xc: S.N / ETH}
    rot = sp.cancel(D1Phi.xreplace(polar) / ETH)
    Nd = sp.cancel((rot + conj_eth(rot)) / 2)
    thd = sp.cancel((rot - conj_eth(rot)) / (2 * sp.I * S.N))
    den = sp.factor(sp.denom(sp.together(Nd)))
    return dict(on_sim=on_sim, P=P, Q=Q, G=G, D1Phi=D1Phi, Nd=Nd, thd=thd, den=den, symbols=(d, dc, x, xc))


#: generic SIM coefficients: c̄₁ → a + ib, c̄₂ → −ic, c̄₃/ε → h₃ + ih₃', c̄₄/ε → h₄, c̄₅ = i/2
GEN = dict(zip(["a", "b", "c", "h3r", "h3i", "h4"], sp.symbols("a b c h_3 h_3' h_4", real=True)))


def generic_values(co: dict) -> dict:
    """Values of the generic symbols :data:`GEN` for hierarchy coefficients ``co`` (checks the structure)."""
    lin, cub, g3, g4, g5 = co["o1_lin"], co["o1_cub"], co["g3"], co["g4"], co["g5"]
    re = lambda z: sp.factor(sp.expand((z + S.conj(z)) / 2))  # noqa: E731
    im = lambda z: sp.factor(sp.expand((z - S.conj(z)) / (2 * sp.I)))  # noqa: E731
    assert re(cub) == 0 and im(g4) == 0 and sp.simplify(g5 - sp.I / 2) == 0, "unexpected coefficient structure"
    return {
        GEN["a"]: re(lin),
        GEN["b"]: im(lin),
        GEN["c"]: -im(cub),
        GEN["h3r"]: re(g3),
        GEN["h3i"]: im(g3),
        GEN["h4"]: re(g4),
    }


def slow_flow_generic() -> dict:
    """Slow flow D₁[c̄₁Φ + c̄₂|Φ|²Φ] = (c̄₃/ε)Φ + (c̄₄/ε)|Φ|²Φ + (A/2)c̄₅ for generic coefficients :data:`GEN`.

    Returns N', θ', the fold condition (the Z-derivative of the SIM), and the
    least A² for which both numerators vanish at a fold (the folded singularity
    condition), as functions of N.
    """
    a, b, c, h3r, h3i, h4 = (GEN[n] for n in ("a", "b", "c", "h3r", "h3i", "h4"))
    Z = S.N**2
    # polar form by hand-free algebra: K(Φ) = (a + i(b − cZ))Φ; D₁K = e^{iθ}[(a + i(b − 3cZ))N' + i(a + i(b − cZ))Nθ']
    #   = e^{iθ}[ (a N' − (b − cZ) N θ') + i((b − 3cZ) N' + a N θ') ]  (with Z' = 2NN')
    Nd, th = sp.symbols("N_d theta_d")
    Kd = (a + sp.I * (b - c * Z)) * (Nd + sp.I * S.N * th) - 2 * sp.I * c * Z * Nd
    H = (h3r + sp.I * h3i) * S.N + h4 * Z * S.N + S.A / 2 * (sp.I / 2) / ETH  # e^{−iθ}·H(Φ), c̄₅ = i/2
    eqs = [sp.expand((Kd - H + conj_eth(Kd - H)) / 2), sp.expand((Kd - H - conj_eth(Kd - H)) / (2 * sp.I))]
    M = sp.Matrix([[sp.expand(e).coeff(Nd) for e in eqs], [sp.expand(e).coeff(th) for e in eqs]]).T
    rhs = -sp.Matrix([sp.expand(e.subs({Nd: 0, th: 0})) for e in eqs])
    det = sp.factor(M.det())
    num = M.adjugate() * rhs
    Ndv, thv = sp.cancel(num[0] / det), sp.cancel(num[1] / det)
    # fold: det = 0 ⇔ d/dZ [Z|c̄₁ + c̄₂Z|²] = 0; folded singularity: num[0] = 0 there
    fold = sp.expand(sp.diff(S.Z * ((a**2) + (b - c * S.Z) ** 2), S.Z))
    a0, p, qq = trig_coefficients(sp.expand(num[0]))
    smr = sp.factor(a0**2 / ((p**2 + qq**2) / S.A**2))  # A ≥ |a0|/√(p² + q²) (p, q ∝ A)
    return dict(
        Nd=Ndv,
        thd=thv,
        det=det,
        fold=fold,
        smr_A_squared=smr,
        fold_vs_det=sp.cancel(det.subs(S.N, sp.sqrt(S.Z)) / fold),
        fixed_points=sp.expand(H),
    )


def _fold_data(co, flow, g_norm):
    """ξ, ρ (38) from f₁ = g·N', f₂ = g·θ' (rows f₁ and N f₂), det ξ, and the SMR threshold at a fold."""
    f1 = sp.expand(sp.cancel(flow["Nd"] * g_norm))
    f2 = sp.expand(sp.cancel(flow["thd"] * g_norm))
    a1, p1, q1 = trig_coefficients(f1)
    a2, p2, q2 = trig_coefficients(sp.expand(S.N * f2))
    xi = sp.Matrix([[p1, q1], [p2, q2]])
    rho = sp.Matrix([-a1, -a2])
    return dict(f1=f1, f2=f2, xi=xi, rho=rho, det=sp.factor(xi.det()))


def derive(D: dict) -> None:
    """Add (31)–(45) and Appendix E to ``D`` (needs :mod:`.multiple_scales`)."""
    co, cb = D["eq28.coefficients"], D["appD.derived"]
    # (31) and (32) at the paper's order
    lhs = sim_lhs(co)
    D["eq31"] = sp.expand(4 * lhs - 4 * C2)  # = 0 on the SIM, ×4 as printed
    D["eq32"] = sp.expand(sp.diff(4 * lhs, S.Z))
    D["eq32.roots"] = [sp.factor(r) for r in sp.solve(D["eq32"], S.Z)]

    flow = slow_flow(co, cb, "paper")
    D["eq33"] = flow["on_sim"]
    D["eq34.P"], D["eq34.Q"], D["eq35.G"] = flow["P"], flow["Q"], flow["G"]
    D["eq35"] = flow["D1Phi"]
    D["eq35.symbols"] = flow["symbols"]
    D["eq36.N"], D["eq36.theta"] = flow["Nd"], flow["thd"]
    D["eq36.denominator"] = flow["den"]

    g = 2 * (S.lam**2 + 1 - 3 * S.k * S.N**2 + sp.Rational(27, 16) * S.k**2 * S.N**4)  # (37): g(N) as printed
    D["eq37.g_over_derived_denominator"] = sp.factor(sp.cancel(g / flow["den"]))
    fd = _fold_data(co, flow, g)
    D["eq37.f1"], D["eq37.f2"] = fd["f1"], fd["f2"]
    D["appE.xi"], D["appE.rho"] = fd["xi"], fd["rho"]
    D["eq38.det"] = fd["det"]
    D["eq38.det_over_g"] = sp.factor(sp.cancel(fd["det"] / g))

    # (39): eliminate θ — (ξ⁻¹ρ)·(ξ⁻¹ρ) = 1, times det²
    xi, rho = fd["xi"], fd["rho"]
    cs = xi.adjugate() * rho
    elim = sp.factor(sp.expand(cs[0] ** 2 + cs[1] ** 2 - fd["det"] ** 2))
    D["eq39.eliminant"] = elim
    D["eq39"] = elim

    # (40)–(42): folds; rank of [ξ | ρ] at g = 0: both 2×2 minors vanish modulo g̃(N)
    gt = sp.expand(g / 2)
    D["eq40"] = gt
    D["eq41"] = [sp.sqrt(r) for r in D["eq32.roots"]]
    aug = xi.row_join(rho)
    minors = [sp.expand(aug[0, i] * aug[1, j] - aug[0, j] * aug[1, i]) for i, j in ((0, 1), (0, 2), (1, 2))]
    D["eq42.minors_mod_g"] = [
        sp.rem(sp.Poly(sp.expand(m * S.N**0), S.N), sp.Poly(gt, S.N)).as_expr() if m.is_polynomial(S.N) else m
        for m in minors
    ]
    D["eq42"] = [sp.expand((xi[i, 0] * sp.cos(S.theta) + xi[i, 1] * sp.sin(S.theta)) - rho[i]) for i in range(2)]

    # (43): first row as A R cos(θ − γ₀) = λN with cos γ₀ = ξ₁₁/(A R), sin γ₀ = ξ₁₂/(A R)
    R = sp.sqrt(sp.factor((xi[0, 0] / S.A) ** 2 + (xi[0, 1] / S.A) ** 2))
    D["eq43.R"] = R
    D["eq43.cos_gamma0"] = sp.factor(xi[0, 0] / (S.A * R))
    D["eq43.sin_gamma0"] = sp.factor(xi[0, 1] / (S.A * R))
    D["eq43.rhs"] = sp.factor(rho[0] / (S.A * R))  # cos(θ₀ − γ₀) = this
    # the row itself, for comparison with the printed (43) multiplied out
    D["eq43.row"] = sp.expand(xi[0, 0] * _cos + xi[0, 1] * _sin - rho[0])

    # (44): least A with |rhs| ≤ 1 at each fold, in q = √(1 − 3λ²)
    q = sp.Symbol("q", positive=True)
    A_fold = []
    for sgn in (1, -1):
        Zf = (8 + sgn * 4 * q) / (9 * S.k)
        val = sp.factor(
            sp.cancel(
                (rho[0] ** 2 / ((xi[0, 0] / S.A) ** 2 + (xi[0, 1] / S.A) ** 2))
                .subs(S.N, sp.sqrt(Zf))
                .subs(S.lam**2, (1 - q**2) / 3)
                .subs(S.lam, sp.sqrt((1 - q**2) / 3))
            )
        )
        A_fold.append(val)
    D["eq44.q"] = q
    D["eq44.A_squared"] = A_fold  # [upper fold (+), lower fold (−)], in q
    D["eq45.difference"] = sp.factor(sp.cancel(A_fold[0] - A_fold[1]))  # > 0 ⇒ lower fold gives the minimum

    # the same for generic coefficients, then without the paper's truncation (εσ, εβ = O(1))
    gen = slow_flow_generic()
    D["generic.Nd"], D["generic.thd"] = gen["Nd"], gen["thd"]
    D["generic.fold"], D["generic.smr_A_squared"] = gen["fold"], gen["smr_A_squared"]
    D["generic.fixed_points"] = gen["fixed_points"]
    paper_vals = generic_values(co)
    D["generic.reproduces_paper"] = (
        sp.cancel(gen["Nd"].subs(paper_vals) - flow["Nd"]) == 0
        and sp.cancel(gen["thd"].subs(paper_vals) - flow["thd"]) == 0
    )
    uco = D["eq28.uniform.coefficients"]
    D["uniform.values"] = generic_values(uco)
    D["uniform.sim"] = sp.expand(sim_lhs(uco) - C2)
    D["uniform.fold"] = sp.factor(gen["fold"].subs(D["uniform.values"]))
    D["uniform.fold_discriminant"] = sp.factor(sp.discriminant(sp.numer(sp.together(D["uniform.fold"])), S.Z))
