"""The figure workflow: notebooks, config and schema, rule dependencies, and an end-to-end build.

Fast tests check the stored notebooks, the config/schema pair, the lint and the refusal of a bad
config. The slow end-to-end test builds everything in a temporary copy of the repository (as a
fresh clone would), checks the CSVs against the library, then checks the rebuild behaviour: no-op,
params- and library-triggered reruns of exactly the affected figures, a failing notebook that
leaves no figure, and a byte-identical forced rebuild.
"""
from __future__ import annotations

import ast
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import jsonschema
import numpy as np
import pytest
import yaml

import sloshrom as s
from sloshrom.averaged.hopf import hopf_points_closed
from sloshrom.averaged.fixed_points import branch_forcing
from sloshrom.figures.plotting import read_figure_csv
from sloshrom.averaged.saddle_node import sn_forcing_closed

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())
SCHEMA = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
NOTEBOOKS = sorted((ROOT / "notebooks").glob("fig*.ipynb"))
#: figure (config section, rule) -> notebook stem, as in workflow/rules/figures.smk
FIGURES = {nb.stem.split("_")[0]: nb.stem for nb in NOTEBOOKS}
PAPER_FIGURES = ["fig02", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "fig12",
                 "fig13", "fig14d", "fig15c"]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def _code_cells(nb):
    return [c for c in nb["cells"] if c["cell_type"] == "code"]


def _parameters(nb) -> dict:
    """Defaults of the cell tagged `parameters`: plain annotated assignments `name: type = literal`."""
    cell = _code_cells(nb)[0]
    out = {}
    for node in ast.parse("".join(cell["source"])).body:
        assert isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name), ast.dump(node)
        out[node.target.id] = ast.literal_eval(node.value)
    return out


def test_every_paper_figure_has_one_notebook():
    assert sorted(FIGURES) == sorted(PAPER_FIGURES)
    rules = (ROOT / "workflow" / "rules" / "figures.smk").read_text()
    for fig, nb in FIGURES.items():
        assert f'"{fig}": "{nb}"' in rules


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_is_stored_clean_and_thin(path):
    nb = json.loads(path.read_text())
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    assert nb["metadata"]["language_info"]["name"] == "python"
    code = _code_cells(nb)
    assert "parameters" in code[0]["metadata"].get("tags", [])
    assert all(not c["outputs"] and c["execution_count"] is None for c in code)
    assert len(code) <= 7
    tree = ast.parse("\n".join("".join(c["source"]) for c in code))
    assert not [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.ClassDef, ast.Lambda))]
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    assert any(m.startswith("sloshrom") for m in imported)
    assert imported <= {"numpy", "sloshrom"} | {m for m in imported if m.startswith("sloshrom.")}


@pytest.mark.parametrize("fig", PAPER_FIGURES)
def test_notebook_defaults_are_the_config_section(fig):
    """The parameters cell documents the same values papermill injects from config.yaml."""
    params = _parameters(json.loads((ROOT / "notebooks" / f"{FIGURES[fig]}.ipynb").read_text()))
    expected = {**CONFIG[fig], "dpi": CONFIG["figure_output"]["dpi"], "output_stem": f"paper_figures/{fig}"}
    assert params == expected
    for name, value in params.items():
        assert type(value) is type(expected[name]), name  # plain typed: 1.0 stays a float


def test_config_validates_and_figure_sections_are_strict():
    jsonschema.validate(CONFIG, SCHEMA)
    bad = json.loads(json.dumps(CONFIG))
    bad["fig09"]["N_mx"] = 1.0
    with pytest.raises(jsonschema.ValidationError, match="N_mx"):
        jsonschema.validate(bad, SCHEMA)
    other = {**CONFIG, "some_other_stage": {"anything": 1}}  # other stages add their sections
    jsonschema.validate(other, SCHEMA)


def _run(args, cwd, env=None, check=True):
    proc = subprocess.run(SNAKEMAKE + args, cwd=cwd, env=env, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def test_lint_is_clean():
    proc = _run(["--lint", "--nolock"], ROOT)
    assert "Congratulations" in proc.stdout + proc.stderr


def _jobs(dry_run_output: str) -> dict[str, int]:
    """Job counts of a dry run ('Job stats' table)."""
    m = re.search(r"Job stats:\n(.*?)\n\n", dry_run_output, re.S)
    if not m:
        return {}
    rows = [ln.split() for ln in m.group(1).splitlines()[2:]]
    return {r[0]: int(r[1]) for r in rows if len(r) == 2 and r[0] != "total"}


def test_library_dependencies_of_the_rules():
    """A notebook depends on the sloshrom modules it uses, transitively, and on no others."""
    out = _run(["-n", "--nolock", "--forceall", "fig08", "fig13", "fig02"], ROOT).stdout
    inputs = {}
    for block in out.split("\nrule ")[1:]:
        name = block.split(":")[0].strip()
        m = re.search(r"input: (.*)", block)
        inputs[name] = set(m.group(1).split(", ")) if m else set()
    lib = lambda m: f"src/sloshrom/{m}.py"  # noqa: E731
    assert {lib("averaged/bifurcation_diagram"), lib("averaged/stability"), lib("averaged/hopf"),
            lib("figures/plotting")} <= inputs["fig08"]
    assert lib("full/simulation") not in inputs["fig08"] and lib("figures/time_history") not in inputs["fig08"]
    assert {lib("full/simulation"), lib("figures/time_history"), lib("averaged/slow_invariant_manifold")} <= inputs["fig13"]
    assert inputs["fig02"] & {lib(m) for m in ("full/simulation", "averaged/hopf", "averaged/fixed_points")} == set()
    assert all(lib("__init__") not in v for v in inputs.values())


def test_bad_config_is_refused_before_any_job(tmp_path):
    overlay = tmp_path / "bad.yaml"
    overlay.write_text("fig08:\n  lams: [-0.6, 0.4, 0.1]\n")
    proc = _run(["-n", "--nolock", "--configfile", "config.yaml", str(overlay)], ROOT, check=False)
    msg = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "config key fig08.lams.0 = -0.6 is invalid" in msg and "read by rule fig08" in msg
    assert "minimum" in msg and "no job was run" in msg


# ------------------------------------------------------------------ end to end (slow)

IGNORE = shutil.ignore_patterns(".git", ".venv", "venv", ".snakemake", "results", "__pycache__", "*.egg-info",
                                ".pytest_cache", ".hypothesis", "*.png", "*.pdf", "*.csv", "report.html",
                                "MANIFEST.json")


def _hashes(repo: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted((repo / "paper_figures").iterdir()) if p.suffix in (".png", ".pdf", ".csv")}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A fresh copy of the repository (no outputs, no caches) built with `snakemake -c2 paper_figures` + the CI overlay."""
    repo = tmp_path_factory.mktemp("clone") / "sloshrom"
    shutil.copytree(ROOT, repo, ignore=IGNORE)
    assert not list((repo / "paper_figures").glob("*.png"))
    env = {**os.environ, "PYTHONPATH": str(repo / "src")}
    # the paper's figures (this stage); other stages (regimes, errata, ...) have their own end-to-end tests
    args = ["-c2", "paper_figures", "--configfile", "config.yaml", "tests/config_ci.yaml"]
    _run(args, repo, env)
    return repo, env, args, _hashes(repo)


def _csv(repo, fig):
    return read_figure_csv(repo / "paper_figures" / f"{fig}.csv")


@pytest.mark.slow
def test_every_figure_exists_with_png_pdf_csv_and_html(built):
    from PIL import Image

    repo, *_ = built
    for fig, nb in FIGURES.items():
        for ext in ("png", "pdf", "csv"):
            assert (repo / "paper_figures" / f"{fig}.{ext}").stat().st_size > 0
        with Image.open(repo / "paper_figures" / f"{fig}.png") as im:
            assert min(im.info["dpi"]) >= 199.99
        assert (repo / "results" / "notebooks" / f"{nb}.html").exists()
        assert (repo / "results" / "notebooks" / f"{nb}.ipynb").exists()


@pytest.mark.slow
def test_fig8_markers_sit_at_the_sn_and_hopf_points(built):
    repo, *_ = built
    df, cfg = _csv(repo, "fig08"), CONFIG["fig08"]
    base = s.Params(eps=cfg["eps"], sigma=cfg["sigma"], beta=cfg["beta"], k=cfg["k"], lam=0.1, A=0.0)
    for panel, lam in zip("abc", cfg["lams"]):
        p = base.replace(lam=lam)
        sn = df[(df.panel == panel) & (df.series == "SN")].sort_values("x")
        hopf = df[(df.panel == panel) & (df.series == "Hopf")].sort_values("x")
        # against the library's numerical loci (same route) and against the closed forms (16), (24)
        assert sn["x"].tolist() == pytest.approx(s.sn_locus(p).tolist(), rel=1e-12)
        assert sn["x"].tolist() == pytest.approx(sn_forcing_closed(p).tolist(), rel=1e-7)
        if hopf.size:
            assert hopf["x"].tolist() == pytest.approx(s.hopf_locus(p).tolist(), rel=1e-12)
            assert hopf["x"].tolist() == pytest.approx(hopf_points_closed(p).tolist(), rel=1e-6)
        # the markers sit on the drawn branch: N0 of the marker gives back A through (13)
        for A, N in zip(pd_list(sn["x"]) + pd_list(hopf["x"]), pd_list(sn["y"]) + pd_list(hopf["y"])):
            assert float(branch_forcing(p, N)) == pytest.approx(A, rel=1e-9)
    counts = {pn: (len(df[(df.panel == pn) & (df.series == "SN")]), len(df[(df.panel == pn) & (df.series == "Hopf")]))
              for pn in "abc"}
    assert counts == {"a": (0, 0), "b": (2, 0), "c": (2, 2)}


def pd_list(col):
    return [float(v) for v in col]


def _final_envelope(df, panel):
    env = df[(df.panel == panel) & (df.series == "N")]
    return env["y"].to_numpy()


@pytest.mark.slow
def test_time_histories_show_the_claimed_regimes(built):
    repo, *_ = built
    # Fig. 11: the two runs end on different stable periodic solutions of (11)
    c = CONFIG["fig11"]
    p = s.Params(eps=c["eps"], sigma=c["sigma"], beta=c["beta"], k=c["k"], lam=c["lam"], A=c["A"])
    lo, hi = sorted(f.N for f in s.fixed_points(p) if f.stable)
    df = _csv(repo, "fig11")
    a, b = _final_envelope(df, "a_time"), _final_envelope(df, "b_time")
    assert a[-1] == pytest.approx(lo, rel=0.03) and b[-1] == pytest.approx(hi, rel=0.03)
    assert np.ptp(a[-400:]) < 1e-3 and np.ptp(b[-400:]) < 1e-3
    # Fig. 13 and 15c: strongly modulated envelope (relaxation between the SIM branches)
    for fig in ("fig13", "fig15c"):
        N = _final_envelope(_csv(repo, fig), "time")
        late = N[len(N) // 2:]
        assert late.max() - late.min() > 0.8, fig
    # Fig. 10: a single periodic solution, reached
    c = CONFIG["fig10"]
    p = s.Params(eps=c["eps"], sigma=c["sigma"], beta=c["beta"], k=c["k"], lam=c["lam"], A=c["A"])
    (fp,) = s.fixed_points(p)
    N = _final_envelope(_csv(repo, "fig10"), "time")
    assert N[-1] == pytest.approx(fp.N, rel=0.01) and np.ptp(N[-400:]) < 1e-4
    # Fig. 14d: beatings, a persistent weak modulation
    N = _final_envelope(_csv(repo, "fig14d"), "time")
    late = N[len(N) // 2:]
    assert 0.1 < late.max() - late.min() < 0.5


@pytest.mark.slow
def test_static_figures_against_the_library(built):
    from sloshrom.model.linear_sloshing import modal_mass_ratios
    from sloshrom.averaged.slow_invariant_manifold import sim_curve, sim_folds

    repo, *_ = built
    df = _csv(repo, "fig02")
    m1 = df[df.series == "m1/mF"]
    assert np.allclose(m1["y"], modal_mass_ratios(m1["x"].to_numpy(), 1)[0], rtol=1e-14)
    c = CONFIG["fig04"]
    p = s.Params(eps=c["eps"], sigma=c["sigma"], beta=c["beta"], k=c["k"], lam=0.0, A=0.0)
    cusp = _csv(repo, "fig04").query("series == 'cusp (17)-(18)'")
    assert (cusp["x"].item(), cusp["y"].item()) == pytest.approx((s.a_sn_critical(p), s.lambda_sn_critical(p)))
    folds = _csv(repo, "fig09").query("series == 'folds (32)'")
    c = CONFIG["fig09"]
    assert folds["x"].tolist() == pytest.approx(list(sim_folds(c["lam"], c["k"])), rel=1e-14)
    assert folds["y"].tolist() == pytest.approx(sim_curve(folds["x"].to_numpy(), c["lam"], c["k"]).tolist())


@pytest.mark.slow
def test_report_holds_every_figure_with_its_caption(built, tmp_path):
    repo, env, args, _ = built
    _run(["--report", str(tmp_path / "report.html")] + args[1:], repo, env)  # report of the paper_figures target
    html = (tmp_path / "report.html").read_text(encoding="utf-8")
    for fig in FIGURES:
        assert f"{fig}.png" in html
    assert "Not reproduced" in html and "strongly modulated response" in html


@pytest.mark.slow
def test_rebuild_behaviour(built, tmp_path):
    repo, env, args, first = built
    figure_jobs = lambda out: {j for j in _jobs(out) if j in FIGURES}  # noqa: E731

    # a second run has nothing to do
    out = _run(["-n"] + args, repo, env).stdout
    assert "Nothing to be done" in out, out

    # one figure's config section changed: only that figure reruns (params trigger)
    overlay = tmp_path / "change.yaml"
    overlay.write_text("fig09:\n  N_max: 1.3\n")
    out = _run(["-n"] + args + [str(overlay)], repo, env).stdout
    assert figure_jobs(out) == {"fig09"}, out
    # the shared output section reruns every figure
    overlay.write_text("figure_output:\n  dpi: 250\n")
    assert figure_jobs(_run(["-n"] + args + [str(overlay)], repo, env).stdout) == set(FIGURES)

    # a library module changed: exactly the figures importing it rerun
    for module, expected in [("bifurcation_diagram", {"fig08"}),
                             ("simulation", {"fig10", "fig11", "fig12", "fig13", "fig14d", "fig15c"}),
                             ("linear_sloshing", {"fig02"})]:
        src = repo / "src" / "sloshrom" / f"{module}.py"
        text = src.read_text()
        # a content change: Snakemake ignores a newer mtime when the file's checksum is unchanged
        src.write_text(text + "\n# changed\n")
        assert figure_jobs(_run(["-n"] + args, repo, env).stdout) == expected, module
        src.write_text(text)
    assert "Nothing to be done" in _run(["-n"] + args, repo, env).stdout

    # a bad value is refused with its message, before any job
    overlay.write_text("fig06:\n  n_lam: 1\n")
    proc = _run(args + [str(overlay)], repo, env, check=False)
    assert proc.returncode != 0 and "config key fig06.n_lam = 1 is invalid" in proc.stdout + proc.stderr
    assert _hashes(repo) == first

    # a notebook that fails fails its job, leaves no figure, and the log names notebook and cell
    overlay.write_text("fig09:\n  lam: 0.7\n")  # valid for the schema; the SIM has no folds for lam > 1/sqrt(3)
    proc = _run(args + [str(overlay)], repo, env, check=False)
    assert proc.returncode != 0
    assert not list((repo / "paper_figures").glob("fig09.*"))
    assert not (repo / "results" / "notebooks" / "fig09_sim.ipynb").exists()
    log = (repo / "results" / "logs" / "fig09.log").read_text()
    assert "fig09_sim.ipynb" in log and re.search(r'Exception encountered at "In \[\d+\]"', log)
    assert "ParameterError" in log and "lam = 0.7 is not allowed" in log

    # rebuilding everything from scratch gives byte-identical PNG, PDF and CSV
    _run(args + ["--forceall"], repo, env)
    assert _hashes(repo) == first
