"""Complex amplitudes (9), the exact slow-flow system (10) and the averaged system (11).

The averaged system (11), with the coefficients c_ij of Appendix B, reads

    φ₁' = −c₁₁ φ₁ + c₁₂ φ₂ + εA/2,
    φ₂' = c₂₁ φ₁ − (c₂₂ + c₂₃) φ₂ + c₂₄ |φ₂|² φ₂ + εA/2,

where the prime is d/dτ on the slow scale. As a real system the state is
``y = (Re φ₁, Im φ₁, Re φ₂, Im φ₂)``.

Errata (see ERRATA.md): the printed (10) has three sign slips —
``φ₁ + φ̄₁e^{−2iτ}`` for ``φ₁ − φ̄₁e^{−2iτ}``, ``(1 − e^{−2iτ})`` for
``(1 + e^{−2iτ})`` in the forcing, and ``(φ₂e^{iτ} + φ̄₂e^{−iτ})³`` for
``(φ₂e^{iτ} − φ̄₂e^{−iτ})³``. The first two average out; the third, averaged,
would give (11) with k → −k. (11) as printed is correct, so the slips have no
effect downstream. :func:`exact_slow_flow_rhs` follows the derivation from (8)
and (9).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.params import Params, require

__all__ = [
    "Coefficients",
    "coefficients",
    "complex_amplitudes",
    "exact_slow_flow_rhs",
    "averaged_rhs_complex",
    "averaged_rhs_real",
    "to_real",
    "to_complex",
    "period_average",
]


@dataclass(frozen=True)
class Coefficients:
    """Coefficients c_ij of (11) and (22), Appendix B (complex numbers)."""

    c11: complex
    c12: complex
    c21: complex
    c22: complex
    c23: complex
    c24: complex


def coefficients(p: Params) -> Coefficients:
    """Appendix B.

    c₁₁ = iε(1−σ)/(2(1+ε)), c₁₂ = iε(1+εσ)/(2(1+ε)), c₂₁ = i(1+εσ)/(2(1+ε)),
    c₂₂ = λ(1+ε)/2, c₂₃ = (i/2)((1−ε²σ)/(1+ε) − εβ(1+ε)) = (i/2)(1 − εη),
    c₂₄ = 3ki(1+ε)/8.
    """
    e, s = p.eps, p.sigma
    return Coefficients(
        c11=1j * e * (1.0 - s) / (2.0 * (1.0 + e)),
        c12=1j * e * (1.0 + e * s) / (2.0 * (1.0 + e)),
        c21=1j * (1.0 + e * s) / (2.0 * (1.0 + e)),
        c22=complex(p.lam * (1.0 + e) / 2.0),
        c23=0.5j * ((1.0 - e * e * s) / (1.0 + e) - e * p.beta * (1.0 + e)),
        c24=3j * p.k * (1.0 + e) / 8.0,
    )


def complex_amplitudes(tau, X, w, dX, dw):
    """Complex amplitudes (9): φ₁ = (Ẋ + iX)e^{−iτ}, φ₂ = (ẇ + iw)e^{−iτ}."""
    rot = np.exp(-1j * np.asarray(tau))
    return (np.asarray(dX) + 1j * np.asarray(X)) * rot, (np.asarray(dw) + 1j * np.asarray(w)) * rot


def exact_slow_flow_rhs(t: float, phi, p: Params) -> np.ndarray:
    """The exact (non-averaged) slow flow (10), as derived from (8) with (9).

    ``phi = (φ₁, φ₂)`` complex. Equivalent to (8): integrating it and mapping back
    with (9) reproduces the solution of (8). The printed (10) differs by sign
    slips listed in the module docstring.
    """
    phi1, phi2 = phi
    e, s = p.eps, p.sigma
    a = (1.0 + e * s) / (1.0 + e)
    r = np.exp(-2j * t)
    forcing = 0.5 * e * p.A * (1.0 + r)
    dphi1 = (
        -0.5j * e * (1.0 - s) / (1.0 + e) * (phi1 - np.conj(phi1) * r)
        + 0.5j * e * a * (phi2 - np.conj(phi2) * r)
        + forcing
    )
    cube = (phi2 * np.exp(1j * t) - np.conj(phi2) * np.exp(-1j * t)) ** 3 * np.exp(-1j * t)
    dphi2 = (
        -0.5j * (1.0 - e * p.eta) * (phi2 - np.conj(phi2) * r)
        - 0.5 * p.lam * (1.0 + e) * (phi2 + np.conj(phi2) * r)
        + 0.5j * a * (phi1 - np.conj(phi1) * r)
        - 1j * p.k * (1.0 + e) / 8.0 * cube
        + forcing
    )
    return np.array([dphi1, dphi2])


def averaged_rhs_complex(t: float, phi, p: Params, c: Coefficients | None = None) -> np.ndarray:
    """Averaged system (11) for ``phi = (φ₁, φ₂)`` (complex); autonomous, ``t`` unused."""
    c = coefficients(p) if c is None else c
    phi1, phi2 = phi
    f = 0.5 * p.eps * p.A
    dphi1 = -c.c11 * phi1 + c.c12 * phi2 + f
    dphi2 = c.c21 * phi1 - (c.c22 + c.c23) * phi2 + c.c24 * (phi2 * np.conj(phi2)) * phi2 + f
    return np.array([dphi1, dphi2])


def to_real(phi) -> np.ndarray:
    """(φ₁, φ₂) → (Re φ₁, Im φ₁, Re φ₂, Im φ₂)."""
    phi1, phi2 = phi
    return np.array([np.real(phi1), np.imag(phi1), np.real(phi2), np.imag(phi2)])


def to_complex(y) -> np.ndarray:
    """(Re φ₁, Im φ₁, Re φ₂, Im φ₂) → (φ₁, φ₂)."""
    return np.array([y[0] + 1j * y[1], y[2] + 1j * y[3]])


def averaged_rhs_real(t: float, y, p: Params) -> np.ndarray:
    """Averaged system (11) as the real 4-D system in (Re φ₁, Im φ₁, Re φ₂, Im φ₂)."""
    return to_real(averaged_rhs_complex(t, to_complex(y), p))


def period_average(tau, z, samples_per_period: int, stride: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Moving mean of ``z`` over one forcing period 2π of τ: the averaging that takes (10) to (11).

    ``z`` is sampled uniformly with ``samples_per_period`` samples per period (e.g. φ₁, φ₂ of (9)
    from :meth:`~sloshrom.full.simulation.SimulationResult.phi`). The mean over any window of one whole
    period removes the e^{−2iτ}, e^{−4iτ}, … terms of (10) (exactly, for harmonics below
    ``samples_per_period``), leaving the slow part that (11) describes. The window of samples
    i … i + S − 1 covers [τᵢ, τᵢ + 2π) and is assigned to its centre τᵢ + π − h/2
    (h = 2π/S). Every ``stride``-th window is returned (windows must fit: n − S + 1 of them).
    """
    tau = np.asarray(tau, dtype=float)
    z = np.asarray(z)
    S = samples_per_period
    require(
        isinstance(S, (int, np.integer)) and S >= 1,
        "samples_per_period",
        S,
        "an integer >= 1",
        "period average of (10)",
    )
    require(
        isinstance(stride, (int, np.integer)) and stride >= 1,
        "stride",
        stride,
        "an integer >= 1",
        "period average of (10)",
    )
    require(
        tau.shape == z.shape and tau.ndim == 1,
        "tau, z",
        (tau.shape, z.shape),
        "1-D arrays of equal length",
        "period average of (10)",
    )
    require(len(tau) >= S, "tau", len(tau), f"at least one whole period ({S} samples)", "period average of (10)")
    h = 2.0 * np.pi / S
    if len(tau) > 1:
        require(
            bool(np.allclose(np.diff(tau), h, rtol=1e-9, atol=1e-12)),
            "tau",
            "sampling",
            f"uniform spacing 2 pi/{S}",
            "period average of (10)",
        )
    csum = np.concatenate([np.zeros(1, dtype=z.dtype), np.cumsum(z)])
    mean = (csum[S:] - csum[:-S]) / S
    centre = tau[: len(mean)] + np.pi - 0.5 * h
    return centre[::stride], mean[::stride]
