"""Time integration of the full equations of motion (5) (equivalently (8)).

A fixed-step classical Runge–Kutta method (RK4), compiled with numba, advances
(5) in (u, v, u̇, v̇); many trajectories are integrated in parallel on all
cores by :func:`simulate_many`. Results expose (u, v) and (X, w) of (7) and the
slow envelopes |φ₁|, |φ₂| of (9).

All solver settings live in :class:`SolverOptions`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from .params import Params, require

__all__ = ["SolverOptions", "SimulationResult", "simulate", "simulate_many"]

TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class SolverOptions:
    """Settings of the fixed-step RK4 integrator.

    Attributes
    ----------
    steps_per_period : int
        RK4 steps per forcing period 2π of τ. With the default 128 (h ≈ 0.049)
        a Fig. 13 run over 1000 periods stays within 1e-4 of DOP853 at
        rtol = 1e-12 (measured 2e-5; 3.5e-4 at 64 steps, 1.1e-6 at 256: fourth
        order), see tests/test_simulation.py.
    samples_per_period : int
        Stored samples per period; must divide ``steps_per_period``.
    """

    steps_per_period: int = 128
    samples_per_period: int = 32

    def __post_init__(self):
        require(isinstance(self.steps_per_period, int) and self.steps_per_period >= 8, "steps_per_period",
                self.steps_per_period, "an integer >= 8", "RK4 step h = 2 pi / steps_per_period")
        require(isinstance(self.samples_per_period, int) and self.samples_per_period >= 1
                and self.steps_per_period % self.samples_per_period == 0, "samples_per_period",
                self.samples_per_period, f"a positive divisor of steps_per_period = {self.steps_per_period}",
                "output sampling of the RK4 solution")


@numba.njit(cache=True, inline="always")
def _f(t, u, v, du, dv, eps, sigma, beta, k, lam, A):
    # eq. (5); x*x*x rather than x**3 (faster in compiled code too)
    r = u - v
    r3 = r * r * r
    ddu = eps * A * np.cos(t) - (1.0 + eps * sigma) * u - eps * eps * beta * r - eps * lam * (du - dv) - eps * k * r3
    ddv = eps * beta * r + lam * (du - dv) + k * r3
    return du, dv, ddu, ddv


@numba.njit(cache=True)
def _rk4(y0, t0, h, nsamples, stride, eps, sigma, beta, k, lam, A, out):
    u, v, du, dv = y0[0], y0[1], y0[2], y0[3]
    out[0, 0], out[0, 1], out[0, 2], out[0, 3] = u, v, du, dv
    t = t0
    for i in range(1, nsamples):
        for _ in range(stride):
            k1 = _f(t, u, v, du, dv, eps, sigma, beta, k, lam, A)
            k2 = _f(t + 0.5 * h, u + 0.5 * h * k1[0], v + 0.5 * h * k1[1], du + 0.5 * h * k1[2], dv + 0.5 * h * k1[3],
                    eps, sigma, beta, k, lam, A)
            k3 = _f(t + 0.5 * h, u + 0.5 * h * k2[0], v + 0.5 * h * k2[1], du + 0.5 * h * k2[2], dv + 0.5 * h * k2[3],
                    eps, sigma, beta, k, lam, A)
            k4 = _f(t + h, u + h * k3[0], v + h * k3[1], du + h * k3[2], dv + h * k3[3], eps, sigma, beta, k, lam, A)
            u += h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
            v += h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
            du += h / 6.0 * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
            dv += h / 6.0 * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3])
            t += h
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = u, v, du, dv


@numba.njit(cache=True, parallel=True)
def _rk4_many(Y0, t0, h, nsamples, stride, P, out):
    for j in numba.prange(Y0.shape[0]):
        _rk4(Y0[j], t0, h, nsamples, stride, P[j, 0], P[j, 1], P[j, 2], P[j, 3], P[j, 4], P[j, 5], out[j])


@dataclass(frozen=True)
class SimulationResult:
    """A trajectory of (5) sampled at times ``tau``; (X, w) are those of (7)."""

    params: Params
    tau: np.ndarray
    u: np.ndarray
    v: np.ndarray
    du: np.ndarray
    dv: np.ndarray

    @property
    def X(self) -> np.ndarray:
        """X = u + εv, eq. (7)."""
        return self.u + self.params.eps * self.v

    @property
    def w(self) -> np.ndarray:
        """w = u − v, eq. (7)."""
        return self.u - self.v

    @property
    def dX(self) -> np.ndarray:
        return self.du + self.params.eps * self.dv

    @property
    def dw(self) -> np.ndarray:
        return self.du - self.dv

    def phi(self) -> tuple[np.ndarray, np.ndarray]:
        """Complex amplitudes (φ₁, φ₂) of (9)."""
        rot = np.exp(-1j * self.tau)
        return (self.dX + 1j * self.X) * rot, (self.dw + 1j * self.w) * rot

    def envelope(self) -> np.ndarray:
        """Slow envelope N(τ) = |φ₂| = √(ẇ² + w²), eq. (9)."""
        return np.hypot(self.dw, self.w)

    def envelope1(self) -> np.ndarray:
        """|φ₁| = √(Ẋ² + X²), eq. (9)."""
        return np.hypot(self.dX, self.X)


def _grid(periods: float, options: SolverOptions):
    require(periods > 0, "periods", periods, "periods > 0", "integration horizon tau = 2 pi * periods")
    stride = options.steps_per_period // options.samples_per_period
    nsamples = int(round(periods * options.samples_per_period)) + 1
    return TWO_PI / options.steps_per_period, stride, nsamples


def _check_y0(y0) -> np.ndarray:
    y0 = np.asarray(y0, dtype=float)
    require(y0.shape[-1:] == (4,) and np.all(np.isfinite(y0)), "y0", y0.tolist(),
            "finite (u0, v0, du0, dv0)", "initial conditions of eq. (5)")
    return y0


def simulate(p: Params, y0, periods: float, options: SolverOptions | None = None, tau0: float = 0.0) -> SimulationResult:
    """Integrate the full equations of motion (5) from ``y0 = (u0, v0, du0, dv0)`` at τ = ``tau0``.

    Parameters
    ----------
    p : Params
    y0 : sequence of 4 floats
        Initial conditions in the coordinates of (5), as the paper states them.
    periods : float
        Horizon in forcing periods (τ from tau0 to tau0 + 2π·periods).
    options : SolverOptions, optional
    """
    options = options or SolverOptions()
    y0 = _check_y0(y0)
    h, stride, n = _grid(periods, options)
    out = np.empty((n, 4))
    _rk4(y0, float(tau0), h, n, stride, p.eps, p.sigma, p.beta, p.k, p.lam, p.A, out)
    tau = tau0 + h * stride * np.arange(n)
    return SimulationResult(p, tau, out[:, 0], out[:, 1], out[:, 2], out[:, 3])


def simulate_many(params, Y0, periods: float, options: SolverOptions | None = None) -> np.ndarray:
    """Integrate (5) for many (parameters, initial condition) pairs in parallel.

    Parameters
    ----------
    params : Params or sequence of Params
        One for all trajectories, or one per row of ``Y0``.
    Y0 : array, shape (m, 4)

    Returns
    -------
    numpy.ndarray, shape (m, nsamples, 4)
        (u, v, du, dv) at τ = 2π·i/samples_per_period.
    """
    options = options or SolverOptions()
    Y0 = np.ascontiguousarray(_check_y0(Y0).reshape(-1, 4))
    plist = [params] * len(Y0) if isinstance(params, Params) else list(params)
    require(len(plist) == len(Y0), "params", len(plist), f"one Params or {len(Y0)} of them", "simulate_many")
    P = np.array([[q.eps, q.sigma, q.beta, q.k, q.lam, q.A] for q in plist], dtype=float)
    h, stride, n = _grid(periods, options)
    out = np.empty((len(Y0), n, 4))
    _rk4_many(Y0, 0.0, h, n, stride, P, out)
    return out
