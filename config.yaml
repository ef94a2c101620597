# config.yaml — every parameter of every figure of the workflow.
#
# Values are the paper's (Farid & Gendelman, sections 2-5) unless marked CHOICE: there the paper is
# silent and the value is a documented choice, repeated in the figure's caption (workflow/report/)
# and in paper_figures/README.md. Numerical settings (grids, numbers of periods, ...) are marked NUM.
# The file is validated at load against workflow/schemas/config.schema.yaml; a bad value stops the
# run before any job (also NaN or .inf, 300.0 where an integer is due, a key written twice, a range
# with min >= max, a size beyond its maximum (every grid, sample, period and step count has one in the
# schema, with the memory or time behind it), a file over 1 MB, an alias bomb or a YAML tag; the
# message names the key and the file it came from, this one or an overlay).
# Changing one figure's section reruns only that figure.
# k = 4/3 is written as 1.3333333333333333 (YAML has no fractions).
# The paper's parameter sets (eps, k, sigma, beta) are written once, in `parameter_sets`; a section
# states `parameter_set: <name>` and its own values (lam, A, grids, ...). A section takes from the set
# only the keys it has (sloshrom.pipeline.config; e.g. fig05 takes k and eps), and a value it states
# itself replaces the set's. Changing a set reruns every output made from it.

# The paper's parameter sets.
parameter_sets:
  fig6_8:                   # Figs. 4-8, 10-12: k = 4/3, sigma = 5, eps = 0.05, beta = 5
    eps: 0.05
    k: 1.3333333333333333   # 4/3
    sigma: 5.0
    beta: 5.0
  fig13:                    # Figs. 9, 13, 15c: k = 4/3, sigma = 0, eps = 0.05, beta = 1
    eps: 0.05
    k: 1.3333333333333333   # 4/3
    sigma: 0.0
    beta: 1.0
  fig14d:                   # Fig. 14d: eps = 0.1, k = 5, sigma = -0.2
    eps: 0.1
    k: 5.0
    sigma: -0.2
    beta: 0.0               # CHOICE: beta is not stated for Fig. 14d (0: the cubic-NES limit)
  softening:                # "SMR exists only for hardening k > 0": the Fig. 13 set with k = -4/3
    eps: 0.05
    k: -1.3333333333333333
    sigma: 0.0
    beta: 1.0

# Output settings shared by every figure (a change reruns them all).
figure_output:
  dpi: 300                  # PNG resolution (200 to 1200)

# Fig. 2 — modal masses m0/mF ... m3/mF of a cylindrical tank, linear sloshing theory
# (Dodge, NASA SP-106: m_n/m_F = 2 tanh(xi_n h/R) / (xi_n (xi_n^2 - 1) h/R), xi_n zeros of J1').
fig02:
  h_over_R_min: 0.02        # NUM: smallest fill depth h/R drawn
  h_over_R_max: 4.0         # CHOICE: largest h/R drawn (h/d = 2); the paper shows no axis range
  n_points: 400             # NUM: samples of h/R
  n_modes_sum: 2000         # NUM: modes summed in m0/mF = 1 - sum m_n/mF (the fig02 notebook prints the bound of the tail)

# Fig. 4 — SN contour (16) on (A, lambda) with the one- and three-solution zones.
fig04:
  parameter_set: fig6_8     # eps, k, beta, sigma
  A_max: 2.5                # NUM: A range drawn
  lam_max: 0.7              # NUM: lambda range drawn
  n_lam: 300                # NUM: dampings sampled from lam_min to the cusp (17), checked against (16)
  lam_min: 0.001            # NUM: the fold curve is continued from here (at lambda 0 the system is degenerate)
  h_max: 0.01               # NUM: largest continuation step
  cusp_margin: 0.0001       # NUM: sampled dampings stop this far below the cusp, where the two folds merge
  tol_digits: 9             # NUM: the continued curve agrees with (16)-(18) to 10^-tol_digits

# Fig. 5a/b — isoclines of A_SN,cr (18) and lambda_SN,cr (17) over (sigma, beta_bar), k = 4/3.
fig05:
  parameter_set: fig6_8     # k = 4/3 and eps (sigma, beta are the axes); (17), (18) depend on beta only
                            # via beta_bar = eps*beta: any eps, same map
  levels_A: [0.01, 0.5, 1.0]        # 5a: solid red, dashed blue, dash-dot
  levels_lambda: [0.01, 0.2, 0.5]   # 5b: solid red, dashed blue, dash-dot
  sigma_min: -4.0           # CHOICE: sigma range not stated in the paper
  sigma_max: 4.0
  beta_bar_min: 0.0         # CHOICE: beta_bar range not stated in the paper
  beta_bar_max: 2.0
  n_grid: 201               # NUM: grid points per axis

# Fig. 6a/b — SN (solid) and Hopf (dashed) loci of (11) on (A, lambda); k = 4/3, sigma = 5, eps = 0.05.
fig06:
  parameter_set: fig6_8     # eps, k, sigma (beta varies: betas, beta_points)
  betas: [0.0, 5.0, 10.0]   # 6a: red, blue, black
  beta_points: 5.0          # 6b: beta of the three marked points
  A_points: [0.1, 1.0, 1.4] # 6b: points 1, 2, 3
  lam_points: 0.1           # CHOICE: lambda of the points is not stated (the lambda of Figs. 8c/12, where
                            #   the three points fall in three different zones of the loci)
  lam_min: 0.002            # NUM: smallest lambda of the loci
  lam_max: 1.0              # NUM: largest lambda searched for the cusps
  n_lam: 60                 # NUM: dampings per locus, refined towards its cusp
  grid_points: 1000         # NUM: branch grid of the numerical root search
  A_box: 5.0                # NUM: A range of the continuation (every curve ends inside it, checked)
  h_max: 0.01               # NUM: largest continuation step
  tol_digits: 9             # NUM: the continued curves agree with (16), (17), (24), (25) to 10^-tol_digits

# Fig. 7 — isoclines of lambda_H,cr (25) over (sigma, beta_bar), eps = 0.05.
fig07:
  parameter_set: fig6_8     # eps, k (the sign of k selects where (24) has Hopf points; sigma, beta_bar are the axes)
  levels: [0.1, 0.268, 0.5] # solid red, dashed blue, dash-dotted black
  sigma_min: -6.0           # CHOICE: sigma range not stated in the paper
  sigma_max: 6.0
  beta_bar_min: 0.0         # CHOICE: beta_bar range not stated in the paper
  beta_bar_max: 2.5
  n_grid: 201               # NUM: grid points per axis
  point_sigma: 5.0          # marked point: the Fig. 6/8 set (sigma = 5, beta_bar = 0.05 * 5)
  point_beta_bar: 0.25

# Fig. 8a-c — N0 versus A on the fixed-point branch of (11); k = 4/3, sigma = 5, eps = 0.05, beta = 5.
fig08:
  parameter_set: fig6_8
  lams: [0.6, 0.4, 0.1]     # panels a, b, c
  N_max: 1.3                # NUM: branch sampled on 0 < N0 <= N_max
  A_max: 2.5                # NUM: and drawn for A <= A_max
  n_points: 3000            # NUM: samples of N0
  lam_max_curves: 0.7       # NUM: lambda range of the continuation (beyond the largest panel lambda)
  tol_digits: 9             # NUM: the continued points agree with (16), (24) to 10^-tol_digits

# Fig. 9 — the SIM (31) on (N, 4|C|^2); k = 4/3, lambda = 0.2.
fig09:
  parameter_set: fig13      # k (the SIM (31) depends on k and lam only)
  lam: 0.2
  N_max: 1.4                # NUM: N range drawn
  n_points: 1000            # NUM

# Figs. 10-13, 14d, 15c — time histories of the full model (8), integrated as (5) by RK4.
# y0 = [u0, v0, du0/dtau, dv0/dtau]. periods (NUM): forcing periods integrated; the slow time is
# T1 = eps*tau, so the slow dynamics needs hundreds of periods. samples_per_period (NUM): samples of
# w kept (plotted and written to the CSV); must divide steps_per_period. slow_samples_per_period
# (NUM): samples per period kept of the envelope and the SIM-plane trajectory (one-period moving
# means); must divide samples_per_period.
fig10:
  parameter_set: fig6_8
  lam: 0.6
  A: 1.62                   # CHOICE: A is not stated for Fig. 10; Fig. 11's A (Figs. 10, 11 differ in lambda only)
  y0: [0.0, 0.0, 0.0, 0.0]
  periods: 1000
  steps_per_period: 128
  samples_per_period: 16
  slow_samples_per_period: 4

fig11:
  parameter_set: fig6_8
  lam: 0.4
  A: 1.62
  y0_a: [0.0, 0.0, 0.0, 0.0]
  y0_b: [0.0, 0.0, 0.5, 0.0]
  periods: 1000
  steps_per_period: 128
  samples_per_period: 16
  slow_samples_per_period: 4

fig12:
  parameter_set: fig6_8
  lam: 0.1
  A: 1.4
  y0: [0.0, 0.0, 0.5, 0.0]
  periods: 1000
  steps_per_period: 128
  samples_per_period: 16
  slow_samples_per_period: 4

fig13:
  parameter_set: fig13
  lam: 0.2
  A: 0.3
  y0: [0.29, -0.5, 0.9, -0.15]
  periods: 400              # NUM: forcing periods drawn (several relaxation cycles)
  steps_per_period: 128
  samples_per_period: 16
  slow_samples_per_period: 4

# Fig. 14d — nonlinear beatings; lambda = 0.4, A = 0.3, sigma = -0.2, eps = 0.1, k = 5.
fig14d:
  parameter_set: fig14d     # beta: CHOICE (see parameter_sets)
  lam: 0.4
  A: 0.3
  y0: [0.0, 0.0, 0.0, 0.0]  # CHOICE: initial conditions not stated (at rest)
  periods: 300              # NUM: forcing periods drawn (several beats)
  steps_per_period: 128
  samples_per_period: 16
  slow_samples_per_period: 4

# Fig. 15c — SMR; lambda = 0.2, A = 0.3, beta = 1, sigma = 0, eps = 0.05, k = 4/3 (Fig. 13's set).
fig15c:
  parameter_set: fig13
  lam: 0.2
  A: 0.3
  y0: [0.29, -0.5, 0.9, -0.15]  # CHOICE: not stated for Fig. 15c; Fig. 13's initial conditions
  periods: 2000             # NUM: five times the periods of Fig. 13, to show that the SMR persists
  steps_per_period: 128
  samples_per_period: 16
  slow_samples_per_period: 4

# Atlas (not in the paper) — the bifurcation curves of (11) in (lambda, A), one panel per parameter set: the
# fold curve, the Hopf curve split by the sign of the first Lyapunov coefficient l1 (subcritical l1 > 0,
# supercritical l1 < 0), the codimension-two points (cusp, Bautin, fold-Hopf, Bogdanov-Takens), the largest
# lambda of the Hopf curve with lambda_cr,H (25), A_crit,SMR (45), and the full model's fold and Neimark-Sacker
# curves (sloshrom.full.bifurcation_curves). notebooks/atlas_bifurcations.ipynb -> paper_figures/atlas.*
atlas:
  panels:                   # panel name -> its parameter set and ranges (panels in the order of the names)
    a:
      parameter_set: fig6_8 # Figs. 4-8, 10-12: k = 4/3, sigma = 5, eps = 0.05, beta = 5
      lam_max: 0.7          # NUM: lambda continued and drawn from lam_min to lam_max (beyond the cusp 0.577)
      A_max: 2.5            # NUM: A continued and drawn from 0 to A_max (the range of Fig. 8)
      zoom: [0.235, 0.3, 1.58, 1.7]   # CHOICE: inset [lam_lo, lam_hi, A_lo, A_hi] on the tip of the Hopf curves,
                            # where the Bautin and fold-Hopf points and the largest lambda lie within 0.02
    b:
      parameter_set: fig13  # Figs. 9, 13, 15c: k = 4/3, sigma = 0, eps = 0.05, beta = 1 (no fold: (19))
      lam_max: 0.6          # NUM: beyond lambda_cr,H (25) = 0.521 and 1/sqrt(3), where (45) ends
      A_max: 1.0            # NUM: above the Hopf curve (A <= 0.95)
      zoom: []              # no inset
  lam_min: 0.002            # NUM: smallest lambda of the continuation of (11) (lambda = 0 is degenerate, (22))
  h_max: 0.01               # NUM: largest pseudo-arclength step of the continuation of (11)
  n_lam_smr: 300            # NUM: lambda samples of A_crit,SMR (45), from lam_min to lam_max
  full_model: true          # draw the full model's (5) fold and Neimark-Sacker curves
  full_lam_min: 0.05        # NUM: smallest lambda of the full model's continuation (its default range)
  full_ds_max: 0.005        # NUM: largest continuation step of the full model's curves (smooth near their lambda turn)
  tol_digits: 9             # NUM: largest accepted difference of the continued curves from (16)-(18), (24), (25):
                            # 10^-tol_digits (an integer: papermill reads a JSON 1e-09 as a string)

# Regimes — every regime claim of the paper tested on the full model (5)/(8).
# Read by workflow/rules/regimes.smk; the measurements behind each NUM choice are in
# results/regimes/convergence.csv (rebuilt by the workflow) and in the docstrings named.
regimes:
  steps_per_period: 128     # NUM: RK4 steps per forcing period. Trajectory error vs DOP853 (rtol 1e-12)
                            # after 300 periods: 6e-7 (Fig. 13), 2e-6 (Fig. 11b), 6e-6 (Fig. 12) at 128;
                            # 1e-5..9e-5 at 64. Halving the step changes < 1% of the map labels (convergence.csv).
  horizon:                  # sloshrom.full.regimes.RegimeHorizon
    transient: 600          # NUM: periods discarded (slow time eps*tau = 190; SMR cycles last 10-30 periods)
    window: 600             # NUM: periods of statistics (>= 20 modulation cycles)
    tol: 1.0e-9             # NUM: stop once the stroboscopic state moves < tol*(1+|y|) per period (periodic)
    extensions: 2           # NUM: an unsettled window (depth changes between its halves) is rerun from its
                            # end state up to this many times
  thresholds:               # sloshrom.full.regimes.RegimeThresholds (decision rule in its module docstring)
    periodic_depth: 1.0e-3  # CHOICE: D = (Nmax-Nmin)/(Nmax+Nmin) below this: periodic
    decaying_depth: 0.02    # CHOICE: D below this and decaying (D2 < decay_ratio*D1): periodic (transient)
    decay_ratio: 0.5        # CHOICE
    settle_ratio: 0.9       # CHOICE: window settled if the depths of its halves agree within this factor
    smr_depth: 0.25         # CHOICE: SMR needs D >= 0.25 (Nmax/Nmin >= 5/3) ...
    smr_slope_ratio: 2.0    # CHOICE: ... and max|dN|/mean|dN| >= 2 (pi/2 for a sinusoid: jumps, not beats)
    min_cycles: 3           # CHOICE: a regular modulation shows at least 3 cycles in the window
    max_period_cv: 0.1      # CHOICE: regular if the cycle lengths vary by < 10% ...
    max_peak_cv: 0.1        # CHOICE: ... and the cycle maxima by < 10% of the range
    chaos_lle: 2.0e-3       # CHOICE: largest Lyapunov exponent (1/tau) above this: irregular (quasi-
                            # periodic windows measure |lle| < 5e-4, chaotic SMR 5e-3 .. 6e-2)
  initial_states:           # per grid point: rest, n_random seeded random states, every fixed point of (11),
    n_random: 2             # and a state next to every stable periodic orbit of (5) found from them
    seed: 20240605          # CHOICE: random states of point (i, j) from numpy default_rng([seed, i, j])
    box: [1.0, 1.0, 1.0, 1.0]   # CHOICE: uniform in |u0|,|v0|,|du0|,|dv0| <= box (the paper's states are <= 0.9)
    fixed_points: true
  state_tol: 0.05           # NUM: terminal phi_2 closer than this = the same periodic response
  attraction_balls: true    # NUM: a run stops as converged once it enters the attraction ball of a Floquet-stable
                            # orbit of its point (sloshrom.full.periodic_orbits.attraction_ball): every map and
                            # basin label as without (benchmarks/compare_labels.py); false: every run goes on to
                            # tol or the horizon's end
  tiles: 8                  # NUM: Snakemake jobs per map (lambda columns i = tile mod tiles)
  boundaries_n_lam: 200     # NUM: lambda samples of the analytic SN/Hopf/A_SMR curves drawn over the maps
  full_model:               # the full model's fold and Neimark-Sacker curves (sloshrom.full.bifurcation_curves)
    ds_max: 0.01            # NUM: largest continuation step of the curves drawn over the maps
    xtol: 1.0e-4            # NUM: bisection tolerance of the second route to the full-model critical dampings
    lam_min: 0.05           # NUM: smallest lambda of the full model's NS curve in the thresholds and the ledger
    lam_max: 0.7            # NUM: largest lambda of the full model's NS curve in the ledger (beyond its turn)
  maps:                     # name -> map; a name (a letter, then letters, digits or _) is part of output paths
    fig8_set:               # Figs. 6/8: k = 4/3, sigma = 5, eps = 0.05, beta = 5
      parameter_set: fig6_8
      lam_min: 0.05
      lam_max: 0.7
      n_lam: 100
      A_min: 0.05
      A_max: 2.5
      n_A: 100
      refine_levels: 2      # NUM: the drawn map refined along its boundaries to (100-1)*2^2+1 = 397 nodes per axis
                            # (sloshrom.studies.refined_maps; the ledger counts on the 100 x 100 grid)
    smr_set:                # Figs. 9, 13, 15c: k = 4/3, sigma = 0, eps = 0.05, beta = 1
      parameter_set: fig13
      lam_min: 0.01
      lam_max: 0.6           # beyond 1/sqrt(3) = 0.577, where section 3.2.2 admits no SMR
      n_lam: 100
      A_min: 0.01
      A_max: 1.0             # A_crit,SMR(lambda) <= 0.65 on the lambda range; above the upper Hopf curve
      n_A: 100
      refine_levels: 2       # NUM: 397 nodes per axis, as fig8_set
    softening:              # "SMR exists only for hardening k > 0": the SMR set with k = -4/3
      parameter_set: softening
      lam_min: 0.01
      lam_max: 0.6
      n_lam: 30
      A_min: 0.01
      A_max: 1.0
      n_A: 30
      refine_levels: 4      # NUM: (30-1)*2^4+1 = 465 nodes per axis, past the 397 of the other maps
  basins:                   # planes of initial states for the coexistence cases
    axes: [u0, du0]         # CHOICE: the paper varies du0 (Figs. 11, 12); v0 = dv0 = 0 (tank liquid at rest)
    x_range: [-1.5, 1.5]
    y_range: [-1.5, 1.5]
    fixed: [0.0, 0.0, 0.0, 0.0]
    n: 100                  # NUM: n x n initial states
    # cases: fig11 (config fig11), fig12 (config fig12), fig6b points 1-3 (config fig06: beta_points,
    # A_points, lam_points), and this extra one where the SMR-set map finds periodic + SMR coexisting:
    smr_coexistence: {parameter_set: fig13, lam: 0.1, A: 0.15}  # CHOICE
  averaged_vs_full:         # sloshrom.studies.averaged_vs_full, for each figure case (Figs. 10-13, 14d, 15c)
    periods: 1000           # NUM
    part_tol: 0.1           # CHOICE: they part where the period-mean N differs by > 0.1 ...
    persist: 20             # CHOICE: ... for >= 20 consecutive periods
    # The envelope criterion (module docstring): after the measured transient, (11) describes (8) when the
    # relative L2 error of the period means of N is at most l2_tol and their modulation periods differ by at
    # most period_tol (relative); the summary repeats the verdict with both halved and doubled.
    l2_tol: 0.1             # CHOICE: 2 eps at eps 0.05, as first-order averaging is accurate to O(eps) over times O(1/eps)
    period_tol: 0.1         # CHOICE: 2 eps, the same O(eps) promise for the modulation frequency
    settle_tol: 0.025       # CHOICE: transient over once running mean and range of N are within this times rms of their final-half band
    stationary_tol: 0.01    # CHOICE: an envelope with range at most this times its rms does not modulate (far below l2_tol)
  convergence:              # the map classification repeated with the step halved and the horizon doubled
    n: 25                   # NUM: n x n points of each map set for this check

# ERRATA.md and the errata comparison figure: every printed equation against its sympy
# derivation (sloshrom.derivation). The table evaluates printed and derived forms at these sets;
# the set names are used by the table and by notebooks/errata_comparison.ipynb.
errata:
  parameter_sets:
    fig6_8: {parameter_set: fig6_8, lam: 0.4, A: 1.62}   # Figs. 6, 8(b), 11
    fig8c: {parameter_set: fig6_8, lam: 0.1, A: 1.4}     # Figs. 8(c), 12
    fig13: {parameter_set: fig13, lam: 0.2, A: 0.3}      # Figs. 9, 13, 15(c)
    # CHOICE: the case of [48] cited after (20) (eps*beta = 0, sigma < 0, k > 0), where (18) as printed is not real
    sn_negative_base: {eps: 0.05, sigma: -1.0, beta: 0.0, k: 1.3333333333333333, lam: 0.1, A: 0.1}
  softening_beta_bar: 2.0   # CHOICE: beta_bar > 1 at which the stated k < 0 region after (20) is compared
  small_beta_bar: 0.5       # CHOICE: 0 < beta_bar < 1 at which the regions stated after (20) are compared (ledger row SN3)
  figure:                   # notebooks/errata_comparison.ipynb -> paper_figures/errata_comparison.*
    lam_min: 0.01           # NUM: lambda range of panels a (Hopf loci) and d (A_cr,SMR)
    lam_max: 0.6
    n_lam: 240              # NUM
    N_max: 1.4              # NUM: N range of the SIM panels b, c
    n_N: 600                # NUM
    sim_sets: [fig8c, fig13]        # panels b, c: the SIM of Fig. 12 and of Figs. 9/13
    smr_sets: [fig6_8, fig13]       # panel d: A_cr,SMR without the truncation at these (eps, sigma, beta)
    A_min: 0.01             # NUM: A range of panel e (fixed points at the Fig. 8(b) set)
    A_max: 2.5
    n_A: 500                # NUM
    sn_beta_bar: 0.0        # panel f: the cut beta_bar = 0 of Fig. 5(a) (the case of [48])
    sigma_min: -4.0         # the sigma range of fig05
    sigma_max: 4.0
    n_sigma: 801            # NUM

# Real tanks (not in the paper) — a tank's geometry to the model (4)/(6) (sloshrom.model.tank), read by the
# ledger rows X1, X2 (jobs claim_tank_depth, claim_tank_experiment), the figures tank_experiment and tank_atlas
# (notebooks/tank_*.ipynb) and `sloshrom tank` (its defaults: g, rho, nu).
tank:
  g: 9.81                   # m/s^2, standard gravity
  rho: 998.2                # kg/m^3, water at 20 C
  nu: 1.004e-6              # m^2/s, kinematic viscosity of water at 20 C (the damping formula (zeta))
  depth:                    # row X2: the sign of the cubic spring against h/l (Tadjbakhsh & Keller)
    h_over_l_min: 0.05      # NUM: the h/l grid on which the sign of k-bar is read
    h_over_l_max: 1.0
    n_points: 400           # NUM
    deep_h_over_l: 10.0     # NUM: a depth at which tanh(pi h/l) = 1 to 1e-27: c3 there is the deep-water value
  experiment:               # row X1 and figure tank_experiment: Faltinsen et al. 2000, Fig. 7
    data: data/faltinsen2000_fig7_wave_elevation.tsv   # the digitised trace (data/README.md: provenance)
    length: 1.73            # m, tank length l (the experiment's)
    depth: 0.60             # m, water depth h (the experiment's)
    amplitude: 0.032        # m, sway amplitude (the experiment's)
    period: 1.3             # s, forcing period (the experiment's)
    probe_from_wall: 0.05   # m, the probe's distance from the left wall (PySPH's reading of the figure)
    t_end: 10.0             # s, the record's length (the figure's)
    samples: 20001          # NUM: model samples over 0..t_end (0.5 ms apart: crest times to 1e-3 s)
    rtol: 1.0e-10           # NUM: DOP853's relative tolerance (the crests move < 1e-6 s at 1e-12)
    n_crests: 5             # the crests compared (fixed before the comparison, as the issue states them)
    crest_min: 0.02         # m, CHOICE: an excursion counts as a crest (or trough) only beyond 0.02 m: the
                            # measured trace has ripples of up to 0.014 m between the sloshing crests
    crest_time_tol: 0.1     # s, CHOICE fixed before the comparison: a crest's time agrees within +-0.1 s
    crest_height_rtol: 0.2  # CHOICE fixed before the comparison: a crest's height agrees within +-20 %
  atlas:                    # figure tank_atlas: an example tank on a structure (CHOICE of the dimensions)
    length: 2.0             # m, a rectangular tank 2 m long,
    breadth: 1.0            # m, 1 m wide,
    depth: 0.3              # m, filled to 0.3 m (h/l = 0.15, below h*: hardening)
    zeta: 0.1               # CHOICE: the liquid's damping ratio with damping screens (clean walls give 0.003)
    structure_mass: 9000.0  # kg, the structure and the empty tank: eps = m1/M = 0.05
    structure_stiffness: 250000.0 # N/m: the structure at twice the sloshing frequency (beta = 5 at sigma = 0)
    Omega_min: 0.85         # the forcing frequency axis, in units of the structure's sqrt(k1/M)
    Omega_max: 1.15
    n_Omega: 120            # NUM
    force_max: 60000.0        # N, the force amplitude axis, from force_max/n_force to force_max
    n_force: 120            # NUM

# Stage "validation" (optional, not part of `all`: `snakemake -c2 validation`): sloshrom against AUTO-07p,
# run through bifpy (needs gfortran and `pip install -e ".[validation]"`), workflow/rules/validation.smk ->
# results/validation/auto07p.csv and AUTO07P.md (sloshrom.validation).
validation:
  parameter_sets:           # the sets (eps, k, sigma, beta) at which both are run
    fig6_8: {parameter_set: fig6_8}    # the paper's Figs. 6/8 set
    # CHOICE: two sets the paper never uses, each with folds and Hopf points of (11) and of (5) at every
    # damping below: eps = 0.1 (twice the paper's), and the two orders of the critical dampings
    hardening_eps01: {eps: 0.1, k: 1.0, sigma: 3.0, beta: 2.0}    # lambda_H,cr 0.25 < lambda_SN,cr 0.75, as fig6_8
    negative_sigma: {eps: 0.1, k: 1.0, sigma: -2.0, beta: 1.0}    # sigma < 0; lambda_SN,cr 0.33 < lambda_H,cr 0.57
  averaged:                 # the averaged system (11)
    lams: [0.05, 0.1, 0.2]  # CHOICE: dampings of the continuations in A (folds LP, Hopf points HB)
    A_max: 6.0              # NUM: continuations in A from A = 0 to A_max
    codim2_lam_start: 0.1   # CHOICE: the fold and Hopf curves in (lambda, A) start from the LP/HB at this damping
    lam_min: 0.005          # NUM: codimension-two points compared for lam_min < lambda < lam_max (lambda = 0 is
    lam_max: 2.0            # degenerate for (11): AUTO's curves stop there)
  full:                     # the full model (5), its 2 pi-periodic orbits (folds LP, torus points TR)
    lams: [0.1, 0.2]        # CHOICE: dampings of the continuations in A (0.1: Fig. 8c and ledger rows F8c, H1)
    A_max: 2.0              # NUM: continuations in A from A = 0 to A_max
    ntst: 40                # NUM: AUTO's collocation mesh intervals per period (4 points each); 100 gives the
                            # same folds and torus points to 10 digits (hardening_eps01, lambda = 0.2)

# Stage "sweep" (optional, not part of `all`; on a cluster: `snakemake --profile workflow/profiles/slurm sweep`,
# README "On a cluster"): the full model (5) over the (sigma, beta) plane at fixed lambda and A, where no figure
# of the paper varies sigma and beta, against A_crit,SMR (45) and the folds of the SIM (32), neither of which
# depends on sigma or beta (sloshrom.studies.regime_sweep, workflow/rules/sweep.smk) -> results/sweep/.
# The trajectories at a point are those of a regime-map point: section regimes' initial states, horizon,
# thresholds and attraction balls.
sweep:
  parameter_set: fig13      # eps = 0.05 and k = 4/3 of the Fig. 13 set; its sigma and beta are swept
  lam: 0.2                  # the Fig. 13 damping: below 1/sqrt(3), so the SIM (31) has its folds (32)
  A: 0.3                    # the Fig. 13 forcing: above A_crit,SMR(0.2) = 0.176 (45), SMR predicted possible
  sigma_min: -4.0           # CHOICE: detuning sigma around the Fig. 13 value 0 (1 + eps*sigma > 0, eq. 6)
  sigma_max: 4.0
  beta_min: 0.1             # CHOICE: coupling beta around the Fig. 13 value 1, up to the Fig. 8 set's 5
  beta_max: 8.0
  estimate_cores: 2         # the estimate logged before the first tile starts gives the time on this many cores
  # NUM: the grids over that plane, each a stage of its own writing results/sweep/<size>/: n_sigma sigma columns
  # (both grids miss sigma = 1, where (17)-(19) are singular), n_beta beta rows, tiles jobs of one core each
  # (sigma column i belongs to tile i mod tiles). Finer, not more initial states: the states at a point are the
  # regime maps' (comparable with them), and the SMR region's edges in (sigma, beta) are what the sweep is for;
  # 1200 x 1200 puts 150 columns in each unit of sigma (8/1199 = 0.0067 apart), fine enough for the narrow
  # resonance tongues a 100 x 100 grid (0.08 apart) draws as single cells.
  sizes:
    full:                   # `snakemake --profile workflow/profiles/slurm sweep`: hours on 2 cores (README)
      n_sigma: 1200
      n_beta: 1200
      tiles: 100            # 12 columns x 1200 points a job: about 2 min on one core
    published:              # `snakemake -c2 sweep_published`: the gallery's figure (docs/), minutes on 2 cores
      n_sigma: 100
      n_beta: 100
      tiles: 2
