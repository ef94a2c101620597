"""The shell commands of the workflow's rules, built in one place.

Which Python runs a command: under conda deployment (``snakemake --sdm conda``) the rule's environment
is activated (its ``bin/`` leads PATH), so the command calls ``python`` from PATH, the environment's own;
otherwise the absolute path of the Python that runs Snakemake (the project's venv, README quick start),
so that no other ``python`` on PATH can stand in for it. Every command puts this checkout's ``src/`` first
on PYTHONPATH: the rules declare this checkout's library files as inputs, so it is this library that
must run, not whichever ``sloshrom`` is installed.

The strings are Snakemake shell templates (``{input.notebook:q}`` ...), filled in by Snakemake.
"""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

__all__ = ["python_command", "conda_deployment", "library_env", "notebook_env", "papermill_command",
           "nbconvert_command", "module_command", "job_command"]


def conda_deployment(workflow) -> bool:
    """Whether Snakemake deploys the rules' conda environments (``--sdm conda``, ``--use-conda``)."""
    methods = getattr(getattr(workflow, "deployment_settings", None), "deployment_method", ()) or ()
    return any(getattr(m, "name", str(m)).lower() == "conda" for m in methods)


def python_command(conda: bool, executable: str | None = None) -> str:
    """The interpreter of a command: ``python`` (the activated environment's) under conda deployment,
    else the quoted absolute path of ``executable`` (default: the Python running this, i.e. Snakemake)."""
    return "python" if conda else shlex.quote(executable or sys.executable)


def library_env(root) -> str:
    """Environment assignments putting this checkout's library first: ``PYTHONPATH=<root>/src``."""
    return f"PYTHONPATH={shlex.quote(str(Path(root) / 'src'))}"


def notebook_env(root) -> str:
    """Environment of notebook executions: this checkout's library, the environment's kernelspec before a
    user-level one (JUPYTER_PREFER_ENV_PATH), a fixed hash seed (set/dict order cannot change a figure)."""
    return f"{library_env(root)} JUPYTER_PREFER_ENV_PATH=1 PYTHONHASHSEED=0"


def papermill_command(python: str, root) -> str:
    """Execute ``{input.notebook}`` into ``{output.notebook}`` with papermill, parameters
    ``{params.parameters}`` (one JSON = YAML document, -y), stderr and the cell outputs (--log-output) to
    ``{log}``, where a PapermillExecutionError names the notebook and the failing cell."""
    return (f"{notebook_env(root)} {python} -m papermill --no-progress-bar --log-output "
            "-k python3 {input.notebook:q} {output.notebook:q} -y {params.parameters:q} > {log:q} 2>&1")


def nbconvert_command(python: str) -> str:
    """Render the executed notebook ``{input}`` to ``{output}`` (HTML; ``{params.outdir}``, ``{params.name}``)."""
    return (f"{python} -m nbconvert --to html --log-level WARN --output-dir {{params.outdir:q}} "
            "--output {params.name:q} {input:q} > {log:q} 2>&1")


def module_command(python: str, root, module: str, args: str) -> str:
    """Run ``python -m module args`` with the notebooks' environment, stdout and stderr to ``{log}``."""
    return f"{notebook_env(root)} {python} -m {module} {args} > {{log:q}} 2>&1"


def job_command(python: str, root, job: str) -> str:
    """Run job ``job`` of :data:`sloshrom.pipeline.jobs.JOBS`: parameters ``{params.parameters}``, inputs
    ``{input.data}``, outputs ``{output}``, ``{threads}`` numba threads, progress to ``{log}``."""
    return (f"NUMBA_NUM_THREADS={{threads}} {library_env(root)} {python} -m sloshrom.pipeline.jobs {job} "
            "--params {params.parameters:q} --inputs {input.data:q} --outputs {output:q} 2> {log:q}")
