"""Time integration of the full equations of motion (5) (equivalently (8)).

A fixed-step classical Runge–Kutta method (RK4), compiled with numba, advances
(5) in (u, v, u̇, v̇) with the step of :mod:`sloshrom.full.rk4`; many trajectories
are integrated in parallel on all cores by :func:`simulate_many`. Results expose (u, v) and (X, w) of (7) and the
slow envelopes |φ₁|, |φ₂| of (9).

All solver settings live in :class:`SolverOptions`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from ..model.params import Params, is_real_number, require, shown
from .jit import jit, kernel_clock
from .rk4 import rk4_step

__all__ = [
    "SolverOptions",
    "SimulationResult",
    "simulate",
    "simulate_many",
    "state_from_amplitudes",
    "check_initial_state",
    "check_periods",
    "check_memory",
    "check_bounded",
    "physical_memory",
    "param_row",
]

TWO_PI = 2.0 * np.pi

#: the equation a horizon of ``periods`` forcing periods enters
HORIZON = "integration horizon tau = 2 pi * periods"

#: what the state y0 of (5) is, named in its errors
STATE = "4 real numbers (u0, v0, du0, dv0)"


@dataclass(frozen=True)
class SolverOptions:
    """Settings of the fixed-step RK4 integrator.

    Attributes
    ----------
    steps_per_period : int
        RK4 steps per forcing period 2π of τ. With the default 128 (h ≈ 0.049)
        a Fig. 13 run over 1000 periods stays within 1e-4 of DOP853 at
        rtol = 1e-12 (measured 2e-5; 3.5e-4 at 64 steps, 1.1e-6 at 256: fourth
        order), see tests/full/test_simulation.py.
    samples_per_period : int
        Stored samples per period; must divide ``steps_per_period``.
    """

    steps_per_period: int = 128
    samples_per_period: int = 32

    def __post_init__(self):
        require(
            isinstance(self.steps_per_period, int) and self.steps_per_period >= 8,
            "steps_per_period",
            self.steps_per_period,
            "an integer >= 8",
            "RK4 step h = 2 pi / steps_per_period",
        )
        require(
            isinstance(self.samples_per_period, int)
            and self.samples_per_period >= 1
            and self.steps_per_period % self.samples_per_period == 0,
            "samples_per_period",
            self.samples_per_period,
            f"a positive divisor of steps_per_period = {self.steps_per_period}",
            "output sampling of the RK4 solution",
        )


@jit()
def _rk4(y0, t0, h, nsamples, stride, prm, out):
    # (5) from tau = t0 with `stride` RK4 steps between stored samples, prm = (eps, sigma, beta, k, lam, A);
    # tau accumulates t += h and the forcing is evaluated as cos at each stage time, as simulate() always has
    # (bit-for-bit results)
    eps, A = prm[0], prm[5]
    coef = (prm[0], prm[1], prm[2], prm[3], prm[4])
    y = (y0[0], y0[1], y0[2], y0[3])
    out[0, 0], out[0, 1], out[0, 2], out[0, 3] = y
    t = t0
    for i in range(1, nsamples):
        for _ in range(stride):
            f = (eps * A * np.cos(t), eps * A * np.cos(t + 0.5 * h), eps * A * np.cos(t + h))
            y = rk4_step(f, h, y, coef)[0]
            t += h
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = y


@jit(parallel=True)
def _rk4_many(Y0, t0, h, nsamples, stride, P, out):
    for j in numba.prange(Y0.shape[0]):
        _rk4(Y0[j], t0, h, nsamples, stride, P[j], out[j])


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


def param_row(p: Params) -> np.ndarray:
    """(ε, σ, β, k, λ, A) of (5) as one float row, the field order of :class:`Params`: how the compiled
    integrators take the parameters."""
    return np.array([p.eps, p.sigma, p.beta, p.k, p.lam, p.A], dtype=float)


def check_periods(periods, allowed: str = "a finite number > 0", equation: str = HORIZON, integer: bool = False):
    """Refuse (:class:`~sloshrom.model.params.ParameterError`) a horizon ``periods`` that is not a real number
    (a bool, a string, ...), not finite (NaN, ±inf, an int beyond the float range), not > 0 or, with
    ``integer``, not a whole number; the message names ``periods``, its value, ``allowed`` and ``equation``.
    Called before any ``int(periods)``, which fails bare on NaN ("cannot convert float NaN to integer")."""
    ok = is_real_number(periods)
    if ok:
        try:
            x = float(periods)
        except OverflowError:  # an int beyond the float range: not a horizon either
            x = float("inf")
        ok = math.isfinite(x) and x > 0 and (not integer or x.is_integer())
    require(ok, "periods", periods, allowed, equation)


def check_memory(need: float, name: str, value, equation: str, why: str) -> None:
    """Refuse (:class:`~sloshrom.model.params.ParameterError`) arrays of ``need`` bytes that would not fit in
    this machine's physical memory, before they are allocated: the message names ``name`` = ``value``, the
    memory here and ``need``, both in GiB (``why`` says what the arrays are and what to lower)."""
    have = physical_memory()
    require(
        need <= have,
        name,
        value,
        f"a horizon whose samples fit in memory ({have / 2**30:.1f} GiB here)",
        equation,
        why.format(gib=f"{need / 2**30:.3g} GiB"),
    )


def _grid(periods: float, options: SolverOptions, n_trajectories: int = 1):
    """(h, stride, nsamples) of a run of ``periods`` forcing periods; refuses a horizon that is not a
    finite positive number, or whose stored samples (4 float64 each, ``n_trajectories`` of them) would
    not fit in this machine's memory — named in GiB, before anything is allocated."""
    check_periods(periods)
    stride = options.steps_per_period // options.samples_per_period
    nsamples = int(round(periods * options.samples_per_period)) + 1
    check_memory(
        32.0 * nsamples * n_trajectories,  # bytes of the (n_trajectories, nsamples, 4) output
        "periods",
        periods,
        HORIZON,
        f"{n_trajectories} x {nsamples} samples x 4 float64 would need {{gib}}; lower periods or samples_per_period",
    )
    return TWO_PI / options.steps_per_period, stride, nsamples


def physical_memory() -> float:
    """This machine's physical memory in bytes (the bound of :func:`simulate`'s output)."""
    import os

    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):  # no sysconf (not POSIX): no bound known
        return float("inf")


def check_initial_state(y0, many: bool = False) -> np.ndarray:
    """``y0`` as a float array holding one finite state (u0, v0, u̇0, v̇0) of (5), shape (4,) — or, with
    ``many``, shape (4,) or (m, 4), one state a row; raises :class:`~sloshrom.model.params.ParameterError`
    otherwise, naming the shape it got, or the first entry that is not a real number by the rule of
    :class:`~sloshrom.model.params.Params` (:func:`~sloshrom.model.params.is_real_number`: no bool, string or
    complex number, which a float conversion would silently turn into 1.0, a parsed number, or its real part)."""
    _check_entries(y0)
    try:
        y0 = np.asarray(y0, dtype=float)
    except (TypeError, ValueError):
        require(False, "y0", y0, "finite (u0, v0, du0, dv0)", "initial conditions of eq. (5)")
    shapes = "shape (4,) or (m, 4)" if many else "shape (4,)"
    require(
        y0.shape == (4,) or (many and y0.ndim == 2 and y0.shape[1] == 4 and len(y0) > 0),
        "y0",
        f"an array of shape {y0.shape}",
        f"4 numbers (u0, v0, du0, dv0), {shapes}",
        "initial conditions of eq. (5)",
    )
    require(
        bool(np.all(np.isfinite(y0))), "y0", y0.tolist(), "finite (u0, v0, du0, dv0)", "initial conditions of eq. (5)"
    )
    return y0


def _check_entries(y0) -> None:
    """Refuse a y0 with an entry that is not a real number (Params' rule), naming the entry and its type."""
    if isinstance(y0, np.ndarray) and y0.dtype.kind in "iuf":
        return  # a real array (the library's own calls, maps of many states): no entry to look at
    try:
        entries = np.asarray(y0, dtype=object)  # the entries as given: True stays a bool, "1" a string
    except (TypeError, ValueError):  # ragged: refused by the shape check
        return
    for index, v in np.ndenumerate(entries):
        if isinstance(v, np.ndarray) and v.ndim == 0:
            v = v[()]  # a 0-d array entry: its scalar
        if isinstance(v, (list, tuple, np.ndarray)):
            continue  # a ragged nesting: refused by the shape check, which names the shape
        if not is_real_number(v):
            at = "".join(f"[{i}]" for i in index)
            require(
                False,
                "y0",
                y0,
                STATE,
                "initial conditions of eq. (5)",
                f"y0{at} = {shown(v)} is not a real number: got type {type(v).__name__}",
            )


def check_bounded(out: np.ndarray, tau, p: Params, options: SolverOptions) -> None:
    """Refuse a trajectory of (5) that left the floating-point range (inf/NaN), naming where: either the
    response is unbounded (escape over the barrier of a softening spring, k < 0) or the fixed RK4 step
    h = 2π/steps_per_period is unstable for the stiffness 1 + k·w² the response reaches (large A).
    ``out``: samples (n, 4) of one trajectory at times ``tau``."""
    finite = np.isfinite(out).all(axis=1)
    if finite.all():
        return
    first = int(np.argmin(finite))
    raise FloatingPointError(
        f"the trajectory of eq. (5) is no longer finite at tau = {float(tau[first]):.6g} (eps={p.eps}, "
        f"sigma={p.sigma}, beta={p.beta}, k={p.k}, lam={p.lam}, A={p.A}): the response is unbounded, or the "
        f"RK4 step 2 pi/{options.steps_per_period} is unstable for the stiffness it reaches (raise "
        "steps_per_period, or lower A); sloshrom.full.regimes.classify_regime labels such runs 'escape'"
    )


def simulate(
    p: Params, y0, periods: float, options: SolverOptions | None = None, tau0: float = 0.0
) -> SimulationResult:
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
    y0 = check_initial_state(y0)
    h, stride, n = _grid(periods, options)
    out = np.empty((n, 4))
    with kernel_clock("simulation._rk4"):
        _rk4(y0, float(tau0), h, n, stride, param_row(p), out)
    tau = tau0 + h * stride * np.arange(n)
    check_bounded(out, tau, p, options)
    return SimulationResult(p, tau, out[:, 0], out[:, 1], out[:, 2], out[:, 3])


def state_from_amplitudes(p: Params, phi1: complex, phi2: complex, tau: float = 0.0) -> np.ndarray:
    """The state (u, v, u̇, v̇) of (5) whose complex amplitudes (9) at time τ are (φ₁, φ₂).

    (9): Ẋ + iX = φ₁e^{iτ}, ẇ + iw = φ₂e^{iτ}; then (7) inverted. Used to start the full model
    on a fixed point of the averaged system (11).
    """
    from ..model.equations_of_motion import state_Xw_to_uv

    z1, z2 = complex(phi1) * np.exp(1j * tau), complex(phi2) * np.exp(1j * tau)
    return state_Xw_to_uv((z1.imag, z2.imag, z1.real, z2.real), p.eps)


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
    Y0 = np.ascontiguousarray(check_initial_state(Y0, many=True).reshape(-1, 4))
    plist = [params] * len(Y0) if isinstance(params, Params) else list(params)
    require(len(plist) == len(Y0), "params", len(plist), f"one Params or {len(Y0)} of them", "simulate_many")
    P = np.array([param_row(q) for q in plist])
    h, stride, n = _grid(periods, options, len(Y0))
    out = np.empty((len(Y0), n, 4))
    with kernel_clock("simulation._rk4_many"):
        _rk4_many(Y0, 0.0, h, n, stride, P, out)
    if not np.all(np.isfinite(out)):
        j = int(np.argmin(np.isfinite(out).reshape(len(out), -1).all(axis=1)))
        check_bounded(out[j], h * stride * np.arange(n), plist[j], options)
    return out
