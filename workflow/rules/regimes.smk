# Stage "regimes": the paper's regime claims tested on the full model (5)/(8).
#
#   regime maps     results/regimes/maps/<map>/tile_<t>.csv  (one job per tile of lambda columns)
#                   -> points.csv, scores.json; boundaries.csv (analysis), full_model.csv (folds/NS of (8))
#                   -> paper_figures/regime_map_<map>.{png,pdf,csv}   (notebooks/regime_map.ipynb)
#   basins          results/regimes/basins/<case>.csv -> paper_figures/basins.*   (notebooks/basins.ipynb)
#   averaged vs full results/regimes/averaged_vs_full*.csv -> paper_figures/averaged_vs_full.*
#   thresholds, figure cases, convergence check -> results/regimes/*.{json,csv}
#   (CLAIMS.md, the claim ledger read from all of the above: workflow/rules/claims.smk)
#
# Every computing job is a library function run by `python -m sloshrom.pipeline.jobs <job>`
# (registry sloshrom.pipeline.jobs.JOBS; the job is named after its rule). It gets the config
# sections it reads as one JSON parameter (a change reruns exactly those jobs), its data files as
# input.data and the library files its module imports as input.library (a library change reruns it).
# Every rule of this stage has priority 1 (the figure notebooks 0): the stage is the long chain to the
# claim ledger, and the notebook verdicts after it (basins on 2 threads -> basins figure -> claims ->
# verdicts), so Snakemake starts it first and fills the free core with figure notebooks, which nothing
# else waits for; run last, the chain left one core idle for its whole length.


wildcard_constraints:
    map=name_alternatives(REG_MAPS),
    tile=r"\d+",
    case=name_alternatives(REG_BASIN_CASES),


rule regime_map_tile:
    input:
        library=job_sources("regime_map_tile"),
        data=[],
    output:
        "results/regimes/maps/{map}/tile_{tile}.csv",
    log:
        "results/logs/regimes/{map}_tile_{tile}.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    resources:
        runtime=30,
    params:
        parameters=lambda wc: reg_map_params(
            wc, tile=int(wc.tile), n_tiles=REG["tiles"]
        ),
    shell:
        reg_console_shell("regime_map_tile")


rule regime_map_merge:
    input:
        library=job_sources("regime_map_merge"),
        data=expand("results/regimes/maps/{{map}}/tile_{tile}.csv", tile=REG_TILES),
    output:
        "results/regimes/maps/{map}/points.csv",
        "results/regimes/maps/{map}/scores.json",
    log:
        "results/logs/regimes/{map}_merge.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=lambda wc: reg_map_params(wc),
    shell:
        job_shell("regime_map_merge")


rule regime_map_boundaries:
    input:
        library=job_sources("regime_map_boundaries"),
        data=[],
    output:
        "results/regimes/maps/{map}/boundaries.csv",
    log:
        "results/logs/regimes/{map}_boundaries.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=lambda wc: reg_map_params(wc, ["boundaries_n_lam"]),
    shell:
        job_shell("regime_map_boundaries")


rule regime_map_full_model:
    input:
        library=job_sources("regime_map_full_model"),
        data=[],
    output:
        "results/regimes/maps/{map}/full_model.csv",
    log:
        "results/logs/regimes/{map}_full_model.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=lambda wc: reg_map_params(wc, ["full_model"]),
    shell:
        job_shell("regime_map_full_model")


rule regime_map_figure:
    input:
        notebook="notebooks/regime_map.ipynb",
        library=notebook_sources("notebooks/regime_map.ipynb"),
        points="results/regimes/maps/{map}/points.csv",
        scores="results/regimes/maps/{map}/scores.json",
        boundaries="results/regimes/maps/{map}/boundaries.csv",
        full_model="results/regimes/maps/{map}/full_model.csv",
    output:
        png=report(
            "paper_figures/regime_map_{map}.png",
            caption="../report/regime_map.rst",
            category="Beyond the paper",
        ),
        pdf="paper_figures/regime_map_{map}.pdf",
        csv="paper_figures/regime_map_{map}.csv",
        notebook="results/notebooks/executed/regime_map_{map}.ipynb",
    log:
        "results/logs/regime_map_{map}.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    params:
        parameters=map_figure_parameters,
    shell:
        PAPERMILL


rule regime_thresholds:
    input:
        library=job_sources("regime_thresholds"),
        data=[],
    output:
        "results/regimes/thresholds.json",
    log:
        "results/logs/regimes/thresholds.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=reg_params(["maps", "full_model"], ["fig08", "fig13"]),
    shell:
        job_shell("regime_thresholds")


rule regime_figure_cases:
    input:
        library=job_sources("regime_figure_cases"),
        data=[],
    output:
        "results/regimes/figure_cases.csv",
    log:
        "results/logs/regimes/figure_cases.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=reg_params([], REG_FIGURE_CASE_SECTIONS),
    shell:
        job_shell("regime_figure_cases")


rule regime_basins:
    input:
        library=job_sources("regime_basins"),
        data=[],
    output:
        "results/regimes/basins/{case}.csv",
        "results/regimes/basins/{case}_shares.csv",
    log:
        "results/logs/regimes/basins_{case}.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    # one thread: a 2-thread job waits for both cores while 1-thread jobs keep taking the one that frees,
    # so it ran last and alone; 6 basin jobs 2 at a time use both cores as well (the slurm profile sets 2)
    threads: 1
    resources:
        runtime=30,
    params:
        parameters=lambda wc: reg_params(["basins"], REG_BASIN_SECTIONS, case=wc.case),
    shell:
        reg_console_shell("regime_basins")


rule regime_basins_figure:
    input:
        notebook="notebooks/basins.ipynb",
        library=notebook_sources("notebooks/basins.ipynb"),
        basins=expand("results/regimes/basins/{case}.csv", case=REG_BASIN_CASES),
        shares=expand("results/regimes/basins/{case}_shares.csv", case=REG_BASIN_CASES),
    output:
        png=report(
            "paper_figures/basins.png",
            caption="../report/basins.rst",
            category="Beyond the paper",
        ),
        pdf="paper_figures/basins.pdf",
        csv="paper_figures/basins.csv",
        notebook="results/notebooks/executed/basins.ipynb",
    log:
        "results/logs/basins_figure.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    params:
        parameters=lambda wc, input: json.dumps(
            {
                "cases": REG_BASIN_CASES,
                "basin_csvs": list(input.basins),
                "share_csvs": list(input.shares),
                "axes": REG["basins"]["axes"],
                "dpi": CONFIG["figure_output"]["dpi"],
                "output_stem": "paper_figures/basins",
            },
            sort_keys=True,
        ),
    shell:
        PAPERMILL


rule regime_averaged_vs_full:
    input:
        library=job_sources("regime_averaged_vs_full"),
        data=[],
    output:
        "results/regimes/averaged_vs_full.csv",
        "results/regimes/averaged_vs_full_summary.csv",
    log:
        "results/logs/regimes/averaged_vs_full.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=reg_params(["averaged_vs_full"], REG_FIGURE_CASE_SECTIONS),
    shell:
        job_shell("regime_averaged_vs_full")


rule regime_averaged_vs_full_figure:
    input:
        notebook="notebooks/averaged_vs_full.ipynb",
        library=notebook_sources("notebooks/averaged_vs_full.ipynb"),
        series="results/regimes/averaged_vs_full.csv",
        summary="results/regimes/averaged_vs_full_summary.csv",
    output:
        png=report(
            "paper_figures/averaged_vs_full.png",
            caption="../report/averaged_vs_full.rst",
            category="Beyond the paper",
        ),
        pdf="paper_figures/averaged_vs_full.pdf",
        csv="paper_figures/averaged_vs_full.csv",
        notebook="results/notebooks/executed/averaged_vs_full.ipynb",
    log:
        "results/logs/averaged_vs_full_figure.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    params:
        parameters=lambda wc, input: json.dumps(
            {
                "series_csv": input.series,
                "summary_csv": input.summary,
                "dpi": CONFIG["figure_output"]["dpi"],
                "output_stem": "paper_figures/averaged_vs_full",
            },
            sort_keys=True,
        ),
    shell:
        PAPERMILL


rule regime_convergence:
    input:
        library=job_sources("regime_convergence"),
        data=[],
    output:
        "results/regimes/convergence.csv",
    log:
        "results/logs/regimes/convergence.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    # one thread: a 2-thread job waits for both cores while 1-thread jobs keep taking the one that frees,
    # so it ran last and alone; 6 basin jobs 2 at a time use both cores as well (the slurm profile sets 2)
    threads: 1
    params:
        parameters=reg_params(["maps"], n=REG["convergence"]["n"]),
    shell:
        reg_console_shell("regime_convergence")


rule regimes:
    input:
        "CLAIMS.md",
        expand("results/notebooks/{nb}.html", nb=REG_NOTEBOOKS),


ALL_TARGETS.extend(REG_TARGETS)

# provenance (paper_figures/MANIFEST.json): every regime-stage figure depends on section `regimes`;
# the basins/averaged-vs-full figures also on the figure sections their jobs read (and on
# parameter_sets, which these sections name); CLAIMS.md: workflow/rules/claims.smk
REG_MANIFEST_SECTIONS = {
    "basins": ["regimes", "fig06", "fig11", "fig12", "figure_output"],
    "averaged_vs_full": sorted({"regimes", "figure_output", *REG_FIGURE_CASE_SECTIONS}),
}
MANIFEST_ENTRIES.extend(
    {
        "path": f"paper_figures/{nb}.{ext}",
        "notebook": f"notebooks/{'regime_map' if nb.startswith('regime_map') else nb}.ipynb",
        "sections": manifest_sections(
            *REG_MANIFEST_SECTIONS.get(nb, ["regimes", "figure_output"])
        ),
    }
    for nb in REG_NOTEBOOKS
    for ext in ("png", "pdf", "csv")
)
