# Stage "provenance": paper_figures/MANIFEST.json, the provenance of every output.
#
# For every figure file (FIGURES of figures.smk) and every file another stage lists in
# MANIFEST_ENTRIES (defined in common.smk), the manifest records its sha256, the notebook and the
# config section(s) that made it with a hash of their values, the sloshrom version and git commit
# (dirty flag), Python, packages and platform (sloshrom.provenance.manifest). `python -m sloshrom.provenance.verify`
# rebuilds into a temporary directory and compares with it.


rule manifest:
    input:
        files=lambda wc: [e["path"] for e in manifest_entries()],
    output:
        "paper_figures/MANIFEST.json",
    log:
        "results/logs/manifest.log",
    conda:
        "../envs/sloshrom.yaml"
    params:
        entries=lambda wc: manifest_entries(),
        # the files the config came from: those given on the command line (which replace the
        # Snakefile's `configfile:`), else the Snakefile's
        config_files=list(
            dict.fromkeys(
                os.path.relpath(f)
                for f in (workflow.overwrite_configfiles or workflow.configfiles)
            )
        ),
    script:
        "../scripts/manifest.py"


ALL_TARGETS.append("paper_figures/MANIFEST.json")
