# Quick mode: coarse grids and short horizons, merged onto config.yaml by
#   snakemake -c2 --configfile workflow/configs/quick.yaml
# Snakemake merges a --configfile into config.yaml key by key (the overlay's value wins); it does not
# replace it, so this file holds only what it coarsens and every other value stays the paper's. The
# outputs go where the canonical ones go; `snakemake -c2` without this overlay rebuilds exactly the
# outputs it changed. `snakemake -c2 publish` refuses a build made with it.
regimes:
  tiles: 1                  # NUM: one job per map (config.yaml 8): fewer process start-ups
  maps:
    fig8_set:
      n_lam: 16             # NUM: config.yaml 100
      n_A: 16               # NUM: config.yaml 100
    smr_set:
      n_lam: 16             # NUM: config.yaml 100
      n_A: 16               # NUM: config.yaml 100
    softening:
      n_lam: 8              # NUM: config.yaml 30
      n_A: 8                # NUM: config.yaml 30
  basins:
    n: 16                   # NUM: 16 x 16 initial states (config.yaml 100)
  convergence:
    n: 4                    # NUM: 4 x 4 points of each map (config.yaml 25)
  boundaries_n_lam: 40      # NUM: config.yaml 200
fig15c:
  periods: 400              # NUM: config.yaml 2000
atlas:
  full_model: false         # the atlas without the full model's continued curves (config.yaml true)
