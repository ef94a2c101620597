"""``import sloshrom`` is lazy (PEP 562): the public names resolve on first use, and a user of the parameter
object alone does not import numba or scipy (issue 12: their import was ~29 % of a figure notebook's time)."""

import subprocess
import sys

import sloshrom

HEAVY = ("numba", "scipy")


def _modules_after(code: str) -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", code + "\nimport sys\nprint(' '.join(sorted(sys.modules)))"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    return set(out)


def test_params_alone_does_not_import_numba_or_scipy():
    mods = _modules_after("import sloshrom\np = sloshrom.Params(eps=0.05, sigma=5.0, beta=5.0, k=1.0, lam=0.1, A=1.0)")
    assert not any(m.split(".")[0] in HEAVY for m in mods), sorted(m for m in mods if m.split(".")[0] in HEAVY)


def test_a_simulation_name_imports_numba_on_first_use():
    assert "numba" in _modules_after("import sloshrom\nsloshrom.simulate")


def test_every_public_name_resolves():
    for name in sloshrom.__all__:
        assert getattr(sloshrom, name) is not None, name
    assert set(sloshrom.__all__) <= set(dir(sloshrom))
    from sloshrom import Params, classify_regime, simulate  # noqa: F401  (from-imports go through __getattr__)

    assert sloshrom.full.simulation.simulate is simulate  # a layer is reachable as an attribute


def test_unknown_name_is_an_attribute_error():
    import pytest

    with pytest.raises(AttributeError, match="no_such_name"):
        sloshrom.no_such_name


def test_averaged_modules_import_scipy_optimize_only_when_a_root_is_searched():
    """The closed forms and the plotting layer do not pay for scipy.optimize (~0.4 s, issue 12): Figs. 5, 7 and 9
    use only closed forms. Finding the fixed points of (11) (Brent's method) imports it, on first use."""
    mods = _modules_after(
        "import sloshrom.averaged.fixed_points, sloshrom.averaged.saddle_node, "
        "sloshrom.averaged.hopf, sloshrom.averaged.slow_invariant_manifold, "
        "sloshrom.averaged.branch_scan, sloshrom.studies.parameter_maps, sloshrom.figures.plotting"
    )
    assert "scipy.optimize" not in mods
    assert "scipy.optimize" in _modules_after(
        "import sloshrom\nsloshrom.fixed_points(sloshrom.Params(eps=0.05, sigma=5.0, beta=5.0, k=1.0, lam=0.1, A=1.0))"
    )


def test_plotting_does_not_import_pyplot():
    """A figure of sloshrom.figures.plotting is not a pyplot figure (the inline backend would draw it twice)."""
    assert "matplotlib.pyplot" not in _modules_after("import sloshrom.figures.plotting, sloshrom.figures.time_history")


def test_the_workflow_definition_does_not_import_numba_or_scipy():
    """Every Snakemake start (each build, each dry run, each job on a cluster) runs the Snakefile: the library
    imports of its rule files (their import lines, run as written) cost no numba or scipy (~0.3 s a start)."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    lines = [
        line
        for smk in [root / "Snakefile", *sorted((root / "workflow" / "rules").glob("*.smk"))]
        for line in smk.read_text().splitlines()
        if line.startswith(("from sloshrom", "import sloshrom"))
    ]
    assert any("sloshrom.pipeline import" in line and "jobs" in line for line in lines), lines
    mods = _modules_after("\n".join(lines))
    assert "sloshrom.pipeline.jobs" in mods and "sloshrom.studies.regime_cases" in mods
    assert not any(m.split(".")[0] in HEAVY for m in mods), sorted(m for m in mods if m.split(".")[0] in HEAVY)
