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
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from ..model.params import ParameterError
from ..studies.regime_cases import BASIN_SECTIONS, FIGURE_CASE_SECTIONS
from .dependencies import module_sources

__all__ = [
    "JOBS",
    "Job",
    "Read",
    "Wildcard",
    "ParameterSets",
    "DataNames",
    "REGIME_COMMON_KEYS",
    "job_parameters",
    "job_function",
    "job_sources",
    "write_result",
    "run",
    "main",
]

log = logging.getLogger("sloshrom.jobs")

#: the keys of config section ``regimes`` that every simulation job reads
#: (sloshrom.studies.regime_maps.map_spec_from_config)
REGIME_COMMON_KEYS = ("steps_per_period", "horizon", "thresholds", "initial_states", "state_tol", "attraction_balls")


@dataclass(frozen=True)
class Read:
    """``prm[key]``: the value at ``path`` of the resolved config (a part ``{w}`` is the rule's wildcard ``w``),
    only its ``keys`` where given (in that order), without its keys ``drop``."""

    key: str
    path: tuple[str, ...]
    keys: tuple[str, ...] | None = None
    drop: tuple[str, ...] = ()


@dataclass(frozen=True)
class Wildcard:
    """``prm[key]``: the rule's wildcard ``name``, converted by ``type``."""

    key: str
    name: str
    type: type = str


@dataclass(frozen=True)
class ParameterSets:
    """``prm[key]``: the parameter sets that config ``sections`` name (``parameter_set``), each as
    ``{"name": ..., **values}``, in the order of ``sections``."""

    key: str
    sections: tuple[str, ...]


@dataclass(frozen=True)
class DataNames:
    """``prm[key]``: the names of the rule's data inputs, in their order (the job finds each file by name)."""

    key: str


def _regimes(*keys: str) -> Read:
    """The keys of ``regimes`` a simulation job reads: the common ones and ``keys``."""
    return Read("regimes", ("regimes",), (*REGIME_COMMON_KEYS, *keys))


#: the map of a job on one regime map (wildcard ``map``): its name and its section of ``regimes: maps:``, without the
#: refinement of the drawn map (read by regime_map_refine alone: a change of it reruns that job only)
_MAP = (Wildcard("name", "map"), Read("map", ("regimes", "maps", "{map}"), drop=("refine_levels",)))

#: the sweep's plane without estimate_cores (sloshrom.studies.regime_sweep.sweep_spec_from_config; eps, k filled in),
#: and its grid at the rule's wildcard ``size`` (``sweep: sizes: <size>``): a changed grid reruns its own stage only
_SWEEP = (
    Read("sweep", ("sweep",), ("eps", "k", "lam", "A", "sigma_min", "sigma_max", "beta_min", "beta_max")),
    Read("size", ("sweep", "sizes", "{size}")),
)

#: the model parameters of the figures whose parameter sets the claims name
_FIG08 = Read("fig08", ("fig08",), ("eps", "sigma", "beta", "k", "lams", "A_max"))


@dataclass(frozen=True)
class Job:
    """A job: its library function (``"module:function"``) and what it reads of the config (``reads``), from
    which its rule's JSON parameter (:func:`job_parameters`) and the manifest's config sections
    (:meth:`sections`) are made."""

    function: str
    reads: tuple = ()

    def sections(self) -> list[str]:
        """The top-level config sections the job reads, in order of first mention."""
        out = []
        for r in self.reads:
            if isinstance(r, Read):
                out.append(r.path[0])
            elif isinstance(r, ParameterSets):
                out += [*r.sections, "parameter_sets"]
        return list(dict.fromkeys(out))


#: job name -> its function and what it reads of the config
JOBS: dict[str, Job] = {
    # regime maps (workflow/rules/jobs.smk, all job rules)
    "regime_map_tile": Job(
        "sloshrom.studies.regime_maps:tile_job",
        (_regimes(), *_MAP, Wildcard("tile", "tile", int), Read("n_tiles", ("regimes", "tiles"))),
    ),
    "regime_map_merge": Job("sloshrom.studies.regime_maps:merge_job", (_regimes(), *_MAP)),
    "regime_map_refine": Job(
        "sloshrom.studies.refined_maps:refine_job",
        (_regimes(), Wildcard("name", "map"), Read("map", ("regimes", "maps", "{map}"))),
    ),
    "regime_map_boundaries": Job("sloshrom.studies.regime_maps:boundaries_job", (_regimes("boundaries_n_lam"), *_MAP)),
    "regime_map_full_model": Job("sloshrom.studies.regime_maps:full_model_job", (_regimes("full_model"), *_MAP)),
    # thresholds, figure cases, basins, averaged vs full, convergence
    "regime_thresholds": Job(
        "sloshrom.studies.thresholds:thresholds_job",
        (_regimes("maps", "full_model"), Read("fig08", ("fig08",)), Read("fig13", ("fig13",))),
    ),
    "regime_figure_cases": Job(
        "sloshrom.studies.regime_maps:figure_cases_job", (_regimes(), *(Read(s, (s,)) for s in FIGURE_CASE_SECTIONS))
    ),
    "regime_basins": Job(
        "sloshrom.studies.basins:basins_job",
        (_regimes("basins"), *(Read(s, (s,)) for s in BASIN_SECTIONS), Wildcard("case", "case")),
    ),
    "regime_averaged_vs_full": Job(
        "sloshrom.studies.averaged_vs_full:averaged_vs_full_job",
        (_regimes("averaged_vs_full"), *(Read(s, (s,)) for s in FIGURE_CASE_SECTIONS)),
    ),
    "regime_convergence": Job(
        "sloshrom.studies.convergence:convergence_job", (_regimes("maps"), Read("n", ("regimes", "convergence", "n")))
    ),
    # claim ledger
    "claim_fig8_branches": Job("sloshrom.studies.claim_inputs:fig8_branches", (_FIG08,)),
    "claim_case_sensitivity": Job(
        "sloshrom.studies.claim_inputs:case_sensitivity", (Read("thresholds", ("regimes", "thresholds")),)
    ),
    # the map of each tile file it reads: the names of its data inputs (sloshrom.pipeline.rules.map_tiles)
    "claim_map_sensitivity": Job(
        "sloshrom.studies.claim_inputs:map_sensitivity",
        (
            Read("thresholds", ("regimes", "thresholds")),
            Read("state_tol", ("regimes", "state_tol")),
            DataNames("input_maps"),
        ),
    ),
    "claim_modal_masses": Job("sloshrom.studies.claim_inputs:modal_masses", (Read("fig02", ("fig02",)),)),
    "claim_sim_distance": Job(
        "sloshrom.studies.claim_inputs:sim_distance", tuple(Read(s, (s,)) for s in ("fig10", "fig11", "fig12"))
    ),
    "claim_sn_regions": Job(
        "sloshrom.studies.claim_inputs:sn_regions",
        (
            Read("errata", ("errata",), ("softening_beta_bar", "small_beta_bar", "figure")),
            Read("fig08", ("fig08",), ("eps", "k")),
        ),
    ),
    "claim_bifurcation_structure": Job(
        "sloshrom.studies.claim_inputs:bifurcation_structure",
        (
            ParameterSets("parameter_sets", ("fig08", "fig13")),
            Read("fig06", ("fig06",), ("eps", "sigma", "k", "beta_points", "lam_points")),
            _FIG08,
            Read("fig12", ("fig12",), ("eps", "sigma", "beta", "k", "lam")),
            Read("full_model", ("regimes", "full_model"), ("lam_min", "lam_max")),
        ),
    ),
    # real tanks (rows X1, X2): the liquid, the depth grid, the experiment and its tolerances
    "claim_tank_depth": Job("sloshrom.studies.tank:depth_transition", (Read("tank", ("tank",)),)),
    "claim_tank_experiment": Job("sloshrom.studies.tank:experiment", (Read("tank", ("tank",)),)),
    # the map and basin settings (maps are found by their parameter set), the thresholds and state tolerance of
    # the regime labels, and the figure sections whose sets and values the claims name
    "claims": Job(
        "sloshrom.studies.claims.render:ledger",
        (
            Read("regimes", ("regimes",), ("maps", "basins", "thresholds", "state_tol")),
            Read("fig06", ("fig06",)),
            Read("fig08", ("fig08",)),
            Read("fig13", ("fig13",)),
            Read("tank", ("tank",)),
            DataNames("input_names"),
        ),
    ),
    # the sweep over (sigma, beta) (optional stage, workflow/rules/sweep.smk): the estimate reads the whole section,
    # the tiles and the merge all but estimate_cores (which changes the estimate only)
    "sweep_estimate": Job(
        "sloshrom.studies.regime_sweep:estimate_job",
        (_regimes(), Read("sweep", ("sweep",), (*_SWEEP[0].keys, "estimate_cores")), _SWEEP[1]),
    ),
    "sweep_tile": Job("sloshrom.studies.regime_sweep:tile_job", (_regimes(), *_SWEEP, Wildcard("tile", "tile", int))),
    "sweep_merge": Job("sloshrom.studies.regime_sweep:merge_job", (_regimes(), *_SWEEP)),
    # validation
    "validation_auto07p": Job("sloshrom.validation.auto07p_table:auto07p_job", (Read("validation", ("validation",)),)),
}


def _at(cfg: Mapping, path, wildcards: Mapping):
    for part in path:
        cfg = cfg[part.format(**wildcards)] if part.startswith("{") else cfg[part]
    return cfg


def job_parameters(name: str, resolved: Mapping, raw: Mapping, wildcards: Mapping | None = None, data_names=()) -> str:
    """The JSON parameter of job ``name`` (sorted keys): what its declaration (:data:`JOBS`) reads of the
    ``resolved`` config (parameter sets filled in; ``raw``: as written, for the set names), with the rule's
    ``wildcards`` and the names of its data inputs. As a rule's params, a change reruns exactly that job."""
    wildcards = dict(wildcards or {})
    prm = {}
    for r in JOBS[name].reads:
        if isinstance(r, Read):
            value = _at(resolved, r.path, wildcards)
            value = value if r.keys is None else {k: value[k] for k in r.keys}
            prm[r.key] = {k: v for k, v in value.items() if k not in r.drop} if r.drop else value
        elif isinstance(r, Wildcard):
            prm[r.key] = r.type(wildcards[r.name])
        elif isinstance(r, ParameterSets):
            names = [raw[s]["parameter_set"] for s in r.sections]
            prm[r.key] = [{"name": n, **resolved["parameter_sets"][n]} for n in names]
        elif isinstance(r, DataNames):
            prm[r.key] = list(data_names)
        else:
            raise TypeError(f"job {name}: unknown declaration {r!r}")
    return json.dumps(prm, sort_keys=True)


def job_function(name: str):
    """The library function of job ``name``."""
    if name not in JOBS:
        raise KeyError(f"unknown job {name!r}; the jobs are {', '.join(sorted(JOBS))} (sloshrom.pipeline.jobs.JOBS)")
    module, _, func = JOBS[name].function.partition(":")
    return getattr(importlib.import_module(module), func)


def job_sources(root, name: str) -> list[str]:
    """The library files (relative to ``root``) job ``name`` depends on: its module and what it imports,
    transitively, plus this runner."""
    module = JOBS[name].function.partition(":")[0]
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
    try:
        run(a.job, json.loads(a.params), a.inputs, a.outputs)
    except ParameterError as exc:  # a refused value or size: its one line, not a traceback
        print(f"job {a.job} refused: {exc}", file=sys.stderr)
        raise SystemExit(2) from None
    log.info("%s done in %.1f s%s", a.job, time.perf_counter() - t0, _kernel_note())


def _kernel_note() -> str:
    """``; integration kernels 5.2 s (regimes._ensemble 5.0 s, ...)``: the job's seconds inside the integration
    kernels (:func:`sloshrom.full.jit.kernel_seconds`; empty when the job imported none), for a reader of the log
    (``benchmarks/build.py`` takes the same seconds from the compile records' exit lines)."""
    jit = sys.modules.get("sloshrom.full.jit")  # not imported here: a job without kernels need not load numba
    spent = jit.kernel_seconds() if jit is not None else {}
    if not spent:
        return ""
    parts = ", ".join(f"{k} {v:.1f} s" for k, v in spent.items())
    return f"; integration kernels {sum(spent.values()):.1f} s ({parts})"


if __name__ == "__main__":
    main()
