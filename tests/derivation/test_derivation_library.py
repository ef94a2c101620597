"""The numeric library against the sympy derivation (sloshrom.derivation), at random parameters.

Every function of ``sloshrom`` that implements a derived expression is evaluated next to the
lambdified derived expression (or, for the ``paper_…`` functions, the lambdified printed form),
at parameter points drawn by hypothesis from the ranges where the formula applies. The
derivation never reads the library, so these tests check the library against the algebra,
not against itself.

Tolerance: both sides are double-precision evaluations of the same rational expressions in a
different arrangement; 1e-9 relative (to the largest term) leaves room for the cancellation in
the few O(1/(1−σ)) and O(N⁶) terms and is still 10⁵ times below any misprint found here.
"""

import cmath
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from sloshrom import ParameterError, Params
from sloshrom.model import equations_of_motion as eom
from sloshrom.averaged import hopf
from sloshrom.averaged import fixed_points as periodic
from sloshrom.averaged import saddle_node
from sloshrom.averaged import slow_flow
from sloshrom.averaged import stability
from sloshrom.averaged import slow_invariant_manifold as sim
from sloshrom.derivation import printed as PR
from sloshrom.derivation import symbols as S
from sloshrom.derivation.cache import cached_derivation
from sloshrom.derivation.effects import fixed_point_polynomial
from sloshrom.derivation.equations import X, Xd, u, ud, v, vd, w, wd
from sloshrom.derivation.slow_invariant_manifold import ETH

D = cached_derivation()
PARAMS = S.PARAMS
RTOL = 1e-9
SETTINGS = settings(max_examples=40, deadline=None, derandomize=True)

_LAMBDA: dict = {}


def lam(key, expr, *extra):
    """Lambdified ``expr`` in (ε, σ, β, k, λ, A, *extra), memoized by ``key``."""
    if key not in _LAMBDA:
        _LAMBDA[key] = sp.lambdify(PARAMS + tuple(extra), expr, modules="numpy")
    return _LAMBDA[key]


def at(p):
    return (p.eps, p.sigma, p.beta, p.k, p.lam, p.A)


def close(a, b, rtol=RTOL):
    a, b = np.asarray(a, dtype=complex), np.asarray(b, dtype=complex)
    scale = max(1.0, float(np.max(np.abs(b))))
    return bool(np.all(np.abs(a - b) <= rtol * scale))


# -------------------------------------------------------------------- strategies
finite = dict(allow_nan=False, allow_infinity=False)
eps_ = st.floats(0.01, 0.3, **finite)
sigma_ = st.floats(-3.0, 6.0, **finite).filter(lambda s: abs(s - 1.0) > 0.05)
beta_ = st.floats(0.0, 8.0, **finite)
k_ = st.floats(-3.0, 3.0, **finite).filter(lambda x: abs(x) > 0.05)
kpos_ = st.floats(0.1, 3.0, **finite)
lam_ = st.floats(0.01, 1.0, **finite)
lamsim_ = st.floats(0.01, 0.56, **finite)  # λ < 1/√3: the SIM (32) folds
A_ = st.floats(0.01, 3.0, **finite)
N_ = st.floats(0.02, 2.0, **finite)
angle_ = st.floats(0.0, 2 * math.pi, **finite)
coord_ = st.floats(-2.0, 2.0, **finite)


@st.composite
def params(draw, k=k_, lam=lam_):
    return Params(eps=draw(eps_), sigma=draw(sigma_), beta=draw(beta_), k=draw(k), lam=draw(lam), A=draw(A_))


def cplx(draw):
    return complex(draw(coord_), draw(coord_))


# -------------------------------------------------------------------- (5), (8)
@SETTINGS
@given(p=params(), y=st.tuples(coord_, coord_, coord_, coord_), t=angle_)
def test_rhs_uv_is_eq5_derived_from_the_lagrangian(p, y, t):
    f = lam("eq5", [D["eq5.udd"], D["eq5.vdd"]], u, v, ud, vd, S.tau)
    assert close(eom.rhs_uv(t, y, p)[2:], f(*at(p), *y, t))


@SETTINGS
@given(p=params(), y=st.tuples(coord_, coord_, coord_, coord_), t=angle_)
def test_rhs_Xw_is_eq8_derived_from_eq5(p, y, t):
    f = lam("eq8", [D["eq8.Xdd"], D["eq8.wdd"]], X, w, Xd, wd, S.tau)
    assert close(eom.rhs_Xw(t, y, p)[2:], f(*at(p), *y, t))


# -------------------------------------------------------------------- (10), (11), Appendix B
@SETTINGS
@given(p=params(), data=st.data(), t=angle_)
def test_exact_slow_flow_rhs_is_eq10_derived(p, data, t):
    p1, p2 = cplx(data.draw), cplx(data.draw)
    f = lam("eq10", [D["eq10.phi1"], D["eq10.phi2"]], S.phi1, S.phi1c, S.phi2, S.phi2c, S.E)
    ref = f(*at(p), p1, p1.conjugate(), p2, p2.conjugate(), cmath.exp(1j * t))
    assert close(slow_flow.exact_slow_flow_rhs(t, (p1, p2), p), ref)


@SETTINGS
@given(p=params(), data=st.data())
def test_averaged_rhs_is_eq11_derived(p, data):
    p1, p2 = cplx(data.draw), cplx(data.draw)
    f = lam("eq11", [D["eq11.phi1"], D["eq11.phi2"]], S.phi1, S.phi1c, S.phi2, S.phi2c)
    assert close(slow_flow.averaged_rhs_complex(0.0, (p1, p2), p), f(*at(p), p1, p1.conjugate(), p2, p2.conjugate()))


@SETTINGS
@given(p=params())
def test_coefficients_are_appendix_b_derived(p):
    c = slow_flow.coefficients(p)
    for name, expr in D["appB"].items():
        assert close(getattr(c, name), complex(lam(f"appB.{name}", expr)(*at(p)))), name


# -------------------------------------------------------------------- (12)–(14), Appendix A
@SETTINGS
@given(p=params(), N=N_)
def test_branch_phi2_and_phi1_solve_eq12_derived(p, N):
    A = float(periodic.branch_forcing(p, N))
    assume(A > 1e-6)
    q = p.replace(A=A)
    phi2 = complex(periodic.branch_phi2(q, N))
    phi1 = complex(periodic.branch_phi1(q, phi2))
    assert abs(abs(phi2) - N) <= 1e-9 * max(1.0, N)
    # the library's fixed point solves both derived equations (12) ...
    res = lam("eq12", D["eq12"], S.phi1, S.phi1c, S.phi2, S.phi2c)(
        *at(q), phi1, phi1.conjugate(), phi2, phi2.conjugate()
    )
    scale = max(1.0, abs(phi1), abs(phi2)) * max(1.0, abs(p.k)) * (1 + N * N)
    assert max(abs(complex(r)) for r in res) <= 1e-9 * scale
    # ... and equals the derived φ₂₀ = −r/W(N²) and φ₁₀(φ₂₀) of the first of (12)
    assert close(phi2, complex(lam("phi20", D["eq13.phi20"], S.Z)(*at(q), N * N)))
    assert close(phi1, complex(lam("phi10", D["eq13.phi10"], S.phi2)(*at(q), phi2)))


@SETTINGS
@given(p=params())
def test_alpha_is_appendix_a_derived(p):
    a = periodic.alpha(p)
    ref = [lam(f"appA.{n}", D["appA"][n])(*at(p)) for n in ("alpha1", "alpha2", "alpha3", "alpha4")]
    assert close(a, ref)


@SETTINGS
@given(p=params(), Z=st.floats(0.0, 4.0, **finite))
def test_amplitude_cubic_and_branch_F_are_eq14_derived(p, Z):
    assert close(periodic.amplitude_cubic(p, Z), lam("eq14", D["eq14"], S.Z)(*at(p), Z))
    # F(Z) = (1−σ)²·(cubic − α₄) = A² on the branch
    F = sp.expand((1 - S.sigma) ** 2 * (D["eq14"] - D["appA"]["alpha4"]))
    assert close(periodic.branch_F(p, Z), lam("F", F, S.Z)(*at(p), Z))


# -------------------------------------------------------------------- (16)–(20)
@SETTINGS
@given(p=params())
def test_sn_condition_and_discriminant_are_eq16_derived(p):
    ref16 = lam("eq16", D["eq16"])(*at(p))
    refd = lam("disc", D["eq16.discriminant"])(*at(p))
    assert close(saddle_node.sn_condition(p), ref16, rtol=1e-8)
    assert close(saddle_node.cubic_discriminant(p), refd, rtol=1e-8)


@SETTINGS
@given(p=params(lam=st.floats(0.0, 1.0, **finite)))
def test_sn_forcing_closed_solves_eq16_derived(p):
    """The A of sn_forcing_closed are roots of the derived (16), with a positive double root of (14)."""
    A_lib = saddle_node.sn_forcing_closed(p)
    f16 = lam("eq16", D["eq16"])
    scale = abs(lam("eq16_A0", D["eq16"].subs(S.A, 0))(*at(p))) + 1.0
    for A in A_lib:
        assert abs(f16(*at(p.replace(A=float(A))))) <= 1e-7 * scale * max(1.0, A**4)
    # and there are two of them exactly below the derived cusp (17), where Z_cusp > 0
    Zc = lam("Zc", D["eq17.Z_cusp"])(*at(p))
    lcr = lam("eq17", D["eq17"])(*at(p))
    if Zc > 0 and lcr > 1e-3 and p.lam < lcr * (1 - 1e-6):
        assert A_lib.size == 2


@SETTINGS
@given(p=params())
def test_lambda_sn_critical_is_eq17_derived(p):
    exists = lam("Zc", D["eq17.Z_cusp"])(*at(p)) > 0  # cusp at positive Z, (19) corrected
    if exists:
        assert close(saddle_node.lambda_sn_critical(p), lam("eq17", D["eq17"])(*at(p)))
    else:
        with pytest.raises(ParameterError):
            saddle_node.lambda_sn_critical(p)


@SETTINGS
@given(p=params())
def test_a_sn_critical_is_eq18_derived(p):
    if lam("Zc", D["eq17.Z_cusp"])(*at(p)) <= 0:
        with pytest.raises(ParameterError):
            saddle_node.a_sn_critical(p)
        return
    assert close(saddle_node.a_sn_critical(p), complex(lam("eq18", D["eq18"])(*at(p))).real)
    printed = complex(lam("pr18", PR.PRINTED["(18)"].forms["value"])(*map(complex, at(p))))
    if abs(printed.imag) > 1e-12 * abs(printed):
        with pytest.raises(ParameterError):  # the printed power is not real here
            saddle_node.paper_a_sn_critical(p)
    else:
        assert close(saddle_node.paper_a_sn_critical(p), printed.real)


@SETTINGS
@given(p=params())
def test_sn_existence_polynomial_is_eq19_derived(p):
    ref = lam("eq19", D["eq19"].subs(D["eq19.beta_bar"], S.eps * S.beta))(*at(p))
    assert close(saddle_node.sn_existence_polynomial(p), ref)
    roots = saddle_node.sn_existence_sigma_roots(p.beta_bar) if p.beta_bar != 1 else None
    if roots is not None:
        ref_roots = sorted(float(r.subs(D["eq19.beta_bar"], sp.Rational(repr(p.beta_bar)))) for r in D["eq20"])
        assert np.allclose(sorted(roots), ref_roots, rtol=1e-12)


@SETTINGS
@given(p=params())
def test_sn_exists_is_the_derived_condition(p):
    Zc = lam("Zc", D["eq17.Z_cusp"])(*at(p))
    lcr = lam("eq17", D["eq17"])(*at(p))
    assume(abs(p.lam - lcr) > 1e-9)
    assert saddle_node.sn_exists(p) == bool(Zc > 0 and p.lam < lcr)


# -------------------------------------------------------------------- (22)–(25), Appendix C
@SETTINGS
@given(p=params(), data=st.data())
def test_jacobian_complex_is_eq22_derived(p, data):
    phi2 = cplx(data.draw)
    f = lam("eq22", D["eq22"], S.phi2, S.phi2c)
    assert close(stability.jacobian_complex(p, phi2), np.array(f(*at(p), phi2, phi2.conjugate()), dtype=complex))


@SETTINGS
@given(p=params(), data=st.data())
def test_jacobian_real_and_averaged_rhs_real_are_eq22_eq11_derived(p, data):
    """The real forms: (Re φ₁, Im φ₁, Re φ₂, Im φ₂) = T⁻¹(φ₁, φ̄₁, φ₂, φ̄₂) with T = diag(B, B), B = [[1, i], [1, −i]]."""
    p1, p2 = cplx(data.draw), cplx(data.draw)
    B = np.array([[1, 1j], [1, -1j]])
    T = np.block([[B, np.zeros((2, 2))], [np.zeros((2, 2)), B]])
    Jc = np.array(lam("eq22", D["eq22"], S.phi2, S.phi2c)(*at(p), p2, p2.conjugate()), dtype=complex)
    assert close(stability.jacobian_real(p, p2), np.linalg.solve(T, Jc @ T))
    f = lam("eq11", [D["eq11.phi1"], D["eq11.phi2"]], S.phi1, S.phi1c, S.phi2, S.phi2c)
    d1, d2 = (complex(z) for z in f(*at(p), p1, p1.conjugate(), p2, p2.conjugate()))
    y = [p1.real, p1.imag, p2.real, p2.imag]
    assert close(slow_flow.averaged_rhs_real(0.0, y, p), [d1.real, d1.imag, d2.real, d2.imag])


@SETTINGS
@given(p=params(), N=N_)
def test_characteristic_coefficients_are_appendix_c_derived(p, N):
    ref = [lam(f"appC.{i}", D["appC"][f"gamma{i}"], S.N)(*at(p), N) for i in (1, 2, 3, 4)]
    assert close(stability.characteristic_coefficients(p, N), ref)


@SETTINGS
@given(p=params(), N=N_)
def test_paper_characteristic_coefficients_are_appendix_c_printed(p, N):
    ref = [lam(f"prC.{i}", PR.PRINTED["App. C"].forms[f"gamma{i}"], S.N)(*at(p), N) for i in (1, 2, 3, 4)]
    assert close(stability.paper_characteristic_coefficients(p, N), ref)


@SETTINGS
@given(p=params(), N=N_)
def test_hopf_condition_is_eq24_derived(p, N):
    assert close(hopf.hopf_condition(p, N), lam("eq24", D["eq24"], S.Z)(*at(p), N * N), rtol=1e-8)
    g = PR.PRINTED["App. C"].forms
    pr = g["gamma3"] ** 2 - g["gamma1"] * g["gamma2"] * g["gamma3"] + g["gamma4"] * g["gamma1"] ** 2
    assert close(hopf.hopf_condition(p, N, printed=True), lam("pr24", pr, S.N)(*at(p), N), rtol=1e-8)


@SETTINGS
@given(p=params(k=kpos_, lam=st.floats(0.01, 0.6, **finite)))
def test_hopf_points_closed_are_the_positive_roots_of_eq24_derived(p):
    q = sp.Poly(sp.numer(sp.together(D["eq24"])), S.Z)
    coeffs = [lam(f"eq24q.{i}", c)(*at(p)) for i, c in enumerate(q.all_coeffs())]
    Z = [z.real for z in np.roots(coeffs) if abs(z.imag) < 1e-9 * max(1, abs(z)) and z.real > 0]
    A2 = sp.solve(D["eq14"], S.A**2)[0]
    ref = np.sort([math.sqrt(lam("A2", A2, S.Z)(*at(p), z)) for z in Z])
    got = hopf.hopf_points_closed(p)
    assert got.shape == ref.shape and np.allclose(got, ref, rtol=1e-7)
    # printed=True: the same with Appendix C as printed
    g = PR.PRINTED["App. C"].forms
    pr = sp.expand(
        (g["gamma3"] ** 2 - g["gamma1"] * g["gamma2"] * g["gamma3"] + g["gamma4"] * g["gamma1"] ** 2).subs(
            S.N, sp.sqrt(S.Z)
        )
    )
    qp = sp.Poly(sp.numer(sp.together(pr)), S.Z)
    cp = [lam(f"pr24q.{i}", c)(*at(p)) for i, c in enumerate(qp.all_coeffs())]
    Zp = [z.real for z in np.roots(cp) if abs(z.imag) < 1e-9 * max(1, abs(z)) and z.real > 0]
    refp = np.sort([math.sqrt(lam("A2", A2, S.Z)(*at(p), z)) for z in Zp])
    gotp = hopf.hopf_points_closed(p, printed=True)
    assert gotp.shape == refp.shape and np.allclose(gotp, refp, rtol=1e-7)


@SETTINGS
@given(p=params())
def test_hopf_frequencies_are_eq24b_derived_and_printed(p):
    assert close(hopf.hopf_frequency(p), lam("OmH", D["eq24.Omega_H"])(*at(p)))
    assert close(hopf.paper_hopf_frequency(p), lam("prOmH", PR.PRINTED["(24)"].forms["Omega_value"])(*at(p)))


@SETTINGS
@given(p=params())
def test_lambda_hopf_critical_is_eq25_derived(p):
    """(25) where (11) has Hopf points (k*u < 0, u the linear coefficient of (24)); a refusal elsewhere."""
    if p.k * hopf.hopf_linear_coefficient(p) >= 0:
        with pytest.raises(ParameterError, match="no Hopf point"):
            hopf.lambda_hopf_critical(p)
        return
    assert close(hopf.lambda_hopf_critical(p), lam("eq25", D["eq25"][0])(*at(p)))


# -------------------------------------------------------------------- (31)–(45), Appendix E
@SETTINGS
@given(p=params(), N=st.floats(0.0, 2.0, **finite))
def test_sim_curve_is_eq31_derived(p, N):
    ref = lam("eq31", D["eq31"] + 4 * sp.Symbol("C2", nonnegative=True), S.Z)(*at(p), N * N)
    assert close(sim.sim_curve(N, p.lam, p.k), ref)
    assert bool(sim.sim_stable(N, p.lam, p.k)) == bool(lam("eq40", D["eq40"], S.N)(*at(p), N) > 0)


@SETTINGS
@given(p=params(), N=st.floats(0.0, 2.0, **finite))
def test_sim_curve_averaged_is_the_slow_manifold_of_eq11_derived(p, N):
    """φ₂' = 0 in the derived (11): C = c₂₁φ₁ + εA/2 = (c₂₂ + c₂₃ − c₂₄|φ₂|²)φ₂."""
    c = D["appB"]
    Cfac = c["c22"] + c["c23"] - c["c24"] * S.Z
    ref = lam("sim_avg", 4 * S.Z * Cfac * S.conj(Cfac), S.Z)(*at(p), N * N)
    assert close(sim.sim_curve_averaged(N, p), complex(ref).real)


@SETTINGS
@given(p=params(k=kpos_, lam=lamsim_))
def test_sim_folds_are_eq32_derived(p):
    ref = sorted(math.sqrt(complex(lam(f"eq32r{i}", r)(*at(p))).real) for i, r in enumerate(D["eq32.roots"]))
    assert close(sim.sim_folds(p.lam, p.k), ref)


@SETTINGS
@given(p=params(), N=N_, th=angle_)
def test_slow_flow_numerators_are_eq36_derived(p, N, th):
    e = cmath.exp(1j * th)
    f1, f2 = sim.slow_flow_numerators(N, th, p)
    assert close(f1, complex(lam("f1", D["eq37.f1"], S.N, ETH)(*at(p), N, e)).real)
    assert close(f2, complex(lam("f2", D["eq37.f2"], S.N, ETH)(*at(p), N, e)).real)
    assert close(sim.slow_flow_denominator(N, p), lam("eq40", D["eq40"], S.N)(*at(p), N))
    g = lam("eq40", D["eq40"], S.N)(*at(p), N)
    assume(abs(g) > 1e-6)
    ref = [
        complex(lam("Nd", D["eq36.N"], S.N, ETH)(*at(p), N, e)).real,
        complex(lam("thd", D["eq36.theta"], S.N, ETH)(*at(p), N, e)).real,
    ]
    assert close(sim.slow_flow_rhs(0.0, (N, th), p), ref, rtol=1e-8)


@SETTINGS
@given(p=params(), N=N_)
def test_xi_matrix_and_rho_are_appendix_e_derived(p, N):
    assert close(sim.xi_matrix(N, p), np.array(lam("xi", D["appE.xi"], S.N)(*at(p), N), dtype=float))
    assert close(sim.rho(N, p), np.array(lam("rho", D["appE.rho"], S.N)(*at(p), N), dtype=float).ravel())
    assert close(np.linalg.det(sim.xi_matrix(N, p)), lam("det", D["eq38.det"], S.N)(*at(p), N))


@SETTINGS
@given(p=params(), N=N_)
def test_paper_rho_is_appendix_e_printed(p, N):
    ref = np.array(lam("prrho", PR.PRINTED["App. E"].forms["rho"], S.N)(*at(p), N), dtype=float).ravel()
    assert close(sim.paper_rho(N, p), ref)


_FP_POLY = fixed_point_polynomial(D["appE.xi"], D["appE.rho"])


@settings(max_examples=15, deadline=None, derandomize=True)
@given(p=params(k=kpos_, lam=lamsim_))
def test_regular_fixed_points_solve_eq39_derived(p):
    """regular_fixed_points (a grid-and-Brent search) = the positive roots of the derived (39)."""
    c = [lam(f"fp{i}", x)(*at(p)) for i, x in enumerate(sp.Poly(_FP_POLY, S.N).all_coeffs())]
    r = np.roots(c)
    ref = np.sort([z.real for z in r if abs(z.imag) < 1e-7 * max(1, abs(z)) and z.real > 1e-5])
    g = lam("eq40", D["eq40"], S.N)
    ref = np.array([x for x in ref if abs(g(*at(p), x)) > 1e-9])
    got = sim.regular_fixed_points(p)
    assume(ref.size == 0 or np.min(np.diff(np.concatenate([[0.0], ref]))) > 1e-3)  # grid resolves the roots
    assert got.shape == ref.shape and np.allclose(got, ref, rtol=1e-7, atol=1e-9)


@SETTINGS
@given(p=params(k=kpos_, lam=lamsim_))
def test_folded_singularities_solve_eq43_derived(p):
    folds = sorted(math.sqrt(complex(lam(f"eq32r{i}", r)(*at(p))).real) for i, r in enumerate(D["eq32.roots"]))
    rhs = lam("eq43", D["eq43.rhs"], S.N)
    cg, sg = lam("cg", D["eq43.cos_gamma0"], S.N), lam("sg", D["eq43.sin_gamma0"], S.N)
    expected = sum(2 for N0 in folds if abs(rhs(*at(p), N0)) <= 1.0)
    out = sim.folded_singularities(p)
    assert len(out) == expected
    for N0, th in out:
        assert min(abs(N0 - f) for f in folds) < 1e-12
        g0 = math.atan2(sg(*at(p), N0), cg(*at(p), N0))
        assert abs(math.cos(th - g0) - rhs(*at(p), N0)) < 1e-9


@SETTINGS
@given(p=params(k=kpos_, lam=lamsim_))
def test_a_smr_is_eq44_derived(p):
    q = math.sqrt(1 - 3 * p.lam**2)
    ref = [math.sqrt(float(lam(f"eq44.{i}", a, D["eq44.q"])(*at(p), q))) for i, a in enumerate(D["eq44.A_squared"])]
    assert close(sim.a_smr(p), ref)


@SETTINGS
@given(p=params(k=kpos_, lam=lamsim_))
def test_a_smr_critical_is_eq45_derived(p):
    q = math.sqrt(1 - 3 * p.lam**2)
    ref = math.sqrt(float(lam("eq44.1", D["eq44.A_squared"][1], D["eq44.q"])(*at(p), q)))
    assert close(sim.a_smr_critical(p), ref)
