"""Equations of motion, sections 2.2: from the energies (1)–(3) to (4), (5) and (8).

Derived here, never transcribed:

* (4) by Lagrange's equations with Rayleigh dissipation, from the kinetic energy
  T = ½Mu̇² + ½mv̇² (the printed (1) has u_tt and v_v, see :mod:`.printed`);
* (5) from (4) by τ = Ωt and the parameters (6), with m = εM;
* (8) from (5) by the change of variables (7).

Equations are stored as residuals ``lhs − rhs`` (``= 0``) in plain symbols for
the coordinates and their derivatives, so that they can be compared term by
term with the printed forms.
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S

__all__ = ["DIM", "derive", "lagrange_equations"]

#: dimensional quantities of (1)–(4)
M, m, k1, k2, kbar, c, Abar, Om, w1, w2 = sp.symbols(
    "M m k_1 k_2 \\bar{k} c \\bar{A} Omega_f omega_1 omega_2", positive=True
)
#: coordinates of (4)/(5): u, v and their first and second derivatives
u, v, ud, vd, udd, vdd = sp.symbols("u v \\dot{u} \\dot{v} \\ddot{u} \\ddot{v}", real=True)
#: coordinates of (7)/(8)
X, w, Xd, wd, Xdd, wdd = sp.symbols("X w \\dot{X} \\dot{w} \\ddot{X} \\ddot{w}", real=True)

DIM = dict(M=M, m=m, k1=k1, k2=k2, kbar=kbar, c=c, Abar=Abar, Omega=Om, omega1=w1, omega2=w2)


def lagrange_equations(T, V, D, Q, q, t):
    """d/dt ∂L/∂q̇ − ∂L/∂q + ∂D/∂q̇ − Q = 0 for each coordinate function q(t) (L = T − V)."""
    L = T - V
    out = []
    for qi, Qi in zip(q, Q):
        qd = sp.diff(qi, t)
        out.append(sp.expand(sp.diff(sp.diff(L, qd), t) - sp.diff(L, qi) + sp.diff(D, qd) - Qi))
    return out


def _plain(expr, t, funcs, names):
    """Replace q(t), q'(t), q''(t) by plain symbols (second derivatives first)."""
    rep = {}
    for f, (q0, q1, q2) in zip(funcs, names):
        rep[sp.diff(f, t, 2)] = q2
    expr = expr.subs(rep)
    rep = {}
    for f, (q0, q1, q2) in zip(funcs, names):
        rep[sp.diff(f, t)] = q1
    expr = expr.subs(rep)
    return expr.subs({f: q0 for f, (q0, q1, q2) in zip(funcs, names)})


def derive(D: dict) -> None:
    """Add (1)–(8) to the derivation dictionary ``D``."""
    t = S.t
    uf, vf = sp.Function("u")(t), sp.Function("v")(t)
    T = sp.Rational(1, 2) * M * sp.diff(uf, t) ** 2 + sp.Rational(1, 2) * m * sp.diff(vf, t) ** 2
    V = (
        sp.Rational(1, 2) * k1 * uf**2
        + sp.Rational(1, 2) * k2 * (vf - uf) ** 2
        + sp.Rational(1, 4) * kbar * (vf - uf) ** 4
    )
    Dis = sp.Rational(1, 2) * c * (sp.diff(vf, t) - sp.diff(uf, t)) ** 2
    eqs = lagrange_equations(T, V, Dis, [Abar * sp.cos(Om * t), 0], [uf, vf], t)
    names = [(u, ud, udd), (v, vd, vdd)]
    D["eq1.T"] = _plain(T, t, [uf, vf], names)
    D["eq1.V"] = _plain(V, t, [uf, vf], names)
    D["eq3.D"] = _plain(Dis, t, [uf, vf], names)
    D["eq4"] = [sp.expand(_plain(e, t, [uf, vf], names)) for e in eqs]
    D["eq4.functions"] = (uf, vf)

    # (4) → (5): τ = Ωt, m = εM and the parameters (6) (lengths in units in which
    # (6) is dimensionless: k = k̄/(mΩ²), εA = Ā/(MΩ²))
    eps, sig, bet, kk, lam, AA = S.PARAMS
    Om_val = w1 / sp.sqrt(1 + eps * sig)
    six = {
        m: eps * M,
        k1: M * w1**2,
        k2: eps * M * eps * bet * w1**2 / (1 + eps * sig),  # k₂ = mω₂², εβ = (ω₂/ω₁)²(1+εσ)
        kbar: kk * eps * M * Om_val**2,
        c: lam * eps * M * Om_val,
        Abar: eps * AA * M * Om_val**2,
    }
    U1, V1, U2, V2 = ud, vd, udd, vdd  # the same symbols now mean d/dτ
    time = {ud: Om * U1, vd: Om * V1, udd: Om**2 * U2, vdd: Om**2 * V2}
    e4u, e4v = (e.xreplace(time).subs(sp.cos(Om * t), sp.cos(S.tau)) for e in D["eq4"])
    e4u = e4u.subs(six).subs(Om, Om_val)
    e4v = e4v.subs(six).subs(Om, Om_val)
    D["eq5"] = [sp.expand(sp.simplify(e4u / (M * Om_val**2))), sp.expand(sp.simplify(e4v / (eps * M * Om_val**2)))]
    D["eq6.substitution"] = six

    # (5) → (8) by (7): X = u + εv, w = u − v, solved for the accelerations
    sol5 = sp.solve(D["eq5"], [udd, vdd], dict=True)[0]
    inv = {
        u: (X + eps * w) / (1 + eps),
        v: (X - w) / (1 + eps),
        ud: (Xd + eps * wd) / (1 + eps),
        vd: (Xd - wd) / (1 + eps),
    }
    Xdd_val = sp.simplify((sol5[udd] + eps * sol5[vdd]).subs(inv))
    wdd_val = sp.simplify((sol5[udd] - sol5[vdd]).subs(inv))
    D["eq8.Xdd"] = sp.expand(Xdd_val)
    D["eq8.wdd"] = sp.expand(wdd_val)
    D["eq8"] = [sp.expand(Xdd - Xdd_val), sp.expand(wdd - wdd_val)]
    D["eq5.udd"], D["eq5.vdd"] = sp.expand(sol5[udd]), sp.expand(sol5[vdd])
