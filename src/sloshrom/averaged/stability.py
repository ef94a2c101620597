"""Linear stability of the fixed points of (11): Jacobian (22), characteristic polynomial (23), Appendix C.

The Jacobian is given in two equivalent forms:

* :func:`jacobian_complex` — the matrix of (22) acting on (δ₁, δ̄₁, δ₂, δ̄₂);
* :func:`jacobian_real` — the Jacobian of the real 4-D system
  (Re φ₁, Im φ₁, Re φ₂, Im φ₂); it is similar to (22), so has the same eigenvalues.

:func:`characteristic_coefficients` gives γ₁…γ₄ of (23) as derived from (22);
:func:`paper_characteristic_coefficients` keeps Appendix C as printed, whose γ₂
has two misprints (``εσ² − 1`` for ``ε²σ − 1`` in the N² term, ``ε²σ + 1`` for
``ε²σ² + 1`` in the constant term); with it, (24) has no positive root N₀² at
the Fig. 6/8 set for any λ > 0, i.e. no Hopf point at all (the derived γ₂ gives
Hopf points for 0 < λ < λ_H,cr = 0.268).
"""

from __future__ import annotations

import numpy as np

from ..model.params import Params
from .slow_flow import coefficients

__all__ = [
    "jacobian_complex",
    "jacobian_real",
    "eigenvalues",
    "is_stable",
    "characteristic_coefficients",
    "paper_characteristic_coefficients",
]


def jacobian_complex(p: Params, phi2: complex) -> np.ndarray:
    """The matrix of the linearized system (22) at a fixed point with φ₂₀ = ``phi2``."""
    c = coefficients(p)
    N2 = abs(phi2) ** 2
    return np.array(
        [
            [-c.c11, 0, c.c12, 0],
            [0, c.c11, 0, -c.c12],
            [c.c21, 0, -(c.c22 + c.c23) + 2 * c.c24 * N2, c.c24 * phi2**2],
            [0, -c.c21, -c.c24 * np.conj(phi2) ** 2, -(c.c22 - c.c23) - 2 * c.c24 * N2],
        ],
        dtype=complex,
    )


def _mul(z):
    """Real 2×2 blocks of δ ↦ zδ (shape (..., 2, 2))."""
    z = np.asarray(z, dtype=complex)
    return np.stack([np.stack([z.real, -z.imag], -1), np.stack([z.imag, z.real], -1)], -2)


def _conjmul(z):
    """Real 2×2 blocks of δ ↦ z δ̄."""
    z = np.asarray(z, dtype=complex)
    return np.stack([np.stack([z.real, z.imag], -1), np.stack([z.imag, -z.real], -1)], -2)


def jacobian_real(p: Params, phi2) -> np.ndarray:
    """Jacobian of (11) as a real system in (Re φ₁, Im φ₁, Re φ₂, Im φ₂), at φ₂ = ``phi2``.

    ``phi2`` may be an array; the result then has shape ``phi2.shape + (4, 4)``.
    The Jacobian does not depend on φ₁ or A (they enter (11) linearly or as a constant).
    """
    c = coefficients(p)
    phi2 = np.asarray(phi2, dtype=complex)
    N2 = np.abs(phi2) ** 2
    J = np.zeros(phi2.shape + (4, 4))
    J[..., 0:2, 0:2] = _mul(-c.c11)
    J[..., 0:2, 2:4] = _mul(c.c12)
    J[..., 2:4, 0:2] = _mul(c.c21)
    J[..., 2:4, 2:4] = _mul(-(c.c22 + c.c23) + 2 * c.c24 * N2) + _conjmul(c.c24 * phi2 * phi2)
    return J


def eigenvalues(p: Params, phi2) -> np.ndarray:
    """Eigenvalues of the Jacobian (22) at φ₂₀ = ``phi2``, sorted by descending real part."""
    ev = np.linalg.eigvals(jacobian_real(p, phi2))
    order = np.argsort(-ev.real, axis=-1, kind="stable")
    return np.take_along_axis(ev, order, axis=-1)


def is_stable(p: Params, phi2) -> np.ndarray:
    """True where every eigenvalue of (22) has a negative real part (asymptotic stability)."""
    return np.all(eigenvalues(p, phi2).real < 0.0, axis=-1)


def characteristic_coefficients(p: Params, N):
    """γ₁, γ₂, γ₃, γ₄ of P(μ) = μ⁴ + γ₁μ³ + γ₂μ² + γ₃μ + γ₄ (23), derived from (22).

    Derived forms (Appendix C corrected; γ₁, γ₃, γ₄ hold as printed):

    γ₁ = λ(1+ε),
    γ₂ = (27/64)k²(1+ε)²N⁴ + (3k(1+ε)/4)((ε²σ−1)/(1+ε) + εβ(1+ε))N²
         + ¼(λ²(1+ε)² + ε²σ² + 1 + 2εβ(ε²σ−1) + ε²β²(1+ε)²),
    γ₃ = ¼ ελ(εσ² + 1),
    γ₄ = (27/256)ε²k²(1−σ)²N⁴ + (3kε²(1−σ)/16)(σ + εβ(1−σ))N²
         + (ε²/16)(λ²(1−σ)² + σ² + 2εβσ(1−σ) + ε²β²(1−σ)²).
    """
    return _gammas(p, N, printed=False)


def paper_characteristic_coefficients(p: Params, N):
    """γ₁…γ₄ exactly as printed in Appendix C (γ₂ misprinted; see module docstring)."""
    return _gammas(p, N, printed=True)


def _gammas(p: Params, N, printed: bool):
    e, s, b, k, lam = p.eps, p.sigma, p.beta, p.k, p.lam
    N = np.asarray(N, dtype=float)
    N2 = N * N
    g1 = lam * (1 + e) + 0.0 * N2
    if printed:
        n2 = (e * s**2 - 1) / (1 + e)
        const = e**2 * s + 1
    else:
        n2 = (e**2 * s - 1) / (1 + e)
        const = e**2 * s**2 + 1
    g2 = (
        27 / 64 * k**2 * (1 + e) ** 2 * N2 * N2
        + 3 * k * (1 + e) / 4 * (n2 + e * b * (1 + e)) * N2
        + 0.25 * (lam**2 * (1 + e) ** 2 + const + 2 * e * b * (e**2 * s - 1) + e**2 * b**2 * (1 + e) ** 2)
    )
    g3 = 0.25 * e * lam * (e * s**2 + 1) + 0.0 * N2
    g4 = (
        27 / 256 * e**2 * k**2 * (1 - s) ** 2 * N2 * N2
        + 3 * k * e**2 * (1 - s) / 16 * (s + e * b * (1 - s)) * N2
        + e**2 / 16 * (lam**2 * (1 - s) ** 2 + s**2 + 2 * e * b * s * (1 - s) + e**2 * b**2 * (1 - s) ** 2)
    )
    return g1, g2, g3, g4
