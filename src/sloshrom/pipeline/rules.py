"""The workflow's tables, as tested Python that the rule files call: the job rules, the notebook rules'
parameters, the targets of ``all`` and ``paper_figures``, and what paper_figures/MANIFEST.json records.

The rule files (``workflow/rules/*.smk``) hold the rules; every value they compute comes from here, from the
resolved config (``resolved``: :func:`sloshrom.pipeline.config.resolve_config`), the config as written
(``raw``), the figure table ``figures`` (figure -> notebook, ``FIGURES`` of figures.smk) and the job
declarations of :mod:`sloshrom.pipeline.jobs`. The config sections the manifest records for an output are
those the declarations of the jobs that made it read (its own rule's and those of the jobs whose data it
reads), so that no section list is written twice.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

from ..studies.regime_cases import basin_case_names
from .commands import CONSOLE, QUIET
from .config import manifest_sections
from .jobs import JOBS, job_parameters

__all__ = [
    "FIGURE_EXTENSIONS",
    "EXECUTED_NOTEBOOKS",
    "regime_maps",
    "basin_cases",
    "claim_inputs",
    "map_tiles",
    "job_rules",
    "job_parameters_function",
    "figure_parameters",
    "map_figure_parameters",
    "basins_figure_parameters",
    "averaged_vs_full_figure_parameters",
    "errata_parameters",
    "errata_figure_parameters",
    "regime_notebooks",
    "notebook_names",
    "verdict_batches",
    "claim_evidence_figures",
    "paper_figure_targets",
    "FIGURE_SECTIONS",
    "BEYOND_FIGURES",
    "figure_section",
    "figure_category",
    "figure_data",
    "all_targets",
    "manifest_entries",
    "published_figures",
    "gallery_spec",
    "ARTICLE_DATA",
    "ARTICLE_INPUTS",
    "SWEEP_FILES",
    "sweep_file",
    "sweep_merge_data",
    "SWEEP_ESTIMATE",
    "SWEEP_TARGETS",
    "SWEEP_FIGURE",
    "sweep_figure_parameters",
    "sweep_published_targets",
    "article_spec",
]

#: the files of every figure
FIGURE_EXTENSIONS = ("png", "pdf", "csv")

#: where the figure rules keep the executed notebooks before their verdict (rules notebook_verdicts_*)
EXECUTED_NOTEBOOKS = "results/notebooks/executed"


def regime_maps(resolved: Mapping) -> list[str]:
    """The regime maps (keys of ``regimes: maps:``)."""
    return list(resolved["regimes"]["maps"])


def basin_cases(resolved: Mapping) -> list[str]:
    """The basin cases (:func:`sloshrom.studies.regime_cases.basin_case_names`: one per Fig. 6b point and more)."""
    return basin_case_names(len(resolved["fig06"]["A_points"]))


def claim_inputs(resolved: Mapping) -> dict[str, tuple[str, str]]:
    """The result files CLAIMS.md reads: name (as sloshrom.studies.claims.results expects) -> (path, the job
    that writes it). Map and basin names are keys here, never part of a claim's text."""
    return {
        "thresholds": ("results/regimes/thresholds.json", "regime_thresholds"),
        "figure_cases": ("results/regimes/figure_cases.csv", "regime_figure_cases"),
        "avf_summary": ("results/regimes/averaged_vs_full_summary.csv", "regime_averaged_vs_full"),
        "avf_series": ("results/regimes/averaged_vs_full.csv", "regime_averaged_vs_full"),
        "convergence": ("results/regimes/convergence.csv", "regime_convergence"),
        "fig8_branches": ("results/regimes/claims/fig8_branches.csv", "claim_fig8_branches"),
        "case_sensitivity": ("results/regimes/claims/case_sensitivity.csv", "claim_case_sensitivity"),
        "map_sensitivity": ("results/regimes/claims/map_sensitivity.csv", "claim_map_sensitivity"),
        "modal_masses": ("results/regimes/claims/modal_masses.json", "claim_modal_masses"),
        # written with ERRATA.md by rule errata (not a job of sloshrom.pipeline.jobs: its sections are ERRATA_SECTIONS)
        "errata_numbers": (ERRATA_NUMBERS, None),
        "sn_regions": ("results/regimes/claims/sn_regions.csv", "claim_sn_regions"),
        "sim_distance": ("results/regimes/claims/sim_distance.csv", "claim_sim_distance"),
        "bifurcation_structure": ("results/regimes/claims/bifurcation_structure.json", "claim_bifurcation_structure"),
        "hopf_criticality": ("results/regimes/claims/hopf_criticality.csv", "claim_bifurcation_structure"),
        "tank_depth": ("results/regimes/claims/tank_depth.json", "claim_tank_depth"),
        "tank_experiment": ("results/regimes/claims/tank_experiment.csv", "claim_tank_experiment"),
        **{f"points_{m}": (f"results/regimes/maps/{m}/points.csv", "regime_map_merge") for m in regime_maps(resolved)},
        **{f"shares_{c}": (f"results/regimes/basins/{c}_shares.csv", "regime_basins") for c in basin_cases(resolved)},
    }


def map_tiles(resolved: Mapping) -> list[tuple[str, str]]:
    """(map, tile file) of every tile of every regime map, maps in config order, tiles in order (rule
    regime_map_tile writes them; rule claim_map_sensitivity reads them, its data names being the maps)."""
    return [
        (m, f"results/regimes/maps/{m}/tile_{t}.csv")
        for m in regime_maps(resolved)
        for t in range(resolved["regimes"]["tiles"])
    ]


def claim_evidence_figures(resolved: Mapping) -> list[str]:
    """The figures CLAIMS.md cites as evidence (inputs of rule claims: the ledger is not older than them)."""
    return [
        *(f"paper_figures/regime_map_{m}.png" for m in regime_maps(resolved)),
        "paper_figures/basins.png",
        "paper_figures/averaged_vs_full.png",
        "paper_figures/atlas.png",
    ]


def _job_rule(outputs, log, data=(), priority=1, console=False, runtime=None, figures=()) -> dict:
    return {
        "outputs": list(outputs),
        "log": log,
        "data": data if callable(data) else list(data),  # a function of the wildcards: its files differ with them
        "figures": list(figures),
        "priority": priority,
        "console": CONSOLE if console else QUIET,
        "resources": {} if runtime is None else {"runtime": runtime},
    }


def job_rules(resolved: Mapping) -> dict[str, dict]:
    """Every job rule (named after its job of :data:`sloshrom.pipeline.jobs.JOBS`): its ``outputs``, ``log``,
    ``data`` inputs (passed to the job), evidence ``figures`` (inputs not passed), ``priority``, ``console``
    (where its log lines go besides its log: :data:`sloshrom.pipeline.commands.CONSOLE` for the jobs that
    show their progress, else ``QUIET``), ``resources``.

    Priority 1 (the figure notebooks 0): the regime stage and the claim jobs are the long chain to the claim
    ledger and the notebook verdicts after it, so Snakemake starts them first and fills the free core with
    figure notebooks. The long jobs (map tiles, basins) declare a runtime for a cluster (minutes)."""
    tiles = range(resolved["regimes"]["tiles"])
    maps, cases = "results/regimes/maps/{map}", "results/regimes/basins/{case}"
    return {
        "regime_map_tile": _job_rule(
            [f"{maps}/tile_{{tile}}.csv"], "results/logs/regimes/{map}_tile_{tile}.log", console=True, runtime=30
        ),
        "regime_map_merge": _job_rule(
            [f"{maps}/points.csv", f"{maps}/scores.json"],
            "results/logs/regimes/{map}_merge.log",
            data=[f"{maps}/tile_{t}.csv" for t in tiles],
        ),
        # the drawn map refined along its boundaries, from the uniform map (sloshrom.studies.refined_maps)
        "regime_map_refine": _job_rule(
            [f"{maps}/refined.csv", f"{maps}/refined_predicted.csv", f"{maps}/refined.json"],
            "results/logs/regimes/{map}_refine.log",
            data=[f"{maps}/points.csv"],
            console=True,
            runtime=30,
        ),
        "regime_map_boundaries": _job_rule([f"{maps}/boundaries.csv"], "results/logs/regimes/{map}_boundaries.log"),
        "regime_map_full_model": _job_rule([f"{maps}/full_model.csv"], "results/logs/regimes/{map}_full_model.log"),
        "regime_thresholds": _job_rule(["results/regimes/thresholds.json"], "results/logs/regimes/thresholds.log"),
        "regime_figure_cases": _job_rule(["results/regimes/figure_cases.csv"], "results/logs/regimes/figure_cases.log"),
        # one thread: a 2-thread job waits for both cores while 1-thread jobs keep taking the one that frees,
        # so it ran last and alone; 6 basin jobs 2 at a time use both cores as well (the slurm profile sets 2)
        "regime_basins": _job_rule(
            [f"{cases}.csv", f"{cases}_shares.csv"], "results/logs/regimes/basins_{case}.log", console=True, runtime=30
        ),
        "regime_averaged_vs_full": _job_rule(
            ["results/regimes/averaged_vs_full.csv", "results/regimes/averaged_vs_full_summary.csv"],
            "results/logs/regimes/averaged_vs_full.log",
        ),
        "regime_convergence": _job_rule(
            ["results/regimes/convergence.csv"], "results/logs/regimes/convergence.log", console=True
        ),
        "claim_fig8_branches": _job_rule(
            ["results/regimes/claims/fig8_branches.csv"], "results/logs/claims/fig8_branches.log"
        ),
        "claim_case_sensitivity": _job_rule(
            ["results/regimes/claims/case_sensitivity.csv"],
            "results/logs/claims/case_sensitivity.log",
            data=["results/regimes/figure_cases.csv"],
        ),
        "claim_map_sensitivity": _job_rule(
            ["results/regimes/claims/map_sensitivity.csv"],
            "results/logs/claims/map_sensitivity.log",
            data=[path for _, path in map_tiles(resolved)],
        ),
        "claim_modal_masses": _job_rule(
            ["results/regimes/claims/modal_masses.json"], "results/logs/claims/modal_masses.log"
        ),
        "claim_sn_regions": _job_rule(["results/regimes/claims/sn_regions.csv"], "results/logs/claims/sn_regions.log"),
        "claim_sim_distance": _job_rule(
            ["results/regimes/claims/sim_distance.csv"], "results/logs/claims/sim_distance.log"
        ),
        "claim_bifurcation_structure": _job_rule(
            ["results/regimes/claims/bifurcation_structure.json", "results/regimes/claims/hopf_criticality.csv"],
            "results/logs/claims/bifurcation_structure.log",
        ),
        "claim_tank_depth": _job_rule(["results/regimes/claims/tank_depth.json"], "results/logs/claims/tank_depth.log"),
        "claim_tank_experiment": _job_rule(
            ["results/regimes/claims/tank_experiment.csv"],
            "results/logs/claims/tank_experiment.log",
            data=[resolved["tank"]["experiment"]["data"]],
        ),
        "claims": _job_rule(
            ["CLAIMS.md", "results/claims.csv"],
            "results/logs/regimes/claims.log",
            data=[p for p, _ in claim_inputs(resolved).values()],
            priority=0,
            figures=claim_evidence_figures(resolved),
        ),
        # the sweep (optional stages, workflow/rules/sweep.smk), at each grid {size} of `sweep: sizes`: the estimate
        # first (every tile waits for it), so that its time estimate is on the console before any tile starts; each
        # tile writes its table and what it took (measured by the job); the merge's data: the estimate, every tile
        # of that grid and their measured records (a function of the wildcard: the grids' tiles differ)
        "sweep_estimate": _job_rule(
            [sweep_file("{size}", "estimate")], "results/logs/sweep/{size}/estimate.log", console=True
        ),
        "sweep_tile": _job_rule(
            [sweep_file("{size}", "tile_{tile}.csv"), sweep_file("{size}", "measured/tile_{tile}.json")],
            "results/logs/sweep/{size}/tile_{tile}.log",
            data=[sweep_file("{size}", "estimate")],
            console=True,
            runtime=30,
        ),
        "sweep_merge": _job_rule(
            [sweep_file("{size}", k) for k in ("points", "scores", "measured")],
            "results/logs/sweep/{size}/merge.log",
            data=lambda wildcards: sweep_merge_data(resolved, wildcards.size),
        ),
        "validation_auto07p": _job_rule(
            ["results/validation/auto07p.csv", "results/validation/AUTO07P.md"],
            "results/logs/validation/auto07p.log",
            priority=0,
        ),
    }


def job_parameters_function(name: str, resolved: Mapping, raw: Mapping):
    """The params function of job rule ``name``: its JSON parameter at the job's wildcards
    (:func:`sloshrom.pipeline.jobs.job_parameters`), with the names of its data inputs (the ledger's: those of
    :func:`claim_inputs`; claim_map_sensitivity's: the map of each tile, :func:`map_tiles`)."""
    names = []
    if name == "claims":
        names = list(claim_inputs(resolved))
    elif name == "claim_map_sensitivity":
        names = [m for m, _ in map_tiles(resolved)]

    def parameters(wildcards):
        return job_parameters(name, resolved, raw, dict(wildcards.items()), names)

    return parameters


def _dumps(doc: Mapping) -> str:
    return json.dumps(doc, sort_keys=True)


def _output(resolved: Mapping, stem: str) -> dict:
    """The output settings of a figure notebook: dpi and the output stem paper_figures/<stem>."""
    return {"dpi": resolved["figure_output"]["dpi"], "output_stem": f"paper_figures/{stem}"}


#: figures whose notebook reads a config section not named after the figure: figure -> its section
FIGURE_SECTIONS = {"tank_experiment": "tank", "tank_atlas": "tank"}
#: the figures of the figure table (FIGURES of figures.smk) that are not the paper's: the gallery's "Beyond the paper"
BEYOND_FIGURES = ("atlas", "tank_experiment", "tank_atlas")


def figure_section(fig: str) -> str:
    """The config section of figure ``fig``: its own name, or :data:`FIGURE_SECTIONS`'."""
    return FIGURE_SECTIONS.get(fig, fig)


def figure_category(fig: str) -> str:
    """The report's and the gallery's section of figure ``fig``."""
    return "Beyond the paper" if fig in BEYOND_FIGURES else "Paper figures"


def figure_data(resolved: Mapping, fig: str) -> list[str]:
    """The data files (outside the library) figure ``fig``'s notebook reads: inputs of its rule, so that a changed
    file reruns it (the measured trace of ``tank: experiment: data``)."""
    return [resolved["tank"]["experiment"]["data"]] if fig == "tank_experiment" else []


def figure_parameters(resolved: Mapping, fig: str) -> str:
    """Papermill parameters of figure ``fig`` (JSON): its config section (:func:`figure_section`, parameter set
    filled in), the output settings and the output stem paper_figures/<fig>. As a rule's params, a change reruns
    it."""
    return _dumps({**resolved[figure_section(fig)], **_output(resolved, fig)})


def map_figure_parameters(resolved: Mapping, name: str) -> str:
    """Papermill parameters of the figure of regime map ``name``: its result files, model parameters, output."""
    m, d = resolved["regimes"]["maps"][name], f"results/regimes/maps/{name}"
    return _dumps(
        {
            "map_name": name,
            "points_csv": f"{d}/points.csv",
            "scores_json": f"{d}/scores.json",
            "boundaries_csv": f"{d}/boundaries.csv",
            "full_model_csv": f"{d}/full_model.csv",
            "refined_csv": f"{d}/refined.csv",
            "refined_predicted_csv": f"{d}/refined_predicted.csv",
            "refined_json": f"{d}/refined.json",
            **{k: m[k] for k in ("eps", "k", "sigma", "beta")},
            **_output(resolved, f"regime_map_{name}"),
        }
    )


def basins_figure_parameters(resolved: Mapping, basin_csvs, share_csvs) -> str:
    """Papermill parameters of the basins figure: the cases, their result files, the axes, output."""
    return _dumps(
        {
            "cases": basin_cases(resolved),
            "basin_csvs": list(basin_csvs),
            "share_csvs": list(share_csvs),
            "axes": resolved["regimes"]["basins"]["axes"],
            **_output(resolved, "basins"),
        }
    )


def averaged_vs_full_figure_parameters(resolved: Mapping, series_csv: str, summary_csv: str) -> str:
    """Papermill parameters of the averaged-vs-full figure: its two result files, output."""
    return _dumps({"series_csv": series_csv, "summary_csv": summary_csv, **_output(resolved, "averaged_vs_full")})


def sweep_figure_parameters(resolved: Mapping, raw: Mapping) -> str:
    """Papermill parameters of the sweep's figure (:data:`SWEEP_FIGURE`, from the grid ``published``): its result
    files, the plane's fixed parameters, the parameter set it sweeps from (name, σ, β: marked), output."""
    sweep, name = resolved["sweep"], raw["sweep"].get("parameter_set")
    at = resolved["parameter_sets"][name] if name else {}
    return _dumps(
        {
            **{f"{k}_{'csv' if k == 'points' else 'json'}": sweep_file("published", k) for k in SWEEP_FILES},
            **{k: sweep[k] for k in ("eps", "k", "lam", "A")},
            "set_name": name or "",
            "set_sigma": at.get("sigma"),
            "set_beta": at.get("beta"),
            **_output(resolved, SWEEP_FIGURE),
        }
    )


def sweep_published_targets() -> list[str]:
    """Target ``sweep_published``: the sweep's figure (from the grid ``published``), its notebook with its HTML page,
    and what the sweep took (the gallery's: sloshrom.provenance.publish.STAGE_PAGES)."""
    return [
        *_figure_files(SWEEP_FIGURE),
        *(f"results/notebooks/{SWEEP_FIGURE}.{ext}" for ext in ("ipynb", "html")),
        sweep_file("published", "measured"),
    ]


def errata_parameters(resolved: Mapping) -> str:
    """Parameters of ERRATA.md: section errata without the figure grids, plus the Fig. 5 grid (effect of (18))."""
    return _dumps({**{k: v for k, v in resolved["errata"].items() if k != "figure"}, "fig05": resolved["fig05"]})


def errata_figure_parameters(resolved: Mapping) -> str:
    """Papermill parameters of the errata comparison figure: the grids, the parameter sets, output."""
    errata = resolved["errata"]
    return _dumps(
        {**errata["figure"], "parameter_sets": errata["parameter_sets"], **_output(resolved, "errata_comparison")}
    )


def regime_notebooks(resolved: Mapping) -> list[str]:
    """The executed notebooks of the regime stage: one per map, basins, averaged vs full."""
    return [*(f"regime_map_{m}" for m in regime_maps(resolved)), "basins", "averaged_vs_full"]


def notebook_names(figures: Mapping[str, str], resolved: Mapping) -> list[str]:
    """Every executed notebook (each written to :data:`EXECUTED_NOTEBOOKS` by its figure rule, then given its
    verdict): the figures', the errata comparison, the regime stage's."""
    return [*figures.values(), "errata_comparison", *regime_notebooks(resolved)]


def verdict_batches(figures: Mapping[str, str], resolved: Mapping, jobs: int = 2) -> list[list[str]]:
    """The notebooks of each verdict job: ``jobs`` jobs, each with one kernel, so that the two cores of
    ``snakemake -c2`` share this last stage (nothing else is left to run beside it)."""
    names = notebook_names(figures, resolved)
    return [names[i::jobs] for i in range(jobs)]


def _figure_files(stem: str) -> list[str]:
    return [f"paper_figures/{stem}.{ext}" for ext in FIGURE_EXTENSIONS]


def paper_figure_targets(figures: Mapping[str, str]) -> list[str]:
    """Target ``paper_figures``: the figures' files and executed notebooks (no regime stage)."""
    return [
        *(f for fig in figures for f in _figure_files(fig)),
        *(f"{EXECUTED_NOTEBOOKS}/{nb}.ipynb" for nb in figures.values()),
    ]


def all_targets(figures: Mapping[str, str], resolved: Mapping) -> list[str]:
    """Target ``all``: the paper's figures, every notebook with its verdict as HTML, the regime stage's and the
    errata comparison's figures, the ledgers, the published gallery and report pages, the manifest."""
    return [
        *paper_figure_targets(figures),
        *(f for stem in [*regime_notebooks(resolved), "errata_comparison"] for f in _figure_files(stem)),
        *(f"results/notebooks/{nb}.html" for nb in notebook_names(figures, resolved)),
        "CLAIMS.md",
        "ERRATA.md",
        "results/publish/README.md",
        "results/publish/index.json",
        "results/report/CLAIMS.html",
        "results/report/ERRATA.html",
        "paper_figures/MANIFEST.json",
    ]


#: the files of the sweep at one grid ``size`` (sloshrom.studies.regime_sweep.SIZES) under results/sweep/<size>/:
#: the estimate (job sweep_estimate), the points, scores and what it took (job sweep_merge)
SWEEP_FILES = {
    "estimate": "estimate.json",
    "points": "points.csv",
    "scores": "scores.json",
    "measured": "measured.json",
}


def sweep_file(size: str, name: str) -> str:
    """File ``name`` (a key of :data:`SWEEP_FILES`, or a path) of the sweep at grid ``size``."""
    return f"results/sweep/{size}/{SWEEP_FILES.get(name, name)}"


def sweep_merge_data(resolved: Mapping, size: str) -> list[str]:
    """The data of job sweep_merge at grid ``size``: the estimate, every tile's table, every tile's measured record."""
    tiles = range(resolved["sweep"]["sizes"][size]["tiles"])
    return [
        sweep_file(size, "estimate"),
        *(sweep_file(size, f"tile_{t}.csv") for t in tiles),
        *(sweep_file(size, f"measured/tile_{t}.json") for t in tiles),
    ]


#: the full-size sweep's estimate, and what target ``sweep`` builds (job sweep_merge at grid full)
SWEEP_ESTIMATE = sweep_file("full", "estimate")
SWEEP_TARGETS = [sweep_file("full", k) for k in ("points", "scores", "measured")]
#: the sweep's figure: made at grid ``published`` (target ``sweep_published``, the gallery's), as figure ``sweep``
SWEEP_FIGURE = "sweep"

#: the erratum numbers of ERRATA.md's rows ({row: "E<n>"}), written by rule errata with it, read by the ledger
ERRATA_NUMBERS = "results/errata_numbers.json"
#: the errata as records (number, equation, verdict, summary, effects), written with ERRATA.md, read by the article
ERRATA_TABLE = "results/errata.json"
#: the config sections ERRATA.md (and its numbers) are made from (:func:`errata_parameters`)
ERRATA_SECTIONS = ("errata", "fig05")


def _job_sections(*jobs: str | None) -> list[str]:
    """The config sections the jobs read; ``None``: the rule errata (:data:`ERRATA_SECTIONS`)."""
    return [s for j in jobs for s in (ERRATA_SECTIONS if j is None else JOBS[j].sections())]


def manifest_entries(figures: Mapping[str, str], resolved: Mapping, raw: Mapping) -> list[dict]:
    """What paper_figures/MANIFEST.json records: ``{"path", "notebook", "sections"}`` of every figure file, of
    CLAIMS.md and ERRATA.md. The sections: the figure's own section and figure_output; for a regime-stage
    figure, ``regimes`` and figure_output and the sections the jobs of its data read; for CLAIMS.md, those of
    the claims job and of every job whose result it reads; ``parameter_sets`` where one of them names a set
    (:func:`sloshrom.pipeline.config.manifest_sections`)."""

    def sections_of(sections):
        sets = ["parameter_sets"] if "parameter_sets" in sections else []
        return manifest_sections(raw, sorted(set(sections) - {"parameter_sets"}) + sets)

    def entries(stem, notebook, *sections):
        return [{"path": p, "notebook": notebook, "sections": sections_of(sections)} for p in _figure_files(stem)]

    out = [
        e
        for fig, nb in figures.items()
        for e in entries(fig, f"notebooks/{nb}.ipynb", figure_section(fig), "figure_output")
    ]
    for m in regime_maps(resolved):
        out += entries(
            f"regime_map_{m}",
            "notebooks/regime_map.ipynb",
            "regimes",
            "figure_output",
            *_job_sections(
                "regime_map_tile",
                "regime_map_merge",
                "regime_map_refine",
                "regime_map_boundaries",
                "regime_map_full_model",
            ),
        )
    out += entries("basins", "notebooks/basins.ipynb", "regimes", "figure_output", *_job_sections("regime_basins"))
    out += entries(
        "averaged_vs_full",
        "notebooks/averaged_vs_full.ipynb",
        "regimes",
        "figure_output",
        *_job_sections("regime_averaged_vs_full"),
    )
    claims = _job_sections("claims", *(job for _, job in claim_inputs(resolved).values()))
    out += [
        {"path": "CLAIMS.md", "notebook": "python -m sloshrom.pipeline.jobs claims", "sections": sections_of(claims)}
    ]
    out += [
        {
            "path": "ERRATA.md",
            "notebook": "python -m sloshrom.derivation.errata",
            "sections": sections_of(list(ERRATA_SECTIONS)),
        }
    ]
    out += entries("errata_comparison", "notebooks/errata_comparison.ipynb", "errata", "figure_output")
    return out


def published_figures(figures: Mapping[str, str], resolved: Mapping, stages: bool = True) -> list[dict]:
    """Every figure of the build, in the gallery's order (sloshrom.provenance.publish): name, PNG, executed
    notebook (results/notebooks/<notebook>.ipynb/.html), caption (the report's), its wildcards and the
    gallery section; with ``stages`` also the figures of optional stages, each with its ``stage`` (the sweep's:
    not built by `all`, so neither the gallery rule nor the article takes it as an input)."""
    out = [
        {
            "name": fig,
            "notebook": nb,
            "caption": f"workflow/report/{fig}.rst",
            "category": figure_category(fig),
        }
        for fig, nb in figures.items()
    ]
    out += [
        {
            "name": f"regime_map_{m}",
            "notebook": f"regime_map_{m}",
            "caption": "workflow/report/regime_map.rst",
            "wildcards": {"map": m},
            "category": "Beyond the paper",
        }
        for m in regime_maps(resolved)
    ]
    out += [
        {"name": nb, "notebook": nb, "caption": f"workflow/report/{nb}.rst", "category": "Beyond the paper"}
        for nb in ("basins", "averaged_vs_full")
    ]
    if stages:  # the optional stage sweep_published's figure (not part of `all`: the gallery links it)
        out += [
            {
                "name": SWEEP_FIGURE,
                "notebook": SWEEP_FIGURE,
                "caption": f"workflow/report/{SWEEP_FIGURE}.rst",
                "category": "Beyond the paper",
                "stage": "sweep_published",
            }
        ]
    out += [
        {
            "name": "errata_comparison",
            "notebook": "errata_comparison",
            "caption": "workflow/report/errata_comparison.rst",
            "category": "Errata",
        }
    ]
    return [{**f, "png": f"paper_figures/{f['name']}.png", "pdf": f"paper_figures/{f['name']}.pdf"} for f in out]


def gallery_spec(figures: Mapping[str, str], resolved: Mapping, raw: Mapping) -> str:
    """The gallery's JSON spec (``python -m sloshrom.provenance.publish --gallery``): the published figures,
    the ledgers, the claim table, the manifest and the config as written."""
    return _dumps(
        {
            "figures": published_figures(figures, resolved),
            "claims": "CLAIMS.md",
            "claims_table": "results/claims.csv",
            "errata": "ERRATA.md",
            "manifest": "paper_figures/MANIFEST.json",
            "config": raw,
        }
    )


#: the article's data (sloshrom.provenance.article.article_data), read by article/article.typ
ARTICLE_DATA = "results/article/data.json"
#: the results the article's data is made from (rule article_data): name -> file
ARTICLE_INPUTS = {
    "claims": "results/claims.csv",
    "thresholds": "results/regimes/thresholds.json",
    "errata": ERRATA_TABLE,
    "auto07p": "results/validation/auto07p.csv",
    "averaged_vs_full": "results/regimes/averaged_vs_full_summary.csv",
    "manifest": "paper_figures/MANIFEST.json",
    "lock": "requirements.lock",
    "metadata": "article/metadata.yaml",
}


def article_spec(figures: Mapping[str, str], resolved: Mapping, raw: Mapping) -> str:
    """The JSON spec of rule article_data (``python -m sloshrom.provenance.article --data``): the input files
    (:data:`ARTICLE_INPUTS`), the published figures (their captions are the report's, filled in from the config
    as written, ``report_config``), and the config sections the article describes, as written."""
    return _dumps(
        {
            **ARTICLE_INPUTS,
            "figures": published_figures(figures, resolved, stages=False),
            "config": {k: raw[k] for k in ("parameter_sets", "regimes")},
            "report_config": raw,
        }
    )
