"""The thresholds command `sloshrom thresholds` (sloshrom.cli.threshold_report). Expected values: the paper's quoted
thresholds within their printed precision, and the closed forms (17), (25), (45) typed here from the paper."""

import math
import subprocess
import sys

import pytest

from sloshrom.cli import main as sloshrom


def lambda_sn(eps, sigma, beta):
    """(17): (1/sqrt 3)|sigma/(1 - sigma) + eps*beta|."""
    return abs(sigma / (1 - sigma) + eps * beta) / math.sqrt(3)


def lambda_h(eps, sigma, beta):
    """(25): (1/sqrt 3)|eps*beta + (eps*sigma - 1)/(1 + eps)|."""
    return abs(eps * beta + (eps * sigma - 1) / (1 + eps)) / math.sqrt(3)


def a_smr(lam, k):
    """(45)."""
    q = math.sqrt(1 - 3 * lam**2)
    return lam * math.sqrt(2 / abs(k)) * math.sqrt((2 - q) / (1 + 3 * lam**2 + q))


def rows(text):
    """threshold name -> the numbers of its table row (closed form, numerical; with the paper's first)."""
    out = {}
    for line in text.splitlines():
        parts = line.split()
        if parts and parts[0] in ("lambda_cr,SN", "lambda_cr,H", "A_cr,SMR"):
            out[parts[0]] = [
                float(x) if x != "none" else None for x in parts[2:5] if x == "none" or x.replace(".", "", 1).isdigit()
            ]
    return out


def run(capsys, *argv):
    code = sloshrom(["thresholds", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_unknown_arguments_are_refused(capsys):
    # issue 13: `--bogus` was accepted and the paper's values printed
    code, _, err = run(capsys, "--bogus")
    assert code == 2 and "unrecognized arguments: --bogus" in err
    code, _, err = run(capsys, "config.yaml")  # the old positional config file: now --config FILE
    assert code == 2 and "unrecognized arguments: config.yaml" in err


def test_by_default_the_paper_s_thresholds_at_the_paper_s_sets(capsys):
    code, out, _ = run(capsys)
    assert code == 0
    r = rows(out)
    for name, quoted in (("lambda_cr,SN", 0.577), ("lambda_cr,H", 0.268), ("A_cr,SMR", 0.176)):
        paper, closed, numerical = r[name]
        assert paper == quoted
        assert abs(closed - quoted) <= 5e-4 and abs(numerical - quoted) <= 5e-4  # the paper's printed precision
    # the sets named, as config.yaml states them
    assert "lambda_cr,SN, lambda_cr,H at fig6_8: eps = 0.05, sigma = 5, beta = 5, k = 1.333333333" in out
    assert "A_cr,SMR at fig13: eps = 0.05, sigma = 0, beta = 1, k = 1.333333333, lam = 0.2" in out


def test_at_another_set_all_three_against_their_closed_forms(capsys):
    code, out, _ = run(capsys, "--eps", "0.1", "--sigma", "3", "--beta", "2", "--k", "1", "--lam", "0.3")
    assert code == 0
    assert out.startswith(
        "at eps = 0.1, sigma = 3, beta = 2, k = 1, lam = 0.3 (parameter set fig6_8 with eps, sigma, beta, k, lam given)"
    )
    r = rows(out)
    for name, expected in (
        ("lambda_cr,SN", lambda_sn(0.1, 3, 2)),
        ("lambda_cr,H", lambda_h(0.1, 3, 2)),
        ("A_cr,SMR", a_smr(0.3, 1)),
    ):
        closed, numerical = r[name]
        assert closed == pytest.approx(expected, abs=1e-6) and numerical == pytest.approx(expected, abs=1e-6)


def test_a_threshold_the_set_does_not_have_is_said_so(capsys):
    # Fig. 13 set: s = sigma/(1 - sigma) + eps*beta = 0.05 > 0 with k > 0: no fold, (19)
    code, out, _ = run(capsys, "--paper-set", "fig13", "--lam", "0.2")
    assert code == 0
    r = rows(out)
    assert r["lambda_cr,SN"] == [None, None]
    assert (
        "lambda_cr,SN, closed form (17): sigma = 0.0 is not allowed: need k*(sigma/(1-sigma) + eps*beta) < 0 (eq. (19))"
    ) in out
    assert r["lambda_cr,H"][0] == pytest.approx(lambda_h(0.05, 0, 1), abs=1e-6)
    assert r["A_cr,SMR"][0] == pytest.approx(0.176, abs=5e-4)
    # without lambda, A_cr,SMR (45) is not computed, and says why
    code, out, _ = run(capsys, "--paper-set", "fig13")
    assert rows(out)["A_cr,SMR"] == [None, None] and "A_cr,SMR, depends on lambda (and k): give --lam" in out


def test_bad_values_are_errors(capsys):
    code, _, err = run(capsys, "--eps", "0")
    assert code == 2 and err.strip() == (
        "sloshrom thresholds: error: eps = 0.0 is not allowed: need 0 < eps < 1 "
        "(eq. (6): eps = m/M is the small mass ratio of the analysis)"
    )
    code, _, err = run(capsys, "--paper-set", "nope")
    assert code == 2 and "no parameter set 'nope'" in err


def test_python_m_runs_it():
    r = subprocess.run(
        [sys.executable, "-m", "sloshrom", "thresholds", "--bogus"], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 2 and "unrecognized arguments: --bogus" in r.stderr and "Traceback" not in r.stderr


def test_a_config_overlay_changes_the_set(capsys, tmp_path):
    overlay = tmp_path / "mine.yaml"
    overlay.write_text("parameter_sets:\n  fig6_8: {eps: 0.1, sigma: 3.0, beta: 2.0, k: 1.0}\n")
    code, out, _ = run(capsys, "--config", str(overlay), "--paper-set", "fig6_8")
    assert code == 0
    r = rows(out)
    assert r["lambda_cr,SN"][0] == pytest.approx(lambda_sn(0.1, 3, 2), abs=1e-6)
    assert r["lambda_cr,H"][1] == pytest.approx(lambda_h(0.1, 3, 2), abs=1e-6)
