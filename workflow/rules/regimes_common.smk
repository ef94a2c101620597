# Definitions of the regimes stage (workflow/rules/regimes.smk), kept apart from its rules;
# included by the Snakefile after common.smk, before regimes.smk. The case lists come from
# sloshrom.studies.regime_cases, which the jobs use too.
from sloshrom.studies import regime_cases

REG = CONFIG["regimes"]
REG_MAPS = list(REG["maps"])
REG_TILES = list(range(REG["tiles"]))
REG_BASIN_CASES = regime_cases.basin_case_names(len(CONFIG["fig06"]["A_points"]))
REG_BASIN_SECTIONS = list(regime_cases.BASIN_SECTIONS)
REG_FIGURE_CASE_SECTIONS = list(regime_cases.FIGURE_CASE_SECTIONS)
#: the keys of `regimes:` that every simulation reads (sloshrom.studies.regime_maps.map_spec_from_config)
REG_COMMON_KEYS = [
    "steps_per_period",
    "horizon",
    "thresholds",
    "initial_states",
    "state_tol",
    "attraction_balls",
]


def reg_console_shell(job):
    """job_shell(job) with the job's stderr - the progress lines of the long regime jobs (points done of
    total, ETA: sloshrom.studies.regime_maps.Progress) - shown on the console as well as written to its log
    (tee; Snakemake's bash runs with pipefail, so the job's exit status is kept)."""
    cmd = job_shell(job)
    suffix = " 2> {log:q}"
    if not cmd.endswith(suffix):
        raise WorkflowError(
            f"job_shell({job!r}) no longer ends with {suffix!r}: update reg_console_shell"
        )
    return cmd[: -len(suffix)] + " 2>&1 | tee {log:q} >&2"


def reg_params(keys=(), sections=(), **extra):
    """JSON parameter of a job: regimes keys, other config sections, extra values."""
    doc = {
        "regimes": {k: REG[k] for k in [*REG_COMMON_KEYS, *keys]},
        **{s: CONFIG[s] for s in sections},
        **extra,
    }
    return json.dumps(doc, sort_keys=True)


def reg_map_params(wc, keys=(), **extra):
    """JSON parameter of a job on map ``wc.map``: its section of regimes: maps: as `map`."""
    return reg_params(keys, name=wc.map, map=REG["maps"][wc.map], **extra)


def map_figure_parameters(wc):
    m = REG["maps"][wc.map]
    d = f"results/regimes/maps/{wc.map}"
    return json.dumps(
        {
            "map_name": wc.map,
            "points_csv": f"{d}/points.csv",
            "scores_json": f"{d}/scores.json",
            "boundaries_csv": f"{d}/boundaries.csv",
            "full_model_csv": f"{d}/full_model.csv",
            "eps": m["eps"],
            "k": m["k"],
            "sigma": m["sigma"],
            "beta": m["beta"],
            "dpi": CONFIG["figure_output"]["dpi"],
            "output_stem": f"paper_figures/regime_map_{wc.map}",
        },
        sort_keys=True,
    )


REG_NOTEBOOKS = [*(f"regime_map_{m}" for m in REG_MAPS), "basins", "averaged_vs_full"]

#: final files of the stage (appended to ALL_TARGETS)
REG_TARGETS = ["CLAIMS.md"]
REG_TARGETS.extend(
    f"paper_figures/{stem}.{ext}"
    for stem in REG_NOTEBOOKS
    for ext in ("png", "pdf", "csv")
)
REG_TARGETS.extend(f"results/notebooks/{nb}.html" for nb in REG_NOTEBOOKS)
