"""Full equations of motion: (5) in (u, v), the change of variables (7), and (8) in (X, w).

State vectors follow scipy's order ``rhs(t, y, p)``:

* (5): ``y = (u, v, u', v')``, the paper's initial conditions (u₀, v₀, u̇₀, v̇₀);
* (8): ``y = (X, w, X', w')``.

Time is the non-dimensional τ = Ωt; the forcing is εA cos τ.
"""

from __future__ import annotations

import numpy as np

from .params import Params

__all__ = ["rhs_uv", "rhs_Xw", "uv_to_Xw", "Xw_to_uv", "state_uv_to_Xw", "state_Xw_to_uv"]


def rhs_uv(t: float, y, p: Params) -> np.ndarray:
    """Right-hand side of the non-dimensional equations of motion (5).

    ü + (1 + εσ)u + ε²β(u − v) + ελ(u̇ − v̇) + εk(u − v)³ = εA cos τ,
    v̈ + εβ(v − u) + λ(v̇ − u̇) + k(v − u)³ = 0.
    """
    u, v, du, dv = y
    e = p.eps
    r = u - v
    r3 = r * r * r
    ddu = e * p.A * np.cos(t) - (1.0 + e * p.sigma) * u - e * e * p.beta * r - e * p.lam * (du - dv) - e * p.k * r3
    ddv = e * p.beta * r + p.lam * (du - dv) + p.k * r3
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
