"""Provenance manifest of the built outputs: what made each file, from which inputs, with which software.

The manifest (``paper_figures/MANIFEST.json``, written by the last rule of the
workflow) records for every output its sha256, the notebook and the config
section(s) that made it, a hash of those sections' values, the ``sloshrom``
version and git commit (marked dirty where the working tree differs from it),
the Python and package versions and the platform, and the config as Snakemake
merged it (:func:`config_record`: every config file in merge order, with its hash,
the sections it sets, and the content of those given on the command line). The
figures themselves carry no stamp (they stay byte-identical on rebuild); the stamp
lives here only.

:mod:`sloshrom.provenance.verify` rebuilds and compares against it.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import yaml

from .._version import __version__
from ..pipeline.config import parse_config

__all__ = [
    "sha256_file",
    "section_hash",
    "git_state",
    "environment",
    "build_manifest",
    "write_manifest",
    "load_manifest",
    "config_record",
    "workflow_config_record",
    "MANIFEST_FORMAT",
    "ManifestError",
]

#: bumped when the manifest's layout changes (2: ``config_files`` records the merge, see config_record)
MANIFEST_FORMAT = 2


class ManifestError(ValueError):
    """A manifest that cannot be read: missing, not JSON, or of another format (the message says which)."""


def sha256_file(path) -> str:
    """Hex sha256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def section_hash(values) -> str:
    """sha256 of a config section's values in canonical JSON (sorted keys, no whitespace).

    Two configs hash equal iff the section's values are equal (YAML comments and
    key order do not count).
    """
    blob = json.dumps(values, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False)
    return hashlib.sha256(blob.encode()).hexdigest()


def git_state(repo) -> dict:
    """The git commit of ``repo`` and whether tracked files differ from it (``dirty``).

    Outside a git checkout (e.g. an exported tarball) both are ``None``.
    """
    try:
        commit = subprocess.run(
            ["git", "-C", str(repo), "rev-parse", "HEAD"], capture_output=True, text=True, check=True
        ).stdout.strip()
        status = subprocess.run(
            ["git", "-C", str(repo), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        return {"commit": None, "dirty": None}
    return {"commit": commit, "dirty": bool(status.strip())}


def environment() -> dict:
    """Python version, platform and the version of every installed distribution."""
    pkgs = {}
    for d in metadata.distributions():
        name = d.metadata["Name"]
        if name:
            pkgs[name.lower()] = d.version
    return {
        "python": sys.version.split()[0],
        "implementation": platform.python_implementation(),
        "platform": platform.platform(),
        "machine": platform.machine(),
        "packages": dict(sorted(pkgs.items())),
    }


def build_manifest(entries, config: dict, repo) -> dict:
    """The manifest of ``entries`` (dicts with ``path``, ``notebook``, ``sections``), paths relative to ``repo``.

    ``sections`` lists the top-level config sections the output was made from;
    each is recorded with the hash of its values in ``config``.
    """
    repo = Path(repo)
    files = {}
    for e in entries:
        rel = str(Path(e["path"]))
        missing = [s for s in e["sections"] if s not in config]
        if missing:
            raise KeyError(f"config section(s) {missing} of {rel} are not in the config")
        files[rel] = {
            "sha256": sha256_file(repo / rel),
            "bytes": (repo / rel).stat().st_size,
            "notebook": e["notebook"],
            "config_sections": {s: section_hash(config[s]) for s in e["sections"]},
        }
    return {
        "format": MANIFEST_FORMAT,
        "software": {"name": "sloshrom", "version": __version__, **git_state(repo)},
        "environment": environment(),
        "files": dict(sorted(files.items())),
    }


def _record_path(path, root) -> str:
    """``path`` relative to the checkout ``root`` when it lies inside it, else absolute (an overlay elsewhere)."""
    full = os.path.abspath(os.path.join(root, path))
    rel = os.path.relpath(full, os.path.abspath(root))
    return full if rel == os.pardir or rel.startswith(os.pardir + os.sep) else rel


def config_record(directive_files, cli_files, overrides, replace: bool, root) -> list[dict]:
    """The config of a build as Snakemake merged it: one entry per source, in merge order.

    Snakemake loads the Snakefile's ``configfile:`` (``directive_files``), then merges into it,
    recursively, each ``--configfile`` (``cli_files``) in order and last the ``--config`` values
    (``overrides``); ``--replace-workflow-config`` (``replace``) discards the Snakefile's first.
    An overlay therefore *adds* to ``config.yaml``, it does not replace it.

    Each entry: ``path`` (relative to ``root`` when inside the checkout, else absolute; ``None`` for
    ``--config``), ``role`` (``"configfile"``, ``"--configfile"`` or ``"--config"``), ``sha256`` of its
    bytes, ``sections`` (the top-level sections it sets) and ``replaced`` (a discarded ``configfile``).
    Command-line sources also record their ``content`` (text), so that
    :mod:`sloshrom.provenance.verify` can repeat the same merge where the file is gone or untracked.
    """
    record = []

    def entry(path, role, data: bytes, **extra):
        # the one strict reader of config text (the workflow has read these files with it already)
        values = parse_config(data.decode(), f"config file {path or '--config'}")
        return {
            "path": path,
            "role": role,
            "sha256": hashlib.sha256(data).hexdigest(),
            "sections": sorted(values) if isinstance(values, dict) else [],
            **extra,
        }

    for f in directive_files:
        data = Path(root, f).read_bytes()
        record.append(entry(_record_path(f, root), "configfile", data, replaced=bool(replace)))
    for f in cli_files:
        data = Path(root, f).read_bytes()
        record.append(entry(_record_path(f, root), "--configfile", data, replaced=False, content=data.decode()))
    if overrides:
        data = yaml.safe_dump(dict(overrides), sort_keys=True).encode()
        record.append(entry(None, "--config", data, replaced=False, content=data.decode()))
    return record


def workflow_config_record(workflow, root) -> list[dict]:
    """:func:`config_record` of the Snakemake run ``workflow`` (the Snakefile's ``workflow`` object).

    Snakemake documents only the merged ``config``, not which files made it; the run's sources are read
    from the attributes Snakemake (8, 9) keeps them in: ``workflow.configfiles`` (the ``--configfile`` files
    first, then the Snakefile's ``configfile:``), ``workflow.overwrite_configfiles`` (the ``--configfile``
    files), ``workflow.config_settings`` (``--config`` values, ``--replace-workflow-config``). Paths are
    relative to the working directory (the checkout ``root``) as Snakemake reads them."""
    cli_files = [str(f) for f in workflow.overwrite_configfiles]
    settings = workflow.config_settings
    return config_record(
        directive_files=[str(f) for f in workflow.configfiles[len(cli_files) :]],
        cli_files=cli_files,
        overrides=dict(settings.config),
        replace=getattr(settings, "replace_workflow_config", False),
        root=root,
    )


def write_manifest(manifest: dict, path) -> None:
    """Write the manifest as sorted, indented JSON."""
    Path(path).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")


def load_manifest(path) -> dict:
    """Read a manifest; :class:`ManifestError` naming the file and the remedy if it is missing, not
    JSON (a write cut short) or of another format."""
    remedy = "rebuild it: snakemake -c2 paper_figures/MANIFEST.json (add the --configfile overlays of the build)"
    try:
        m = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ManifestError(f"no manifest at {path}: {remedy}") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ManifestError(f"{path} is not a readable manifest ({exc}): {remedy}") from None
    if not isinstance(m, dict) or m.get("format") != MANIFEST_FORMAT:
        fmt = m.get("format") if isinstance(m, dict) else None
        raise ManifestError(f"manifest format = {fmt!r} of {path} is not supported: need {MANIFEST_FORMAT}; {remedy}")
    return m
