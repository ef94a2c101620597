# Stage "provenance": paper_figures/MANIFEST.json, the provenance of every output.
#
# For every figure file (FIGURES of figures.smk) and every file another stage lists in
# MANIFEST_ENTRIES (defined in common.smk), the manifest records its sha256, the notebook and the
# config section(s) that made it with a hash of their values, the sloshrom version and git commit
# (dirty flag), Python, packages and platform (sloshrom.provenance). `python -m sloshrom.verify`
# rebuilds into a temporary directory and compares with it.



def manifest_entries(wildcards=None):
    """Figure files plus what the other stages listed; a function, so that stages included after
    this file are seen too (inputs and params are evaluated when the DAG is built)."""
    figures = [
        {"path": f"paper_figures/{fig}.{ext}", "notebook": f"notebooks/{nb}.ipynb", "sections": [fig, "figure_output"]}
        for fig, nb in FIGURES.items()
        for ext in ("png", "pdf", "csv")
    ]
    return figures + MANIFEST_ENTRIES


rule manifest:
    input:
        files=lambda wc: [e["path"] for e in manifest_entries()],
    output:
        "paper_figures/MANIFEST.json",
    params:
        entries=lambda wc: manifest_entries(),
        config_files=[os.path.relpath(f) for f in workflow.configfiles],
    log:
        "results/logs/manifest.log",
    conda:
        "../envs/sloshrom.yaml"
    script:
        "../scripts/manifest.py"


ALL_TARGETS.append("paper_figures/MANIFEST.json")
