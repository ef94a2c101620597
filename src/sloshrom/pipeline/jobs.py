"""The workflow's computing jobs: a registry of library functions and the runner that does their file I/O.

    python -m sloshrom.pipeline.jobs <job> --params JSON [--inputs FILE ...] --outputs FILE ...

Each job is one library function ``f(prm, inputs) -> results``: ``prm`` is the JSON document of the config
values the job reads (written by its rule, so that a changed value reruns exactly the jobs that read it),
``inputs`` the list of input files, and ``results`` one object per output file, in order: a
:class:`pandas.DataFrame` (written as CSV), a dict (JSON) or a str (text). The rule of a job takes as
inputs the library files of the job's module, transitively (:func:`job_sources`), so that a library change
reruns exactly the jobs that use it. All mathematics lives in the job functions' modules; this module only
reads, writes and reports.

Outputs are written to a temporary file beside the target and renamed into place, so that a failed or
interrupted job leaves no partial output.
"""

from __future__ import annotations

import argparse
import importlib
import json
import logging
import os
import sys
import tempfile
import time
from pathlib import Path

from .dependencies import module_sources

__all__ = ["JOBS", "job_function", "job_sources", "write_result", "run", "main"]

log = logging.getLogger("sloshrom.jobs")

#: job name -> "module:function" of the library function that computes it
JOBS: dict[str, str] = {
    # regime maps (workflow/rules/regimes.smk)
    "regime_map_tile": "sloshrom.studies.regime_maps:tile_job",
    "regime_map_merge": "sloshrom.studies.regime_maps:merge_job",
    "regime_map_boundaries": "sloshrom.studies.regime_maps:boundaries_job",
    "regime_map_full_model": "sloshrom.studies.regime_maps:full_model_job",
    # thresholds, figure cases, basins, averaged vs full, convergence
    "regime_thresholds": "sloshrom.studies.thresholds:thresholds_job",
    "regime_figure_cases": "sloshrom.studies.regime_maps:figure_cases_job",
    "regime_basins": "sloshrom.studies.basins:basins_job",
    "regime_averaged_vs_full": "sloshrom.studies.averaged_vs_full:averaged_vs_full_job",
    "regime_convergence": "sloshrom.studies.convergence:convergence_job",
    # claim ledger (workflow/rules/claims.smk)
    "claim_fig8_branches": "sloshrom.studies.claim_inputs:fig8_branches",
    "claim_case_sensitivity": "sloshrom.studies.claim_inputs:case_sensitivity",
    "claim_bifurcation_structure": "sloshrom.studies.claim_inputs:bifurcation_structure",
    "claims": "sloshrom.studies.claims.render:ledger",
    # validation (workflow/rules/validation.smk)
    "validation_auto07p": "sloshrom.validation.auto07p_table:auto07p_job",
}


def job_function(name: str):
    """The library function of job ``name``."""
    if name not in JOBS:
        raise KeyError(f"unknown job {name!r}; the jobs are {', '.join(sorted(JOBS))} (sloshrom.pipeline.jobs.JOBS)")
    module, _, func = JOBS[name].partition(":")
    return getattr(importlib.import_module(module), func)


def job_sources(root, name: str) -> list[str]:
    """The library files (relative to ``root``) job ``name`` depends on: its module and what it imports,
    transitively, plus this runner."""
    module = JOBS[name].partition(":")[0]
    return sorted(set(module_sources(root, [module, __name__])))


def _jsonable(x):
    import numpy as np

    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, np.bool_):
        return bool(x)
    raise TypeError(f"cannot write {type(x).__name__} to JSON")


def write_result(obj, path) -> None:
    """Write one job result atomically: DataFrame → CSV, dict/list → JSON, str → text."""
    import pandas as pd

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(obj, pd.DataFrame):
        text = obj.to_csv(index=False, lineterminator="\n", float_format=None)
    elif isinstance(obj, (dict, list)):
        text = json.dumps(obj, indent=1, sort_keys=True, default=_jsonable) + "\n"
    elif isinstance(obj, str):
        text = obj
    else:
        raise TypeError(f"job result for {path} is a {type(obj).__name__}; need a DataFrame, dict or str")
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def run(name: str, prm: dict, inputs: list[str], outputs: list[str]) -> None:
    """Run job ``name`` and write its results to ``outputs``."""
    results = job_function(name)(prm, list(inputs))
    results = results if isinstance(results, (list, tuple)) else [results]
    if len(results) != len(outputs):
        raise ValueError(f"job {name} returned {len(results)} results for {len(outputs)} outputs {outputs}")
    for obj, path in zip(results, outputs):
        write_result(obj, path)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(prog="python -m sloshrom.pipeline.jobs", description=__doc__.splitlines()[0])
    ap.add_argument("job", choices=sorted(JOBS))
    ap.add_argument("--params", required=True, help="the job's config values, one JSON document")
    ap.add_argument("--inputs", nargs="*", default=[])
    ap.add_argument("--outputs", nargs="+", required=True)
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr, format="%(asctime)s %(name)s %(message)s")
    t0 = time.perf_counter()
    run(a.job, json.loads(a.params), a.inputs, a.outputs)
    log.info("%s done in %.1f s", a.job, time.perf_counter() - t0)


if __name__ == "__main__":
    main()
