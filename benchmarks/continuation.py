"""Benchmark of the (λ, A) continuation of the fold and Hopf curves of the averaged system (11).

    python benchmarks/continuation.py [--lambdas 60] [--repeat 3]

Times, on one core, ``bifurcation_curves`` + ``codim2_points`` (whole fold and Hopf curves with adaptive
pseudo-arclength steps, the cusp, Bautin and fold–Hopf points by Newton) for the Fig. 6/8 set
(ε = 0.05, k = 4/3, σ = 5, β = 5), and, as the baseline measured in the same run, the λ-grid route of the
library: ``sn_locus`` + ``hopf_locus`` (branch scan + Brent) on ``--lambdas`` values of λ in
(0, 1.05·λ_SN,cr], which gives only the points at those λ and no codimension-two point. Prints both
times and their ratio. Target: the continuation under 2 s.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from sloshrom import Params, hopf_locus, lambda_sn_critical, sn_locus  # noqa: E402
from sloshrom.averaged.continuation import bifurcation_curves, codim2_points, hopf_lambda_max  # noqa: E402
from timing import best_of  # noqa: E402  (benchmarks/timing.py)

FIG6_8 = Params(eps=0.05, sigma=5.0, beta=5.0, k=4.0 / 3.0, lam=0.4, A=1.62)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lambdas", type=int, default=60)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    p = FIG6_8

    def continuation():
        curves = bifurcation_curves(p)
        return curves, codim2_points(p, curves), hopf_lambda_max(p, curves)

    def baseline():
        lams = np.linspace(0.0, 1.05 * lambda_sn_critical(p), args.lambdas + 1)[1:]
        return [(sn_locus(p.replace(lam=lam)), hopf_locus(p.replace(lam=lam))) for lam in lams]

    t_cont, (curves, pts, turn) = best_of(continuation, args.repeat)
    t_base, _ = best_of(baseline, 1)
    print(
        f"continuation (bifurcation_curves + codim2_points + hopf_lambda_max), Fig. 6/8 set: {t_cont:.3f} s "
        f"({sum(len(c) for c in curves.fold)} fold and {sum(len(c) for c in curves.hopf)} Hopf curve points)"
    )
    for q in pts:
        print(f"  {q.kind:16s} lambda = {q.lam:.10f}  A = {q.A:.10f}  N = {q.N:.10f}")
    print(f"  Hopf lambda-max  lambda = {turn.lam:.10f}  A = {turn.A:.10f}")
    print(f"baseline sn_locus + hopf_locus on {args.lambdas} lambda values: {t_base:.3f} s")
    print(
        f"ratio baseline / continuation: {t_base / t_cont:.1f}x; target continuation < 2 s: "
        f"{'met' if t_cont < 2.0 else 'NOT met'}"
    )


if __name__ == "__main__":
    main()
