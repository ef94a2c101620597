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

A config file is untrusted input: :func:`parse_config` refuses, before building anything from it, a file
larger than :data:`MAX_FILE_BYTES`, YAML whose nodes, aliases expanded, exceed :data:`MAX_NODES` (an alias
bomb), nesting deeper than :data:`MAX_DEPTH`, a recursive alias, any tag beyond plain mappings, lists,
strings, numbers, booleans and null (``!!python/object``, ``!!set``, a date, ...), a key that is no string,
an integer of more than :data:`MAX_INT_DIGITS` digits and a file that sets nothing (empty or comments only:
Snakemake refuses it too; ``{}`` sets nothing). Each refusal is one :class:`ConfigError` line naming the
file, the line, the bound and the rule; every value a message echoes is cut to :data:`MAX_SHOWN` characters.
:func:`retype_cli_config` reads a ``--config key={...}`` mapping or list (which Snakemake reads with every
leaf a string: ``{"dpi": 300}`` gives ``"300"``) again with the same strict reader, typed.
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
    "retype_cli_config",
    "MAX_FILE_BYTES",
    "MAX_NODES",
    "MAX_DEPTH",
    "MAX_INT_DIGITS",
    "MAX_SHOWN",
    "clip",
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

# Bounds of a config file, checked before anything is built from it (a config file is untrusted input).
#: largest config file, in bytes (config.yaml: about 22 kB; its overlays: 1-2 kB)
MAX_FILE_BYTES = 1_000_000
#: most YAML nodes (keys, values, items) of a file with its aliases expanded (config.yaml: 664, 30x fewer); a
#: 414-byte "billion laughs" file of 9 levels of 9 aliases expands to 9^8 ≈ 4e7; PyYAML composes ~50 us a node
MAX_NODES = 20_000
#: deepest nesting of mappings and lists (config.yaml: 6); PyYAML composes recursively
MAX_DEPTH = 32
#: most digits of an integer (no size or seed of the config comes near; Python refuses to print one of > 4300)
MAX_INT_DIGITS = 30
#: most characters of a value echoed in a message (a path-like name of a test's tmp directory is ~90)
MAX_SHOWN = 200

#: the YAML tags a config value may have: JSON's types (and YAML's merge key ``<<``)
_PLAIN_TAGS = frozenset(
    f"tag:yaml.org,2002:{t}" for t in ("null", "bool", "int", "float", "str", "seq", "map", "merge")
)


class ConfigError(ValueError):
    """config.yaml is invalid; ``lines`` holds one message per problem."""

    def __init__(self, lines: list[str]):
        self.lines = list(lines)
        super().__init__("\n".join(self.lines))


def repo_root() -> Path:
    """The checkout this module belongs to (the folder holding config.yaml and src/sloshrom)."""
    return Path(__file__).resolve().parents[3]


def load_schema(path=None) -> dict:
    """The JSON schema of the config (workflow/schemas/config.schema.yaml of this checkout, or ``path``)."""
    import yaml

    path = Path(path) if path is not None else repo_root() / "workflow" / "schemas" / "config.schema.yaml"
    # the checkout's own file, not user input: libyaml's reader where PyYAML has it (6 times yaml.safe_load's speed)
    return yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def _label(path) -> str:
    """How a message names a config file: relative to the working directory where it lies inside it."""
    rel = os.path.relpath(os.path.abspath(path))
    return rel if not rel.startswith(os.pardir) else os.path.abspath(path)


def clip(text: str, limit: int = MAX_SHOWN) -> str:
    """``text``, cut to ``limit`` characters with its length stated where it is longer."""
    return text if len(text) <= limit else f"{text[:limit]}… ({len(text)} characters)"


def _tag(tag: str) -> str:
    """A YAML tag as it is written (``!!python/object:os.system``, ``!foo``)."""
    return clip(tag.replace("tag:yaml.org,2002:", "!!"))


def _strict_loader():
    """A yaml SafeLoader for untrusted config text: a key written twice (YAML and Snakemake keep the last),
    a key that is no string, a tag beyond JSON's types and an integer of more than MAX_INT_DIGITS digits are
    refused; while composing, nesting deeper than MAX_DEPTH, a recursive alias and more than MAX_NODES
    nodes (aliases expanded: each counts the nodes it stands for) are refused before the next node is read."""
    import yaml

    class StrictLoader(yaml.SafeLoader):
        def __init__(self, stream, name: str):
            super().__init__(stream)
            self.name = name
            self.depth = 0
            self.aliases = 0
            self.nodes = 0
            self.weight: dict[int, int] = {}  # id(node) -> its nodes, aliases expanded (kept alive by the graph)

        def refuse(self, mark, text: str):
            raise ConfigError([f"{self.name}, line {mark.line + 1}: {text}"])

        def compose_node(self, parent, index):
            event = self.peek_event()
            if isinstance(event, yaml.AliasEvent):
                self.aliases += 1
                target = self.anchors.get(event.anchor)
                if target is not None and id(target) not in self.weight:
                    self.refuse(
                        event.start_mark,
                        f"alias *{clip(event.anchor)} refers to a mapping or list that holds it: a recursive "
                        "alias is refused (a config value is a tree)",
                    )
                node = super().compose_node(parent, index)
                self.count(self.weight[id(node)], event.start_mark)  # an alias stands for all its nodes
                return node
            self.depth += 1
            if self.depth > MAX_DEPTH:
                self.refuse(
                    event.start_mark,
                    f"mappings and lists nested more than {MAX_DEPTH} deep are refused (config.yaml nests 6 deep)",
                )
            self.count(1, event.start_mark)
            node = super().compose_node(parent, index)
            self.depth -= 1
            if isinstance(node, yaml.MappingNode):
                children = [n for pair in node.value for n in pair]
            elif isinstance(node, yaml.SequenceNode):
                children = node.value
            else:
                children = []
            self.weight[id(node)] = 1 + sum(self.weight[id(c)] for c in children)
            return node

        def count(self, nodes: int, mark):
            """Count ``nodes`` more nodes of the document, aliases expanded; refuse at the first beyond the bound
            (composing is slow, ~50 us a node: the bound is met early, not after a megabyte)."""
            self.nodes += nodes
            if self.nodes > MAX_NODES:
                how = f"its {self.aliases} aliases (*name) expanded" if self.aliases else "it has no aliases"
                self.refuse(
                    mark,
                    f"a config file holds at most {MAX_NODES} YAML nodes (keys, values, items), aliases expanded; "
                    f"this one holds {self.nodes} up to here ({how}; config.yaml holds 664)",
                )

    def construct_mapping(loader, node):
        seen = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = loader.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if not isinstance(key, str):
                loader.refuse(
                    key_node.start_mark,
                    f"key {_show(key)} is not a string: every config key is a name (write it in quotes to mean "
                    "the text)",
                )
            if key in seen:
                raise ConfigError(
                    [
                        f"{loader.name}, line {line}: duplicate key {clip(repr(key))} (first written at line "
                        f"{seen[key]}); YAML would silently keep only the last one - write each key once"
                    ]
                )
            seen[key] = line
        return loader.construct_mapping(node, deep=True)

    def construct_int(loader, node):
        digits = len(str(node.value).lstrip("+-").replace("_", ""))
        if digits > MAX_INT_DIGITS:
            loader.refuse(
                node.start_mark,
                f"an integer of {digits} digits is refused: at most {MAX_INT_DIGITS} digits (every size of the "
                "schema has a maximum far below; Python cannot even print an integer of more than 4300 digits)",
            )
        return yaml.SafeLoader.construct_yaml_int(loader, node)

    def refuse_tag(loader, node):
        what = "a date (quote it to mean the text)" if node.tag.endswith(":timestamp") else f"tag {_tag(node.tag)}"
        loader.refuse(
            node.start_mark,
            f"{what} is not allowed: a config value is a mapping, list, string, number, true/false or null "
            "(no YAML tag beyond these; an unknown tag is never constructed)",
        )

    StrictLoader.add_constructor("tag:yaml.org,2002:map", construct_mapping)
    StrictLoader.add_constructor("tag:yaml.org,2002:int", construct_int)
    for tag in list(StrictLoader.yaml_constructors):
        if tag not in _PLAIN_TAGS:
            StrictLoader.add_constructor(tag, refuse_tag)
    StrictLoader.add_constructor(None, refuse_tag)  # every tag without a constructor
    return StrictLoader


def _yaml_error(exc, text: str, name: str) -> str:
    """One line for a YAML error: the source, the line and column, what is wrong (yaml's problem_mark)."""
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    if mark is not None:
        where = f"line {mark.line + 1}, column {mark.column + 1}"
    elif getattr(exc, "position", None) is not None:  # a character the YAML reader refuses (ReaderError)
        where = f"line {text.count(chr(10), 0, exc.position) + 1}"
    else:
        where = "line ?"
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    if getattr(exc, "reason", None) and isinstance(getattr(exc, "character", None), int):  # ReaderError
        problem = f"character #x{exc.character:04x}: {exc.reason}"
    context = getattr(exc, "context", None)
    problem = f"{problem} ({context})" if context and getattr(exc, "problem", None) else problem
    return f"{name}, {where}: not valid YAML: {clip(' '.join(str(problem).split()), 200)}"


def _parse_value(text: str, name: str):
    """The value of config text ``text`` (YAML or JSON), read strictly and within the bounds (module docstring)."""
    import yaml

    size = len(text.encode("utf-8", "surrogatepass"))
    if size > MAX_FILE_BYTES:
        raise ConfigError(
            [
                f"{name} holds {size} bytes: a config file holds at most {MAX_FILE_BYTES} bytes (config.yaml: "
                "about 22 kB); refused before it is read as YAML"
            ]
        )
    loader = None
    try:
        loader = _strict_loader()(text, name)  # the reader checks every character here
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        raise ConfigError([_yaml_error(exc, text, name)]) from None
    except RecursionError:  # not reached within MAX_DEPTH; a last guard against a traceback
        raise ConfigError([f"{name}: nested too deep to be read (at most {MAX_DEPTH} levels)"]) from None
    finally:
        if loader is not None:
            loader.dispose()


#: (text, name) -> mapping of the last few texts :func:`parse_config` read (a Snakemake start reads config.yaml and
#: each overlay twice, for the config and for the manifest's record: ~0.06 s each); at most PARSED_KEPT of them,
#: each at most MAX_FILE_BYTES long, so the cache stays small whatever the input
_PARSED: dict = {}
PARSED_KEPT = 8


def parse_config(text: str, name: str) -> dict:
    """The mapping of config text ``text`` (YAML or JSON), read strictly: a duplicate key at any level, a
    YAML syntax error, a tag beyond JSON's types, a bound exceeded (size, nodes with aliases expanded,
    depth, digits: module docstring), an empty text or a top level that is no mapping is a
    :class:`ConfigError` of one line naming the source (``name``, e.g. ``config file over.yaml``), the line
    and the rule. A text read before is not parsed again: the caller gets its own copy of the mapping."""
    key = (text, name)
    if key not in _PARSED:
        _PARSED[key] = _parse_mapping(text, name)
        while len(_PARSED) > PARSED_KEPT:
            del _PARSED[next(iter(_PARSED))]  # the oldest (dicts keep insertion order)
    return copy.deepcopy(_PARSED[key])


def _parse_mapping(text: str, name: str) -> dict:
    """:func:`parse_config` without the cache."""
    data = _parse_value(text, name)
    if data is None:
        raise ConfigError(
            [
                f"{name} sets nothing (it is empty or holds only comments): a config file holds a mapping of "
                "sections, as Snakemake requires; write {} for an overlay that sets nothing"
            ]
        )
    if not isinstance(data, Mapping):
        raise ConfigError([f"{name} must hold a mapping of sections, not {type(data).__name__}"])
    return dict(data)


def load_config_file(path) -> dict:
    """The mapping of config file ``path``, read strictly (:func:`parse_config`); a file larger than
    :data:`MAX_FILE_BYTES` is refused before it is read, one that is not UTF-8 text naming the byte."""
    label = _label(path)
    name = f"config file {label}"
    try:
        size = os.stat(path).st_size
        if size > MAX_FILE_BYTES:
            raise ConfigError(
                [
                    f"{name} holds {size} bytes: a config file holds at most {MAX_FILE_BYTES} bytes (config.yaml: "
                    "about 22 kB); refused before it is read"
                ]
            )
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)  # bounded: a pipe or a growing file is no larger than stated
    except OSError as exc:
        raise ConfigError([f"{name} cannot be read: {exc.strerror or exc}"]) from None
    if len(data) > MAX_FILE_BYTES:
        raise ConfigError([f"{name} holds more than {MAX_FILE_BYTES} bytes: a config file holds at most that"])
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise ConfigError(
            [f"{name}, line {line}: byte {exc.start} ({data[exc.start]:#04x}) is not UTF-8 text: a config file is YAML"]
        ) from None
    return parse_config(text, name)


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


def _snakemake_value(text: str):
    """A ``--config`` value as Snakemake 8/9 reads it (``snakemake.cli.parse_config``): int, float, True/False,
    else YAML with every scalar a string (yaml's BaseLoader), else the text."""
    import yaml

    if text == "":
        return None
    for parse in (int, float):
        try:
            return parse(text)
        except ValueError:
            pass
    if text in ("True", "False"):
        return text == "True"
    try:
        value = yaml.load(text, Loader=yaml.BaseLoader)
    except yaml.YAMLError:
        return text
    return text if value is None else value


def _update(dst: dict, src: Mapping) -> None:
    """Merge ``src`` into ``dst`` in place as Snakemake merges config layers (snakemake.utils.update_config)."""
    for key, value in src.items():
        if isinstance(value, Mapping):
            if not isinstance(dst.get(key), dict):
                dst[key] = {}
            _update(dst[key], value)
        else:
            dst[key] = copy.deepcopy(value)


def retype_cli_config(workflow, config: dict) -> dict:
    """The ``--config key=value`` values of the run ``workflow`` (Snakemake 8/9, ``config_settings``) as the
    workflow takes them: a value written as a YAML/JSON mapping or list, which Snakemake reads with every
    scalar a string (``figure_output={"dpi": 300}`` gives ``"300"``), read again with the strict reader of
    config files (:func:`parse_config`: bounds, no tags, no duplicate key), typed (300); any other value as
    Snakemake read it. Where a value changed, it is merged, as Snakemake merges ``--config`` last, into
    ``config`` (the workflow's merged config) and into the run's ``--config`` values, which
    :func:`config_layers` and the manifest read. Returns the ``--config`` values taken; a bad value is a
    :class:`ConfigError` naming the key."""
    settings = workflow.config_settings
    args = getattr(settings, "config_args", None) or []
    snakemake = copy.deepcopy(dict(getattr(settings, "config", None) or {}))
    typed: dict = {}
    for arg in args:
        key, sep, text = str(arg).partition("=")
        if not sep:
            continue
        value = _snakemake_value(text)
        if isinstance(value, (Mapping, list)):  # Snakemake's strings: read again, typed
            value = _parse_value(text, f"--config {clip(key)}=…")
        _update(typed, {key: value})
    merged = copy.deepcopy(snakemake)
    _update(merged, typed)
    if not args or _canonical(merged) == _canonical(snakemake):
        return snakemake
    _update(config, typed)
    if isinstance(settings.config, dict):
        _update(settings.config, typed)
    else:  # an immutable mapping (the API's default): replaced by the typed values
        settings.config = merged
    return merged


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
    """A config value in a message: JSON, except non-finite floats (nan, inf, -inf) and mappings; cut to
    :data:`MAX_SHOWN` characters (a value of megabytes is not echoed whole)."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    if isinstance(value, Mapping):
        return "{...}"
    try:
        return clip(json.dumps(value))
    except (TypeError, ValueError):
        return clip(repr(value))


def _dotted(path: Iterable) -> str:
    """A key path in a message, ``a.b.c``, each key cut to :data:`MAX_SHOWN` characters; a key that is not a
    plain word (a space, a newline, a dot, ...) in JSON quotes, so that a message stays one readable line."""
    return ".".join(clip(k if re.fullmatch(r"[\w-]*", k) else json.dumps(k)) for k in map(str, path))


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
        f"config key {_dotted(path)} = {_show(value)} is invalid: not a finite number (NaN and "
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
                        f"{_dotted(lpath)} = {_show(a)} must {text} {_dotted(rpath)} = {_show(b)}{reason}"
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


def _message(err) -> str:
    """jsonschema's message of ``err``, the value it quotes (``repr``) and the whole message cut short: a value
    of megabytes, or a mapping of thousands of unexpected keys, is not echoed whole."""
    message = err.message
    quoted = repr(err.instance)
    if len(quoted) > MAX_SHOWN and quoted in message:
        message = message.replace(quoted, clip(quoted))
    return clip(message, 4 * MAX_SHOWN)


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
        where = _dotted(path) or "(top level)"
        message = _message(err)
        schema_path = "/".join(map(str, err.absolute_schema_path))
        section = path[0] if path else None
        related = getattr(err, "related", None)
        if related:
            (lpath, a), (rpath, b), text, reason = related
            keys = [_dotted((*path, *lpath)), _dotted((*path, *rpath))]
            own = [source_of(sources, (*path, *p)) for p in (lpath, rpath)]
            files = own[0] if own[0] == own[1] else [f"{k} in {', '.join(f) or '?'}" for k, f in zip(keys, own)]
            short = [_indexed(p, path[-1] if path else "") for p in (lpath, rpath)]
            head = (
                f"config keys {keys[0]} = {_show(a)} and {keys[1]} = {_show(b)} are invalid: "
                f"{short[0]} {text} {short[1]}{reason}"
            )
        elif err.validator == "required":
            name = next((r for r in err.validator_value if r not in err.instance and repr(r) in err.message), message)
            key = (*path, str(name))
            section = key[0]
            files = source_of(sources, path) if path else []
            head = (
                f"config key {_dotted(key)} is missing: {message}"
                if path
                else f"config section {name} is missing: {message} (every section of the schema is needed)"
            )
        elif "propertyNames" in err.absolute_schema_path:
            name = err.instance
            pattern = err.schema.get("pattern", "")
            files = source_of(sources, (*path, str(name)))
            head = (
                f"config key {where} holds the name {_show(name)}, which is not allowed: the names in "
                f"{where} become parts of output paths and of wildcards, so each must match {pattern} "
                f"(a letter, then letters, digits or _, at most {err.schema.get('maxLength', '-')} "
                f"characters): {message}"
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
                for k in unexpected[:5]  # a few hints, for names of a plausible length
                if len(str(k)) <= MAX_SHOWN and (m := difflib.get_close_matches(str(k), allowed, n=1))
            ]
            head = (
                f"config key {where} = {{...}} is invalid: {message}"
                + (f"; allowed here: {', '.join(allowed)}" if allowed else "")
                + (f" ({'; '.join(hints)})" if hints else "")
            )
        else:
            files = source_of(sources, path)
            head = f"config key {where} = {_show(err.instance)} is invalid: {message}"
            if err.validator == "type" and isinstance(err.instance, float) and "integer" in str(err.validator_value):
                head += f" (an integer is written without a decimal point: {int(err.instance)}, not {err.instance})"
            elif err.validator in ("maximum", "exclusiveMaximum", "maxItems", "maxProperties", "maxLength"):
                why = err.schema.get("description")
                head += f" (the schema's bound: {clip(why, 300)})" if why else ""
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
        if not isinstance(name, str) or name not in sets:
            errors.append(
                f"config key {_dotted(path)}.{REFERENCE} = {_show(name)} names no parameter set; the "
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
