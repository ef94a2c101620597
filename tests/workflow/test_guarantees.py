"""The workflow's guarantees on bad input, end to end through Snakemake (the functions behind them:
tests/pipeline/test_config.py, test_checkout.py, test_commands.py, test_notebook.py):

* a config name (a regime map, ...) cannot lead an output outside the checkout: it is refused, naming
  the key and the rule, before anything is written;
* NaN, infinities, 300.0 for an integer, a key written twice (config.yaml or an overlay), an unknown or
  missing section stop the run before any job, naming the key, the value and the file it came from;
* a moved or copied checkout is not out of date (no command names the checkout's location);
* a read-only checkout is refused with what to do instead, not with an OSError traceback.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import CI_CONFIGS, copy_build

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
IGNORE = shutil.ignore_patterns(
    ".git",
    ".venv",
    "venv",
    ".snakemake",
    "results",
    "__pycache__",
    "*.egg-info",
    ".pytest_cache",
    ".hypothesis",
    "*.png",
    "*.pdf",
    "*.csv",
    "report.html",
    "MANIFEST.json",
)


def _run(args, cwd, env=None):
    return subprocess.run(SNAKEMAKE + args, cwd=cwd, env=env, capture_output=True, text=True)


def _refused(overlay: Path, text: str, *extra, base=("config.yaml",)) -> str:
    """The message of a dry run of fig02 with ``overlay`` merged into ``base``; it must fail."""
    overlay.write_text(text)
    proc = _run(["-n", "--nolock", *extra, "--configfile", *base, str(overlay), "--", "fig02"], ROOT)
    msg = proc.stdout + proc.stderr
    assert proc.returncode != 0, msg
    assert "no job was run" in msg and "Traceback" not in msg, msg
    return msg


def test_a_map_name_leading_outside_the_checkout_is_refused_and_nothing_written(tmp_path):
    escape = tmp_path / "escaped"
    name = os.path.relpath(escape, ROOT / "results" / "regimes" / "maps")  # ../../../../tmp/.../escaped
    before = set(os.listdir(ROOT))
    msg = _refused(
        tmp_path / "o.yaml",
        f"regimes:\n  maps:\n    {name!r}:\n"
        "      {parameter_set: fig13, lam_min: 0.01, lam_max: 0.6, n_lam: 4, A_min: 0.01, A_max: 1.0, n_A: 4}\n",
    )
    assert f'config key regimes.maps holds the name "{name}", which is not allowed' in msg
    assert "^[A-Za-z][A-Za-z0-9_]*$" in msg and "read by the rules of workflow/rules/regimes.smk" in msg
    assert f"set in {tmp_path / 'o.yaml'}" in msg
    assert not escape.exists() and set(os.listdir(ROOT)) == before


def test_bad_values_are_refused_naming_key_value_and_file(tmp_path):
    o = tmp_path / "o.yaml"
    msg = _refused(o, "fig04:\n  lam_min: .nan\nfigure_output:\n  dpi: 300.0\n")
    assert "config key fig04.lam_min = nan is invalid: not a finite number" in msg
    assert "config key figure_output.dpi = 300.0 is invalid: 300.0 is not of type 'integer'" in msg
    assert f"set in {o})" in msg
    assert f"config.yaml + {o} does not validate" in msg
    msg = _refused(o, "fig02:\n  h_over_R_min: 5.0\n")
    assert (
        "config keys fig02.h_over_R_min = 5.0 and fig02.h_over_R_max = 4.0 are invalid: h_over_R_min must be "
        "less than h_over_R_max"
        in msg
        and "read by rule fig02" in msg
    )
    assert f"fig02.h_over_R_min in {o}, fig02.h_over_R_max in config.yaml" in msg
    msg = _refused(o, "fig4:\n  lam_max: 0.7\n")
    assert "'fig4' was unexpected" in msg and "did you mean 'fig04'?" in msg


def test_a_duplicate_key_in_any_config_file_is_refused_with_its_line(tmp_path):
    o = tmp_path / "o.yaml"
    msg = _refused(o, "fig09:\n  lam: 0.2\n  N_max: 1.0\nfig09:\n  lam: 0.3\n")
    assert f"config file {o}, line 4: duplicate key 'fig09' (first written at line 1)" in msg
    msg = _refused(o, "fig09:\n  lam: 0.2\n  lam: 0.3\n")
    assert f"config file {o}, line 3: duplicate key 'lam' (first written at line 2)" in msg


def test_a_missing_section_is_named(tmp_path):
    text = (ROOT / "config.yaml").read_text()
    start = text.index("\nfig04:")
    end = text.index("\n# Fig. 5a/b")
    msg = _refused(tmp_path / "c.yaml", text[:start] + text[end:], "--replace-workflow-config", base=())
    assert "config section fig04 is missing" in msg and "read by rule fig04" in msg
    assert "KeyError" not in msg


def _copy(dst: Path) -> Path:
    shutil.copytree(ROOT, dst, ignore=IGNORE, symlinks=True)
    return dst


@pytest.mark.slow
def test_a_moved_checkout_is_not_out_of_date(figures_build, tmp_path):
    """The built paper figures (fig02 among them: conftest.py, figures_build), the checkout moved with `cp -a`:
    nothing to do there for fig02."""
    first, _ = figures_build
    assert (first / "paper_figures" / "fig02.png").exists()
    moved, env = copy_build(first, tmp_path / "elsewhere" / "moved")
    proc = _run(["-n", "fig02", "--configfile", *CI_CONFIGS], moved, env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Nothing to be done" in proc.stdout + proc.stderr, proc.stdout + proc.stderr
    assert "code has changed" not in proc.stdout + proc.stderr


def _read_only_mount_works() -> bool:
    if shutil.which("unshare") is None:
        return False
    return (
        subprocess.run(
            ["unshare", "-m", "sh", "-c", "mount --bind -o ro / /mnt 2>/dev/null || exit 1"], capture_output=True
        ).returncode
        == 0
    )


def test_a_read_only_checkout_is_refused_saying_what_to_do(tmp_path):
    repo = _copy(tmp_path / "repo")
    args = [*SNAKEMAKE, "-n", "fig02"]
    if os.geteuid() != 0:
        subprocess.run(["chmod", "-R", "a-w", str(repo)], check=True)
        cmd, cwd = args, repo
    elif _read_only_mount_works():
        # as root, chmod does not stop a write: a read-only bind mount of the copy does
        mnt = tmp_path / "mnt"
        mnt.mkdir()
        script = f"mount --bind -o ro {repo} {mnt} && cd {mnt} && exec {' '.join(map(str, args))}"
        cmd, cwd = ["unshare", "-m", "sh", "-c", script], tmp_path
        repo = mnt
    else:
        pytest.skip(
            "root without mount namespaces: chmod cannot make the checkout read-only "
            "(tests/pipeline/test_checkout.py checks the detection with a mocked os.access)"
        )
    try:
        proc = subprocess.run(
            cmd, cwd=cwd, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(repo / "src")}
        )
    finally:
        if os.geteuid() != 0:
            subprocess.run(["chmod", "-R", "u+w", str(tmp_path / "repo")], check=True)
    msg = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"this checkout cannot be written: {repo}" in msg, msg
    assert "cp -a" in msg and "Traceback" not in msg and "OSError" not in msg
