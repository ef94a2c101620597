"""The pinned environment: requirements.lock satisfies pyproject.toml, and it is what is installed."""

import re
import tomllib
from importlib import metadata
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).parents[2]


def _lock():
    pins = {}
    for line in (ROOT / "requirements.lock").read_text().splitlines():
        m = re.match(r"^([A-Za-z0-9_.\-]+)==([^\s\\]+)", line)
        if m:
            pins[canonicalize_name(m.group(1))] = m.group(2)
    return pins


def _project_requirements():
    proj = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = [Requirement(r) for r in proj["dependencies"]]
    for extra, items in proj["optional-dependencies"].items():
        if extra == "validation":  # bifpy: the optional AUTO-07p cross-check, installed by .ci/run outside the lock
            continue
        reqs += [Requirement(r) for r in items if not r.startswith("sloshrom[")]
    return reqs


def test_lock_pins_every_requirement_within_its_specifier():
    pins = _lock()
    for r in _project_requirements():
        name = canonicalize_name(r.name)
        assert name in pins, f"{r.name} is in pyproject.toml but not pinned in requirements.lock (refresh the lock)"
        assert r.specifier.contains(pins[name], prereleases=True), f"{r.name}=={pins[name]} violates {r.specifier}"


def test_every_pin_has_hashes():
    text = (ROOT / "requirements.lock").read_text()
    blocks = re.split(r"\n(?=[A-Za-z0-9_.\-]+==)", text)
    for b in blocks[1:]:
        assert "--hash=sha256:" in b, b.splitlines()[0]


def test_running_environment_is_the_locked_one():
    """CI installs requirements.lock; a different installed version means the README install was not used."""
    pins = _lock()
    wrong = []
    for name, version in pins.items():
        try:
            got = metadata.version(name)
        except metadata.PackageNotFoundError:
            wrong.append(f"{name}: not installed (lock {version})")
            continue
        if got != version:
            wrong.append(f"{name}: installed {got}, lock {version}")
    assert not wrong, "install with `pip install -r requirements.lock`: " + "; ".join(wrong)


def test_conda_env_file_installs_the_lock():
    env = (ROOT / "workflow" / "envs" / "sloshrom.yaml").read_text()
    assert "-r ../../requirements.lock" in env


@pytest.mark.parametrize("path", ["README.md", ".ci/run"])
def test_install_commands_use_the_lock(path):
    assert "pip install -r requirements.lock && pip install --no-deps -e ." in (ROOT / path).read_text()
