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
  refused everywhere, and an integer is an int (300, not 300.0).
type: object
additionalProperties: false
required: [parameter_sets, figure_output, fig02, fig04, fig05, fig06, fig07, fig08, fig09, fig10, fig11, fig12,
           fig13, fig14d, fig15c, atlas, regimes, errata, validation]

$defs:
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
    pattern: "^[a-z][a-z0-9_]*$"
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
    type: array
    items: {type: number, exclusiveMinimum: 0}
    minItems: 1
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
      periods: {type: integer, minimum: 10, description: "forcing periods integrated"}
      steps_per_period: {type: integer, minimum: 16, description: "RK4 steps per forcing period"}
      samples_per_period: {type: integer, minimum: 1, description: "samples of w kept per forcing period"}
      slow_samples_per_period: {type: integer, minimum: 1, description: "samples of the period means kept per period"}

properties:
  parameter_sets:
    description: "the paper's parameter sets, named; sections refer to them by `parameter_set: <name>`"
    type: object
    minProperties: 1
    additionalProperties: false
    propertyNames: {$ref: "#/$defs/name"}
    patternProperties:
      "^[a-z][a-z0-9_]*$": {$ref: "#/$defs/parameter_values"}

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
      n_points: {$ref: "#/$defs/count"}
      n_modes_sum: {type: integer, minimum: 4}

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
      n_lam: {$ref: "#/$defs/count"}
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
      n_grid: {$ref: "#/$defs/count"}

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
      betas: {type: array, items: {$ref: "#/$defs/beta"}, minItems: 1}
      beta_points: {$ref: "#/$defs/beta"}
      A_points: {type: array, items: {$ref: "#/$defs/A"}, minItems: 1}
      lam_points: {$ref: "#/$defs/lam"}
      lam_min: {$ref: "#/$defs/positive"}
      lam_max: {$ref: "#/$defs/positive"}
      n_lam: {$ref: "#/$defs/count"}
      grid_points: {type: integer, minimum: 100}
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
      n_grid: {$ref: "#/$defs/count"}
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
      n_points: {$ref: "#/$defs/count"}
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
      n_points: {$ref: "#/$defs/count"}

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
      periods: {type: integer, minimum: 10}
      steps_per_period: {type: integer, minimum: 16}
      samples_per_period: {type: integer, minimum: 1}
      slow_samples_per_period: {type: integer, minimum: 1}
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
      n_lam_smr: {$ref: "#/$defs/count"}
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
      steps_per_period: {type: integer, minimum: 16, description: "RK4 steps per forcing period"}
      horizon:
        type: object
        additionalProperties: false
        required: [transient, window, tol, extensions]
        properties:
          transient: {type: integer, minimum: 0}
          window: {type: integer, minimum: 8}
          tol: {$ref: "#/$defs/positive"}
          extensions: {type: integer, minimum: 0}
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
          min_cycles: {type: integer, minimum: 1}
          max_period_cv: {$ref: "#/$defs/positive"}
          max_peak_cv: {$ref: "#/$defs/positive"}
          chaos_lle: {$ref: "#/$defs/positive"}
      initial_states:
        type: object
        additionalProperties: false
        required: [n_random, seed, box, fixed_points]
        properties:
          n_random: {type: integer, minimum: 0}
          seed: {type: integer, minimum: 0}
          box: {type: array, items: {type: number, minimum: 0}, minItems: 4, maxItems: 4}
          fixed_points: {type: boolean}
      state_tol: {$ref: "#/$defs/positive"}
      attraction_balls: {type: boolean}
      tiles: {type: integer, minimum: 1}
      boundaries_n_lam: {$ref: "#/$defs/count"}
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
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [lam_min, lam_max, n_lam, A_min, A_max, n_A]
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
            n_lam: {$ref: "#/$defs/count"}
            A_min: {$ref: "#/$defs/A"}
            A_max: {$ref: "#/$defs/positive"}
            n_A: {$ref: "#/$defs/count"}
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
          n: {$ref: "#/$defs/count"}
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
          periods: {type: integer, minimum: 4, description: "forcing periods; the criterion needs a few"}
          part_tol: {$ref: "#/$defs/positive"}
          persist: {type: integer, minimum: 1}
          l2_tol: {type: number, exclusiveMinimum: 0, maximum: 1, description: "relative L2 error of the envelope"}
          period_tol: {type: number, exclusiveMinimum: 0, maximum: 1, description: "relative modulation-period error"}
          settle_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "transient band widening x rms"}
          stationary_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "relative range of a stationary envelope"}
      convergence:
        type: object
        additionalProperties: false
        required: [n]
        properties:
          n: {$ref: "#/$defs/count"}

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
        propertyNames: {$ref: "#/$defs/name"}
        required: [fig6_8, fig8c, fig13, sn_negative_base]
        patternProperties:
          "^[a-z][a-z0-9_]*$":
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
          n_lam: {$ref: "#/$defs/count"}
          N_max: {$ref: "#/$defs/positive"}
          n_N: {$ref: "#/$defs/count"}
          sim_sets:
            type: array
            items: {enum: [fig6_8, fig8c, fig13, sn_negative_base]}
            minItems: 2
            maxItems: 2
          smr_sets:
            type: array
            items: {enum: [fig6_8, fig8c, fig13, sn_negative_base]}
            minItems: 1
          A_min: {$ref: "#/$defs/positive"}
          A_max: {$ref: "#/$defs/positive"}
          n_A: {$ref: "#/$defs/count"}
          sn_beta_bar: {type: number, minimum: 0}
          sigma_min: {type: number}
          sigma_max: {type: number}
          n_sigma: {$ref: "#/$defs/count"}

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
          lams: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
          A_max: {$ref: "#/$defs/positive"}
          codim2_lam_start: {$ref: "#/$defs/positive"}
          lam_min: {$ref: "#/$defs/positive"}
          lam_max: {$ref: "#/$defs/positive"}
      full:
        type: object
        additionalProperties: false
        required: [lams, A_max, ntst]
        properties:
          lams: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
          A_max: {$ref: "#/$defs/positive"}
          ntst: {type: integer, minimum: 10}
