"""Benchmark of the full-model integrator against scipy's DOP853, and of the regime-map build.

    python benchmarks/integrator.py [--periods 10000] [--maps fig8_set smr_set] [--map-fraction 1.0]

One run, printed as ratios against a baseline measured in the same process:

1. time-to-solution on a Fig. 13 run (10 000 forcing periods): sloshrom's numba RK4 (`simulate`,
   config regimes: steps_per_period) vs `solve_ivp` DOP853 with the Python right-hand side
   `rhs_uv`, at matched accuracy — the loosest DOP853 tolerance whose maximum state error against a
   DOP853 reference at rtol = atol = 1e-12 is no larger than the RK4 run's (the Fig. 13 response is
   a stable phase-locked SMR, so trajectory errors stay bounded over the whole horizon);
2. right-hand-side evaluations per second of both (RK4: 4 per step);
3. the build time of the regime maps (config regimes: maps) on this machine's numba threads
   (NUMBA_NUM_THREADS, 2 here), run in-process exactly as the workflow's tiles do; with
   ``--map-fraction f`` only a fraction f of the λ columns (evenly spread) and the time scaled up.

Targets: >= 100x solve_ivp; the maps <= 10 min on 2 cores.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numba
import numpy as np
from scipy.integrate import solve_ivp

from sloshrom import Params, SolverOptions, simulate
from sloshrom.model.equations_of_motion import rhs_uv
from sloshrom.pipeline.config import read_config
from sloshrom.studies.regime_maps import compute_tile, map_spec_from_config
from timing import best_of  # noqa: E402  (benchmarks/timing.py)

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--periods", type=int, default=10000)
    ap.add_argument("--maps", nargs="*", default=["fig8_set", "smr_set"])
    ap.add_argument("--map-fraction", type=float, default=1.0)
    a = ap.parse_args()
    cfg = read_config(ROOT / "config.yaml")  # validated, parameter sets resolved
    reg, c13 = cfg["regimes"], cfg["fig13"]
    p = Params.from_mapping(c13)
    y0 = c13["y0"]
    spp = reg["steps_per_period"]
    T = 2 * np.pi * a.periods
    t_eval = 2 * np.pi * np.arange(0, a.periods + 1, 10)

    print(
        f"Fig. 13 run: {a.periods} forcing periods, RK4 at {spp} steps/period; numba threads {numba.get_num_threads()}"
    )
    simulate(p, y0, 10, SolverOptions(spp, 1))  # compile
    t_rk4, r = best_of(lambda: simulate(p, y0, a.periods, SolverOptions(spp, 1)))
    Y_rk4 = np.column_stack([r.u, r.v, r.du, r.dv])[::10]
    t0 = time.perf_counter()
    ref = solve_ivp(rhs_uv, (0, T), y0, args=(p,), method="DOP853", rtol=1e-12, atol=1e-12, t_eval=t_eval)
    t_ref = time.perf_counter() - t0
    err_rk4 = float(np.max(np.abs(Y_rk4 - ref.y.T)))
    print(f"  reference DOP853 rtol=atol=1e-12: {t_ref:.1f} s, {ref.nfev} RHS evaluations")
    print(f"  RK4: {t_rk4 * 1e3:.1f} ms, max state error vs reference {err_rk4:.2e}")

    match = None
    for tol in (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11):
        t0 = time.perf_counter()
        s = solve_ivp(rhs_uv, (0, T), y0, args=(p,), method="DOP853", rtol=tol, atol=tol, t_eval=t_eval)
        dt = time.perf_counter() - t0
        err = float(np.max(np.abs(s.y.T - ref.y.T)))
        print(f"  DOP853 rtol=atol={tol:.0e}: {dt:.2f} s, error {err:.2e}, {s.nfev} RHS evaluations")
        if err <= err_rk4:
            match = (tol, dt, err, s.nfev)
            break
    if match is None:
        print("  no DOP853 tolerance down to 1e-11 reached the RK4 error: ratio against rtol=1e-11 (a lower bound)")
        match = (tol, dt, err, s.nfev)
    tol, dt, err, nfev = match
    print(
        f"RATIO time-to-solution solve_ivp DOP853 (rtol={tol:.0e}, error {err:.1e}) / numba RK4 (error "
        f"{err_rk4:.1e}): {dt / t_rk4:.0f}x   (target >= 100x)"
    )
    rk4_evals = 4 * spp * a.periods
    print(
        f"RATIO RHS evaluations per second: RK4 {rk4_evals / t_rk4:.2e}/s, DOP853 {nfev / dt:.2e}/s "
        f"-> {rk4_evals / t_rk4 / (nfev / dt):.0f}x"
    )

    total = 0.0
    for name in a.maps:
        spec = map_spec_from_config(name, reg["maps"][name], reg)
        n_cols = max(1, int(round(spec.n_lam * a.map_fraction)))
        step = spec.n_lam / n_cols
        compute_tile(map_spec_from_config(name, dict(reg["maps"][name], n_lam=2, n_A=2), reg), 0, 1)  # compile
        t0 = time.perf_counter()
        n_traj = 0
        if a.map_fraction >= 1.0:
            n_traj = len(compute_tile(spec, 0, 1))
        else:
            # every step-th column, as one tile of n_tiles = round(step) (columns i = tile mod n_tiles)
            n_tiles = max(1, int(round(step)))
            n_traj = len(compute_tile(spec, 0, n_tiles))
            n_cols = len(range(0, spec.n_lam, n_tiles))
        dt = (time.perf_counter() - t0) * spec.n_lam / n_cols
        total += dt
        print(
            f"map {name}: {spec.n_lam} x {spec.n_A} points, {n_cols} columns run ({n_traj} trajectories), "
            f"{'estimated ' if a.map_fraction < 1 else ''}{dt:.0f} s for the whole map"
        )
    if a.maps:
        print(
            f"RATIO regime maps build time / 10 min target: {total:.0f} s / 600 s = {total / 600:.2f} "
            f"(numba threads {numba.get_num_threads()}; the workflow adds boundaries, full-model curves and figures)"
        )


if __name__ == "__main__":
    main()
