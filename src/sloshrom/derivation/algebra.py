"""Small algebraic tools of the derivation: averaging over τ, Taylor coefficients in ε,
and the decision whether a printed and a derived expression agree.

:func:`compare` decides in this order:

1. *exact*: the difference is rewritten as one rational function
   (:func:`sympy.cancel`); for expressions without radicals, absolute values or
   trigonometric functions this canonical form is zero exactly when the
   difference is identically zero, so the verdict is a proof either way;
2. *random points*: otherwise (radicals, ``Abs``), the difference is evaluated
   at ``points`` random rational parameter points in the admissible ranges with
   ``digits`` significant digits (mpmath); a value above 10^(−digits/2) at any
   point proves a difference, zero at all points is strong (not certain)
   evidence of identity, and the method says so.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

import sympy as sp

from . import symbols as S

__all__ = ["average", "laurent_coeff", "taylor", "Check", "compare", "DEFAULT_DOMAIN", "sample_point"]


def laurent_coeff(expr: sp.Expr, x: sp.Symbol, n: int) -> sp.Expr:
    """Coefficient of xⁿ of a Laurent polynomial in ``x``."""
    num, den = sp.fraction(sp.together(sp.expand(expr)))
    # den is a monomial c·x^m (the expression is a Laurent polynomial in x)
    m = sp.degree(den, x) if den.has(x) else 0
    c = sp.cancel(den / x**m)
    if c.has(x):
        raise ValueError(f"not a Laurent polynomial in {x}: denominator {den}")
    return sp.expand(sp.Poly(num, x).coeff_monomial(x ** (n + m)) / c)


def average(expr: sp.Expr) -> sp.Expr:
    """Mean over one period of τ of a Laurent polynomial in E = e^{iτ}: its E⁰ coefficient."""
    return laurent_coeff(expr, S.E, 0)


def taylor(expr: sp.Expr, x: sp.Symbol, order: int) -> list[sp.Expr]:
    """Taylor coefficients [c₀, …, c_order] of ``expr`` in ``x`` at 0, the others held fixed."""
    out, d = [], expr
    for n in range(order + 1):
        out.append(sp.simplify(d.subs(x, 0)) / sp.factorial(n))
        d = sp.diff(d, x)
    return out


#: admissible ranges of the random points (rational, inside the paper's ranges (6))
DEFAULT_DOMAIN = {
    S.eps: (1, 30, 100),  # ε ∈ [0.01, 0.3]
    S.sigma: (-300, 600, 100),  # σ ∈ [−3, 6]
    S.beta: (0, 800, 100),  # β ∈ [0, 8]
    S.k: (-300, 300, 100),  # k ∈ [−3, 3] \ {0}
    S.lam: (1, 57, 100),  # λ ∈ [0.01, 0.57] (below 1/√3: the SIM folds of (32) are real)
    S.A: (5, 300, 100),  # A ∈ [0.05, 3]
    S.N: (5, 250, 100),  # N ∈ [0.05, 2.5]
    S.Z: (5, 600, 100),
    S.theta: (0, 628, 100),
    S.tau: (0, 628, 100),
    S.Omega: (1, 300, 100),
}


def sample_point(free, rng: random.Random, domain: dict | None = None) -> dict:
    """A random rational point for the symbols ``free``; symbols without a range get a random complex value."""
    dom = dict(DEFAULT_DOMAIN)
    dom.update(domain or {})
    pt = {}
    for s in sorted(free, key=str):
        if s not in dom:
            pt[s] = sp.Rational(rng.randint(-200, 200), 100) + sp.I * sp.Rational(rng.randint(-200, 200), 100)
            continue
        lo, hi, den = dom[s]
        v = rng.randint(lo, hi)
        while v == 0 and (s.is_nonzero or s.is_positive):
            v = rng.randint(lo, hi)
        pt[s] = sp.Rational(v, den)
    return pt


@dataclass(frozen=True)
class Check:
    """Outcome of comparing a printed expression with its derivation.

    equal : True / False / None (undecided)
    method : how it was decided (``exact ...`` or ``random points ...``)
    difference : printed − derived, simplified (zero if equal); for proportionality, printed/derived
    max_residual : the largest deviation found at the random points (0 for exact decisions)
    """

    equal: bool | None
    method: str
    difference: sp.Expr
    max_residual: float = 0.0


def _is_rational(expr: sp.Expr) -> bool:
    """No radicals, absolute values or transcendental functions: sympy.cancel decides identity."""
    if expr.has(sp.Abs, sp.sign, sp.sin, sp.cos, sp.exp, sp.log, sp.Piecewise, sp.Max, sp.Min):
        return False
    return all(p.exp.is_Integer for p in expr.atoms(sp.Pow))


def _values(expr, rng, points, digits, domain, where=None):
    # with a restriction, every parameter is drawn (the restriction may involve any of them)
    free = expr.free_symbols | (set(S.PARAMS) if where is not None else set())
    for _ in range(points):
        for _tries in range(10_000):
            pt = sample_point(free, rng, domain)
            if where is None or bool(where(pt)):
                break
        else:
            raise ValueError("no random point satisfies the restriction 'where' in 10000 draws")
        yield complex(sp.N(expr.xreplace(pt), digits))


def compare(
    printed: sp.Expr,
    derived: sp.Expr,
    *,
    points: int = 4,
    digits: int = 50,
    seed: int = 0,
    domain: dict | None = None,
    proportional: bool = False,
    where=None,
    variables=None,
) -> Check:
    """Decide whether ``printed`` equals ``derived`` identically in all their symbols.

    ``proportional=True`` compares the equations ``printed = 0`` and ``derived = 0``:
    they agree if printed/derived is a non-zero constant. ``where(point) -> bool``
    restricts the random points (rejection sampling), e.g. to where a formula applies.
    ``variables`` (with ``proportional``): the ratio may depend on the parameters but
    not on these (e.g. two polynomials in Z with the same roots).
    Matrices are compared entry by entry.
    """
    printed, derived = sp.sympify(printed), sp.sympify(derived)
    if isinstance(printed, sp.MatrixBase) or isinstance(derived, sp.MatrixBase):
        printed, derived = sp.Matrix(printed), sp.Matrix(derived)
        if printed.shape != derived.shape:
            return Check(False, f"shapes differ: {printed.shape} vs {derived.shape}", sp.Integer(1))
        parts = [
            compare(a, b, points=points, digits=digits, seed=seed, domain=domain, where=where)
            for a, b in zip(printed, derived)
        ]
        diff = sp.Matrix(printed.shape[0], printed.shape[1], [c.difference for c in parts])
        ok = all(c.equal for c in parts)
        return Check(
            ok,
            "entry by entry: " + "; ".join(sorted(set(c.method for c in parts))),
            diff,
            max(c.max_residual for c in parts),
        )
    if proportional and variables is not None:
        ratio = sp.cancel(sp.together(printed / derived))
        ok = ratio != 0 and not (ratio.free_symbols & set(variables))
        if not ratio.has(sp.I):
            ratio = sp.factor(ratio)
        return Check(
            ok,
            f"exact (ratio printed/derived = {ratio}, free of {', '.join(map(str, variables))})"
            if ok
            else "exact (ratio depends on " + ", ".join(map(str, variables)) + ")",
            ratio,
        )
    expr = printed / derived if proportional else printed - derived
    if _is_rational(expr) and where is None:
        d = sp.cancel(sp.together(sp.expand(expr) if not proportional else expr))
        if not d.has(sp.I):  # factoring over Q(i) is slow and not needed to decide
            d = sp.factor(d)
        if proportional:
            ok = not d.free_symbols and d != 0
            return Check(
                ok, f"exact (rational identity: printed = {d} × derived)" if ok else "exact (ratio not constant)", d
            )
        return Check(d == 0, "exact (rational identity)", d)
    rng = random.Random(seed)
    vals = list(_values(expr, rng, points, digits, domain, where))
    tol = 10.0 ** (-(digits // 2))
    how = f"random points ({points} rational points, {digits} digits)"
    if proportional:
        spread = max(abs(v - vals[0]) for v in vals)
        ok = spread <= tol * max(1.0, abs(vals[0])) and abs(vals[0]) > tol
        return Check(
            ok,
            how + (f": printed = {vals[0].real:.12g} × derived" if ok else ": ratio not constant"),
            sp.Integer(1) if ok else expr,
            spread,
        )
    worst = max(abs(v) for v in vals)
    return Check(worst <= tol, how, sp.Integer(0) if worst <= tol else expr, worst)
