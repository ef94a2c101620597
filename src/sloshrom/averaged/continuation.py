"""Two-parameter bifurcation structure of the averaged system (11) in the plane (λ, A).

The paper obtains the fold (saddle-node) set from the discriminant (16) of the amplitude cubic (14), with
its cusp (17)–(18), and the Hopf set from the Hurwitz condition (24) on the coefficients γᵢ (23) of the
Jacobian (22), with the largest damping (25). Here both sets are computed directly, as curves in (λ, A),
by pseudo-arclength continuation of defining systems on the real 4-D state
y = (Re φ₁, Im φ₁, Re φ₂, Im φ₂) of (11) plus the two parameters (λ, A) — without (14)–(25), which the tests
then compare:

* **fold** — minimally augmented system (Govaerts, *Numerical Methods for Bifurcations of Dynamical
  Equilibria*, 2000; Kuznetsov, *Elements of Applied Bifurcation Theory*, ch. 10): F(y; λ, A) = 0 and g(y, λ) = 0, where
  g is the last component of the solution of the bordered system
  [[J, b], [cᵀ, 0]] (v, g) = (0, 1); g = 0 exactly where J = F_y is singular. Its gradient is exact:
  g_z = −wᵀ J_z v with the adjoint solution w, and J_z v = B(e_z, v) uses the exact second derivative B.
  Unknowns (y, λ, A) ∈ R⁶, 5 equations. The bordering vectors b, c are reset to w, v after each step
  (the curve g = 0 does not depend on them).
* **Hopf** — standard extended system (Kuznetsov, ch. 10): F = 0, J q = iω q with q = a + ib, and the
  normalisation q̄₀ᵀq = 1 (two real equations; q₀ is reset to the current q after each step). Unknowns
  (y, a, b, ω, λ, A) ∈ R¹⁵, 14 equations; the Jacobian is exact (J, B, ∂F/∂λ, ∂F/∂A).

All derivatives of (11) are exact: the vector field is linear plus c₂₄|φ₂|²φ₂ (Appendix B), so J (this is
(22) in real coordinates, :func:`~sloshrom.averaged.stability.jacobian_real`), B and C are polynomials
(:class:`SlowFlowField`). Finite differences are used only for the gradients of the scalar test functions
in the Newton solves of codimension-two points (cusp coefficient, l₁, λ-component of the tangent): there
the residual is evaluated exactly and only the convergence rate depends on the Jacobian, so the located
point is as accurate as the residual.

Codimension-two points, each located by Newton on its own defining system (curve system + one scalar):

* cusp: on the fold curve, ⟨w, B(v, v)⟩ = 0 (w, v left/right null vectors; the normal-form coefficient
  a = ⟨w, B(v,v)⟩/(2⟨w, v⟩) vanishes) — the paper's (17), (18);
* Bogdanov–Takens: on the fold curve, ⟨w, v⟩ = 0 (double zero eigenvalue). For (11), P(μ) = μ⁴ + γ₁μ³ +
  γ₂μ² + γ₃μ + γ₄ (23) with γ₃ = ελ(1 + εσ²)/4 > 0 for λ > 0, so there is none with λ > 0;
* fold–Hopf (zero-Hopf): on the Hopf curve, g = 0 (eigenvalues 0, ±iω);
* Bautin: on the Hopf curve, l₁ = 0 (:mod:`~sloshrom.averaged.criticality`), away from fold–Hopf points,
  where l₁ has a pole.

The turning points in λ of a Hopf curve (λ-component of the tangent = 0) give the largest damping with
Hopf points, to compare with λ_H,cr (25) (:func:`hopf_lambda_max`).

The curves are followed for λ ∈ [lam_min, lam_max], A ∈ [0, A_max]; lam_min > 0 because at λ = 0 (11) is
degenerate (γ₁ = γ₃ = 0: the eigenvalues come in pairs ±μ, so the Hopf set fills whole intervals of the
branch, and at A = 0 the lower fold meets a circle of equilibria).

The machinery (:class:`VectorField`, :func:`continue_fold`, :func:`continue_hopf`, :func:`locate_codim2`)
works for any smooth two-parameter vector field; the tests apply it to normal forms with exact answers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..model.params import Params, require
from .criticality import complexify2, complexify3, first_lyapunov_coefficient
from .fixed_points import branch_phi1, branch_phi2
from .hopf import hopf_linear_coefficient, hopf_points, lambda_hopf_critical
from .saddle_node import lambda_sn_critical, sn_exists, sn_points
from .slow_flow import coefficients
from .stability import jacobian_real

__all__ = [
    "VectorField",
    "SlowFlowField",
    "Curve",
    "BifurcationCurves",
    "Codim2Point",
    "newton",
    "fold_residual",
    "hopf_residual",
    "refine_fold",
    "refine_hopf",
    "hopf_start",
    "continue_fold",
    "continue_hopf",
    "locate_codim2",
    "hopf_turning_points",
    "bifurcation_curves",
    "codim2_points",
    "cusp_point",
    "hopf_lambda_max",
    "fold_points_at",
    "hopf_points_at",
]


# --------------------------------------------------------------------------------------------------
# vector fields
# --------------------------------------------------------------------------------------------------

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

    def __init__(self, n, f, jac, jac_par, hess=None, third=None, djac_par=None, amplitude=None, h=1e-4):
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
        self.Llam = jacobian_real(p.replace(lam=1.0), 0.0) - self.L0   # ∂J/∂λ: c22 = λ(1+ε)/2
        self.fA = np.array([0.5 * p.eps, 0.0, 0.5 * p.eps, 0.0])       # ∂F/∂A: forcing εA/2
        super().__init__(4, self._f, self._jac, self._jac_par, hess=self._hess2, third=self._third3,
                         djac_par=self._djac, amplitude=lambda y: math.hypot(y[2], y[3]))

    def _cubic(self, y):
        phi = complex(y[2], y[3])
        h = self.c24 * abs(phi) ** 2 * phi
        return np.array([0.0, 0.0, h.real, h.imag])

    def _f(self, y, a):
        return (self.L0 + a[0] * self.Llam) @ y + self._cubic(y) + a[1] * self.fA

    def _jac(self, y, a):
        phi = complex(y[2], y[3])
        z1 = 2.0 * self.c24 * abs(phi) ** 2      # δ ↦ z1 δ
        z2 = self.c24 * phi * phi                # δ ↦ z2 δ̄
        J = self.L0 + a[0] * self.Llam
        J[2:4, 2:4] += np.array([[z1.real + z2.real, -z1.imag + z2.imag],
                                 [z1.imag + z2.imag, z1.real - z2.real]])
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
    return s[:n], t[:n], s[n]          # v, w, g


class _FoldSystem:
    """Minimally augmented fold system on u = (y, α₁, α₂): (F, g)."""

    def __init__(self, vf: VectorField, b, c):
        self.vf, self.b, self.c = vf, np.asarray(b, float), np.asarray(c, float)

    def split(self, u):
        n = self.vf.n
        return u[:n], u[n:n + 2]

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

    def refresh(self, u):
        v, w, _ = self.vectors(u)
        self.c = v / (v @ v)
        self.b = w / (w @ w)


class _HopfSystem:
    """Standard extended Hopf system on u = (y, a, b, ω, α₁, α₂), q = a + ib."""

    def __init__(self, vf: VectorField, q0):
        self.vf = vf
        self.q0 = np.asarray(q0, dtype=complex)

    def split(self, u):
        n = self.vf.n
        return u[:n], u[n:2 * n], u[2 * n:3 * n], u[3 * n], u[3 * n + 1:3 * n + 3]

    def G(self, u):
        y, ar, bi, om, a = self.split(u)
        J = self.vf.jac(y, a)
        a0, b0 = self.q0.real, self.q0.imag
        return np.concatenate([self.vf.f(y, a), J @ ar + om * bi, J @ bi - om * ar,
                               [a0 @ ar + b0 @ bi - 1.0, a0 @ bi - b0 @ ar]])

    def DG(self, u):
        vf = self.vf
        n = vf.n
        y, ar, bi, om, a = self.split(u)
        J = vf.jac(y, a)
        I = np.eye(n)
        a0, b0 = self.q0.real, self.q0.imag
        D = np.zeros((3 * n + 2, 3 * n + 3))
        D[:n, :n] = J
        D[:n, 3 * n + 1:] = vf.jac_par(y, a)
        D[n:2 * n, :n] = vf.hess_matrix(y, a, ar)
        D[n:2 * n, n:2 * n] = J
        D[n:2 * n, 2 * n:3 * n] = om * I
        D[n:2 * n, 3 * n] = bi
        D[n:2 * n, 3 * n + 1:] = vf.djac_par(y, a, ar)
        D[2 * n:3 * n, :n] = vf.hess_matrix(y, a, bi)
        D[2 * n:3 * n, n:2 * n] = -om * I
        D[2 * n:3 * n, 2 * n:3 * n] = J
        D[2 * n:3 * n, 3 * n] = -ar
        D[2 * n:3 * n, 3 * n + 1:] = vf.djac_par(y, a, bi)
        D[3 * n, n:2 * n] = a0
        D[3 * n, 2 * n:3 * n] = b0
        D[3 * n + 1, n:2 * n] = -b0
        D[3 * n + 1, 2 * n:3 * n] = a0
        return D

    def refresh(self, u):
        _, ar, bi, _, _ = self.split(u)
        q = ar + 1j * bi
        self.q0 = q / np.vdot(q, q).real    # keeps q̄₀ᵀq = 1 at the current point


def fold_residual(vf: VectorField, y, a) -> float:
    """Smallest singular value of J, relative to its largest, at (y, α): 0 on the fold set."""
    s = np.linalg.svd(vf.jac(np.asarray(y, float), a), compute_uv=False)
    return float(s[-1] / s[0])


def hopf_residual(vf: VectorField, y, a, omega) -> float:
    """Smallest singular value of J − iωI relative to ‖J‖: 0 where ±iω are eigenvalues."""
    J = vf.jac(np.asarray(y, float), a)
    s = np.linalg.svd(J - 1j * omega * np.eye(vf.n), compute_uv=False)
    return float(s[-1] / max(1.0, np.linalg.norm(J, 2)))


# --------------------------------------------------------------------------------------------------
# Newton and pseudo-arclength continuation
# --------------------------------------------------------------------------------------------------

def newton(H, DH, u, tol: float = 1e-12, maxit: int = 20):
    """Newton's method for H(u) = 0 (square). Returns (u, converged, iterations)."""
    u = np.array(u, dtype=float)
    for it in range(1, maxit + 1):
        r = H(u)
        if not np.all(np.isfinite(r)):
            return u, False, it
        try:
            du = np.linalg.solve(DH(u), -r)
        except np.linalg.LinAlgError:
            return u, False, it
        u = u + du
        if not np.all(np.isfinite(u)):
            return u, False, it
        if np.linalg.norm(du) <= tol * (1.0 + np.linalg.norm(u)):
            return u, True, it
    return u, False, maxit


def _tangent(D, t_prev):
    A = np.vstack([D, t_prev])
    e = np.zeros(A.shape[0])
    e[-1] = 1.0
    t = np.linalg.solve(A, e)
    return t / np.linalg.norm(t)


def _null_tangent(D):
    _, _, Vh = np.linalg.svd(D)
    return Vh[-1]


def _fix(sys, u, index, value, tol=1e-13):
    """Newton on the curve system with u[index] = value."""
    e = np.zeros(len(u))
    e[index] = 1.0
    return newton(lambda v: np.append(sys.G(v), v[index] - value),
                  lambda v: np.vstack([sys.DG(v), e]), u, tol=tol)


def _trace(sys, u0, t0, box, h0, hmin, hmax, max_steps):
    """Pseudo-arclength continuation of sys.G(u) = 0 from u0 in the direction t0 until it leaves ``box``
    (list of (index, lo, hi)), closes, or the step falls below hmin. Returns the list of points."""
    us = [u0.copy()]
    u, t, h = u0.copy(), t0 / np.linalg.norm(t0), h0
    for _ in range(max_steps):
        while True:
            up = u + h * t
            tt = t.copy()
            v, ok, it = newton(lambda x: np.append(sys.G(x), tt @ (x - up)),
                               lambda x: np.vstack([sys.DG(x), tt]), up, tol=1e-11, maxit=8)
            if ok and np.linalg.norm(v - up) < 0.5 * h + 1e-12:
                tn = _tangent(sys.DG(v), t)
                # reject a step whose tangent turns too much (it may have jumped to another branch)
                if tn @ t > 0.9:
                    break
            h *= 0.5
            if h < hmin:
                return us
        # leaving the box: land exactly on the boundary crossed first
        crossing = None
        for idx, lo, hi in box:
            for bound, out in ((lo, v[idx] < lo), (hi, v[idx] > hi)):
                if out:
                    s = (bound - u[idx]) / (v[idx] - u[idx])
                    if crossing is None or s < crossing[0]:
                        crossing = (s, idx, bound)
        if crossing is not None:
            s, idx, bound = crossing
            w, ok, _ = _fix(sys, u + s * (v - u), idx, bound)
            if ok:
                us.append(w)
            return us
        us.append(v.copy())
        sys.refresh(v)
        t = _tangent(sys.DG(v), t)
        u = v
        if len(us) > 5 and np.linalg.norm(u - u0) < h:
            us.append(u0.copy())          # closed curve
            return us
        if it <= 3:
            h = min(1.5 * h, hmax)
    return us


@dataclass
class Curve:
    """A continued curve: ``u`` (points × unknowns of the defining system), ``kind`` "fold" or "hopf",
    ``data`` the columns (α₁, α₂, amplitude[, ω, l₁])."""

    kind: str
    u: np.ndarray
    data: np.ndarray
    vf: VectorField = field(repr=False)


def _par_index(vf, kind):
    return vf.n if kind == "fold" else 3 * vf.n + 1


def _box(vf, kind, par_box):
    i = _par_index(vf, kind)
    return [(i, par_box[0][0], par_box[0][1]), (i + 1, par_box[1][0], par_box[1][1])]


def _run_both_ways(sys, u0, box, h0, hmin, hmax, max_steps):
    t0 = _null_tangent(sys.DG(u0))
    b0, c0 = (sys.b.copy(), sys.c.copy()) if hasattr(sys, "b") else (sys.q0.copy(), None)
    fwd = _trace(sys, u0, t0, box, h0, hmin, hmax, max_steps)
    if hasattr(sys, "b"):
        sys.b, sys.c = b0, c0
    else:
        sys.q0 = b0
    if len(fwd) > 6 and np.linalg.norm(fwd[-1] - u0) < 1e-14:
        return np.array(fwd)              # closed
    bwd = _trace(sys, u0, -t0, box, h0, hmin, hmax, max_steps)
    return np.array(bwd[::-1] + fwd[1:])


def _fold_sys_at(vf, u):
    n = vf.n
    y, a = u[:n], u[n:n + 2]
    U, s, Vh = np.linalg.svd(vf.jac(y, a))
    return _FoldSystem(vf, U[:, -1], Vh[-1])


def refine_fold(vf: VectorField, y, a, fix_index: int = 0):
    """Newton on the fold system from an approximate fold (y, α), with α[fix_index] fixed.
    Returns u = (y, α₁, α₂) or None."""
    u = np.concatenate([np.asarray(y, float), np.asarray(a, float)])
    sys = _fold_sys_at(vf, u)
    u, ok, _ = _fix(sys, u, vf.n + fix_index, u[vf.n + fix_index])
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
    q = u[n:2 * n] + 1j * u[2 * n:3 * n]
    sys = _HopfSystem(vf, q / np.vdot(q, q).real)
    u, ok, _ = _fix(sys, np.asarray(u, float), 3 * n + 1 + fix_index, u[3 * n + 1 + fix_index])
    return u if ok and u[3 * n] > 0 else None


def _fold_columns(vf, U):
    n = vf.n
    return np.array([[u[n], u[n + 1], vf.amplitude(u[:n])] for u in U])


def _l1_at(vf, y, a, om):
    try:
        return first_lyapunov_coefficient(vf.jac(y, a), vf.B_at(y, a), vf.C_at(y, a), om)
    except np.linalg.LinAlgError:
        return float("nan")


def _hopf_columns(vf, U):
    n = vf.n
    rows = []
    for u in U:
        y, om, a = u[:n], u[3 * n], u[3 * n + 1:]
        rows.append([a[0], a[1], vf.amplitude(y), om, _l1_at(vf, y, a, om)])
    return np.array(rows)


def continue_fold(vf: VectorField, u0, par_box, h0=0.01, hmin=1e-9, hmax=0.05, max_steps=5000) -> Curve:
    """Continue the fold curve through the fold point u0 = (y, α₁, α₂) (e.g. from :func:`refine_fold`) in
    both directions until it leaves ``par_box`` = ((α₁ lo, hi), (α₂ lo, hi)); passes through cusps."""
    sys = _fold_sys_at(vf, u0)
    U = _run_both_ways(sys, np.asarray(u0, float), _box(vf, "fold", par_box), h0, hmin, hmax, max_steps)
    return Curve("fold", U, _fold_columns(vf, U), vf)


def continue_hopf(vf: VectorField, u0, par_box, h0=0.01, hmin=1e-9, hmax=0.05, max_steps=5000) -> Curve:
    """Continue the Hopf curve through u0 = (y, a, b, ω, α₁, α₂) (from :func:`hopf_start`/:func:`refine_hopf`)
    in both directions until it leaves ``par_box``."""
    n = vf.n
    q = u0[n:2 * n] + 1j * u0[2 * n:3 * n]
    sys = _HopfSystem(vf, q / np.vdot(q, q).real)
    U = _run_both_ways(sys, np.asarray(u0, float), _box(vf, "hopf", par_box), h0, hmin, hmax, max_steps)
    return Curve("hopf", U, _hopf_columns(vf, U), vf)


# --------------------------------------------------------------------------------------------------
# codimension-two points
# --------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Codim2Point:
    """A codimension-two point: ``kind`` in {"cusp", "bautin", "fold-hopf", "bogdanov-takens"} (or
    "hopf-lambda-turn" for a turning point of a Hopf curve in the first parameter); ``lam``, ``A`` the two
    parameters (for (11): λ, A), ``N`` the amplitude (|φ₂₀| for (11)), ``state`` the equilibrium,
    ``omega`` the Hopf frequency (Hopf curve points), ``residual`` the max-norm of the defining system."""

    kind: str
    lam: float
    A: float
    N: float
    state: np.ndarray = field(repr=False)
    omega: float = float("nan")
    residual: float = float("nan")


def _fd_grad(fun, u, rel=1e-6):
    g = np.zeros(len(u))
    for i in range(len(u)):
        h = rel * max(1.0, abs(u[i]))
        e = np.zeros(len(u))
        e[i] = h
        g[i] = (fun(u + e) - fun(u - e)) / (2 * h)
    return g


def _augmented_newton(sys, tau, u, grad=None):
    """Newton on (sys.G, τ) = 0; the gradient of τ by central differences unless given."""
    gfun = grad if grad is not None else (lambda x: _fd_grad(tau, x))
    u, ok, _ = newton(lambda x: np.append(sys.G(x), tau(x)),
                      lambda x: np.vstack([sys.DG(x), gfun(x)]), u, tol=1e-13, maxit=30)
    res = float(np.max(np.abs(np.append(sys.G(u), tau(u))))) if ok else float("inf")
    return u, ok, res


def _sign_brackets(values):
    vals = np.asarray(values, float)
    return [i for i in range(len(vals) - 1)
            if np.isfinite(vals[i]) and np.isfinite(vals[i + 1]) and vals[i] * vals[i + 1] < 0.0]


def _fold_tests(sys, u):
    n = sys.vf.n
    y, a = u[:n], u[n:n + 2]
    v, w, _ = sys.vectors(u)
    cusp = w @ sys.vf.hess(y, a, v, v)
    bt = (w @ v) / (np.linalg.norm(w) * np.linalg.norm(v))
    return cusp, bt


def _record(vf, kind, u, par_i, res, omega=float("nan")):
    n = vf.n
    y = u[:n]
    return Codim2Point(kind=kind, lam=float(u[par_i]), A=float(u[par_i + 1]), N=vf.amplitude(y), state=y.copy(),
                       omega=float(omega), residual=res)


def _fold_codim2(curve: Curve):
    vf = curve.vf
    n = vf.n
    U = curve.u
    sys = _fold_sys_at(vf, U[0])
    tests = []
    for u in U:
        sys.refresh(u)
        tests.append(_fold_tests(sys, u))
    tests = np.array(tests)
    out = []
    for col, kind in ((0, "cusp"), (1, "bogdanov-takens")):
        for i in _sign_brackets(tests[:, col]):
            u = U[i] if abs(tests[i, col]) < abs(tests[i + 1, col]) else U[i + 1]
            s = _fold_sys_at(vf, u)
            s.refresh(u)
            tau = (lambda x, s=s, col=col: _fold_tests(s, x)[col])
            u, ok, res = _augmented_newton(s, tau, u)
            if ok:
                out.append(_record(vf, kind, u, n, res))
    return out


def _hopf_sys_at(vf, u):
    n = vf.n
    q = u[n:2 * n] + 1j * u[2 * n:3 * n]
    return _HopfSystem(vf, q / np.vdot(q, q).real)


def _hopf_codim2(curve: Curve):
    vf = curve.vf
    n = vf.n
    U = curve.u
    dets = np.array([np.linalg.det(vf.jac(u[:n], u[3 * n + 1:])) for u in U])
    l1 = curve.data[:, 4]
    out = []
    zh = _sign_brackets(dets)
    for i in zh:
        u = U[i] if abs(dets[i]) < abs(dets[i + 1]) else U[i + 1]
        s = _hopf_sys_at(vf, u)
        fs = _fold_sys_at(vf, np.concatenate([u[:n], u[3 * n + 1:]]))

        def tau(x, fs=fs):
            return fs.G(np.concatenate([x[:n], x[3 * n + 1:]]))[-1]

        def grad(x, fs=fs):
            d = fs.DG(np.concatenate([x[:n], x[3 * n + 1:]]))[-1]     # exact gradient of g
            g = np.zeros(3 * n + 3)
            g[:n] = d[:n]
            g[3 * n + 1:] = d[n:]
            return g

        u, ok, res = _augmented_newton(s, tau, u, grad)
        if ok:
            out.append(_record(vf, "fold-hopf", u, 3 * n + 1, res, u[3 * n]))
    for i in _sign_brackets(l1):
        if any(j == i for j in zh):          # l1 has a pole at a fold-Hopf point: not a Bautin point
            continue
        u = U[i] if abs(l1[i]) < abs(l1[i + 1]) else U[i + 1]
        s = _hopf_sys_at(vf, u)
        u, ok, res = _augmented_newton(s, lambda x: _l1_at(vf, x[:n], x[3 * n + 1:], x[3 * n]), u)
        if ok:
            out.append(_record(vf, "bautin", u, 3 * n + 1, res, u[3 * n]))
    return out


def hopf_turning_points(curve: Curve, index: int = 0) -> list[Codim2Point]:
    """Turning points of a Hopf curve in parameter ``index`` (0: α₁ = λ for (11)): the zeros of that
    component of the tangent, each solved by Newton on (Hopf extended system, t_index = 0)."""
    vf = curve.vf
    n = vf.n
    U = curve.u
    pi = 3 * n + 1 + index
    sys = _hopf_sys_at(vf, U[0])
    ts = []
    t = _null_tangent(sys.DG(U[0]))
    if len(U) > 1 and t @ (U[1] - U[0]) < 0:
        t = -t
    for u in U:
        sys.refresh(u)
        t = _tangent(sys.DG(u), t)
        ts.append(t)
    comp = np.array([t[pi] for t in ts])
    out = []
    for i in _sign_brackets(comp):
        u = U[i] if abs(comp[i]) < abs(comp[i + 1]) else U[i + 1]
        s = _hopf_sys_at(vf, u)
        tref = ts[i]
        u, ok, res = _augmented_newton(s, lambda x, s=s, tref=tref: _tangent(s.DG(x), tref)[pi], u)
        if ok:
            out.append(_record(vf, "hopf-lambda-turn", u, 3 * n + 1, res, u[3 * n]))
    return out


def _dedupe(points, tol=1e-7):
    out = []
    for q in points:
        if not any(o.kind == q.kind and abs(o.lam - q.lam) < tol and abs(o.A - q.A) < tol for o in out):
            out.append(q)
    return out


def locate_codim2(fold_curves, hopf_curves) -> list[Codim2Point]:
    """Cusp and Bogdanov–Takens points on the fold curves, fold–Hopf and Bautin points on the Hopf curves,
    bracketed by sign changes of their test functions along the curves and solved by Newton on their own
    defining systems (module docstring)."""
    pts = []
    for c in fold_curves:
        pts += _fold_codim2(c)
    for c in hopf_curves:
        pts += _hopf_codim2(c)
    return _dedupe(pts)


# --------------------------------------------------------------------------------------------------
# the averaged system (11)
# --------------------------------------------------------------------------------------------------

@dataclass
class BifurcationCurves:
    """Fold and Hopf curves of (11) in (λ, A) at fixed (ε, σ, β, k).

    ``fold``: list of arrays with columns (λ, A, N₀); ``hopf``: list of arrays with columns
    (λ, A, N₀, ω, l₁). ``fold_curves``/``hopf_curves`` keep the full continuation data (:class:`Curve`).
    """

    params: Params
    fold: list
    hopf: list
    fold_curves: list = field(repr=False)
    hopf_curves: list = field(repr=False)
    lam_range: tuple
    A_max: float

    def fold_at(self, lam: float) -> np.ndarray:
        """(A, N₀) of the fold points on the continued curves at damping ``lam`` (Newton at fixed λ from the
        bracketing curve points), sorted by A."""
        return _points_at(self.fold_curves, lam, "fold")

    def hopf_at(self, lam: float) -> np.ndarray:
        """(A, N₀) of the Hopf points on the continued curves at damping ``lam``, sorted by A."""
        return _points_at(self.hopf_curves, lam, "hopf")


def _points_at(curves, lam, kind):
    rows = []
    for c in curves:
        vf = c.vf
        pi = _par_index(vf, kind)
        L = c.u[:, pi]
        for i in range(len(L) - 1):
            if (L[i] - lam) * (L[i + 1] - lam) <= 0.0 and L[i] != L[i + 1]:
                s = (lam - L[i]) / (L[i + 1] - L[i])
                u = c.u[i] + s * (c.u[i + 1] - c.u[i])
                sys = _fold_sys_at(vf, u) if kind == "fold" else _hopf_sys_at(vf, u)
                u, ok, _ = _fix(sys, u, pi, lam)
                if ok:
                    rows.append((u[pi + 1], vf.amplitude(u[:vf.n])))
    out = []
    for a, n in sorted(rows):          # a λ equal to a stored point is bracketed by two segments
        if not out or abs(a - out[-1][0]) > 1e-10 * (1.0 + abs(a)) or abs(n - out[-1][1]) > 1e-10 * (1.0 + abs(n)):
            out.append((a, n))
    return np.array(out).reshape(-1, 2)


def _require_nonlinear(p: Params, what: str):
    require(p.k != 0.0, "k", p.k, "k != 0",
            f"eqs. (14), (24): with k = 0, (11) is linear and has no {what}")
    require(p.sigma != 1.0, "sigma", p.sigma, "sigma != 1",
            "eqs. (13)-(14), Appendix A: the fixed-point branch divides by 1 - sigma")


def _on_curves(curves, kind, lam, A, tol=1e-7):
    """Whether (λ, A) is a point of one of ``curves`` (Newton at fixed λ from the bracketing points)."""
    pts = _points_at(curves, lam, kind)
    return bool(np.any(np.abs(pts[:, 0] - A) <= tol * (1.0 + abs(A))))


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


def bifurcation_curves(p: Params, lam_max: float = 1.0, A_max: float = 5.0, lam_min: float = 1e-3,
                       h_max: float = 0.05) -> BifurcationCurves:
    """Fold and Hopf curves of the averaged system (11) in the plane (λ, A), λ ∈ [lam_min, lam_max],
    A ∈ [0, A_max], at the ε, σ, β, k of ``p`` (``p.lam``, ``p.A`` are not used).

    Fold curve: minimally augmented system (F = 0, g = 0); Hopf curve: standard extended system
    (F = 0, Jq = iωq, q̄₀ᵀq = 1); module docstring. Starting points: the numerical fold points
    :func:`~sloshrom.averaged.saddle_node.sn_points` at λ = λ_SN,cr (17)/2 and the Hopf points
    :func:`~sloshrom.averaged.hopf.hopf_points` at λ = λ_H,cr (25)/2 (capped at lam_max), refined by
    Newton; each curve is followed both ways with adaptive pseudo-arclength steps (through the cusp, where
    the two fold branches meet, and through the λ-turning point of the Hopf curve) until it leaves the box.
    A start already on a traced curve is skipped.

    Raises
    ------
    ParameterError
        k = 0 or σ = 1 ((14), (24): no fold and no Hopf point); an empty or invalid box.
    """
    _require_nonlinear(p, "fold or Hopf point")
    require(0.0 < lam_min < lam_max, "lam_min, lam_max", (lam_min, lam_max), "0 < lam_min < lam_max",
            "continuation box in lambda (eq. (22): lambda = 0 is degenerate)")
    require(A_max > 0.0, "A_max", A_max, "A_max > 0", "continuation box in A (eq. (6): A >= 0)")
    vf = SlowFlowField(p)
    box = ((lam_min, lam_max), (0.0, A_max))
    folds, hopfs = [], []
    if sn_exists(p.replace(lam=0.0)):
        lam0 = min(0.5 * lambda_sn_critical(p), 0.5 * (lam_min + lam_max))
        for u in fold_points_at(vf, lam0):
            if u[5] > A_max or _on_curves(folds, "fold", u[4], u[5]):
                continue
            folds.append(continue_fold(vf, u, box, hmax=h_max))
    # (24): Hopf points exist (for 0 < lambda < (25)) only where k*u < 0; elsewhere there is no Hopf curve
    lam0 = (min(0.5 * lambda_hopf_critical(p), 0.5 * (lam_min + lam_max))
            if p.k != 0.0 and p.k * hopf_linear_coefficient(p) < 0.0 else 0.0)
    if lam0 > 0.0:
        for u in hopf_points_at(vf, lam0):
            if u[14] > A_max or _on_curves(hopfs, "hopf", u[13], u[14]):
                continue
            hopfs.append(continue_hopf(vf, u, box, hmax=h_max))
    return BifurcationCurves(params=p, fold=[c.data for c in folds], hopf=[c.data for c in hopfs],
                             fold_curves=folds, hopf_curves=hopfs, lam_range=(lam_min, lam_max), A_max=A_max)


def codim2_points(p: Params, curves: BifurcationCurves | None = None, **kw) -> list[Codim2Point]:
    """Codimension-two points of (11) on the curves of :func:`bifurcation_curves` (computed with ``kw`` if not
    given): cusp ((17), (18)), Bautin (l₁ = 0), fold–Hopf (0, ±iω), Bogdanov–Takens (none for λ > 0, since
    γ₃ of (23) is ελ(1+εσ²)/4 > 0), each solved by Newton on its own defining system to ~1e-13.
    Sorted by (kind, λ)."""
    curves = bifurcation_curves(p, **kw) if curves is None else curves
    pts = locate_codim2(curves.fold_curves, curves.hopf_curves)
    return sorted(pts, key=lambda q: (q.kind, q.lam))


def cusp_point(p: Params, curves: BifurcationCurves | None = None, **kw) -> Codim2Point:
    """The cusp of the fold curve of (11), located by Newton on (F = 0, g = 0, ⟨w, B(v, v)⟩ = 0); compare
    (17), (18).

    Raises
    ------
    ParameterError
        no fold for any λ (k·(σ/(1−σ) + εβ) ≥ 0, condition (19)); the cusp outside the box (λ > lam_max
        or A > A_max, (17)-(18)).
    """
    _require_nonlinear(p, "fold")
    lambda_sn_critical(p)       # existence only (raises by (19)); the cusp itself comes from the continuation
    curves = bifurcation_curves(p, **kw) if curves is None else curves
    cusps = [q for q in locate_codim2(curves.fold_curves, []) if q.kind == "cusp"]
    require(bool(cusps), "lam_max, A_max", (curves.lam_range[1], curves.A_max),
            "a box containing the cusp of the fold curve", "eqs. (17)-(18)")
    return cusps[0]


def hopf_lambda_max(p: Params, curves: BifurcationCurves | None = None, **kw) -> Codim2Point:
    """The largest λ of the Hopf set of (11): the turning point in λ of the Hopf curves with the largest λ
    (Newton on the Hopf extended system plus t_λ = 0), to compare with λ_H,cr (25).

    Raises
    ------
    ParameterError
        no Hopf curve turns back in λ inside the box ((24), (25)).
    """
    curves = bifurcation_curves(p, **kw) if curves is None else curves
    turns = [t for c in curves.hopf_curves for t in hopf_turning_points(c, 0)]
    require(bool(turns), "lam_max", curves.lam_range[1], "a box containing the turning point of a Hopf curve",
            "eqs. (24)-(25)", "no Hopf curve turns back in lambda inside the box")
    return max(turns, key=lambda t: t.lam)
