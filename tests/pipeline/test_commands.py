"""sloshrom.pipeline.commands: which Python the rules' commands call."""
from __future__ import annotations

import shlex
import sys
from types import SimpleNamespace

from snakemake.settings.types import DeploymentMethod

from sloshrom.pipeline import commands


def _workflow(*methods):
    return SimpleNamespace(deployment_settings=SimpleNamespace(deployment_method=set(methods)))


def test_conda_deployment_is_detected():
    assert commands.conda_deployment(_workflow(DeploymentMethod.CONDA))
    assert commands.conda_deployment(_workflow(DeploymentMethod.CONDA, DeploymentMethod.APPTAINER))
    assert not commands.conda_deployment(_workflow())
    assert not commands.conda_deployment(_workflow(DeploymentMethod.APPTAINER))
    assert not commands.conda_deployment(SimpleNamespace())


def test_python_is_the_environments_under_conda_else_the_absolute_interpreter():
    assert commands.python_command(True) == "python"
    assert commands.python_command(False) == shlex.quote(sys.executable)
    assert commands.python_command(False, "/opt/my env/bin/python") == "'/opt/my env/bin/python'"


def test_every_command_runs_the_chosen_python_on_this_checkouts_library():
    root = "/repo x"
    for py in ("python", "/v/bin/python3"):
        cmds = [commands.papermill_command(py, root), commands.job_command(py, root, "regime_map_tile"),
                commands.module_command(py, root, "sloshrom.derivation.errata", "--output {output:q}")]
        for c in cmds:
            assert f" {py} -m " in c and "PYTHONPATH='/repo x/src'" in c, c
        assert commands.nbconvert_command(py).startswith(f"{py} -m nbconvert ")
    assert "-m sloshrom.pipeline.jobs regime_map_tile --params {params.parameters:q}" in commands.job_command(
        "python", root, "regime_map_tile")
