"""The parameter options every subcommand shares, the output-folder guard and plain number printing
(sloshrom.cli.options)."""

import argparse

import numpy as np
import pytest

from sloshrom.cli.options import (
    PROTECTED,
    CLIError,
    add_parameter_options,
    check_output_dir,
    fmt,
    fmt_complex,
    params_from_args,
)
from sloshrom.model.params import ParameterError
from sloshrom.pipeline.config import repo_root

from conftest import CONFIG


def parse(*argv):
    parser = argparse.ArgumentParser()
    add_parameter_options(parser)
    return parser.parse_args(list(argv))


def test_the_default_set_is_fig6_8_with_the_values_given():
    c = params_from_args(CONFIG, parse("--lam", "0.4", "--A", "1.62"))
    # config.yaml, parameter_sets: fig6_8 (Figs. 4-8, 10-12): k = 4/3, sigma = 5, eps = 0.05, beta = 5
    assert (c.params.eps, c.params.sigma, c.params.beta, c.params.k) == (0.05, 5.0, 5.0, 4 / 3)
    assert (c.params.lam, c.params.A) == (0.4, 1.62)
    assert c.paper_set == "fig6_8" and c.given == ("lam", "A") and c.placeholders == ()


def test_a_named_set_and_a_value_replacing_its_own():
    c = params_from_args(CONFIG, parse("--paper-set", "fig14d", "--sigma", "0.5", "--lam", "0.4", "--A", "0.3"))
    # fig14d: eps = 0.1, k = 5, sigma = -0.2 (replaced here), beta = 0
    assert (c.params.eps, c.params.k, c.params.sigma, c.params.beta) == (0.1, 5.0, 0.5, 0.0)
    assert c.describe() == (
        "eps = 0.1, sigma = 0.5, beta = 0, k = 5, lam = 0.4, A = 0.3 (parameter set fig14d with sigma, lam, A given)"
    )


def test_missing_values_name_the_option_and_unused_ones_are_placeholders():
    with pytest.raises(
        CLIError,
        match=r"^lam and A not given: parameter set fig13 states eps, sigma, beta, k only; "
        r"give --lam X --A X$",
    ):
        params_from_args(CONFIG, parse("--paper-set", "fig13"))
    c = params_from_args(CONFIG, parse("--lam", "0.1"), needed=("eps", "sigma", "beta", "k", "lam"))
    assert c.placeholders == ("A",) and "A =" not in c.describe()


def test_bad_values_raise_the_library_s_error():
    with pytest.raises(ParameterError, match=r"beta = -1.0 is not allowed: need beta >= 0 \(eq. \(6\)"):
        params_from_args(CONFIG, parse("--beta", "-1", "--lam", "0", "--A", "0"))


@pytest.mark.parametrize("folder", ["paper_figures", "results", "notebooks", "src", "workflow"])
def test_no_output_into_the_build_s_or_the_source_folders(folder):
    assert folder in PROTECTED
    root = repo_root()
    for path in (root / folder, root / folder / "sub" / "dir"):
        with pytest.raises(CLIError, match="is inside"):
            check_output_dir(path, "--out")
    with pytest.raises(CLIError, match="is the checkout itself"):
        check_output_dir(root, "--out")


def test_other_folders_are_allowed(tmp_path):
    assert check_output_dir(tmp_path / "x", "--out") == (tmp_path / "x").resolve()
    assert check_output_dir(repo_root() / "explore", "--out") == repo_root().resolve() / "explore"
    # a path that only looks like a protected one is not one
    assert check_output_dir(repo_root() / "paper_figures_mine", "--out").name == "paper_figures_mine"


def test_numbers_print_plainly():
    assert fmt(np.float64(0.4)) == "0.4" and fmt(np.float64(4 / 3)) == "1.333333333" and fmt(np.nan) == "nan"
    assert fmt_complex(np.complex128(-0.0525 + 0.19305738j)) == "-0.0525+0.193057j"
    assert fmt_complex(0.5) == "0.5+0j"


def test_config_files_are_merged_into_config_yaml_as_snakemake_does(tmp_path):
    from sloshrom.cli.options import load_config

    a = tmp_path / "a.yaml"
    a.write_text("parameter_sets:\n  fig6_8: {eps: 0.1}\nfig02: {n_points: 60}\n")
    b = tmp_path / "b.yaml"
    b.write_text("fig02: {n_points: 70}\n")
    raw, cfg = load_config(parse("--config", str(a), "--config", str(b)), raw=True)
    # merged key by key: the set keeps k, sigma, beta of config.yaml; the later file wins
    assert cfg["parameter_sets"]["fig6_8"] == {"eps": 0.1, "k": 4 / 3, "sigma": 5.0, "beta": 5.0}
    assert cfg["fig04"]["eps"] == 0.1 and raw["fig02"]["n_points"] == 70 and raw["fig02"]["n_modes_sum"] == 2000
    bad = tmp_path / "bad.yaml"
    bad.write_text("fig02: {n_points: 1}\nfig02: {n_points: 2}\n")
    with pytest.raises(ValueError, match="bad.yaml"):
        load_config(parse("--config", str(bad)))
    with pytest.raises(CLIError, match="--config nofile.yaml: no such file"):
        load_config(parse("--config", "nofile.yaml"))


def test_a_duplicate_key_or_a_bad_value_is_one_line_naming_its_file(tmp_path, capsys):
    from sloshrom.cli import main

    dup = tmp_path / "dup.yaml"
    dup.write_text("fig09:\n  lam: 0.2\n  lam: 0.3\n")
    assert main(["thresholds", "--config", str(dup)]) == 2
    assert capsys.readouterr().err.splitlines() == [
        f"sloshrom thresholds: error: config file {dup}, line 3: duplicate key 'lam' (first written at line 2); "
        "YAML would silently keep only the last one - write each key once"
    ]
    bad = tmp_path / "bad.yaml"
    bad.write_text("fig09:\n  lam: -1.0\n")
    assert main(["fixed-points", "--config", str(bad)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith(
        "sloshrom fixed-points: error: config key fig09.lam = -1.0 is "
        "invalid: -1.0 is less than the minimum of 0 (schema: "
    )
    assert err[0].endswith(f"; set in {bad})")
