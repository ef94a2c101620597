# Stage "provenance": paper_figures/MANIFEST.json, the provenance of every output.
#
# For every figure file, CLAIMS.md and ERRATA.md (sloshrom.pipeline.rules.manifest_entries: the
# config sections of each are those its jobs declare they read), the manifest records its sha256,
# the notebook and the config section(s) that made it with a hash of their (merged) values, the
# sloshrom version and git commit (dirty flag), Python, packages and platform, and the config as
# Snakemake merged it: the Snakefile's config.yaml, then every --configfile overlay in order (with
# its content), then --config values (sloshrom.provenance.manifest.config_record).
# `python -m sloshrom.provenance.verify` repeats that merge, rebuilds into a temporary directory
# and compares.
from sloshrom.provenance.manifest import workflow_config_record

#: the config sources of this run in Snakemake's merge order (manifest.workflow_config_record)
MANIFEST_CONFIG_FILES = workflow_config_record(workflow, os.getcwd())


rule manifest:
    input:
        files=[e["path"] for e in manifest_entries()],
    output:
        "paper_figures/MANIFEST.json",
    log:
        "results/logs/manifest.log",
    conda:
        "../envs/sloshrom.yaml"
    params:
        entries=manifest_entries(),
        config_files=MANIFEST_CONFIG_FILES,
    script:
        "../scripts/manifest.py"
