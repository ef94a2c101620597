"""The figure workflow: notebooks, config and schema, rule dependencies, and an end-to-end build.

Fast tests check the stored notebooks, the config/schema pair, the lint, the refusal of a bad
config, that the rules' inputs and parameters are what sloshrom.pipeline computes (one dry run),
and which Python the commands call (plain and under --sdm conda). The plumbing itself is tested
in tests/pipeline/. The slow end-to-end test builds everything in a temporary copy of the repository (as a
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
import shlex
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
from sloshrom.derivation.cache import cache_key
from sloshrom.pipeline import config as pipeline_config
from sloshrom.pipeline.dependencies import module_sources, notebook_sources
from sloshrom.pipeline.jobs import job_sources

from conftest import FIGURES_ARGS, build_env, copy_build

ROOT = Path(__file__).resolve().parents[2]
#: config.yaml as written (the schema validates this) and as the rules read it (parameter sets filled in)
RAW_CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())
CONFIG = pipeline_config.read_config(ROOT / "config.yaml")
SCHEMA = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
NOTEBOOKS = sorted((ROOT / "notebooks").glob("fig*.ipynb"))
#: figure (config section, rule) -> notebook stem, as in workflow/rules/figures.smk
FIGURES = {nb.stem.split("_")[0]: nb.stem for nb in NOTEBOOKS}
PAPER_FIGURES = [
    "fig02",
    "fig04",
    "fig05",
    "fig06",
    "fig07",
    "fig08",
    "fig09",
    "fig10",
    "fig11",
    "fig12",
    "fig13",
    "fig14d",
    "fig15c",
]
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


def test_config_validates_and_every_section_is_strict():
    jsonschema.validate(RAW_CONFIG, SCHEMA)
    jsonschema.validate(CONFIG, SCHEMA)  # the resolved form too: every section complete
    bad = json.loads(json.dumps(RAW_CONFIG))
    bad["fig09"]["N_mx"] = 1.0
    with pytest.raises(jsonschema.ValidationError, match="N_mx"):
        jsonschema.validate(bad, SCHEMA)
    other = {**RAW_CONFIG, "some_other_stage": {"anything": 1}}  # a new stage adds its section to the schema
    with pytest.raises(jsonschema.ValidationError, match="'some_other_stage' was unexpected"):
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


def test_library_dependencies_of_the_notebooks():
    """A notebook depends on the sloshrom modules it uses, transitively, and on no others."""
    lib = lambda m: f"src/sloshrom/{m}.py"  # noqa: E731
    src = lambda fig: set(notebook_sources(ROOT, f"notebooks/{FIGURES[fig]}.ipynb"))  # noqa: E731
    fig08, fig13, fig02 = src("fig08"), src("fig13"), src("fig02")
    assert {
        lib("averaged/bifurcation_diagram"),
        lib("averaged/stability"),
        lib("averaged/hopf"),
        lib("figures/plotting"),
    } <= fig08
    assert lib("full/simulation") not in fig08 and lib("figures/time_history") not in fig08
    assert {lib("full/simulation"), lib("figures/time_history"), lib("averaged/slow_invariant_manifold")} <= fig13
    assert fig02 & {lib(m) for m in ("full/simulation", "averaged/hopf", "averaged/fixed_points")} == set()
    assert all(not p.endswith("__init__.py") for p in fig08 | fig13 | fig02)


def _dry_run_jobs(out: str) -> dict[str, dict]:
    """rule -> {"input": [...], "args": shell command split} of a `snakemake -n -p` output (first job of each rule)."""
    jobs = {}
    for block in out.split("\nrule ")[1:]:
        name = block.split(":")[0].strip()
        m, cmd = re.search(r"input: (.*)", block), re.search(r"Shell command: (.*)", block)
        jobs.setdefault(
            name, {"input": m.group(1).split(", ") if m else [], "args": shlex.split(cmd.group(1)) if cmd else []}
        )
    return jobs


def _arg(args, flag):
    return args[args.index(flag) + 1]


def test_the_rules_take_what_the_pipeline_computes():
    """End to end (one dry run): the rules' inputs are the notebook or job and the library files
    sloshrom.pipeline computes for it, their parameters the config sections with the sets filled in."""
    targets = ["fig08", "fig13", "fig02", "fig09", "regime_thresholds", "regime_figure_cases", "errata"]
    out = _run(["-n", "-p", "--nolock", "--forceall", *targets], ROOT).stdout
    jobs = _dry_run_jobs(out)
    assert set(targets) <= set(jobs)
    for fig in ("fig08", "fig13", "fig02", "fig09"):
        nb = f"notebooks/{FIGURES[fig]}.ipynb"
        assert jobs[fig]["input"] == [nb, *notebook_sources(ROOT, nb)], fig
        expected = {**CONFIG[fig], "dpi": CONFIG["figure_output"]["dpi"], "output_stem": f"paper_figures/{fig}"}
        assert json.loads(_arg(jobs[fig]["args"], "--parameters")) == expected, fig
    assert (
        json.loads(_arg(jobs["fig13"]["args"], "--parameters"))["beta"] == RAW_CONFIG["parameter_sets"]["fig13"]["beta"]
    )
    assert "sigma" not in json.loads(_arg(jobs["fig09"]["args"], "--parameters"))  # fig09 takes only k from its set
    for job in ("regime_thresholds", "regime_figure_cases"):
        assert jobs[job]["input"] == job_sources(ROOT, job), job
        assert jobs[job]["args"][jobs[job]["args"].index("-m") + 1 :][:2] == ["sloshrom.pipeline.jobs", job]
    prm = json.loads(_arg(jobs["regime_thresholds"]["args"], "--params"))
    assert prm["fig08"] == CONFIG["fig08"] and prm["fig13"] == CONFIG["fig13"]
    assert prm["regimes"]["maps"] == CONFIG["regimes"]["maps"]
    # ERRATA.md: the generator's files and the derivation, computed once by rule derivation
    derivation = f"results/.derivation_cache/derivation-{cache_key()}.pickle"
    assert jobs["errata"]["input"] == [*module_sources(ROOT, ["sloshrom.derivation.errata"]), derivation]
    assert _arg(jobs["derivation"]["args"], "--output") == derivation


def test_every_notebook_rule_passes_only_parameters_its_notebook_takes():
    """papermill gets, for every notebook rule, exactly keys of the notebook's parameters cell (no unknown
    parameter, e.g. a set's sigma for the Fig. 5 isoclines, which take only k and eps from it)."""
    out = _run(["-n", "-p", "--nolock", "--forceall"], ROOT).stdout
    seen = 0
    for block in out.split("\nrule ")[1:]:
        cmd = re.search(r"Shell command: (.*)", block)
        if not cmd or " -m sloshrom.pipeline.notebook " not in cmd.group(1):
            continue
        args = shlex.split(cmd.group(1))
        notebook = _arg(args, "sloshrom.pipeline.notebook")
        takes = set(_parameters(json.loads((ROOT / notebook).read_text())))
        given = set(json.loads(_arg(args, "--parameters")))
        assert given <= takes, (notebook, sorted(given - takes))
        seen += 1
    # the paper's figures, the atlas, the two tank figures, the errata figure, one per regime map, basins,
    # averaged-vs-full (the sweep's notebook is outside `all`)
    assert seen == len(PAPER_FIGURES) + 1 + 2 + 1 + len(CONFIG["regimes"]["maps"]) + 2


def _stub_conda(folder: Path) -> Path:
    """A `conda` that answers only the questions a dry run asks and fails (logging it) on anything else,
    e.g. creating an environment."""
    folder.mkdir(parents=True, exist_ok=True)
    calls = folder / "calls.log"
    stub = folder / "conda"
    info = json.dumps(
        {
            "conda_prefix": str(folder),
            "root_prefix": str(folder),
            "envs_dirs": [f"{folder}/envs"],
            "pkgs_dirs": [f"{folder}/pkgs"],
            "platform": "linux-64",
            "conda_version": "24.9.0",
        }
    )
    stub.write_text(f"""#!/bin/sh
case "$*" in
  "--version") echo "conda 24.9.0";;
  "info --json") echo '{info}';;
  "config --get channel_priority --json") echo '{{"get": {{"channel_priority": "strict"}}}}';;
  *) echo "$*" >> {shlex.quote(str(calls))}; echo "stub conda: refusing $*" >&2; exit 1;;
esac
""")
    stub.chmod(0o755)
    return calls


def _commands(out: str) -> dict[str, list[str]]:
    return {name: job["args"] for name, job in _dry_run_jobs(out).items() if job["args"]}


CONDA_TARGETS = ["fig02", "regime_thresholds", "errata", "results/notebooks/fig02_modal_masses.html"]


def _interpreters(cmds):
    """The interpreter of each command: the word before `-m` ($PWD, the job's working directory, is ROOT)."""
    return {name: args[args.index("-m") - 1].replace("$PWD", str(ROOT)) for name, args in cmds.items()}


def test_commands_run_the_interpreter_running_snakemake_without_conda():
    cmds = _commands(_run(["-n", "-p", "--nolock", "--forceall", *CONDA_TARGETS], ROOT).stdout)
    # (the HTML needs the notebook's verdict, hence the claims and their jobs too: all commands are checked)
    assert {"fig02", "regime_thresholds", "errata", "notebook_verdicts_1"} <= set(cmds)
    assert set(_interpreters(cmds).values()) == {sys.executable}


def _assert_conda_commands(proc, calls=None):
    assert proc.returncode == 0, proc.stdout + proc.stderr
    cmds = _commands(proc.stdout)
    # (the HTML needs the notebook's verdict, hence the claims and their jobs too: all commands are checked)
    assert {"fig02", "regime_thresholds", "errata", "notebook_verdicts_1"} <= set(cmds)
    assert set(_interpreters(cmds).values()) == {"python"}  # the activated environment's python
    assert "--conda-create-envs-only" not in proc.stdout
    if calls is not None:
        assert not calls.exists(), calls.read_text()  # no environment was created (or anything else asked)


def test_commands_run_the_environments_python_under_sdm_conda(tmp_path):
    """With --sdm conda every command calls `python` of the rule's activated environment (dry run)."""
    if shutil.which("conda") is None:
        pytest.skip(
            "conda is not installed: `snakemake -n --sdm conda` checks the conda installation before "
            "it prints any command (the stub-conda test below checks the commands without it)"
        )
    proc = _run(
        [
            "-n",
            "-p",
            "--nolock",
            "--forceall",
            "--sdm",
            "conda",
            "--conda-prefix",
            str(tmp_path / "envs"),
            "--",
            *CONDA_TARGETS,
        ],
        ROOT,
        check=False,
    )
    _assert_conda_commands(proc)


def test_commands_under_sdm_conda_with_a_stub_conda(tmp_path):
    """The same dry run where conda is a stub that only reports its version and settings: the commands call
    `python`, and no environment is built (the stub fails any other request and logs it)."""
    calls = _stub_conda(tmp_path / "bin")
    env = {**os.environ, "PATH": f"{tmp_path / 'bin'}{os.pathsep}{os.environ['PATH']}"}
    proc = _run(
        [
            "-n",
            "-p",
            "--nolock",
            "--forceall",
            "--sdm",
            "conda",
            "--conda-prefix",
            str(tmp_path / "envs"),
            "--",
            *CONDA_TARGETS,
        ],
        ROOT,
        env=env,
        check=False,
    )
    _assert_conda_commands(proc, calls)
    assert not (tmp_path / "envs").exists() or not any((tmp_path / "envs").iterdir())


def test_bad_config_is_refused_before_any_job(tmp_path):
    overlay = tmp_path / "bad.yaml"
    overlay.write_text("fig08:\n  lams: [-0.6, 0.4, 0.1]\n")
    proc = _run(["-n", "--nolock", "--configfile", "config.yaml", str(overlay)], ROOT, check=False)
    msg = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "config key fig08.lams.0 = -0.6 is invalid" in msg and "read by rule fig08" in msg
    assert "minimum" in msg and "no job was run" in msg


def test_an_unknown_parameter_set_or_section_is_refused_naming_it(tmp_path):
    overlay = tmp_path / "bad.yaml"
    overlay.write_text(
        "fig13:\n  parameter_set: fig31\nregimes:\n  basins:\n    smr_coexistence: {parameter_set: nope}\n"
    )
    proc = _run(["-n", "--nolock", "--configfile", "config.yaml", str(overlay)], ROOT, check=False)
    msg = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "no job was run" in msg
    known = ", ".join(sorted(RAW_CONFIG["parameter_sets"]))
    assert (
        f'config key fig13.parameter_set = "fig31" names no parameter set; the parameter sets (config section '
        f"parameter_sets) are: {known}" in msg
    )
    assert 'regimes.basins.smr_coexistence.parameter_set = "nope" names no parameter set' in msg
    overlay.write_text("fig13_extra:\n  lam: 0.1\n")
    proc = _run(["-n", "--nolock", "--configfile", "config.yaml", str(overlay)], ROOT, check=False)
    assert proc.returncode != 0 and "'fig13_extra' was unexpected" in proc.stdout + proc.stderr


# ------------------------------------------------------------------ end to end (slow)


def _hashes(repo: Path) -> dict[str, str]:
    return {
        p.name: hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted((repo / "paper_figures").iterdir())
        if p.suffix in (".png", ".pdf", ".csv")
    }


@pytest.fixture(scope="module")
def built(figures_build):
    """A fresh copy of the repository (no outputs, no caches) built with `snakemake -c2 paper_figures` + the CI
    overlay (conftest.py: figures_build, shared by the session; read it only, copy_build it to change it)."""
    repo, info = figures_build
    # the paper's figures (this stage); other stages (regimes, errata, ...) have their own end-to-end tests
    return repo, build_env(repo), FIGURES_ARGS, _hashes(repo)


def _csv(repo, fig):
    return read_figure_csv(repo / "paper_figures" / f"{fig}.csv")


@pytest.mark.slow
def test_every_figure_exists_with_png_pdf_csv_and_executed_notebook(built):
    from PIL import Image

    repo, *_ = built
    for fig, nb in FIGURES.items():
        for ext in ("png", "pdf", "csv"):
            assert (repo / "paper_figures" / f"{fig}.{ext}").stat().st_size > 0
        with Image.open(repo / "paper_figures" / f"{fig}.png") as im:
            assert min(im.info["dpi"]) >= 199.99
        # paper_figures executes each notebook (results/notebooks/executed/); its verdict (rule notebook_verdicts,
        # after the ledger) and HTML copy come with `all`, so that this target needs no regime stage
        assert (repo / "results" / "notebooks" / "executed" / f"{nb}.ipynb").exists()
        assert not (repo / "results" / "notebooks" / f"{nb}.html").exists()


@pytest.mark.slow
def test_fig8_markers_sit_at_the_sn_and_hopf_points(built):
    repo, *_ = built
    df, cfg = _csv(repo, "fig08"), CONFIG["fig08"]
    base = s.Params(eps=cfg["eps"], sigma=cfg["sigma"], beta=cfg["beta"], k=cfg["k"], lam=0.1, A=0.0)
    for panel, lam in zip("abc", cfg["lams"]):
        p = base.replace(lam=lam)
        sn = df[(df.panel == panel) & (df.series == "SN")].sort_values("x")
        # the Hopf markers: one series per criticality ("Hopf subcritical" / "Hopf supercritical")
        hopf = df[(df.panel == panel) & df.series.str.startswith("Hopf")].sort_values("x")
        sub = sorted(df[(df.panel == panel) & (df.series == "Hopf subcritical")]["x"])
        assert sub == pytest.approx(sorted(h.A for h in s.hopf_criticality(p) if h.kind == "subcritical"), rel=1e-9)
        # against the library's numerical loci (same route) and against the closed forms (16), (24)
        assert sn["x"].tolist() == pytest.approx(s.sn_locus(p).tolist(), rel=1e-9)
        assert sn["x"].tolist() == pytest.approx(sn_forcing_closed(p).tolist(), rel=1e-7)
        if hopf.size:
            assert hopf["x"].tolist() == pytest.approx(s.hopf_locus(p).tolist(), rel=1e-9)
            assert hopf["x"].tolist() == pytest.approx(hopf_points_closed(p).tolist(), rel=1e-6)
        # the markers sit on the drawn branch: N0 of the marker gives back A through (13)
        for A, N in zip(pd_list(sn["x"]) + pd_list(hopf["x"]), pd_list(sn["y"]) + pd_list(hopf["y"])):
            assert float(branch_forcing(p, N)) == pytest.approx(A, rel=1e-9)
    counts = {
        pn: (
            len(df[(df.panel == pn) & (df.series == "SN")]),
            len(df[(df.panel == pn) & df.series.str.startswith("Hopf")]),
        )
        for pn in "abc"
    }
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
        late = N[len(N) // 2 :]
        assert late.max() - late.min() > 0.8, fig
    # Fig. 10: a single periodic solution, reached
    c = CONFIG["fig10"]
    p = s.Params(eps=c["eps"], sigma=c["sigma"], beta=c["beta"], k=c["k"], lam=c["lam"], A=c["A"])
    (fp,) = s.fixed_points(p)
    N = _final_envelope(_csv(repo, "fig10"), "time")
    assert N[-1] == pytest.approx(fp.N, rel=0.01) and np.ptp(N[-400:]) < 1e-4
    # Fig. 14d: beatings, a persistent weak modulation
    N = _final_envelope(_csv(repo, "fig14d"), "time")
    late = N[len(N) // 2 :]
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
    _, _, args, _ = built
    repo, env = copy_build(built[0], tmp_path / "sloshrom")  # the report locks the checkout it reads
    _run(["--report", str(tmp_path / "report.html")] + args[1:], repo, env)  # report of the paper_figures target
    html = (tmp_path / "report.html").read_text(encoding="utf-8")
    for fig in FIGURES:
        assert f"{fig}.png" in html
    # caption text (the captions type no verdict: the gallery writes it from the claim ledger)
    assert "Paper: point 1 has periodic solutions" in html and "strongly modulated response" in html


@pytest.mark.slow
def test_rebuild_behaviour(built, tmp_path):
    _, _, args, first = built
    repo, env = copy_build(built[0], tmp_path / "sloshrom")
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
    for module, expected in [
        ("averaged/bifurcation_diagram", {"fig08"}),
        ("full/simulation", {"fig10", "fig11", "fig12", "fig13", "fig14d", "fig15c"}),
        ("model/linear_sloshing", {"fig02"}),
    ]:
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
    assert not (repo / "results" / "notebooks" / "executed" / "fig09_sim.ipynb").exists()
    log = (repo / "results" / "logs" / "fig09.log").read_text()
    assert "fig09_sim.ipynb" in log and re.search(r'Exception encountered at "In \[\d+\]"', log)
    assert "ParameterError" in log and "lam = 0.7 is not allowed" in log

    # rerun in place, the jobs of two figures (forced) and of Fig. 9 (its outputs removed above) write the same
    # PNG, PDF and CSV bytes, and nothing else changes. (The whole workflow rebuilt from scratch, in a folder of
    # its own, is byte-identical too: tests/provenance/test_verify_pipeline.py, test_clean_rebuild_verifies_identical;
    # rebuilding the figures here as well cost ~130 s of CPU of the test command, for a check that one covers.)
    proc = _run(args + ["--forcerun", "fig02", "fig08"], repo, env)
    assert figure_jobs(proc.stdout + proc.stderr) == {"fig02", "fig08", "fig09"}, proc.stdout + proc.stderr
    assert _hashes(repo) == first


def test_the_chain_to_the_ledger_starts_first_and_no_job_waits_for_both_cores():
    """The schedule of `snakemake -c2` (measured on the quick build, README "Where the time goes"): the regime
    stage, the claim jobs and the sympy derivation have priority 1 and the figure notebooks 0, so that the long
    chain to CLAIMS.md and the verdicts starts first; and no job asks for 2 threads, since such a job waits for
    both cores to be free while 1-thread jobs keep taking the core that frees, and so ran last and alone."""
    out = _run(["-n", "-c2", "--nolock", "--forceall"], ROOT).stdout  # (threads are capped at the cores)
    seen = {}
    for block in out.split("\nrule ")[1:]:
        name = block.split(":")[0].strip()
        prio, threads = re.search(r"\n    priority: (\d+)", block), re.search(r"\n    threads: (\d+)", block)
        seen.setdefault(name, set()).add((int(prio.group(1)) if prio else 0, int(threads.group(1)) if threads else 1))
    assert {t for jobs in seen.values() for _, t in jobs} == {1}, {
        n: j for n, j in seen.items() if any(t > 1 for _, t in j)
    }
    first = {n for n in seen if n.startswith(("regime_", "claim_")) or n == "derivation"}
    assert {"regime_map_tile", "regime_basins", "regime_convergence", "claim_fig8_branches", "derivation"} <= first
    assert all(seen[n] and all(p == 1 for p, _ in seen[n]) for n in first), {n: seen[n] for n in first}
    assert all(p == 0 for fig in FIGURES for p, _ in seen[fig])
