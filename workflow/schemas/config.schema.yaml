$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  config.yaml of sloshrom. One strictly validated top-level section per figure (figNN), the
  sections of the other stages (errata, regimes) and the paper's parameter sets (parameter_sets),
  each described by its own property below. No other section and, inside a section, no other key
  is allowed; every key is required, except that a section (or a nested mapping) stating
  `parameter_set: <name>` takes the values of that set that it defines (eps, k, sigma, beta).
  sloshrom.pipeline.config checks that every named set exists and validates the config again
  with the sets filled in. Every section is required. Names chosen in the config (parameter sets,
  regime maps, atlas panels, errata and validation sets) become parts of output paths and
  wildcards: each must match $defs/name (propertyNames), so that no name can lead outside the
  checkout. `x-compare` (checked by sloshrom.pipeline.config, not by JSON Schema): [lhs, op, rhs,
  why] with op <, <= or divides, paths relative to the mapping (/-separated, * for every key or
  item) - the ranges and divisibilities that one key alone cannot state. NaN and infinities are
  refused everywhere, and an integer is an int (300, not 300.0). Every size (grid points, samples,
  periods, steps, states, list lengths, numbers of maps or sets) has a `maximum` (maxItems,
  maxProperties), each justified in its description by the memory or time it costs, estimated from
  the code: float64 = 8 bytes; RK4 of (5) at 77 ns per step (one trajectory, measured) or 5.3 us per
  trajectory-period at 128 steps (ensemble, sloshrom.studies.regime_maps); 8 ms per regime-map point
  (regime_maps.SECONDS_PER_POINT); 32 us per point of the Fig. 5 maps (measured). Each maximum is at
  least 4x the canonical value. A maximum bounds one factor; a product of several (a regime tile:
  points x initial states x horizon) is estimated again, and refused if its table cannot fit in
  memory, by the job itself (regime_maps.tile_cost).
type: object
additionalProperties: false
# and the optional stage sweep's section (workflow/rules/sweep.smk), required as every section is
allOf: [{required: [sweep]}]
required: [parameter_sets, figure_output, fig02, fig04, fig05, fig06, fig07, fig08, fig09, fig10, fig11, fig12,
           fig13, fig14d, fig15c, atlas, regimes, errata, tank, validation]

$defs:
  sweep_size:
    description: "one grid of the sweep over (sigma, beta): its columns, rows and jobs"
    type: object
    additionalProperties: false
    required: [n_sigma, n_beta, tiles]
    properties:
      n_sigma: {$ref: "#/$defs/count", maximum: 4800, description: "sigma columns; at most 4800 (4x): 4800 x 4800 points x 8 ms = 51 core-hours; a tile's table is refused by the job if it cannot fit in memory (tile_cost)"}
      n_beta: {$ref: "#/$defs/count", maximum: 4800, description: "beta rows; at most 4800 (4x), see n_sigma"}
      tiles: {type: integer, minimum: 1, maximum: 1000, description: "jobs of the sweep; at most 1000 (10x): one Snakemake job and one SLURM submission each"}
  name:
    description: "a name that becomes part of output paths and wildcards: a letter, then letters, digits or _"
    type: string
    pattern: "^[A-Za-z][A-Za-z0-9_]*$"
    maxLength: 64
  eps:
    description: "epsilon = m/M, eq. (6): 0 < eps < 1"
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
  k:
    description: "k, cubic coupling stiffness, eq. (6); k != 0 is checked by the library where needed"
    type: number
  sigma:
    description: "sigma, detuning, eq. (6)"
    type: number
  beta:
    description: "beta >= 0, linear coupling stiffness, eq. (6)"
    type: number
    minimum: 0
  lam:
    description: "lambda >= 0, damping, eq. (6)"
    type: number
    minimum: 0
  A:
    description: "A >= 0, forcing amplitude, eq. (6)"
    type: number
    minimum: 0
  positive:
    type: number
    exclusiveMinimum: 0
  count:
    type: integer
    minimum: 2
  y0:
    description: "[u0, v0, du0/dtau, dv0/dtau], initial state of (5)"
    type: array
    items: {type: number}
    minItems: 4
    maxItems: 4
  parameter_set:
    description: "name of a set of section parameter_sets whose values (eps, k, sigma, beta) the mapping takes"
    type: string
    pattern: "^[A-Za-z][A-Za-z0-9_]*$"
    maxLength: 64
  parameter_values:
    description: "a parameter set of the paper: eps, k, sigma, beta (and optionally lam, A)"
    type: object
    additionalProperties: false
    required: [eps, k, sigma, beta]
    properties:
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      sigma: {$ref: "#/$defs/sigma"}
      beta: {$ref: "#/$defs/beta"}
      lam: {$ref: "#/$defs/lam"}
      A: {$ref: "#/$defs/A"}
  levels:
    description: "isoline levels; at most 16 (one contour pass each over the grid; the figures style 3)"
    type: array
    items: {type: number, exclusiveMinimum: 0}
    minItems: 1
    maxItems: 16
  time_history:
    description: "a time-history figure of the full model (5)/(8)"
    type: object
    additionalProperties: false
    required: [lam, A, y0, periods, steps_per_period, samples_per_period, slow_samples_per_period]
    if: {not: {required: [parameter_set]}}
    then: {required: [eps, k, sigma, beta]}
    x-compare:
      - [samples_per_period, divides, steps_per_period, "every kept sample is an RK4 step, sloshrom.full.simulation"]
      - [slow_samples_per_period, divides, samples_per_period, "the period means are taken over whole samples, sloshrom.figures.time_history"]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      sigma: {$ref: "#/$defs/sigma"}
      beta: {$ref: "#/$defs/beta"}
      lam: {$ref: "#/$defs/lam"}
      A: {$ref: "#/$defs/A"}
      y0: {$ref: "#/$defs/y0"}
      periods: {type: integer, minimum: 10, maximum: 50000, description: "forcing periods integrated; at most 50000 (25x the canonical 2000): 50000 x 1024 steps x 77 ns = 4 s of RK4, 50000 x 64 samples x 4 float64 = 0.1 GB of samples"}
      steps_per_period: {type: integer, minimum: 16, maximum: 1024, description: "RK4 steps per forcing period; at most 1024 (8x the canonical 128): the time is periods x steps x 77 ns"}
      samples_per_period: {type: integer, minimum: 1, maximum: 64, description: "samples of w kept per forcing period; at most 64: periods x 64 x 32 bytes (0.1 GB at 50000 periods), written to the CSV"}
      slow_samples_per_period: {type: integer, minimum: 1, maximum: 64, description: "samples of the period means kept per period; at most 64, as samples_per_period, which it divides"}

properties:
  parameter_sets:
    type: object
    minProperties: 1
    additionalProperties: false
    propertyNames: {$ref: "#/$defs/name"}
    maxProperties: 64
    description: "the paper's parameter sets, named (at most 64: each is a few numbers; every section may name one)"
    patternProperties:
      "^[A-Za-z][A-Za-z0-9_]*$": {$ref: "#/$defs/parameter_values"}

  figure_output:
    type: object
    additionalProperties: false
    required: [dpi]
    properties:
      dpi: {type: integer, minimum: 200, maximum: 1200, description: "PNG resolution"}

  fig02:
    type: object
    additionalProperties: false
    required: [h_over_R_min, h_over_R_max, n_points, n_modes_sum]
    x-compare: [[h_over_R_min, "<", h_over_R_max, "the h/R axis drawn"]]
    properties:
      h_over_R_min: {$ref: "#/$defs/positive"}
      h_over_R_max: {$ref: "#/$defs/positive"}
      n_points: {$ref: "#/$defs/count", maximum: 4000, description: "samples of h/R; at most 4000 (10x): the n_modes_sum x n_points float64 mode table is 20000 x 4000 x 8 bytes = 0.64 GB at both maxima"}
      n_modes_sum: {type: integer, minimum: 4, maximum: 20000, description: "modes summed; at most 20000 (10x): see n_points"}

  fig04:
    type: object
    additionalProperties: false
    required: [A_max, lam_max, n_lam, lam_min, h_max, cusp_margin, tol_digits]
    if: {not: {required: [parameter_set]}}
    then: {required: [eps, k, beta, sigma]}
    x-compare: [[lam_min, "<", lam_max, "the lambda range of the fold curve"]]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      beta: {$ref: "#/$defs/beta"}
      sigma: {$ref: "#/$defs/sigma"}
      A_max: {$ref: "#/$defs/positive"}
      lam_max: {$ref: "#/$defs/positive"}
      n_lam: {$ref: "#/$defs/count", maximum: 3000, description: "dampings compared with (16); at most 3000 (10x): one closed-form check each (milliseconds)"}
      lam_min: {$ref: "#/$defs/positive"}
      h_max: {$ref: "#/$defs/positive"}
      cusp_margin: {$ref: "#/$defs/positive"}
      tol_digits: {type: integer, minimum: 1, maximum: 15}

  fig05:
    type: object
    additionalProperties: false
    required: [levels_A, levels_lambda, sigma_min, sigma_max, beta_bar_min, beta_bar_max, n_grid]
    if: {not: {required: [parameter_set]}}
    then: {required: [k, eps]}
    x-compare:
      - [sigma_min, "<", sigma_max, "the sigma axis of the isoclines"]
      - [beta_bar_min, "<", beta_bar_max, "the beta_bar axis of the isoclines"]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      k: {$ref: "#/$defs/k"}
      eps: {$ref: "#/$defs/eps"}
      levels_A: {$ref: "#/$defs/levels"}
      levels_lambda: {$ref: "#/$defs/levels"}
      sigma_min: {type: number}
      sigma_max: {type: number}
      beta_bar_min: {type: number, minimum: 0}
      beta_bar_max: {type: number, exclusiveMinimum: 0}
      n_grid: {$ref: "#/$defs/count", maximum: 2000, description: "grid points per axis; at most 2000 (10x): two maps of n_grid^2 points at 32 us each (2000^2 -> 130 s), and a few n_grid^2 float64 arrays (notebook, ERRATA.md) of 32 MB each"}

  fig06:
    type: object
    additionalProperties: false
    required: [betas, beta_points, A_points, lam_points, lam_min, lam_max, n_lam, grid_points, A_box, h_max, tol_digits]
    if: {not: {required: [parameter_set]}}
    then: {required: [eps, k, sigma]}
    x-compare: [[lam_min, "<", lam_max, "the lambda range of the loci"]]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      sigma: {$ref: "#/$defs/sigma"}
      betas: {type: array, items: {$ref: "#/$defs/beta"}, minItems: 1, maxItems: 16, description: "at most 16 loci (one continuation each)"}
      beta_points: {$ref: "#/$defs/beta"}
      A_points: {type: array, items: {$ref: "#/$defs/A"}, minItems: 1, maxItems: 16, description: "at most 16 marked points (one root search each)"}
      lam_points: {$ref: "#/$defs/lam"}
      lam_min: {$ref: "#/$defs/positive"}
      lam_max: {$ref: "#/$defs/positive"}
      n_lam: {$ref: "#/$defs/count", maximum: 1000, description: "dampings per locus; at most 1000 (16x): one closed-form check each"}
      grid_points: {type: integer, minimum: 100, maximum: 100000, description: "branch grid of the root search; at most 100000 (100x): a few float64 arrays of 0.8 MB"}
      A_box: {$ref: "#/$defs/positive"}
      h_max: {$ref: "#/$defs/positive"}
      tol_digits: {type: integer, minimum: 1, maximum: 15}

  fig07:
    type: object
    additionalProperties: false
    required: [levels, sigma_min, sigma_max, beta_bar_min, beta_bar_max, n_grid, point_sigma, point_beta_bar]
    if: {not: {required: [parameter_set]}}
    then: {required: [eps, k]}
    x-compare:
      - [sigma_min, "<", sigma_max, "the sigma axis of the isoclines"]
      - [beta_bar_min, "<", beta_bar_max, "the beta_bar axis of the isoclines"]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      levels: {$ref: "#/$defs/levels"}
      sigma_min: {type: number}
      sigma_max: {type: number}
      beta_bar_min: {type: number, minimum: 0}
      beta_bar_max: {type: number, exclusiveMinimum: 0}
      n_grid: {$ref: "#/$defs/count", maximum: 2000, description: "grid points per axis; at most 2000 (10x): n_grid^2 points at 19 us each (2000^2 -> 80 s), one n_grid^2 float64 map of 32 MB"}
      point_sigma: {$ref: "#/$defs/sigma"}
      point_beta_bar: {type: number, minimum: 0}

  fig08:
    type: object
    additionalProperties: false
    required: [lams, N_max, A_max, n_points, lam_max_curves, tol_digits]
    if: {not: {required: [parameter_set]}}
    then: {required: [eps, k, sigma, beta]}
    x-compare: [["lams/*", "<", lam_max_curves, "the continuation in lambda reaches beyond every panel's damping"]]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      sigma: {$ref: "#/$defs/sigma"}
      beta: {$ref: "#/$defs/beta"}
      lams: {type: array, items: {$ref: "#/$defs/lam"}, minItems: 3, maxItems: 3}
      N_max: {$ref: "#/$defs/positive"}
      A_max: {$ref: "#/$defs/positive"}
      n_points: {$ref: "#/$defs/count", maximum: 30000, description: "samples of N0; at most 30000 (10x): closed-form branch, a few float64 arrays of 0.24 MB per panel"}
      lam_max_curves: {$ref: "#/$defs/positive"}
      tol_digits: {type: integer, minimum: 1, maximum: 15}

  fig09:
    type: object
    additionalProperties: false
    required: [lam, N_max, n_points]
    if: {not: {required: [parameter_set]}}
    then: {required: [k]}
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      k: {$ref: "#/$defs/k"}
      lam: {$ref: "#/$defs/lam"}
      N_max: {$ref: "#/$defs/positive"}
      n_points: {$ref: "#/$defs/count", maximum: 100000, description: "samples of N; at most 100000 (100x): closed-form SIM (31), 0.8 MB per float64 array"}

  fig10: {$ref: "#/$defs/time_history"}
  fig11:
    type: object
    additionalProperties: false
    required: [lam, A, y0_a, y0_b, periods, steps_per_period, samples_per_period, slow_samples_per_period]
    if: {not: {required: [parameter_set]}}
    then: {required: [eps, k, sigma, beta]}
    x-compare:
      - [samples_per_period, divides, steps_per_period, "every kept sample is an RK4 step, sloshrom.full.simulation"]
      - [slow_samples_per_period, divides, samples_per_period, "the period means are taken over whole samples, sloshrom.figures.time_history"]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      sigma: {$ref: "#/$defs/sigma"}
      beta: {$ref: "#/$defs/beta"}
      lam: {$ref: "#/$defs/lam"}
      A: {$ref: "#/$defs/A"}
      y0_a: {$ref: "#/$defs/y0"}
      y0_b: {$ref: "#/$defs/y0"}
      periods: {type: integer, minimum: 10, maximum: 50000, description: "forcing periods integrated; at most 50000 (25x the canonical 2000): 50000 x 1024 steps x 77 ns = 4 s of RK4, 50000 x 64 samples x 4 float64 = 0.1 GB of samples"}
      steps_per_period: {type: integer, minimum: 16, maximum: 1024, description: "RK4 steps per forcing period; at most 1024 (8x the canonical 128): the time is periods x steps x 77 ns"}
      samples_per_period: {type: integer, minimum: 1, maximum: 64, description: "samples of w kept per forcing period; at most 64: periods x 64 x 32 bytes (0.1 GB at 50000 periods), written to the CSV"}
      slow_samples_per_period: {type: integer, minimum: 1, maximum: 64, description: "samples of the period means kept per period; at most 64, as samples_per_period, which it divides"}
  fig12: {$ref: "#/$defs/time_history"}
  fig13: {$ref: "#/$defs/time_history"}
  fig14d: {$ref: "#/$defs/time_history"}
  fig15c: {$ref: "#/$defs/time_history"}

  atlas:
    description: >
      The bifurcation atlas of (11) (rule atlas, notebooks/atlas_bifurcations.ipynb; not a figure of the paper):
      one (lambda, A) panel per entry of panels, each naming a parameter set.
    type: object
    additionalProperties: false
    required: [panels, lam_min, h_max, n_lam_smr, full_model, full_lam_min, full_ds_max, tol_digits]
    x-compare:
      - [lam_min, "<", "panels/*/lam_max", "the lambda range of each panel's continuation"]
      - [full_lam_min, "<", "panels/*/lam_max", "the lambda range of each panel's full-model curves"]
    properties:
      panels:
        type: object
        minProperties: 1
        maxProperties: 26
        additionalProperties: false
        propertyNames: {$ref: "#/$defs/name"}
        patternProperties:
          "^[a-z]$":
            type: object
            additionalProperties: false
            required: [lam_max, A_max, zoom]
            if: {not: {required: [parameter_set]}}
            then: {required: [eps, k, sigma, beta]}
            properties:
              parameter_set: {$ref: "#/$defs/parameter_set"}
              eps: {$ref: "#/$defs/eps"}
              k: {$ref: "#/$defs/k"}
              sigma: {$ref: "#/$defs/sigma"}
              beta: {$ref: "#/$defs/beta"}
              lam_max: {$ref: "#/$defs/positive"}
              A_max: {$ref: "#/$defs/positive"}
              zoom:
                description: "inset [lam_lo, lam_hi, A_lo, A_hi], or [] for none"
                type: array
                x-compare: [["0", "<", "1", "lam_lo < lam_hi"], ["2", "<", "3", "A_lo < A_hi"]]
                items: {type: number, minimum: 0}
                anyOf: [{maxItems: 0}, {minItems: 4, maxItems: 4}]
      lam_min: {$ref: "#/$defs/positive"}
      h_max: {$ref: "#/$defs/positive"}
      n_lam_smr: {$ref: "#/$defs/count", maximum: 10000, description: "lambda samples of (45); at most 10000 (33x): closed form, 80 kB per panel"}
      full_model: {type: boolean}
      full_lam_min: {$ref: "#/$defs/positive"}
      full_ds_max: {$ref: "#/$defs/positive"}
      tol_digits: {type: integer, minimum: 1, maximum: 15}

  regimes:
    description: "regime maps, basins, averaged-vs-full, CLAIMS.md (workflow/rules/regimes.smk)"
    type: object
    additionalProperties: false
    required: [steps_per_period, horizon, thresholds, initial_states, state_tol, tiles, boundaries_n_lam,
               full_model, maps, basins, averaged_vs_full, convergence]
    x-compare: [[tiles, "<=", "maps/*/n_lam", "each tile of a map holds at least one lambda column"]]
    properties:
      steps_per_period: {type: integer, minimum: 16, maximum: 1024, description: "RK4 steps per forcing period; at most 1024 (8x the canonical 128): the time of every map, basin and check grows with it (5.3 us per trajectory-period at 128)"}
      horizon:
        type: object
        additionalProperties: false
        required: [transient, window, tol, extensions]
        properties:
          transient: {type: integer, minimum: 0, maximum: 10000, description: "periods discarded; at most 10000 (16x): with window and extensions at their maxima a trajectory runs 20000 x 11 periods x 5.3 us = 1.2 s"}
          window: {type: integer, minimum: 8, maximum: 10000, description: "periods of statistics; at most 10000 (16x), see transient"}
          tol: {$ref: "#/$defs/positive"}
          extensions: {type: integer, minimum: 0, maximum: 10, description: "reruns of an unsettled window; at most 10 (5x): each reruns transient + window"}
      thresholds:
        type: object
        additionalProperties: false
        required: [periodic_depth, decaying_depth, decay_ratio, settle_ratio, smr_depth, smr_slope_ratio,
                   min_cycles, max_period_cv, max_peak_cv, chaos_lle]
        properties:
          periodic_depth: {$ref: "#/$defs/positive"}
          decaying_depth: {$ref: "#/$defs/positive"}
          decay_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
          settle_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
          smr_depth: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          smr_slope_ratio: {$ref: "#/$defs/positive"}
          min_cycles: {type: integer, minimum: 1, maximum: 1000, description: "cycles a regular modulation shows; at most 1000: a window of at most 10000 periods holds no more cycles of 10 periods or more"}
          max_period_cv: {$ref: "#/$defs/positive"}
          max_peak_cv: {$ref: "#/$defs/positive"}
          chaos_lle: {$ref: "#/$defs/positive"}
      initial_states:
        type: object
        additionalProperties: false
        required: [n_random, seed, box, fixed_points]
        properties:
          n_random: {type: integer, minimum: 0, maximum: 16, description: "random states per point; at most 16 (8x): a point runs 1 + n_random + 6 trajectories, its table rows 480 bytes each"}
          seed: {type: integer, minimum: 0, maximum: 9223372036854775807, description: "not a size; at most 2^63 - 1, an int64 as numpy and the JSON readers of the notebooks hold it"}
          box: {type: array, items: {type: number, minimum: 0}, minItems: 4, maxItems: 4}
          fixed_points: {type: boolean}
      state_tol: {$ref: "#/$defs/positive"}
      attraction_balls: {type: boolean}
      tiles: {type: integer, minimum: 1, maximum: 256, description: "Snakemake jobs per map; at most 256 (32x): each job starts a Python process (seconds) and writes a table"}
      boundaries_n_lam: {$ref: "#/$defs/count", maximum: 5000, description: "lambda samples of the analytic curves; at most 5000 (25x): closed forms and one continuation, kB of float64"}
      full_model:
        type: object
        additionalProperties: false
        required: [ds_max, xtol, lam_min, lam_max]
        x-compare: [[lam_min, "<", lam_max, "the lambda range of the full model's NS curve"]]
        properties:
          ds_max: {$ref: "#/$defs/positive"}
          xtol: {$ref: "#/$defs/positive"}
          lam_min: {$ref: "#/$defs/positive"}
          lam_max: {$ref: "#/$defs/positive"}
      maps:
        type: object
        minProperties: 1
        maxProperties: 16
        description: "regime maps, named; at most 16, each a full map of n_lam x n_A points x 8 ms (100 x 100: 80 core-seconds; 400 x 400: 21 core-minutes)"
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [lam_min, lam_max, n_lam, A_min, A_max, n_A, refine_levels]
          if: {not: {required: [parameter_set]}}
          then: {required: [eps, k, sigma, beta]}
          x-compare:
            - [lam_min, "<", lam_max, "the lambda axis of the map"]
            - [A_min, "<", A_max, "the A axis of the map"]
          properties:
            parameter_set: {$ref: "#/$defs/parameter_set"}
            eps: {$ref: "#/$defs/eps"}
            k: {$ref: "#/$defs/k"}
            sigma: {$ref: "#/$defs/sigma"}
            beta: {$ref: "#/$defs/beta"}
            lam_min: {$ref: "#/$defs/lam"}
            lam_max: {$ref: "#/$defs/positive"}
            n_lam: {$ref: "#/$defs/count", maximum: 400, description: "lambda columns; at most 400 (4x): 400 x 400 points x 8 ms = 21 core-minutes; x 9 trajectories x 480 bytes x 3 copies = 2 GB of table in a single tile (tile_cost refuses a tile that cannot fit)"}
            A_min: {$ref: "#/$defs/A"}
            A_max: {$ref: "#/$defs/positive"}
            n_A: {$ref: "#/$defs/count", maximum: 400, description: "A rows; at most 400 (4x), see n_lam"}
            refine_levels: {type: integer, minimum: 0, maximum: 4, description: "halvings of the spacing of the drawn, refined map; at most 4 (16x finer): a 400 x 400 map's fine grid then has 6385 x 6385 nodes, 41 M labels of 8 bytes in each of the few images the refinement holds (0.3 GB each), and the nodes computed grow with the boundaries' length, about 2x per level"}
      basins:
        type: object
        additionalProperties: false
        required: [axes, x_range, y_range, fixed, n, smr_coexistence]
        x-compare:
          - ["x_range/0", "<", "x_range/1", "the first axis of the plane of initial states"]
          - ["y_range/0", "<", "y_range/1", "the second axis of the plane of initial states"]
        properties:
          axes:
            type: array
            items: {enum: [u0, v0, du0, dv0]}
            minItems: 2
            maxItems: 2
          x_range: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
          y_range: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
          fixed: {$ref: "#/$defs/y0"}
          n: {$ref: "#/$defs/count", maximum: 400, description: "n x n initial states per case; at most 400 (4x): 160000 trajectories x 1200 periods x 5.3 us = 17 core-minutes per case, a table of 0.2 GB"}
          smr_coexistence:
            type: object
            additionalProperties: false
            required: [lam, A]
            if: {not: {required: [parameter_set]}}
            then: {required: [eps, k, sigma, beta]}
            properties:
              parameter_set: {$ref: "#/$defs/parameter_set"}
              eps: {$ref: "#/$defs/eps"}
              k: {$ref: "#/$defs/k"}
              sigma: {$ref: "#/$defs/sigma"}
              beta: {$ref: "#/$defs/beta"}
              lam: {$ref: "#/$defs/lam"}
              A: {$ref: "#/$defs/A"}
      averaged_vs_full:
        type: object
        additionalProperties: false
        required: [periods, part_tol, persist, l2_tol, period_tol, settle_tol, stationary_tol]
        properties:
          periods: {type: integer, minimum: 4, maximum: 50000, description: "forcing periods; the criterion needs a few; at most 50000 (50x), as the time histories' periods: seconds of RK4 and 0.1 GB of samples per case"}
          part_tol: {$ref: "#/$defs/positive"}
          persist: {type: integer, minimum: 1, maximum: 50000, description: "consecutive periods; at most 50000, the most periods integrated"}
          l2_tol: {type: number, exclusiveMinimum: 0, maximum: 1, description: "relative L2 error of the envelope"}
          period_tol: {type: number, exclusiveMinimum: 0, maximum: 1, description: "relative modulation-period error"}
          settle_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "transient band widening x rms"}
          stationary_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "relative range of a stationary envelope"}
      convergence:
        type: object
        additionalProperties: false
        required: [n]
        properties:
          n: {$ref: "#/$defs/count", maximum: 100, description: "n x n points of each map set; at most 100 (4x): 10000 points x 3 sets x 2 variants (each 2x the cost) x 2 x 8 ms = 16 core-minutes"}

  errata:
    description: >
      ERRATA.md (rule errata) and the errata comparison figure (rule errata_comparison): printed
      against derived forms at these parameter sets (workflow/rules/errata.smk).
    type: object
    additionalProperties: false
    required: [parameter_sets, softening_beta_bar, small_beta_bar, figure]
    properties:
      parameter_sets:
        type: object
        additionalProperties: false
        maxProperties: 64
        propertyNames: {$ref: "#/$defs/name"}
        required: [fig6_8, fig8c, fig13, sn_negative_base]
        patternProperties:
          "^[A-Za-z][A-Za-z0-9_]*$":
            type: object
            additionalProperties: false
            required: [lam, A]
            if: {not: {required: [parameter_set]}}
            then: {required: [eps, k, sigma, beta]}
            properties:
              parameter_set: {$ref: "#/$defs/parameter_set"}
              eps: {$ref: "#/$defs/eps"}
              k: {$ref: "#/$defs/k"}
              sigma: {$ref: "#/$defs/sigma"}
              beta: {$ref: "#/$defs/beta"}
              lam: {$ref: "#/$defs/lam"}
              A: {$ref: "#/$defs/A"}
      softening_beta_bar:
        description: "beta_bar > 1 at which the k < 0 region stated after (20) is compared"
        type: number
        exclusiveMinimum: 1
      small_beta_bar:
        description: "0 < beta_bar < 1 at which the regions stated after (20) are compared (claim SN3)"
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
      figure:
        type: object
        additionalProperties: false
        required: [lam_min, lam_max, n_lam, N_max, n_N, sim_sets, smr_sets, A_min, A_max, n_A, sn_beta_bar,
                   sigma_min, sigma_max, n_sigma]
        x-compare:
          - [lam_min, "<", lam_max, "the lambda axis of panels a and d"]
          - [A_min, "<", A_max, "the A axis of panel e"]
          - [sigma_min, "<", sigma_max, "the sigma axis of panel f"]
        properties:
          lam_min: {$ref: "#/$defs/positive"}
          lam_max: {$ref: "#/$defs/positive"}
          n_lam: {$ref: "#/$defs/count", maximum: 5000, description: "lambda samples; at most 5000 (20x): closed forms per sample, kB of float64"}
          N_max: {$ref: "#/$defs/positive"}
          n_N: {$ref: "#/$defs/count", maximum: 20000, description: "N samples; at most 20000 (33x): closed-form SIM, 160 kB per float64 array"}
          sim_sets:
            type: array
            items: {enum: [fig6_8, fig8c, fig13, sn_negative_base]}
            minItems: 2
            maxItems: 2
          smr_sets:
            type: array
            items: {enum: [fig6_8, fig8c, fig13, sn_negative_base]}
            minItems: 1
            maxItems: 8
          A_min: {$ref: "#/$defs/positive"}
          A_max: {$ref: "#/$defs/positive"}
          n_A: {$ref: "#/$defs/count", maximum: 20000, description: "A samples; at most 20000 (40x): fixed points of (13) per sample (a cubic), seconds"}
          sn_beta_bar: {type: number, minimum: 0}
          sigma_min: {type: number}
          sigma_max: {type: number}
          n_sigma: {$ref: "#/$defs/count", maximum: 20000, description: "sigma samples; at most 20000 (25x): closed form (18), 160 kB"}

  tank:
    type: object
    additionalProperties: false
    required: [g, rho, nu, depth, experiment, atlas]
    properties:
      g: {type: number, minimum: 0.01, maximum: 1000, description: "gravitational acceleration (m/s^2)"}
      rho: {type: number, minimum: 1, maximum: 100000, description: "the liquid's density (kg/m^3)"}
      nu: {type: number, exclusiveMinimum: 0, maximum: 1, description: "the liquid's kinematic viscosity (m^2/s)"}
      depth:
        type: object
        additionalProperties: false
        required: [h_over_l_min, h_over_l_max, n_points, deep_h_over_l]
        x-compare: [[h_over_l_min, "<", h_over_l_max, "the h/l grid of row X2"]]
        properties:
          h_over_l_min: {type: number, exclusiveMinimum: 0, maximum: 100}
          h_over_l_max: {type: number, exclusiveMinimum: 0, maximum: 100}
          n_points: {$ref: "#/$defs/count", maximum: 100000, description: "depths; at most 100000: microseconds each"}
          deep_h_over_l: {type: number, minimum: 3, maximum: 100, description: "deep water: tanh(pi h/l) = 1 to 1e-8 from 3 on"}
      experiment:
        type: object
        additionalProperties: false
        required: [data, length, depth, amplitude, period, probe_from_wall, t_end, samples, rtol, n_crests, crest_min,
                   crest_time_tol, crest_height_rtol]
        x-compare: [[probe_from_wall, "<", length, "the probe lies inside the tank"]]
        properties:
          data:
            type: string
            description: "the digitised trace, a path inside the checkout's data/ folder"
            pattern: "^data/[A-Za-z0-9_.-]+$"
            maxLength: 200
          length: {type: number, exclusiveMinimum: 0, maximum: 10000}
          depth: {type: number, exclusiveMinimum: 0, maximum: 10000}
          amplitude: {type: number, exclusiveMinimum: 0, maximum: 10000}
          period: {type: number, exclusiveMinimum: 0, maximum: 10000}
          probe_from_wall: {type: number, minimum: 0}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000}
          samples: {$ref: "#/$defs/count", maximum: 2000000, description: "model samples; at most 2000000 (16 MB a column)"}
          rtol: {type: number, minimum: 1.0e-14, maximum: 1.0e-3}
          n_crests: {type: integer, minimum: 1, maximum: 100, description: "crests compared; at most 100 (a record of seconds holds a few dozen)"}
          crest_min: {type: number, minimum: 0}
          crest_time_tol: {type: number, exclusiveMinimum: 0}
          crest_height_rtol: {type: number, exclusiveMinimum: 0}
      atlas:
        type: object
        additionalProperties: false
        required: [length, breadth, depth, zeta, structure_mass, structure_stiffness, Omega_min, Omega_max, n_Omega,
                   force_max, n_force]
        x-compare: [[Omega_min, "<", Omega_max, "the forcing frequency axis of the tank atlas"]]
        properties:
          length: {type: number, exclusiveMinimum: 0, maximum: 10000}
          breadth: {type: number, exclusiveMinimum: 0, maximum: 10000}
          depth: {type: number, exclusiveMinimum: 0, maximum: 10000}
          zeta: {type: number, exclusiveMinimum: 0, maximum: 1}
          structure_mass: {type: number, exclusiveMinimum: 0, maximum: 1.0e+15}
          structure_stiffness: {type: number, exclusiveMinimum: 0, maximum: 1.0e+15}
          Omega_min: {type: number, exclusiveMinimum: 0, maximum: 100}
          Omega_max: {type: number, exclusiveMinimum: 0, maximum: 100}
          n_Omega: {$ref: "#/$defs/count", maximum: 1000, description: "frequencies; at most 1000 (x n_force fixed points of (11), ~1 ms each)"}
          force_max: {type: number, exclusiveMinimum: 0, maximum: 1.0e+15}
          n_force: {$ref: "#/$defs/count", maximum: 1000, description: "forces; at most 1000: 1e6 points, about 20 min"}

  validation:
    description: >
      The optional AUTO-07p cross-check (rule validation, workflow/rules/validation.smk; not part of all):
      AUTO-07p through bifpy against sloshrom at these parameter sets and dampings (sloshrom.validation).
    type: object
    additionalProperties: false
    required: [parameter_sets, averaged, full]
    properties:
      parameter_sets:
        type: object
        minProperties: 1
        maxProperties: 16
        description: "at most 16 sets: each runs every AUTO-07p continuation (minutes)"
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties:
          type: object
          additionalProperties: false
          if: {not: {required: [parameter_set]}}
          then: {required: [eps, k, sigma, beta]}
          properties:
            parameter_set: {$ref: "#/$defs/parameter_set"}
            eps: {$ref: "#/$defs/eps"}
            k: {$ref: "#/$defs/k"}
            sigma: {$ref: "#/$defs/sigma"}
            beta: {$ref: "#/$defs/beta"}
      averaged:
        type: object
        additionalProperties: false
        required: [lams, A_max, codim2_lam_start, lam_min, lam_max]
        x-compare: [[lam_min, "<", lam_max, "the lambda range of the codimension-two points compared"]]
        properties:
          lams: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, maxItems: 16, description: "at most 16 dampings: one AUTO-07p continuation per set each"}
          A_max: {$ref: "#/$defs/positive"}
          codim2_lam_start: {$ref: "#/$defs/positive"}
          lam_min: {$ref: "#/$defs/positive"}
          lam_max: {$ref: "#/$defs/positive"}
      full:
        type: object
        additionalProperties: false
        required: [lams, A_max, ntst]
        properties:
          lams: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, maxItems: 16, description: "at most 16 dampings: one AUTO-07p continuation per set each"}
          A_max: {$ref: "#/$defs/positive"}
          ntst: {type: integer, minimum: 10, maximum: 400, description: "AUTO-07p mesh intervals; at most 400 (10x): AUTO's work per step grows with ntst x 4 collocation points x 4 dimensions"}

  sweep:
    type: object
    additionalProperties: false
    required: [lam, A, sigma_min, sigma_max, beta_min, beta_max, estimate_cores, sizes]
    if: {not: {required: [parameter_set]}}
    then: {required: [eps, k]}
    x-compare:
      - [sigma_min, "<", sigma_max, "the sigma axis of the sweep"]
      - [beta_min, "<", beta_max, "the beta axis of the sweep"]
    properties:
      parameter_set: {$ref: "#/$defs/parameter_set"}
      eps: {$ref: "#/$defs/eps"}
      k: {$ref: "#/$defs/k"}
      lam: {$ref: "#/$defs/lam"}
      A: {$ref: "#/$defs/A"}
      sigma_min: {$ref: "#/$defs/sigma"}
      sigma_max: {$ref: "#/$defs/sigma"}
      beta_min: {$ref: "#/$defs/beta"}
      beta_max: {$ref: "#/$defs/positive"}
      sizes:
        description: "the grids of the sweep: full (target sweep) and published (target sweep_published, the gallery's figure)"
        type: object
        additionalProperties: false
        required: [full, published]
        properties:
          full: {$ref: "#/$defs/sweep_size"}
          published: {$ref: "#/$defs/sweep_size"}
      estimate_cores: {type: integer, minimum: 1, maximum: 100000, description: "cores of the logged estimate; at most 100000 (a large cluster); changes no output but the estimate"}
