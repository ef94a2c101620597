# Overlay of the fault scenarios (tests/test_faults.py), merged onto config.yaml by
#   snakemake --configfile tests/configs/mini.yaml
# Coarse samples of two cheap figures, so that each scenario's build takes seconds; every other
# section keeps config.yaml's values.
fig02:
  n_points: 40              # NUM: samples of h/R (config.yaml: 400)
fig05:
  n_grid: 41                # NUM: grid points per axis (config.yaml: 201)
