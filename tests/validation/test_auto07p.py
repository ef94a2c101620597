"""sloshrom.validation: the models given to AUTO-07p, the comparison table, the missing-tool message, the
refined full-model points, and (slow, needs gfortran and bifpy) AUTO-07p itself on (11)."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from sloshrom.averaged.hopf import hopf_points_closed
from sloshrom.averaged.saddle_node import sn_points
from sloshrom.averaged.slow_flow import averaged_rhs_real
from sloshrom.model.equations_of_motion import rhs_uv
from sloshrom.model.params import Params
from sloshrom.validation import auto07p, auto07p_table

FIG6_8 = dict(eps=0.05, k=4.0 / 3.0, sigma=5.0, beta=5.0)


# --------------------------------------------------------------------------------------------------
# the models
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "base", [FIG6_8, dict(eps=0.1, k=1.0, sigma=-2.0, beta=1.0), dict(eps=0.3, k=-0.7, sigma=0.4, beta=2.5)]
)
def test_averaged_rhs_auto_is_eq_11(base):
    rng = np.random.default_rng(1)
    for _ in range(20):
        lam, A = rng.uniform(0, 1), rng.uniform(0, 3)
        y = rng.normal(size=4)
        p = Params(**base, lam=lam, A=A)
        np.testing.assert_allclose(
            auto07p.averaged_rhs_auto(y, [A, lam], p), averaged_rhs_real(0.0, y, p), rtol=1e-13, atol=1e-15
        )


def test_oscillator_limit_cycle_is_sin_cos():
    # on the cycle the vector field is the derivative of (sin tau, cos tau) ...
    for tau in np.linspace(0, 2 * np.pi, 13):
        x, y = auto07p.oscillator_cycle(tau)
        assert (x, y) == (math.sin(tau), math.cos(tau))
        np.testing.assert_allclose(auto07p.oscillator_rhs(x, y), [math.cos(tau), -math.sin(tau)], atol=1e-15)
    # ... and integrating from (0, 1) at tau = 0 gives y = cos tau (the forcing of (5)), x = sin tau
    sol = solve_ivp(
        lambda t, z: auto07p.oscillator_rhs(*z), (0, 6 * np.pi), [0.0, 1.0], rtol=1e-12, atol=1e-12, dense_output=True
    )
    t = np.linspace(0, 6 * np.pi, 50)
    np.testing.assert_allclose(sol.sol(t)[1], np.cos(t), atol=1e-9)
    np.testing.assert_allclose(sol.sol(t)[0], np.sin(t), atol=1e-9)
    # the cycle attracts: from off the cycle the radius returns to 1
    off = solve_ivp(lambda t, z: auto07p.oscillator_rhs(*z), (0, 20), [0.0, 0.5], rtol=1e-10, atol=1e-12)
    assert abs(np.hypot(*off.y[:, -1]) - 1.0) < 1e-8


def test_full_rhs_auto_equals_rhs_uv_on_the_cycle():
    rng = np.random.default_rng(2)
    for _ in range(20):
        p = Params(**FIG6_8, lam=rng.uniform(0, 1), A=rng.uniform(0, 3))
        y, tau = rng.normal(size=4), rng.uniform(0, 2 * np.pi)
        s = list(y) + list(auto07p.oscillator_cycle(tau))
        f = auto07p.full_rhs_auto(s, [p.A, p.lam], p)
        np.testing.assert_allclose(f[:4], rhs_uv(tau, y, p), rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(f[4:], [math.cos(tau), -math.sin(tau)], atol=1e-15)


# --------------------------------------------------------------------------------------------------
# the comparison
# --------------------------------------------------------------------------------------------------


def test_rel_diff_and_verdict():
    assert auto07p_table.rel_diff(1.0, 1.0) == 0.0
    assert auto07p_table.rel_diff(0.0, 0.0) == 0.0
    assert auto07p_table.rel_diff(2.0, 1.0) == pytest.approx(0.5)
    assert auto07p_table.rel_diff(1.0, 2.0) == pytest.approx(0.5)
    assert math.isnan(auto07p_table.rel_diff(1.0, math.nan))
    assert auto07p_table.verdict(1e-7, 1e-6) == "pass"
    assert auto07p_table.verdict(1e-6, 1e-6) == "pass"
    assert auto07p_table.verdict(1.1e-6, 1e-6) == "fail"
    assert auto07p_table.verdict(math.nan, 1e-6) == "fail"


def test_pair_nearest_pairs_closest_and_keeps_the_unpaired():
    pairs = auto07p_table.pair_nearest([1.0, 2.0, 5.0], [2.01, 0.99])
    assert sorted(p for p in pairs if None not in p) == [(0, 1), (1, 0)]
    assert (2, None) in pairs and len(pairs) == 3
    assert auto07p_table.pair_nearest([], [3.0]) == [(None, 0)]


def test_point_rows_tolerances_and_missing_points():
    rows = auto07p_table.point_rows("averaged", "s", "fold", 0.1, [1.0, 2.0, 3.0], [1.0 + 5e-7, 2.0 + 5e-6], "m")
    by_A = {r["A_sloshrom"]: r for r in rows}
    assert by_A[1.0]["verdict"] == "pass" and by_A[1.0]["tolerance"] == 1e-6
    assert by_A[2.0]["verdict"] == "fail"  # 2.5e-6 > 1e-6
    assert by_A[3.0]["verdict"] == "fail" and "sloshrom only" in by_A[3.0]["note"]
    rows = auto07p_table.point_rows("full", "s", "torus", 0.1, [], [1.4], "m")
    assert rows[0]["verdict"] == "fail" and rows[0]["note"] == "found by AUTO only"
    assert auto07p_table.point_rows("full", "s", "torus", 0.1, [1.4], [1.4 * (1 + 0.9e-4)], "m")[0]["verdict"] == "pass"
    assert auto07p_table.point_rows("full", "s", "fold", 0.1, [1.4], [1.4 + 2e-4], "m")[0]["verdict"] == "fail"
    df = auto07p_table.table(rows)
    assert list(df.columns) == auto07p_table.COLUMNS


def test_codim2_rows_uses_the_worse_of_lambda_and_A_and_explains_spurious_points():
    ours = [("cusp", 0.5, 2.0), ("bautin", 0.26, 1.6)]
    theirs = [("cusp", 0.5, 2.0 * (1 + 2e-5)), ("bautin", 0.26 * (1 + 1e-6), 1.6), ("bautin", 0.24, 1.64)]
    rows = auto07p_table.codim2_rows("s", ours, theirs, "m", explain=lambda k, l, a: "pole" if l == 0.24 else None)
    cusp = [r for r in rows if r["kind"] == "cusp"]
    assert cusp[0]["verdict"] == "fail" and cusp[0]["rel_diff"] == pytest.approx(2e-5, rel=1e-3)
    b = sorted((r for r in rows if r["kind"] == "bautin"), key=lambda r: r["lam"])
    assert b[0]["verdict"] == "n/a" and "pole" in b[0]["note"]
    assert b[1]["verdict"] == "pass"
    # without an explanation an AUTO-only point fails
    rows = auto07p_table.codim2_rows("s", ours, theirs, "m")
    assert sum(r["verdict"] == "fail" for r in rows) == 2
    assert auto07p_table.failures(auto07p_table.table(rows))["kind"].tolist() == ["bautin", "cusp"]


def test_summary_markdown_counts_verdicts():
    df = auto07p_table.table(auto07p_table.point_rows("averaged", "s", "hopf", 0.1, [1.0, 2.0, 3.0], [1.0, 2.0], "m"))
    md = auto07p_table.summary_markdown(df, {"seconds": 1.0, "notes": ["a note"]})
    assert "3 points: 2 pass, 1 fail, 0 n/a" in md and "- a note" in md and md.count("| averaged |") == 3


# --------------------------------------------------------------------------------------------------
# without the compiler or bifpy
# --------------------------------------------------------------------------------------------------


def test_missing_compiler_gives_the_install_message(monkeypatch):
    monkeypatch.setattr(auto07p.shutil, "which", lambda name: None)
    assert any("gfortran" in m for m in auto07p.missing_tools())
    with pytest.raises(auto07p.AutoUnavailable) as e:
        auto07p.require_auto()
    msg = str(e.value)
    assert "gfortran" in msg and "apt-get install gfortran" in msg and 'pip install -e ".[validation]"' in msg
    # the workflow job stops with the same message before any computation
    with pytest.raises(auto07p.AutoUnavailable, match="gfortran"):
        auto07p_table.auto07p_job({"validation": {}}, [])


def test_missing_bifpy_gives_the_install_message(monkeypatch):
    real = auto07p.importlib.util.find_spec
    monkeypatch.setattr(
        auto07p.importlib.util, "find_spec", lambda name, *a: None if name == "bifpy" else real(name, *a)
    )
    with pytest.raises(auto07p.AutoUnavailable) as e:
        auto07p.require_auto()
    assert "bifpy" in str(e.value) and 'pip install -e ".[validation]"' in str(e.value)
    assert "gfortran (" not in str(e.value) or auto07p.shutil.which("gfortran") is None


# --------------------------------------------------------------------------------------------------
# the config section
# --------------------------------------------------------------------------------------------------


def test_config_section_resolves_and_rejects_unknown_keys():
    from sloshrom.pipeline.config import ConfigError, load_schema, read_config, resolve_config

    cfg = read_config()
    v = cfg["validation"]
    assert v["parameter_sets"]["fig6_8"] == {k: cfg["parameter_sets"]["fig6_8"][k] for k in FIG6_8}
    assert len(v["parameter_sets"]) >= 3
    import yaml
    from sloshrom.pipeline.config import repo_root

    raw = yaml.safe_load((repo_root() / "config.yaml").read_text())
    bad = copy.deepcopy(raw)
    bad["validation"]["full"]["unknown"] = 1
    with pytest.raises(ConfigError):
        resolve_config(bad, load_schema())


# --------------------------------------------------------------------------------------------------
# AUTO-07p itself
# --------------------------------------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.skipif(
    bool(auto07p.missing_tools()),
    reason="AUTO-07p needs " + " and ".join(auto07p.missing_tools()) + "; install: " + auto07p.INSTALL_HINT,
)
@pytest.mark.parametrize("lam", [0.1, 0.2])
def test_auto_folds_and_hopf_points_of_eq_11_at_fig6_8(lam):
    p = Params(**FIG6_8, lam=lam, A=0.0)
    got = auto07p.averaged_one_parameter(p, [lam], 6.0)
    folds = np.sort([a.A for a in got if a.kind == "fold"])
    hopf = np.sort([a.A for a in got if a.kind == "hopf"])
    assert all(a.lam == lam for a in got)
    np.testing.assert_allclose(folds, np.sort(sn_points(p)[0]), rtol=1e-6)
    np.testing.assert_allclose(hopf, hopf_points_closed(p), rtol=1e-6)
