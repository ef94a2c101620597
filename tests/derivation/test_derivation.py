"""The sympy derivation (sloshrom.derivation), its comparison with the printed forms, and ERRATA.md.

The verdicts themselves are enforced by ``printed_vs_derived.records`` (a verdict must follow from its
checks); here: that every printed equation is covered, that the table's test references exist,
that the comparison can fail, and the main findings by routes independent of the algebra
(quadrature, the eigenvalue route, the numeric fixed points of the library).
"""

import ast
import math
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad

from sloshrom import fixed_points
from sloshrom.derivation import printed as PR
from sloshrom.derivation import symbols as S
from sloshrom.derivation.algebra import Check, compare
from sloshrom.derivation.cache import cache_key, cached_derivation
from sloshrom.derivation.printed_vs_derived import HOLDS, VERDICTS, Record, records
from sloshrom.derivation.effects import sim_thresholds
from sloshrom.derivation.errata import display_latex, parameter_sets, render
from sloshrom.averaged.hopf import hopf_points
from sloshrom.averaged.slow_flow import averaged_rhs_complex

from conftest import FIG8, FIG13

ROOT = Path(__file__).resolve().parents[2]
CFG = {
    "parameter_sets": {
        "fig6_8": FIG8.as_dict(),
        "fig8c": FIG8.replace(lam=0.1, A=1.4).as_dict(),
        "fig13": FIG13.as_dict(),
        "sn_negative_base": FIG8.replace(sigma=-1.0, beta=0.0, lam=0.1, A=0.1).as_dict(),
    },
    "softening_beta_bar": 2.0,
    "fig05": {"k": 4 / 3, "sigma_min": -4.0, "sigma_max": 4.0, "beta_bar_min": 0.0, "beta_bar_max": 2.0, "n_grid": 21},
}


@pytest.fixture(scope="module")
def D():
    return cached_derivation()


@pytest.fixture(scope="module")
def recs(D):
    return records(D, parameter_sets(CFG))


def test_every_equation_has_a_consistent_verdict(recs):
    assert all(r.verdict in VERDICTS and r.consistent() for r in recs)
    names = [r.eq for r in recs]
    assert len(names) == len(set(names))
    # every printed equation (or prose claim) is judged by a record of the same number
    for key in PR.PRINTED:
        parts = {key, key[:-1] + "a)", key[:-1] + "b)"}  # (24) is judged as (24a) and (24b)
        assert any(n in parts or n.startswith(key + " ") for n in names), key
    # the 14 entries of the hand-started table are all folded in
    assert {r.hand_entry for r in recs if r.hand_entry} == set(range(1, 15))


def test_a_verdict_that_does_not_follow_from_its_checks_is_inconsistent():
    bad = Check(False, "exact", sp.Integer(1))
    assert not Record("(x)", "0", HOLDS, "", [("c", bad)]).consistent()
    assert Record("(x)", "0", "misprint without effect", "", [("c", bad)]).consistent()


def test_compare_can_fail():
    x = S.lam
    assert compare((x + 1) ** 2, x**2 + 2 * x + 1).equal
    assert not compare((x + 1) ** 2, x**2 + 2 * x + 1 + S.eps**7).equal  # exact route
    assert not compare(sp.sqrt(x**2 + 1), sp.sqrt(x**2 + 1) + sp.Rational(1, 10**20)).equal  # random points
    assert not compare(sp.Abs(S.k), S.k).equal  # k < 0 is sampled


def test_table_test_references_exist(recs):
    defined = {}
    for f in (ROOT / "tests").rglob("test_*.py"):
        tree = ast.parse(f.read_text())
        defined[f.relative_to(ROOT).as_posix()] = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
    for r in recs:
        for ref in r.tests:
            path, name = ref.split("::")
            assert name in defined.get(path, set()), f"{r.eq}: {ref} does not exist"


def test_printed_eq10_averaged_over_a_period_is_eq11_with_k_reversed(D):
    """Quadrature of the printed (10) over τ at frozen φ (independent of the E⁰ extraction)."""
    f = sp.lambdify(
        S.PARAMS + (S.phi1, S.phi1c, S.phi2, S.phi2c, S.E), PR.PRINTED["(10)"].forms["phi2_value"], modules="numpy"
    )
    p = FIG8
    rng = np.random.default_rng(11)
    for _ in range(3):
        p1, p2 = rng.normal(size=2) + 1j * rng.normal(size=2)
        args = (p.eps, p.sigma, p.beta, p.k, p.lam, p.A, p1, np.conj(p1), p2, np.conj(p2))
        re = quad(lambda t: f(*args, np.exp(1j * t)).real, 0, 2 * np.pi, epsabs=1e-13, limit=200)[0]
        im = quad(lambda t: f(*args, np.exp(1j * t)).imag, 0, 2 * np.pi, epsabs=1e-13, limit=200)[0]
        mean = (re + 1j * im) / (2 * np.pi)
        assert abs(mean - averaged_rhs_complex(0, (p1, p2), p.replace(k=-p.k))[1]) < 1e-11
        assert abs(mean - averaged_rhs_complex(0, (p1, p2), p)[1]) > 1e-3


@pytest.mark.parametrize("lam", [0.05, 0.1, 0.2])
def test_uniform_sim_folds_are_the_hopf_points(D, lam):
    """The folds of the untruncated SIM are the Hopf points of (11): compared with the eigenvalue route."""
    p = FIG8.replace(lam=lam)
    folds, _ = sim_thresholds(D, p, "uniform")
    _, N_hopf = hopf_points(p)
    assert len(N_hopf) == 2 and np.allclose(sorted(folds), sorted(N_hopf), rtol=1e-7)


@pytest.mark.parametrize("p", [FIG8, FIG8.replace(lam=0.1, A=1.4), FIG13])
def test_uniform_slow_flow_fixed_points_are_those_of_eq11(D, p):
    """Without the truncation of (28) the slow-flow fixed points are the periodic solutions of (11)."""
    H = D["generic.fixed_points"].subs(D["uniform.values"])  # e^{−iθ}H(Φ) = 0
    th = sp.Symbol("th", real=True)
    Hn = sp.lambdify(S.PARAMS + (S.N, th), H.subs(sp.Symbol("e_theta"), sp.exp(sp.I * th)), modules="numpy")
    for fp in fixed_points(p):
        val = Hn(p.eps, p.sigma, p.beta, p.k, p.lam, p.A, fp.N, fp.theta)
        assert abs(val) < 1e-10
    # the paper's (truncated) slow flow misses them by O(eps*beta): not a fixed point there
    Hp = D["generic.fixed_points"].subs({**D["uniform.values"], S.beta: 0, S.eps: 0})
    if p.beta > 0:
        worst = max(
            abs(
                complex(
                    Hp.subs(
                        {
                            S.N: fp.N,
                            S.k: p.k,
                            S.lam: p.lam,
                            S.A: p.A,
                            S.sigma: p.sigma,
                            sp.Symbol("e_theta"): sp.exp(sp.I * fp.theta),
                        }
                    ).evalf()
                )
            )
            for fp in fixed_points(p)
        )
        assert worst > 1e-4


def test_paper_order_thresholds_are_the_library_ones(D):
    """(32) and (45) as derived equal the library's sim_folds / a_smr_critical at the Fig. 13 set."""
    from sloshrom.averaged.slow_invariant_manifold import a_smr_critical, sim_folds

    folds, As = sim_thresholds(D, FIG13, "paper")
    assert np.allclose(folds, sim_folds(FIG13.lam, FIG13.k), rtol=1e-12)
    assert math.isclose(min(As), a_smr_critical(FIG13), rel_tol=1e-12)


def test_cache_key_depends_on_the_derivation_and_is_stable(monkeypatch):
    from sloshrom.derivation import cache

    k1 = cache_key()
    assert k1 == cache_key() and len(k1) == 20
    assert cache.sympy_version() == sp.__version__  # read from the metadata, without importing sympy
    monkeypatch.setattr(cache, "sympy_version", lambda: sp.__version__ + "-other")
    assert cache_key() != k1 and cache.cache_path().name == f"derivation-{cache_key()}.pickle"


def test_the_command_refuses_another_key_and_stores_the_derivation_where_asked(tmp_path, capsys, monkeypatch):
    from sloshrom.derivation import cache

    assert cache.main(["--output", str(tmp_path / "derivation-0123.pickle")]) == 2  # a key of other sources
    assert "not derivation-0123.pickle" in capsys.readouterr().err and not list(tmp_path.iterdir())
    # $SLOSHROM_DERIVATION_CACHE elsewhere: the rule's file is written as well (from the cache, not derived again)
    monkeypatch.setattr(cache, "cached_derivation", lambda verbose=False: {"eq": "derived once"})
    out = tmp_path / "results" / ".derivation_cache" / cache.cache_path().name
    assert cache.main(["--output", str(out)]) == 0
    with out.open("rb") as fh:
        assert cache.pickle.load(fh) == {"eq": "derived once"}


@pytest.mark.slow
def test_errata_is_deterministic_and_lists_every_record(recs):
    a, b = render(CFG), render(CFG)
    assert a == b
    for r in recs:
        assert f"### {r.eq}\n" in a
    assert "misprint that changes a result" in a and "GENERATED" in a
    assert sympy_internal_names(a) == []


#: what sympy prints for a name the paper does not use: a bar (or dot) over a word (a symbol named ``\bar{beta}``
#: rather than ``\bar{\beta}``), a multi-letter function name set upright (``\operatorname{fc}``: φ̄₂
#: under its code name), the code's ``f(…)`` for φ₂ (the paper's u(t), v(t), f₁(N, θ) are functions too, and fine),
#: the code's names of conjugates and of e^{iθ} printed as symbols (``fc``, ``xc``, ``dc``, ``Phic``, ``e_{\theta}``),
#: and the names sympy makes up (``Dummy``, ``_Dummy_12``, ``_123``)
_INTERNAL = re.compile(
    r"\\(?:bar|dot|ddot|hat|tilde)\{[A-Za-z]{2,}\}|\\operatorname\{[^}]*\}|(?<![A-Za-z\\_])f(?:\{\\left)?\("
    r"|(?<![A-Za-z\\])(?:fc|xc|dc|Phic|e_\{?\\?theta\}?)(?![A-Za-z])|Dummy|_\{?\d{3,}"
)


def sympy_internal_names(text: str) -> list[str]:
    """The sympy-internal names in the LaTeX of ``text`` (see :data:`_INTERNAL`), in order."""
    return [m.group(0) for m in _INTERNAL.finditer(text)]


def test_the_internal_name_check_can_fail():
    bad = r"$\bar{beta} + \operatorname{fc}{\left(T_{0} \right)} f{\left(T_{0},T_{1} \right)} x_{1234}$"
    assert sympy_internal_names(bad) == [r"\bar{beta}", r"\operatorname{fc}", r"f{\left(", "_{1234"]
    bad = r"$\dot{phi} + 3 fc xc^{2} + f(T_0) + \bar{Phi} e_{\theta} + _Dummy_42 + Phic$"
    assert sympy_internal_names(bad) == [r"\dot{phi}", "fc", "xc", "f(", r"\bar{Phi}", r"e_{\theta}", "Dummy", "Phic"]
    good = r"$\bar{\beta} + \bar{\varphi}_2{\left(T_{0} \right)} \varphi_{2}{\left(T_{0},T_{1} \right)} c_{1}$"
    assert sympy_internal_names(good) == []
    good = r"$\frac{f_1(N, \theta)}{g(N)} + e^{i\theta} + D_{1}\bar{\Phi}$ of (14), \dot{u}(t), the fact(s)"
    assert sympy_internal_names(good) == []


def test_the_printed_latex_uses_the_papers_names():
    """The LaTeX copied from the paper (ERRATA.md's printed forms) has no sympy-internal name; nor has the
    LaTeX of the derived forms' names as ERRATA.md prints them (the code's Φ, Φ̄, D₁Φ, e^{iθ} renamed)."""
    from sloshrom.derivation.printed_latex import PRINTED_LATEX

    for eq, entry in PRINTED_LATEX.items():
        assert sympy_internal_names(" ".join(entry.pieces)) == [], eq
    d, dc, x, xc = PR.PRINTED["(35)"].forms["symbols"]
    from sloshrom.derivation.slow_invariant_manifold import ETH

    shown = display_latex(x**2 * xc + d + dc / ETH)
    assert sympy_internal_names(shown) == [] and sympy_internal_names(sp.latex(x**2 * xc + d + dc / ETH)) != []


#: where other documents cite ERRATA.md (docs/ is a published copy of these, refreshed by the build)
_CITING = ["workflow/report/*.rst", "notebooks/*.ipynb", "src/**/*.py", "README.md", "CONTRIBUTING.md"]
#: how the documents name an erratum's equation besides its label in ERRATA.md
_LABEL_ALIASES = {"App. C γ₂": ("Appendix C's γ₂", "Appendix C's γ2"), "App. E ρ₂": ("Appendix E's ρ₂",)}


def test_errata_are_cited_by_their_e_number_and_equation(recs):
    """Every citation of an erratum (``ERRATA E5``, ``Erratum E8``) names a row that is an erratum under that
    number (errata_numbers), with the row's equation next to it; the hand-started table's ``#n`` is gone."""
    from sloshrom.derivation.errata import errata_numbers

    label = {n: eq for eq, n in errata_numbers(recs).items()}
    found = 0
    for pattern in _CITING:
        for f in sorted(ROOT.glob(pattern)):
            text = f.read_text(encoding="utf-8")
            assert not re.search(r"(?:ERRATA|[Ee]rratum)\s*#\d", text), f"{f}: an old-style ERRATA #n citation"
            for m in re.finditer(r"(?:ERRATA|Erratum)\s+(E\d+)\b", text):
                found += 1
                eq = label.get(m.group(1))
                assert eq is not None, f"{f}: {m.group(0)} is no erratum"
                near = text[max(0, m.start() - 100) : m.end() + 40]
                assert any(a in near for a in (eq, *_LABEL_ALIASES.get(eq, ()))), f"{f}: {m.group(0)} is {eq}: {near!r}"
    assert found > 0  # the figure captions and notebooks of Figs. 5–8 cite errata
