"""The `sloshrom` command as a whole (sloshrom.cli.app): help, errors without traceback, the exit status,
`verify` passed on, and the installed script and `python -m sloshrom` doing the same."""

import subprocess
import sys
from pathlib import Path

import pytest

from sloshrom.cli import main

COMMANDS = ("thresholds", "fixed-points", "loci", "regime", "figure", "verify")


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_help_is_short_lists_every_command_and_gives_examples(capsys):
    code, out, _ = run(capsys, "--help")
    assert code == 0
    assert len(out.splitlines()) <= 30
    for c in COMMANDS:
        assert f"\n  {c} " in out
    assert "examples:" in out and "sloshrom regime --paper-set fig13" in out
    assert "--paper-set NAME" in out


@pytest.mark.parametrize("command", [c for c in COMMANDS if c != "verify"])
def test_each_command_has_a_short_help_with_an_example(capsys, command):
    code, out, _ = run(capsys, command, "--help")
    assert code == 0
    assert f"example:\n  sloshrom {command}" in out
    assert len(out.splitlines()) <= 40
    assert "--paper-set NAME" in out and "--config FILE" in out


def test_no_command_prints_the_help_and_fails(capsys):
    code, out, _ = run(capsys)
    assert code == 2 and "commands:" in out


@pytest.mark.parametrize(
    "argv, message",
    [
        (["bogus"], "invalid choice: 'bogus'"),
        (["thresholds", "--bogus"], "unrecognized arguments: --bogus"),
        (["fixed-points", "--lam", "abc"], "argument --lam: invalid float value: 'abc'"),
        (["regime", "--y0", "1", "2"], "argument --y0: expected 4 arguments"),
        (["regime", "--lam", "0.1", "--A", "1", "--periods", "1.5"], "argument --periods: invalid int value"),
    ],
)
def test_bad_arguments_are_usage_errors(capsys, argv, message):
    code, _, err = run(capsys, *argv)
    assert code == 2
    assert message in err


@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["fixed-points", "--lam", "0.4", "--A", "-1"],
            "sloshrom fixed-points: error: A = -1.0 is not allowed: need A >= 0 (eq. (6)",
        ),
        (["fixed-points", "--lam", "0.4", "--A", "nan"], "A = nan is not allowed: need a finite real number (eq. (6))"),
        (["fixed-points", "--eps", "1.5", "--lam", "0.4", "--A", "1"], "eps = 1.5 is not allowed: need 0 < eps < 1"),
        (
            ["loci", "--paper-set", "fig99", "--lam", "0.1"],
            "no parameter set 'fig99'; the parameter sets are: fig13, fig14d, fig6_8, softening",
        ),
        (
            ["regime", "--lam", "0.1", "--A", "1", "--periods", "10"],
            "periods = 10 is not allowed: need an integer >= 16",
        ),
        (["thresholds", "--sigma", "-30"], "sigma = -30.0 is not allowed: need 1 + eps*sigma > 0"),
    ],
)
def test_bad_values_are_one_line_errors_naming_the_rule(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert message in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_a_failing_library_call_is_one_line_not_a_traceback(capsys, monkeypatch):
    from sloshrom.cli import analysis

    def broken(choice):
        raise ZeroDivisionError("boom")

    monkeypatch.setattr(analysis, "fixed_points_text", broken)
    code, _, err = run(capsys, "fixed-points", "--lam", "0.4", "--A", "1.62")
    assert code == 1
    assert err.strip() == (
        "sloshrom fixed-points: error: the computation failed: ZeroDivisionError: boom "
        "(SLOSHROM_TRACEBACK=1 shows where; please report it)"
    )


def test_verify_passes_its_arguments_on(capsys, monkeypatch):
    from sloshrom.provenance import verify

    seen = []
    monkeypatch.setattr(verify, "main", lambda argv=None, prog=None: seen.append(argv) or 3)
    assert main(["verify", "--keep", "--cores", "1"]) == 3
    assert seen == [["--keep", "--cores", "1"]]


def test_verify_help_is_verify_s_own(capsys):
    code, out, _ = run(capsys, "verify", "--help")
    assert code == 0 and "--rebuilt" in out


def _script():
    return Path(sys.executable).with_name("sloshrom")


@pytest.mark.parametrize(
    "command", [[str(_script())], [sys.executable, "-m", "sloshrom"]], ids=["installed script", "python -m sloshrom"]
)
def test_the_installed_script_and_python_m_run_the_command(command):
    assert Path(command[0]).is_file(), "the sloshrom script is missing: pip install --no-deps -e ."
    r = subprocess.run(
        command + ["fixed-points", "--lam", "0.6", "--A", "1.62"], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stderr
    assert "1 fixed point of (11)" in r.stdout and "stable" in r.stdout
    r = subprocess.run(
        command + ["fixed-points", "--lam", "0.6", "--bogus"], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 2 and "unrecognized arguments: --bogus" in r.stderr
    r = subprocess.run(
        command + ["fixed-points", "--lam", "-0.6", "--A", "1"], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().startswith("sloshrom fixed-points: error: lam = -0.6 is not allowed")


def test_version(capsys):
    from sloshrom import __version__

    code, out, _ = run(capsys, "--version")
    assert code == 0 and out.strip() == f"sloshrom {__version__}"
