# config.yaml — every parameter of every figure of the workflow.
#
# Values are the paper's (Farid & Gendelman, sections 2-5) unless marked CHOICE: there the paper is
# silent and the value is a documented choice, repeated in the figure's caption and in
# paper_figures/README.md. Numerical settings (grids, number of periods, ...) are marked NUM.
# The file is validated at load against workflow/schemas/config.schema.yaml; a bad value stops the
# run before any job. Changing one section reruns only the figure(s) that read it.
# k = 4/3 is written as 1.3333333333333333 (YAML has no fractions).

# Shared figure output settings (read by every figure: a change reruns them all).
figure_output:
  dpi: 300                  # PNG resolution (issue: >= 200 dpi)

# Fig. 2 — modal masses of a cylindrical tank, linear sloshing theory (Dodge, NASA SP-106).
fig02:
  h_over_R_min: 0.1         # NUM: smallest fill depth h/R on the abscissa
  h_over_R_max: 4.0         # NUM: largest fill depth h/R (Dodge's chart runs to h/d = 2)
  n_points: 400             # NUM: abscissa samples
  n_modes_sum: 2000         # NUM: modes summed for m0/mF = 1 - sum m_n/mF (convergence checked)

# Fig. 4 — SN contour (16) in (A, lambda); eps = 0.05, k = 4/3, beta = 5, sigma = 5.
fig04:
  eps: 0.05
  k: 1.3333333333333333
  beta: 5.0
  sigma: 5.0
  A_max: 3.0                # NUM: plotted range 0 < A <= A_max
  lam_max: 0.7              # NUM: plotted range 0 < lambda <= lam_max
  n_grid: 400               # NUM: grid points per axis for the discriminant of (14)

# Fig. 5a/b — isoclines of A_SN,cr (18) and lambda_SN,cr (17) over (sigma, beta_bar), k = 4/3.
fig05:
  k: 1.3333333333333333
  levels_A: [0.01, 0.5, 1.0]          # Fig. 5a: solid red, dashed blue, dash-dot
  levels_lambda: [0.01, 0.2, 0.5]     # Fig. 5b: solid red, dashed blue, dash-dot
  sigma_min: -5.0           # CHOICE: the paper does not state the plotted sigma range
  sigma_max: 5.0
  beta_bar_min: 0.0         # CHOICE: the paper does not state the plotted beta_bar range
  beta_bar_max: 2.0
  n_grid: 401               # NUM: grid points per axis

# Fig. 6a/b — SN (solid) and Hopf (dashed) loci on (A, lambda); k = 4/3, sigma = 5, eps = 0.05.
fig06:
  eps: 0.05
  k: 1.3333333333333333
  sigma: 5.0
  betas: [0.0, 5.0, 10.0]   # Fig. 6a: red, blue, black
  beta_points: 5.0          # Fig. 6b: beta of the three marked points
  A_points: [0.1, 1.0, 1.4] # Fig. 6b: points 1, 2, 3
  lam_points: 0.2           # CHOICE: lambda of the points (not stated); below lambda_H,cr, see README
  lam_min: 0.005            # NUM: smallest lambda of the loci
  lam_max: 0.7              # NUM: largest lambda of the loci
  n_lam: 140                # NUM: lambda samples of the loci

# Fig. 7 — isoclines of lambda_H,cr (25) over (sigma, beta_bar), eps = 0.05.
fig07:
  eps: 0.05
  levels: [0.1, 0.268, 0.5] # solid red, dashed blue, dash-dot black
  sigma_min: -5.0           # CHOICE: plotted sigma range not stated
  sigma_max: 5.0
  beta_bar_min: 0.0         # CHOICE: plotted beta_bar range not stated
  beta_bar_max: 2.0
  n_grid: 401               # NUM

# Fig. 8a-c — N versus A on the fixed-point branch of (11); k = 4/3, sigma = 5, eps = 0.05, beta = 5.
fig08:
  eps: 0.05
  k: 1.3333333333333333
  sigma: 5.0
  beta: 5.0
  lams: [0.6, 0.4, 0.1]     # panels a, b, c
  N_max: 2.0                # NUM: branch drawn for 0 < N <= N_max
  n_points: 4000            # NUM: samples of N along the branch

# Fig. 9 — the SIM (31) on (N, 4|C|^2); k = 4/3, lambda = 0.2.
fig09:
  k: 1.3333333333333333
  lam: 0.2
  N_max: 1.4                # NUM: plotted range of N
  n_points: 1000            # NUM

# Figs. 10-13, 14d, 15c — time histories of the full model (8) integrated as (5), RK4.
# y0 = [u0, v0, du0/dtau, dv0/dtau]; periods = forcing periods integrated (NUM: the slow time is
# T1 = eps*tau, so the slow dynamics needs hundreds of periods).
fig10:
  eps: 0.05
  k: 1.3333333333333333
  sigma: 5.0
  beta: 5.0
  lam: 0.6
  A: 1.0                    # CHOICE: A is not stated for Fig. 10
  y0: [0.0, 0.0, 0.0, 0.0]
  periods: 1000             # NUM
  steps_per_period: 128     # NUM: RK4 steps per forcing period
  samples_per_period: 16    # NUM: samples kept per period (plotted and in the CSV)

fig11:
  eps: 0.05
  k: 1.3333333333333333
  sigma: 5.0
  beta: 5.0
  lam: 0.4
  A: 1.62
  y0_a: [0.0, 0.0, 0.0, 0.0]
  y0_b: [0.0, 0.0, 0.5, 0.0]
  periods: 1000             # NUM
  steps_per_period: 128     # NUM
  samples_per_period: 16    # NUM

fig12:
  eps: 0.05
  k: 1.3333333333333333
  sigma: 5.0
  beta: 5.0
  lam: 0.1
  A: 1.4
  y0: [0.0, 0.0, 0.5, 0.0]
  periods: 1000             # NUM
  steps_per_period: 128     # NUM
  samples_per_period: 16    # NUM

fig13:
  eps: 0.05
  k: 1.3333333333333333
  sigma: 0.0
  beta: 1.0
  lam: 0.2
  A: 0.3
  y0: [0.29, -0.5, 0.9, -0.15]
  periods: 1000             # NUM
  steps_per_period: 128     # NUM
  samples_per_period: 16    # NUM

# Fig. 14d — nonlinear beatings; lambda = 0.4, A = 0.3, sigma = -0.2, eps = 0.1, k = 5.
fig14d:
  eps: 0.1
  k: 5.0
  sigma: -0.2
  beta: 0.0                 # CHOICE: beta is not stated for Fig. 14d
  lam: 0.4
  A: 0.3
  y0: [0.0, 0.0, 0.0, 0.0]  # CHOICE: initial conditions not stated (tank at rest)
  periods: 1000             # NUM
  steps_per_period: 128     # NUM
  samples_per_period: 16    # NUM

# Fig. 15c — SMR; lambda = 0.2, A = 0.3, beta = 1, sigma = 0, eps = 0.05, k = 4/3 (= Fig. 13's set).
fig15c:
  eps: 0.05
  k: 1.3333333333333333
  sigma: 0.0
  beta: 1.0
  lam: 0.2
  A: 0.3
  y0: [0.29, -0.5, 0.9, -0.15]  # CHOICE: not stated for Fig. 15c; Fig. 13's initial conditions
  periods: 1000             # NUM
  steps_per_period: 128     # NUM
  samples_per_period: 16    # NUM
