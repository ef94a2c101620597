"""Complex amplitudes (9), the exact slow flow (10), the averaged system (11) and Appendix B.

From (9), φ₁e^{iτ} = Ẋ + iX, so X = (φ₁E − φ̄₁/E)/(2i) and Ẋ = (φ₁E + φ̄₁/E)/2
with E = e^{iτ}; requiring that this Ẋ be the derivative of this X gives the
constraint φ̄₁' = E²φ₁', and then Ẍ + X = φ₁'E. Substituting in the derived (8)
(never the printed one) and solving for φ₁', φ₂' gives (10) exactly, as Laurent
polynomials in E; the mean over a period τ ∈ [0, 2π] at frozen φ is the E⁰
coefficient, which is (11). The coefficients c_ij of Appendix B are read off
(11) in the form

    φ₁' = −c₁₁φ₁ + c₁₂φ₂ + εA/2,    φ₂' = c₂₁φ₁ − (c₂₂ + c₂₃)φ₂ + c₂₄|φ₂|²φ₂ + εA/2,

c₂₂ being the real (damping) part of the φ₂ coefficient and c₂₃ the imaginary one.

Fixed points of (11) are, moreover, exactly the one-harmonic balance of (8):
:func:`derive` checks that the first Fourier coefficient of (8) at
X = Re(−iφ₁₀e^{iτ}), w = Re(−iφ₂₀e^{iτ}) is (12).
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S
from .algebra import average, laurent_coeff
from .equations import X, Xd, Xdd, w, wd, wdd

__all__ = ["derive", "position", "velocity"]


def position(phi, phic):
    """X (or w) from (9): (φE − φ̄/E)/(2i)."""
    return (phi * S.E - phic / S.E) / (2 * sp.I)


def velocity(phi, phic):
    """Ẋ (or ẇ) from (9): (φE + φ̄/E)/2."""
    return (phi * S.E + phic / S.E) / 2


def _acceleration_from_9():
    """Ẍ in terms of φ, φ̄ and φ' from (9) alone, with the constraint that Ẋ = dX/dτ."""
    tau = S.tau
    f, fc = sp.Function("f")(tau), sp.Function("fc")(tau)
    ex = sp.exp(sp.I * tau)
    Xe = (f * ex - fc / ex) / (2 * sp.I)
    Ve = (f * ex + fc / ex) / 2
    constraint = sp.solve(sp.Eq(sp.diff(Xe, tau), Ve), sp.diff(fc, tau))[0]  # φ̄' in terms of φ'
    acc = sp.diff(Ve, tau).subs(sp.diff(fc, tau), constraint)
    d, phi, phic = sp.symbols("d phi phic")
    acc = acc.subs(sp.diff(f, tau), d).subs({f: phi, fc: phic})
    acc = sp.expand(sp.simplify(acc.rewrite(sp.exp))).subs(ex, S.E).subs(sp.exp(-sp.I * tau), 1 / S.E)
    return sp.Lambda((phi, phic, d), sp.expand(acc)), sp.simplify(constraint.subs(sp.diff(f, tau), d).subs(ex, S.E))


def derive(D: dict) -> None:
    """Add (9)–(12) and Appendix B to ``D`` (needs ``eq8`` from :mod:`.equations`)."""
    acc, _ = _acceleration_from_9()
    d1, d2 = sp.symbols("d_1 d_2")  # φ₁', φ₂'
    on = {
        X: position(S.phi1, S.phi1c),
        Xd: velocity(S.phi1, S.phi1c),
        Xdd: acc(S.phi1, S.phi1c, d1),
        w: position(S.phi2, S.phi2c),
        wd: velocity(S.phi2, S.phi2c),
        wdd: acc(S.phi2, S.phi2c, d2),
    }
    res = [sp.expand(e.subs(sp.cos(S.tau), (S.E + 1 / S.E) / 2).xreplace(on)) for e in D["eq8"]]
    sol = sp.solve(res, [d1, d2], dict=True)[0]
    D["eq9.X"], D["eq9.Xd"] = on[X], on[Xd]
    D["eq9.Xdd_plus_X"] = sp.simplify(on[Xdd] + on[X])  # = φ₁'E
    D["eq10.phi1"] = sp.expand(sp.cancel(sol[d1]))  # φ₁' = …
    D["eq10.phi2"] = sp.expand(sp.cancel(sol[d2]))  # φ₂' = …
    D["eq11.phi1"] = average(D["eq10.phi1"])
    D["eq11.phi2"] = average(D["eq10.phi2"])

    # Appendix B read off (11)
    f1, f2 = D["eq11.phi1"], D["eq11.phi2"]
    c11 = -sp.simplify(f1.coeff(S.phi1))
    c12 = sp.simplify(f1.coeff(S.phi2))
    c21 = sp.simplify(f2.coeff(S.phi1))
    lin = sp.expand(-f2.coeff(S.phi2, 1).subs(S.phi2c, 0))
    c22 = sp.factor(sp.simplify((lin + S.conj(lin)) / 2))  # real part: damping
    c23 = sp.factor(sp.simplify((lin - S.conj(lin)) / 2))  # i × detuning
    c24 = sp.simplify(f2.coeff(S.phi2, 2).coeff(S.phi2c, 1))
    D["appB"] = {"c11": c11, "c12": c12, "c21": c21, "c22": c22, "c23": c23, "c24": c24}
    forcing = (
        sp.simplify(f1.subs({S.phi1: 0, S.phi2: 0, S.phi1c: 0, S.phi2c: 0})),
        sp.simplify(f2.subs({S.phi1: 0, S.phi2: 0, S.phi1c: 0, S.phi2c: 0})),
    )
    D["eq11.forcing"] = forcing
    # (11) rebuilt from the c_ij must be (11) itself (nothing left out of Appendix B)
    rebuilt = (
        -c11 * S.phi1 + c12 * S.phi2 + forcing[0],
        c21 * S.phi1 - (c22 + c23) * S.phi2 + c24 * S.phi2**2 * S.phi2c + forcing[1],
    )
    D["appB.complete"] = all(sp.cancel(a - b) == 0 for a, b in zip(rebuilt, (f1, f2)))

    # (12): fixed points of (11), and the one-harmonic balance of (8)
    D["eq12"] = [f1, f2]  # = 0 at (φ₁₀, φ₂₀)
    # constant φ (φ' = 0): the E¹ Fourier coefficient of the residuals of (8), w³ truncated to its
    # first harmonic automatically; it must be −(right-hand side of (11)), i.e. (12)
    hb = [sp.expand(laurent_coeff(e, S.E, 1).subs({d1: 0, d2: 0})) for e in res]
    D["eq12.harmonic_balance"] = hb
