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
"""

from __future__ import annotations

import copy
import json
import re
from collections.abc import Iterable, Mapping
from pathlib import Path

__all__ = ["SETS", "REFERENCE", "ConfigError", "repo_root", "load_schema", "schema_errors", "section_keys",
           "references", "resolve", "resolve_config", "manifest_sections", "read_config", "parameter_set",
           "paper_params"]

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


def schema_errors(cfg: Mapping, schema: Mapping, readers: Mapping[str, str] | None = None) -> list[str]:
    """One line per schema violation of ``cfg``: key path, value, what is allowed, the schema's rule and
    who reads the section (``readers``: section -> description; default "rule <section>")."""
    import jsonschema

    readers = readers or {}
    validator = jsonschema.validators.validator_for(schema)(schema)
    lines = []
    for err in sorted(validator.iter_errors(cfg), key=lambda e: list(map(str, e.absolute_path))):
        path = ".".join(str(k) for k in err.absolute_path) or "(top level)"
        section = str(err.absolute_path[0]) if err.absolute_path else None
        reader = readers.get(section, f"rule {section}") if section else "the workflow"
        value = json.dumps(err.instance) if not isinstance(err.instance, dict) else "{...}"
        lines.append(f"config key {path} = {value} is invalid: {err.message} "
                     f"(schema: {'/'.join(map(str, err.absolute_schema_path))}; read by {reader})")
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
            errors.append(f"config key {where}.{REFERENCE} = {json.dumps(name)} names no parameter set; the "
                          f"parameter sets (config section {SETS}) are: {', '.join(sorted(sets)) or '(none)'}")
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


def resolve_config(cfg: Mapping, schema: Mapping, readers: Mapping[str, str] | None = None) -> dict:
    """Validate ``cfg``, resolve its parameter sets and validate the result (each section complete);
    :class:`ConfigError` with every problem found, else the resolved config."""
    errors = schema_errors(cfg, schema, readers)
    if errors:
        raise ConfigError(errors)
    resolved = resolve(cfg, schema)
    errors = schema_errors(resolved, schema, readers)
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


def read_config(path=None, schema=None) -> dict:
    """config.yaml of this checkout (or ``path``), validated and resolved."""
    import yaml

    path = Path(path) if path is not None else repo_root() / "config.yaml"
    return resolve_config(yaml.safe_load(path.read_text()), schema if schema is not None else load_schema())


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
