"""Criticality of the Hopf points of the averaged system (11): the first Lyapunov coefficient l₁.

The paper locates the Hopf points of (11) by the condition (24) on the coefficients (23) of the
characteristic polynomial of the Jacobian (22), but does not say whether they are sub- or
supercritical. This module computes the first Lyapunov coefficient by Kuznetsov's invariant (projection) formula
(*Elements of Applied Bifurcation Theory*: (3.20) in the plane, (5.39) in Rⁿ):

    l₁ = (1/(2ω)) Re[⟨p, C(q,q,q̄)⟩ − 2⟨p, B(q, A⁻¹B(q,q̄))⟩ + ⟨p, B(q̄, (2iωI − A)⁻¹B(q,q))⟩],

with A the Jacobian at the equilibrium, Aq = iωq, Aᵀp = −iωp, ⟨p, q⟩ = p̄ᵀq = 1, and B, C the second
and third (symmetric, multilinear) derivatives of the vector field at the equilibrium. The value of l₁
scales with ⟨q, q⟩; the default ⟨q, q⟩ = 1/2 (:data:`Q_NORM_SQ`) makes l₁ = Re c₁/ω for the normal form
ż = iωz + c₁z|z|² in the real coordinates (Re z, Im z). l₁ < 0: the
Hopf bifurcation is supercritical (a stable cycle is born); l₁ > 0: subcritical.

For (11) the only nonlinearity is the cubic term c₂₄|φ₂|²φ₂ (Appendix B). At an equilibrium with
φ₂ = φ₂₀ ≠ 0 the shifted system has the quadratic part B(x,x) = 2c₂₄(δ²φ̄₂₀ + 2φ₂₀δδ̄) and the cubic
part C(x,x,x) = 6c₂₄δ²δ̄ (δ = x₃ + i x₄); both are used exactly
(:class:`~sloshrom.averaged.defining_systems.SlowFlowField`), no finite differences.

The general routine :func:`first_lyapunov_coefficient` takes any real Jacobian and the
(complex-multilinear) forms B, C; :func:`~sloshrom.numerics.multilinear.complexify2`,
:func:`~sloshrom.numerics.multilinear.complexify3` (importable from here too) extend real multilinear forms to
complex arguments.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.params import Params, require
from ..numerics.multilinear import complexify2, complexify3
from .defining_systems import SlowFlowField, VectorField, hopf_points_at

__all__ = [
    "complexify2",
    "complexify3",
    "Q_NORM_SQ",
    "critical_eigenvectors",
    "first_lyapunov_coefficient",
    "l1_at",
    "HopfCriticality",
    "hopf_criticality",
]


#: ⟨q, q⟩ of the critical eigenvector. l₁ scales with ⟨q, q⟩ (only its sign is invariant); with 1/2 the
#: real state x = zq + z̄q̄ of a circular oscillation has |x| = |z|, so that ż = iωz + c₁z|z|² written in
#: (Re z, Im z) has l₁ = Re c₁/ω (Kuznetsov's planar statement) and ṙ = a r³ (Guckenheimer–Holmes
#: (3.4.11), r the Euclidean radius) has l₁ = a/ω. MatCont's ⟨q, q⟩ = 1 gives twice these values.
Q_NORM_SQ = 0.5


def critical_eigenvectors(J: np.ndarray, omega: float, norm_sq: float = Q_NORM_SQ):
    """q, p with J q = iω q, Jᵀ p = −iω p, ⟨p, q⟩ = p̄ᵀq = 1 and ⟨q, q⟩ = ``norm_sq``.

    Both are the singular vectors of J − iωI for its smallest singular value (right: q; left: p),
    which is robust when ω is known only to round-off (as after Newton on a Hopf defining system).
    """
    J = np.asarray(J, dtype=float)
    n = J.shape[0]
    M = J - 1j * omega * np.eye(n)
    U, s, Vh = np.linalg.svd(M)
    q = Vh[-1].conj()
    p = U[:, -1]
    q = q * np.sqrt(norm_sq) / np.linalg.norm(q)
    p = p / np.conj(np.vdot(p, q))
    return q, p


def first_lyapunov_coefficient(J, B, C, omega: float, q=None, p=None, norm_sq: float = Q_NORM_SQ) -> float:
    """First Lyapunov coefficient l₁ of a Hopf point (Kuznetsov's formula, see module docstring).

    Parameters
    ----------
    J : (n, n) real array
        Jacobian at the equilibrium, with eigenvalues ±iω (ω > 0) and no other on the imaginary axis
        (J must be invertible: l₁ is not defined at a fold–Hopf point).
    B, C : callables
        Complex-multilinear second and third derivatives of the vector field at the equilibrium,
        ``B(u, v)``, ``C(u, v, w)`` (extend real forms with :func:`complexify2`, :func:`complexify3`).
    omega : float
        The Hopf frequency ω > 0.
    q, p : optional complex arrays
        Critical eigenvectors (computed if not given, with ⟨q, q⟩ = ``norm_sq``, ⟨p, q⟩ = 1).
    norm_sq : float
        ⟨q, q⟩; l₁ is proportional to it (see :data:`Q_NORM_SQ`), its sign is not.
    """
    J = np.asarray(J, dtype=float)
    n = J.shape[0]
    require(omega > 0.0, "omega", omega, "omega > 0", "Hopf point: eigenvalues +-i omega with omega != 0")
    if q is None or p is None:
        q, p = critical_eigenvectors(J, omega, norm_sq)
    qb = np.conj(q)
    r1 = np.linalg.solve(J.astype(complex), B(q, qb))  # A⁻¹ B(q, q̄)
    r2 = np.linalg.solve(2j * omega * np.eye(n) - J, B(q, q))  # (2iωI − A)⁻¹ B(q, q)
    val = np.vdot(p, C(q, q, qb)) - 2.0 * np.vdot(p, B(q, r1)) + np.vdot(p, B(qb, r2))
    return float(np.real(val) / (2.0 * omega))


def l1_at(vf: VectorField, y, a, omega: float) -> float:
    """l₁ (:func:`first_lyapunov_coefficient`) of the Hopf point (y, α) with frequency ω of ``vf``, with its exact
    B and C; NaN where J is singular (a fold–Hopf point, where l₁ has a pole)."""
    try:
        return first_lyapunov_coefficient(vf.jac(y, a), vf.B_at(y, a), vf.C_at(y, a), omega)
    except np.linalg.LinAlgError:
        return float("nan")


@dataclass(frozen=True)
class HopfCriticality:
    """A Hopf point of (11) at damping ``lam`` and its first Lyapunov coefficient.

    ``kind`` is "subcritical" (l₁ > 0) or "supercritical" (l₁ < 0); ``state`` is (Re φ₁, Im φ₁, Re φ₂, Im φ₂);
    ``other_eigenvalues`` are the two non-critical eigenvalues of (22); ``saddle`` is True when one of them is
    positive (γ₄ < 0 in (23): the Hopf point lies on the saddle branch between the folds, so it does not
    change the stability of a periodic response and the cycle born there is unstable whatever l₁).
    """

    lam: float
    A: float
    N: float
    omega: float
    l1: float
    kind: str
    state: np.ndarray
    other_eigenvalues: np.ndarray
    saddle: bool


def hopf_criticality(p: Params) -> list[HopfCriticality]:
    """The Hopf points of (11) at λ = p.lam (all A; ``p.A`` is not used), sorted by A, with l₁.

    Starting values are the eigenvalue route :func:`~sloshrom.averaged.hopf.hopf_points` (independent of
    (24)); each is refined by Newton on the standard Hopf defining system F = 0, Jq = iωq, q̄₀ᵀq = 1 at fixed
    λ (unknowns y, q, ω, A), and l₁ is evaluated exactly with the polynomial B, C of (11).

    Raises
    ------
    ParameterError
        k = 0 (the Jacobian (22) is the same at every fixed point: no Hopf point, (24)); λ ≤ 0 (the
        eigenvalues of (22) come in pairs ±μ, every centre would count, (22)–(23)).
    """
    require(p.k != 0.0, "k", p.k, "k != 0", "eq. (24): with k = 0 the Jacobian (22) is constant along the branch")
    require(p.lam > 0.0, "lam", p.lam, "lam > 0", "eqs. (22)-(24): at lambda = 0, gamma_1 = gamma_3 = 0")
    vf = SlowFlowField(p)
    out = []
    for u in hopf_points_at(vf, p.lam):
        n = vf.n
        y, om, A = u[:n], u[3 * n], u[3 * n + 2]
        a = (p.lam, A)
        J = vf.jac(y, a)
        l1 = first_lyapunov_coefficient(J, vf.B_at(y, a), vf.C_at(y, a), om)
        ev = np.linalg.eigvals(J)
        other = np.array(sorted(ev, key=lambda m: abs(abs(m.imag) - om) + abs(m.real))[2:])
        out.append(
            HopfCriticality(
                lam=p.lam,
                A=float(A),
                N=float(vf.amplitude(y)),
                omega=float(om),
                l1=l1,
                kind="subcritical" if l1 > 0 else "supercritical",
                state=y.copy(),
                other_eigenvalues=other,
                saddle=bool(np.any(other.real > 0)),
            )
        )
    return sorted(out, key=lambda h: h.A)
