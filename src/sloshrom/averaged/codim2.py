"""Codimension-two points on the fold and Hopf curves of a two-parameter vector field, in particular of (11).

Each is bracketed by a sign change of its test function along a continued curve
(:class:`~sloshrom.averaged.defining_systems.Curve`) and located by Newton on its own defining system (curve
system + one scalar):

* cusp: on the fold curve, ⟨w, B(v, v)⟩ = 0 (w, v left/right null vectors; the normal-form coefficient
  a = ⟨w, B(v,v)⟩/(2⟨w, v⟩) vanishes) — the paper's (17), (18);
* Bogdanov–Takens: on the fold curve, ⟨w, v⟩ = 0 (double zero eigenvalue). For (11), P(μ) = μ⁴ + γ₁μ³ +
  γ₂μ² + γ₃μ + γ₄ (23) with γ₃ = ελ(1 + εσ²)/4 > 0 for λ > 0, so there is none with λ > 0;
* fold–Hopf (zero-Hopf): on the Hopf curve, g = 0 (eigenvalues 0, ±iω);
* Bautin: on the Hopf curve, l₁ = 0 (:mod:`~sloshrom.averaged.criticality`), away from fold–Hopf points,
  where l₁ has a pole.

The turning points in λ of a Hopf curve (λ-component of the tangent = 0) give the largest damping with
Hopf points, to compare with λ_H,cr (25) (:func:`hopf_turning_points`).

Finite differences are used only for the gradients of the scalar test functions in these Newton solves
(cusp coefficient, l₁, λ-component of the tangent): the residual is evaluated exactly and only the
convergence rate depends on the Jacobian, so the located point is as accurate as the residual.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..numerics.continuation import newton, null_vector, tangent
from .criticality import l1_at
from .defining_systems import Curve, fold_system_at, hopf_system_at

__all__ = ["Codim2Point", "locate_codim2", "hopf_turning_points"]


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
    u, ok, _ = newton(
        lambda x: np.append(sys.G(x), tau(x)), lambda x: np.vstack([sys.DG(x), gfun(x)]), u, tol=1e-13, maxit=30
    )
    res = float(np.max(np.abs(np.append(sys.G(u), tau(u))))) if ok else float("inf")
    return u, ok, res


def _sign_brackets(values):
    vals = np.asarray(values, float)
    return [
        i
        for i in range(len(vals) - 1)
        if np.isfinite(vals[i]) and np.isfinite(vals[i + 1]) and vals[i] * vals[i + 1] < 0.0
    ]


def _fold_tests(sys, u):
    n = sys.vf.n
    y, a = u[:n], u[n : n + 2]
    v, w, _ = sys.vectors(u)
    cusp = w @ sys.vf.hess(y, a, v, v)
    bt = (w @ v) / (np.linalg.norm(w) * np.linalg.norm(v))
    return cusp, bt


def _record(vf, kind, u, par_i, res, omega=float("nan")):
    n = vf.n
    y = u[:n]
    return Codim2Point(
        kind=kind,
        lam=float(u[par_i]),
        A=float(u[par_i + 1]),
        N=vf.amplitude(y),
        state=y.copy(),
        omega=float(omega),
        residual=res,
    )


def _fold_codim2(curve: Curve):
    vf = curve.vf
    n = vf.n
    U = curve.u
    sys = fold_system_at(vf, U[0])
    tests = []
    for u in U:
        sys.refresh(u)
        tests.append(_fold_tests(sys, u))
    tests = np.array(tests)
    out = []
    for col, kind in ((0, "cusp"), (1, "bogdanov-takens")):
        for i in _sign_brackets(tests[:, col]):
            u = U[i] if abs(tests[i, col]) < abs(tests[i + 1, col]) else U[i + 1]
            s = fold_system_at(vf, u)
            s.refresh(u)

            def tau(x, s=s, col=col):
                return _fold_tests(s, x)[col]

            u, ok, res = _augmented_newton(s, tau, u)
            if ok:
                out.append(_record(vf, kind, u, n, res))
    return out


def _hopf_codim2(curve: Curve):
    vf = curve.vf
    n = vf.n
    U = curve.u
    dets = np.array([np.linalg.det(vf.jac(u[:n], u[3 * n + 1 :])) for u in U])
    l1 = curve.data[:, 4]
    out = []
    zh = _sign_brackets(dets)
    for i in zh:
        u = U[i] if abs(dets[i]) < abs(dets[i + 1]) else U[i + 1]
        s = hopf_system_at(vf, u)
        fs = fold_system_at(vf, np.concatenate([u[:n], u[3 * n + 1 :]]))

        def tau(x, fs=fs):
            return fs.G(np.concatenate([x[:n], x[3 * n + 1 :]]))[-1]

        def grad(x, fs=fs):
            d = fs.DG(np.concatenate([x[:n], x[3 * n + 1 :]]))[-1]  # exact gradient of g
            g = np.zeros(3 * n + 3)
            g[:n] = d[:n]
            g[3 * n + 1 :] = d[n:]
            return g

        u, ok, res = _augmented_newton(s, tau, u, grad)
        if ok:
            out.append(_record(vf, "fold-hopf", u, 3 * n + 1, res, u[3 * n]))
    for i in _sign_brackets(l1):
        if any(j == i for j in zh):  # l1 has a pole at a fold-Hopf point: not a Bautin point
            continue
        u = U[i] if abs(l1[i]) < abs(l1[i + 1]) else U[i + 1]
        s = hopf_system_at(vf, u)
        u, ok, res = _augmented_newton(s, lambda x: l1_at(vf, x[:n], x[3 * n + 1 :], x[3 * n]), u)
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
    sys = hopf_system_at(vf, U[0])
    ts = []
    t = null_vector(sys.DG(U[0]))
    if len(U) > 1 and t @ (U[1] - U[0]) < 0:
        t = -t
    for u in U:
        sys.refresh(u)
        t = tangent(sys.DG(u), t)
        ts.append(t)
    comp = np.array([t[pi] for t in ts])
    out = []
    for i in _sign_brackets(comp):
        u = U[i] if abs(comp[i]) < abs(comp[i + 1]) else U[i + 1]
        s = hopf_system_at(vf, u)
        tref = ts[i]
        u, ok, res = _augmented_newton(s, lambda x, s=s, tref=tref: tangent(s.DG(x), tref)[pi], u)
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
