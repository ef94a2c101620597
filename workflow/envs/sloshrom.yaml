# Conda environment of every rule (only used with --use-conda; the default run uses the
# project's own venv, in which Snakemake itself runs: `pip install -e ".[all]"`).
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - pip
  - pip:
      - -e ../..[workflow]
