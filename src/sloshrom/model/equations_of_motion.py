"""Full equations of motion: (5) in (u, v), the change of variables (7), and (8) in (X, w).

State vectors follow scipy's order ``rhs(t, y, p)``:

* (5): ``y = (u, v, u', v')``, the paper's initial conditions (u₀, v₀, u̇₀, v̇₀);
* (8): ``y = (X, w, X', w')``.

Time is the non-dimensional τ = Ωt; the forcing is εA cos τ.
"""

from __future__ import annotations

import numpy as np

from .params import Params

__all__ = [
    "acceleration_uv",
    "tangent_acceleration_uv",
    "rhs_uv",
    "rhs_Xw",
    "uv_to_Xw",
    "Xw_to_uv",
    "state_uv_to_Xw",
    "state_Xw_to_uv",
]


def acceleration_uv(f, u, v, du, dv, eps, sigma, beta, k, lam):
    """The accelerations (ü, v̈) of the equations of motion (5) at the state (u, v, u̇, v̇), given the
    forcing value f = εA cos τ:

    ü = f − (1 + εσ)u − ε²β(u − v) − ελ(u̇ − v̇) − εk(u − v)³,
    v̈ = εβ(u − v) + λ(u̇ − v̇) + k(u − v)³.

    Plain Python on floats: :func:`rhs_uv` calls it, and :mod:`sloshrom.full.rk4` compiles this
    same function with numba for the RK4 integrators, so the two right-hand sides of (5) are one
    source. The forcing enters as a value because the integrators take cos τ on their step grids
    each in their own way. The order of the floating-point operations is part of the contract:
    the regime maps and figures are reproduced bit for bit.
    """
    # x*x*x rather than x**3: exact same rounding in Python and compiled code, and faster there
    r = u - v
    r3 = r * r * r
    ddu = f - (1.0 + eps * sigma) * u - eps * eps * beta * r - eps * lam * (du - dv) - eps * k * r3
    ddv = eps * beta * r + lam * (du - dv) + k * r3
    return ddu, ddv


def tangent_acceleration_uv(r, a, b, da, db, eps, sigma, beta, k, lam):
    """The accelerations (ä, b̈) of the variational equation of (5) about a state with u − v = r,
    for the perturbation (a, b, ȧ, ḃ) of (u, v, u̇, v̇):

    ä = −(1 + εσ)a − ε²β(a − b) − ελ(ȧ − ḃ) − 3εk r²(a − b),
    b̈ = εβ(a − b) + λ(ȧ − ḃ) + 3k r²(a − b),

    i.e. the Jacobian of :func:`acceleration_uv` applied to the perturbation (the forcing drops out;
    the state enters only through r, since (5) is nonlinear only in u − v). Compiled by
    :mod:`sloshrom.full.rk4` for the Lyapunov-exponent tangent vector and the monodromy matrix.
    """
    q = a - b
    dq = da - db
    c3 = 3.0 * k * r * r
    dda = -(1.0 + eps * sigma) * a - eps * eps * beta * q - eps * lam * dq - eps * c3 * q
    ddb = eps * beta * q + lam * dq + c3 * q
    return dda, ddb


def rhs_uv(t: float, y, p: Params) -> np.ndarray:
    """Right-hand side of the non-dimensional equations of motion (5).

    ü + (1 + εσ)u + ε²β(u − v) + ελ(u̇ − v̇) + εk(u − v)³ = εA cos τ,
    v̈ + εβ(v − u) + λ(v̇ − u̇) + k(v − u)³ = 0.

    The accelerations are those of :func:`acceleration_uv`, the function the compiled integrators use.
    """
    u, v, du, dv = y
    e = p.eps
    ddu, ddv = acceleration_uv(e * p.A * np.cos(t), u, v, du, dv, e, p.sigma, p.beta, p.k, p.lam)
    return np.array([du, dv, ddu, ddv])


def rhs_Xw(t: float, y, p: Params) -> np.ndarray:
    """Right-hand side of the transformed equations of motion (8).

    Ẍ + (1+εσ)/(1+ε) X + ε(1+εσ)/(1+ε) w = εA cos τ,
    ẅ + (1+εσ)/(1+ε) X + εη w + (1+ε)λ ẇ + k(1+ε) w³ = εA cos τ,
    with η = (1+εσ)/(1+ε) + β(1+ε).
    """
    X, w, dX, dw = y
    e = p.eps
    a = (1.0 + e * p.sigma) / (1.0 + e)
    f = e * p.A * np.cos(t)
    ddX = f - a * X - e * a * w
    ddw = f - a * X - e * p.eta * w - (1.0 + e) * p.lam * dw - p.k * (1.0 + e) * w * w * w
    return np.array([dX, dw, ddX, ddw])


def uv_to_Xw(u, v, eps: float):
    """Change of variables (7): X = u + εv, w = u − v (also valid for velocities)."""
    return u + eps * v, u - v


def Xw_to_uv(X, w, eps: float):
    """Inverse of (7): u = (X + εw)/(1 + ε), v = (X − w)/(1 + ε)."""
    return (X + eps * w) / (1.0 + eps), (X - w) / (1.0 + eps)


def state_uv_to_Xw(y, eps: float) -> np.ndarray:
    """(u, v, u', v') → (X, w, X', w') by (7)."""
    u, v, du, dv = y
    X, w = uv_to_Xw(u, v, eps)
    dX, dw = uv_to_Xw(du, dv, eps)
    return np.array([X, w, dX, dw])


def state_Xw_to_uv(y, eps: float) -> np.ndarray:
    """(X, w, X', w') → (u, v, u', v') by the inverse of (7)."""
    X, w, dX, dw = y
    u, v = Xw_to_uv(X, w, eps)
    du, dv = Xw_to_uv(dX, dw, eps)
    return np.array([u, v, du, dv])
