"""sloshrom.pipeline.config: parameter sets written once, resolved into the flat sections the notebooks and
jobs receive; the schema's strictness; the manifest's sections."""
from __future__ import annotations

import copy
from dataclasses import asdict
from pathlib import Path

import pytest
import yaml

from sloshrom.full.regimes import RegimeHorizon, RegimeThresholds
from sloshrom.pipeline import config as pc

ROOT = Path(__file__).resolve().parents[2]
RAW = yaml.safe_load((ROOT / "config.yaml").read_text())
SCHEMA = pc.load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml")

#: a small schema: section `fig` takes eps and k (not sigma, beta), `maps.<name>` takes every value
TINY_SCHEMA = {
    "$defs": {"entry": {"type": "object", "properties": {"parameter_set": {}, "eps": {}, "k": {}, "sigma": {},
                                                         "beta": {}, "lam": {}}}},
    "type": "object",
    "properties": {
        "fig": {"type": "object", "properties": {"parameter_set": {}, "eps": {}, "k": {}, "n": {}}},
        "maps": {"type": "object", "additionalProperties": {"$ref": "#/$defs/entry"}},
    },
}
TINY = {
    "parameter_sets": {"s1": {"eps": 0.05, "k": 1.5, "sigma": 5.0, "beta": 1.0}},
    "fig": {"parameter_set": "s1", "n": 3},
    "maps": {"m": {"parameter_set": "s1", "lam": 0.2, "k": -1.5}, "plain": {"eps": 0.1, "k": 2.0}},
}


def test_resolution_takes_the_keys_the_section_has_and_its_own_values_win():
    r = pc.resolve(TINY, TINY_SCHEMA)
    assert r["fig"] == {"eps": 0.05, "k": 1.5, "n": 3}  # sigma, beta: not keys of `fig`
    assert r["maps"]["m"] == {"eps": 0.05, "k": -1.5, "sigma": 5.0, "beta": 1.0, "lam": 0.2}  # own k wins
    assert r["maps"]["plain"] == TINY["maps"]["plain"]
    assert r["parameter_sets"] == TINY["parameter_sets"]
    assert TINY["fig"] == {"parameter_set": "s1", "n": 3}  # the input is not modified
    assert pc.references(TINY) == {("fig",): "s1", ("maps", "m"): "s1"}


def test_an_unknown_set_is_an_error_naming_it_and_the_known_sets():
    bad = copy.deepcopy(TINY)
    bad["maps"]["m"]["parameter_set"] = "s2"
    with pytest.raises(pc.ConfigError, match=r"maps\.m\.parameter_set = \"s2\" names no parameter set.*are: s1"):
        pc.resolve(bad, TINY_SCHEMA)
    real = copy.deepcopy(RAW)
    real["fig13"]["parameter_set"] = "fig31"
    with pytest.raises(pc.ConfigError) as e:
        pc.resolve_config(real, SCHEMA)
    assert 'fig13.parameter_set = "fig31"' in str(e.value)
    assert "fig13, fig14d, fig6_8, softening" in str(e.value)


def test_section_keys_follow_refs_and_nested_mappings():
    assert pc.section_keys(SCHEMA, ["fig05"]) == {"k", "eps", "levels_A", "levels_lambda", "sigma_min", "sigma_max",
                                                  "beta_bar_min", "beta_bar_max", "n_grid"}
    assert {"eps", "k", "sigma", "beta", "lam", "A", "y0"} <= pc.section_keys(SCHEMA, ["fig13"])  # via $ref
    assert {"eps", "lam_min", "n_A"} <= pc.section_keys(SCHEMA, ["regimes", "maps", "any_name"])
    assert pc.section_keys(SCHEMA, ["errata", "parameter_sets", "fig13"]) == {"eps", "k", "sigma", "beta", "lam", "A"}
    assert pc.section_keys(TINY_SCHEMA, ["nowhere"]) is None


def test_the_config_resolves_to_the_written_out_sections():
    """Values as the sections held them before the sets were factored out (typed here once more on purpose)."""
    r = pc.resolve_config(RAW, SCHEMA)
    k = 4.0 / 3.0
    fig8 = {"eps": 0.05, "k": k, "sigma": 5.0, "beta": 5.0}
    fig13 = {"eps": 0.05, "k": k, "sigma": 0.0, "beta": 1.0}
    assert {n: r["fig08"][n] for n in fig8} == fig8
    for fig in ("fig10", "fig11", "fig12"):
        assert {n: r[fig][n] for n in fig8} == fig8, fig
    for sec in (r["fig13"], r["fig15c"], r["regimes"]["maps"]["smr_set"], r["regimes"]["basins"]["smr_coexistence"],
                r["errata"]["parameter_sets"]["fig13"]):
        assert {n: sec[n] for n in fig13} == fig13
    assert {n: r["fig14d"][n] for n in fig8} == {"eps": 0.1, "k": 5.0, "sigma": -0.2, "beta": 0.0}
    assert r["regimes"]["maps"]["softening"]["k"] == -k
    assert set(r["fig05"]) >= {"k", "eps"} and not {"sigma", "beta"} & set(r["fig05"])
    assert set(r["fig09"]) == {"k", "lam", "N_max", "n_points"}
    assert "beta" not in r["fig06"] and r["fig06"]["sigma"] == 5.0
    assert not pc.references(r)


def test_the_fig13_set_is_written_once():
    text = (ROOT / "config.yaml").read_text()
    assert sum(1 for line in text.splitlines() if line.split("#")[0].strip() == "beta: 1.0") == 2  # fig13, softening
    refs = pc.references(RAW)
    assert {p for p, name in refs.items() if name == "fig13"} == {
        ("fig09",), ("fig13",), ("fig15c",), ("regimes", "maps", "smr_set"), ("regimes", "basins", "smr_coexistence"),
        ("errata", "parameter_sets", "fig13"), ("atlas", "panels", "b")}


def test_schema_rejects_unknown_sections_and_keys_naming_them():
    bad = {**RAW, "some_other_stage": {"anything": 1}}
    lines = pc.schema_errors(bad, SCHEMA)
    assert len(lines) == 1 and "'some_other_stage' was unexpected" in lines[0] and "(top level)" in lines[0]
    bad = copy.deepcopy(RAW)
    bad["fig09"]["N_mx"] = 1.0
    bad["regimes"]["maps"]["smr_set"]["lam_mn"] = 0.1
    text = "\n".join(pc.schema_errors(bad, SCHEMA))
    assert "'N_mx' was unexpected" in text and "'lam_mn' was unexpected" in text
    bad = copy.deepcopy(RAW)
    bad["parameter_sets"]["fig13"]["kk"] = 1.0
    assert "'kk' was unexpected" in "\n".join(pc.schema_errors(bad, SCHEMA))


def test_a_section_without_a_set_must_be_complete():
    bad = copy.deepcopy(RAW)
    del bad["fig13"]["parameter_set"]
    with pytest.raises(pc.ConfigError, match="'eps' is a required property"):
        pc.resolve_config(bad, SCHEMA)
    bad = copy.deepcopy(RAW)
    bad["parameter_sets"]["fig13"]["eps"] = 2.0  # invalid value inside a set: reported at the set
    with pytest.raises(pc.ConfigError, match=r"config key parameter_sets\.fig13\.eps = 2\.0 is invalid"):
        pc.resolve_config(bad, SCHEMA, {"parameter_sets": "x"})


def test_manifest_sections_add_the_sets_where_a_section_names_one():
    assert pc.manifest_sections(RAW, ["fig13", "figure_output"]) == ["fig13", "figure_output", "parameter_sets"]
    assert pc.manifest_sections(RAW, ["fig02", "figure_output"]) == ["fig02", "figure_output"]
    assert pc.manifest_sections(RAW, ["regimes"]) == ["regimes", "parameter_sets"]
    assert pc.manifest_sections(RAW, ["errata", "parameter_sets"]) == ["errata", "parameter_sets"]


def test_paper_params_and_read_config():
    cfg = pc.read_config()
    assert cfg == pc.resolve_config(RAW, SCHEMA)
    p = pc.paper_params(cfg, "fig13", lam=0.2, A=0.3)
    assert (p.eps, p.k, p.sigma, p.beta, p.lam, p.A) == (0.05, 4.0 / 3.0, 0.0, 1.0, 0.2, 0.3)
    with pytest.raises(pc.ConfigError, match="no parameter set 'nope'; the parameter sets are: fig13"):
        pc.parameter_set(cfg, "nope")


def test_regime_defaults_are_the_config_values():
    """RegimeThresholds() and RegimeHorizon() (the library's defaults) are config.yaml's regimes values."""
    reg = pc.read_config()["regimes"]
    assert asdict(RegimeThresholds()) == reg["thresholds"]
    assert asdict(RegimeHorizon()) == reg["horizon"]
    for name, value in {**asdict(RegimeThresholds()), **asdict(RegimeHorizon())}.items():
        expected = reg["thresholds"].get(name, reg["horizon"].get(name))
        assert type(value) is type(expected), name
