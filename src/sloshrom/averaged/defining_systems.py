"""The averaged system (11) as a two-parameter vector field with exact derivatives, and the defining systems
of its fold and Hopf points, whose solution curves in (λ, A) :mod:`~sloshrom.averaged.continuation` traces.

The state is real and 4-D, y = (Re φ₁, Im φ₁, Re φ₂, Im φ₂) of (11), with the two parameters α = (λ, A):

* **fold** — minimally augmented system (Govaerts, *Numerical Methods for Bifurcations of Dynamical
  Equilibria*, 2000; Kuznetsov, *Elements of Applied Bifurcation Theory*, ch. 10): F(y; λ, A) = 0 and g(y, λ) = 0,
  where g is the last component of the solution of the bordered system
  [[J, b], [cᵀ, 0]] (v, g) = (0, 1); g = 0 exactly where J = F_y is singular. Its gradient is exact:
  g_z = −wᵀ J_z v with the adjoint solution w, and J_z v = B(e_z, v) uses the exact second derivative B.
  Unknowns (y, λ, A) ∈ R⁶, 5 equations. The bordering vectors b, c are reset to w, v after each step
  (the curve g = 0 does not depend on them).
* **Hopf** — standard extended system (Kuznetsov, ch. 10): F = 0, J q = iω q with q = a + ib, and the
  normalisation q̄₀ᵀq = 1 (two real equations; q₀ is reset to the current q after each step). Unknowns
  (y, a, b, ω, λ, A) ∈ R¹⁵, 14 equations; the Jacobian is exact (J, B, ∂F/∂λ, ∂F/∂A).

All derivatives of (11) are exact: the vector field is linear plus c₂₄|φ₂|²φ₂ (Appendix B), so J (this is
(22) in real coordinates, :func:`~sloshrom.averaged.stability.jacobian_real`), B and C are polynomials
(:class:`SlowFlowField`). :class:`VectorField`, :class:`FoldSystem` and :class:`HopfSystem` work for any
smooth two-parameter vector field; the tests apply them to normal forms with exact answers. The systems are
continuation problems of :mod:`sloshrom.numerics.continuation` (``G``, ``DG``, ``refresh``, ``border``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..model.params import Params
from ..numerics.continuation import solve_with_fixed
from ..numerics.multilinear import complexify2, complexify3
from .fixed_points import branch_phi1, branch_phi2
from .hopf import hopf_points
from .saddle_node import sn_points
from .slow_flow import coefficients
from .stability import jacobian_real

__all__ = [
    "VectorField",
    "SlowFlowField",
    "FoldSystem",
    "HopfSystem",
    "Curve",
    "fold_residual",
    "hopf_residual",
    "fold_system_at",
    "hopf_system_at",
    "refine_fold",
    "refine_hopf",
    "hopf_start",
    "fold_points_at",
    "hopf_points_at",
]


class VectorField:
    """A smooth vector field ẏ = f(y, α) on Rⁿ with two parameters α = (α₁, α₂).

    Parameters
    ----------
    n : int
    f, jac, jac_par : callables
        ``f(y, a)`` (n,), ``jac(y, a)`` = ∂f/∂y (n, n), ``jac_par(y, a)`` = ∂f/∂α (n, 2).
    hess : callable, optional
        ``hess(y, a, u, v)`` = D²f(y)[u, v] for real u, v. Default: central difference of ``jac`` in the
        direction u, exact up to round-off when f is a polynomial of degree ≤ 3 in y.
    third : callable, optional
        ``third(y, a, u, v, w)`` = D³f(y)[u, v, w]. Default: central difference of ``hess``.
    djac_par : callable, optional
        ``djac_par(y, a, v)`` = ((∂J/∂α₁) v, (∂J/∂α₂) v) as an (n, 2) array. Default: central differences,
        exact to round-off only when J is at most quadratic in α; it enters the curve Jacobian, hence the
        tangents and the turning points, so give it where the parameter dependence is of higher degree.
    amplitude : callable, optional
        A scalar measure of the state reported with the points (default: NaN).
    """

    def __init__(self, n, f, jac, jac_par, *, hess=None, third=None, djac_par=None, amplitude=None, h=1e-4):
        self.n = int(n)
        self.f, self.jac, self.jac_par = f, jac, jac_par
        self._h = h
        self._hess = hess
        self._third = third
        self._djac_par = djac_par
        self._amplitude = amplitude

    def hess(self, y, a, u, v):
        if self._hess is not None:
            return np.asarray(self._hess(y, a, u, v), dtype=float)
        h = self._h
        return (self.jac(y + h * u, a) - self.jac(y - h * u, a)) @ v / (2 * h)

    def third(self, y, a, u, v, w):
        if self._third is not None:
            return np.asarray(self._third(y, a, u, v, w), dtype=float)
        h = self._h
        return (self.hess(y + h * w, a, u, v) - self.hess(y - h * w, a, u, v)) / (2 * h)

    def djac_par(self, y, a, v):
        if self._djac_par is not None:
            return np.asarray(self._djac_par(y, a, v), dtype=float)
        h = self._h
        a = np.asarray(a, dtype=float)
        cols = []
        for k in range(2):
            e = np.zeros(2)
            e[k] = h
            cols.append((self.jac(y, a + e) - self.jac(y, a - e)) @ v / (2 * h))
        return np.stack(cols, axis=1)

    def hess_matrix(self, y, a, v):
        """The matrix with columns B(e_i, v) = (∂J/∂y_i) v."""
        I = np.eye(self.n)
        return np.stack([self.hess(y, a, I[i], v) for i in range(self.n)], axis=1)

    def B_at(self, y, a):
        """Complex-bilinear B of the vector field at (y, α)."""
        return complexify2(lambda u, v: self.hess(y, a, u, v))

    def C_at(self, y, a):
        """Complex-trilinear C of the vector field at (y, α)."""
        return complexify3(lambda u, v, w: self.third(y, a, u, v, w))

    def amplitude(self, y) -> float:
        return float("nan") if self._amplitude is None else float(self._amplitude(y))


class SlowFlowField(VectorField):
    """The averaged system (11) as a real vector field in y = (Re φ₁, Im φ₁, Re φ₂, Im φ₂), α = (λ, A).

    ε, σ, β, k are those of ``p``; ``p.lam`` and ``p.A`` are not used. With δ = u₃ + iu₄ (the φ₂ part of a
    direction u) and φ = y₃ + iy₄, the cubic h(φ) = c₂₄|φ|²φ of (11) (Appendix B) has the exact derivatives

    * J: Dh[u] = c₂₄(2|φ|²δ + φ²δ̄) — with the linear part this is (22) in real coordinates;
    * B: D²h[u, v] = 2c₂₄(δ_u δ_v φ̄ + φ(δ_u δ̄_v + δ̄_u δ_v));
    * C: D³h[u, v, w] = 2c₂₄(δ_u δ_v δ̄_w + δ_u δ̄_v δ_w + δ̄_u δ_v δ_w);

    λ enters only through c₂₂ = λ(1+ε)/2 (so ∂J/∂λ is constant) and A only through the forcing εA/2.
    """

    def __init__(self, p: Params):
        self.params = p
        c = coefficients(p)
        self.c24 = complex(c.c24)
        self.L0 = jacobian_real(p.replace(lam=0.0), 0.0)
        self.Llam = jacobian_real(p.replace(lam=1.0), 0.0) - self.L0  # ∂J/∂λ: c22 = λ(1+ε)/2
        self.fA = np.array([0.5 * p.eps, 0.0, 0.5 * p.eps, 0.0])  # ∂F/∂A: forcing εA/2
        super().__init__(
            4,
            self._f,
            self._jac,
            self._jac_par,
            hess=self._hess2,
            third=self._third3,
            djac_par=self._djac,
            amplitude=lambda y: math.hypot(y[2], y[3]),
        )

    def _cubic(self, y):
        phi = complex(y[2], y[3])
        h = self.c24 * abs(phi) ** 2 * phi
        return np.array([0.0, 0.0, h.real, h.imag])

    def _f(self, y, a):
        return (self.L0 + a[0] * self.Llam) @ y + self._cubic(y) + a[1] * self.fA

    def _jac(self, y, a):
        phi = complex(y[2], y[3])
        z1 = 2.0 * self.c24 * abs(phi) ** 2  # δ ↦ z1 δ
        z2 = self.c24 * phi * phi  # δ ↦ z2 δ̄
        J = self.L0 + a[0] * self.Llam
        J[2:4, 2:4] += np.array([[z1.real + z2.real, -z1.imag + z2.imag], [z1.imag + z2.imag, z1.real - z2.real]])
        return J

    def _jac_par(self, y, a):
        return np.stack([self.Llam @ y, self.fA], axis=1)

    def _djac(self, y, a, v):
        return np.stack([self.Llam @ v, np.zeros(4)], axis=1)

    def _hess2(self, y, a, u, v):
        phi = complex(y[2], y[3])
        du, dv = complex(u[2], u[3]), complex(v[2], v[3])
        h = 2.0 * self.c24 * (du * dv * phi.conjugate() + phi * (du * dv.conjugate() + du.conjugate() * dv))
        return np.array([0.0, 0.0, h.real, h.imag])

    def _third3(self, y, a, u, v, w):
        du, dv, dw = complex(u[2], u[3]), complex(v[2], v[3]), complex(w[2], w[3])
        h = 2.0 * self.c24 * (du * dv * dw.conjugate() + du * dv.conjugate() * dw + du.conjugate() * dv * dw)
        return np.array([0.0, 0.0, h.real, h.imag])

    def branch_state(self, lam: float, A: float, N: float) -> np.ndarray:
        """The fixed point of (11) with |φ₂₀| = N at (λ, A), from (13) and (12)."""
        q = self.params.replace(lam=lam, A=A)
        phi2 = complex(branch_phi2(q, N, A))
        phi1 = complex(branch_phi1(q, phi2, A))
        return np.array([phi1.real, phi1.imag, phi2.real, phi2.imag])


# --------------------------------------------------------------------------------------------------
# defining systems
# --------------------------------------------------------------------------------------------------


def _bordered(J, b, c):
    n = J.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = J
    M[:n, n] = b
    M[n, :n] = c
    e = np.zeros(n + 1)
    e[n] = 1.0
    s = np.linalg.solve(M, e)
    t = np.linalg.solve(M.T, e)
    return s[:n], t[:n], s[n]  # v, w, g


class FoldSystem:
    """Minimally augmented fold system on u = (y, α₁, α₂): (F, g)."""

    def __init__(self, vf: VectorField, b, c):
        self.vf, self.b, self.c = vf, np.asarray(b, float), np.asarray(c, float)

    def split(self, u):
        n = self.vf.n
        return u[:n], u[n : n + 2]

    def vectors(self, u):
        y, a = self.split(u)
        return _bordered(self.vf.jac(y, a), self.b, self.c)

    def G(self, u):
        y, a = self.split(u)
        v, w, g = _bordered(self.vf.jac(y, a), self.b, self.c)
        return np.append(self.vf.f(y, a), g)

    def DG(self, u):
        vf = self.vf
        n = vf.n
        y, a = self.split(u)
        J = vf.jac(y, a)
        v, w, g = _bordered(J, self.b, self.c)
        D = np.zeros((n + 1, n + 2))
        D[:n, :n] = J
        D[:n, n:] = vf.jac_par(y, a)
        D[n, :n] = -w @ vf.hess_matrix(y, a, v)
        D[n, n:] = -w @ vf.djac_par(y, a, v)
        return D

    @property
    def border(self):
        """(b, c): the bordering vectors of g (renewed by :meth:`refresh`)."""
        return self.b, self.c

    @border.setter
    def border(self, bc):
        self.b, self.c = bc

    def refresh(self, u):
        """Reset the bordering vectors to c = v/‖v‖², b = w/‖w‖² at u (module docstring)."""
        v, w, _ = self.vectors(u)
        self.c = v / (v @ v)
        self.b = w / (w @ w)


class HopfSystem:
    """Standard extended Hopf system on u = (y, a, b, ω, α₁, α₂), q = a + ib."""

    def __init__(self, vf: VectorField, q0):
        self.vf = vf
        self.q0 = np.asarray(q0, dtype=complex)

    def split(self, u):
        n = self.vf.n
        return u[:n], u[n : 2 * n], u[2 * n : 3 * n], u[3 * n], u[3 * n + 1 : 3 * n + 3]

    def G(self, u):
        y, ar, bi, om, a = self.split(u)
        J = self.vf.jac(y, a)
        a0, b0 = self.q0.real, self.q0.imag
        return np.concatenate(
            [self.vf.f(y, a), J @ ar + om * bi, J @ bi - om * ar, [a0 @ ar + b0 @ bi - 1.0, a0 @ bi - b0 @ ar]]
        )

    def DG(self, u):
        vf = self.vf
        n = vf.n
        y, ar, bi, om, a = self.split(u)
        J = vf.jac(y, a)
        I = np.eye(n)
        a0, b0 = self.q0.real, self.q0.imag
        D = np.zeros((3 * n + 2, 3 * n + 3))
        D[:n, :n] = J
        D[:n, 3 * n + 1 :] = vf.jac_par(y, a)
        D[n : 2 * n, :n] = vf.hess_matrix(y, a, ar)
        D[n : 2 * n, n : 2 * n] = J
        D[n : 2 * n, 2 * n : 3 * n] = om * I
        D[n : 2 * n, 3 * n] = bi
        D[n : 2 * n, 3 * n + 1 :] = vf.djac_par(y, a, ar)
        D[2 * n : 3 * n, :n] = vf.hess_matrix(y, a, bi)
        D[2 * n : 3 * n, n : 2 * n] = -om * I
        D[2 * n : 3 * n, 2 * n : 3 * n] = J
        D[2 * n : 3 * n, 3 * n] = -ar
        D[2 * n : 3 * n, 3 * n + 1 :] = vf.djac_par(y, a, bi)
        D[3 * n, n : 2 * n] = a0
        D[3 * n, 2 * n : 3 * n] = b0
        D[3 * n + 1, n : 2 * n] = -b0
        D[3 * n + 1, 2 * n : 3 * n] = a0
        return D

    @property
    def border(self):
        """q₀ of the normalisation q̄₀ᵀq = 1 (renewed by :meth:`refresh`)."""
        return self.q0

    @border.setter
    def border(self, q0):
        self.q0 = q0

    def refresh(self, u):
        """Reset q₀ to the current q, scaled so that q̄₀ᵀq = 1 at u."""
        _, ar, bi, _, _ = self.split(u)
        q = ar + 1j * bi
        self.q0 = q / np.vdot(q, q).real  # keeps q̄₀ᵀq = 1 at the current point


def fold_residual(vf: VectorField, y, a) -> float:
    """Smallest singular value of J, relative to its largest, at (y, α): 0 on the fold set."""
    s = np.linalg.svd(vf.jac(np.asarray(y, float), a), compute_uv=False)
    return float(s[-1] / s[0])


def hopf_residual(vf: VectorField, y, a, omega) -> float:
    """Smallest singular value of J − iωI relative to ‖J‖: 0 where ±iω are eigenvalues."""
    J = vf.jac(np.asarray(y, float), a)
    s = np.linalg.svd(J - 1j * omega * np.eye(vf.n), compute_uv=False)
    return float(s[-1] / max(1.0, np.linalg.norm(J, 2)))


def fold_system_at(vf: VectorField, u) -> FoldSystem:
    """The fold system at u = (y, α), bordered with the singular vectors of J(y, α) for its smallest singular value."""
    n = vf.n
    y, a = u[:n], u[n : n + 2]
    U, s, Vh = np.linalg.svd(vf.jac(y, a))
    return FoldSystem(vf, U[:, -1], Vh[-1])


def hopf_system_at(vf: VectorField, u) -> HopfSystem:
    """The Hopf system at u = (y, a, b, ω, α), normalised with q₀ = q/‖q‖² (q = a + ib), so that q̄₀ᵀq = 1 at u."""
    n = vf.n
    q = u[n : 2 * n] + 1j * u[2 * n : 3 * n]
    return HopfSystem(vf, q / np.vdot(q, q).real)


def refine_fold(vf: VectorField, y, a, fix_index: int = 0):
    """Newton on the fold system from an approximate fold (y, α), with α[fix_index] fixed.
    Returns u = (y, α₁, α₂) or None."""
    u = np.concatenate([np.asarray(y, float), np.asarray(a, float)])
    sys = fold_system_at(vf, u)
    u, ok, _ = solve_with_fixed(sys, u, vf.n + fix_index, u[vf.n + fix_index])
    return u if ok else None


def hopf_start(vf: VectorField, y, a):
    """u = (y, a, b, ω, α) of the Hopf extended system from an approximate Hopf point (eigenvector of the
    eigenvalue with the largest imaginary part among those closest to the imaginary axis)."""
    y = np.asarray(y, float)
    ev, V = np.linalg.eig(vf.jac(y, a))
    cand = [i for i in range(len(ev)) if ev[i].imag > 1e-12]
    i = min(cand, key=lambda j: abs(ev[j].real))
    q = V[:, i] / np.linalg.norm(V[:, i])
    return np.concatenate([y, q.real, q.imag, [ev[i].imag], np.asarray(a, float)])


def refine_hopf(vf: VectorField, u, fix_index: int = 0):
    """Newton on the Hopf extended system with α[fix_index] fixed. Returns u or None."""
    n = vf.n
    sys = hopf_system_at(vf, u)
    u, ok, _ = solve_with_fixed(sys, np.asarray(u, float), 3 * n + 1 + fix_index, u[3 * n + 1 + fix_index])
    return u if ok and u[3 * n] > 0 else None


def fold_points_at(vf: SlowFlowField, lam: float) -> list[np.ndarray]:
    """Fold points of (11) at damping ``lam`` from :func:`~sloshrom.averaged.saddle_node.sn_points`, refined
    by Newton on the fold system at fixed λ; u = (y, λ, A) each."""
    q = vf.params.replace(lam=lam)
    out = []
    for A, N in zip(*sn_points(q)):
        u = refine_fold(vf, vf.branch_state(lam, A, N), (lam, A), fix_index=0)
        if u is not None:
            out.append(u)
    return out


def hopf_points_at(vf: SlowFlowField, lam: float) -> list[np.ndarray]:
    """Hopf points of (11) at damping ``lam`` from :func:`~sloshrom.averaged.hopf.hopf_points` (eigenvalue
    route), refined by Newton on the Hopf extended system at fixed λ; u = (y, a, b, ω, λ, A) each."""
    q = vf.params.replace(lam=lam)
    out = []
    for A, N in zip(*hopf_points(q)):
        u = refine_hopf(vf, hopf_start(vf, vf.branch_state(lam, A, N), (lam, A)), fix_index=0)
        if u is not None:
            out.append(u)
    return out


@dataclass
class Curve:
    """A continued curve: ``u`` (points × unknowns of the defining system), ``kind`` "fold" or "hopf",
    ``data`` the columns (α₁, α₂, amplitude[, ω, l₁])."""

    kind: str
    u: np.ndarray
    data: np.ndarray
    vf: VectorField = field(repr=False)
