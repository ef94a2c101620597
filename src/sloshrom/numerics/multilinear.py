"""Complex extensions of real multilinear forms: the second and third derivatives B, C of a real vector field
taken at complex arguments, as the Lyapunov coefficient of a Hopf point needs them (Kuznetsov, *Elements of
Applied Bifurcation Theory*, (5.39): B(q, q̄), C(q, q, q̄) with the complex critical eigenvector q)."""

from __future__ import annotations

import numpy as np

__all__ = ["complexify2", "complexify3"]


def complexify2(b):
    """Complex-bilinear extension of a real bilinear form ``b(u, v)`` (real vectors → real vector)."""

    def B(u, v):
        u = np.asarray(u, dtype=complex)
        v = np.asarray(v, dtype=complex)
        ur, ui, vr, vi = u.real, u.imag, v.real, v.imag
        return np.asarray(b(ur, vr)) - np.asarray(b(ui, vi)) + 1j * (np.asarray(b(ur, vi)) + np.asarray(b(ui, vr)))

    return B


def complexify3(c):
    """Complex-trilinear extension of a real trilinear form ``c(u, v, w)``: the sum over the 8 choices
    of real/imaginary parts, each weighted by i^(number of imaginary parts)."""

    def C(u, v, w):
        parts = [(np.real(np.asarray(x, dtype=complex)), np.imag(np.asarray(x, dtype=complex))) for x in (u, v, w)]
        out = 0j
        for mask in range(8):
            args = [parts[j][(mask >> j) & 1] for j in range(3)]
            out = out + (1j ** bin(mask).count("1")) * np.asarray(c(*args))
        return out

    return C
