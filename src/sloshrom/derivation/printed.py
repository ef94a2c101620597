"""The paper's equations exactly as printed, transcribed once, each under its number.

Nothing here is corrected: misprints are kept (the comparison in
:mod:`.compare` finds them). Symbols follow :mod:`.symbols`; the paper's t in
(8)–(11) is the non-dimensional τ; E = e^{iτ}, e_theta = e^{iθ}. Prose claims
(a formula quoted in the text, a region, a number in a caption) are
transcribed as expressions or sets too, with the place they come from.

Every entry is a :class:`Printed`: ``forms`` maps a name to a sympy object;
equations are residuals (left − right side, ``= 0``) unless the name says
``value``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from . import symbols as S
from .equations import Abar, Om, X, Xd, Xdd, c, k1, k2, kbar, m, M, u, ud, udd, v, vd, vdd, w, wd, wdd, w1, w2
from .multiple_scales import T0, T1
from .slow_invariant_manifold import C2, ETH
from .stability import C_SYMBOLS

__all__ = ["Printed", "PRINTED", "printed", "QUOTED"]

half, I = sp.Rational(1, 2), sp.I
eps, sig, bet, k, lam, A = S.PARAMS
N, Z, E = S.N, S.Z, S.E
p1, p1c, p2, p2c = S.phi1, S.phi1c, S.phi2, S.phi2c
bb = sp.Symbol("\\bar{\\beta}", nonnegative=True)  # β̄ = εβ as printed in (19)–(20)
q = sp.Symbol("q", positive=True)  # √(1 − 3λ²) in (44)–(45)


@dataclass(frozen=True)
class Printed:
    """One printed equation (or prose claim): its number, where it is, and its forms."""

    eq: str
    where: str
    forms: dict = field(default_factory=dict)


PRINTED: dict[str, Printed] = {}


def printed(eq: str, where: str, **forms) -> Printed:
    """Register the printed form of equation ``eq`` (transcribed once)."""
    if eq in PRINTED:
        raise ValueError(f"eq = {eq!r} is not allowed: already transcribed")
    PRINTED[eq] = Printed(eq, where, forms)
    return PRINTED[eq]


# --- section 2.2 -----------------------------------------------------------------------------
t = S.t
uf, vf = sp.Function("u")(t), sp.Function("v")(t)
_V = half * k1 * uf**2 + half * k2 * (vf - uf) ** 2 + sp.Rational(1, 4) * kbar * (vf - uf) ** 4
#: (1): T = ½M u_tt² + ½m v_v² — v_v kept as the unevaluated ∂v/∂v
_T = half * M * sp.Derivative(uf, (t, 2)) ** 2 + half * m * sp.Derivative(vf, vf, evaluate=False) ** 2
printed("(1)", "section 2.2", T=_T, V=_V, functions=(uf, vf))
printed("(2)", "section 2.2", L=_T - _V)
printed("(3)", "section 2.2", D=half * c * (vd - ud) ** 2)
printed(
    "(4)",
    "section 2.2",
    u=M * udd + k1 * u + k2 * (u - v) + c * (ud - vd) + kbar * (u - v) ** 3 - Abar * sp.cos(Om * t),
    v=m * vdd + k2 * (v - u) + c * (vd - ud) + kbar * (v - u) ** 3,
)
printed(
    "(5)",
    "section 2.2",
    u=udd
    + (1 + eps * sig) * u
    + eps**2 * bet * (u - v)
    + eps * lam * (ud - vd)
    + eps * k * (u - v) ** 3
    - eps * A * sp.cos(S.tau),
    v=vdd + eps * bet * (v - u) + lam * (vd - ud) + k * (v - u) ** 3,
)
printed(
    "(6)",
    "section 2.2",
    omega1_squared=w1**2 - k1 / M,
    omega2_squared=w2**2 - k2 / m,
    Omega=Om - w1 / sp.sqrt(1 + eps * sig),
    epsA=eps * A - Abar / (M * Om**2),
    epsbeta=eps * bet - (w2 / w1) ** 2 * (1 + eps * sig),
    k=k - kbar / (m * Om**2),
    lam=lam - c / (m * Om),
)
printed("(7)", "section 2.2", X=X - (u + eps * v), w=w - (u - v))
_eta = (1 + eps * sig) / (1 + eps) + bet * (1 + eps)
printed(
    "(8)",
    "section 2.2, with eta below (8)",
    X=Xdd + (1 + eps * sig) / (1 + eps) * X + eps * (1 + eps * sig) / (1 + eps) * w - eps * A * sp.cos(S.tau),
    w=wdd
    + (1 + eps * sig) / (1 + eps) * X
    + eps * _eta * w
    + (1 + eps) * lam * wd
    + k * (1 + eps) * w**3
    - eps * A * sp.cos(S.tau),
    eta_value=_eta,
)

# --- section 3.1 -----------------------------------------------------------------------------
printed("(9)", "section 3.1", X=Xd + I * X, w=wd + I * w)  # = φ₁E, φ₂E
#: (10) solved for φ₁', φ₂' (the printed layout repeats the right-hand side; it is one equation each)
printed(
    "(10)",
    "section 3.1",
    phi1_value=-I * eps * (1 - sig) / (2 * (1 + eps)) * (p1 + p1c / E**2)
    + I * eps * (1 + eps * sig) / (2 * (1 + eps)) * (p2 - p2c / E**2)
    + eps * A / 2 * (1 - 1 / E**2),
    phi2_value=-I / 2 * (1 - eps * _eta) * (p2 - p2c / E**2)
    - lam * (1 + eps) / 2 * (p2 + p2c / E**2)
    + I * (1 + eps * sig) / (2 * (1 + eps)) * (p1 - p1c / E**2)
    - I * k * (1 + eps) / 8 * (p2 * E + p2c / E) ** 3 / E
    + eps * A / 2 * (1 - 1 / E**2),
)
printed(
    "(11)",
    "section 3.1",
    phi1_value=-I * eps * (1 - sig) / (2 * (1 + eps)) * p1
    + I * eps * (1 + eps * sig) / (2 * (1 + eps)) * p2
    + eps * A / 2,
    phi2_value=-I / 2 * (1 - eps * _eta) * p2
    - lam * (1 + eps) / 2 * p2
    + I * (1 + eps * sig) / (2 * (1 + eps)) * p1
    + 3 * k * I * (1 + eps) / 8 * p2**2 * p2c
    + eps * A / 2,
)
printed(
    "(12)",
    "section 3.1",
    phi1=I * eps * (1 - sig) / (2 * (1 + eps)) * p1 - I * eps * (1 + eps * sig) / (2 * (1 + eps)) * p2 - eps * A / 2,
    phi2=I / 2 * (1 - eps * _eta) * p2
    + lam * (1 + eps) / 2 * p2
    - I * (1 + eps * sig) / (2 * (1 + eps)) * p1
    - 3 * k * I * (1 + eps) / 8 * p2**2 * p2c
    - eps * A / 2,
)
_a = sp.symbols("a_1:5")  # undefined in the paper
printed(
    "(13)",
    "section 3.1 (a_1..a_4 are not defined anywhere in the paper)",
    amplitude=Z * (_a[0] ** 2 + (_a[1] + _a[2] * Z) ** 2) - _a[3] ** 2 * A**2,
    a=_a,
)
_al = dict(
    alpha1=lam**2 + sig**2 / (1 - sig) ** 2 + 2 * bet * eps * sig / (1 - sig) + bet**2 * eps**2,
    alpha2=3 * k / (2 * (1 - sig)) * (sig + eps * bet * (1 - sig)),
    alpha3=sp.Rational(9, 16) * k**2,
    alpha4=-(A**2) / (1 - sig) ** 2,
)
printed("App. A", "Appendix A", **_al)
_ga = sp.symbols("alpha_1:5")
printed("(14)", "section 3.1", cubic=_ga[2] * Z**3 + _ga[1] * Z**2 + _ga[0] * Z + _ga[3], alpha=_ga)
printed("(15)", "section 3.1.1", derivative=3 * _ga[2] * Z**2 + 2 * _ga[1] * Z + _ga[0])
_u = _ga[0] * _ga[1] - 9 * _ga[2] * _ga[3]
_d = 6 * _ga[0] * _ga[2] - 2 * _ga[1] ** 2
printed("(16)", "section 3.1.1", condition=3 * _ga[2] * _u**2 + 2 * _ga[1] * _u * _d + _ga[0] * _d**2)
printed(
    "text after (16)",
    "section 3.1.1: 'The single solution zone and three solutions zones correspond to the "
    "cases of negative and positive values of the discriminant, respectively.'",
    one_solution_sign=-1,
    three_solutions_sign=1,
)
printed("(17)", "section 3.1.1", value=sp.Abs(sig / (1 - sig) + eps * bet) / sp.sqrt(3))
printed(
    "(18)",
    "section 3.1.1",
    value=sp.Rational(4, 9) * sp.sqrt(2 / sp.Abs(k * (sig - 1))) * (sig - eps * bet * (sig - 1)) ** sp.Rational(3, 2),
)
printed(
    "(19)",
    "section 3.1.1 (beta_bar = eps*beta)",
    polynomial=k * (bb - 1) * sig**2 + k * (1 - 2 * bb) + k * bb,
    beta_bar=bb,
)
_sg = sp.Symbol("s_k")  # sgn(k)
printed(
    "(20)",
    "section 3.1.1",
    roots=(1 + (1 + _sg) / (2 * (bb - 1)), 1 + (1 - _sg) / (2 * (bb - 1))),
    sgn_k=_sg,
    named=(sp.Integer(1), bb / (bb - 1)),
)
_s2 = bb / (bb - 1)
printed(
    "text after (20)",
    "section 3.1.1: regions in sigma with saddle-nodes",
    k_pos_bb_gt_1=sp.Interval.open(1, _s2),
    k_pos_bb_in_0_1=sp.Union(sp.Interval.open(-sp.oo, _s2), sp.Interval.open(1, sp.oo)),
    k_neg_bb_in_0_1=sp.Interval.open(_s2, 1),
    k_neg_bb_gt_1=sp.Union(sp.Interval.open(-sp.oo, 0), sp.Interval.open(_s2, sp.oo)),
    k_pos_bb_0=sp.Union(sp.Interval.open(-sp.oo, 0), sp.Interval.open(1, sp.oo)),
)

# --- section 3.2.1 ---------------------------------------------------------------------------
cs = C_SYMBOLS
printed(
    "App. B",
    "Appendix B",
    c11=I * eps * (1 - sig) / (2 * (1 + eps)),
    c12=I * eps * (1 + eps * sig) / (2 * (1 + eps)),
    c21=I * (1 + eps * sig) / (2 * (1 + eps)),
    c22=lam * (1 + eps) / 2,
    c23=I / 2 * ((1 - eps**2 * sig) / (1 + eps) - eps * bet * (1 + eps)),
    c24=3 * k * I * (1 + eps) / 8,
)
printed(
    "(22)",
    "section 3.2.1",
    matrix=sp.Matrix(
        [
            [-cs["c11"], 0, cs["c12"], 0],
            [0, cs["c11"], 0, -cs["c12"]],
            [cs["c21"], 0, -(cs["c22"] + cs["c23"]) + 2 * cs["c24"] * p2 * p2c, cs["c24"] * p2**2],
            [0, -cs["c21"], -cs["c24"] * p2c**2, -(cs["c22"] - cs["c23"]) - 2 * cs["c24"] * p2 * p2c],
        ]
    ),
)
_gg = sp.symbols("gamma_1:5", real=True)
printed(
    "(23)",
    "section 3.2.1",
    polynomial=S.mu**4 + _gg[0] * S.mu**3 + _gg[1] * S.mu**2 + _gg[2] * S.mu + _gg[3],
    gamma=_gg,
)
printed(
    "App. C",
    "Appendix C",
    gamma1=lam * (1 + eps),
    gamma2=sp.Rational(27, 64) * k**2 * (1 + eps) ** 2 * N**4
    + 3 * k * (1 + eps) / 4 * ((eps * sig**2 - 1) / (1 + eps) + eps * bet * (1 + eps)) * N**2
    + sp.Rational(1, 4)
    * (
        lam**2 * (1 + eps) ** 2
        + (eps**2 * sig + 1)
        + 2 * eps * bet * (eps**2 * sig - 1)
        + eps**2 * bet**2 * (1 + eps) ** 2
    ),
    gamma3=sp.Rational(1, 4) * eps * lam * (eps * sig**2 + 1),
    gamma4=sp.Rational(27, 256) * eps**2 * k**2 * (1 - sig) ** 2 * N**4
    + 3 * k * eps**2 * (1 - sig) / 16 * (sig + eps * bet * (1 - sig)) * N**2
    + eps**2
    / 16
    * (lam**2 * (1 - sig) ** 2 + sig**2 + 2 * eps * bet * sig * (1 - sig) + eps**2 * bet**2 * (1 - sig) ** 2),
)
printed(
    "text below (23)",
    "section 3.2.1: 'That implies Omega_H^2 = gamma_1/gamma_3 and "
    "gamma_3^2/gamma_1^2 - gamma_2 gamma_3/gamma_1 + gamma_4 = 0'",
    Omega_squared_value=_gg[0] / _gg[2],
    condition=_gg[2] ** 2 / _gg[0] ** 2 - _gg[1] * _gg[2] / _gg[0] + _gg[3],
)
printed(
    "(24)",
    "section 3.2.1",
    condition=_gg[2] ** 2 - _gg[0] * _gg[1] * _gg[2] + _gg[3] * _gg[0] ** 2,
    Omega_value=half * sp.sqrt(eps * (1 + eps * sig) / (1 + eps)),
)
printed("(25)", "section 3.2.1", value=sp.Abs(eps * bet + (eps * sig - 1) / (1 + eps)) / sp.sqrt(3))

# --- section 3.2.2 ---------------------------------------------------------------------------
cb = dict(zip(["cb1", "cb2", "cb3", "cb4", "cb5"], sp.symbols("\\bar{c}_1:6")))
_tau = S.tau
_f, _fc = sp.Function("p2")(_tau), sp.Function("p2c")(_tau)
printed(
    "(26)",
    "section 3.2.2",
    equation=sp.diff(_f, _tau, 2)
    + sp.diff(cb["cb1"] * _f + cb["cb2"] * _f**2 * _fc, _tau)
    - (cb["cb3"] * _f + cb["cb4"] * _f**2 * _fc + eps * A / 2 * cb["cb5"]),
    functions=(_f, _fc),
    cbar=cb,
)
printed(
    "App. D",
    "Appendix D",
    cb1=cs["c11"] + cs["c22"] + cs["c23"],
    cb2=-cs["c24"],
    cb3=cs["c12"] * cs["c21"] - cs["c11"] * (cs["c22"] + cs["c23"]),
    cb4=cs["c11"] * cs["c24"],
    cb5=cs["c11"] + cs["c21"],
)
_F, _Fc = sp.Function(S.PHI2)(T0, T1), sp.Function(S.PHI2C)(T0, T1)
_D0 = lambda g: sp.diff(g, T0)  # noqa: E731
_D1 = lambda g: sp.diff(g, T1)  # noqa: E731
_o1 = (lam / 2 + I / 2) * _F - 3 * k * I / 8 * _F**2 * _Fc
printed(
    "(28)",
    "section 3.2.2",
    O1=_D0(_D0(_F)) + _D0(_o1),
    Oeps=2 * _D0(_D1(_F))
    + _D0((I * (1 - sig) / 2 + lam / 2 - I / 2 * (1 + bet)) * _F - 3 * k * I / 8 * _F**2 * _Fc)
    + _D1(_o1)
    - (-sp.Rational(1, 4) * (1 + I * (1 - sig) * (lam + I)) * _F - 3 * k * (1 - sig) / 16 * _F**2 * _Fc + A * I / 4),
    functions=(_F, _Fc),
)
_C = sp.Symbol("C")
printed("(29)", "section 3.2.2", equation=_D0(_F) + _o1 - _C)
Phi, Phic = sp.symbols("Phi \\bar{\\Phi}")
printed("(30)", "section 3.2.2", C_value=(lam / 2 + I / 2) * Phi - 3 * k * I / 8 * Phi**2 * Phic, Phi=(Phi, Phic))
printed("(31)", "section 3.2.2", sim=Z * (lam**2 + (1 - 3 * k / 4 * Z) ** 2) - 4 * C2)
printed(
    "(32)",
    "section 3.2.2",
    extremum=sp.Rational(27, 16) * k**2 * Z**2 - 3 * k * Z + lam**2 + 1,
    roots=((8 + 4 * sp.sqrt(1 - 3 * lam**2)) / (9 * k), (8 - 4 * sp.sqrt(1 - 3 * lam**2)) / (9 * k)),
)
printed(
    "text after (32)",
    "section 3.2.2: 'The boundary value between single and triplet solutions zones "
    "corresponds to lambda = 1/sqrt(3)'; 'SN bifurcation can take place only for positive value of k'",
    lambda_value=1 / sp.sqrt(3),
)
_P, _Pc = sp.Function("Phi")(T1), sp.Function(S.PHIC)(T1)
printed(
    "(33)",
    "section 3.2.2",
    equation=_D1((lam / 2 + I / 2) * _P - 3 * k * I / 8 * _P**2 * _Pc)
    - (-sp.Rational(1, 4) * (1 + I * (1 - sig)) * (lam + I) * _P - 3 * k * (1 - sig) / 16 * _P**2 * _Pc + A * I / 4),
    functions=(_P, _Pc),
)
_x, _xc, _d1, _d1c = sp.symbols("x xc d dc")  # Φ, Φ̄, D₁Φ, D₁Φ̄
printed(
    "(34)",
    "section 3.2.2",
    lhs=((lam + I) / 2 - 3 * k * I * _x * _xc / 4) * _d1 - 3 * k * I / 8 * _x**2 * _d1c,
    symbols=(_d1, _d1c, _x, _xc),
)
_h1, _h2, _h3 = lam / 2, half - 3 * k * _x * _xc / 4, 3 * k / 8
_G = sp.Rational(1, 4) * (-(1 + I * (1 - sig)) * (lam + I) * _x - 3 * k * (1 - sig) / 4 * _x * _xc + I * A)
_Gs = sp.Symbol("G")
_Gsc = sp.Symbol("\\bar{G}")
printed(
    "(35)",
    "section 3.2.2",
    D1Phi_value=((_h1 - I * _h2) * _Gs + _h3 * I * _x**2 * _Gsc) / (_h1**2 + _h2**2 - _h3**2 * (_x * _xc) ** 2),
    G_value=_G,
    G_symbols=(_Gs, _Gsc),
    symbols=(_d1, _d1c, _x, _xc),
)
_cos, _sin = (ETH + 1 / ETH) / 2, (ETH - 1 / ETH) / (2 * I)
_den = 2 * (lam**2 + 1 - 3 * k * N**2 + sp.Rational(27, 16) * k**2 * N**4)
printed(
    "(36)",
    "section 3.2.2",
    N_value=(-3 * k / 4 * A * _cos * N**2 - lam * N + lam * A * _sin + A * _cos) / _den,
    theta_value=(
        -sp.Rational(27, 16) * k**2 * (1 - sig) * N**4
        + 3 * k / 4 * (1 - 4 * sig) * N**2
        + 9 * k / 4 * A * _sin * N
        + (sig - lam**2 * (1 - sig))
        + (lam * A * _cos - A * _sin) / N
    )
    / _den,
)
printed("(37)", "section 3.2.2 (g(N) is 'their identical denominator' in (36))", g_value=_den)
printed(
    "App. E",
    "Appendix E",
    xi=sp.Matrix([[A * (1 - 3 * k / 4 * N**2), lam * A], [lam * A, -A * (1 - 9 * k / 4 * N**2)]]),
    rho=sp.Matrix(
        [lam * N, sp.Rational(27, 16) * k**2 * N**5 - 3 * k / 4 * (1 - 4 * sig) * N**3 - (sig - lam**2 * (1 - sig)) * N]
    ),
)
printed("text after (38)", "section 3.2.2: 'det(xi) = -A^2/2 g(N)'", det_value=-(A**2) / 2 * _den)
printed(
    "(39)",
    "section 3.2.2: 'alpha_i are ... the same as those shown in equation (14)'",
    polynomial=(_al["alpha3"] * N**6 + _al["alpha2"] * N**4 + _al["alpha1"] * N**2 + _al["alpha4"]),
)
printed("(40)", "section 3.2.2", g=sp.Rational(27, 16) * k**2 * N**4 - 3 * k * N**2 + lam**2 + 1)
printed(
    "(41)",
    "section 3.2.2",
    roots=(sp.sqrt((8 + 4 * sp.sqrt(1 - 3 * lam**2)) / (9 * k)), sp.sqrt((8 - 4 * sp.sqrt(1 - 3 * lam**2)) / (9 * k))),
)
th = S.theta
printed(
    "(42)",
    "section 3.2.2",
    row1=A * (1 - 3 * k / 4 * N**2) * sp.cos(th) + lam * A * sp.sin(th) - lam * N,
    row2=lam * A * sp.cos(th)
    - A * (1 - 9 * k / 4 * N**2) * sp.sin(th)
    - (sp.Rational(27, 16) * k**2 * N**2 - 3 * k / 4 * (1 - 4 * sig) * N**3 - (sig - lam**2 * (1 - sig)) * N),
)
_R = sp.sqrt((1 - 3 * k / 4 * N**2) ** 2 + lam**2)
_g0 = sp.Symbol("gamma_0", real=True)
printed("(43)", "section 3.2.2", cos_value=lam * N / _R, angle=th + _g0, sin_gamma0_value=lam / _R, gamma0=_g0)
printed(
    "(44)",
    "section 3.2.2 (q = sqrt(1 - 3 lambda^2))",
    values=(
        lam * sp.sqrt(2 / sp.Abs(k)) * sp.sqrt((2 + q) / (1 + 3 * lam**2 - q)),
        lam * sp.sqrt(2 / sp.Abs(k)) * sp.sqrt((2 - q) / (1 + 3 * lam**2 + q)),
    ),
    q=q,
)
printed("(45)", "section 3.2.2", value=lam * sp.sqrt(2 / sp.Abs(k)) * sp.sqrt((2 - q) / (1 + 3 * lam**2 + q)), q=q)

#: numbers quoted in captions (the paper's printed values; compared with computed ones, never used)
QUOTED = {
    "lambda_cr_SN": ("Fig. 8, 10-12 captions", "fig6_8", sp.Rational(577, 1000)),
    "lambda_cr_H": ("Fig. 8, 10-12 captions", "fig6_8", sp.Rational(268, 1000)),
    "A_cr_SMR": ("Fig. 13 caption", "fig13", sp.Rational(176, 1000)),
}
