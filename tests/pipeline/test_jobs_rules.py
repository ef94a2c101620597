"""sloshrom.pipeline.jobs declarations and sloshrom.pipeline.rules: each job's rule parameter is what its
declaration reads of the config, and the manifest's sections follow from the declarations."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from sloshrom.pipeline import commands, jobs, rules
from sloshrom.pipeline import config as pc

ROOT = Path(__file__).resolve().parents[2]
RAW = yaml.safe_load((ROOT / "config.yaml").read_text())
RESOLVED = pc.resolve_config(RAW, pc.load_schema(ROOT / "workflow/schemas/config.schema.yaml"))
#: figure -> notebook, as workflow/rules/figures.smk has it
FIGURES = dict(re.findall(r'^\s+"(\w+)": "(\w+)",', (ROOT / "workflow/rules/figures.smk").read_text(), re.M))


def test_a_job_parameter_holds_what_its_declaration_reads():
    resolved = {
        "regimes": {
            "steps_per_period": 64,
            "horizon": 10,
            "thresholds": {"t": 1},
            "initial_states": [0],
            "state_tol": 0.1,
            "attraction_balls": True,
            "tiles": 4,
            "unread": 1,
            "maps": {"m1": {"eps": 0.05}, "m2": {"eps": 0.1}},
        }
    }
    prm = json.loads(jobs.job_parameters("regime_map_tile", resolved, {}, {"map": "m2", "tile": "3"}))
    assert prm == {
        "regimes": {
            "steps_per_period": 64,
            "horizon": 10,
            "thresholds": {"t": 1},
            "initial_states": [0],
            "state_tol": 0.1,
            "attraction_balls": True,
        },
        "name": "m2",
        "map": {"eps": 0.1},
        "tile": 3,
        "n_tiles": 4,
    }


def test_parameter_sets_and_data_names():
    raw = {"fig08": {"parameter_set": "a"}, "fig13": {"parameter_set": "b"}}
    resolved = {
        "parameter_sets": {"a": {"eps": 1}, "b": {"eps": 2}},
        "fig06": dict.fromkeys(("eps", "sigma", "k", "beta_points", "lam_points", "other"), 0),
        "fig08": dict.fromkeys(("eps", "sigma", "beta", "k", "lams", "A_max", "other"), 0),
        "fig12": dict.fromkeys(("eps", "sigma", "beta", "k", "lam", "other"), 0),
        "regimes": {"full_model": {"lam_min": 0.1, "lam_max": 0.5, "other": 0}},
    }
    prm = json.loads(jobs.job_parameters("claim_bifurcation_structure", resolved, raw))
    assert prm["parameter_sets"] == [{"name": "a", "eps": 1}, {"name": "b", "eps": 2}]
    assert prm["full_model"] == {"lam_min": 0.1, "lam_max": 0.5} and "other" not in prm["fig06"]
    assert jobs.JOBS["claim_bifurcation_structure"].sections() == [
        "fig08",
        "fig13",
        "parameter_sets",
        "fig06",
        "fig12",
        "regimes",
    ]
    claims = json.loads(rules.job_parameters_function("claims", RESOLVED, RAW)({}))
    assert claims["input_names"] == list(rules.claim_inputs(RESOLVED))
    assert "points_" + next(iter(RESOLVED["regimes"]["maps"])) in claims["input_names"]


def test_every_job_has_one_rule_and_every_rule_one_job():
    table = rules.job_rules(RESOLVED)
    assert set(table) == set(jobs.JOBS)
    # the ledger's data are the files claim_inputs names, each made by the job it names (None: rule errata, which
    # writes the erratum numbers with ERRATA.md)
    for path, job in rules.claim_inputs(RESOLVED).values():
        assert path in table["claims"]["data"]
        if job is None:
            assert path == rules.ERRATA_NUMBERS
            continue
        assert any(re.fullmatch(re.sub(r"\\\{\w+\\\}", r"[\\w.-]+", re.escape(o)), path) for o in table[job]["outputs"])


def test_the_manifest_sections_follow_the_job_declarations(monkeypatch):
    def sections(path):
        (e,) = [e for e in rules.manifest_entries(FIGURES, RESOLVED, RAW) if e["path"] == path]
        return set(e["sections"])

    assert sections("paper_figures/fig04.png") >= {"fig04", "figure_output"}
    assert sections("paper_figures/basins.pdf") >= {"regimes", "figure_output", "fig06", "fig11", "fig12"}
    assert "fig10" in sections("CLAIMS.md") and "fig10" not in sections("paper_figures/basins.pdf")
    # a section a job starts reading goes to the manifest of what it makes, and of the ledger reading it
    basins = jobs.JOBS["regime_basins"]
    monkeypatch.setitem(
        jobs.JOBS, "regime_basins", jobs.Job(basins.function, (*basins.reads, jobs.Read("f", ("fig09",))))
    )
    assert "fig09" in sections("paper_figures/basins.csv") and "fig09" in sections("CLAIMS.md")
    assert "fig09" not in sections("paper_figures/averaged_vs_full.csv")


def test_targets_and_verdict_batches():
    names = rules.notebook_names(FIGURES, RESOLVED)
    batches = rules.verdict_batches(FIGURES, RESOLVED)
    assert sorted(n for b in batches for n in b) == sorted(names) and len(batches) == 2
    targets = rules.all_targets(FIGURES, RESOLVED)
    assert set(rules.paper_figure_targets(FIGURES)) <= set(targets)
    assert {f"results/notebooks/{n}.html" for n in names} <= set(targets)
    assert {e["path"] for e in rules.manifest_entries(FIGURES, RESOLVED, RAW)} <= set(targets)
    assert len(targets) == len(set(targets))


@pytest.mark.parametrize("console", [commands.QUIET, commands.CONSOLE])
def test_a_job_writes_its_log_and_shows_it_on_the_console_if_asked(tmp_path, console):
    """The job rules' one command (params.job, params.console) run as Snakemake runs it (bash, pipefail): the
    log gets the job's output, the console only for CONSOLE, and the job's exit status is kept."""
    import shlex
    import subprocess

    fake = "sh -c 'echo points 3 of 9 >&2; exit 3' sh"  # stands in for the interpreter; the rest are its $1...
    cmd = commands.job_command(fake)
    values = {
        "params.job": "claims",
        "params.console": console,
        "threads": "1",
        "log:q": "job.log",
        "params.parameters:q": shlex.quote("{}"),
        "input.data:q": "",
        "output:q": "out.csv",
    }
    cmd = re.sub(r"\{([\w.:]+)\}", lambda m: values[m.group(1)], cmd)
    cmd = cmd.replace("{{", "{").replace("}}", "}")  # as str.format leaves doubled braces
    proc = subprocess.run(["bash", "-c", "set -euo pipefail; " + cmd], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 3
    assert (tmp_path / "job.log").read_text() == "points 3 of 9\n"
    assert ("points 3 of 9" in proc.stderr) == (console == commands.CONSOLE)


def test_the_console_jobs_are_the_long_regime_jobs():
    table = rules.job_rules(RESOLVED)
    assert [n for n, r in table.items() if r["console"] == commands.CONSOLE] == [
        "regime_map_tile",
        "regime_map_refine",
        "regime_basins",
        "regime_convergence",
        "sweep_estimate",  # its estimate on the console before any tile starts
        "sweep_tile",
    ]
