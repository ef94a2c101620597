"""Modal masses of linear sloshing in an upright circular cylindrical tank (Fig. 2 of the paper).

Section 2.1 of the paper motivates keeping only the first sloshing mode with Dodge's result
(NASA SP-106, ch. 6 [39]; Abramson [1]) that the modal masses decrease rapidly with the mode
number. For a flat-bottomed cylinder of radius R filled to depth h, linear potential theory gives
the lateral-sloshing mass of the n-th antisymmetric mode as

    m_n / m_F = 2 tanh(ξ_n h/R) / (ξ_n (ξ_n² − 1) h/R),                         (Dodge)

with ξ_n the n-th positive zero of J₁′ (1.8412, 5.3314, 8.5363, ...), and the fixed
(non-sloshing) mass as the rest, m_0 / m_F = 1 − Σ_{n ≥ 1} m_n / m_F. For n = 1 this is Dodge's
Table 6.1 entry m_1 = m_T (d/(4.4 h)) tanh(3.68 h/d), d = 2R.

The series for m_0 is truncated at ``n_modes`` terms; its tail is bounded by
Σ_{n > n_modes} 2/(ξ_n² − 1) ≈ 2/(π² n_modes) (shallow-fill worst case, tanh x ≤ x), see
:func:`fixed_mass_tail_bound`.
"""

from __future__ import annotations

import numpy as np
from scipy.special import jnp_zeros

from .params import require

__all__ = [
    "bessel_j1p_zeros",
    "modal_mass_ratios",
    "fixed_mass_ratio",
    "fixed_mass_tail_bound",
]


def bessel_j1p_zeros(n_modes: int) -> np.ndarray:
    """The first ``n_modes`` positive zeros ξ_n of J₁′ (the antisymmetric sloshing modes, Dodge)."""
    require(
        isinstance(n_modes, (int, np.integer)) and n_modes >= 1,
        "n_modes",
        n_modes,
        "an integer >= 1",
        "Dodge's modal masses: xi_n, zeros of J1'",
    )
    return jnp_zeros(1, int(n_modes))


def _check_depth(h_over_R) -> np.ndarray:
    h = np.asarray(h_over_R, dtype=float)
    require(
        bool(np.all(np.isfinite(h)) and np.all(h > 0.0)),
        "h_over_R",
        h_over_R,
        "finite h/R > 0",
        "Dodge's modal masses: m_n/m_F divides by h/R",
    )
    return h


def modal_mass_ratios(h_over_R, n_modes: int) -> np.ndarray:
    """m_n/m_F = 2 tanh(ξ_n h/R)/(ξ_n(ξ_n² − 1) h/R) for n = 1..``n_modes`` (Dodge).

    Returns an array of shape ``(n_modes,) + shape(h_over_R)``.
    """
    h = _check_depth(h_over_R)
    xi = bessel_j1p_zeros(n_modes).reshape((-1,) + (1,) * h.ndim)
    return 2.0 * np.tanh(xi * h) / (xi * (xi * xi - 1.0) * h)


def fixed_mass_ratio(h_over_R, n_modes: int) -> np.ndarray:
    """m_0/m_F = 1 − Σ_{n=1}^{n_modes} m_n/m_F: the liquid that moves with the tank (Dodge).

    The truncation error is below :func:`fixed_mass_tail_bound` ``(n_modes)``.
    """
    return 1.0 - modal_mass_ratios(h_over_R, n_modes).sum(axis=0)


def fixed_mass_tail_bound(n_modes: int) -> float:
    """Upper bound of the omitted tail Σ_{n > n_modes} m_n/m_F, valid for every depth h/R.

    tanh x ≤ x gives m_n/m_F ≤ 2/(ξ_n² − 1). The zeros satisfy ξ_n > π(n − 1/2) (ξ₁ = 1.84 > π/2
    and ξ_n ≈ π(n + 1/4) for large n, McMahon), so for n ≥ 2, ξ_n² − 1 > π²(n − 1/2)²(1 − 4/(9π²)),
    and Σ_{n > M} 1/(n − 1/2)² < ∫_M^∞ dx/(x − 1/2)² = 1/(M − 1/2). Hence the tail is below
    2/((π² − 4/9)(M − 1/2)).
    """
    require(
        isinstance(n_modes, (int, np.integer)) and n_modes >= 1,
        "n_modes",
        n_modes,
        "an integer >= 1",
        "tail bound of the m_0 series",
    )
    return 2.0 / ((np.pi**2 - 4.0 / 9.0) * (n_modes - 0.5))
