"""The computations the claim ledger (CLAIMS.md, :mod:`sloshrom.studies.claims`) reads, as job functions.

The ledger only reads result files; what it needs beyond the regime stage's results is computed here,
by jobs of :mod:`sloshrom.pipeline.jobs` (rules of ``workflow/rules/jobs.smk``, from the table of
:mod:`sloshrom.pipeline.rules`):

* :func:`fig8_branches` — for each damping of Fig. 8 (config ``fig08.lams``), the saddle-node and Hopf
  points of (11) on its fixed-point branch, and the folds and Neimark–Sacker points of the full model's
  periodic branch (claims F8a–c);
* :func:`case_sensitivity` — the regime label of every figure case re-decided with the SMR and
  regularity thresholds changed by ±:data:`SENSITIVITY` (the figure-case claims F10–F15c say when a
  label depends on that choice);
* :func:`map_sensitivity` — the per-point findings of every regime map (periodic responses, modulated kinds,
  SMR) re-decided with the same changed thresholds (a map claim whose share moves with them is fragile);
* :func:`modal_masses` — the modal masses of Fig. 2 over its depths: how fast they fall with the mode number
  (claim F2);
* :func:`bifurcation_structure` — the two-parameter bifurcation structure of (11) (codimension-two
  points, the largest λ of the Hopf set, the λ-intervals where the Hopf curve is supercritical and off
  the saddle branch) and of the full model's Neimark–Sacker curve, at the paper's parameter sets, and
  the criticality of the Hopf / NS points at the dampings of the rows that rest on them (claims B*, and
  the criticality stated in M3, F8c, F12, P2, P3).

Each is ``f(prm, inputs) -> DataFrame`` (written as CSV by the job runner), or a tuple of results.
"""

from __future__ import annotations

import json

import math

import numpy as np
import pandas as pd

from ..averaged.continuation import bifurcation_curves, codim2_points, hopf_turning_points
from ..averaged.criticality import hopf_criticality
from ..averaged.hopf import lambda_hopf_critical
from ..averaged.saddle_node import a_sn_critical, lambda_sn_critical, sn_possible
from ..full.regimes import ESCAPE_LABEL, RegimeThresholds, classify_statistics
from ..model.linear_sloshing import modal_mass_ratios
from ..model.params import Params, require
from .regime_maps import read_tiles, summarize_points
from .claims.tolerances import SENSITIVITY

__all__ = [
    "SENSITIVITY",
    "FIG8_CURVES",
    "fig8_branches",
    "SCALED_THRESHOLDS",
    "sensitivity_thresholds",
    "relabel",
    "case_sensitivity",
    "MAP_SENSITIVITY_COLUMNS",
    "map_sensitivity",
    "bifurcation_structure",
    "supercritical_segments",
    "HOPF_POINT_SECTIONS",
]

#: the curves of :func:`fig8_branches`: SN and Hopf points of (11), folds and NS points of the full model
FIG8_CURVES = ("SN", "Hopf", "fold_full", "ns_full")


def fig8_branches(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """Bifurcation points along A at each damping λ of Fig. 8 (``prm["fig08"]``: ε, σ, β, k, ``lams``, ``A_max``).

    Rows (λ, curve, A), λ in the order of ``fig08.lams`` (the panels a, b, c), for 0 < A ≤ ``A_max``
    (the range Fig. 8 is drawn on): ``SN``, ``Hopf`` — the saddle-nodes and Hopf points of (11) at that λ, on
    its fold and Hopf curves continued in (λ, A) (:func:`~sloshrom.averaged.continuation.bifurcation_curves`,
    as Fig. 8 draws them; they solve (16) and (24)); ``fold_full``, ``ns_full`` — the folds and
    Neimark–Sacker points of the 2π-periodic orbits of the full model (8), each solved on its defining system
    (:func:`~sloshrom.full.bifurcation_curves.fold_points`, :func:`~sloshrom.full.bifurcation_curves.
    neimark_sacker_points`; no averaging, no interpolation between continuation steps).
    """
    from ..full.bifurcation_curves import fold_points, neimark_sacker_points

    f8 = prm["fig08"]
    A_max = float(f8["A_max"])
    lams = [float(lam) for lam in f8["lams"]]
    # A does not enter the loci (they are values of A); 1.0 only completes the parameter set
    base = Params.from_mapping(f8, lam=lams[0], A=1.0)
    avg = bifurcation_curves(base, lam_max=max(lams) + 0.1, A_max=A_max)
    rows = []
    for lam in lams:
        p = base.replace(lam=lam)
        sn = avg.fold_at(lam)[:, 0] if lam > 0 else np.empty(0)
        hopf = avg.hopf_at(lam)[:, 0] if lam > 0 else np.empty(0)
        folds = [q.A for q in fold_points(p, A_max) if q.converged]
        ns = [q.A for q in neimark_sacker_points(p, A_max, criticality=False) if q.converged and q.complex_pair]
        curves = {"SN": sn, "Hopf": hopf, "fold_full": folds, "ns_full": ns}
        rows += [(lam, name, float(a)) for name in FIG8_CURVES for a in sorted(curves[name]) if 0 < a <= A_max]
    return pd.DataFrame(rows, columns=["lam", "curve", "A"])


#: the thresholds of :class:`~sloshrom.full.regimes.RegimeThresholds` that the sensitivity jobs scale: the SMR
#: depth and slope ratio (rule 2 of :func:`~sloshrom.full.regimes.classify_statistics`) and the regularity limits
#: on the cycle lengths and maxima (rule 3); the periodic rule 1, the cycle count and the Lyapunov limit stay
SCALED_THRESHOLDS = ("smr_depth", "smr_slope_ratio", "max_period_cv", "max_peak_cv")


def sensitivity_thresholds(thresholds: RegimeThresholds) -> list[tuple[float, RegimeThresholds]]:
    """(factor, thresholds) for factor = 1 − :data:`SENSITIVITY`, 1 + :data:`SENSITIVITY`: ``thresholds`` with
    those of :data:`SCALED_THRESHOLDS` multiplied by the factor (both sensitivity jobs scale them here)."""
    return [
        (
            f,
            RegimeThresholds.from_mapping(
                {**thresholds.as_dict(), **{k: getattr(thresholds, k) * f for k in SCALED_THRESHOLDS}}
            ),
        )
        for f in (1 - SENSITIVITY, 1 + SENSITIVITY)
    ]


def relabel(traj: pd.DataFrame, thresholds: RegimeThresholds) -> np.ndarray:
    """The regime label of every trajectory (row) of ``traj`` (a regime map tile,
    :func:`~sloshrom.studies.regime_maps.compute_tile`) decided again from its stored statistics with
    ``thresholds``: *escape* where it escaped, else :func:`~sloshrom.full.regimes.classify_statistics` of its
    depth D, D₁, D₂, cycles, period_cv, peak_cv, slope_ratio, ``converged`` and ``lle`` — as
    :func:`~sloshrom.full.regimes.regime_statistics_many` labelled it."""
    escaped = traj["escaped"].astype(bool).to_numpy() if "escaped" in traj else np.zeros(len(traj), dtype=bool)
    stats = ["depth", "depth_first", "depth_second", "cycles", "period_cv", "peak_cv", "slope_ratio"]
    rows = traj[[*stats, "converged", "lle"]].to_dict("records")
    return np.array(
        [
            ESCAPE_LABEL if e else classify_statistics(r, bool(r["converged"]), r["lle"], thresholds)
            for r, e in zip(rows, escaped)
        ],
        dtype=object,
    )


def case_sensitivity(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """The label of every figure case (``inputs[0]``: figure_cases.csv) with the thresholds
    ``prm["thresholds"]`` (config ``regimes.thresholds``) whose SMR depth and slope ratio and regularity
    limits (cycle-length and cycle-maximum variation) are scaled by 1 ∓ :data:`SENSITIVITY`
    (:func:`sensitivity_thresholds`).

    Rows (case, factor, regime), two per case. The envelope statistics are those of the file: only the
    decision rule of :func:`~sloshrom.full.regimes.classify_statistics` is re-applied, no simulation.
    """
    cases = pd.read_csv(inputs[0])
    scaled = sensitivity_thresholds(RegimeThresholds.from_mapping(prm["thresholds"]))
    rows = []
    for _, case in cases.iterrows():
        st = case.to_dict()
        for factor, t in scaled:
            rows.append((st["case"], factor, classify_statistics(st, bool(st["converged"]), st["lle"], t)))
    return pd.DataFrame(rows, columns=["case", "factor", "regime"])


#: the columns of :func:`map_sensitivity`: the map, the factor, and those of points.csv
#: (:func:`~sloshrom.studies.regime_maps.summarize_points`) that the labels decide
MAP_SENSITIVITY_COLUMNS = [
    "map",
    "factor",
    "i",
    "j",
    "lam",
    "A",
    "n_periodic_found",
    "modulated_found",
    "smr_found",
    "found",
]


def map_sensitivity(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """What every regime map finds at each grid point (λ, A) when its trajectories are labelled with the
    thresholds ``prm["thresholds"]`` (config ``regimes.thresholds``) scaled by 1 ∓ :data:`SENSITIVITY` as in
    :func:`case_sensitivity` (:func:`sensitivity_thresholds`).

    ``inputs``: the tiles of the maps (results/regimes/maps/<map>/tile_<t>.csv), ``prm["input_maps"]`` the map
    of each. Each trajectory's label is decided again from its stored envelope statistics (:func:`relabel`:
    the decision rule of :func:`~sloshrom.full.regimes.classify_statistics`, no simulation) and the points
    are merged from them as the map stage merges them (:func:`~sloshrom.studies.regime_maps.read_tiles`,
    :func:`~sloshrom.studies.regime_maps.summarize_points` with ``prm["state_tol"]``). Only the modulated
    labels move (weak-qp, SMR, irregular: rule 1 of periodic responses is not scaled), so ``n_periodic_found``
    and ``found`` stay those of points.csv and ``modulated_found``, ``smr_found`` may change.

    Rows (:data:`MAP_SENSITIVITY_COLUMNS`): one per map, factor and point, the maps in the order of the
    inputs, the factors ascending, the points in (i, j) order; the columns as in points.csv.
    """
    maps = list(prm["input_maps"])
    require(len(maps) == len(inputs), "input_maps", maps, f"one map name per input ({len(inputs)})", "map_sensitivity")
    scaled = sensitivity_thresholds(RegimeThresholds.from_mapping(prm["thresholds"]))
    parts = []
    for name in dict.fromkeys(maps):
        traj = read_tiles([f for f, m in zip(inputs, maps) if m == name])
        for factor, t in scaled:
            pts = summarize_points(traj.assign(regime=relabel(traj, t)), prm["state_tol"])
            parts.append(pts.assign(map=name, factor=factor)[MAP_SENSITIVITY_COLUMNS])
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=MAP_SENSITIVITY_COLUMNS)


# ----------------------------------------------------------------------------- Fig. 2 (claim F2)
def modal_masses(prm: dict, inputs: list[str]) -> dict:
    """Fig. 2: the first three antisymmetric modal masses m_n/m_F = 2 tanh(ξ_n h/R)/(ξ_n(ξ_n² − 1) h/R) (Dodge,
    :func:`~sloshrom.model.linear_sloshing.modal_mass_ratios`) on the depths Fig. 2 draws (config ``fig02``:
    ``n_points`` values of h/R from ``h_over_R_min`` to ``h_over_R_max``), and how fast they fall: the largest
    m₂/m₁ and m₃/m₂ over those depths, and the smallest share of the first mode in the three."""
    f = prm["fig02"]
    h = np.linspace(f["h_over_R_min"], f["h_over_R_max"], f["n_points"])
    m = modal_mass_ratios(h, 3)
    return {
        "h_over_R": [float(h[0]), float(h[-1])],
        "n_points": int(f["n_points"]),
        "m1_mF": [float(m[0].min()), float(m[0].max())],
        "m2_m1_max": float((m[1] / m[0]).max()),
        "m3_m2_max": float((m[2] / m[1]).max()),
        "m1_share_min": float((m[0] / m.sum(axis=0)).min()),
    }


# ----------------------------------------------------------------------------- Figs. 10–12 on the SIM (claim SIM1)
#: the figures section 4 says show the "slow flow evolution on the SIM"
SIM_FIGURES = ("fig10", "fig11", "fig12")


def sim_distance(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """Section 4: Figs. 10–12 show the "slow flow evolution on the SIM" (31) — how far the slow trajectory of the
    full model (the period means of φ₁, φ₂ (9) on the plane (N, 4|C|²),
    :func:`~sloshrom.averaged.slow_invariant_manifold.trajectory_on_sim`) lies from the SIM (31) (ε → 0,
    :func:`~sloshrom.averaged.slow_invariant_manifold.sim_curve`) and from the slow manifold of (11) at the run's ε
    (:func:`~sloshrom.averaged.slow_invariant_manifold.sim_curve_averaged`), over the second half of each run of
    the figure's section (its state, ``periods``, ``steps_per_period``, ``samples_per_period``). One row per run:
    the median relative residual |4|C|² − curve(N)| / 4|C|² from each manifold."""
    from ..averaged.slow_invariant_manifold import sim_curve, sim_curve_averaged, trajectory_on_sim
    from ..full.simulation import SolverOptions, simulate
    from .regime_cases import figure_cases

    rows = []
    for name, p, y0 in figure_cases(prm, SIM_FIGURES):
        c = prm[name.rstrip("ab")]
        spp = int(c["samples_per_period"])
        r = simulate(
            p, y0, int(c["periods"]), SolverOptions(steps_per_period=int(c["steps_per_period"]), samples_per_period=spp)
        )
        _, N, C4 = trajectory_on_sim(r, spp, spp)
        half = slice(len(N) // 2, None)
        N, C4 = N[half], C4[half]
        rel = lambda curve: float(np.median(np.abs(C4 - curve) / C4))  # noqa: E731
        rows.append(
            {
                "case": name,
                "eps": p.eps,
                "residual_sim31": rel(sim_curve(N, p.lam, p.k)),
                "residual_sim11": rel(sim_curve_averaged(N, p)),
                "n": int(len(N)),
            }
        )
    return pd.DataFrame(rows)


# ----------------------------------------------------------------------------- the regions after (20) (claim SN3)
#: the regions of σ with saddle-nodes as the text after (20) states them: (sign of k, β̄ range) -> the predicate of
#: σ (σ₂ = β̄/(β̄ − 1)), with the paper's words
SN_REGIONS_STATED = {
    (1, "beta_bar>1"): ("1 < σ < β̄/(β̄−1)", lambda s, s2: (1 < s) & (s < s2)),
    (1, "0<beta_bar<1"): ("σ < β̄/(β̄−1) or σ > 1", lambda s, s2: (s < s2) | (s > 1)),
    (-1, "0<beta_bar<1"): ("β̄/(β̄−1) < σ < 1", lambda s, s2: (s2 < s) & (s < 1)),
    (-1, "beta_bar>1"): ("σ < 0 or σ > β̄/(β̄−1)", lambda s, s2: (s < 0) | (s > s2)),
    (1, "beta_bar=0"): ("σ < 0 or σ > 1", lambda s, s2: (s < 0) | (s > 1)),
}


def sn_regions(prm: dict, inputs: list[str]) -> pd.DataFrame:
    """The text after (20): where (11) has saddle-nodes in σ, for k > 0 and k < 0 and β̄ above and below 1 (and
    the special case β̄ = 0, k > 0 of [48]) — the stated region against (19) itself (:func:`~sloshrom.averaged.
    saddle_node.sn_possible`: k·(σ/(1−σ) + β̄) < 0) on the σ grid of the errata figure (config ``errata``:
    ``figure.sigma_min``, ``sigma_max``, ``n_sigma``; β̄ = ``small_beta_bar``, ``softening_beta_bar``; |k| and ε
    of ``fig08``). One row per case: the stated region, the grid points where it and (19) disagree, and their
    σ-range."""
    e, f8 = prm["errata"], prm["fig08"]
    sig = np.linspace(e["figure"]["sigma_min"], e["figure"]["sigma_max"], e["figure"]["n_sigma"])
    sig = sig[sig != 1.0]
    bars = {"beta_bar>1": e["softening_beta_bar"], "0<beta_bar<1": e["small_beta_bar"], "beta_bar=0": 0.0}
    rows = []
    for (sign, which), (words, stated) in SN_REGIONS_STATED.items():
        bb, k = bars[which], sign * abs(f8["k"])
        s2 = bb / (bb - 1.0)
        derived = np.array(
            [sn_possible(Params(eps=f8["eps"], k=k, sigma=float(x), beta=bb / f8["eps"], lam=0.1, A=1.0)) for x in sig]
        )
        off = sig[stated(sig, s2) != derived]
        rows.append(
            {
                "k_sign": sign,
                "case": which,
                "beta_bar": bb,
                "stated": words,
                "n_sigma": len(sig),
                "n_disagree": len(off),
                "sigma_lo": float(off.min()) if len(off) else math.nan,
                "sigma_hi": float(off.max()) if len(off) else math.nan,
            }
        )
    return pd.DataFrame(rows)


# ----------------------------------------------------------------------------- bifurcation structure (claims B*)
#: the config sections whose dampings the criticality rows are computed at: section -> (the key of its
#: β, the key of its damping or list of dampings) — Fig. 6b's points (β = beta_points, λ = lam_points),
#: the panels of Fig. 8 (lams), the case of Fig. 12 (lam)
HOPF_POINT_SECTIONS = {"fig06": ("beta_points", "lam_points"), "fig08": ("beta", "lams"), "fig12": ("beta", "lam")}

#: the columns of the criticality table (second output of :func:`bifurcation_structure`)
HOPF_POINT_COLUMNS = [
    "model",
    "section",
    "eps",
    "sigma",
    "beta",
    "k",
    "lam",
    "A",
    "N",
    "omega",
    "l1",
    "kind",
    "saddle",
    "note",
]


def supercritical_segments(lam, A, crit, saddle_test, names, exact=(), turns=()) -> list[dict]:
    """The maximal runs of consecutive points of a bifurcation curve (in continuation order: ``lam``,
    ``A``) where it is supercritical (``crit`` < 0: l₁ of (11), or the NS coefficient d of (8)) and not
    on the saddle branch (``saddle_test`` ≤ 0: the largest real part of the non-critical eigenvalues of
    (11), or the largest modulus − 1 of the non-critical multipliers of (8)).

    A run ends where ``crit`` changes sign (``names[0]``: a Bautin / degenerate NS point) or
    ``saddle_test`` does (``names[1]``: a fold–Hopf / fold–NS point), or at an end of the curve
    ("end"). The end point is the nearest point of ``exact`` (codimension-two points (kind, λ, A) solved
    from their own defining systems) of that kind within the bracketing step, else the linear
    interpolation of the test function that changed sign. ``turns`` ((λ, A) of turning points in λ) inside
    a run widen its λ-range. Each segment: lam_lo, lam_hi, A_lo, A_hi, start, end (the kinds of its ends),
    and the λ, A of its ends."""
    lam, A = np.asarray(lam, float), np.asarray(A, float)
    crit, sad = np.asarray(crit, float), np.asarray(saddle_test, float)
    good = (crit < 0) & (sad <= 0)
    segs = []

    def end_point(i, j):
        # the transition between the points i (good) and j (not good)
        kind = names[1] if (sad[i] <= 0) != (sad[j] <= 0) else names[0]
        test = sad if kind == names[1] else crit
        lo_l, hi_l = sorted((lam[i], lam[j]))
        lo_a, hi_a = sorted((A[i], A[j]))
        step = math.hypot(lam[j] - lam[i], A[j] - A[i])
        near = [
            (math.hypot(el - 0.5 * (lam[i] + lam[j]), ea - 0.5 * (A[i] + A[j])), el, ea)
            for k, el, ea in exact
            if k == kind
        ]
        near = [x for x in near if x[0] <= step]
        if near:
            _, el, ea = min(near)
            return kind, float(el), float(ea)
        ti, tj = test[i], test[j]
        s = ti / (ti - tj) if np.isfinite(ti) and np.isfinite(tj) and ti != tj else 0.5
        return kind, float(lam[i] + s * (lam[j] - lam[i])), float(A[i] + s * (A[j] - A[i]))

    i = 0
    n = len(lam)
    while i < n:
        if not good[i]:
            i += 1
            continue
        j = i
        while j + 1 < n and good[j + 1]:
            j += 1
        start = ("end", float(lam[i]), float(A[i])) if i == 0 else end_point(i, i - 1)
        end = ("end", float(lam[j]), float(A[j])) if j == n - 1 else end_point(j, j + 1)
        ls = [start[1], end[1], *lam[i : j + 1]]
        As = [start[2], end[2], *A[i : j + 1]]
        for tl, ta in turns:
            if min(As) - 1e-9 <= ta <= max(As) + 1e-9 and min(ls) - 0.05 <= tl:
                ls.append(tl)
        segs.append(
            {
                "lam_lo": float(min(ls)),
                "lam_hi": float(max(ls)),
                "A_lo": float(min(As)),
                "A_hi": float(max(As)),
                "start": start[0],
                "end": end[0],
                "lam_start": start[1],
                "A_start": start[2],
                "lam_end": end[1],
                "A_end": end[2],
            }
        )
        i = j + 1
    return segs


def _noncritical_multipliers(mu) -> np.ndarray:
    """The multipliers of a Neimark–Sacker point other than its critical pair (the pair whose product is
    nearest 1, i.e. nearest the unit circle as a complex-conjugate pair)."""
    mu = np.asarray(mu, complex)
    pairs = [(i, j) for i in range(len(mu)) for j in range(i + 1, len(mu))]
    i, j = min(pairs, key=lambda ij: abs(mu[ij[0]] * mu[ij[1]] - 1) + abs(mu[ij[0]] - np.conj(mu[ij[1]])))
    return np.delete(mu, [i, j])


def _averaged_structure(p) -> dict:
    """Codim-2 points, the largest λ of the Hopf set and the supercritical non-saddle segments of (11)."""
    from ..averaged.continuation import SlowFlowField

    curves = bifurcation_curves(p)
    pts = codim2_points(p, curves)
    vf = SlowFlowField(p)
    n = vf.n
    turns = [t for c in curves.hopf_curves for t in hopf_turning_points(c, 0)]
    segs, lam_min = [], math.inf
    for c in curves.hopf_curves:
        lam, A, l1 = c.data[:, 0], c.data[:, 1], c.data[:, 4]
        lam_min = min(lam_min, float(lam.min()))
        sad = []
        for u in c.u:
            y, om, a = u[:n], u[3 * n], u[3 * n + 1 :]
            ev = np.linalg.eigvals(vf.jac(y, a))
            other = sorted(ev, key=lambda m: abs(abs(m.imag) - om) + abs(m.real))[2:]
            sad.append(max(m.real for m in other))
        segs += supercritical_segments(
            lam,
            A,
            l1,
            sad,
            ("bautin", "fold-hopf"),
            exact=[(q.kind, q.lam, q.A) for q in pts],
            turns=[(t.lam, t.A) for t in turns],
        )
    top = max(turns, key=lambda t: t.lam) if turns else None
    # the closed forms (17), (18) of the cusp of the SN contour (16), where saddle-nodes exist (19)
    sn = {"lam": lambda_sn_critical(p), "A": a_sn_critical(p)} if sn_possible(p) else None
    return {
        "sn_closed": sn,
        "lam_range": list(curves.lam_range),
        "A_max": curves.A_max,
        "hopf_curves": len(curves.hopf_curves),
        "fold_curves": len(curves.fold_curves),
        "hopf_lam_min": lam_min if curves.hopf_curves else math.nan,
        "hopf_lambda_max": ({"lam": top.lam, "A": top.A, "N": top.N, "residual": top.residual} if top else None),
        "codim2": [{"kind": q.kind, "lam": q.lam, "A": q.A, "N": q.N, "residual": q.residual} for q in pts],
        "supercritical_segments": sorted(segs, key=lambda s: s["lam_lo"]),
    }


def _full_structure(p, A_max: float, full_model: dict) -> dict:
    """The full model's NS curve in (λ, A) (:func:`~sloshrom.full.bifurcation_curves.full_bifurcation_curves`),
    the NS coefficient d and the non-critical multipliers at each of its points, and its supercritical
    non-saddle segments; ``error`` if the computation failed."""
    from ..full.bifurcation_curves import full_bifurcation_curves, ns_lyapunov_coefficient, strong_resonances
    from ..full.periodic_orbits import period_map

    lam_range = (float(full_model["lam_min"]), float(full_model["lam_max"]))
    out = {"lam_range": list(lam_range), "A_max": A_max, "error": None}
    try:
        c = full_bifurcation_curves(p, lam_range, A_max)
        ns = c.ns
        d, sad = [], []
        for _, r in ns.iterrows():
            q = p.replace(lam=float(r["lam"]), A=float(r["A"]))
            y = r[["u", "v", "du", "dv"]].to_numpy(float)
            d.append(ns_lyapunov_coefficient(q, y)[0])
            sad.append(float(np.max(np.abs(_noncritical_multipliers(np.linalg.eigvals(period_map(q, y)[1]))))) - 1.0)
        lam, A = ns["lam"].to_numpy(float), ns["A"].to_numpy(float)
        turns = [(c.lam_max_ns, float(A[np.argmax(lam)]))] if len(lam) and np.isfinite(c.lam_max_ns) else []
        segs = supercritical_segments(lam, A, d, sad, ("degenerate-ns", "fold-ns"), turns=turns)
        out.update(
            lam_max_ns=c.lam_max_ns,
            lam_max_fold=c.lam_max_fold,
            ns_points=len(ns),
            ns_lam_min=float(lam.min()) if len(lam) else math.nan,
            max_step_lam=float(np.max(np.abs(np.diff(lam)))) if len(lam) > 1 else math.nan,
            ends={k: list(v) for k, v in c.ends.items()},
            supercritical_segments=segs,
            theta_range=[float(ns["theta"].min()), float(ns["theta"].max())] if len(ns) else [],
            resonances=strong_resonances(ns).to_dict("records"),
        )
    except Exception as exc:  # noqa: BLE001 - the ledger states that the full model was not computed, and why
        out["error"] = f"{type(exc).__name__}: {exc}"
    return out


def _distance(p, prm: dict, A_max: float) -> list[dict]:
    """How far the full model's folds and NS points lie from the SN and Hopf points of (11) at the dampings
    the paper draws (Figs. 6b, 8, 12: ``fig06.lam_points``, ``fig08.lams``, ``fig12.lam``), paired in order of A
    (:func:`~sloshrom.full.bifurcation_curves.distance_to_averaged`)."""
    from ..full.bifurcation_curves import distance_to_averaged

    lams = sorted({float(x) for x in [*prm["fig08"]["lams"], prm["fig06"]["lam_points"], prm["fig12"]["lam"]]})
    df = distance_to_averaged(p, lams, A_max)
    return json.loads(df.to_json(orient="records", double_precision=15))  # NaN (no partner) as null


def _hopf_rows(p, section: str, A_max: float) -> list[dict]:
    """The Hopf points of (11) (l₁, kind, saddle: :func:`~sloshrom.averaged.criticality.hopf_criticality`)
    and the NS points of (8) with their coefficient d (:func:`~sloshrom.full.bifurcation_curves.neimark_sacker_points`)
    at λ = p.lam, all A ≤ A_max."""
    from ..full.bifurcation_curves import neimark_sacker_points

    base = {"section": section, "eps": p.eps, "sigma": p.sigma, "beta": p.beta, "k": p.k, "lam": p.lam}
    rows = [
        {
            **base,
            "model": "averaged",
            "A": h.A,
            "N": h.N,
            "omega": h.omega,
            "l1": h.l1,
            "kind": h.kind,
            "saddle": h.saddle,
            "note": "",
        }
        for h in hopf_criticality(p)
        if h.A <= A_max
    ]
    try:
        for q in neimark_sacker_points(p, A_max):
            if not (q.converged and q.complex_pair):
                continue
            sad = bool(np.any(np.abs(_noncritical_multipliers(q.multipliers)) > 1.0))
            rows.append(
                {
                    **base,
                    "model": "full",
                    "A": q.A,
                    "N": q.N,
                    "omega": q.theta,
                    "l1": q.lyapunov,
                    "kind": q.criticality,
                    "saddle": sad,
                    "note": "",
                }
            )
    except Exception as exc:  # noqa: BLE001
        rows.append(
            {
                **base,
                "model": "full",
                "A": math.nan,
                "N": math.nan,
                "omega": math.nan,
                "l1": math.nan,
                "kind": "not computed",
                "saddle": False,
                "note": f"{type(exc).__name__}: {exc}",
            }
        )
    return rows


def bifurcation_structure(prm: dict, inputs: list[str]):
    """The bifurcation structure behind the Hopf rows of the ledger. Two results:

    1. (JSON) ``{"sets": [...]}``, one entry per parameter set of ``prm["parameter_sets"]`` (a list of
       {name, ε, σ, β, k}, in order: the sets of Figs. 6/8 and 13 from config ``parameter_sets``), with its
       name and values and: the closed form λ_H,cr (25)
       (``lambda_hopf_closed``); ``averaged`` — for (11), on the box of
       :func:`~sloshrom.averaged.continuation.bifurcation_curves` (its defaults), the codimension-two
       points (cusp, Bautin, fold–Hopf, Bogdanov–Takens; :func:`~sloshrom.averaged.continuation.codim2_points`),
       the largest λ of the Hopf set (turning point of the Hopf curve, as
       :func:`~sloshrom.averaged.continuation.hopf_lambda_max`), and the segments of the Hopf curve where it is
       supercritical (l₁ < 0) and not on the saddle branch (:func:`supercritical_segments`) — the only places
       where a small stable limit cycle of (11), a weakly quasi-periodic response of (8), is born from a
       stable periodic response; ``full`` — the same for the Neimark–Sacker curve of the full model (8),
       λ ∈ [``full_model.lam_min``, ``full_model.lam_max``] (config ``regimes: full_model``), A ≤ ``fig08.A_max``
       (NS coefficient d, non-critical multipliers), with
       ``error`` set if it could not be computed.
    2. (CSV) the Hopf points of (11) and the NS points of (8) with their criticality at the dampings of the
       sections of :data:`HOPF_POINT_SECTIONS` (``prm["fig06"]``, ``prm["fig08"]``, ``prm["fig12"]``), each at
       that section's own set; columns :data:`HOPF_POINT_COLUMNS` (``omega``: ω of (11), θ of (8); ``l1``:
       l₁ of (11), d of (8)).
    """
    from ..model.params import Params

    A_max = float(prm["fig08"]["A_max"])
    sets = []
    for values in prm["parameter_sets"]:
        p = Params.from_mapping(values, lam=0.1, A=1.0)  # λ, A are the axes: 0.1, 1.0 only complete the set
        sets.append(
            {
                "name": values["name"],
                **{key: float(values[key]) for key in ("eps", "sigma", "beta", "k")},
                "lambda_hopf_closed": lambda_hopf_critical(p),
                "averaged": _averaged_structure(p),
                "full": _full_structure(p, A_max, prm["full_model"]),
                "distance": _distance(p, prm, A_max),
            }
        )
    rows = []
    for section, (beta_key, lam_key) in HOPF_POINT_SECTIONS.items():
        sec = prm[section]
        lams = sec[lam_key] if isinstance(sec[lam_key], list) else [sec[lam_key]]
        for lam in lams:
            p = Params.from_mapping(sec, beta=float(sec[beta_key]), lam=float(lam), A=1.0)
            rows += _hopf_rows(p, section, A_max)
    return {"sets": sets}, pd.DataFrame(rows, columns=HOPF_POINT_COLUMNS)
