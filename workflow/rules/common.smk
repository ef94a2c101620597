# Shared definitions of the workflow; included first by the Snakefile.
# - validates config.yaml against workflow/schemas/config.schema.yaml before any job is planned;
# - ALL_TARGETS: every rule file appends its final outputs (rule `all` takes them);
# - PAPER_FIGURE_TARGETS: the paper's figures only (rule `paper_figures`).
import sys

from snakemake.utils import validate

#: the Python running Snakemake = the project's venv; papermill and its kernel use it
PYTHON = sys.executable

validate(config, schema="../schemas/config.schema.yaml")

ALL_TARGETS = []
PAPER_FIGURE_TARGETS = []
