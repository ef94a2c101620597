"""What each difference between a printed and a derived form does to the numbers.

For every record of :mod:`.compare` that names an ``effect``, a function here evaluates
the printed and the derived form at the paper's parameter sets (passed in, from the
``errata`` section of config.yaml) and returns :class:`Effect` rows. Values come from the
sympy expressions evaluated in exact rational arithmetic at 30 digits (polynomial roots
with ``nroots``), and, where an independent numerical route exists, from the numeric
library (``sloshrom``) as a cross-check. Nothing is typed in.

The *untruncated* numbers measure the paper's leading-order truncation (28): the same SIM,
fold and folded-singularity construction with the coefficients of (26) not expanded in ε
(:mod:`.multiple_scales`, ``expansion="uniform"``; in the table: printed = the paper's order,
derived = untruncated).

:func:`figure_data` gives the curves of the comparison figure (notebook
``errata_comparison``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sympy as sp

from . import printed as PR
from . import symbols as S
from .cache import cached_derivation
from .printed_vs_derived import rational_subs

__all__ = ["Effect", "EFFECTS", "effects_for", "hopf_amplitudes", "sim_thresholds", "figure_data"]

eps, sig, bet, k, lam, A = S.PARAMS


@dataclass(frozen=True)
class Effect:
    """One number (or list of numbers), printed form against derived form, at a parameter set."""

    quantity: str
    where: str
    printed: object
    derived: object
    note: str = ""


def _num(expr, p, digits=30):
    v = complex(sp.N(sp.sympify(expr).xreplace(rational_subs(p)), digits))
    return v.real if abs(v.imag) <= 1e-25 * max(1.0, abs(v)) else v


def _pos_roots(poly_expr, var, p):
    """Real positive roots of a polynomial in ``var`` at ``p`` (sorted)."""
    e = sp.numer(sp.together(sp.expand(sp.sympify(poly_expr).xreplace(rational_subs(p)))))
    if not e.has(var):
        return []
    rts = sp.Poly(e, var).nroots(n=30, maxsteps=200)
    out = [float(sp.re(r)) for r in rts if abs(sp.im(r)) < 1e-20 and sp.re(r) > 0]
    return sorted(out)


def _fmt_list(xs, nd=4):
    if isinstance(xs, str):
        return xs
    if xs is None or len(xs) == 0:
        return "none"
    return ", ".join(f"{x:.{nd}f}" for x in xs)


# ------------------------------------------------------------------ the building blocks
def periodic_amplitudes(D, p, k_sign=1):
    """N₀ of the periodic solutions: positive roots of the derived (14) (with k → k_sign·k)."""
    return [math.sqrt(z) for z in _pos_roots(D["eq14"].subs(k, k_sign * k), S.Z, p)]


def hopf_amplitudes(D, p, gammas: dict):
    """(A, N₀) of the Hopf points from (24) with the given γ's: positive roots Z of the quadratic, A from (14)."""
    g1, g2, g3, g4 = (gammas[f"gamma{i}"] for i in (1, 2, 3, 4))
    cond = sp.expand((g3**2 - g1 * g2 * g3 + g4 * g1**2).subs(S.N, sp.sqrt(S.Z)))
    Zs = _pos_roots(cond, S.Z, p)
    # A² on the branch: the derived (14) is linear in A²
    A2 = sp.solve(D["eq14"], A**2)[0]
    pts = [(math.sqrt(_num(A2.subs(S.Z, z), p)), math.sqrt(z)) for z in Zs]
    return sorted(pts)


def hopf_merging_lambda(p, gammas: dict):
    """λ > 0 at which the two roots Z of (24) merge (discriminant zero), and the merged Z there."""
    g1, g2, g3, g4 = (gammas[f"gamma{i}"] for i in (1, 2, 3, 4))
    cond = sp.expand((g3**2 - g1 * g2 * g3 + g4 * g1**2).subs(S.N, sp.sqrt(S.Z)))
    sub = {s: v for s, v in rational_subs(p).items() if s is not lam}
    qd = sp.Poly(sp.numer(sp.together(cond.xreplace(sub))), S.Z)
    a, b, c = qd.all_coeffs()
    disc = sp.factor(b**2 - 4 * a * c)
    out = []
    for fac, _ in sp.factor_list(disc)[1]:
        if fac.has(lam):
            for r in sp.Poly(fac, lam).nroots(n=30):
                if abs(sp.im(r)) < 1e-20 and sp.re(r) > 0:
                    lv = sp.re(r)
                    out.append((float(lv), float(sp.N((-b / (2 * a)).subs(lam, lv)))))
    return sorted(out)


def _positive_root_lambdas(p, gammas: dict) -> str:
    """λ > 0 where the quadratic (24) in Z has two positive roots (sum > 0, product > 0, real), exactly."""
    g1, g2, g3, g4 = (gammas[f"gamma{i}"] for i in (1, 2, 3, 4))
    cond = sp.expand((g3**2 - g1 * g2 * g3 + g4 * g1**2).subs(S.N, sp.sqrt(S.Z)))
    sub = {s: v for s, v in rational_subs(p).items() if s is not lam}
    a, b, c = sp.Poly(sp.numer(sp.together(cond.xreplace(sub))), S.Z).all_coeffs()
    lp = sp.Symbol("lp", positive=True)
    conds = [sp.cancel(-b / a), sp.cancel(c / a), sp.expand(b**2 - 4 * a * c)]
    region = sp.Interval.open(0, sp.oo)
    for e in conds:
        region = region.intersect(
            sp.solve_univariate_inequality(e.subs(lam, lp) > 0, lp, relational=False, domain=sp.Interval.open(0, sp.oo))
        )
    return "none" if region == sp.S.EmptySet else _set_str(region)


def sim_thresholds(D, p, expansion: str):
    """SIM folds (N₁, N₂) and the least A of a folded singularity at each, for ``p.lam``.

    ``expansion="paper"``: (32), (44); ``"uniform"``: the same without the truncation of (28).
    Returns ``None`` when the SIM has no real folds at this λ.
    """
    if expansion == "paper":
        vals = None
        fold = D["eq32"]
        smr = D["generic.smr_A_squared"].subs(_paper_values(D))
    else:
        vals = D["uniform.values"]
        fold = D["uniform.fold"]
        smr = D["generic.smr_A_squared"].subs(vals)
    Zs = _pos_roots(fold, S.Z, p)
    if len(Zs) < 2:
        return None
    folds = [math.sqrt(z) for z in Zs]
    As = [math.sqrt(_num(smr.subs(S.N, sp.sqrt(sp.Float(z, 30))), p)) for z in Zs]
    return folds, As


def _paper_values(D):
    from .slow_invariant_manifold import generic_values

    return generic_values(D["eq28.coefficients"])


def fixed_point_polynomial(xi, rho):
    """θ eliminated from ξ(cos θ, sin θ)ᵀ = ρ (38): |adj(ξ)ρ|² − det(ξ)² = 0, without the factors
    free of A or of N (A², and g(N)², whose roots are folds where det ξ = 0, not fixed points)."""
    cs = xi.adjugate() * rho
    _, facs = sp.factor_list(sp.expand(cs[0] ** 2 + cs[1] ** 2 - xi.det() ** 2))
    keep = [f**m for f, m in facs if f.has(A) and f.has(S.N)]
    return sp.expand(sp.Mul(*keep))


def slow_flow_fixed_points(D, p, rho=None):
    """N of the regular fixed points of the slow flow (38) (derived ξ; ρ derived or given)."""
    poly = fixed_point_polynomial(D["appE.xi"], D["appE.rho"] if rho is None else rho)
    g = D["eq40"]
    Ns = [n for n in _pos_roots(poly, S.N, p) if abs(_num(g.subs(S.N, n), p)) > 1e-12]
    return sorted(set(round(n, 12) for n in Ns))


# ------------------------------------------------------------------ one function per effect key
def _eq10(D, sets, cfg):
    p = sets["fig6_8"]
    return [
        Effect(
            "N₀ of the periodic solutions, (14) (Fig. 8(b))",
            "fig6_8",
            _fmt_list(periodic_amplitudes(D, p, -1)),
            _fmt_list(periodic_amplitudes(D, p)),
            "printed: (11) as obtained by averaging the printed (10) (k → −k)",
        )
    ]


def _eq18(D, sets, cfg):
    out = []
    pr = PR.PRINTED["(18)"].forms["value"]
    for name in ("sn_negative_base", "fig6_8"):
        p = sets[name]
        a, b = _num(pr, p), _num(D["eq18"], p)
        out.append(
            Effect(
                "A_SN,cr (18)",
                name,
                f"{a:.4f}" if isinstance(a, float) else f"not real ({a.real:.4f}{a.imag:+.4f}i)",
                f"{b:.4f}",
                "library a_sn_critical: " + f"{_lib('a_sn_critical', p):.4f}",
            )
        )
    f5 = cfg.get("fig05")
    if f5:
        sg = np.linspace(f5["sigma_min"], f5["sigma_max"], f5["n_grid"])
        bb = np.linspace(f5["beta_bar_min"], f5["beta_bar_max"], f5["n_grid"])
        s_, b_ = np.meshgrid(sg, bb)
        Sv = s_ + b_ * (1 - s_)
        exists = (f5["k"] * Sv * (s_ - 1) > 0) & (s_ != 1)
        bad = exists & (Sv < 0)
        out.append(
            Effect(
                "Fig. 5(a) grid points with a saddle-node where the printed (18) is not real",
                "fig05 grid",
                f"{int(bad.sum())} of {int(exists.sum())}",
                "0",
                f"k = {f5['k']:.4g}, σ ∈ [{f5['sigma_min']}, {f5['sigma_max']}], β̄ ∈ [{f5['beta_bar_min']}, "
                f"{f5['beta_bar_max']}], {f5['n_grid']}² points: the region σ < β̄/(β̄−1)",
            )
        )
    return out


def _eq19(D, sets, cfg):
    p = sets["fig6_8"]
    bbv = sp.Rational(repr(p.beta_bar))
    bb = D["eq19.beta_bar"]
    pr = (
        PR.PRINTED["(19)"]
        .forms["polynomial"]
        .xreplace({PR.PRINTED["(19)"].forms["beta_bar"]: bbv, k: rational_subs(p)[k]})
    )
    de = D["eq19"].xreplace({bb: bbv, k: rational_subs(p)[k]})
    a = sp.solve_univariate_inequality(pr < 0, sig, relational=False)
    b = sp.solve_univariate_inequality(de < 0, sig, relational=False)
    return [
        Effect(
            "σ with saddle-nodes by (19)",
            f"k, β̄ of fig6_8 (β̄ = {float(bbv):g})",
            _set_str(a),
            _set_str(b),
            f"they disagree on {_set_str(sp.SymmetricDifference(a, b).simplify())}",
        )
    ]


def _regions(D, sets, cfg):
    bbv = sp.Rational(repr(float(cfg["softening_beta_bar"])))
    bb = D["eq19.beta_bar"]
    pr = PR.PRINTED["text after (20)"].forms["k_neg_bb_gt_1"].xreplace({PR.bb: bbv})
    de = sp.solve_univariate_inequality(D["eq19"].xreplace({bb: bbv, k: -1}) < 0, sig, relational=False)
    return [
        Effect(
            "σ with saddle-nodes, k < 0, β̄ > 1",
            f"β̄ = {float(bbv):g} (CHOICE)",
            _set_str(pr),
            _set_str(de),
            f"missed by the printed text: {_set_str(sp.Complement(de, pr))}",
        )
    ]


def _set_str(s):
    if s == sp.S.EmptySet:
        return "∅"
    parts = s.args if isinstance(s, sp.Union) else (s,)
    out = []
    for iv in parts:
        if isinstance(iv, sp.Interval):
            lo = "−∞" if iv.start == -sp.oo else f"{float(iv.start):.4g}"
            hi = "∞" if iv.end == sp.oo else f"{float(iv.end):.4g}"
            out.append(f"{'(' if iv.left_open else '['}{lo}, {hi}{')' if iv.right_open else ']'}")
        else:
            out.append(str(s))
    return " ∪ ".join(out)


def _gamma2(D, sets, cfg):
    printed_g = PR.PRINTED["App. C"].forms
    out = []
    for name in ("fig8c", "fig6_8"):
        p = sets[name]
        a = hopf_amplitudes(D, p, printed_g)
        b = hopf_amplitudes(D, p, D["appC"])
        out.append(
            Effect(
                "A of the Hopf points, (24) with γ₂ (Fig. 6, 8)",
                f"{name} (λ = {p.lam:g})",
                _fmt_list([x[0] for x in a]),
                _fmt_list([x[0] for x in b]),
                "library eigenvalue route (hopf_locus): " + _fmt_list(list(_lib("hopf_locus", p))),
            )
        )
    p = sets["fig6_8"]
    out.append(
        Effect(
            "λ > 0 at which (24) has a positive root N² (Vieta: sum and product of its roots in Z)",
            "fig6_8 (all λ > 0)",
            _positive_root_lambdas(p, printed_g),
            _positive_root_lambdas(p, D["appC"]),
            "exact (sympy): the λ-intervals where the sum and the product of the two roots are both positive",
        )
    )
    a = hopf_merging_lambda(p, printed_g)
    b = hopf_merging_lambda(p, D["appC"])
    out.append(
        Effect(
            "λ where the two roots Z of (24) merge (λ_H,cr)",
            "fig6_8",
            "; ".join(f"{lv:.4f} (at Z = {z:.4f})" for lv, z in a) or "none",
            "; ".join(f"{lv:.4f} (at Z = {z:.4f})" for lv, z in b) or "none",
            f"a merging at Z ≤ 0 is no Hopf point; library lambda_hopf_critical: {_lib('lambda_hopf_critical', p):.6f}",
        )
    )
    return out


def _eq24b(D, sets, cfg):
    p = sets["fig6_8"]
    q = p.replace(lam=sets["fig8c"].lam)
    pts = _lib("hopf_points", q)
    from ..averaged.stability import eigenvalues
    from ..averaged.fixed_points import branch_phi2

    om = []
    for N in pts[1]:
        ev = eigenvalues(q, branch_phi2(q, N))
        om.append(float(abs(ev[np.argmin(np.abs(ev.real))].imag)))  # the pair on the imaginary axis
    return [
        Effect(
            "Hopf frequency Ω_H (24b)",
            "fig6_8",
            f"{_num(PR.PRINTED['(24)'].forms['Omega_value'], p):.4f}",
            f"{_num(D['eq24.Omega_H'], p):.4f}",
            f"imaginary part of the critical eigenvalue pair at the Hopf points of fig8c (library): {_fmt_list(om)}",
        )
    ]


def _eq25(D, sets, cfg):
    p = sets["fig6_8"]
    return [
        Effect(
            "λ_H,cr (25)",
            "fig6_8",
            f"{_num(PR.PRINTED['(25)'].forms['value'], p):.6f}",
            f"{_num(D['eq25'][0], p):.6f}",
            f"library numerical (bisection on the eigenvalue route): {_lib('lambda_hopf_critical_numeric', p):.6f}",
        )
    ]


def _truncation(D, sets, cfg, which=("fold_lambda", "folds", "smr")):
    out = []
    for name in ("fig6_8", "fig8c", "fig13"):
        p = sets[name]
        tag = f"{name} (εσ = {p.eps * p.sigma:g}, εβ = {p.eps * p.beta:g}, λ = {p.lam:g})"
        if "fold_lambda" in which and name != "fig8c":
            lam_u = _num(_uniform_lambda(D), p)
            out.append(
                Effect(
                    "largest λ with SIM folds",
                    tag,
                    f"{1 / math.sqrt(3):.4f} (text after (32))",
                    f"{lam_u:.4f}",
                    "untruncated = λ_H,cr (25): the untruncated SIM folds are the Hopf points of (11)",
                )
            )
        lead, uni = sim_thresholds(D, p, "paper"), sim_thresholds(D, p, "uniform")
        if "folds" in which:
            out.append(
                Effect(
                    "SIM folds N₁, N₂ (32)/(41)",
                    tag,
                    _fmt_list(lead[0]) if lead else "no folds",
                    _fmt_list(uni[0]) if uni else "no folds",
                    "printed = paper's order (32); derived = untruncated",
                )
            )
        if "smr" in which:
            out.append(
                Effect(
                    "A_cr,SMR (45): least A of a folded singularity",
                    tag,
                    f"{min(lead[1]):.4f}" if lead else "no folds",
                    f"{min(uni[1]):.4f}" if uni else "no folds",
                    "printed = paper's order (45); derived = untruncated",
                )
            )
    return out


def _uniform_lambda(D):
    disc = D["uniform.fold_discriminant"]
    for fac, _ in sp.factor_list(disc)[1]:
        if fac.has(lam):
            return sp.sqrt(sp.solve(fac, lam**2)[0])


def _rho2(D, sets, cfg):
    out = []
    for name in ("fig6_8", "fig13"):
        p = sets[name]
        a = slow_flow_fixed_points(D, p, PR.PRINTED["App. E"].forms["rho"])
        b = slow_flow_fixed_points(D, p)
        out.append(
            Effect(
                "N of the regular fixed points of the slow flow (38)",
                name,
                _fmt_list(a),
                _fmt_list(b),
                "library regular_fixed_points: " + _fmt_list(list(_lib("regular_fixed_points", p))),
            )
        )
    return out


def _eq39(D, sets, cfg):
    out = []
    for name in ("fig6_8", "fig13"):
        p = sets[name]
        out.append(
            Effect(
                "N of the slow-flow fixed points (39) vs the periodic solutions of (11)",
                name,
                _fmt_list(slow_flow_fixed_points(D, p)),
                _fmt_list(periodic_amplitudes(D, p)),
                "printed = (39) (slow flow, β dropped); derived = (14) with β (the averaged system)",
            )
        )
    return out


def _eq43(D, sets, cfg):
    p = sets["fig13"]
    Rp = PR.PRINTED["(43)"].forms["cos_value"]
    lead = sim_thresholds(D, p, "paper")
    N1 = lead[0][0]
    a = _num(Rp.subs(S.N, sp.Float(N1, 30)), p)
    b = _num(D["eq43.rhs"].subs(S.N, sp.Float(N1, 30)), p)
    return [
        Effect(
            "right side of (43) at the lower fold N₁",
            f"fig13 (A = {p.A:g})",
            f"{a:.4f} (no A: solvable for every A)",
            f"{b:.4f} (solvable iff A ≥ {min(lead[1]):.4f})",
            "",
        )
    ]


def _quoted(key):
    def f(D, sets, cfg):
        from .printed_vs_derived import QUOTED_FORMS

        where, pset, value = PR.QUOTED[key]
        p = sets[pset]
        lib = {
            "lambda_cr_SN": "lambda_sn_critical_numeric",
            "lambda_cr_H": "lambda_hopf_critical_numeric",
            "A_cr_SMR": "a_smr_critical_numeric",
        }[key]
        return [
            Effect(
                key.replace("_", " "),
                pset,
                f"{float(value):.3f} (quoted)",
                f"{_num(QUOTED_FORMS[key](D), p):.6f}",
                f"library numerical route: {_lib(lib, p):.6f}",
            )
        ]

    return f


_LIB_MEMO: dict = {}


def _lib(name, p):
    """A number from the numeric library (memoized per run: some routes take seconds)."""
    key = (name, p)
    if key not in _LIB_MEMO:
        from ..averaged import hopf, saddle_node, slow_invariant_manifold
        from ..studies import thresholds

        fn = {
            "a_sn_critical": saddle_node.a_sn_critical,
            "hopf_locus": hopf.hopf_locus,
            "hopf_points": hopf.hopf_points,
            "lambda_hopf_critical": hopf.lambda_hopf_critical,
            "lambda_hopf_critical_numeric": thresholds.lambda_hopf_critical_numeric,
            "lambda_sn_critical_numeric": thresholds.lambda_sn_critical_numeric,
            "a_smr_critical_numeric": slow_invariant_manifold.a_smr_critical_numeric,
            "regular_fixed_points": slow_invariant_manifold.regular_fixed_points,
        }[name]
        _LIB_MEMO[key] = fn(p)
    return _LIB_MEMO[key]


EFFECTS = {
    "eq10": _eq10,
    "eq18": _eq18,
    "eq19": _eq19,
    "regions": _regions,
    "gamma2": _gamma2,
    "eq24b": _eq24b,
    "eq25": _eq25,
    "eq28": _truncation,
    "eq32": lambda D, s, c: _truncation(D, s, c, ("folds",)),
    "eq32_text": lambda D, s, c: _truncation(D, s, c, ("fold_lambda",)),
    "eq44": lambda D, s, c: _truncation(D, s, c, ("smr",)),
    "eq45": lambda D, s, c: _truncation(D, s, c, ("smr",)),
    "rho2": _rho2,
    "eq39": _eq39,
    "eq43": _eq43,
    "quoted:lambda_cr_SN": _quoted("lambda_cr_SN"),
    "quoted:lambda_cr_H": _quoted("lambda_cr_H"),
    "quoted:A_cr_SMR": _quoted("A_cr_SMR"),
}


def effects_for(record, sets: dict, cfg: dict, D: dict | None = None) -> list[Effect]:
    """The numeric effects of one record (empty if it names none)."""
    if not record.effect:
        return []
    D = cached_derivation() if D is None else D
    return EFFECTS[record.effect](D, sets, cfg)


# ------------------------------------------------------------------ the comparison figure
def _lam(expr, *syms):
    return sp.lambdify(syms, expr, modules="numpy")


def _poly_coeff_funcs(expr, var):
    """Lambdified coefficients (highest first) of ``expr`` as a polynomial in ``var``, in (ε, σ, β, k, λ, A)."""
    num = sp.numer(sp.together(sp.expand(expr)))
    return [_lam(c, *S.PARAMS) for c in sp.Poly(num, var).all_coeffs()]


def _roots_at(funcs, p, positive=True):
    c = [complex(f(p.eps, p.sigma, p.beta, p.k, p.lam, p.A)) for f in funcs]
    while c and c[0] == 0:
        c = c[1:]
    if len(c) < 2:
        return np.empty(0)
    r = np.roots(c)
    r = r[np.abs(r.imag) <= 1e-9 * np.maximum(1.0, np.abs(r))].real
    return np.sort(r[r > 0]) if positive else np.sort(r)


def _curve(x, y):
    """(x, y) with NaN in x wherever y is NaN (a NaN is a line break of the plotted series)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    return np.where(np.isfinite(y), x, np.nan), y


def figure_data(sets: dict, fig: dict, D: dict | None = None) -> dict:
    """Curves of the errata comparison figure (printed or leading-order form vs derived form).

    ``sets``: the errata parameter sets (name → Params); ``fig``: the ``errata.figure`` config
    (grids). Returns a dict of named numpy arrays and scalars; NaN only where a curve has no
    real value (stated in the notebook's CSV notes), never silently.
    """
    D = cached_derivation() if D is None else D
    out = {}
    P = PR.PRINTED
    # (a) Hopf loci of Fig. 6(b) on (λ, A): (24) with the derived and the printed γ₂
    p = sets["fig6_8"]
    lam_grid = np.linspace(fig["lam_min"], fig["lam_max"], fig["n_lam"])
    A2 = sp.solve(D["eq14"], A**2)[0]
    A2f = _lam(A2, *S.PARAMS, S.Z)
    for tag, gam in (("derived", D["appC"]), ("printed", P["App. C"].forms)):
        g1, g2, g3, g4 = (gam[f"gamma{i}"] for i in (1, 2, 3, 4))
        quad = _poly_coeff_funcs((g3**2 - g1 * g2 * g3 + g4 * g1**2).subs(S.N, sp.sqrt(S.Z)), S.Z)
        lo, hi = np.full(lam_grid.size, np.nan), np.full(lam_grid.size, np.nan)
        for i, lv in enumerate(lam_grid):
            z = _roots_at(quad, p.replace(lam=float(lv)))
            if z.size == 2:
                a = np.sqrt(A2f(p.eps, p.sigma, p.beta, p.k, lv, p.A, z))
                lo[i], hi[i] = np.sort(a)
        out[f"a_{tag}_lo"], out[f"a_{tag}_hi"] = _curve(lam_grid, lo), _curve(lam_grid, hi)
    # (b), (c) the SIM (31) and its uniform counterpart, with their folds
    lead31 = _lam(sp.expand(D["eq31"] + 4 * sp.Symbol("C2", nonnegative=True)), *S.PARAMS, S.Z)
    unif = _lam(4 * sp.expand(D["uniform.sim"] + sp.Symbol("C2", nonnegative=True)), *S.PARAMS, S.Z)
    fold_lead = _poly_coeff_funcs(D["eq32"], S.Z)
    fold_unif = _poly_coeff_funcs(D["uniform.fold"], S.Z)
    N_grid = np.linspace(0.0, fig["N_max"], fig["n_N"])
    for panel, name in (("b", fig["sim_sets"][0]), ("c", fig["sim_sets"][1])):
        q = sets[name]
        args = (q.eps, q.sigma, q.beta, q.k, q.lam, q.A)
        out[f"{panel}_set"] = name
        out[f"{panel}_lead"] = _curve(N_grid, lead31(*args, N_grid**2))
        out[f"{panel}_unif"] = _curve(N_grid, unif(*args, N_grid**2))
        for tag, ff, curve in (("lead", fold_lead, lead31), ("unif", fold_unif, unif)):
            z = _roots_at(ff, q)
            out[f"{panel}_{tag}_folds"] = _curve(np.sqrt(z), curve(*args, z) if z.size else np.empty(0))
    # (d) A_cr,SMR(λ): (45) and the uniform least A of a folded singularity
    smr_unif = _lam(D["generic.smr_A_squared"].subs(D["uniform.values"]), *S.PARAMS, S.N)
    q45 = D["eq44.q"]
    a45 = _lam(sp.sqrt(D["eq44.A_squared"][1].subs(q45, sp.sqrt(1 - 3 * lam**2))), *S.PARAMS)
    lam_d = np.linspace(fig["lam_min"], min(fig["lam_max"], 1 / math.sqrt(3)) - 1e-9, fig["n_lam"])
    q = sets["fig13"]
    out["d_lead"] = _curve(lam_d, np.array([a45(q.eps, q.sigma, q.beta, q.k, lv, q.A) for lv in lam_d], dtype=float))
    for name in fig["smr_sets"]:
        q = sets[name]
        vals = np.full(lam_d.size, np.nan)
        for i, lv in enumerate(lam_d):
            z = _roots_at(fold_unif, q.replace(lam=float(lv)))
            if z.size == 2:
                vals[i] = np.min(np.sqrt(smr_unif(q.eps, q.sigma, q.beta, q.k, lv, q.A, np.sqrt(z))))
        out[f"d_unif_{name}"] = _curve(lam_d, vals)
    qq = sets[PR.QUOTED["A_cr_SMR"][1]]
    out["d_quoted"] = _curve([qq.lam], [float(PR.QUOTED["A_cr_SMR"][2])])
    # (e) N vs A at the Fig. 8(b) set: (11) [(14) with β], the slow flow (39) [derived ρ₂], printed ρ₂
    p = sets["fig6_8"]
    A_grid = np.linspace(fig["A_min"], fig["A_max"], fig["n_A"])
    cub14 = _poly_coeff_funcs(D["eq14"], S.Z)
    xi = D["appE.xi"]
    g = _lam(D["eq40"], *S.PARAMS, S.N)
    elim = {
        tag: _poly_coeff_funcs(fixed_point_polynomial(xi, rho), S.N)
        for tag, rho in (("derived", D["appE.rho"]), ("printed", P["App. E"].forms["rho"]))
    }
    e_pts = {"averaged": ([], []), "derived": ([], []), "printed": ([], [])}
    for Av in A_grid:
        q = p.replace(A=float(Av))
        for z in _roots_at(cub14, q):
            e_pts["averaged"][0].append(Av)
            e_pts["averaged"][1].append(math.sqrt(z))
        for tag in ("derived", "printed"):
            for n in _roots_at(elim[tag], q):
                if abs(g(q.eps, q.sigma, q.beta, q.k, q.lam, q.A, n)) > 1e-12:  # det ξ ≠ 0 (38)
                    e_pts[tag][0].append(Av)
                    e_pts[tag][1].append(n)
    for tag, (xs, ys) in e_pts.items():
        out[f"e_{tag}"] = _curve(xs, ys)
    # (f) A_SN,cr(σ) of Fig. 5(a) at the β̄ of the configured cut: derived (18) vs printed (18)
    # (β = β̄/ε at the ε of the fig6_8 set; λ, A do not enter (18))
    p = sets["fig6_8"]
    bbv = fig["sn_beta_bar"]
    s_grid = np.linspace(fig["sigma_min"], fig["sigma_max"], fig["n_sigma"])
    s_grid = s_grid[s_grid != 1.0]
    Sv = s_grid + bbv * (1 - s_grid)
    exists = p.k * Sv * (s_grid - 1) > 0  # (19) corrected: SN exists
    args = (p.eps, s_grid.astype(complex), bbv / p.eps, p.k, p.lam, p.A)
    der = np.asarray(_lam(D["eq18"], *S.PARAMS)(*args), dtype=complex)
    prn = np.asarray(_lam(P["(18)"].forms["value"], *S.PARAMS)(*args), dtype=complex)
    real = lambda z: np.abs(z.imag) <= 1e-12 * np.maximum(1.0, np.abs(z))  # noqa: E731
    out["f_derived"] = _curve(s_grid, np.where(exists & real(der), der.real, np.nan))
    # where the printed power (σ − εβ(σ−1))^{3/2} has a negative base it is not real: NaN there
    out["f_printed"] = _curve(s_grid, np.where(exists & real(prn), prn.real, np.nan))
    bad = exists & ~real(prn)
    out["f_printed_not_real"] = _curve(s_grid[bad], np.zeros(int(bad.sum())))
    return out
