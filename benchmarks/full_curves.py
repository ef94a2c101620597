"""Benchmark of the full model's fold and Neimark–Sacker curves in (λ, A) (the atlas notebook's full-model part).

    python benchmarks/full_curves.py [--repeat 3] [--baseline f543e02]

Times, on one core, :func:`sloshrom.full.bifurcation_curves.full_bifurcation_curves` for both panels of the
atlas (notebooks/atlas_bifurcations.ipynb): the Fig. 6/8 set (ε = 0.05, k = 4/3, σ = 5, β = 5; λ in
(0.05, 0.7), A ≤ 2.5) and the Fig. 13 set (σ = 0, β = 1; λ in (0.05, 0.6), A ≤ 1), continuation step
ds_max = 0.005 as in the notebook. The baseline, measured in the same run, is the same function as it is
in ``--baseline`` (a git revision; default f543e02, the version that evaluated the defining system one point
at a time and validated a Params per period map), loaded from ``git show`` into a temporary module over the
same kernels and the same (current) Params, whose validation got cheaper in the same change, so the ratio is
that of the continuation code alone. The two runs alternate, and the best of ``--repeat`` is kept for each.

Prints both times per panel, their ratio, and whether the returned fold and NS point tables (and the largest
λ of each curve) are identical; if not, the largest relative difference of the points. Run from the
repository root.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from sloshrom import Params  # noqa: E402
from sloshrom.full import bifurcation_curves as current  # noqa: E402
from sloshrom.full.periodic_orbits import period_map  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MODULE = "src/sloshrom/full/bifurcation_curves.py"
#: the atlas notebook's two panels (its ``panels`` parameter) with its full_lam_min and full_ds_max
PANELS = {
    "a (Fig. 6/8 set)": (dict(eps=0.05, k=4.0 / 3.0, sigma=5.0, beta=5.0), (0.05, 0.7), 2.5),
    "b (Fig. 13 set)": (dict(eps=0.05, k=4.0 / 3.0, sigma=0.0, beta=1.0), (0.05, 0.6), 1.0),
}
DS_MAX = 0.005


def load_baseline(rev: str):
    """The module ``MODULE`` as it is at git revision ``rev``, imported inside the package sloshrom.full (its
    relative imports resolve to today's kernels, parameters and branch continuation)."""
    src = subprocess.run(
        ["git", "show", f"{rev}:{MODULE}"], cwd=ROOT, check=True, capture_output=True, text=True
    ).stdout
    path = Path(tempfile.mkdtemp()) / "bifurcation_curves_baseline.py"
    path.write_text(src)
    name = "sloshrom.full._bifurcation_curves_baseline"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up while the class is made
    spec.loader.exec_module(module)
    return module


def run(module, panel):
    base, lam_range, A_max = PANELS[panel]
    p = Params.from_mapping(base, lam=0.002, A=0.0)
    t0 = time.perf_counter()
    out = module.full_bifurcation_curves(p, lam_range=lam_range, A_max=A_max, ds_max=DS_MAX)
    return time.perf_counter() - t0, out


def difference(a, b) -> tuple[bool, float]:
    """(identical, largest relative difference) of the fold and NS tables and largest λ of two results."""
    same, rel = True, 0.0
    for name in ("fold", "ns"):
        x, y = getattr(a, name), getattr(b, name)
        if not (x.shape == y.shape and list(x.columns) == list(y.columns)):
            return False, np.inf
        same &= x.equals(y)
        num = x.select_dtypes("number").to_numpy(float)
        ref = y.select_dtypes("number").to_numpy(float)
        if num.size:
            rel = max(rel, float(np.max(np.abs(num - ref) / (1e-300 + np.abs(ref)), initial=0.0)))
    for name in ("lam_max_fold", "lam_max_ns"):
        x, y = getattr(a, name), getattr(b, name)
        same &= bool(x == y or (np.isnan(x) and np.isnan(y)))
    return bool(same), rel


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--baseline", default="f543e02", help="git revision of the baseline module")
    args = ap.parse_args()
    baseline = load_baseline(args.baseline)
    period_map(Params(eps=0.05, sigma=5.0, beta=5.0, k=4.0 / 3.0, lam=0.1, A=1.0), np.zeros(4))  # compile/load first
    total = {"new": 0.0, "baseline": 0.0}
    for panel in PANELS:
        best = {"new": np.inf, "baseline": np.inf}
        out = {}
        for _ in range(args.repeat):
            for key, module in (("new", current), ("baseline", baseline)):
                t, out[key] = run(module, panel)
                best[key] = min(best[key], t)
        same, rel = difference(out["new"], out["baseline"])
        total = {k: total[k] + best[k] for k in total}
        print(
            f"panel {panel}: {len(out['new'].fold)} fold and {len(out['new'].ns)} NS points; "
            f"new {best['new']:.3f} s, baseline ({args.baseline}) {best['baseline']:.3f} s, "
            f"ratio {best['baseline'] / best['new']:.2f}x; results identical: {same}"
            + ("" if same else f" (largest relative difference {rel:.1e})")
        )
    print(
        f"both panels: new {total['new']:.3f} s, baseline {total['baseline']:.3f} s, "
        f"ratio {total['baseline'] / total['new']:.2f}x (target >= 2x)"
    )


if __name__ == "__main__":
    main()
