"""workflow/profiles/default: Snakemake applies it by itself, and a failing notebook's cell reaches the console.

Snakemake looks for the workflow profile at profiles/default beside the Snakefile (the repository root);
the root's profiles/default/config.yaml links to workflow/profiles/default/config.yaml.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
PROFILE = ROOT / "workflow" / "profiles" / "default"
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
LOADED = "Using workflow specific profile profiles/default"


def _run(args, cwd, env=None):
    return subprocess.run([*SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True, env=env)


def test_profile_sets_what_every_run_needs_and_no_cores():
    cfg = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert cfg == {"show-failed-logs": True, "keep-going": True, "rerun-incomplete": True}
    # the cores come from -c; a profile naming a cluster profile's keys would override that profile's
    assert not {"cores", "jobs", "printshellcmds"} & set(cfg)
    # the root's profiles/default/config.yaml, where Snakemake looks, is a link to this one
    assert (ROOT / "profiles" / "default" / "config.yaml").resolve() == (PROFILE / "config.yaml").resolve()


def test_snakemake_loads_the_profile_by_itself():
    proc = _run(["-n", "--nolock", "paper_figures"], ROOT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert LOADED in proc.stderr
    proc = _run(["-n", "--nolock", "--workflow-profile", "none", "paper_figures"], ROOT)
    assert proc.returncode == 0 and LOADED not in proc.stderr


IGNORE = shutil.ignore_patterns(
    ".git",
    ".venv",
    "venv",
    ".snakemake",
    "results",
    "docs",
    "__pycache__",
    "*.egg-info",
    ".pytest_cache",
    ".hypothesis",
    "*.png",
    "*.pdf",
    "*.csv",
    "report.html",
    "MANIFEST.json",
    "CLAIMS.md",
    "ERRATA.md",
)
MARKER = "deliberately broken by tests/workflow/test_profile.py"


@pytest.mark.slow
def test_a_failing_notebook_prints_its_cell_on_the_console_and_the_rest_is_built(tmp_path):
    """Fig. 2's notebook with a failing cell: the console shows that cell and its error (the job's log, by
    show-failed-logs), Fig. 9 is still built (keep-going), the run fails; without the profile the console
    shows only the log's path."""
    repo = tmp_path / "sloshrom"
    shutil.copytree(ROOT, repo, ignore=IGNORE, symlinks=True)
    nb_path = repo / "notebooks" / "fig02_modal_masses.ipynb"
    nb = json.loads(nb_path.read_text())
    at = 1 + next(i for i, c in enumerate(nb["cells"]) if "parameters" in c.get("metadata", {}).get("tags", []))
    nb["cells"].insert(
        at,
        {
            "cell_type": "code",
            "execution_count": None,
            "id": "broken",
            "metadata": {},
            "outputs": [],
            "source": f"raise RuntimeError({MARKER!r})",
        },
    )
    nb_path.write_text(json.dumps(nb, indent=1))
    env = {**os.environ, "PYTHONPATH": str(repo / "src")}
    targets = ["paper_figures/fig02.png", "paper_figures/fig09.png"]

    # one job at a time, Fig. 2 first: Fig. 9 is built only if the run goes on after the failure
    proc = _run(["-c1", *targets, "--prioritize", targets[0]], repo, env)
    console = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert LOADED in console
    assert f"raise RuntimeError({MARKER!r})" in console  # the cell's source ...
    assert f"RuntimeError: {MARKER}" in console  # ... and its error, on the console
    assert (repo / "paper_figures" / "fig09.png").is_file()  # the other figure is built
    assert not (repo / "paper_figures" / "fig02.png").exists()

    proc = _run(["-c2", "--workflow-profile", "none", targets[0]], repo, env)
    console = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "results/logs/fig02.log" in console
    assert f"RuntimeError: {MARKER}" not in console
