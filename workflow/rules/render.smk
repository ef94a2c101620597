# Rule render_notebook: every executed notebook of every stage (results/notebooks/<name>.ipynb,
# written by the figure, regimes and errata rules) rendered to HTML for reading.


rule render_notebook:
    input:
        "results/notebooks/{notebook}.ipynb",
    output:
        "results/notebooks/{notebook}.html",
    log:
        "results/logs/render_{notebook}.log",
    wildcard_constraints:
        notebook=r"[A-Za-z0-9_]+",
    conda:
        "../envs/sloshrom.yaml"
    params:
        outdir=lambda wc, output: os.path.dirname(output[0]),
        name=lambda wc, output: os.path.basename(output[0]),
    shell:
        NBCONVERT
