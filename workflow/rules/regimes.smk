# Stage "regimes" (issue 5): the paper's regime claims tested on the full model (5)/(8).
#
#   regime maps     results/regimes/maps/<map>/tile_<t>.csv  (one job per tile of lambda columns)
#                   -> points.csv, scores.json; boundaries.csv (analysis), full_model.csv (folds/NS of (8))
#                   -> paper_figures/regime_map_<map>.{png,pdf,csv}   (notebooks/regime_map.ipynb)
#   basins          results/regimes/basins/<case>.csv -> paper_figures/basins.*   (notebooks/basins.ipynb)
#   averaged vs full results/regimes/averaged_vs_full*.csv -> paper_figures/averaged_vs_full.*
#   thresholds, figure cases, convergence check -> results/regimes/*.{json,csv}
#   CLAIMS.md       the claim ledger (sloshrom.studies.claims), from all of the above
#
# Every job gets the config sections it reads as one JSON parameter (a change reruns exactly those
# jobs) and the sloshrom files it imports as inputs (a library change reruns them too). The
# computations live in sloshrom; workflow/scripts/regimes.py only reads and writes files.


wildcard_constraints:
    map="|".join(REG_MAPS),
    tile=r"\d+",
    case="|".join(REG_BASIN_CASES),


rule regime_map_tile:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "tile"),
    output:
        "results/regimes/maps/{map}/tile_{tile}.csv",
    params:
        cmd="tile",
        p=lambda wc: reg_map_params(wc, tile=int(wc.tile), n_tiles=REG["tiles"]),
        inputs="",
    threads: 1
    resources:
        runtime=30,
    log:
        "results/logs/regimes/{map}_tile_{tile}.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_map_merge:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "merge"),
        tiles=expand("results/regimes/maps/{{map}}/tile_{tile}.csv", tile=REG_TILES),
    output:
        "results/regimes/maps/{map}/points.csv",
        "results/regimes/maps/{map}/scores.json",
    params:
        cmd="merge",
        p=lambda wc: reg_map_params(wc),
        inputs=lambda wc, input: " ".join(shlex.quote(f) for f in input.tiles),
    threads: 1
    log:
        "results/logs/regimes/{map}_merge.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_map_boundaries:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "boundaries"),
    output:
        "results/regimes/maps/{map}/boundaries.csv",
    params:
        cmd="boundaries",
        p=lambda wc: reg_params(["boundaries_n_lam"], name=wc.map, map=REG["maps"][wc.map]),
        inputs="",
    threads: 1
    log:
        "results/logs/regimes/{map}_boundaries.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_map_full_model:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "full_model"),
    output:
        "results/regimes/maps/{map}/full_model.csv",
    params:
        cmd="full_model",
        p=lambda wc: reg_params(["full_model"], name=wc.map, map=REG["maps"][wc.map]),
        inputs="",
    threads: 1
    log:
        "results/logs/regimes/{map}_full_model.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_map_figure:
    input:
        notebook="notebooks/regime_map.ipynb",
        library=sloshrom_sources("notebooks/regime_map.ipynb"),
        points="results/regimes/maps/{map}/points.csv",
        scores="results/regimes/maps/{map}/scores.json",
        boundaries="results/regimes/maps/{map}/boundaries.csv",
        full_model="results/regimes/maps/{map}/full_model.csv",
    output:
        png="paper_figures/regime_map_{map}.png",
        pdf="paper_figures/regime_map_{map}.pdf",
        csv="paper_figures/regime_map_{map}.csv",
        notebook="results/notebooks/regime_map_{map}.ipynb",
    params:
        parameters=map_figure_parameters,
    log:
        "results/logs/regime_map_{map}.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        PAPERMILL


rule regime_thresholds:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "thresholds"),
    output:
        "results/regimes/thresholds.json",
    params:
        cmd="thresholds",
        p=reg_params(["maps", "full_model"], ["fig08", "fig13"]),
        inputs="",
    threads: 1
    log:
        "results/logs/regimes/thresholds.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_figure_cases:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "figure_cases"),
    output:
        "results/regimes/figure_cases.csv",
    params:
        cmd="figure_cases",
        p=reg_params([], REG_FIGURE_CASE_SECTIONS),
        inputs="",
    threads: 1
    log:
        "results/logs/regimes/figure_cases.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_basins:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "basins"),
    output:
        "results/regimes/basins/{case}.csv",
        "results/regimes/basins/{case}_shares.csv",
    params:
        cmd="basins",
        p=lambda wc: reg_params(["basins"], ["fig06", "fig11", "fig12"], case=wc.case),
        inputs="",
    threads: 2
    resources:
        runtime=30,
    log:
        "results/logs/regimes/basins_{case}.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_basins_figure:
    input:
        notebook="notebooks/basins.ipynb",
        library=sloshrom_sources("notebooks/basins.ipynb"),
        basins=expand("results/regimes/basins/{case}.csv", case=REG_BASIN_CASES),
        shares=expand("results/regimes/basins/{case}_shares.csv", case=REG_BASIN_CASES),
    output:
        png="paper_figures/basins.png",
        pdf="paper_figures/basins.pdf",
        csv="paper_figures/basins.csv",
        notebook="results/notebooks/basins.ipynb",
    params:
        parameters=lambda wc, input: json.dumps({
            "cases": REG_BASIN_CASES, "basin_csvs": list(input.basins), "share_csvs": list(input.shares),
            "axes": REG["basins"]["axes"], "dpi": config["figure_output"]["dpi"],
            "output_stem": "paper_figures/basins"}, sort_keys=True),
    log:
        "results/logs/basins_figure.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        PAPERMILL


rule regime_averaged_vs_full:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "averaged_vs_full"),
    output:
        "results/regimes/averaged_vs_full.csv",
        "results/regimes/averaged_vs_full_summary.csv",
    params:
        cmd="averaged_vs_full",
        p=reg_params(["averaged_vs_full"], REG_FIGURE_CASE_SECTIONS),
        inputs="",
    threads: 1
    log:
        "results/logs/regimes/averaged_vs_full.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule regime_averaged_vs_full_figure:
    input:
        notebook="notebooks/averaged_vs_full.ipynb",
        library=sloshrom_sources("notebooks/averaged_vs_full.ipynb"),
        series="results/regimes/averaged_vs_full.csv",
        summary="results/regimes/averaged_vs_full_summary.csv",
    output:
        png="paper_figures/averaged_vs_full.png",
        pdf="paper_figures/averaged_vs_full.pdf",
        csv="paper_figures/averaged_vs_full.csv",
        notebook="results/notebooks/averaged_vs_full.ipynb",
    params:
        parameters=lambda wc, input: json.dumps({
            "series_csv": input.series, "summary_csv": input.summary, "dpi": config["figure_output"]["dpi"],
            "output_stem": "paper_figures/averaged_vs_full"}, sort_keys=True),
    log:
        "results/logs/averaged_vs_full_figure.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        PAPERMILL


rule regime_convergence:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "convergence"),
    output:
        "results/regimes/convergence.csv",
    params:
        cmd="convergence",
        p=reg_params(["maps"], n=REG["convergence"]["n"]),
        inputs="",
    threads: 2
    log:
        "results/logs/regimes/convergence.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule claims:
    input:
        script=REG_SCRIPT,
        library=regime_sources(REG_SCRIPT, "claims"),
        results=list(REG_CLAIM_INPUTS.values()),
        figures=REG_EVIDENCE_FIGURES,
    output:
        "CLAIMS.md",
    params:
        cmd="claims",
        p=reg_params(["maps", "basins", "averaged_vs_full", "convergence"],
                     ["fig06", "fig08", "fig10", "fig13"], input_names=list(REG_CLAIM_INPUTS)),
        inputs=" ".join(shlex.quote(f) for f in REG_CLAIM_INPUTS.values()),
    threads: 1
    log:
        "results/logs/regimes/claims.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        REG_SHELL


rule render_regime_notebook:
    input:
        "results/notebooks/{regime_notebook}.ipynb",
    output:
        "results/notebooks/{regime_notebook}.html",
    params:
        outdir=lambda wc, output: os.path.dirname(output[0]),
        name=lambda wc, output: os.path.basename(output[0]),
    wildcard_constraints:
        regime_notebook="|".join(REG_NOTEBOOKS),
    log:
        "results/logs/render_{regime_notebook}.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        NBCONVERT


rule regimes:
    input:
        "CLAIMS.md",
        expand("results/notebooks/{nb}.html", nb=REG_NOTEBOOKS),


ALL_TARGETS.extend(REG_TARGETS)

# provenance (paper_figures/MANIFEST.json): every regime-stage file depends on section `regimes`;
# CLAIMS.md and the basins/averaged-vs-full figures also on the figure sections their jobs read
_REG_CLAIM_SECTIONS = sorted({"regimes", "fig06", "fig08", "fig11", "fig12", "fig13", *REG_FIGURE_CASE_SECTIONS})
MANIFEST_ENTRIES.append({"path": "CLAIMS.md", "notebook": f"{REG_SCRIPT} claims", "sections": _REG_CLAIM_SECTIONS})
MANIFEST_ENTRIES.extend(
    {"path": f"paper_figures/{nb}.{ext}", "notebook": f"notebooks/{'regime_map' if nb.startswith('regime_map') else nb}.ipynb",
     "sections": {"basins": ["regimes", "fig06", "fig11", "fig12", "figure_output"],
                  "averaged_vs_full": sorted({"regimes", "figure_output", *REG_FIGURE_CASE_SECTIONS})}.get(
                      nb, ["regimes", "figure_output"])}
    for nb in REG_NOTEBOOKS
    for ext in ("png", "pdf", "csv")
)
