# Stage "errata" (issue 4): ERRATA.md generated from the machine-checked derivation, and the
# figure comparing printed (or leading-order) forms with the derived ones.
#
#   rule errata              ERRATA.md  (python -m sloshrom.derivation.errata)
#   rule errata_comparison   paper_figures/errata_comparison.{png,pdf,csv}  (notebooks/errata_comparison.ipynb)
#
# Both read config section `errata` (ERRATA.md also the Fig. 5 grid, config `fig05`, for the effect
# of (18)) as one JSON parameter, and take the sloshrom files they import as inputs, so that a
# change of the derivation, the comparison or the library rebuilds them. The sympy derivation is
# cached under results/.derivation_cache (keyed by a hash of its sources).


# Inputs: the sloshrom files the generator imports, transitively (helpers of common.smk).
_todo, ERRATA_MODULES = {"sloshrom.derivation.errata"}, set()
while _todo:
    _mod = _todo.pop()
    if _mod not in ERRATA_MODULES and _mod != "sloshrom":
        ERRATA_MODULES.add(_mod)
        _todo |= _module_imports(_mod) - ERRATA_MODULES
ERRATA_SOURCES = sorted(str(_module_file(m).relative_to(workflow.basedir)) for m in ERRATA_MODULES)

#: the table's parameters: section errata without the figure grids, plus the Fig. 5 grid
ERRATA_PARAMETERS = json.dumps({**{key: val for key, val in config["errata"].items() if key != "figure"},
                                "fig05": config["fig05"]}, sort_keys=True)

#: papermill parameters of the comparison figure: the grids, the parameter sets, dpi, output stem
ERRATA_FIGURE_PARAMETERS = json.dumps({**config["errata"]["figure"],
                                       "parameter_sets": config["errata"]["parameter_sets"],
                                       "dpi": config["figure_output"]["dpi"],
                                       "output_stem": "paper_figures/errata_comparison"}, sort_keys=True)


rule errata:
    input:
        library=ERRATA_SOURCES,
    output:
        "ERRATA.md",
    params:
        parameters=ERRATA_PARAMETERS,
    log:
        "results/logs/errata.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        f"{NOTEBOOK_ENV} {shlex.quote(PYTHON)} -m sloshrom.derivation.errata --parameters {{params.parameters:q}} "
        "--output {output:q} > {log:q} 2>&1"


rule errata_comparison:
    input:
        notebook="notebooks/errata_comparison.ipynb",
        library=sloshrom_sources("notebooks/errata_comparison.ipynb"),
    output:
        png=report("paper_figures/errata_comparison.png", caption="../report/errata_comparison.rst",
                   category="Errata"),
        pdf="paper_figures/errata_comparison.pdf",
        csv="paper_figures/errata_comparison.csv",
        notebook="results/notebooks/errata_comparison.ipynb",
    params:
        parameters=ERRATA_FIGURE_PARAMETERS,
    log:
        "results/logs/errata_comparison.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        PAPERMILL


rule render_errata_notebook:
    input:
        "results/notebooks/errata_comparison.ipynb",
    output:
        "results/notebooks/errata_comparison.html",
    params:
        outdir=lambda wc, output: os.path.dirname(output[0]),
        name=lambda wc, output: os.path.basename(output[0]),
    log:
        "results/logs/render_errata_comparison.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        NBCONVERT


ALL_TARGETS.extend(["ERRATA.md", "paper_figures/errata_comparison.png", "paper_figures/errata_comparison.pdf",
                    "paper_figures/errata_comparison.csv", "results/notebooks/errata_comparison.html"])
# provenance (paper_figures/MANIFEST.json): what made each file, from which config sections
MANIFEST_ENTRIES.append({"path": "ERRATA.md", "notebook": "python -m sloshrom.derivation.errata",
                         "sections": ["errata", "fig05"]})
MANIFEST_ENTRIES.extend({"path": f"paper_figures/errata_comparison.{ext}", "notebook": "notebooks/errata_comparison.ipynb",
                         "sections": ["errata", "figure_output"]} for ext in ("png", "pdf", "csv"))
