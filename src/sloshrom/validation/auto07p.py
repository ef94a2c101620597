"""AUTO-07p (through bifpy) on the averaged system (11) and on the full model (5).

An independent computation of what :mod:`sloshrom.averaged` and :mod:`sloshrom.full.periodic_orbits`
compute, by different numerics: AUTO's pseudo-arclength continuation with its own bifurcation test
functions, and for the full model orthogonal collocation (NTST intervals, NCOL points) instead of the
library's RK4 shooting. bifpy compiles AUTO-07p's Fortran at install time and, with ``transpile=True``,
each model given here to a native AUTO equation file (sympy tracing), so the right-hand sides below are
written in plain real arithmetic; :mod:`tests.validation.test_auto07p` checks them against the library's
:func:`~sloshrom.averaged.slow_flow.averaged_rhs_real` and :func:`~sloshrom.model.equations_of_motion.rhs_uv`.

* (11): the state y = (Re φ₁, Im φ₁, Re φ₂, Im φ₂), PAR(1) = A, PAR(2) = λ. One-parameter continuation in A
  from the rest state at A = 0 gives AUTO's folds (LP) and Hopf points (HB) at each λ; restarting an LP
  and an HB as loci in (A, λ) gives the fold and Hopf curves and their codimension-two points: cusp (CP),
  Bautin (GH), zero-Hopf (ZH), Bogdanov–Takens (BT).
* (5): made autonomous by appending the oscillator x' = x + y − x(x² + y²), y' = −x + y − y(x² + y²), whose
  attracting limit cycle is (x, y) = (sin τ, cos τ), so the forcing εA cos τ of (5) is εA·y
  (:func:`oscillator_cycle`). The 2π-periodic orbits are continued in A from the rest state at A = 0
  (PAR(11), the period, stays 2π), giving AUTO's periodic-orbit folds (LP) and torus points (TR, the
  Neimark–Sacker points).

Without gfortran or bifpy, importing this module works and :func:`require_auto` raises
:class:`AutoUnavailable` naming what is missing and how to install it.
"""

from __future__ import annotations

import importlib
import importlib.util
import math
import shutil
from dataclasses import dataclass

from ..averaged.slow_flow import coefficients
from ..model.params import Params

__all__ = [
    "INSTALL_HINT",
    "AutoUnavailable",
    "missing_tools",
    "require_auto",
    "AutoPoint",
    "averaged_rhs_auto",
    "oscillator_rhs",
    "oscillator_cycle",
    "full_rhs_auto",
    "averaged_one_parameter",
    "averaged_two_parameter",
    "full_one_parameter",
]

INSTALL_HINT = 'apt-get install gfortran, then pip install -e ".[validation]" (which installs bifpy)'

#: AUTO's point types -> the kinds of the comparison table
_KINDS = {
    "FOLD": "fold",
    "HOPF_BIFURCATION": "hopf",
    "TORUS": "torus",
    "CUSP": "cusp",
    "GENERALIZED_HOPF": "bautin",
    "ZERO_HOPF": "fold-hopf",
    "BOGDANOV_TAKENS": "bogdanov-takens",
}


class AutoUnavailable(RuntimeError):
    """AUTO-07p cannot run here: the Fortran compiler or bifpy is missing."""


def missing_tools() -> list[str]:
    """What of gfortran (on PATH) and the Python package bifpy is missing (empty if both are there)."""
    out = []
    if shutil.which("gfortran") is None:
        out.append("gfortran (the GNU Fortran compiler, on PATH)")
    if importlib.util.find_spec("bifpy") is None:
        out.append("bifpy (the Python interface to AUTO-07p)")
    return out


def require_auto():
    """``bifpy.auto``, or :class:`AutoUnavailable` with a message naming what is missing and the install."""
    missing = missing_tools()
    if missing:
        raise AutoUnavailable(
            "the AUTO-07p cross-check needs " + " and ".join(missing) + " — missing here. Install: " + INSTALL_HINT
        )
    return importlib.import_module("bifpy.auto")


@dataclass(frozen=True)
class AutoPoint:
    """One special point AUTO reported: ``system`` "averaged" (11) or "full" (5), ``kind`` (fold, hopf,
    torus, cusp, bautin, fold-hopf, bogdanov-takens), damping ``lam`` and forcing amplitude ``A``."""

    system: str
    kind: str
    lam: float
    A: float


# --------------------------------------------------------------------------------------------------
# the models, in plain arithmetic (traced by bifpy into AUTO equation files)
# --------------------------------------------------------------------------------------------------


def averaged_rhs_auto(u, par, p: Params):
    """(11) in real form for AUTO: u = (Re φ₁, Im φ₁, Re φ₂, Im φ₂), par[0] = A, par[1] = λ; ε, σ, β, k from
    ``p``. The coefficients of Appendix B are purely imaginary but c₂₂ = λ(1+ε)/2, which is real."""
    c = coefficients(p.replace(lam=0.0))
    q11, q12, q21, q23, q24 = c.c11.imag, c.c12.imag, c.c21.imag, c.c23.imag, c.c24.imag
    A, lam = par[0], par[1]
    a, b, x, y = u[0], u[1], u[2], u[3]
    f = 0.5 * p.eps * A
    r22 = 0.5 * lam * (1.0 + p.eps)
    R = x * x + y * y
    return [
        q11 * b - q12 * y + f,
        -q11 * a + q12 * x,
        -q21 * b - r22 * x + q23 * y - q24 * R * y + f,
        q21 * a - r22 * y - q23 * x + q24 * R * x,
    ]


def oscillator_rhs(x, y):
    """x' = x + y − x(x² + y²), y' = −x + y − y(x² + y²): limit cycle (sin τ, cos τ), attracting (radial
    Floquet exponent −2), so y is the forcing cos τ of (5)."""
    q = x * x + y * y
    return [x + y - x * q, -x + y - y * q]


def oscillator_cycle(tau):
    """The oscillator's limit cycle at τ: (x, y) = (sin τ, cos τ)."""
    return math.sin(tau), math.cos(tau)


def full_rhs_auto(s, par, p: Params):
    """(5) made autonomous: s = (u, v, u', v', x, y), par[0] = A, par[1] = λ, the forcing εA cos τ replaced by
    εA·y of :func:`oscillator_rhs` (the same operations as
    :func:`~sloshrom.model.equations_of_motion.acceleration_uv`)."""
    A, lam = par[0], par[1]
    u, v, du, dv, x, y = s[0], s[1], s[2], s[3], s[4], s[5]
    e = p.eps
    r = u - v
    r3 = r * r * r
    ddu = e * A * y - (1.0 + e * p.sigma) * u - e * e * p.beta * r - e * lam * (du - dv) - e * p.k * r3
    ddv = e * p.beta * r + lam * (du - dv) + p.k * r3
    return [du, dv, ddu, ddv] + oscillator_rhs(x, y)


# --------------------------------------------------------------------------------------------------
# runs
# --------------------------------------------------------------------------------------------------


def _equilibrium_settings(auto, A_max: float) -> dict:
    return dict(
        ips=auto.IPS_EQUILIBRIUM,
        ndim=4,
        npar=2,
        nmx=4000,
        ilp=1,
        isp=1,
        iad=3,
        itmx=9,
        itnw=7,
        nwtn=3,
        jac=1,
        ds=0.005,
        dsmin=1e-7,
        dsmax=0.005,
        rl0=-0.1,
        rl1=A_max,
        a0=-1e300,
        a1=1e300,
        epsl=1e-10,
        epsu=1e-10,
        epss=1e-8,
        npr=100000,
    )


def _kind(point) -> str | None:
    return _KINDS.get(point.point_type.name)


def _special(result, system: str, kinds) -> list:
    return [
        (pt, AutoPoint(system, _kind(pt), float(pt.all_parameters[1]), float(pt.all_parameters[0])))
        for b in result.branches
        for pt in b.points
        if _kind(pt) in kinds
    ]


def _averaged_run(auto, p: Params, lam: float, A_max: float):
    def func(u, par):
        return averaged_rhs_auto(u, par, p)

    def stpnt(u, par, t):
        for i in range(4):
            u[i] = 0.0
        par[0], par[1] = 0.0, lam

    return auto.run(func, stpnt, _equilibrium_settings(auto, A_max), icu=[1], transpile=True, jac=auto.AUTO_JACOBIAN)


def averaged_one_parameter(p: Params, lams, A_max: float) -> list[AutoPoint]:
    """AUTO's folds (LP) and Hopf points (HB) of (11) on the branch of fixed points continued in A from the
    rest state at A = 0 to A_max, at each damping of ``lams`` (ε, σ, β, k from ``p``)."""
    auto = require_auto()
    out = []
    for lam in lams:
        out += [a for _, a in _special(_averaged_run(auto, p, float(lam), A_max), "averaged", ("fold", "hopf"))]
    return out


def averaged_two_parameter(
    p: Params, lam_start: float, A_max: float, lam_min: float, lam_max: float, ds: float = 0.005
) -> list[AutoPoint]:
    """AUTO's codimension-two points of (11) in (λ, A): every LP and HB of the A-continuation at λ = ``lam_start``
    is continued as a fold or Hopf curve in (A, λ), both ways (from one fold only, AUTO may step over the
    cusp), until λ leaves [lam_min, lam_max] (λ = 0 is degenerate for (11)) or A leaves [−0.1, A_max]; their
    CP, GH, ZH and BT points with lam_min < λ < lam_max, duplicates (the same point met twice) merged.

    AUTO's GH test function changes sign also across the pole of l₁ at a zero-Hopf point, so a GH next to a
    ZH may be no Bautin point; :func:`sloshrom.validation.auto07p_table.codim2_rows` sorts those out."""
    auto = require_auto()
    starts = [pt for pt, _ in _special(_averaged_run(auto, p, lam_start, A_max), "averaged", ("fold", "hopf"))]

    def func(u, par):
        return averaged_rhs_auto(u, par, p)

    found: list[AutoPoint] = []
    for pt in starts:
        for sign in (1.0, -1.0):
            settings = dict(_equilibrium_settings(auto, A_max), ds=sign * ds, dsmax=0.02, isp=2)
            res = auto.restart(
                func,
                settings,
                restart_point=pt,
                icu=[1, 2],
                transpile=True,
                jac=auto.AUTO_JACOBIAN,
                uzstop={2: [lam_min, lam_max]},
            )
            for _, a in _special(res, "averaged", ("cusp", "bautin", "fold-hopf", "bogdanov-takens")):
                if lam_min < a.lam < lam_max and not any(
                    b.kind == a.kind
                    and abs(b.lam - a.lam) < 1e-6 * (1 + abs(a.lam))
                    and abs(b.A - a.A) < 1e-6 * (1 + abs(a.A))
                    for b in found
                ):
                    found.append(a)
    return sorted(found, key=lambda a: (a.kind, a.lam))


def full_one_parameter(p: Params, lams, A_max: float, ntst: int = 40) -> list[AutoPoint]:
    """AUTO's folds (LP) and torus points (TR) of the 2π-periodic orbits of the autonomous (5)
    (:func:`full_rhs_auto`), continued in A from the rest state at A = 0 to A_max, at each damping of ``lams``;
    collocation with ``ntst`` mesh intervals of 4 points."""
    auto = require_auto()
    out = []
    for lam in lams:
        lam = float(lam)

        def func(s, par):
            return full_rhs_auto(s, par, p)

        def stpnt(s, par, t, lam=lam):
            for i in range(4):
                s[i] = 0.0
            s[4], s[5] = oscillator_cycle(2.0 * math.pi * t)
            par[0], par[1] = 0.0, lam
            par[auto.PERIOD_INDEX - 1] = 2.0 * math.pi

        settings = dict(
            ips=auto.IPS_PERIODIC_ORBIT,
            ndim=6,
            npar=2,
            nmx=4000,
            ntst=ntst,
            ncol=4,
            iad=3,
            ilp=1,
            isp=2,
            itmx=9,
            itnw=7,
            nwtn=3,
            jac=1,
            ds=0.01,
            dsmin=1e-7,
            dsmax=0.02,
            rl0=-0.1,
            rl1=A_max,
            a0=-1e300,
            a1=1e300,
            epsl=1e-10,
            epsu=1e-10,
            epss=1e-8,
            npr=100000,
        )
        res = auto.run(func, stpnt, settings, icu=[1, auto.PERIOD_INDEX], transpile=True, jac=auto.AUTO_JACOBIAN)
        out += [a for _, a in _special(res, "full", ("fold", "torus"))]
    return out
