"""Claims B2, B3: the bifurcation structure behind the paper's Hopf scenario, and the criticality text of the
Hopf rows (M3, F12, P2, P3).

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


from .registry import Claim, claim, fmt, number, verdict
from .tolerances import BEYOND, averaging_rtol, bifurcation_lambda_tol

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


def covered(segs: list[dict], lo: float, hi: float, tol: float | None = None) -> bool:
    """Whether the union of the segments' λ-intervals covers [lo, hi] (within ``tol``; default
    :func:`~.tolerances.bifurcation_lambda_tol`)."""
    tol = bifurcation_lambda_tol() if tol is None else tol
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
    stability at λ (row M3)."""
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
    of ``values`` (row M3), as "(11) <intervals>; (8) <intervals>"; empty if the set is not in the file."""
    s = R.structure_at(values)
    if s is None:
        return ""
    a, f = s["averaged"], s["full"]
    full = segments_text(f["supercritical_segments"]) if not f.get("error") else f"not computed ({f['error']})"
    return f"(11) {segments_text(a['supercritical_segments'])}; (8) {full}"


# ----------------------------------------------------------------------------- B2: codim-2 points vs λ_cr,H
@claim("B2", family=True, kind=BEYOND)
def codim2_points_below_lambda_hopf(R):
    """Beyond the paper (it locates no codimension-two point): one kind of Hopf point below λ_cr,H (25), as the
    paper's single scenario reads them, needs no Bautin or fold–Hopf point of (11) with λ < λ_cr,H."""
    out = []
    tol = bifurcation_lambda_tol()
    for s in R.structure_sets():
        lh = s["lambda_hopf_closed"]
        pts = s["averaged"]["codim2"]
        below = [q for q in pts if q["kind"] in ("bautin", "fold-hopf") and q["lam"] < lh - tol]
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
                "section 3.2.1, eq. (25)",
                "the Hopf points of (11) below λ_cr,H (25) are of one kind (the paper's one scenario): no Bautin "
                "(l₁ = 0) or fold–Hopf point below λ_cr,H",
                "codimension-two points of (11) on its continued fold and Hopf curves, each solved by Newton on its "
                "own "
                f"defining system, against λ_cr,H (25) = {lh:.4f}",
                verdict(ok),
                f"{set_label(s)}: {listed}{bt}",
                ATLAS,
                paper=f"no Bautin or fold–Hopf point below λ_cr,H (25) = {lh:.4f}",
                computed=("; ".join(f"{_KINDS[q['kind']]} at λ = {q['lam']:.4f}" for q in below) or "none below it"),
                tolerance=f"λ < λ_cr,H − {tol:g}",
                figures=set_figures(R, s),
                why=""
                if ok
                else (
                    f"below λ_cr,H the Hopf curve of (11) {does}, so the Hopf points below λ_cr,H are not "
                    "all alike: the supercritical part off the saddle branch is bounded by these points "
                    "(row M3)"
                ),
                cause="" if ok else "codim2",
            )
        )
    return out


# ----------------------------------------------------------------------------- SN2: A_SN,cr, the cusp
@claim(
    "SN2",
    family=True,
    figures=("fig04", "fig05"),
    quote="The maximum value of A is calculated by eliminating the discriminant of equation (16) as a polynomial in "
    "λ , and taking the higher value obtained",
    place="section 3.1.1, eq. (18)",
    reading="A_SN,cr (18) (with its absolute value restored, ERRATA.md) and λ_SN,cr (17) are the cusp of the SN "
    "contour (16) of (11): the codimension-two cusp point of its continued fold curve, at every parameter set "
    "of the paper with saddle-nodes",
)
def a_sn_is_the_cusp(R):
    """Eqs. (17), (18): the largest A (and λ) of the SN contour — the cusp of the continued fold curve of (11),
    solved by Newton on its own defining system, must equal (18), (17) within the bifurcation tolerance
    (relative for A)."""
    out = []
    tol = bifurcation_lambda_tol()
    for s in R.structure_sets():
        sn = s["averaged"].get("sn_closed")
        if not sn:
            continue
        cusps = [q for q in s["averaged"]["codim2"] if q["kind"] == "cusp"]
        c = min(cusps, key=lambda q: abs(q["A"] - sn["A"])) if cusps else None
        ok = c is not None and abs(c["A"] - sn["A"]) <= tol * sn["A"] and abs(c["lam"] - sn["lam"]) <= tol
        out.append(
            Claim(
                f"SN2-{s['name']}",
                "section 3.1.1, eq. (18)",
                "A_SN,cr (18) and λ_SN,cr (17) are the cusp of the SN contour (16)",
                "the cusp of the continued fold curve of (11) (Newton on its defining system) against (17), (18)",
                verdict(ok),
                (
                    f"{set_label(s)}: cusp at (λ, A) = ({c['lam']:.10f}, {c['A']:.10f}); (17), (18): "
                    f"({sn['lam']:.10f}, {sn['A']:.10f})"
                    if c
                    else f"{set_label(s)}: no cusp on the fold curve of (11) in the box"
                ),
                ATLAS,
                paper=f"A_SN,cr (18) = {sn['A']:.6f}, λ_SN,cr (17) = {sn['lam']:.6f}",
                computed=f"cusp at A = {c['A']:.6f}, λ = {c['lam']:.6f}" if c else "no cusp",
                tolerance=f"|Δλ| ≤ {tol:g}, |ΔA|/A ≤ {tol:g}",
                why="" if ok else "the cusp of the SN contour of (11) is not at (17), (18)",
                cause="" if ok else "misprint",
                figures=set_figures(R, s),
            )
        )
    return out


# ----------------------------------------------------------------------------- SN3: the regions after (20)
@claim(
    "SN3",
    figures=("fig05",),
    quote=r"For negative values of k , SN bifurcations are obtained for $\bar{\beta}/(\bar{\beta}-1) < \sigma < 1$ if "
    r"$0 < \bar{\beta} < 1$, and for $\sigma < 0$ or $\sigma > \bar{\beta}/(\bar{\beta}-1)$ if $\bar{\beta} > 1$",
    place="section 3.1.1, after (20) (with the k > 0 cases and β̄ = 0 of the same paragraph)",
    reading="each σ-region the paragraph states (k > 0 and k < 0, β̄ above and below 1, and β̄ = 0 with k > 0) is "
    "where (19) holds, k·(σ/(1−σ) + β̄) < 0, at one β̄ of each range (config errata: small_beta_bar, "
    "softening_beta_bar) on a σ grid",
)
def sn_regions_after_20(R):
    """The text after (20): the σ-regions with saddle-nodes — each stated region must be where (19) holds, at every
    point of the σ grid (sn_regions.csv)."""
    t = R.sn_regions
    bad = t[t["n_disagree"] > 0]
    ok = bad.empty
    told = "; ".join(
        f"k {'>' if r['k_sign'] > 0 else '<'} 0, β̄ = {r['beta_bar']:g}: stated {r['stated']}"
        + (
            f" — differs from (19) at {int(r['n_disagree'])}/{int(r['n_sigma'])} σ in [{r['sigma_lo']:.2f}, "
            f"{r['sigma_hi']:.2f}]"
            if r["n_disagree"]
            else " — as (19)"
        )
        for _, r in t.iterrows()
    )
    return Claim(
        "SN3",
        "section 3.1.1, after (20)",
        "the σ-regions with saddle-nodes, for k > 0 and k < 0",
        "each stated region against (19) on the σ grid of the errata figure",
        verdict(ok),
        told,
        "paper_figures/fig05.png",
        paper="the four stated regions (and β̄ = 0)",
        computed=f"{len(t) - len(bad)} of {len(t)} regions as (19)",
        tolerance="every σ of the grid",
        why=""
        if ok
        else "the paragraph misstates where (19) holds: "
        + "; ".join(
            f"k {'>' if r['k_sign'] > 0 else '<'} 0, β̄ = {r['beta_bar']:g}: the stated {r['stated']} is wrong for σ "
            f"in [{r['sigma_lo']:.2f}, {r['sigma_hi']:.2f}]"
            for _, r in bad.iterrows()
        )
        + f" ({R.erratum('text after (20)')})",
        cause="" if ok else "misprint",
    )


# ----------------------------------------------------------------------------- B3: λ_cr,H, the largest Hopf λ
@claim(
    "B3",
    family=True,
    figures=("fig07",),
    quote=r"Critical damping value for existence of Hopf bifurcation $\lambda_{H,cr}$ is obtained by equating both "
    "of them",
    place="section 3.2.1, eq. (25)",
    reading="λ_H,cr (25) is the largest λ at which (11) has a Hopf point (where the two roots N² of (24) merge); "
    "checked on (11) at both parameter sets of the paper; the full model's counterpart is row T1f",
)
def lambda_hopf_is_the_largest_hopf_damping(R):
    """Eq. (25): "Critical damping value for existence of Hopf bifurcation λ_H,cr is obtained by equating both
    of them" — the turning point in λ of the continued Hopf curve of (11) must equal (25) within
    BIFURCATION_LAMBDA_TOL."""
    out = []
    tol = bifurcation_lambda_tol()
    for s in R.structure_sets():
        lh, top, full = s["lambda_hopf_closed"], s["averaged"]["hopf_lambda_max"], s["full"]
        lm = top["lam"] if top else math.nan
        ok = top is not None and abs(lm - lh) <= tol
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
                "λ_H,cr (25) is the largest λ of the Hopf set of (11)",
                "largest λ of the Hopf set of (11): the λ-turning point of its continued Hopf curve (Newton on the "
                f"extended system with t_λ = 0), against (25); tolerance {tol:g}",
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
                cause="" if ok else "misprint",
                paper=f"λ_cr,H (25) = {lh:.10f}",
                computed=(f"{lm:.10f} (turning point in λ of the Hopf curve of (11))" if top else "no turning point"),
                tolerance=f"|difference| ≤ {tol:g}",
            )
        )
    return out


# ----------------------------------------------------------------------------- A1: is averaging O(ε) accurate here?
@claim("A1", family=True, figures=("fig08", "fig13"), kind=BEYOND)
def averaging_accuracy_at_the_bifurcation_points(R):
    """Beyond the paper: first-order averaging promises a relative accuracy O(ε) — the folds and Neimark–Sacker
    points of (8) at the dampings the paper draws lie within :func:`~.tolerances.averaging_rtol` of the SN and
    Hopf points of (11) they pair with (bifurcation_structure.json, the table of CLAIMS.md)."""
    out = []
    for s in R.structure_sets():
        rows = [r for r in s.get("distance", []) if r["dA_rel"] is not None and r["dA_rel"] == r["dA_rel"]]
        if not rows:
            continue
        tol = averaging_rtol(s["eps"])
        worst = max(rows, key=lambda r: abs(r["dA_rel"]))
        k = sum(abs(r["dA_rel"]) <= tol for r in rows)
        ok = k == len(rows)
        kind = "NS / Hopf" if worst["kind"] != "fold" else "fold / SN"
        out.append(
            Claim(
                f"A1-{s['name']}",
                "section 3.1 (averaging)",
                "the bifurcation points of the full model (8) lie within the accuracy of first-order averaging, "
                "relative ε, of those of (11)",
                "folds and NS points of (8) on their defining systems, paired with the SN and Hopf points of (11) in "
                "order of A, at the dampings the paper draws; relative difference in A",
                verdict(ok),
                f"{set_label(s)}: {k}/{len(rows)} pairs within {tol:.3g}; the largest |ΔA/A| is "
                f"{abs(worst['dA_rel']):.2%} ({kind} at λ = {worst['lam']:g})",
                ATLAS,
                paper="|ΔA/A| ≤ ε",
                computed=f"largest |ΔA/A| {abs(worst['dA_rel']):.2%}",
                tolerance=f"|ΔA/A| ≤ ε = {tol:.3g} (scaled)",
                figures=set_figures(R, s),
                why=""
                if ok
                else f"at this set the full model's {kind} point is {abs(worst['dA_rel']):.1%} away from that of (11): "
                "more than first-order averaging promises",
                cause="" if ok else "averaging",
            )
        )
    return out
