# Overlay merged by tests/test_pipeline.py (snakemake --configfile config.yaml tests/config_ci.yaml).
# Stages put coarse settings for heavy computations here, e.g.
#   regimes:
#     grid: 20
{}
