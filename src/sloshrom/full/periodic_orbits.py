"""T-periodic responses of the full model (5) and their Floquet multipliers.

The averaged system (11) predicts periodic responses (its fixed points, (12)–(14)) and their
stability (eigenvalues of (22)). This module computes the same objects for the full model, with
no averaging: a 2π-periodic orbit of (5) is a fixed point of the stroboscopic (period) map
y ↦ Φ(y), found by Newton's method on Φ(y) − y with the monodromy matrix M = ∂Φ/∂y from the
variational equation of (5), both integrated with the same RK4 steps as the simulations
(:func:`sloshrom.full.rk4.rk4_step`, :func:`~sloshrom.full.rk4.rk4_tangent_step`). The
Floquet multipliers μ are the eigenvalues of M, and the Floquet exponents ν = log(μ)/(2π) are what
the eigenvalues of (22) approximate (the rotation e^{iτ} of (9) is 2π-periodic, so no frequency
shift enters). A periodic response is stable when every |μ| < 1; it loses stability through
μ = +1 (a fold, the saddle-node of 3.1.1) or through a complex pair crossing |μ| = 1
(Neimark–Sacker, the Hopf bifurcation of (11), 3.2.1).

Two routes: Newton started on each fixed point of (11), mapped to (5) by (9) and (7) (where the full
model has no orbit near that fixed point, Newton fails or lands on another orbit, and that is
reported: :func:`orbits_from_averaged`); and the whole branch of orbits by pseudo-arclength
continuation from the rest state at A = 0, with no use of (11) (:func:`full_branch`), whose folds
and Neimark–Sacker points are the full model's saddle-node and Hopf sets.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.params import Params, require
from ..averaged.fixed_points import fixed_points
from ..numerics.continuation import ContinuationOptions, null_vector, trace
from .jit import jit, kernel_clock
from .rk4 import rk4_step, rk4_tangent_step
from .simulation import SolverOptions, param_row, state_from_amplitudes

__all__ = [
    "PeriodicOrbit",
    "period_map",
    "periodic_orbit",
    "orbits_from_averaged",
    "floquet_prediction",
    "AttractionBall",
    "attraction_ball",
    "BALL_SAFETY",
    "FullBranch",
    "full_branch",
    "full_model_bifurcations",
    "full_model_critical_damping",
    "complex_abs_max",
]


@jit()
def _period_map(y0, spp, prm, y, M):
    # RK4 over one forcing period (tau: 0 -> 2 pi) for the state of (5), prm = (eps, sigma, beta, k, lam, A),
    # and, along the same steps, the 4 columns of the monodromy matrix by the variational equation of (5)
    # (M starts at the identity)
    h = 2.0 * np.pi / spp
    eps, A = prm[0], prm[5]
    coef = (prm[0], prm[1], prm[2], prm[3], prm[4])
    x = (y0[0], y0[1], y0[2], y0[3])
    for c in range(4):
        for r in range(4):
            M[r, c] = 1.0 if r == c else 0.0
    for s in range(spp):
        # the step's forcing from its index (no accumulated t), as period_map always has
        t = s * h
        f = (eps * A * np.cos(t), eps * A * np.cos(t + 0.5 * h), eps * A * np.cos(t + h))
        x, r = rk4_step(f, h, x, coef)
        for c in range(4):
            M[0, c], M[1, c], M[2, c], M[3, c] = rk4_tangent_step(r, h, (M[0, c], M[1, c], M[2, c], M[3, c]), coef)
    y[0], y[1], y[2], y[3] = x


@jit()
def _period_states(Y0, spp, prm, out):
    # the period map (state only, the same steps as _period_map's state) of every row of Y0; the rows are the
    # inner loop, which LLVM vectorizes (the probes of attraction_ball)
    h = 2.0 * np.pi / spp
    eps, A = prm[0], prm[5]
    coef = (prm[0], prm[1], prm[2], prm[3], prm[4])
    m = Y0.shape[0]
    U = Y0[:, 0].copy()
    V = Y0[:, 1].copy()
    DU = Y0[:, 2].copy()
    DV = Y0[:, 3].copy()
    for s in range(spp):
        t = s * h
        f = (eps * A * np.cos(t), eps * A * np.cos(t + 0.5 * h), eps * A * np.cos(t + h))
        for j in range(m):
            U[j], V[j], DU[j], DV[j] = rk4_step(f, h, (U[j], V[j], DU[j], DV[j]), coef)[0]
    for j in range(m):
        out[j, 0], out[j, 1], out[j, 2], out[j, 3] = U[j], V[j], DU[j], DV[j]


def period_map(p: Params, y0, options: SolverOptions | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(Φ(y0), M): the state of (5) one forcing period after ``y0`` (τ: 0 → 2π) and the monodromy
    matrix ∂Φ/∂y0 (variational equation of (5)), with the RK4 steps of ``options``."""
    options = options or SolverOptions()
    y = np.empty(4)
    M = np.empty((4, 4))
    with kernel_clock("periodic_orbits._period_map"):
        _period_map(np.asarray(y0, dtype=float), options.steps_per_period, param_row(p), y, M)
    return y, M


@dataclass(frozen=True)
class PeriodicOrbit:
    """A 2π-periodic response of (5): its state at τ = 2πn, Floquet multipliers and exponents.

    Attributes
    ----------
    y : numpy.ndarray
        (u, v, u̇, v̇) at τ = 0 (mod 2π).
    multipliers : numpy.ndarray
        Eigenvalues μ of the monodromy matrix, sorted by descending modulus.
    converged : bool
        Newton reached ‖Φ(y) − y‖∞ < tol.
    monodromy : numpy.ndarray or None
        M = ∂Φ/∂y at ``y`` (the matrix whose eigenvalues are ``multipliers``).
    """

    y: np.ndarray
    multipliers: np.ndarray
    converged: bool
    monodromy: np.ndarray | None = None

    @property
    def exponents(self) -> np.ndarray:
        """Floquet exponents ν = log(μ)/(2π), comparable with the eigenvalues of (22)."""
        return np.log(self.multipliers.astype(complex)) / (2.0 * np.pi)

    @property
    def stable(self) -> bool:
        return bool(np.max(np.abs(self.multipliers)) < 1.0)

    @property
    def oscillatory_unstable(self) -> bool:
        """Unstable through complex multipliers only (past a Neimark–Sacker point: a modulated
        response is expected nearby, the full-model analogue of an unstable focus of (11))."""
        out = self.multipliers[np.abs(self.multipliers) > 1.0]
        return bool(out.size and np.all(np.abs(out.imag) > 1e-12))

    @property
    def phi2(self) -> complex:
        """φ₂ = ẇ + iw at τ = 2πn (9)."""
        return complex(self.y[2] - self.y[3], self.y[0] - self.y[1])


def periodic_orbit(
    p: Params, y_guess, options: SolverOptions | None = None, tol: float = 1e-11, max_iter: int = 30
) -> PeriodicOrbit:
    """Newton's method on Φ(y) − y = 0 from ``y_guess`` (a damped step when the residual grows)."""
    # (a compiled version of this loop was 4x faster per call but cost 7 s of numba compilation for
    # np.linalg.solve in every fresh checkout, more than it saves on a whole build)
    y = np.asarray(y_guess, dtype=float).copy()
    Phi, M = period_map(p, y, options)
    r = Phi - y
    ok = False
    for _ in range(max_iter):
        if not np.all(np.isfinite(r)):
            break
        if np.max(np.abs(r)) < tol * (1.0 + np.max(np.abs(y))):
            ok = True
            break
        if not np.all(np.isfinite(M)):
            break
        try:
            step = np.linalg.solve(M - np.eye(4), -r)
        except np.linalg.LinAlgError:
            break
        lam = 1.0
        for _ in range(8):
            y_new = y + lam * step
            Phi_new, M_new = period_map(p, y_new, options)
            r_new = Phi_new - y_new
            if np.all(np.isfinite(r_new)) and np.max(np.abs(r_new)) < np.max(np.abs(r)):
                break
            lam *= 0.5
        y, Phi, M, r = y_new, Phi_new, M_new, r_new
    if not (np.all(np.isfinite(M)) and np.all(np.isfinite(y))):
        # Newton ran away (e.g. past the barrier of a softening potential): no orbit here
        return PeriodicOrbit(y=y, multipliers=np.full(4, np.nan + 0j), converged=False)
    mu = np.linalg.eigvals(M)
    return PeriodicOrbit(y=y, multipliers=mu[np.argsort(-np.abs(mu), kind="stable")], converged=ok, monodromy=M)


def orbits_from_averaged(
    p: Params, options: SolverOptions | None = None, fps=None, state_tol: float = 1e-6
) -> list[tuple[int, PeriodicOrbit | None]]:
    """For each fixed point of (11) (sorted by N), the periodic orbit of (5) Newton finds from it,
    or None where Newton fails or lands on an orbit already found from another fixed point."""
    fps = fixed_points(p) if fps is None else fps
    out, seen = [], []
    for n, f in enumerate(fps):
        orb = periodic_orbit(p, state_from_amplitudes(p, f.phi1, f.phi2), options)
        if not orb.converged or any(np.max(np.abs(orb.y - s)) < state_tol for s in seen):
            out.append((n, None))
            continue
        seen.append(orb.y)
        out.append((n, orb))
    return out


#: The attraction ball's radius is this fraction of the contraction bound (1 − ρ)/C (:func:`attraction_ball`).
BALL_SAFETY = 0.25

#: |z|₂ of the probes that measure the second derivative C of the period map (:func:`attraction_ball`)
BALL_PROBES = (1e-4, 1e-3)


@dataclass(frozen=True)
class AttractionBall:
    """A neighbourhood of a Floquet-stable 2π-periodic orbit y* of (5) from which every stroboscopic
    sequence converges to y*: the states y with |W⁻¹(y − y*)|₂ < ``radius`` (W: eigenvectors of the monodromy
    matrix M, unit columns), see :func:`attraction_ball`.

    Attributes
    ----------
    y : numpy.ndarray
        y* = (u, v, u̇, v̇) at τ = 2πn.
    winv : numpy.ndarray, complex (4, 4)
        W⁻¹.
    radius : float
        Radius in the norm |W⁻¹ x|₂.
    prefilter : float
        |W|₂·radius: a state with |y − y*|∞ ≥ prefilter is outside the ball (|x|∞ ≤ |x|₂ ≤ |W|₂ |W⁻¹x|₂).
    rho : float
        Spectral radius of M (largest |μ|).
    """

    y: np.ndarray
    winv: np.ndarray
    radius: float
    prefilter: float
    rho: float


def attraction_ball(
    p: Params, orbit: PeriodicOrbit, options: SolverOptions | None = None, periodic_depth: float = 1e-3
) -> AttractionBall | None:
    """A ball around the Floquet-stable orbit ``orbit`` of (5) inside its basin of attraction (None if the orbit
    is not stable or M is not diagonalizable).

    In the coordinates z = W⁻¹(y − y*) of the eigenvectors of the monodromy matrix M the period map Φ of (5)
    is z ↦ Λz + q(z) with |Λz|₂ ≤ ρ|z|₂ (ρ = max|μ| < 1) and |q(z)|₂ ≤ (C/2)|z|₂², so for |z|₂ < (1 − ρ)/C
    it contracts, |Φ(z)|₂ < ((1 + ρ)/2)|z|₂, and every stroboscopic sequence that enters the ball converges to
    y*. C is measured by second differences 2|W⁻¹(Φ(y* + x) − y* − Mx)|₂/|z|₂² along ± the real and imaginary
    parts of every eigenvector at |z|₂ = :data:`BALL_PROBES` (one compiled call); the radius is
    :data:`BALL_SAFETY` times the bound (1 − ρ)/C, to cover directions not sampled.

    The radius is also kept below periodic_depth·N*/(2√2 |W|₂), N* = |φ₂*| (9): inside it |φ₂ − φ₂*| stays
    below half the periodic depth of :class:`~sloshrom.full.regimes.RegimeThresholds` times N* for every
    later strobe time, so a window of the classifier taken later would also read the response as periodic —
    stopping there does not change a label.
    """
    if orbit is None or not orbit.converged or not orbit.stable:
        return None
    y = np.asarray(orbit.y, dtype=float)
    if orbit.monodromy is not None:
        # Newton's last period map: Φ(y*) = y* to its tolerance (1e-11), M at y*
        Phi, M = y, orbit.monodromy
    else:
        Phi, M = period_map(p, y, options)
    mu, W = np.linalg.eig(M)
    sv = np.linalg.svd(W, compute_uv=False) if np.all(np.isfinite(W)) else np.array([np.inf, 0.0])
    if not sv[-1] > 1e-8 * sv[0]:
        return None  # M (nearly) defective: no eigenvector basis
    winv = np.linalg.inv(W)
    rho = float(np.max(np.abs(mu)))
    # probe directions: ± the real and imaginary parts of the eigenvectors, scaled to |W^-1 x|_2 = d
    parts = np.concatenate([W.real.T, W.imag.T])
    nz = np.linalg.norm(parts @ winv.T, axis=1)
    dirs = parts[nz > 1e-12] / nz[nz > 1e-12, None]
    D = np.repeat(np.asarray(BALL_PROBES, dtype=float), 2 * len(dirs))
    X = np.concatenate([s * d * dirs for d in BALL_PROBES for s in (1.0, -1.0)])
    out = np.empty_like(X)
    options = options or SolverOptions()
    with kernel_clock("periodic_orbits._period_states"):
        _period_states(y + X, options.steps_per_period, param_row(p), out)
    q = (out - Phi - X @ M.T) @ winv.T
    C = float(np.max(2.0 * np.linalg.norm(q, axis=1) / D**2))
    w2 = float(sv[0])
    radius = BALL_SAFETY * (1.0 - rho) / C if C > 0.0 else np.inf
    radius = min(radius, periodic_depth * abs(orbit.phi2) / (2.0 * np.sqrt(2.0) * w2))
    if not (np.isfinite(radius) and radius > 0.0):
        return None
    return AttractionBall(y=y, winv=winv, radius=float(radius), prefilter=w2 * float(radius), rho=rho)


def floquet_prediction(p: Params, options: SolverOptions | None = None, fps=None, orbits=None) -> dict:
    """The class the *full model's* periodic orbits predict, in the notation of
    :func:`sloshrom.studies.regime_maps.analytic_prediction`: ``"nP"`` for n stable orbits, ``"+M"`` when an
    orbit is unstable through complex multipliers only, ``"M"`` when none is stable.

    ``orbits`` (the non-None entries of :func:`orbits_from_averaged`) may be passed if already computed.
    """
    if orbits is None:
        orbits = [o for _, o in orbits_from_averaged(p, options, fps) if o is not None]
    n_stable = sum(o.stable for o in orbits)
    osc = sum(o.oscillatory_unstable for o in orbits)
    return {
        "n_orbits": len(orbits),
        "n_stable_orbits": n_stable,
        "floquet_predicted": "M" if n_stable == 0 else f"{n_stable}P" + ("+M" if osc else ""),
        "max_multiplier": max((float(np.max(np.abs(o.multipliers))) for o in orbits), default=np.nan),
    }


def complex_abs_max(mu: np.ndarray) -> float:
    """max |μ| over the complex (non-real) Floquet multipliers ``mu``; NaN if all are real. Its crossing of 1
    along a branch is a Neimark–Sacker point."""
    c = mu[np.abs(mu.imag) > 1e-12]
    return float(np.max(np.abs(c))) if c.size else np.nan


def _real_abs_max(mu: np.ndarray) -> float:
    r = mu[(np.abs(mu.imag) <= 1e-12) & (mu.real > 0)]
    return float(np.max(r.real)) if r.size else np.nan


@dataclass(frozen=True)
class FullBranch:
    """The branch of 2π-periodic orbits of (5) at fixed λ, traced by pseudo-arclength continuation.

    Attributes
    ----------
    A : numpy.ndarray
        Forcing amplitude along the branch (in continuation order; it turns back at folds).
    N : numpy.ndarray
        |φ₂| = |ẇ + iw| of the orbit at τ = 2πn (9).
    multipliers : numpy.ndarray, shape (len(A), 4)
        Floquet multipliers, sorted by descending modulus.
    y : numpy.ndarray, shape (len(A), 4)
        The orbit's state at τ = 2πn.
    """

    A: np.ndarray
    N: np.ndarray
    multipliers: np.ndarray
    y: np.ndarray

    def folds(self) -> np.ndarray:
        """A where the branch turns back (dA changes sign along it): the saddle-nodes of the full model."""
        d = np.diff(self.A)
        out = []
        for i in range(len(d) - 1):
            if d[i] * d[i + 1] < 0:
                # vertex of the parabola through the three points around the turn, in arclength index
                a0, a1, a2 = self.A[i], self.A[i + 1], self.A[i + 2]
                den = a0 - 2 * a1 + a2
                out.append(a1 - (a2 - a0) ** 2 / (8 * den) if den != 0 else a1)
        return np.array(out)

    def neimark_sacker(self) -> np.ndarray:
        """A where a complex pair of multipliers crosses |μ| = 1 (on any part of the branch, as the
        Hopf points of :func:`~sloshrom.averaged.hopf.hopf_locus` may lie on the saddle branch)."""
        c = np.array([complex_abs_max(m) for m in self.multipliers]) - 1.0
        out = []
        for i in range(len(c) - 1):
            if np.isfinite(c[i]) and np.isfinite(c[i + 1]) and c[i] * c[i + 1] < 0:
                t = c[i] / (c[i] - c[i + 1])
                out.append(self.A[i] + t * (self.A[i + 1] - self.A[i]))
        return np.array(out)

    def first_neimark_sacker_frequency(self) -> tuple[float, float]:
        """(A, f) at the first Neimark–Sacker crossing along the branch (continuation order): A of the
        last orbit before the crossing, and the frequency f = |arg μ|/(2π) (cycles per forcing period)
        of its critical Floquet pair, the complex multiplier μ closest to the unit circle — the full
        model's counterpart of the Hopf frequency (24). ValueError if the branch has no such crossing."""
        c = np.array([complex_abs_max(m) for m in self.multipliers]) - 1.0
        i = next((j for j in range(len(c) - 1) if np.isfinite(c[j] * c[j + 1]) and c[j] * c[j + 1] < 0), None)
        if i is None:
            raise ValueError("the branch has no Neimark-Sacker point: no complex pair of multipliers crosses |mu| = 1")
        mu = self.multipliers[i]
        crit_mu = mu[np.argmin(np.where(np.abs(mu.imag) > 1e-12, np.abs(np.abs(mu) - 1.0), np.inf))]
        return float(self.A[i]), abs(float(np.angle(crit_mu))) / (2 * np.pi)


class _BranchProblem:
    """Φ(y; A) − y = 0 in z = (y, A) as a problem of :func:`sloshrom.numerics.continuation.trace`: G = Φ − y,
    DG = [M − I | ∂Φ/∂A] (forward difference, h = 1e-7(1 + |A|): the corrector tolerates its O(h) error, G is
    exact), A < 0 mirrored (eq. 6), no ``border``; ``refresh`` keeps the monodromy M of each accepted point."""

    border = None

    def __init__(self, p: Params, options):
        self.p, self.options, self.z, self.monodromies = p, options, None, []

    def _at(self, z):
        # the corrector asks G then DG at one iterate, the tangent DG at the accepted one: one evaluation each
        if self.z is None or not np.array_equal(z, self.z):
            y, A, h = z[:4], abs(z[4]), 1e-7 * (1.0 + abs(z[4]))
            Phi, M = period_map(self.p.replace(A=A), y, self.options)
            dA = (period_map(self.p.replace(A=A + h), y, self.options)[0] - Phi) / h
            self.z, self.maps = z.copy(), (Phi - y, M, dA)
        return self.maps

    def G(self, z):
        r, M, _ = self._at(z)
        return r if np.all(np.isfinite(M)) else np.full(4, np.nan)  # a non-finite M fails the corrector

    def DG(self, z):
        _, M, dA = self._at(z)
        return np.hstack([M - np.eye(4), dA[:, None]])

    def refresh(self, z):
        self.monodromies.append(self._at(z)[1])


def full_branch(
    p: Params,
    A_max: float,
    options: SolverOptions | None = None,
    ds: float = 0.02,
    ds_min: float = 1e-5,
    ds_max: float = 0.05,
    max_steps: int = 20000,
) -> FullBranch:
    """The periodic branch of the full model (5) at damping p.lam, from A = 0 (the rest state is the orbit
    there) to the first orbit with A ≥ ``A_max``, by pseudo-arclength continuation in (y, A) of Φ(y; A) − y = 0
    (:func:`sloshrom.numerics.continuation.trace`; no averaging): tangent the null vector of [M − I | ∂Φ/∂A],
    Newton until max|residual| < 1e-11 (1 + max|z|), a step accepted if it advances at most 3·ds, the step within
    [ds_min, ds_max] (× 1.3 after an easy correction), ``max_steps`` counting every trial. ``p.A`` is unused."""
    problem = _BranchProblem(p, options)
    z = np.zeros(5)
    t = null_vector(problem.DG(z), np.array([0, 0, 0, 0, 1.0]))  # towards larger A
    problem.refresh(z)
    steps = ContinuationOptions(
        h0=ds,
        hmin=ds_min,
        hmax=ds_max,
        max_steps=max_steps if A_max > 0 else 0,
        count_rejected=True,
        grow=1.3,
        corrector="residual",
        relative_tol=True,
        max_correction=None,
        max_advance=3.0,
        min_cos=None,
        tangent="svd",
        land_on_box=False,
        closed_curves=False,
    )
    # the curve ends at its first point outside the box, A > hi: with hi the float below A_max, A >= A_max
    Z = np.array(trace(problem, z, t, steps, box=((4, -np.inf, np.nextafter(A_max, -np.inf)),)).points)
    mus = [np.linalg.eigvals(M) for M in problem.monodromies]
    mus = np.array([mu[np.argsort(-np.abs(mu), kind="stable")] for mu in mus])  # by descending modulus
    return FullBranch(A=Z[:, 4], N=np.hypot(Z[:, 2] - Z[:, 3], Z[:, 0] - Z[:, 1]), multipliers=mus, y=Z[:, :4])


def full_model_bifurcations(p: Params, A_max: float, options: SolverOptions | None = None) -> dict:
    """Folds (saddle-nodes) and Neimark–Sacker points (the analogue of the Hopf points of (11)) of
    the full model's periodic branch at damping p.lam, for 0 < A ≤ ``A_max`` (:func:`full_branch`).
    ``unstable_real``: some orbit of the branch has a real multiplier > 1 (a saddle part, which
    exists exactly between two folds)."""
    b = full_branch(p, A_max, options)
    keep = lambda a: np.sort(a[(a > 0) & (a <= A_max)])  # noqa: E731
    real = np.array([_real_abs_max(m) for m in b.multipliers])
    return {
        "folds": keep(b.folds()),
        "ns": keep(b.neimark_sacker()),
        "unstable_real": bool(np.any(real[np.isfinite(real)] > 1.0)),
        "branch": b,
    }


def full_model_critical_damping(
    p: Params,
    kind: str,
    A_max: float,
    lam_lo: float,
    lam_hi: float,
    xtol: float = 1e-3,
    options: SolverOptions | None = None,
) -> float:
    """The full model's counterpart of λ_SN,cr (17) (``kind="fold"``) or λ_H,cr (25) (``kind="ns"``):
    the damping above which the periodic branch of (5) (0 < A ≤ A_max) has no fold (no saddle
    part) / no Neimark–Sacker point; bisection on λ ∈ [lam_lo, lam_hi] to ``xtol``."""
    require(kind in ("fold", "ns"), "kind", kind, '"fold" or "ns"', "full-model critical damping")

    def has(lam):
        r = full_model_bifurcations(p.replace(lam=float(lam)), A_max, options)
        return bool(r["ns"].size) if kind == "ns" else bool(r["folds"].size or r["unstable_real"])

    require(
        has(lam_lo) and not has(lam_hi),
        "lam_lo, lam_hi",
        (lam_lo, lam_hi),
        f"a bracket with {kind} points at lam_lo and none at lam_hi",
        "full-model critical damping",
    )
    lo, hi = lam_lo, lam_hi
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if has(mid) else (lo, mid)
    return 0.5 * (lo + hi)
