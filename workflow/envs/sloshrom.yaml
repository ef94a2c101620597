# Conda environment of every rule, used only with --use-conda. The default run uses the project's own
# venv, in which Snakemake itself runs (README quick start). Both install exactly requirements.lock;
# the library comes from this checkout's src/ (PYTHONPATH, see common.smk), so it is not installed here.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.lock
