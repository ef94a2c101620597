"""Write paper_figures/MANIFEST.json (rule `manifest`, workflow/rules/provenance.smk)."""

import sys
from pathlib import Path

# this checkout's library, as for the notebooks (common.smk puts src/ on PYTHONPATH)
sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1] / "src"))  # noqa: F821 - injected by Snakemake

from sloshrom.provenance.manifest import build_manifest, write_manifest  # noqa: E402

with open(snakemake.log[0], "w") as log:  # noqa: F821
    m = build_manifest(snakemake.params.entries, snakemake.config, ".")  # noqa: F821
    m["config_files"] = list(snakemake.params.config_files)  # noqa: F821
    write_manifest(m, snakemake.output[0])  # noqa: F821
    print(f"{len(m['files'])} files, commit {m['software']['commit']} dirty={m['software']['dirty']}", file=log)
