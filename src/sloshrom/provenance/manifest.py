"""Provenance manifest of the built outputs: what made each file, from which inputs, with which software.

The manifest (``paper_figures/MANIFEST.json``, written by the last rule of the
workflow) records for every output its sha256, the notebook and the config
section(s) that made it, a hash of those sections' values, the ``sloshrom``
version and git commit (marked dirty where the working tree differs from it),
the Python and package versions and the platform. The figures themselves carry
no stamp (they stay byte-identical on rebuild); the stamp lives here only.

:mod:`sloshrom.provenance.verify` rebuilds and compares against it.
"""

from __future__ import annotations

import hashlib
import json
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path

from .._version import __version__

__all__ = ["sha256_file", "section_hash", "git_state", "environment", "build_manifest", "write_manifest",
           "load_manifest", "MANIFEST_FORMAT"]

#: bumped when the manifest's layout changes
MANIFEST_FORMAT = 1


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
        commit = subprocess.run(["git", "-C", str(repo), "rev-parse", "HEAD"], capture_output=True, text=True,
                                check=True).stdout.strip()
        status = subprocess.run(["git", "-C", str(repo), "status", "--porcelain", "--untracked-files=no"],
                                capture_output=True, text=True, check=True).stdout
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


def write_manifest(manifest: dict, path) -> None:
    """Write the manifest as sorted, indented JSON."""
    Path(path).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")


def load_manifest(path) -> dict:
    m = json.loads(Path(path).read_text())
    if m.get("format") != MANIFEST_FORMAT:
        raise ValueError(f"manifest format = {m.get('format')!r} is not supported: need {MANIFEST_FORMAT} ({path})")
    return m
