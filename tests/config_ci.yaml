# Overlay merged by tests/workflow/test_pipeline.py (snakemake --configfile config.yaml tests/config_ci.yaml).
# Stages put coarse settings for heavy computations here, e.g.
#   regimes:
#     grid: 20
regimes:                    # coarse grids and short horizons (the full ones: config.yaml)
  horizon: {transient: 200, window: 200, tol: 1.0e-9, extensions: 1}
  tiles: 2
  boundaries_n_lam: 20
  full_model: {ds_max: 0.03, xtol: 0.01}
  maps:
    fig8_set: {n_lam: 8, n_A: 8}
    smr_set: {n_lam: 8, n_A: 8}
    softening: {n_lam: 4, n_A: 4}
  basins: {n: 6}
  averaged_vs_full: {periods: 200}
  convergence: {n: 4}
