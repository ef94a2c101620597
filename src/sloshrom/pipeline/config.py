"""config.yaml as the workflow reads it: validated against workflow/schemas/config.schema.yaml and with its
parameter sets resolved.

The paper's parameter sets (ε, k, σ, β) are written once, in the top-level section ``parameter_sets``. A
section (or a nested mapping, e.g. ``regimes: maps: smr_set``) that states ``parameter_set: <name>`` takes
the values of that set, and its own values (λ, A, grids, ...) beside them; a value the section states
itself replaces the set's. A section takes from the set only the keys its schema defines (the Fig. 5
isoclines take k and ε, not σ and β, over which they are drawn), so that every notebook and job receives
exactly the flat mapping it takes, as if the section had been written out in full.

:func:`resolve_config` does the validation (the raw config, then the resolved one: a section must be
complete once its set is filled in) and the resolution; every message names the key, its value and what
is allowed. :func:`manifest_sections` names the config sections an output is made from, adding
``parameter_sets`` where one of them refers to a set, so that the manifest reports a changed set.

This is the one config loader of the workflow (workflow/rules/common.smk), the ``sloshrom`` command
(:func:`read_configs`) and ``sloshrom verify`` (:mod:`sloshrom.provenance.verify`). Beyond JSON Schema:
:func:`parse_config` reads a config file strictly (a duplicate key, which YAML and Snakemake silently
resolve to the last one, is an error naming the file, the key and both lines); :func:`merge_layers`
merges overlays as Snakemake merges ``--configfile`` overlays into config.yaml's values and records which
file set each key last (:func:`key_sources`, :func:`config_layers` for the workflow), so that a message
names the file a bad value came from. :func:`schema_errors` also refuses NaN and infinities anywhere
(``.nan`` passes ``minimum``), takes ``integer`` as an int only (JSON Schema accepts 300.0), and checks
the schema's own keyword ``x-compare`` (``[lhs, op, rhs, why]``, op ``<``, ``<=`` or ``divides``; paths
relative to the mapping, ``/``-separated, ``*`` for every key or item), which states the ranges
(lam_min < lam_max) and divisibilities (samples_per_period divides steps_per_period) that one key alone
cannot.
"""

from __future__ import annotations

import copy
import difflib
import json
import math
import os
import re
from collections.abc import Iterable, Mapping
from pathlib import Path

__all__ = [
    "SETS",
    "REFERENCE",
    "ConfigError",
    "repo_root",
    "load_schema",
    "parse_config",
    "load_config_file",
    "load_layers",
    "config_layers",
    "merge_layers",
    "key_sources",
    "source_of",
    "nonfinite_errors",
    "schema_errors",
    "section_keys",
    "references",
    "resolve",
    "resolve_config",
    "manifest_sections",
    "wildcard_alternatives",
    "read_configs",
    "read_config",
    "parameter_set",
    "paper_params",
]

#: the top-level section holding the named parameter sets
SETS = "parameter_sets"
#: the key by which a section refers to a set
REFERENCE = "parameter_set"


class ConfigError(ValueError):
    """config.yaml is invalid; ``lines`` holds one message per problem."""

    def __init__(self, lines: list[str]):
        self.lines = list(lines)
        super().__init__("\n".join(self.lines))


def repo_root() -> Path:
    """The checkout this module belongs to (the folder holding config.yaml and src/sloshrom)."""
    return Path(__file__).resolve().parents[3]


def load_schema(path=None) -> dict:
    import yaml

    path = Path(path) if path is not None else repo_root() / "workflow" / "schemas" / "config.schema.yaml"
    return yaml.safe_load(path.read_text())


def _label(path) -> str:
    """How a message names a config file: relative to the working directory where it lies inside it."""
    rel = os.path.relpath(os.path.abspath(path))
    return rel if not rel.startswith(os.pardir) else os.path.abspath(path)


def _strict_loader():
    """A yaml SafeLoader whose mappings refuse a key written twice (YAML and Snakemake keep the last)."""
    import yaml

    class StrictLoader(yaml.SafeLoader):
        pass

    def construct_mapping(loader, node):
        seen = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = loader.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise ConfigError(
                    [
                        f"{loader.name}, line {line}: duplicate key {key!r} (first written at line "
                        f"{seen[key]}); YAML would silently keep only the last one - write each key once"
                    ]
                )
            seen[key] = line
        return loader.construct_mapping(node, deep=True)

    StrictLoader.add_constructor("tag:yaml.org,2002:map", construct_mapping)
    return StrictLoader


def parse_config(text: str, name: str) -> dict:
    """The mapping of config text ``text`` (YAML or JSON), read strictly: a duplicate key at any level, a
    YAML syntax error or a top level that is no mapping is a :class:`ConfigError` naming the source
    (``name``, e.g. ``config file over.yaml``) and the line."""
    import yaml

    loader = _strict_loader()(text)
    loader.name = name
    try:
        data = loader.get_single_data()
    except yaml.YAMLError as exc:
        raise ConfigError([f"{name} is not valid YAML: {exc}"]) from None
    finally:
        loader.dispose()
    if data is None:
        return {}
    if not isinstance(data, Mapping):
        raise ConfigError([f"{name} must hold a mapping of sections, not {type(data).__name__}"])
    return dict(data)


def load_config_file(path) -> dict:
    """The mapping of config file ``path``, read strictly (:func:`parse_config`)."""
    label = _label(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError([f"config file {label} cannot be read: {exc.strerror or exc}"]) from None
    return parse_config(text, f"config file {label}")


def load_layers(files: Iterable) -> list[tuple[str, dict]]:
    """(label, mapping) of each config file of ``files``, in order, each read strictly
    (:func:`load_config_file`); the problems of all of them in one :class:`ConfigError`."""
    layers, errors = [], []
    for f in files:
        try:
            layers.append((_label(f), load_config_file(f)))
        except ConfigError as exc:
            errors.extend(exc.lines)
    if errors:
        raise ConfigError(errors)
    return layers


def config_layers(workflow) -> list[tuple[str, dict]]:
    """The config as Snakemake merged it, layer by layer, each file read again strictly
    (:func:`load_layers`): (label, mapping) in merge order - the Snakefile's ``configfile:`` (unless
    ``--replace-workflow-config``), then the ``--configfile`` overlays in order, then ``--config``.
    Snakemake merges each layer into the previous ones (:func:`merge_layers`), it does not replace them."""
    settings = workflow.config_settings
    cli = [str(f) for f in settings.configfiles]
    own = [str(f) for f in workflow.configfiles[len(cli) :]]
    layers = load_layers(([] if getattr(settings, "replace_workflow_config", False) else own) + cli)
    if settings.config:
        layers.append(("--config", copy.deepcopy(dict(settings.config))))
    return layers


def _canonical(obj) -> str:
    return json.dumps(obj, sort_keys=True, default=str)


def merge_layers(layers: Iterable[tuple[str, Mapping]]) -> tuple[dict, dict[tuple, list[str]]]:
    """The layers (label, mapping) merged in order as Snakemake merges ``--configfile`` overlays
    (``snakemake.utils.update_config``): a mapping is merged key by key, any other value replaces what an
    earlier layer had there (and below); an empty mapping leaves a key that is there as it is. Returns
    (merged config, sources): key path -> labels of the layers that set it or a key below it, in merge
    order; the last one set a value."""
    merged: dict = {}
    sources: dict[tuple, list[str]] = {}

    def drop(path):
        for p in [p for p in sources if p[: len(path)] == path and len(p) > len(path)]:
            del sources[p]

    def touch(path, label):
        labels = sources.setdefault(path, [])
        if label in labels:
            labels.remove(label)
        labels.append(label)

    def put(dst, src, path, label):
        for key, value in src.items():
            p = (*path, str(key))
            if not isinstance(value, Mapping):
                dst[key] = copy.deepcopy(value)
                drop(p)
                sources[p] = [label]
            elif value or key not in dst:  # Snakemake merges an empty mapping into nothing
                if not isinstance(dst.get(key), Mapping):
                    dst[key] = {}
                    drop(p)
                    sources.pop(p, None)
                put(dst[key], value, p, label)
                touch(p, label)

    for label, layer in layers:
        put(merged, layer, (), label)
    return merged, sources


def key_sources(layers: Iterable[tuple[str, Mapping]], expected: Mapping | None = None) -> dict[tuple, list[str]]:
    """Which layer (:func:`config_layers`) set each key (:func:`merge_layers`). Empty if the merge does not
    give ``expected`` (the config Snakemake holds): then no message names a file rather than a wrong one."""
    merged, sources = merge_layers(layers)
    if expected is not None and _canonical(merged) != _canonical(expected):
        return {}
    return sources


def source_of(sources: Mapping[tuple, list[str]], path: Iterable) -> list[str]:
    """The layers a key's value came from: the one that set it, or, for a mapping or a key the layers do
    not hold (e.g. a value filled in from a parameter set), those that set anything in its nearest
    enclosing mapping."""
    path = tuple(str(k) for k in path)
    for n in range(len(path), 0, -1):
        if path[:n] in sources:
            labels = sources[path[:n]]
            return labels[-1:] if n == len(path) and not _has_children(sources, path) else list(labels)
    return []


def _has_children(sources, path) -> bool:
    return any(len(p) > len(path) and p[: len(path)] == path for p in sources)


def _show(value) -> str:
    """A config value in a message: JSON, except non-finite floats (nan, inf, -inf) and mappings."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    if isinstance(value, Mapping):
        return "{...}"
    try:
        return json.dumps(value)
    except (TypeError, ValueError):
        return repr(value)


def _walk(node, path=()):
    yield path, node
    if isinstance(node, Mapping):
        for k, v in node.items():
            yield from _walk(v, (*path, str(k)))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _walk(v, (*path, str(i)))


def _nonfinite(value) -> bool:
    return isinstance(value, float) and not math.isfinite(value)


def _reader(readers: Mapping[str, str], section: str | None) -> str:
    return readers.get(section, f"rule {section}") if section else "the workflow"


def _suffix(schema_path: str, reader: str, files: list[str]) -> str:
    where = f"; set in {', '.join(files)}" if files else ""
    return f" (schema: {schema_path}; read by {reader}{where})"


def nonfinite_errors(
    cfg: Mapping, readers: Mapping[str, str] | None = None, sources: Mapping[tuple, list[str]] | None = None
) -> list[str]:
    """One line per NaN or infinity anywhere in ``cfg`` (YAML ``.nan``, ``.inf``; they pass every
    ``minimum`` and ``maximum`` of the schema, and no parameter of the model or of a grid may be one)."""
    readers, sources = readers or {}, sources or {}
    return [
        f"config key {'.'.join(path)} = {_show(value)} is invalid: not a finite number (NaN and "
        f"infinities are refused: every value is a parameter of the model or a numerical setting)"
        + _suffix("finite numbers only", _reader(readers, path[0] if path else None), source_of(sources, path))
        for path, value in _walk(cfg)
        if _nonfinite(value)
    ]


_OPS = {
    "<": ("be less than", lambda a, b: a < b),
    "<=": ("be at most", lambda a, b: a <= b),
    "divides": ("divide", lambda a, b: a != 0 and b % a == 0),
}


def _select(instance, path) -> Iterable[tuple[tuple[str, ...], object]]:
    """(relative key path, value) of every value at ``path`` (``/``-separated, ``*``: every key or item)."""
    found = [((), instance)]
    for part in str(path).split("/"):
        nxt = []
        for p, node in found:
            if isinstance(node, Mapping):
                keys = list(node) if part == "*" else [part] if part in node else []
                nxt += [((*p, str(k)), node[k]) for k in keys]
            elif isinstance(node, list):
                here = part.isdigit() and int(part) < len(node)
                idx = range(len(node)) if part == "*" else [int(part)] if here else []
                nxt += [((*p, str(i)), node[i]) for i in idx]
        found = nxt
    return found


def _compare(validator, rules, instance, schema):
    """Keyword ``x-compare``: each rule ``[lhs, op, rhs]`` or ``[lhs, op, rhs, why]`` holds for every pair
    of values at the two paths (numbers only; a non-number is the type check's to report)."""
    from jsonschema.exceptions import ValidationError

    def number(v, op):
        kinds = (int,) if op == "divides" else (int, float)
        return isinstance(v, kinds) and not isinstance(v, bool) and math.isfinite(v)

    for lhs, op, rhs, *why in rules:
        text, holds = _OPS[op]
        for lpath, a in _select(instance, lhs):
            for rpath, b in _select(instance, rhs):
                if number(a, op) and number(b, op) and not holds(a, b):
                    reason = f" ({why[0]})" if why else ""
                    err = ValidationError(
                        f"{'.'.join(lpath)} = {_show(a)} must {text} {'.'.join(rpath)} = {_show(b)}{reason}"
                    )
                    err.related = ((lpath, a), (rpath, b), f"must {text}", reason)
                    yield err


def _indexed(rel: tuple[str, ...], parent: str) -> str:
    """A relative key path in a message, items as ``name[i]`` (``x_range[0]``, ``zoom[1]``)."""
    out = parent if rel and rel[0].isdigit() else ""
    for part in rel:
        out += f"[{part}]" if part.isdigit() else (f".{part}" if out else part)
    return out


def _validator(schema: Mapping):
    """The schema's validator class, with ``integer`` an int only (not 300.0) and keyword ``x-compare``."""
    import jsonschema

    base = jsonschema.validators.validator_for(schema)
    checker = base.TYPE_CHECKER.redefine(
        "integer", lambda _checker, value: isinstance(value, int) and not isinstance(value, bool)
    )
    return jsonschema.validators.extend(base, validators={"x-compare": _compare}, type_checker=checker)(schema)


def schema_errors(
    cfg: Mapping,
    schema: Mapping,
    readers: Mapping[str, str] | None = None,
    sources: Mapping[tuple, list[str]] | None = None,
) -> list[str]:
    """One line per violation of ``cfg``: key path, value, what is allowed, the schema's rule, who reads the
    section (``readers``: section -> description; default "rule <section>") and the file the value came
    from (``sources``, :func:`key_sources`). NaN and infinities are refused first (:func:`nonfinite_errors`);
    the schema's errors about them are not repeated."""
    readers, sources = readers or {}, sources or {}
    lines = nonfinite_errors(cfg, readers, sources)
    errors = sorted(_validator(schema).iter_errors(cfg), key=lambda e: list(map(str, e.absolute_path)))
    for err in errors:
        if _nonfinite(err.instance):
            continue
        path = tuple(str(k) for k in err.absolute_path)
        where = ".".join(path) or "(top level)"
        schema_path = "/".join(map(str, err.absolute_schema_path))
        section = path[0] if path else None
        related = getattr(err, "related", None)
        if related:
            (lpath, a), (rpath, b), text, reason = related
            keys = [".".join((*path, *lpath)), ".".join((*path, *rpath))]
            own = [source_of(sources, (*path, *p)) for p in (lpath, rpath)]
            files = own[0] if own[0] == own[1] else [f"{k} in {', '.join(f) or '?'}" for k, f in zip(keys, own)]
            short = [_indexed(p, path[-1] if path else "") for p in (lpath, rpath)]
            head = (
                f"config keys {keys[0]} = {_show(a)} and {keys[1]} = {_show(b)} are invalid: "
                f"{short[0]} {text} {short[1]}{reason}"
            )
        elif err.validator == "required":
            name = next(
                (r for r in err.validator_value if r not in err.instance and repr(r) in err.message), err.message
            )
            key = (*path, str(name))
            section = key[0]
            files = source_of(sources, path) if path else []
            head = (
                f"config key {'.'.join(key)} is missing: {err.message}"
                if path
                else f"config section {name} is missing: {err.message} (every section of the schema is needed)"
            )
        elif "propertyNames" in err.absolute_schema_path:
            name = err.instance
            pattern = err.schema.get("pattern", "")
            files = source_of(sources, (*path, str(name)))
            head = (
                f"config key {where} holds the name {_show(name)}, which is not allowed: the names in "
                f"{where} become parts of output paths and of wildcards, so each must match {pattern} "
                f"(a letter, then letters, digits or _, at most {err.schema.get('maxLength', '-')} "
                f"characters): {err.message}"
            )
        elif err.validator == "additionalProperties" and isinstance(err.instance, Mapping):
            allowed = list(err.schema.get("properties", {}))
            unexpected = [
                k
                for k in err.instance
                if k not in allowed and not any(re.search(p, str(k)) for p in err.schema.get("patternProperties", {}))
            ]
            files = list(dict.fromkeys(f for k in unexpected for f in source_of(sources, (*path, str(k)))))
            hints = [
                f"{k!r}: did you mean {m[0]!r}?"
                for k in unexpected
                if (m := difflib.get_close_matches(str(k), allowed, n=1))
            ]
            head = (
                f"config key {where} = {{...}} is invalid: {err.message}"
                + (f"; allowed here: {', '.join(allowed)}" if allowed else "")
                + (f" ({'; '.join(hints)})" if hints else "")
            )
        else:
            files = source_of(sources, path)
            head = f"config key {where} = {_show(err.instance)} is invalid: {err.message}"
            if err.validator == "type" and isinstance(err.instance, float) and "integer" in str(err.validator_value):
                head += f" (an integer is written without a decimal point: {int(err.instance)}, not {err.instance})"
        lines.append(head + _suffix(schema_path, _reader(readers, section), files))
    return lines


def _deref(schema: Mapping, node: Mapping) -> Mapping:
    while isinstance(node, Mapping) and "$ref" in node:
        ref = node["$ref"]
        if not ref.startswith("#/"):
            raise ValueError(f"only local $ref are supported, not {ref!r}")
        node = schema
        for part in ref[2:].split("/"):
            node = node[part]
    return node


def section_keys(schema: Mapping, path: Iterable[str]) -> set[str] | None:
    """The keys the schema defines for the mapping at ``path`` (e.g. ``("regimes", "maps", "softening")``),
    without ``parameter_set``; None where the schema does not list them (a set is then taken whole)."""
    node = _deref(schema, schema)
    for key in path:
        if key in node.get("properties", {}):
            node = node["properties"][key]
        elif any(re.search(pat, key) for pat in node.get("patternProperties", {})):
            node = next(v for pat, v in node["patternProperties"].items() if re.search(pat, key))
        elif isinstance(node.get("additionalProperties"), Mapping):
            node = node["additionalProperties"]
        else:
            return None
        node = _deref(schema, node)
    if "properties" not in node:
        return None
    return set(node["properties"]) - {REFERENCE}


def references(cfg: Mapping) -> dict[tuple[str, ...], str]:
    """Every reference to a parameter set: key path of the referring mapping -> set name."""
    out = {}

    def walk(node, path):
        if isinstance(node, Mapping):
            if REFERENCE in node and path[:1] != (SETS,):
                out[path] = node[REFERENCE]
            for k, v in node.items():
                walk(v, (*path, str(k)))

    walk(cfg, ())
    return out


def resolve(cfg: Mapping, schema: Mapping | None = None) -> dict:
    """``cfg`` with every reference replaced by the set's values (the keys the schema defines for the
    referring mapping, see :func:`section_keys`) followed by the mapping's own values. An unknown set name
    is a :class:`ConfigError` naming the key, the name and the known sets."""
    sets = cfg.get(SETS) or {}
    out = copy.deepcopy(dict(cfg))
    errors = []
    for path, name in sorted(references(cfg).items()):
        where = ".".join(path)
        if not isinstance(name, str) or name not in sets:
            errors.append(
                f"config key {where}.{REFERENCE} = {json.dumps(name)} names no parameter set; the "
                f"parameter sets (config section {SETS}) are: {', '.join(sorted(sets)) or '(none)'}"
            )
            continue
        parent = out
        for key in path[:-1]:
            parent = parent[key]
        own = {k: v for k, v in parent[path[-1]].items() if k != REFERENCE}
        keys = section_keys(schema, path) if schema is not None else None
        taken = {k: copy.deepcopy(v) for k, v in sets[name].items() if keys is None or k in keys}
        parent[path[-1]] = {**taken, **own}
    if errors:
        raise ConfigError(errors)
    return out


def resolve_config(
    cfg: Mapping,
    schema: Mapping,
    readers: Mapping[str, str] | None = None,
    sources: Mapping[tuple, list[str]] | None = None,
) -> dict:
    """Validate ``cfg``, resolve its parameter sets and validate the result (each section complete);
    :class:`ConfigError` with every problem found, else the resolved config. ``sources``
    (:func:`key_sources`) lets every message name the file its value came from."""
    errors = schema_errors(cfg, schema, readers, sources)
    if errors:
        raise ConfigError(errors)
    resolved = resolve(cfg, schema)
    errors = schema_errors(resolved, schema, readers, sources)
    if errors:
        raise ConfigError([f"{e} [after filling in the parameter sets]" for e in errors])
    return resolved


def manifest_sections(cfg: Mapping, sections: Iterable[str]) -> list[str]:
    """``sections`` (top-level config sections an output is made from), plus ``parameter_sets`` where one of
    them refers to a parameter set: the manifest then records the sets' hash too."""
    sections = list(dict.fromkeys(sections))
    refs = references(cfg)
    if SETS not in sections and any(path[0] in sections for path in refs):
        sections.append(SETS)
    return sections


def wildcard_alternatives(names: Iterable[str]) -> str:
    """A regular expression matching exactly one of ``names`` (each escaped), for ``wildcard_constraints``:
    a name is a literal, never a pattern."""
    return "|".join(re.escape(str(n)) for n in names)


def read_configs(overlays: Iterable = (), path=None, schema=None) -> tuple[dict, dict]:
    """(raw, resolved) config: config.yaml of this checkout (or ``path``) with the files ``overlays`` merged
    into it in order, as ``snakemake --configfile config.yaml FILE ...`` merges them (:func:`merge_layers`),
    each file read strictly (:func:`load_layers`); validated and resolved (:func:`resolve_config`), every
    message naming the file its value came from."""
    path = Path(path) if path is not None else repo_root() / "config.yaml"
    raw, sources = merge_layers(load_layers([path, *overlays]))
    return raw, resolve_config(raw, schema if schema is not None else load_schema(), sources=sources)


def read_config(path=None, schema=None) -> dict:
    """config.yaml of this checkout (or ``path``), read strictly, validated and resolved (:func:`read_configs`)."""
    return read_configs((), path, schema)[1]


def parameter_set(cfg: Mapping, name: str) -> dict:
    """The values of parameter set ``name`` of the (raw or resolved) config."""
    sets = cfg.get(SETS) or {}
    if name not in sets:
        raise ConfigError([f"no parameter set {name!r}; the parameter sets are: {', '.join(sorted(sets))}"])
    return dict(sets[name])


def paper_params(cfg: Mapping, name: str, **overrides):
    """:class:`~sloshrom.model.params.Params` of parameter set ``name`` with ``overrides`` (λ, A, ...)."""
    from ..model.params import Params

    return Params.from_mapping(parameter_set(cfg, name), **overrides)
