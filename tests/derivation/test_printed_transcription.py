r"""The two transcriptions of the printed equations against the paper and against each other.

sloshrom.derivation.printed_latex holds every row of ERRATA.md as the paper prints it (its LaTeX, copied);
sloshrom.derivation.printed holds the same equations as sympy, the form the checks use. Here:

* (a) every copied piece occurs in the paper's text (whitespace-insensitive), when the text is at hand
  (``../shared/paper/`` beside the checkout; a user's clone has none, and the test is skipped);
* (b) every piece, read by ``printed_latex.parse`` (a reader for the subset of LaTeX the paper's equations
  use; antlr4, which sympy's ``parse_latex`` needs, is not a dependency), is identical to the sympy
  transcription (the difference simplifies to zero), statement by statement, as :data:`CASES` pairs them.

A change of either transcription fails (b) (``test_a_changed_transcription_fails``); a changed copy fails
(a). Rows whose printed form is a sentence in words, or that printed.py does not transcribe, are listed in
:data:`EXEMPT` with the reason.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest
import sympy as sp

from sloshrom.derivation import printed as PR
from sloshrom.derivation import printed_latex as PL
from sloshrom.derivation import symbols as S
from sloshrom.derivation.equations import (
    Abar,
    M,
    Om,
    X,
    Xd,
    Xdd,
    c,
    k1,
    k2,
    kbar,
    m,
    u,
    ud,
    udd,
    v,
    vd,
    vdd,
    w,
    w1,
    w2,
    wd,
    wdd,
)
from sloshrom.derivation.multiple_scales import T0, T1
from sloshrom.derivation.printed_latex import PM, Fn, Operator, parse
from sloshrom.derivation.printed_vs_derived import QUOTED_NAMES, RECORDS
from sloshrom.derivation.slow_invariant_manifold import C2, ETH
from sloshrom.derivation.stability import C_SYMBOLS

ROOT = Path(__file__).resolve().parents[2]
#: the paper's text, beside the checkout (absent in a user's clone)
PAPER = ROOT.parent / "shared" / "paper" / "farid_gendelman_moderate_sloshing.txt"

#: rows whose printed form is not compared with a sympy transcription, and why
EXEMPT = {
    "text after (16)": "a statement in words (the sign of the discriminant of (14) against the number of "
    "solutions); printed.py transcribes it as two signs, judged by counting real roots",
    "text after (20)": "regions in σ stated in words with inline inequalities; printed.py transcribes them as "
    "sympy sets, judged by solving the corrected (19)",
    "(21)": "a definition (the perturbations δ₁, δ₂); printed.py has no sympy form of it (its check is 'definition')",
    "(27)": "a definition (the time scales); printed.py has no sympy form of it (its check is 'definition')",
}

#: parts of a copied display that printed.py does not transcribe: held against what the copy must read (as the
#: names on the left of every ``name = value``), not against printed.py
NOT_TRANSCRIBED = {
    "(13)": "second row, φ₂₀ = N₀e^{iθ₀} (the polar form, a definition)",
    "(28)": "the row labels O(1), O(ε)",
    "(37)": "f₁/g, f₂/g (names only); g(N) is compared with printed.py as the denominator of (36)",
    "text after (32)": "N₁,₂ = √Z₁,₂ (a definition); the sentence on k > 0 is words",
    "text below (23)": "⇒ Δ₃ = 0 (the Hurwitz determinant, judged by (24a))",
}

P = {key: p.forms for key, p in PR.PRINTED.items()}

#: the model's symbols of (1)–(8) under their LaTeX names
EQ_NAMES = {
    "M": M,
    "m": m,
    "c": c,
    "k_{1}": k1,
    "k_{2}": k2,
    r"\bar{k}": kbar,
    r"\bar{A}": Abar,
    r"\omega_{1}": w1,
    r"\omega_{2}": w2,
    r"\Omega": Om,
    "u": u,
    "v": v,
    r"\dot{u}": ud,
    r"\dot{v}": vd,
    r"\ddot{u}": udd,
    r"\ddot{v}": vdd,
    "X": X,
    "w": w,
    r"\dot{X}": Xd,
    r"\ddot{X}": Xdd,
    r"\dot{w}": wd,
    r"\ddot{w}": wdd,
}
GAMMA = {rf"\gamma_{{{i + 1}}}": g for i, g in enumerate(P["(23)"]["gamma"])}
CIJ = {f"c_{{{n[1:]}}}": s for n, s in C_SYMBOLS.items()}
_C = sp.Symbol("C")  # C(T₁) of (29)–(31), as printed.py names it
CONSTANT_C = Fn(lambda t: _C if str(t) == "T_1" else sp.Function("C")(t))


def modulus(*pairs):
    """|x| = √(x x̄) for complex amplitudes given as (x, x̄) pairs (real symbols: |k| = √(k²) = Abs(k))."""
    swap = {a: b for x, xc in pairs for a, b in ((x, xc), (xc, x))}
    return lambda z: sp.sqrt(z * sp.sympify(z).xreplace(swap))


PHI = modulus((S.phi1, S.phi1c), (S.phi2, S.phi2c))


def in_E(expr):
    """e^{niτ} → Eⁿ (printed.py writes (9)–(10) as Laurent polynomials in E = e^{iτ})."""
    return sp.sympify(expr).replace(sp.exp, lambda a: S.E ** sp.simplify(a / (sp.I * S.tau)))


def signs(expr):
    """The two values of an expression with ± (PM): (+, −)."""
    return (expr.subs(PM, 1), expr.subs(PM, -1))


def statements(eq, piece=None, names=None, absolute=None, join=False):
    """The statements of the copied LaTeX of row ``eq``: of each of its pieces (``join``: of the pieces read as
    one display, as γ₂ continued on a second line), of one of them, or of the inline formulas of a sentence."""
    e = PL.PRINTED_LATEX[eq]
    pieces = e.pieces if piece is None else (e.pieces[piece],)
    texts = [f for p in pieces for f in PL.inline_math(p)] if e.words else [" ".join(pieces)] if join else pieces
    return [s for t in texts for s in parse(t, names, absolute)]


def lhs_names(rows) -> tuple:
    """The names on the left of ``name = value`` statements, as sympy prints them."""
    return tuple(str(r.lhs) for r in rows)


def _solve(expr, x):
    """The root x of ``expr``, linear in x."""
    slope = sp.diff(expr, x)
    assert not slope.has(x)
    return -expr.subs(x, 0) / slope


# ----------------------------------------------------------------------------- the pairs, row by row
def _energy_names():
    """(1)–(2) read literally: u(t), v(t) functions, u_tt = d²u/dt², v_v the unevaluated dv/dv (as printed.py)."""
    uf, vf = P["(1)"]["functions"]
    names = {**EQ_NAMES, "u_{tt}": sp.Derivative(uf, (S.t, 2)), "v_{v}": sp.Derivative(vf, vf, evaluate=False)}
    names.update(u=uf, v=vf)
    return names


def _eq1():
    T, V = statements("(1)", names=_energy_names())
    return [("T", T.rhs, P["(1)"]["T"]), ("V", V.rhs, P["(1)"]["V"]), ("names", lhs_names([T, V]), ("T", "V"))]


def _eq2():
    (L,) = statements("(2)", names=_energy_names())
    T, V = sp.symbols("T V")
    return [("L", L.rhs, P["(2)"]["L"]), ("L = T - V", L.sides[:2], (sp.Symbol("L"), T - V))]


def _eq3():
    (D,) = statements("(3)", names={**EQ_NAMES, "v_{t}": vd, "u_{t}": ud})
    return [("D", D.rhs, P["(3)"]["D"]), ("name", str(D.lhs), "D")]


def _eq4():
    a, b = statements("(4)", names={**EQ_NAMES, "u_{tt}": udd, "v_{tt}": vdd})
    return [("u", a.residual(), P["(4)"]["u"]), ("v", b.residual(), P["(4)"]["v"])]


def _eq5():
    a, b = statements("(5)", names=EQ_NAMES)
    return [("u", a.residual(), P["(5)"]["u"]), ("v", b.residual(), P["(5)"]["v"])]


def _eq6():
    rows = statements("(6)", names=EQ_NAMES)
    return [(name, r.residual(), form) for r, (name, form) in zip(rows, P["(6)"].items(), strict=True)]


def _eq7():
    names = {**EQ_NAMES, **{n: Fn(lambda _t, s=EQ_NAMES[n]: s) for n in ("X", "w", "u", "v")}}
    a, b = statements("(7)", names=names)
    return [("X", a.residual(), P["(7)"]["X"]), ("w", b.residual(), P["(7)"]["w"])]


def _eq8():
    (eta,) = statements("(8)", piece=1)
    a, b = statements("(8)", piece=0, names={**EQ_NAMES, "t": S.tau, r"\eta": eta.rhs})
    return [
        ("eta", eta.rhs, P["(8)"]["eta_value"]),
        ("name", str(eta.lhs), "eta"),
        ("X", a.residual(), P["(8)"]["X"]),
        ("w", b.residual(), P["(8)"]["w"]),
    ]


def _eq9():
    a, b = statements("(9)", names={**EQ_NAMES, "t": S.tau})
    return [
        ("X", a.lhs, P["(9)"]["X"]),
        ("w", b.lhs, P["(9)"]["w"]),
        ("right sides (= phi1 E, phi2 E)", (in_E(a.rhs), in_E(b.rhs)), (S.phi1 * S.E, S.phi2 * S.E)),
    ]


def _eq10():
    d1, d2 = sp.symbols("d_1 d_2")
    names = {"t": S.tau, r"\eta": P["(8)"]["eta_value"], r"\dot{\varphi}_{1}": d1, r"\dot{\varphi}_{2}": d2}
    a, b, cont = statements("(10)", names=names)
    # the third row continues the second (the printed layout repeats the right-hand side)
    return [
        ("phi1'", in_E(_solve(a.residual(), d1)), P["(10)"]["phi1_value"]),
        ("phi2'", in_E(_solve(b.lhs + cont.lhs - b.rhs, d2)), P["(10)"]["phi2_value"]),
        ("the third row repeats the right side", cont.rhs, b.rhs),
    ]


def _eq11():
    d1, d2 = sp.symbols("d_1 d_2")
    names = {r"\eta": P["(8)"]["eta_value"], r"\varphi_{1}'": d1, r"\varphi_{2}'": d2}
    a, b = statements("(11)", names=names, absolute=PHI)
    return [
        ("phi1'", _solve(a.residual(), d1), P["(11)"]["phi1_value"]),
        ("phi2'", _solve(b.residual(), d2), P["(11)"]["phi2_value"]),
    ]


def _app_b():
    rows = statements("App. B")
    return [(name, r.rhs, form) for r, (name, form) in zip(rows, P["App. B"].items(), strict=True)] + [
        ("names", lhs_names(rows), ("c_11", "c_12", "c_21", "c_22", "c_23", "c_24"))
    ]


def _eq12():
    names = {
        r"\eta": P["(8)"]["eta_value"],
        r"\varphi_{10}": S.phi1,
        r"\varphi_{20}": S.phi2,
        r"\bar{\varphi}_{20}": S.phi2c,
    }
    a, b = statements("(12)", names=names, absolute=PHI)
    return [("first", a.residual(), P["(12)"]["phi1"]), ("second", b.residual(), P["(12)"]["phi2"])]


def _eq13():
    names = {"N_{0}": sp.sqrt(S.Z), **{f"a_{{{i + 1}}}": a for i, a in enumerate(P["(13)"]["a"])}}
    amplitude, polar = statements("(13)", names=names)
    phi20, theta0 = sp.symbols("varphi_20 theta_0")  # not in printed.py: the copy must read so
    return [
        ("amplitude (Z = N0^2)", amplitude.residual(), P["(13)"]["amplitude"]),
        ("polar form, as read", polar.sides, (phi20, sp.sqrt(S.Z) * sp.exp(sp.I * theta0))),
    ]


def _app_a():
    rows = statements("App. A")
    return [(name, r.rhs, form) for r, (name, form) in zip(rows, P["App. A"].items(), strict=True)] + [
        ("names", lhs_names(rows), ("alpha_1", "alpha_2", "alpha_3", "alpha_4"))
    ]


def _alpha_names():
    return {"Z_{0}": S.Z, **{rf"\alpha_{{{i + 1}}}": a for i, a in enumerate(P["(14)"]["alpha"])}}


def _eq14():
    (r,) = statements("(14)", names=_alpha_names())
    return [("cubic", r.residual(), P["(14)"]["cubic"])]


def _eq15():
    (r,) = statements("(15)", names=_alpha_names())
    return [("derivative", r.residual(), P["(15)"]["derivative"])]


def _eq16():
    (r,) = statements("(16)", names=_alpha_names())
    return [("condition", r.residual(), P["(16)"]["condition"])]


def _eq17():
    (r,) = statements("(17)")
    return [("lambda_SN,cr", r.rhs, P["(17)"]["value"]), ("name", str(r.lhs), "lambda_SN,cr")]


def _eq18():
    (r,) = statements("(18)")
    return [("A_SN,cr", r.rhs, P["(18)"]["value"]), ("name", str(r.lhs), "A_SN,cr")]


def _eq19():
    (r,) = statements("(19)", names={r"\bar{\beta}": P["(19)"]["beta_bar"]})
    return [("polynomial (< 0)", r.residual(), P["(19)"]["polynomial"]), ("relation", r.ops, ("<",))]


def _eq20():
    names = {r"\bar{\beta}": PR.bb, "sgn": Fn(lambda _k: P["(20)"]["sgn_k"])}
    roots, s1, s2 = statements("(20)", names=names)
    return [
        ("roots", signs(roots.rhs), P["(20)"]["roots"]),
        ("named", (s1.rhs, s2.rhs), P["(20)"]["named"]),
        ("names", lhs_names([roots, s1, s2]), ("sigma_1,2", "sigma_1", "sigma_2")),
    ]


def _eq22():
    names = {**CIJ, r"\varphi_{20}": S.phi2, r"\bar{\varphi}_{20}": S.phi2c}
    (r,) = statements("(22)", names=names, absolute=PHI)
    deltas = [parse(d)[0].lhs for d in (r"\delta_1", r"\bar{\delta}_1", r"\delta_2", r"\bar{\delta}_2")]
    primes = sp.Matrix([sp.Symbol(f"{d.name}'") for d in deltas])
    return [("matrix", sp.Matrix(r.rhs).jacobian(deltas), P["(22)"]["matrix"]), ("left side", r.lhs, primes)]


def _eq23():
    (r,) = statements("(23)", names=GAMMA)
    return [("polynomial", r.rhs, P["(23)"]["polynomial"]), ("name", str(r.lhs), "P*mu")]


def _app_c(i):
    def case():
        (r,) = statements(f"App. C γ{'₁₂₃₄'[i - 1]}", join=True)
        return [(f"gamma{i}", r.rhs, P["App. C"][f"gamma{i}"]), ("name", str(r.lhs), f"gamma_{i}")]

    return case


def _text_below_23():
    omega, condition, delta3 = statements("text below (23)", names=GAMMA)
    tb = P["text below (23)"]
    return [
        ("Omega_H^2", omega.rhs, tb["Omega_squared_value"]),
        ("name", omega.lhs, sp.Symbol("Omega_H") ** 2),
        ("condition", condition.residual(), tb["condition"]),
        ("Delta_3 = 0, as read", delta3.residual(), sp.Symbol("Delta_3")),
    ]


def _eq24a():
    (r,) = statements("(24a)", names=GAMMA)
    return [("condition", r.residual(), P["(24)"]["condition"])]


def _eq24b():
    (r,) = statements("(24b)")
    return [
        ("Omega_H (the + sign, as printed.py)", r.rhs.subs(PM, 1), P["(24)"]["Omega_value"]),
        ("both signs", r.rhs.subs(PM, -1), -P["(24)"]["Omega_value"]),
        ("name", str(r.lhs), "Omega_H"),
    ]


def _eq25():
    # β̄ = εβ (defined after (19)); printed.py writes εβ
    (r,) = statements("(25)", names={r"\bar{\beta}": S.eps * S.beta})
    return [("lambda_H,cr", r.rhs, P["(25)"]["value"]), ("name", str(r.lhs), "lambda_H,cr")]


def _eq26():
    f, fc = P["(26)"]["functions"]
    cbar = {rf"\bar{{c}}_{{{i}}}": P["(26)"]["cbar"][f"cb{i}"] for i in range(1, 6)}
    (r,) = statements("(26)", names={"t": S.tau, r"\varphi_{2}": f, **cbar}, absolute=modulus((f, fc)))
    return [("equation", r.residual(), P["(26)"]["equation"])]


def _app_d():
    rows = statements("App. D", names=CIJ)
    return [(name, r.rhs, form) for r, (name, form) in zip(rows, P["App. D"].items(), strict=True)] + [
        ("names", lhs_names(rows), tuple(rf"\bar{{c}}_{i}" for i in range(1, 6)))
    ]


DIFF = {"D_{0}": Operator(lambda g: sp.diff(g, T0)), "D_{1}": Operator(lambda g: sp.diff(g, T1))}


def _eq28():
    F, Fc = P["(28)"]["functions"]
    o1, O1, oeps, first, rest = statements("(28)", names={r"\varphi_{2}": F, **DIFF}, absolute=modulus((F, Fc)))
    labels = tuple(parse(t)[0].lhs for t in (r"\mathbf{O}(\mathbf{1})", r"\mathbf{O}(\varepsilon)"))
    # the O(ε) equation spans two rows
    return [
        ("O(1)", O1.residual(), P["(28)"]["O1"]),
        ("O(eps)", first.lhs + rest.residual(), P["(28)"]["Oeps"]),
        ("labels", (o1.lhs, oeps.lhs), labels),
    ]


def _eq29():
    F, Fc = P["(28)"]["functions"]
    (r,) = statements("(29)", names={r"\varphi_{2}": F, "C": CONSTANT_C, **DIFF}, absolute=modulus((F, Fc)))
    return [("equation", r.residual(), P["(29)"]["equation"])]


def _eq30():
    Ph, Phc = P["(30)"]["Phi"]
    (r,) = statements("(30)", names={r"\Phi": Ph, "C": CONSTANT_C}, absolute=modulus((Ph, Phc)))
    return [("C", r.lhs, P["(30)"]["C_value"]), ("right side", r.rhs, _C)]


def _eq31():
    (r,) = statements("(31)", names={"C": CONSTANT_C}, absolute=lambda z: sp.sqrt(C2) if z == _C else sp.Abs(z))
    return [("SIM", r.residual(), P["(31)"]["sim"])]


def _eq32():
    extremum, roots = statements("(32)")
    return [
        ("extremum", extremum.residual(), P["(32)"]["extremum"]),
        ("roots", signs(roots.rhs), P["(32)"]["roots"]),
        ("name", str(roots.lhs), "Z_1,2"),
    ]


def _text_after_32():
    boundary, n12 = statements("text after (32)")
    return [
        ("lambda", boundary.rhs, P["text after (32)"]["lambda_value"]),
        ("name", boundary.lhs, S.lam),
        ("N_1,2, as read", n12.sides, (sp.Symbol("N_1,2"), sp.sqrt(sp.Symbol("Z_1,2")))),
    ]


def _eq33():
    Pf, Pfc = P["(33)"]["functions"]
    (r,) = statements("(33)", names={r"\Phi": Pf, **DIFF}, absolute=modulus((Pf, Pfc)))
    return [("equation", r.residual(), P["(33)"]["equation"])]


def _eq34():
    d, dc, x, xc = P["(34)"]["symbols"]
    G = sp.Symbol("G")
    names = {r"\Phi": x, r"\bar{\Phi}": xc, "D_{1}": Operator(lambda g: {x: d, xc: dc}[g]), "G": Fn(lambda *_: G)}
    (r,) = statements("(34)", names=names, absolute=modulus((x, xc)))
    return [("left side", r.lhs, P["(34)"]["lhs"]), ("right side", r.rhs, G)]


def _eq35():
    d, dc, x, xc = P["(35)"]["symbols"]
    G, Gc = P["(35)"]["G_symbols"]
    hs = statements("(35)", piece=1, names={r"\Phi": x}, absolute=modulus((x, xc)))
    names = {str(h.lhs).replace("_", "_{") + "}": h.rhs for h in hs}  # h_1 → key h_{1}
    names.update({r"\Phi": x, r"\bar{\Phi}": xc, "G": G, r"\bar{G}": Gc, "D_{1}": Operator(lambda g: {x: d}[g])})
    (r,) = statements("(35)", piece=0, names=names, absolute=modulus((x, xc)))
    return [
        ("D1 Phi", r.rhs, P["(35)"]["D1Phi_value"]),
        ("left side", r.lhs, d),
        ("names", lhs_names(hs), ("h_1", "h_2", "h_3")),
    ]


def _eq35_g():
    _d, _dc, x, xc = P["(35)"]["symbols"]
    names = {r"\Phi": x, r"\bar{\Phi}": xc, "G": Fn(lambda *_: sp.Symbol("G"))}
    (r,) = statements("(35) G", names=names, absolute=modulus((x, xc)))
    return [("G", r.rhs, P["(35)"]["G_value"]), ("name", str(r.lhs), "G")]


def _polar(expr):
    """cos θ, sin θ → in e^{iθ} (printed.py writes (36) so)."""
    th = S.theta
    return expr.subs({sp.cos(th): (ETH + 1 / ETH) / 2, sp.sin(th): (ETH - 1 / ETH) / (2 * sp.I)})


def _eq36():
    dN, dth = statements("(36)")
    return [
        ("dN/dT1", _polar(dN.rhs), P["(36)"]["N_value"]),
        ("dtheta/dT1", _polar(dth.rhs), P["(36)"]["theta_value"]),
        ("names", lhs_names([dN, dth]), ("dN/dT_1", r"d\theta/dT_1")),
    ]


def _g_of_36():
    (g,) = statements("(37)", piece=1)
    return g.lhs


def _eq37():
    f1, f2, g = sp.symbols("f_1 f_2 g")
    names = {"f_{1}": Fn(lambda *_: f1), "f_{2}": Fn(lambda *_: f2), "g": Fn(lambda *_: g)}
    rows = statements("(37)", piece=0, names=names)
    return [
        ("g (the denominator of (36))", _g_of_36(), P["(37)"]["g_value"]),
        ("f/g, as read", tuple(r.rhs for r in rows), (f1 / g, f2 / g)),
        ("names", lhs_names(rows), ("dN/dT_1", r"d\theta/dT_1")),
    ]


def _app_e_xi():
    rows = statements("App. E ξ, ρ₁")
    xi, rho = P["App. E"]["xi"], P["App. E"]["rho"]
    return [(str(r.lhs), r.rhs, form) for r, form in zip(rows, [*xi, rho[0]], strict=True)] + [
        ("names", lhs_names(rows), ("xi_11", "xi_12", "xi_21", "xi_22", "rho_1"))
    ]


def _app_e_rho2():
    (r,) = statements("App. E ρ₂")
    return [("rho2", r.rhs, P["App. E"]["rho"][1]), ("name", str(r.lhs), "rho_2")]


def _text_after_38():
    g = _g_of_36()
    names = {r"\det": Fn(lambda *_: sp.Symbol("det")), "g": Fn(lambda _N: g)}
    (r,) = statements("text after (38)", names=names)
    x11, x12, x21, x22 = sp.symbols("xi_11 xi_12 xi_21 xi_22")
    return [
        ("det", r.sides[2], P["text after (38)"]["det_value"]),
        ("det xi, as read", r.sides[:2], (sp.Symbol("det"), x11 * x22 - x12 * x21)),
        ("relations", (r.ops, r.rhs), (("=", "=", "!="), 0)),
    ]


def _eq39():
    alphas = {rf"\alpha_{{{i + 1}}}": a.rhs for i, a in enumerate(statements("App. A"))}
    (r,) = statements("(39)", names={"N_{0}": S.N, **alphas})
    return [("polynomial", r.residual(), P["(39)"]["polynomial"])]


def _eq40():
    g, r = statements("(40)", names={"N_{0}": S.N, "g": Fn(lambda _N: sp.Symbol("g"))})
    return [("g", r.residual(), P["(40)"]["g"]), ("g(N) = 0", g.residual(), sp.Symbol("g"))]


def _eq41():
    (r,) = statements("(41)", names={"N_{0}": S.N})
    return [("roots", signs(r.rhs), P["(41)"]["roots"]), ("name", r.lhs, S.N)]


def _eq42():
    a, b = statements("(42)", names={"N_{0}": S.N, r"\theta_{0}": S.theta})
    return [("row1", a.residual(), P["(42)"]["row1"]), ("row2", b.residual(), P["(42)"]["row2"])]


def _eq43():
    p43 = P["(43)"]
    a, b = statements("(43)", names={"N_{0}": S.N, r"\theta_{0}": S.theta, r"\gamma_{0}": p43["gamma0"]})
    return [
        ("cos", (a.lhs, a.rhs), (sp.cos(p43["angle"]), p43["cos_value"])),
        ("sin gamma0", (b.lhs, b.rhs), (sp.sin(p43["gamma0"]), p43["sin_gamma0_value"])),
    ]


def _in_q(expr, q):
    """√(1 − 3λ²) → q, as printed.py writes (44)–(45)."""
    return sp.sympify(expr).subs(sp.sqrt(1 - 3 * S.lam**2), q)


def _eq44():
    (r,) = statements("(44)")
    return [
        ("values", tuple(_in_q(x, P["(44)"]["q"]) for x in signs(r.rhs)), P["(44)"]["values"]),
        ("name", str(r.lhs), "A_SMR1,2"),
    ]


def _eq45():
    (r,) = statements("(45)")
    return [("value", _in_q(r.rhs, P["(45)"]["q"]), P["(45)"]["value"]), ("name", str(r.lhs), "A_crit,SMR")]


def _quoted(key):
    where, _set, value = PR.QUOTED[key]

    def case():
        (r,) = statements(f"{where}: {QUOTED_NAMES[key]}")
        return [(key, r.rhs, value), ("name", str(r.lhs), key.replace("_cr_", "_cr,"))]

    return case


#: row → the pairs (what, from the copied LaTeX, from printed.py) it compares
CASES = {
    "(1)": _eq1,
    "(2)": _eq2,
    "(3)": _eq3,
    "(4)": _eq4,
    "(5)": _eq5,
    "(6)": _eq6,
    "(7)": _eq7,
    "(8)": _eq8,
    "(9)": _eq9,
    "(10)": _eq10,
    "(11)": _eq11,
    "App. B": _app_b,
    "(12)": _eq12,
    "(13)": _eq13,
    "App. A": _app_a,
    "(14)": _eq14,
    "(15)": _eq15,
    "(16)": _eq16,
    "(17)": _eq17,
    "(18)": _eq18,
    "(19)": _eq19,
    "(20)": _eq20,
    "(22)": _eq22,
    "(23)": _eq23,
    **{f"App. C γ{s}": _app_c(i) for i, s in zip((1, 2, 3, 4), "₁₂₃₄")},
    "text below (23)": _text_below_23,
    "(24a)": _eq24a,
    "(24b)": _eq24b,
    "(25)": _eq25,
    "(26)": _eq26,
    "App. D": _app_d,
    "(28)": _eq28,
    "(29)": _eq29,
    "(30)": _eq30,
    "(31)": _eq31,
    "(32)": _eq32,
    "text after (32)": _text_after_32,
    "(33)": _eq33,
    "(34)": _eq34,
    "(35)": _eq35,
    "(35) G": _eq35_g,
    "(36)": _eq36,
    "(37)": _eq37,
    "App. E ξ, ρ₁": _app_e_xi,
    "App. E ρ₂": _app_e_rho2,
    "text after (38)": _text_after_38,
    "(39)": _eq39,
    "(40)": _eq40,
    "(41)": _eq41,
    "(42)": _eq42,
    "(43)": _eq43,
    "(44)": _eq44,
    "(45)": _eq45,
    **{f"{PR.QUOTED[key][0]}: {QUOTED_NAMES[key]}": _quoted(key) for key in PR.QUOTED},
}


def identical(a, b) -> bool:
    """a and b are the same expression (or tuple, matrix): their difference simplifies to zero exactly."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        return isinstance(a, tuple) and isinstance(b, tuple) and len(a) == len(b) and all(map(identical, a, b))
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
        a, b = sp.Matrix(a), sp.Matrix(b)
        return a.shape == b.shape and all(map(identical, a, b))
    d = sp.sympify(a) - sp.sympify(b)
    if _probe(d) > 1e-12:  # a quick proof of a difference; no proof of identity
        return False
    d = sp.cancel(sp.expand(d))
    if d == 0:
        return True
    # a rational function of its symbols, functions and derivatives (cancel is canonical), or a radical, |x|, exp
    rational = not d.atoms(sp.Abs, sp.exp, sp.cos, sp.sin) and all(p.exp.is_Integer for p in d.atoms(sp.Pow))
    return False if rational else sp.simplify(d) == 0


def _probe(d) -> float:
    """|d| at one rational point of its symbols (0 where it has functions or derivatives: not probed)."""
    from sympy.core.function import AppliedUndef

    if d.atoms(AppliedUndef, sp.Derivative):
        return 0.0
    point = {x: sp.Rational(3 + 2 * i, 7 + i) for i, x in enumerate(sorted(d.free_symbols, key=str))}
    return abs(complex(sp.N(d.xreplace(point), 30)))


def mismatches(eq) -> list[str]:
    """What of row ``eq`` differs between the two transcriptions (empty: they are identical)."""
    return [f"{eq}, {what}: LaTeX {a} vs printed.py {b}" for what, a, b in CASES[eq]() if not identical(a, b)]


# ----------------------------------------------------------------------------- the tests
def _rows():
    """The rows of the ERRATA.md table, as the registry declares them (the quoted numbers last)."""
    static = [eq for entry in RECORDS if entry.eqs is not None for eq in entry.eqs]
    return static + [f"{where}: {QUOTED_NAMES[key]}" for key, (where, _s, _v) in PR.QUOTED.items()]


def test_every_row_has_its_printed_latex_and_is_compared_or_exempt():
    assert list(PL.PRINTED_LATEX) == _rows()
    assert set(CASES) | set(EXEMPT) == set(PL.PRINTED_LATEX) and not set(CASES) & set(EXEMPT)
    assert set(NOT_TRANSCRIBED) <= set(CASES)
    # the rows in words are exactly those whose copy is a sentence
    assert {eq for eq, e in PL.PRINTED_LATEX.items() if e.words} == {
        "text after (16)",
        "text after (20)",
        "text below (23)",
        "text after (32)",
    }


def _squeeze(text: str) -> str:
    return re.sub(r"\s+", "", text)


@pytest.mark.skipif(
    not PAPER.exists(), reason=f"the paper's text is not at hand ({PAPER}; a clone has no ../shared/paper/)"
)
@pytest.mark.parametrize("eq", list(PL.PRINTED_LATEX))
def test_the_copied_latex_occurs_in_the_paper(eq):
    paper = _squeeze(PAPER.read_text(encoding="utf-8"))
    for piece in PL.PRINTED_LATEX[eq].pieces:
        assert _squeeze(piece) in paper, f"{eq}: not in the paper: {piece}"


@pytest.mark.parametrize("eq", list(CASES))
def test_the_copied_latex_is_the_sympy_transcription(eq):
    assert mismatches(eq) == []


def test_a_changed_transcription_fails(monkeypatch):
    """Either transcription changed by one character, or one term, is found: the LaTeX of (16) with
    9α₃α₄ → 8α₃α₄, and the sympy form of (18) with the absolute value it lacks added."""
    e16 = PL.PRINTED_LATEX["(16)"]
    assert mismatches("(16)") == [] and mismatches("(18)") == []
    changed = dataclasses.replace(
        e16, pieces=(e16.pieces[0].replace(r"9\alpha_3 \alpha_4)^2", r"8\alpha_3 \alpha_4)^2"),)
    )
    monkeypatch.setitem(PL.PRINTED_LATEX, "(16)", changed)
    assert len(mismatches("(16)")) == 1
    p18 = PR.PRINTED["(18)"]
    value = p18.forms["value"]
    base = S.sigma - S.eps * S.beta * (S.sigma - 1)
    fixed = value.subs(base ** sp.Rational(3, 2), sp.Abs(base) ** sp.Rational(3, 2))
    assert fixed != value
    monkeypatch.setitem(P, "(18)", {**p18.forms, "value": fixed})
    assert len(mismatches("(18)")) == 1


# ----------------------------------------------------------------------------- the reader itself
def test_the_reader_reads_the_subset():
    a, b = sp.symbols("a b")
    k, lam = S.k, S.lam
    (r,) = parse(r"\frac{1}{2}Mu_{tt}^2 + k_1u", {"M": a, "u_{tt}": b})
    assert r.lhs == a * b**2 / 2 + sp.Symbol("k_1") * sp.Symbol("u")
    (r,) = parse(r"\gamma_2\gamma_3 / \gamma_1 = 1/\sqrt{3}")
    g1, g2, g3 = sp.symbols("gamma_1:4")
    assert r.lhs == g2 * g3 / g1 and r.rhs == 1 / sp.sqrt(3) and r.ops == ("=",)
    (r,) = parse(r"\left| \frac{\sigma}{1-\sigma} + \varepsilon\beta \right| (x)^{3/2}")
    assert r.lhs == sp.Abs(S.sigma / (1 - S.sigma) + S.eps * S.beta) * sp.Symbol("x") ** sp.Rational(3, 2)
    (r,) = parse(r"2 \pm \sqrt{1-3\lambda^2} \mp 3ki")
    assert r.lhs == 2 + PM * sp.sqrt(1 - 3 * lam**2) - PM * 3 * k * sp.I
    (r,) = parse(r"e^{-2it} \cos\theta N^2")
    assert r.lhs == sp.exp(-2 * sp.I * S.t) * sp.cos(S.theta) * S.N**2
    f = sp.Function("f")(S.t)
    (r,) = parse(
        r"\frac{d^2}{dt^2} \varphi_2 + 2D_0 \left[ \varphi_2 \right]",
        {r"\varphi_{2}": f, "D_{0}": Operator(lambda g: 3 * g)},
    )
    assert r.lhs == sp.diff(f, S.t, 2) + 6 * f
    rows = parse(r"\begin{aligned} x &= 1, y = 2 \\ z &< 0 \quad \text{or} \quad \bar{\varphi}_{20}' = 0 \end{aligned}")
    assert [s.ops for s in rows] == [("=",)] * 2 + [("<",), ("=",)]
    assert rows[3].lhs == sp.Symbol(r"\bar{\varphi}_20'")
    (r,) = parse(r"\begin{pmatrix} 1 & a \\ 0 & 1 \end{pmatrix} \begin{pmatrix} x \\ y \end{pmatrix}")
    assert r.lhs == sp.Matrix([sp.Symbol("x") + sp.Symbol("a") * sp.Symbol("y"), sp.Symbol("y")])
    (r,) = parse(r"G(\Phi, \bar{\Phi}) = 0.577", {"G": Fn(lambda p, q: p * q)})
    assert r.lhs == sp.Symbol("Phi") * sp.Symbol(r"\bar{\Phi}") and r.rhs == sp.Rational(577, 1000)


@pytest.mark.parametrize(
    "bad",
    [r"\int_0^1 x", r"\frac{1}{2", r"x^{2", r"(a + b", r"D_0 + 1", r"a^23"],
)
def test_the_reader_refuses_what_it_does_not_read(bad):
    names = {"D_{0}": Operator(lambda g: g)}
    with pytest.raises(PL.LatexError):
        parse(bad, names)
