"""The claim ledger: verdict helpers, and CLAIMS.md built by the workflow on the CI overlay."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from sloshrom import a_smr_critical, lambda_hopf_critical, lambda_sn_critical
from sloshrom.studies.claims import VERDICTS, _basin_attractors, _quoted_threshold, _share

from conftest import FIG8, FIG13

ROOT = Path(__file__).resolve().parents[2]


def test_quoted_threshold_verdicts():
    ok = _quoted_threshold("T", "w", "x", 0.268, 0.268055, 0.2680549, "(25)", "f")
    bad = _quoted_threshold("T", "w", "x", 0.268, 0.2712, 0.2712, "(25)", "f")
    assert ok.verdict == "confirmed" and bad.verdict == "refuted"


def test_basin_attractor_kinds_add_up():
    sh = pd.DataFrame({"attractor": ["periodic N=0.4", "periodic N=1.1", "smr"], "share": [0.5, 0.3, 0.2]})
    assert _basin_attractors(sh) == {"periodic": 0.8, "smr": 0.2}


def test_share_counts():
    assert _share([True, False, True], [True, True, False]) == (1, 2, 0.5)


@pytest.mark.slow
def test_claims_md_from_the_ci_workflow(tmp_path):
    """Build CLAIMS.md in a fresh copy with the CI overlay; every claim has one of the four verdicts,
    and the quoted thresholds are confirmed against the closed forms (17), (25), (45) computed here."""
    repo = tmp_path / "repo"
    shutil.copytree(ROOT, repo, ignore=shutil.ignore_patterns(".git", ".venv", ".snakemake", "results", "__pycache__",
                                                              "*.egg-info", "*.png", "*.pdf", "CLAIMS.md"))
    for f in (repo / "paper_figures").glob("*.csv"):
        f.unlink()
    env = {**os.environ, "PYTHONPATH": str(repo / "src")}
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-c2", "CLAIMS.md", "--configfile", "config.yaml",
                           "tests/config_ci.yaml"], cwd=repo, env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    text = (repo / "CLAIMS.md").read_text()
    rows = [line for line in text.splitlines() if re.match(r"\| [A-Z]", line) and not line.startswith("| #")]
    assert len(rows) >= 30
    for line in rows:
        verdict = re.findall(r"\*\*(.+?)\*\*", line)
        assert verdict and verdict[0] in VERDICTS, line
    row = {line.split(" | ")[0][2:]: line for line in rows}
    assert f"{lambda_hopf_critical(FIG8):.6f}" in row["T1"] and "**confirmed**" in row["T1"]
    assert f"{lambda_sn_critical(FIG8):.6f}" in row["T2"] and "**confirmed**" in row["T2"]
    assert f"{a_smr_critical(FIG13):.6f}" in row["T3"] and "**confirmed**" in row["T3"]
    summary = re.search(r"Summary: (\d+) confirmed, (\d+) refuted, (\d+) depends on initial conditions, "
                        r"(\d+) not checkable \((\d+) claims\)", text)
    assert summary and sum(map(int, summary.groups()[:4])) == int(summary.group(5)) == len(rows)
    n_bad = int(summary.group(2)) + int(summary.group(3))
    assert text.count("\n- **") == n_bad  # each claim that did not hold is explained
