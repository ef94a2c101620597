"""Claims B1, B1f, B2, B3: the bifurcation structure behind the paper's Hopf scenario, and the criticality text
of the Hopf rows (M3, F8c, F12, P2, P3).

The paper's weakly quasi-periodic response is "loss of stability of the periodic regime and formation of the
limit cycle through Hopf bifurcation" (section 3.2). Whether a Hopf point gives that is a local question,
answered by its first Lyapunov coefficient l₁ (sub- or supercritical) and by the branch it lies on (a Hopf
point on the saddle branch changes no stable response). All numbers come from
``results/regimes/claims/bifurcation_structure.json`` (per parameter set: codimension-two points of (11), the
largest λ of its Hopf set, the λ-intervals of its Hopf curve and of the full model's Neimark–Sacker curve
where they are supercritical and off the saddle branch) and ``hopf_criticality.csv`` (the Hopf points of
(11) and the NS points of (8) with l₁ / d at the dampings of the figures);
:func:`sloshrom.studies.claim_inputs.bifurcation_structure`.
"""

from __future__ import annotations

import math

import numpy as np

from .registry import Claim, claim, fmt, number, verdict
from .tolerances import BIFURCATION_LAMBDA_TOL

__all__ = [
    "ATLAS",
    "set_figures",
    "set_label",
    "segments_text",
    "covered",
    "criticality_text",
    "stable_side_point",
    "structure_text",
]

#: the evidence figure of the bifurcation structure (fold, Hopf and NS curves with their codim-2 points)
ATLAS = "paper_figures/atlas.png"

#: what a codim-2 point on the Hopf curve does (row B2)
_MEANS = {
    "bautin": "changes its criticality (a Bautin point, l₁ = 0)",
    "fold-hopf": "meets the fold curve (a fold–Hopf point: it passes onto the saddle branch)",
}

_KINDS = {
    "bautin": "Bautin",
    "fold-hopf": "fold–Hopf",
    "degenerate-ns": "degenerate NS (d = 0)",
    "fold-ns": "fold–NS",
    "end": "end of the box",
    "cusp": "cusp",
    "bogdanov-takens": "Bogdanov–Takens",
}


def set_figures(R, s: dict) -> tuple:
    """The figures of the paper drawn at the set ``s`` whose notebooks show its rows: Figs. 6 and 8 at the set of
    config ``fig08``, Fig. 13 at that of ``fig13`` (compared by value, as the maps are)."""
    for section, figures in (("fig08", ("fig06", "fig08")), ("fig13", ("fig13",))):
        if all(
            math.isclose(s[key], R.prm[section][key], rel_tol=1e-12, abs_tol=1e-12)
            for key in ("eps", "sigma", "beta", "k")
        ):
            return figures
    return ()


def set_label(s: dict) -> str:
    return f"(ε, σ, β, k) = ({number(s['eps'])}, {number(s['sigma'])}, {number(s['beta'])}, {number(s['k'])})"


def segments_text(segs: list[dict]) -> str:
    if not segs:
        return "none"
    return "; ".join(
        f"λ ∈ [{s['lam_lo']:.4f}, {s['lam_hi']:.4f}] (A {s['A_lo']:.3f}–{s['A_hi']:.3f}, from "
        f"{_KINDS.get(s['start'], s['start'])} to {_KINDS.get(s['end'], s['end'])})"
        for s in segs
    )


def covered(segs: list[dict], lo: float, hi: float, tol: float = BIFURCATION_LAMBDA_TOL) -> bool:
    """Whether the union of the segments' λ-intervals covers [lo, hi] (within ``tol``)."""
    x = lo
    for s in sorted(segs, key=lambda s: s["lam_lo"]):
        if s["lam_lo"] > x + tol:
            break
        x = max(x, s["lam_hi"])
    return x >= hi - tol


def _point_text(r, model: str) -> str:
    coef = "l₁" if model == "averaged" else "d"
    if r["kind"] not in ("subcritical", "supercritical"):
        return f"not computed ({r['note']})"
    return f"A = {r['A']:.3f}: {coef} = {r['l1']:+.3g}, {r['kind']}" + (" (saddle branch)" if bool(r["saddle"]) else "")


def criticality_text(R, values: dict, lam: float) -> str:
    """The Hopf points of (11) and NS points of (8) at the set of ``values`` and damping λ, with l₁ / d."""
    out = []
    for model, what in (("averaged", "(11) Hopf"), ("full", "(8) NS")):
        pts = R.hopf_points_at(values, lam, model)
        out.append(
            f"{what} at λ = {number(lam)}: "
            + ("; ".join(_point_text(r, model) for _, r in pts.iterrows()) if len(pts) else "none")
        )
    return "criticality: " + "; ".join(out)


def stable_side_point(R, values: dict, lam: float, model: str):
    """The Hopf (NS) point at λ off the saddle branch with the smallest A — where the stable periodic
    response loses stability — as a row, or None."""
    pts = R.hopf_points_at(values, lam, model)
    pts = pts[(~pts["saddle"].astype(bool)) & pts["kind"].isin(["subcritical", "supercritical"])]
    return None if pts.empty else pts.iloc[0]


def local_reason(R, values: dict, lam: float) -> str:
    """One clause: the kind of the Hopf point of (11) and NS point of (8) where the periodic response loses
    stability at λ (rows B1, B1f)."""
    h, n = stable_side_point(R, values, lam, "averaged"), stable_side_point(R, values, lam, "full")
    if h is None and n is None:
        return f"no Hopf or NS point off the saddle branch was computed at λ = {number(lam)}"
    parts = []
    if h is not None:
        parts.append(
            f"the Hopf point of (11) off the saddle branch (A = {h['A']:.3f}) is {h['kind']} (l₁ = {h['l1']:+.3g})"
        )
    if n is not None:
        parts.append(f"the full model's NS point (A = {n['A']:.3f}) is {n['kind']} (d = {n['l1']:+.3g})")
    return f"at λ = {number(lam)} " + " and ".join(parts)


def structure_text(R, values: dict) -> str:
    """Where the Hopf curve of (11) and the NS curve of (8) are supercritical off the saddle branch, at the set
    of ``values`` (rows B1, B1f), as "(11) <intervals>; (8) <intervals>"; empty if the set is not in the file."""
    s = R.structure_at(values)
    if s is None:
        return ""
    a, f = s["averaged"], s["full"]
    full = segments_text(f["supercritical_segments"]) if not f.get("error") else f"not computed ({f['error']})"
    return f"(11) {segments_text(a['supercritical_segments'])}; (8) {full}"


# ----------------------------------------------------------------------------- B1, B1f: can the scenario happen?
_SCENARIO = (
    "weak quasiperiodic response, which corresponds to loss of stability of the periodic regime and "
    "formation of the limit cycle through Hopf bifurcation"
)


def _figure_lams(R, s: dict) -> list[float]:
    """The dampings of the figure rows (hopf_criticality.csv) at the set ``s``."""
    h = R.hopf_criticality
    keep = np.ones(len(h), dtype=bool)
    for key in ("eps", "sigma", "beta", "k"):
        keep &= np.isclose(h[key].to_numpy(float), s[key], rtol=1e-12, atol=1e-12)
    return sorted(set(float(x) for x in h["lam"][keep]))


def _scenario_row(R, s: dict, cid: str, model: str) -> Claim:
    data = s[model]
    if model == "averaged":
        lo, hi = data["hopf_lam_min"], data["hopf_lambda_max"]["lam"] if data["hopf_lambda_max"] else math.nan
        curve, coef, pt = "Hopf curve of (11)", "l₁", "Hopf point of (11)"
        how = (
            "Hopf curve of (11) continued in (λ, A) (extended system), l₁ along it (Kuznetsov's formula), "
            "saddle branch = a positive non-critical eigenvalue"
        )
    else:
        lo, hi = data["ns_lam_min"], data["lam_max_ns"]
        curve, coef, pt = "Neimark–Sacker curve of the full model (8)", "d", "NS point of (8)"
        how = (
            "NS curve of the periodic orbits of (8) continued in (λ, A) (defining system of the period map), NS "
            "coefficient d along it (Kuznetsov (5.75)–(5.77)), saddle = a non-critical multiplier |μ| > 1; "
            f"ends interpolated between continuation points (λ-step ≤ {data['max_step_lam']:.3f})"
        )
    segs = data["supercritical_segments"]
    ok = covered(segs, lo, hi)
    at = []
    for lam in _figure_lams(R, s):
        inside = any(x["lam_lo"] - BIFURCATION_LAMBDA_TOL <= lam <= x["lam_hi"] + BIFURCATION_LAMBDA_TOL for x in segs)
        at.append(f"λ = {number(lam)} {'inside' if inside else 'outside'}")
    ev = (
        f"{set_label(s)}: the {curve} spans λ ∈ [{lo:.4f}, {hi:.4f}] (box λ ≥ {data['lam_range'][0]:g}); "
        f"supercritical ({coef} < 0) off the saddle branch: {segments_text(segs)}"
        + (f"; the figures' dampings: {', '.join(at)}" if at else "")
    )
    why = (
        ""
        if ok
        else (
            f"at this set the {curve} is subcritical ({coef} > 0) or on the saddle branch except on "
            f"{segments_text(segs)}: elsewhere the periodic response loses stability with no small stable "
            f"modulation born (the cycle of a subcritical point is unstable, one on the saddle branch changes no "
            "stable "
            f"response); the weakly quasi-periodic response of the paper can be born at a {pt} only in those "
            "intervals"
        )
    )
    return Claim(
        cid,
        "section 3.2, 3.2.1",
        f"(at {s['name']}) {_SCENARIO}, at every damping with Hopf points",
        f"{how}; the λ-intervals where it is supercritical and off the saddle branch (the only points "
        "where a stable periodic response gives way to a small stable modulation) must cover its λ-range "
        f"(tolerance {BIFURCATION_LAMBDA_TOL:g})",
        verdict(ok),
        ev,
        ATLAS,
        why=why,
        paper=f"the scenario at every λ of the {curve}: λ ∈ [{lo:.4f}, {hi:.4f}]",
        computed=f"supercritical off the saddle branch: {segments_text(segs)}",
        tolerance=f"these intervals cover the λ-range within {BIFURCATION_LAMBDA_TOL:g}",
        figures=set_figures(R, s),
    )


@claim("B1", family=True)
def hopf_scenario_in_the_averaged_system(R):
    """Section 3.2: a weakly quasi-periodic response forms through the Hopf bifurcation of (11) — at each
    parameter set of the structure file, the λ-intervals of the Hopf curve of (11) where it is supercritical
    (l₁ < 0) and off the saddle branch must cover the λ-range of the Hopf set."""
    return [_scenario_row(R, s, f"B1-{s['name']}", "averaged") for s in R.structure_sets()]


@claim("B1f", family=True)
def hopf_scenario_in_the_full_model(R):
    """Section 3.2 on the full model (8): the λ-intervals of its Neimark–Sacker curve where it is supercritical
    (d < 0) and off the saddle branch must cover the λ-range of the NS set (sets where it was computed)."""
    return [_scenario_row(R, s, f"B1f-{s['name']}", "full") for s in R.structure_sets() if not s["full"].get("error")]


# ----------------------------------------------------------------------------- B2: codim-2 points vs λ_cr,H
@claim("B2", family=True)
def codim2_points_below_lambda_hopf(R):
    """Addition (the paper locates no codimension-two point): one kind of Hopf point below λ_cr,H (25), as the
    paper's single scenario reads them, needs no Bautin or fold–Hopf point of (11) with λ < λ_cr,H."""
    out = []
    for s in R.structure_sets():
        lh = s["lambda_hopf_closed"]
        pts = s["averaged"]["codim2"]
        below = [q for q in pts if q["kind"] in ("bautin", "fold-hopf") and q["lam"] < lh - BIFURCATION_LAMBDA_TOL]
        ok = not below
        listed = (
            "; ".join(
                f"{_KINDS.get(q['kind'], q['kind'])} at (λ, A) = ({q['lam']:.4f}, {q['A']:.4f})"
                + (f", λ_cr,H − λ = {lh - q['lam']:.4f}" if q["kind"] in ("bautin", "fold-hopf") else "")
                for q in pts
            )
            or "none"
        )
        bt = "" if any(q["kind"] == "bogdanov-takens" for q in pts) else "; Bogdanov–Takens: none"
        does = " and ".join(sorted({_MEANS[q["kind"]] for q in below}))
        out.append(
            Claim(
                f"B2-{s['name']}",
                "section 3.2.1, eq. (25) (addition)",
                f"(at {s['name']}; addition: the paper locates no codimension-two point) the Hopf points below "
                "λ_cr,H (25) are of one kind (one scenario): no Bautin (l₁ = 0) or fold–Hopf point below λ_cr,H",
                "codimension-two points of (11) on its continued fold and Hopf curves, each solved by Newton on its "
                "own "
                f"defining system, against λ_cr,H (25) = {lh:.4f}",
                verdict(ok),
                f"{set_label(s)}: {listed}{bt}",
                ATLAS,
                paper=f"no Bautin or fold–Hopf point below λ_cr,H (25) = {lh:.4f}",
                computed=("; ".join(f"{_KINDS[q['kind']]} at λ = {q['lam']:.4f}" for q in below) or "none below it"),
                tolerance=f"λ < λ_cr,H − {BIFURCATION_LAMBDA_TOL:g}",
                figures=set_figures(R, s),
                why=""
                if ok
                else (
                    f"below λ_cr,H the Hopf curve of (11) {does}, so the Hopf points below λ_cr,H are not "
                    "all alike: the supercritical part off the saddle branch is bounded by these points "
                    "(rows B1)"
                ),
            )
        )
    return out


# ----------------------------------------------------------------------------- B3: λ_cr,H, the largest Hopf λ
@claim("B3", family=True, figures=("fig07",))
def lambda_hopf_is_the_largest_hopf_damping(R):
    """Eq. (25): "Critical damping value for existence of Hopf bifurcation λ_H,cr is obtained by equating both
    of them" — the turning point in λ of the continued Hopf curve of (11) must equal (25) within
    BIFURCATION_LAMBDA_TOL."""
    out = []
    for s in R.structure_sets():
        lh, top, full = s["lambda_hopf_closed"], s["averaged"]["hopf_lambda_max"], s["full"]
        lm = top["lam"] if top else math.nan
        ok = top is not None and abs(lm - lh) <= BIFURCATION_LAMBDA_TOL
        t1f = (
            " (row T1f)"
            if all(
                math.isclose(s[key], R.prm["fig08"][key], rel_tol=1e-12, abs_tol=1e-12)
                for key in ("eps", "sigma", "beta", "k")
            )
            else ""
        )
        fm = (
            f"; the full model's NS curve turns at λ = {fmt(full['lam_max_ns'], 4)}{t1f}"
            if not full.get("error")
            else ""
        )
        out.append(
            Claim(
                f"B3-{s['name']}",
                "section 3.2.1, eq. (25)",
                f'(at {s["name"]}) "Critical damping value for existence of Hopf bifurcation λ_H,cr is obtained by '
                'equating both of them" (the two roots of (24)): λ_H,cr (25) is the largest λ of the Hopf set',
                "largest λ of the Hopf set of (11): the λ-turning point of its continued Hopf curve (Newton on the "
                f"extended system with t_λ = 0), against (25); tolerance {BIFURCATION_LAMBDA_TOL:g}",
                verdict(ok),
                (
                    f"{set_label(s)}: turning point λ = {lm:.10f} (A = {top['A']:.4f}), (25) {lh:.10f}, difference "
                    f"{abs(lm - lh):.1e}"
                    if top
                    else f"{set_label(s)}: no turning point of a Hopf curve in the box"
                )
                + fm,
                ATLAS,
                why="" if ok else "the Hopf set of (11) reaches another damping than (25)",
                paper=f"λ_cr,H (25) = {lh:.10f}",
                computed=(f"{lm:.10f} (turning point in λ of the Hopf curve of (11))" if top else "no turning point"),
                tolerance=f"|difference| ≤ {BIFURCATION_LAMBDA_TOL:g}",
            )
        )
    return out
