"""sloshrom.pipeline.config: parameter sets written once, resolved into the flat sections the notebooks and
jobs receive; the schema's strictness; the manifest's sections."""

from __future__ import annotations

import copy
import json
import re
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
    "$defs": {
        "entry": {
            "type": "object",
            "properties": {"parameter_set": {}, "eps": {}, "k": {}, "sigma": {}, "beta": {}, "lam": {}},
        }
    },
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
    assert pc.section_keys(SCHEMA, ["fig05"]) == {
        "k",
        "eps",
        "levels_A",
        "levels_lambda",
        "sigma_min",
        "sigma_max",
        "beta_bar_min",
        "beta_bar_max",
        "n_grid",
    }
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
    for sec in (
        r["fig13"],
        r["fig15c"],
        r["regimes"]["maps"]["smr_set"],
        r["regimes"]["basins"]["smr_coexistence"],
        r["errata"]["parameter_sets"]["fig13"],
    ):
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
        ("fig09",),
        ("fig13",),
        ("fig15c",),
        ("regimes", "maps", "smr_set"),
        ("regimes", "basins", "smr_coexistence"),
        ("errata", "parameter_sets", "fig13"),
        ("atlas", "panels", "b"),
        ("sweep",),
    }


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


# ------------------------------------------------------------------ names, non-finite values, integers, ranges


def _errors(bad, sources=None):
    return "\n".join(pc.schema_errors(bad, SCHEMA, {"regimes": "the rules of workflow/rules/regimes.smk"}, sources))


@pytest.mark.parametrize("name", ["../../tmp/x", "/tmp/x", "a/b", "x.y", "a b", "_x", "1st", "a|b", "x" * 65])
def test_a_name_that_becomes_a_path_must_be_a_plain_word(name):
    """Map names become output paths (results/regimes/maps/<name>/...) and wildcard alternatives."""
    bad = copy.deepcopy(RAW)
    bad["regimes"]["maps"][name] = bad["regimes"]["maps"].pop("softening")
    text = _errors(bad)
    assert f"config key regimes.maps holds the name {json.dumps(name)}, which is not allowed" in text, text
    assert "^[A-Za-z][A-Za-z0-9_]*$" in text and "read by the rules of workflow/rules/regimes.smk" in text
    with pytest.raises(pc.ConfigError):
        pc.resolve_config(bad, SCHEMA)


def test_every_name_or_string_the_config_chooses_is_restricted():
    """No config string can become a path outside the checkout: every mapping whose keys the config chooses
    restricts them (propertyNames), every string value has a pattern or an enum."""

    def walk(node, where):
        while isinstance(node, dict) and "$ref" in node:  # local references only (#/$defs/...)
            target = SCHEMA
            for part in node["$ref"][2:].split("/"):
                target = target[part]
            node = target
        if not isinstance(node, dict):
            return
        if node.get("type") == "object" and (
            node.get("patternProperties") or isinstance(node.get("additionalProperties"), dict)
        ):
            assert "propertyNames" in node, where
        if node.get("type") == "string":
            assert "pattern" in node or "enum" in node, where
        for key in ("properties", "patternProperties", "$defs"):
            for k, v in node.get(key, {}).items():
                walk(v, f"{where}/{k}")
        for key in ("items", "additionalProperties", "then", "propertyNames"):
            if isinstance(node.get(key), dict):
                walk(node[key], f"{where}/{key}")

    walk(SCHEMA, "")
    named = [
        p
        for p in (
            "parameter_sets",
            "atlas/panels",
            "regimes/maps",
            "errata/parameter_sets",
            "validation/parameter_sets",
        )
    ]
    for p in named:
        node = SCHEMA
        for part in p.split("/"):
            node = node["properties"][part]
        assert node["propertyNames"] == {"$ref": "#/$defs/name"}, p


def test_wildcard_alternatives_are_literal_names():
    import re

    alt = pc.wildcard_alternatives(["fig8_set", "a.b", "c|d"])
    assert re.fullmatch(alt, "a.b") and re.fullmatch(alt, "c|d") and re.fullmatch(alt, "fig8_set")
    assert not re.fullmatch(alt, "axb") and not re.fullmatch(alt, "c") and not re.fullmatch(alt, "d")


@pytest.mark.parametrize("text, shown", [(".nan", "nan"), (".inf", "inf"), ("-.inf", "-inf"), (".NaN", "nan")])
def test_nan_and_infinities_are_refused_naming_key_and_value(tmp_path, text, shown):
    f = tmp_path / "c.yaml"
    f.write_text((ROOT / "config.yaml").read_text().replace("  lam_min: 0.001 ", f"  lam_min: {text} ", 1))
    cfg = pc.load_config_file(f)
    with pytest.raises(pc.ConfigError) as e:
        pc.resolve_config(cfg, SCHEMA, sources=pc.key_sources([("c.yaml", cfg)]))
    assert len(e.value.lines) == 1, e.value.lines  # reported once, not also as a failed comparison
    assert f"config key fig04.lam_min = {shown} is invalid: not a finite number" in e.value.lines[0]
    assert "read by rule fig04; set in c.yaml" in e.value.lines[0]
    bad = copy.deepcopy(RAW)
    bad["fig08"]["lams"][1] = float("nan")
    bad["regimes"]["basins"]["x_range"][0] = float("-inf")
    text = _errors(bad)
    assert "config key fig08.lams.1 = nan is invalid" in text and "regimes.basins.x_range.0 = -inf is invalid" in text


@pytest.mark.parametrize(
    "path, value",
    [
        (("figure_output", "dpi"), 300.0),
        (("regimes", "tiles"), 8.0),
        (("fig10", "periods"), 1000.0),
        (("fig04", "tol_digits"), True),
    ],
)
def test_an_integer_is_an_int_not_a_float_or_bool(path, value):
    bad = copy.deepcopy(RAW)
    bad[path[0]][path[1]] = value
    text = _errors(bad)
    key = ".".join(path)
    assert (
        f"config key {key} = {json.dumps(value)} is invalid: {json.dumps(value).replace('true', 'True')} "
        f"is not of type 'integer'" in text
    ), text
    if isinstance(value, float):
        assert f"written without a decimal point: {int(value)}, not {value}" in text


def test_an_unknown_section_is_refused_with_the_nearest_name():
    bad = {**RAW, "fig4": {"lam_max": 0.7}}
    text = _errors(bad, pc.key_sources([("config.yaml", RAW), ("o.yaml", {"fig4": {"lam_max": 0.7}})]))
    assert "'fig4' was unexpected" in text and "did you mean 'fig04'?" in text and "set in o.yaml" in text


def test_a_missing_section_is_named():
    bad = {k: v for k, v in RAW.items() if k != "fig04"}
    text = _errors(bad)
    assert "config section fig04 is missing" in text and "read by rule fig04" in text
    bad = copy.deepcopy(RAW)
    del bad["regimes"]["maps"]["fig8_set"]["n_A"]
    assert "config key regimes.maps.fig8_set.n_A is missing" in _errors(bad)


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda c: c["fig02"].update(h_over_R_min=5.0),
            "config keys fig02.h_over_R_min = 5.0 and fig02.h_over_R_max = 4.0 are invalid: h_over_R_min must be less "
            "than h_over_R_max (the h/R axis drawn) (schema: properties/fig02/x-compare; read by rule fig02",
        ),
        (
            lambda c: c["fig04"].update(lam_min=0.7),
            "fig04.lam_min = 0.7 and fig04.lam_max = 0.7 are invalid: lam_min must be less than lam_max",
        ),
        (
            lambda c: c["fig05"].update(sigma_min=4.0, sigma_max=-4.0),
            "fig05.sigma_min = 4.0 and fig05.sigma_max = -4.0",
        ),
        (
            lambda c: c["fig07"].update(beta_bar_max=0.0001, beta_bar_min=1.0),
            "fig07.beta_bar_min = 1.0 and fig07.beta_bar_max",
        ),
        (lambda c: c["fig08"].update(lam_max_curves=0.5), "fig08.lams.0 = 0.6 and fig08.lam_max_curves = 0.5"),
        (
            lambda c: c["regimes"]["maps"]["smr_set"].update(A_min=2.0),
            "regimes.maps.smr_set.A_min = 2.0 and regimes.maps.smr_set.A_max = 1.0 are invalid",
        ),
        (
            lambda c: c["regimes"]["basins"].update(x_range=[1.5, -1.5]),
            "regimes.basins.x_range.0 = 1.5 and regimes.basins.x_range.1 = -1.5 are invalid: x_range[0] must be less "
            "than x_range[1]",
        ),
        (lambda c: c["regimes"]["full_model"].update(lam_max=0.01), "regimes.full_model.lam_min = 0.05 and"),
        (
            lambda c: c["regimes"].update(tiles=40),
            "regimes.tiles = 40 and regimes.maps.softening.n_lam = 30 are "
            "invalid: tiles must be at most maps.softening.n_lam",
        ),
        (lambda c: c["atlas"]["panels"]["a"].update(zoom=[0.3, 0.235, 1.58, 1.7]), "atlas.panels.a.zoom.0 = 0.3 and"),
        (lambda c: c["atlas"].update(lam_min=0.65), "atlas.lam_min = 0.65 and atlas.panels.b.lam_max = 0.6"),
        (lambda c: c["errata"]["figure"].update(A_min=3.0), "errata.figure.A_min = 3.0 and errata.figure.A_max = 2.5"),
        (lambda c: c["validation"]["averaged"].update(lam_max=0.001), "validation.averaged.lam_min = 0.005 and"),
        (
            lambda c: c["fig10"].update(samples_per_period=12),
            "config keys fig10.samples_per_period = 12 and fig10.steps_per_period = 128 are invalid: "
            "samples_per_period must divide steps_per_period (every kept sample is an RK4 step",
        ),
        (
            lambda c: c["fig11"].update(slow_samples_per_period=3),
            "fig11.slow_samples_per_period = 3 and fig11.samples_per_period = 16 are invalid: slow_samples_per_period "
            "must divide samples_per_period",
        ),
        (
            lambda c: c["fig15c"].update(steps_per_period=100),
            "fig15c.samples_per_period = 16 and fig15c.steps_per_period = 100",
        ),
    ],
)
def test_ranges_and_divisibility_are_checked_naming_both_keys(edit, message):
    bad = copy.deepcopy(RAW)
    edit(bad)
    text = _errors(bad)
    assert message in text, text
    with pytest.raises(pc.ConfigError):
        pc.resolve_config(bad, SCHEMA)


# ------------------------------------------------------------------ strict files, overlays and their sources


def test_a_duplicate_key_is_refused_with_its_lines(tmp_path):
    f = tmp_path / "dup.yaml"
    f.write_text("fig02:\n  n_points: 3\n  n_points: 4\nfig09:\n  lam: 0.2\n")
    with pytest.raises(
        pc.ConfigError, match=r"dup\.yaml, line 3: duplicate key 'n_points' \(first written at line 2\)"
    ):
        pc.load_config_file(f)
    f.write_text("fig09:\n  lam: 0.2\nfigure_output: {dpi: 300}\nfig09:\n  N_max: 1.0\n")  # a section twice
    with pytest.raises(pc.ConfigError, match=r"line 4: duplicate key 'fig09' \(first written at line 1\)"):
        pc.load_config_file(f)
    f.write_text("a: {b: {c: 1, c: 2}}\n")  # any depth, flow style too
    with pytest.raises(pc.ConfigError, match="duplicate key 'c'"):
        pc.load_config_file(f)
    f.write_text("base: &b {x: 1}\nuse:\n  <<: *b\n  x: 2\n")  # a merge key is no duplicate
    assert pc.load_config_file(f)["use"] == {"x": 2}
    assert pc.load_config_file(ROOT / "config.yaml") == RAW
    f.write_text("- 1\n")
    with pytest.raises(pc.ConfigError, match="must hold a mapping of sections"):
        pc.load_config_file(f)


def test_key_sources_follow_snakemakes_merge():
    from snakemake.utils import update_config

    base = {"a": {"x": 1, "y": {"p": 1}}, "b": 2}
    over = {"a": {"x": 5, "y": 3}, "c": {"z": 1}}
    cli = {"a": {"y": {"q": 1}}}
    merged = copy.deepcopy(base)
    update_config(merged, over)
    update_config(merged, cli)
    src = pc.key_sources([("config.yaml", base), ("o.yaml", over), ("--config", cli)], merged)
    assert pc.source_of(src, ("a", "x")) == ["o.yaml"]
    assert pc.source_of(src, ("b",)) == ["config.yaml"]
    assert pc.source_of(src, ("a", "y", "q")) == ["--config"]
    assert ("a", "y", "p") not in src  # replaced by o.yaml's scalar, then by --config's mapping
    assert pc.source_of(src, ("a",)) == ["config.yaml", "o.yaml", "--config"]
    assert pc.source_of(src, ("a", "unknown")) == ["config.yaml", "o.yaml", "--config"]
    assert pc.key_sources([("config.yaml", base)], merged) == {}  # not what Snakemake holds: no file named


@pytest.mark.parametrize(
    "base, over",
    [
        ({"a": {"x": 1, "y": {"p": 1}}, "b": 2}, {"a": {"x": 5, "y": 3}, "c": {"z": 1}}),  # a scalar replaces a mapping
        ({"a": 1, "b": None}, {"a": {"x": 1}, "b": {"y": [1]}}),  # a mapping replaces a scalar
        ({"a": 1, "b": {"x": 1}, "n": None}, {"a": {}, "b": {}, "c": {}, "n": {}}),  # an empty mapping: only a new key
        ({"a": [1, 2], "b": {"x": {"y": 1}}}, {"a": [3], "b": {"x": {"z": 2}}}),  # lists are replaced, not merged
    ],
)
def test_merge_layers_is_snakemakes_merge(base, over):
    from snakemake.utils import update_config

    expected = copy.deepcopy(base)
    update_config(expected, copy.deepcopy(over))
    merged, sources = pc.merge_layers([("config.yaml", base), ("o.yaml", over)])
    assert merged == expected
    assert pc.key_sources([("config.yaml", base), ("o.yaml", over)], expected) == sources != {}


def test_the_workflow_the_command_and_verify_merge_an_overlay_identically(tmp_path, monkeypatch):
    """config.yaml <- an overlay that replaces a set's value, a nested value, a list and adds nothing else:
    Snakemake's merge (which the workflow's config is, its sources checked against it), ``sloshrom``'s
    (read_configs) and verify's (current_config, from the manifest's record of the build) give one config."""
    from snakemake.utils import update_config

    from sloshrom.provenance.manifest import config_record
    from sloshrom.provenance.verify import current_config

    overlay = tmp_path / "over.yaml"
    overlay.write_text(
        "parameter_sets:\n  fig6_8: {eps: 0.1}\nfig08: {lams: [0.5, 0.3, 0.2]}\n"
        "regimes:\n  maps:\n    softening: {n_lam: 70}\n"
    )
    snakemake = copy.deepcopy(RAW)
    update_config(snakemake, yaml.safe_load(overlay.read_text()))
    monkeypatch.chdir(ROOT)
    layers = pc.load_layers(["config.yaml", overlay])
    assert pc.key_sources(layers, snakemake) != {}  # the workflow's sources: the merge Snakemake made
    command = pc.read_configs([overlay])[0]
    records = config_record(["config.yaml"], [str(overlay)], {}, False, ROOT)
    verify = current_config(ROOT, records)[0]
    assert command == verify == snakemake
    assert snakemake["parameter_sets"]["fig6_8"]["k"] == RAW["parameter_sets"]["fig6_8"]["k"]  # merged, not replaced
    assert snakemake["regimes"]["maps"]["softening"]["n_lam"] == 70 != RAW["regimes"]["maps"]["softening"]["n_lam"]


def test_an_error_names_the_file_the_bad_value_came_from():
    over = {"fig08": {"lams": [-0.6, 0.4, 0.1]}, "regimes": {"maps": {"softening": {"n_lam": 1}}}}
    merged = copy.deepcopy(RAW)
    merged["fig08"]["lams"] = [-0.6, 0.4, 0.1]
    merged["regimes"]["maps"]["softening"]["n_lam"] = 1
    merged["fig09"]["lam"] = -1.0  # as if config.yaml itself held it
    raw = copy.deepcopy(RAW)
    raw["fig09"]["lam"] = -1.0
    src = pc.key_sources([("config.yaml", raw), ("tests/over.yaml", over)], merged)
    text = _errors(merged, src)
    assert re.search(r"config key fig08\.lams\.0 = -0\.6 is invalid.*set in tests/over\.yaml\)", text)
    assert re.search(r"config key regimes\.maps\.softening\.n_lam = 1 is invalid.*set in tests/over\.yaml\)", text)
    assert re.search(r"config key fig09\.lam = -1\.0 is invalid.*set in config\.yaml\)", text)


def test_the_schema_is_what_yaml_safe_load_reads():
    """load_schema reads with libyaml where PyYAML has it: the same schema as the pure-Python reader's."""
    assert SCHEMA == yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())


def test_a_text_read_again_is_not_parsed_again_and_each_caller_gets_its_own_copy(monkeypatch):
    parsed = []
    real = pc._parse_mapping
    monkeypatch.setattr(pc, "_parse_mapping", lambda text, name: parsed.append(name) or real(text, name))
    monkeypatch.setattr(pc, "_PARSED", {})
    text = "fig02:\n  n_points: 40\n"
    first = pc.parse_config(text, "config file a.yaml")
    first["fig02"]["n_points"] = 1  # a caller's change reaches no other caller
    assert pc.parse_config(text, "config file a.yaml") == {"fig02": {"n_points": 40}}
    assert parsed == ["config file a.yaml"]
    # another name is another source (its messages name it): parsed on its own
    assert pc.parse_config(text, "config file b.yaml") == {"fig02": {"n_points": 40}}
    assert parsed == ["config file a.yaml", "config file b.yaml"]
    # a refused text is refused every time, and not kept
    for _ in range(2):
        with pytest.raises(pc.ConfigError, match="line 2"):
            pc.parse_config("a: 1\na: 2\n", "config file c.yaml")
    assert len(pc._PARSED) == 2
    # bounded: the oldest texts go first
    for i in range(3 * pc.PARSED_KEPT):
        pc.parse_config(f"s{i}: 1\n", "config file d.yaml")
    assert len(pc._PARSED) == pc.PARSED_KEPT
    assert ("fig02:\n  n_points: 40\n", "config file a.yaml") not in pc._PARSED
