"""Write paper_figures/MANIFEST.json (rule `manifest`, workflow/rules/provenance.smk)."""
import sys

from sloshrom.provenance import build_manifest, write_manifest

with open(snakemake.log[0], "w") as log:  # noqa: F821 - injected by Snakemake
    sys.stderr = log
    m = build_manifest(snakemake.params.entries, snakemake.config, ".")  # noqa: F821
    m["config_files"] = list(snakemake.params.config_files)  # noqa: F821
    write_manifest(m, snakemake.output[0])  # noqa: F821
    print(f"{len(m['files'])} files, commit {m['software']['commit']} dirty={m['software']['dirty']}", file=log)
