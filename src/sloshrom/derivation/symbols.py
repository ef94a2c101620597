"""The symbols of the paper, declared once for the whole derivation.

Parameters (6) are real; ε, A and the amplitude N positive, λ non-negative, so
that sympy may simplify √(x²) and |x| where the paper's ranges allow it. The
complex amplitudes φ₁, φ₂ of (9) and their conjugates are *independent*
symbols (``phi1``, ``phi1c``, ...): a polynomial in φ and φ̄ is averaged or
differentiated as a polynomial in four variables, and :func:`conj` maps an
expression to its complex conjugate by exchanging them and i ↦ −i.
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "PHI2",
    "PHI2C",
    "PHIC",
    "eps",
    "sigma",
    "beta",
    "k",
    "lam",
    "A",
    "tau",
    "t",
    "N",
    "Z",
    "theta",
    "mu",
    "Omega",
    "E",
    "phi1",
    "phi1c",
    "phi2",
    "phi2c",
    "PARAMS",
    "conj",
    "beta_bar",
    "eta",
]

#: (6): ε = m/M, σ detuning, β linear coupling, k cubic coupling, λ damping, A forcing
eps = sp.Symbol("varepsilon", positive=True)
sigma = sp.Symbol("sigma", real=True)
beta = sp.Symbol("beta", nonnegative=True)
k = sp.Symbol("k", real=True, nonzero=True)
lam = sp.Symbol("lambda", nonnegative=True)
A = sp.Symbol("A", positive=True)

#: non-dimensional time τ = Ωt (5) and dimensional time t (1)–(4)
tau = sp.Symbol("tau", real=True)
t = sp.Symbol("t", real=True)

#: amplitude N = |φ₂| (13), Z = N² (14), phase θ, eigenvalue μ (23), Hopf frequency Ω (24)
N = sp.Symbol("N", positive=True)
Z = sp.Symbol("Z", positive=True)
theta = sp.Symbol("theta", real=True)
mu = sp.Symbol("mu")
Omega = sp.Symbol("Omega", real=True)

#: E = e^{iτ}: (10) is a Laurent polynomial in E; averaging over τ keeps its E⁰ coefficient
E = sp.Symbol("E")

#: complex amplitudes (9) and their conjugates, as independent symbols
phi1, phi1c, phi2, phi2c = sp.symbols("varphi_1 \\bar{\\varphi}_1 varphi_2 \\bar{\\varphi}_2")

#: the names of φ₂, φ̄₂ as functions of the time scales (T₀, T₁) of the multiple-scale expansion (27)–(28)
#: and of Φ̄(T₁) of (31)–(33), in LaTeX, so that ERRATA.md prints them as the paper writes them
PHI2, PHI2C, PHIC = "varphi_2", "\\bar{\\varphi}_2", "\\bar{\\Phi}"

PARAMS = (eps, sigma, beta, k, lam, A)

#: β̄ = εβ (17)–(20) and η (8)
beta_bar = eps * beta
eta = (1 + eps * sigma) / (1 + eps) + beta * (1 + eps)

_SWAP = {phi1: phi1c, phi1c: phi1, phi2: phi2c, phi2c: phi2, E: 1 / E}


def conj(expr: sp.Expr) -> sp.Expr:
    """Complex conjugate of ``expr``: parameters real, φ ↔ φ̄, E = e^{iτ} ↦ 1/E, i ↦ −i."""
    return sp.sympify(expr).xreplace(_SWAP).xreplace({sp.I: -sp.I})
