# Stage "regimes": the paper's regime claims tested on the full model (5)/(8): the figures of the stage.
#
#   regime maps      results/regimes/maps/<map>/{points,scores,refined,boundaries,full_model}
#                    -> paper_figures/regime_map_<map>.{png,pdf,csv}   (notebooks/regime_map.ipynb)
#   basins           results/regimes/basins/<case>.csv -> paper_figures/basins.*   (notebooks/basins.ipynb)
#   averaged vs full results/regimes/averaged_vs_full*.csv -> paper_figures/averaged_vs_full.*
#   (the computing jobs: workflow/rules/jobs.smk; CLAIMS.md, the claim ledger read from all of them)
#
# Every rule of this stage has priority 1 (the figure notebooks 0), as its jobs: the stage is the long
# chain to the claim ledger and the notebook verdicts after it (basins -> basins figure -> claims ->
# verdicts), so Snakemake starts it first and fills the free core with figure notebooks, which nothing
# else waits for; run last, the chain left one core idle for its whole length.


rule regime_map_figure:
    input:
        notebook="notebooks/regime_map.ipynb",
        library=notebook_sources("notebooks/regime_map.ipynb"),
        points="results/regimes/maps/{map}/points.csv",
        scores="results/regimes/maps/{map}/scores.json",
        boundaries="results/regimes/maps/{map}/boundaries.csv",
        full_model="results/regimes/maps/{map}/full_model.csv",
        refined="results/regimes/maps/{map}/refined.csv",
        refined_predicted="results/regimes/maps/{map}/refined_predicted.csv",
        refined_record="results/regimes/maps/{map}/refined.json",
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
        parameters=lambda wc: pipeline_rules.map_figure_parameters(CONFIG, wc.map),
    shell:
        PAPERMILL


rule regime_basins_figure:
    input:
        notebook="notebooks/basins.ipynb",
        library=notebook_sources("notebooks/basins.ipynb"),
        basins=expand(
            "results/regimes/basins/{case}.csv",
            case=pipeline_rules.basin_cases(CONFIG),
        ),
        shares=expand(
            "results/regimes/basins/{case}_shares.csv",
            case=pipeline_rules.basin_cases(CONFIG),
        ),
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
        parameters=lambda wc, input: pipeline_rules.basins_figure_parameters(
            CONFIG, input.basins, input.shares
        ),
    shell:
        PAPERMILL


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
        parameters=lambda wc, input: pipeline_rules.averaged_vs_full_figure_parameters(
            CONFIG, input.series, input.summary
        ),
    shell:
        PAPERMILL


rule regimes:
    input:
        "CLAIMS.md",
        expand(
            "results/notebooks/{nb}.html", nb=pipeline_rules.regime_notebooks(CONFIG)
        ),
