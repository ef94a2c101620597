"""Linear stability of the fixed points: the Jacobian (22), its characteristic polynomial (23), Appendix C.

(22) is the Jacobian of the derived (11) together with its complex conjugate,
with respect to (φ₁, φ̄₁, φ₂, φ̄₂) as independent variables; it is expressed in
the derived c_ij so that it can be compared with the printed matrix entry by
entry. (23) is det(μI − J) at φ₂₀ = N e^{iθ}; its coefficients γ₁…γ₄ are the
derived Appendix C (they do not depend on θ, which :func:`derive` checks).
"""

from __future__ import annotations

import sympy as sp

from . import symbols as S

__all__ = ["derive", "C_SYMBOLS"]

#: the coefficients c_ij of Appendix B as symbols, for (22) and (26) in terms of c_ij
C_SYMBOLS = dict(zip(["c11", "c12", "c21", "c22", "c23", "c24"], sp.symbols("c_11 c_12 c_21 c_22 c_23 c_24")))


def derive(D: dict) -> None:
    """Add (22), (23) and Appendix C to ``D`` (needs ``eq11.*`` and ``appB``)."""
    F = [D["eq11.phi1"], S.conj(D["eq11.phi1"]), D["eq11.phi2"], S.conj(D["eq11.phi2"])]
    v = [S.phi1, S.phi1c, S.phi2, S.phi2c]
    J = sp.Matrix(4, 4, lambda i, j: sp.expand(sp.diff(F[i], v[j])))
    D["eq22"] = J
    # the same matrix written with c_ij: replace each derived c_ij value by its symbol
    cs = D["appB"]
    c = C_SYMBOLS
    Jc = sp.Matrix(
        [
            [-c["c11"], 0, c["c12"], 0],
            [0, c["c11"], 0, -c["c12"]],
            [c["c21"], 0, -(c["c22"] + c["c23"]) + 2 * c["c24"] * S.phi2 * S.phi2c, c["c24"] * S.phi2**2],
            [0, -c["c21"], -c["c24"] * S.phi2c**2, -(c["c22"] - c["c23"]) - 2 * c["c24"] * S.phi2 * S.phi2c],
        ]
    )
    D["eq22.in_c"] = Jc  # hypothesis for the structure; compared with J after inserting the derived c_ij
    D["eq22.in_c_matches"] = all(sp.cancel(x) == 0 for x in (Jc.subs({c[n]: cs[n] for n in c}) - J))
    D["eq22.conjugations"] = {n: sp.cancel(S.conj(cs[n]) + (cs[n] if n != "c22" else -cs[n])) == 0 for n in cs}

    ex = sp.Symbol("e_theta")  # e^{iθ}
    polar = {S.phi2: S.N * ex, S.phi2c: S.N / ex}
    Jp = J.xreplace(polar)
    P = sp.Poly(sp.expand((S.mu * sp.eye(4) - Jp).det(method="berkowitz")), S.mu)
    coeffs = [sp.cancel(x) for x in P.all_coeffs()]
    assert coeffs[0] == 1 and all(not x.has(ex) for x in coeffs), "char. polynomial depends on theta"
    D["eq23"] = P.as_expr()
    D["appC"] = {f"gamma{i}": sp.factor(coeffs[i]) for i in range(1, 5)}
    D["appC.expanded_in_N"] = {f"gamma{i}": sp.collect(sp.expand(coeffs[i]), S.N) for i in range(1, 5)}
