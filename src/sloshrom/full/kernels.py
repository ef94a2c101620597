"""The compiled integration kernel of the full model (5): its right-hand side, its variational
equation, and one classical Runge–Kutta (RK4) step of each.

Every integrator of :mod:`sloshrom.full` (:func:`~sloshrom.full.simulation.simulate`,
:func:`~sloshrom.full.simulation.simulate_many`, the early-stopping
:func:`~sloshrom.full.simulation.envelope_run` with its Lyapunov tangent vector, its ensemble form
``sloshrom.full.regimes._ensemble`` (many trajectories in SIMD lanes, the same arithmetic per lane), and
:func:`~sloshrom.full.periodic_orbits.period_map` with its monodromy matrix) advances (5) with
:func:`rk4_step` and the variational equation with :func:`rk4_tangent_step`, in the manner of
scipy's ``_ivp/rk.py`` ``rk_step`` serving all its Runge–Kutta methods. Each caller keeps its own
time loop and its own way of evaluating the forcing εA cos τ at the step's start, midpoint and end
(accumulated τ, a cos table, cos(s·h)): those values are passed in as ``f0, fh, f1``.

The accelerations are the plain-Python functions of :mod:`sloshrom.model.equations_of_motion`
compiled here, so :func:`~sloshrom.model.equations_of_motion.rhs_uv` (used with scipy's solvers)
and the compiled RK4 evaluate one source of (5).

The floating-point operations are in the order of the integrators they replaced, so the results
(and the workflow's figures and regime maps) are unchanged bit for bit. Do not reorder them.

Every compiled function of :mod:`sloshrom.full` is made with :func:`jit`. numba's on-disk cache
checks only the source file of the cached function itself, not the functions compiled into it: a
cached ``simulation._rk4`` would keep running an old :func:`rk4_step` after this module, or the
accelerations in the model layer, changed. :func:`jit` therefore keeps the cache in a folder named
by :data:`KERNEL_SOURCES_KEY`, a hash of every source that can be compiled into a kernel, so that
any change to them compiles every kernel anew.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba

from ..model import equations_of_motion
from ..model.equations_of_motion import acceleration_uv, tangent_acceleration_uv

__all__ = ["acceleration", "tangent_acceleration", "rk4_step", "rk4_tangent_step", "jit", "kernel_sources",
           "sources_key", "KERNEL_SOURCES_KEY"]


def kernel_sources() -> list[Path]:
    """The source files whose code can be compiled into a kernel of :mod:`sloshrom.full`: every module of
    the subpackage and the model's equations of motion (5)."""
    return sorted(Path(__file__).parent.glob("*.py")) + [Path(equations_of_motion.__file__)]


def sources_key(paths) -> str:
    """A short hash of the contents of ``paths`` (in order)."""
    h = hashlib.sha256()
    for f in paths:
        h.update(Path(f).name.encode() + b"\0" + Path(f).read_bytes() + b"\0")
    return h.hexdigest()[:16]


#: the hash of :func:`kernel_sources` at import: the name of this version's kernel cache folder
KERNEL_SOURCES_KEY = sources_key(kernel_sources())


def _prefer_512_bit_vectors() -> None:
    """Let LLVM vectorize with 512-bit registers where the CPU has AVX-512: its default tuning for these CPUs
    ("prefer-256-bit") halves the lanes per instruction of the ensemble kernel (``regimes._ensemble``); 512
    measured 1.3x faster (benchmarks/regimes.py). The same IEEE operations in the same order (no FMA
    contraction): the results are the same bits. Only when neither the user (``NUMBA_CPU_FEATURES``) nor
    numba's own start-up has fixed the features: numba reads them when it first compiles or loads a kernel,
    so a process that used numba before importing this module keeps its setting (and is just as correct)."""
    if numba.config.CPU_FEATURES is not None or os.environ.get("NUMBA_CPU_FEATURES"):
        return
    import llvmlite.binding as ll

    ll.initialize_native_target()
    features = ll.get_host_cpu_features()
    if features.get("avx512f"):
        numba.config.CPU_FEATURES = features.flatten() + ",-prefer-256-bit"


_prefer_512_bit_vectors()


def _cache_root() -> Path:
    # numba's own choice first (NUMBA_CACHE_DIR), else beside the sources, else the user's cache
    if numba.config.CACHE_DIR:
        return Path(numba.config.CACHE_DIR)
    here = Path(__file__).parent / "__pycache__"
    if os.access(here if here.exists() else here.parent, os.W_OK):
        return here / "numba"
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "sloshrom" / "numba"


def jit(**options):
    """``numba.njit(cache=True, **options)`` with the on-disk cache in ``<root>/<KERNEL_SOURCES_KEY>``
    (see the module docstring): a kernel is never loaded from a cache made by other kernel sources."""
    def decorate(func):
        saved = numba.config.CACHE_DIR
        # numba picks the cache folder when the dispatcher is made, from config.CACHE_DIR
        numba.config.CACHE_DIR = str(_cache_root() / KERNEL_SOURCES_KEY)
        try:
            return numba.njit(cache=True, **options)(func)
        finally:
            numba.config.CACHE_DIR = saved
    return decorate


#: (ü, v̈) of (5) given the forcing value f = εA cos τ: the compiled
#: :func:`sloshrom.model.equations_of_motion.acceleration_uv`.
acceleration = numba.njit(inline="always", cache=True)(acceleration_uv)

#: (ä, b̈) of the variational equation of (5) about a state with u − v = r: the compiled
#: :func:`sloshrom.model.equations_of_motion.tangent_acceleration_uv`.
tangent_acceleration = numba.njit(inline="always", cache=True)(tangent_acceleration_uv)


@numba.njit(inline="always", cache=True)
def rk4_step(f0, fh, f1, h, u, v, du, dv, eps, sigma, beta, k, lam):
    """One classical RK4 step of size h of (5), written as the first-order system
    y' = (u̇, v̇, ü, v̈) with the accelerations of :func:`acceleration`.

    Parameters
    ----------
    f0, fh, f1 : float
        The forcing εA cos τ at the step's start τ, midpoint τ + h/2 and end τ + h.
    h : float
        Step size in τ.
    u, v, du, dv : float
        The state (u, v, u̇, v̇) of (5) at τ.
    eps, sigma, beta, k, lam : float
        ε, σ, β, k, λ of (5).

    Returns
    -------
    tuple of 8 floats
        The state (u, v, u̇, v̇) at τ + h, then r1, r2, r3, r4: u − v at the four stage states,
        the only part of the state the variational equation needs (:func:`rk4_tangent_step`).
    """
    k1u, k1v = acceleration(f0, u, v, du, dv, eps, sigma, beta, k, lam)
    u2 = u + 0.5 * h * du
    v2 = v + 0.5 * h * dv
    du2 = du + 0.5 * h * k1u
    dv2 = dv + 0.5 * h * k1v
    k2u, k2v = acceleration(fh, u2, v2, du2, dv2, eps, sigma, beta, k, lam)
    u3 = u + 0.5 * h * du2
    v3 = v + 0.5 * h * dv2
    du3 = du + 0.5 * h * k2u
    dv3 = dv + 0.5 * h * k2v
    k3u, k3v = acceleration(fh, u3, v3, du3, dv3, eps, sigma, beta, k, lam)
    u4 = u + h * du3
    v4 = v + h * dv3
    du4 = du + h * k3u
    dv4 = dv + h * k3v
    k4u, k4v = acceleration(f1, u4, v4, du4, dv4, eps, sigma, beta, k, lam)
    # the position stages' slopes are the velocity stages themselves (k_i[0] = du_i): y' = (u̇, v̇, ...)
    un = u + h / 6.0 * (du + 2.0 * du2 + 2.0 * du3 + du4)
    vn = v + h / 6.0 * (dv + 2.0 * dv2 + 2.0 * dv3 + dv4)
    dun = du + h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u)
    dvn = dv + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
    return un, vn, dun, dvn, u - v, u2 - v2, u3 - v3, u4 - v4


@numba.njit(inline="always", cache=True)
def rk4_tangent_step(r1, r2, r3, r4, h, a, b, da, db, eps, sigma, beta, k, lam):
    """One RK4 step of size h of the variational equation of (5) for the perturbation
    (a, b, ȧ, ḃ), along the same step of the state: r1…r4 are u − v at its four stage states, as
    returned by :func:`rk4_step`. This is the RK4 step's exact derivative with respect to the
    state (the discrete tangent map, since the stages are linear in the perturbation), so the
    monodromy matrix built from it is the Jacobian of the RK4 period map.

    Returns
    -------
    tuple of 4 floats
        The perturbation (a, b, ȧ, ḃ) at τ + h.
    """
    j1a, j1b = tangent_acceleration(r1, a, b, da, db, eps, sigma, beta, k, lam)
    a2 = a + 0.5 * h * da
    b2 = b + 0.5 * h * db
    da2 = da + 0.5 * h * j1a
    db2 = db + 0.5 * h * j1b
    j2a, j2b = tangent_acceleration(r2, a2, b2, da2, db2, eps, sigma, beta, k, lam)
    a3 = a + 0.5 * h * da2
    b3 = b + 0.5 * h * db2
    da3 = da + 0.5 * h * j2a
    db3 = db + 0.5 * h * j2b
    j3a, j3b = tangent_acceleration(r3, a3, b3, da3, db3, eps, sigma, beta, k, lam)
    a4 = a + h * da3
    b4 = b + h * db3
    da4 = da + h * j3a
    db4 = db + h * j3b
    j4a, j4b = tangent_acceleration(r4, a4, b4, da4, db4, eps, sigma, beta, k, lam)
    an = a + h / 6.0 * (da + 2.0 * da2 + 2.0 * da3 + da4)
    bn = b + h / 6.0 * (db + 2.0 * db2 + 2.0 * db3 + db4)
    dan = da + h / 6.0 * (j1a + 2.0 * j2a + 2.0 * j3a + j4a)
    dbn = db + h / 6.0 * (j1b + 2.0 * j2b + 2.0 * j3b + j4b)
    return an, bn, dan, dbn
