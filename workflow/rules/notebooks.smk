# Stage "notebooks": every executed notebook with its verdict (the claims of CLAIMS.md on its figure),
# and its HTML page.
#
#   notebook_verdicts_1, _2   results/notebooks/executed/<notebook>.ipynb (half of them each)
#                             + results/claims.csv -> results/notebooks/<notebook>.ipynb and .html
#
# A figure rule (figures.smk, errata.smk, regimes.smk) executes its notebook into
# results/notebooks/executed/ without the claim ledger, so that `snakemake -c2 paper_figures` needs
# no regime stage. This rule executes again only the notebooks' cells tagged `verdict` (with their
# parameters cells) against the claim table, which rule `claims` writes with CLAIMS.md from the same
# evaluation (sloshrom.pipeline.verdicts): the notebooks and CLAIMS.md cannot disagree. Every other
# cell and output is the figure rule's, and no figure file is touched. Two jobs for all notebooks:
# the claim table is an input of every verdict, so all of them run again whenever it changes, and
# one kernel and one HTML exporter per job serve its notebooks (a job per notebook cost a Python
# start, a kernel start and nbconvert's imports twice per notebook).
# Every figure rule writes its executed notebook to results/notebooks/executed/
# (sloshrom.pipeline.rules.notebook_names lists them); uses FIGURES (figures.smk), module_shell (common.smk).

#: where the figure rules keep the executed notebooks before their verdict
EXECUTED_NOTEBOOKS = pipeline_rules.EXECUTED_NOTEBOOKS

#: the library files the verdict runner imports (rule inputs: a change reruns the verdicts)
NOTEBOOK_VERDICT_SOURCES = dependencies.module_sources(
    ROOT, ["sloshrom.pipeline.verdicts", "sloshrom.studies.claims.table"]
)


#: the notebooks of each verdict job: two jobs, each with one kernel, so that the two cores of
#: `snakemake -c2` share this last stage (nothing else is left to run beside it)
VERDICT_BATCHES = pipeline_rules.verdict_batches(FIGURES, CONFIG)

for _part, _names in enumerate(VERDICT_BATCHES, start=1):

    rule:
        name:
            f"notebook_verdicts_{_part}"
        input:
            notebooks=expand(f"{EXECUTED_NOTEBOOKS}/{{nb}}.ipynb", nb=_names),
            claims="results/claims.csv",
            library=NOTEBOOK_VERDICT_SOURCES,
        output:
            notebooks=expand("results/notebooks/{nb}.ipynb", nb=_names),
            html=expand("results/notebooks/{nb}.html", nb=_names),
        log:
            f"results/logs/notebook_verdicts_{_part}.log",
        conda:
            "../envs/sloshrom.yaml"
        params:
            names=_names,
        shell:
            module_shell(
                "sloshrom.pipeline.verdicts",
                f"--claims {{input.claims:q}} --executed {EXECUTED_NOTEBOOKS} "
                "--output-dir results/notebooks {params.names:q}",
            )
