"""The claim ledger CLAIMS.md: every quantitative or regime claim of the paper, its check, its verdict.

Each claim is a function of the workflow's result files (regime maps, basins, figure cases, the
averaged-vs-full comparison, the thresholds), so every verdict comes from a computation; only the
paper's own words and numbers (the claims) are typed here. Verdicts:

* ``confirmed`` — the computation finds what the paper says;
* ``refuted`` — it finds something else (the row says what, and the last section of CLAIMS.md
  says why, from the computed evidence);
* ``depends on initial conditions`` — what the paper says is one of several coexisting responses:
  its initial state reaches it, others do not (or the converse);
* ``not checkable`` — nothing in the model can test it (comparisons with experiments).

Tolerances of the verdicts are module constants, stated in CLAIMS.md.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..averaged.hopf import hopf_locus
from ..model.params import Params
from ..full.periodic_orbits import full_model_bifurcations
from ..full.regimes import RegimeThresholds, classify_statistics
from ..averaged.saddle_node import sn_locus
from ..averaged.slow_invariant_manifold import a_smr_critical

__all__ = ["Claim", "evaluate", "render", "VERDICTS", "MAP_AGREEMENT", "THRESHOLD_DIGITS", "SENSITIVITY"]

VERDICTS = ("confirmed", "refuted", "depends on initial conditions", "not checkable")

#: a map-wide claim is confirmed when at least this share of the relevant grid points agrees
MAP_AGREEMENT = 0.9
#: a quoted threshold is confirmed when the computed value rounds to it at the quoted digits
THRESHOLD_DIGITS = 3
#: relative change of the SMR / irregular thresholds for the label-sensitivity check of figure cases
SENSITIVITY = 0.2
#: stated tolerances of the convergence check: share of map labels that may change under step halving
#: or horizon doubling, and relative change of depth / period of regular modulated responses
CONVERGENCE_LABELS = 0.01
CONVERGENCE_STATS = 1e-2
#: absolute part of the depth tolerance (small modulations next to a Neimark-Sacker point drift slowly)
CONVERGENCE_DEPTH_ATOL = 5e-3


@dataclass
class Claim:
    id: str
    where: str
    statement: str
    check: str
    verdict: str
    evidence: str
    figure: str
    why: str = ""


def _load(files: dict) -> dict:
    out = {}
    for name, path in files.items():
        if path.endswith(".json"):
            out[name] = json.loads(open(path).read())
        else:
            out[name] = pd.read_csv(path)
    return out


def _nearest(values, x):
    v = np.unique(values)
    return float(v[np.argmin(np.abs(v - x))])


def _fmt(x, d=3):
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{d}f}"


def _share(mask, among):
    among = np.asarray(among, dtype=bool)
    n = int(among.sum())
    k = int((np.asarray(mask, dtype=bool) & among).sum())
    return k, n, (k / n if n else math.nan)


def _quoted_threshold(cid, where, name, quoted, closed, numerical, eq, figure):
    ok = round(closed, THRESHOLD_DIGITS) == quoted and round(numerical, THRESHOLD_DIGITS) == quoted
    return Claim(cid, where, f"{name} = {quoted}", f"closed form {eq} and an independent numerical route on the "
                 "averaged system (11) (sloshrom.studies.thresholds)", "confirmed" if ok else "refuted",
                 f"closed form {closed:.6f}, numerical {numerical:.6f}", figure)


def _basin_attractors(sh: pd.DataFrame) -> dict:
    kinds = {}
    for a, share in zip(sh["attractor"], sh["share"]):
        kind = "periodic" if a.startswith("periodic") else a
        kinds[kind] = kinds.get(kind, 0.0) + share
    return kinds


def _describe_basins(sh: pd.DataFrame) -> str:
    return "; ".join(f"{a}: {s:.1%}" for a, s in zip(sh["attractor"], sh["share"]))


def evaluate(files: dict, prm: dict) -> list[Claim]:
    """All claims, evaluated on the result files ``files`` (name → path, as listed by the rule)."""
    R = _load(files)
    reg = prm["regimes"]
    thr = RegimeThresholds.from_mapping(reg["thresholds"])
    th = R["thresholds"]
    fc = R["figure_cases"].set_index("case")
    avf = R["avf_summary"].set_index("case")
    avs = R["avf_series"]
    fig_map = {m: f"paper_figures/regime_map_{m}.png" for m in reg["maps"]}
    claims: list[Claim] = []

    # ---- thresholds --------------------------------------------------------------------------
    claims.append(_quoted_threshold("T1", "Figs. 7, 8 captions; eq. (25)", "λ_cr,H", 0.268, th["lambda_hopf"]["closed"],
                                    th["lambda_hopf"]["numerical_11"], "(25)", fig_map["fig8_set"]))
    claims.append(_quoted_threshold("T2", "Fig. 8 caption; eq. (17)", "λ_cr,SN", 0.577, th["lambda_sn"]["closed"],
                                    th["lambda_sn"]["numerical_11"], "(17)", fig_map["fig8_set"]))
    claims.append(_quoted_threshold("T3", "Fig. 13 caption; eq. (45)", "A_cr,SMR (λ = 0.2, k = 4/3)", 0.176,
                                    th["a_smr"]["closed"], th["a_smr"]["numerical"], "(45)", fig_map["smr_set"]))
    for cid, key, name, quoted, eq in (("T1f", "lambda_hopf", "λ_cr,H", 0.268, "(25)"),
                                       ("T2f", "lambda_sn", "λ_cr,SN", 0.577, "(17)")):
        full = th[key]["full_model"]
        tol = 10 ** -(THRESHOLD_DIGITS - 1)
        ok = abs(full - quoted) <= tol
        what = "Neimark–Sacker points (the Hopf points of (11))" if key == "lambda_hopf" else "folds (saddle-nodes)"
        claims.append(Claim(
            cid, f"sections 3.1.1, 3.2.1; eq. {eq}",
            f"{name} = {quoted} is where the {'Hopf' if key == 'lambda_hopf' else 'SN'} bifurcations of the system end",
            f"largest λ at which the periodic branch of the full model (8) (pseudo-arclength continuation from rest, "
            f"Floquet multipliers; no averaging) has {what}; bisection on λ to {th['xtol_full_model']}",
            "confirmed" if ok else "refuted",
            f"full model: {full:.4f} vs {quoted} (tolerance {tol})", fig_map["fig8_set"],
            why=("" if ok else f"the full model still has {what} at λ = {full:.3f} > {quoted}: the averaged "
                 f"system (11) misplaces the bifurcation set by O(εβ, εσ) = ({prm['fig08']['eps'] * prm['fig08']['beta']:.2f}, "
                 f"{prm['fig08']['eps'] * prm['fig08']['sigma']:.2f}), which are not small at the Fig. 6/8 set")))

    # ---- map-wide claims: fixed points of (11) <-> periodic responses of (8) ----------------
    for m in ("fig8_set", "smr_set"):
        pts = R[f"points_{m}"]
        k, n, sh = _share(pts["n_periodic_found"] == pts["n_stable"], np.ones(len(pts)))
        claims.append(Claim(
            f"M1-{m}", "section 3.1", "periodic solutions of (8) correspond to (stable) fixed points of (11)",
            f"{m} map: number of distinct periodic responses found (rest, random, fixed-point and orbit initial "
            "states) = number of stable fixed points of (11)",
            "confirmed" if sh >= MAP_AGREEMENT else "refuted", f"{k}/{n} points ({sh:.1%})", fig_map[m],
            why="" if sh >= MAP_AGREEMENT else "see the Hopf-boundary rows: where (11) has no stable fixed point "
                "the full model may still have a stable periodic response, and conversely"))
    pts8 = R["points_fig8_set"]
    k, n, sh = _share(pts8["n_periodic_found"] >= 2, pts8["n_stable"] == 2)
    k2, n2, sh2 = _share(pts8["n_periodic_found"] >= 2, pts8["n_stable"] < 2)
    claims.append(Claim(
        "M2", "section 3.1.1, Figs. 4, 6", "inside the SN contour (16) there are three periodic solutions "
        "(two stable: amplitude jump), outside one", "fig8_set map: among points where (11) has two stable fixed "
        "points, share with two periodic responses found; and outside, share with two found",
        "confirmed" if sh >= MAP_AGREEMENT and sh2 <= 1 - MAP_AGREEMENT else "refuted",
        f"inside: {k}/{n} ({sh:.1%}); outside: {k2}/{n2} ({sh2:.1%}) — full-model folds on the figure", fig_map["fig8_set"]))
    for m in ("fig8_set", "smr_set"):
        pts = R[f"points_{m}"]
        pred_mod = pts["predicted"].str.contains("M")
        found_mod = pts["found"].str.contains("M")
        k, n, sh = _share(found_mod, pred_mod)
        kq, nq, _ = _share(pts["modulated_found"].str.contains("weak-qp"), pred_mod)
        fl = pts["floquet_predicted"].str.contains("M")
        kf, nf, shf = _share(fl, pred_mod)
        ok = sh >= MAP_AGREEMENT
        why = ""
        if not ok:
            why = (f"on the {m} map, of the {n} points where (11) predicts a modulated response, the full model's "
                   f"own periodic orbit is oscillatory-unstable at {kf} ({shf:.0%}; the rest: the Hopf curve of (11) "
                   "is displaced, see the full-model Neimark–Sacker points on the figure), yet a modulated response "
                   f"is reached at only {k}: where the orbit is unstable, trajectories jump to the other periodic "
                   "branch — the bifurcation is subcritical (no stable torus nearby), which a local analysis "
                   "cannot tell")
        claims.append(Claim(
            f"M3-{m}", "section 3.2.1, Figs. 6, 8", "past a Hopf point the periodic solution loses stability and a "
            "(weakly) quasi-periodic response forms",
            f"{m} map: among points where (11) has an unstable focus or no stable fixed point, share where a "
            "modulated response (weak-qp, smr or irregular) is found",
            "confirmed" if ok else "refuted",
            f"{k}/{n} points ({sh:.1%}); weak-qp at {kq}; full-model orbits oscillatory-unstable at {kf}/{nf}",
            fig_map[m], why=why))

    # ---- SMR conditions ---------------------------------------------------------------------
    pts = R["points_smr_set"]
    k, n, sh = _share(pts["smr_possible"], pts["smr_found"])
    ks, ns_, shs = _share(pts["smr_found"], pts["smr_possible"])
    col = pts[pts["lam"] == _nearest(pts["lam"], th["a_smr"]["lam"])]
    a_first = col[col["smr_found"]]["A"].min() if col["smr_found"].any() else math.nan
    claims.append(Claim(
        "S1", "section 3.2.2, eq. (45)", "in order to observe SMR, A > A_crit,SMR(λ, k) must hold",
        "smr_set map: share of the points where SMR is found that lie above A_crit,SMR(λ) (45)",
        "confirmed" if k == n and n > 0 else ("refuted" if n > 0 else "not checkable"),
        f"{k}/{n} SMR points above the curve; A > A_crit,SMR is not sufficient: SMR found at {ks}/{ns_} points above "
        f"it ({shs:.0%}); at λ = {col['lam'].iloc[0]:.3f} the smallest A with SMR is {_fmt(a_first)} vs A_crit,SMR = "
        f"{a_smr_critical_at(prm, col['lam'].iloc[0]):.3f}", fig_map["smr_set"]))
    big = pts["lam"] >= 1 / math.sqrt(3)
    k, n, _ = _share(pts["smr_found"], big)
    claims.append(Claim(
        "S2", "section 3.2.2, eq. (32)", "the SIM folds (relaxation, SMR) exist only for λ < 1/√3",
        "smr_set map: SMR found at λ ≥ 1/√3?", "confirmed" if k == 0 and n > 0 else ("refuted" if n else "not checkable"),
        f"SMR at {k}/{n} points with λ ≥ 1/√3", fig_map["smr_set"]))
    soft = R["points_softening"]
    k = int(soft["smr_found"].sum())
    claims.append(Claim(
        "S3", "section 3.2.2 after (32)", "relaxation motion (SMR) exists only for hardening nonlinearity k > 0",
        "softening map (the SMR set with k = −4/3): any SMR found?", "confirmed" if k == 0 else "refuted",
        f"SMR at {k}/{len(soft)} points; modulated responses of any kind at {int(soft['found'].str.contains('M').sum())}; "
        f"points where every trajectory escaped (unbounded: the softening potential has a barrier) "
        f"{int((soft['found'] == 'E').sum())}, where some did {int((soft['n_escaped'] > 0).sum())}",
        fig_map["softening"]))

    # ---- Fig. 6b marked points (lambda: the pipeline's choice) ------------------------------
    f6 = prm["fig06"]
    texts = {1: ("existence of periodic solutions", {"periodic"}),
             2: ("coexistence of both weakly and strongly quasiperiodic regimes", {"weak-qp", "smr"}),
             3: ("coexistence of both periodic and strongly quasiperiodic regimes", {"periodic", "smr"})}
    for n_pt, A in enumerate(f6["A_points"], start=1):
        text, want = texts[n_pt]
        sh_ = R[f"shares_fig6b_point{n_pt}"]
        kinds = _basin_attractors(sh_)
        found = set(kinds)
        ok = want <= found and (n_pt != 1 or found == {"periodic"})
        row = pts8[pts8["A"] == _nearest(pts8["A"], A)]
        lam_ok = sorted(row[row["modulated_found"].apply(lambda s: all(w in s.split("+") for w in want - {"periodic"}))
                            & ((row["n_periodic_found"] > 0) | ("periodic" not in want))]["lam"].round(3))
        claims.append(Claim(
            f"P{n_pt}", "Fig. 6b", f"point {n_pt} (A = {A}): {text}",
            f"basins of attraction at A = {A}, λ = {f6['lam_points']} (λ not stated in the paper: config fig06.lam_points, "
            f"CHOICE) on a {reg['basins']['n']}² plane of ({', '.join(reg['basins']['axes'])}); and the fig8_set map row "
            f"A = {row['A'].iloc[0]:.3f}, all λ", "confirmed" if ok else "refuted",
            f"attractors: {_describe_basins(sh_)}; map row: λ with {'+'.join(sorted(want))} found: "
            f"{lam_ok[:8] if lam_ok else 'none'}", "paper_figures/basins.png",
            why="" if ok else (f"no modulated response reaches the plane of initial states at this point, and along the "
                               f"whole map row A = {row['A'].iloc[0]:.3f} {'none' if not lam_ok else 'only few'} of the "
                               "λ values shows the claimed combination; the zones of Fig. 6b are read from the local "
                               "SN/Hopf curves of (11), which do not tell where modulated responses exist (rows M3)")))

    # ---- Fig. 8 zones -------------------------------------------------------------------------
    lams8 = prm["fig08"]["lams"]
    f8 = prm["fig08"]
    for letter, lam in zip("abc", lams8):
        p = Params(eps=f8["eps"], sigma=f8["sigma"], beta=f8["beta"], k=f8["k"], lam=lam, A=1.0)
        col = pts8[pts8["lam"] == _nearest(pts8["lam"], lam)]
        lam_c = col["lam"].iloc[0]
        sn = [round(float(a), 3) for a in sorted(sn_locus(p))]
        hopf = [round(float(a), 3) for a in sorted(hopf_locus(p))]
        fb = full_model_bifurcations(p, float(pts8["A"].max()))
        full = (f"full model (continuation) at λ = {lam}: folds {[round(float(a), 3) for a in fb['folds']] or 'none'}, "
                f"NS {[round(float(a), 3) for a in fb['ns']] or 'none'}")
        agree = col["found"] == col["predicted"]
        k, n, sh = _share(agree, np.ones(len(col)))
        if letter == "a":
            stmt = f"λ = {lam} > λ_cr,SN: a single periodic solution for every A (no SN, no Hopf)"
            n1 = int((col["found"] == "1P").sum())
            ok = not sn and not hopf and n1 == len(col)
            ev = f"(11): SN {sn or 'none'}, Hopf {hopf or 'none'}; map column λ = {lam_c:.3f}: '1P' at {n1}/{len(col)}"
            why = "" if ok else f"the full model finds other than one periodic response at {len(col) - n1} points"
        elif letter == "b":
            stmt = f"λ_cr,H < λ = {lam} < λ_cr,SN: saddle-nodes, no Hopf point; two stable periodic solutions between them"
            ok = bool(sn) and not hopf and sh >= MAP_AGREEMENT
            ev = (f"(11): SN at A = {sn}, Hopf {hopf or 'none'}; map column "
                  f"λ = {lam_c:.3f}: found = predicted at {k}/{n} ({sh:.0%})")
            why = "" if ok else "the bistable interval of the full model differs from the SN interval of (11)"
        else:
            stmt = f"λ = {lam} < λ_cr,H: Hopf points on the lower branch, which is unstable between them"
            inside = col["predicted"].str.contains("M")
            km, nm, shm = _share(col["found"].str.contains("M"), inside)
            ok = bool(hopf) and shm >= MAP_AGREEMENT
            ev = (f"(11): Hopf at A = {hopf}; map column λ = {lam_c:.3f}: modulated response found "
                  f"at {km}/{nm} points between them")
            why = "" if ok else ("in the full model the lower branch loses stability later (its NS points differ from the "
                                 "Hopf points of (11)) and no stable modulated response exists where it is unstable: "
                                 "trajectories leave for the upper periodic branch (rows M3, F12)")
        claims.append(Claim(f"F8{letter}", f"Fig. 8{letter}", stmt, "SN/Hopf loci of (11) at that λ, the full model's "
                            "branch (continuation), and the full model on the nearest map column",
                            "confirmed" if ok else "refuted", ev + "; " + full, fig_map["fig8_set"], why=why))

    # ---- figure cases (sections 4-5) --------------------------------------------------------
    def case_regime(c):
        return fc.loc[c, "regime"]

    def sensitive(c):
        st = fc.loc[c].to_dict()
        labels = set()
        for f in (1 - SENSITIVITY, 1 + SENSITIVITY):
            t = RegimeThresholds.from_mapping({**thr.as_dict(), "smr_depth": thr.smr_depth * f,
                                               "smr_slope_ratio": thr.smr_slope_ratio * f,
                                               "max_period_cv": thr.max_period_cv * f, "max_peak_cv": thr.max_peak_cv * f})
            labels.add(classify_statistics(st, bool(st["converged"]), st["lle"], t))
        return "" if labels == {st["regime"]} else f" (label changes under ±{SENSITIVITY:.0%} thresholds: {sorted(labels)})"

    def stats(c):
        r = fc.loc[c]
        return (f"{c}: {r['regime']}{sensitive(c)}, depth {r['depth']:.3f}, ⟨N⟩ {r['mean']:.3f}, "
                f"LLE {_fmt(r['lle'], 4)}, stable periodic orbits of (8): {int(r['n_stable_orbits'])}")

    r10 = case_regime("fig10")
    claims.append(Claim("F10", "Fig. 10", "single periodic solution (λ = 0.6 > λ_cr,SN, at rest)",
                        "classifier on the full model from the stated state; stable periodic orbits (Floquet)",
                        "confirmed" if r10 == "periodic" and fc.loc["fig10", "n_stable_orbits"] == 1 else "refuted",
                        stats("fig10") + f" (A = {prm['fig10']['A']}: not stated in the paper, config fig10)",
                        "paper_figures/fig10.png"))
    a, b = fc.loc["fig11a"], fc.loc["fig11b"]
    ok = a["regime"] == b["regime"] == "periodic" and abs(a["mean"] - b["mean"]) > reg["state_tol"]
    claims.append(Claim("F11", "Fig. 11", "double periodic solution (amplitude jump): the two initial states reach two "
                        "different periodic responses", "classifier from both states; basins of attraction",
                        "confirmed" if ok else "refuted",
                        f"{stats('fig11a')}; {stats('fig11b')}; basins: {_describe_basins(R['shares_fig11'])}",
                        "paper_figures/basins.png"))
    r12 = case_regime("fig12")
    k12 = _basin_attractors(R["shares_fig12"])
    ok = r12 == "weak-qp"
    avg_mod = _avg_modulation(avs, "fig12")
    claims.append(Claim(
        "F12", "Fig. 12 and section 4", "coexistence of a periodic solution and a weakly quasi-periodic regime; "
        "the state u̇0 = 0.5 shows the quasi-periodic one", "classifier from the stated state; basins; (11) from the "
        "same state", "confirmed" if ok else ("depends on initial conditions" if "weak-qp" in k12 else "refuted"),
        f"{stats('fig12')}; basins: {_describe_basins(R['shares_fig12'])}; (11) from the same state: envelope depth "
        f"{avg_mod:.2e} over its last 200 periods", "paper_figures/averaged_vs_full.png",
        why="" if ok else ("the full model has no weakly quasi-periodic attractor here: the periodic orbit next to the "
                           "lower fixed point of (11) is stable in (8) (Floquet, row M3), and the averaged system itself "
                           f"{'settles on a fixed point' if avg_mod < thr.periodic_depth else 'modulates'} from the same "
                           "state — the transient modulation of the figure decays onto the upper periodic response")))
    for fig, cid in (("fig13", "F13"), ("fig15c", "F15c")):
        r = case_regime(fig)
        claims.append(Claim(cid, f"Fig. {fig[3:]}", "SMR regime (A = 0.3 > A_cr,SMR = 0.176)",
                            "classifier on the full model from the stated state", "confirmed" if r == "smr" else "refuted",
                            stats(fig), f"paper_figures/{fig}.png"))
    r14 = case_regime("fig14d")
    claims.append(Claim("F14d", "Fig. 14d", "nonlinear beatings (a regular modulation)", "classifier from the "
                        "state at rest (β and the initial state not stated: config fig14d)",
                        "confirmed" if r14 == "weak-qp" else "refuted", stats("fig14d"), "paper_figures/fig14d.png"))

    # ---- averaged vs full ---------------------------------------------------------------------
    av = reg["averaged_vs_full"]
    for c in avf.index:
        part, fin = avf.loc[c, "part_period"], avf.loc[c, "final_error"]
        never = not np.isfinite(part)
        ok = never and fin <= av["part_tol"]
        ev = ("never part" if never else f"part at period {int(part)}") + (
            f"; max error {avf.loc[c, 'max_error_before_part']:.3f} before; final error {fin:.3f}; "
            f"median ripple of N within a period {avf.loc[c, 'median_ripple']:.3f}")
        why = ""
        if not ok:
            why = ("they part for good: both modulate, but (11) runs through its cycles at another rate and shape, so "
                   "the envelopes drift apart" if fin > av["part_tol"] else
                   "they part during the transient (the initial state is far from the slow manifold of (11), and the "
                   "fast terms (11) drops are not small there) and meet again on the same periodic response")
        claims.append(Claim(
            f"AV-{c}", "section 4", f"{c}: the modulation envelope of the averaged system (11) describes the full model (8)",
            f"(11) and (8) from the figure's state; period means of N; they part where the difference exceeds "
            f"{av['part_tol']} for {av['persist']} periods", "confirmed" if ok else "refuted", ev,
            "paper_figures/averaged_vs_full.png", why=why))

    # ---- Hopf frequency ------------------------------------------------------------------------
    hf = th["hopf_frequency"]
    d_der = abs(hf["full_model_floquet"] - hf["derived"]) / hf["derived"]
    d_pr = abs(hf["full_model_floquet"] - hf["printed"]) / hf["printed"]
    claims.append(Claim(
        "H1", "eq. (24)", "Ω_H = ½√(ε(1+εσ)/(1+ε)) (printed)",
        f"frequency of the critical Floquet pair of the full model at its first Neimark–Sacker point on the "
        f"Fig. 8c branch (λ = {hf['lam']}, A = {hf['A_ns_full']:.4f})", "confirmed" if d_pr < d_der else "refuted",
        f"full model {hf['full_model_floquet']:.4f}; printed (24) {hf['printed']:.4f} ({d_pr:.0%} off); derived "
        f"½√(ε(1+εσ²)/(1+ε)) {hf['derived']:.4f} ({d_der:.0%} off)", fig_map["fig8_set"],
        why="" if d_pr < d_der else "(24) as printed has εσ where the derivation from Appendix C gives εσ² (ERRATA.md)"))

    # ---- not checkable ----------------------------------------------------------------------
    for cid, where, text in (
            ("X1", "section 5, Figs. 14a-c, 15a-b", "the regimes agree qualitatively with experiments and CFD "
                                                    "(Faltinsen, Hill, Frandsen, Zhang, Ikeda)"),
            ("X2", "section 2.1", "hardening (k > 0) corresponds to h < h*, softening to h > h*")):
        claims.append(Claim(cid, where, text, "no data of the cited experiments or of h/l in the model",
                            "not checkable", "—", "—"))
    return claims


def a_smr_critical_at(prm, lam):
    m = prm["regimes"]["maps"]["smr_set"]
    return a_smr_critical(Params(eps=m["eps"], sigma=m["sigma"], beta=m["beta"], k=m["k"], lam=float(lam), A=0.0))


def _avg_modulation(series: pd.DataFrame, case: str) -> float:
    x = series[series["case"] == case]["N_avg"].to_numpy()[-200:]
    return float((x.max() - x.min()) / (x.max() + x.min()))


def render(files: dict, prm: dict) -> str:
    """CLAIMS.md: summary, the ledger table, the tolerances, and the claims that did not hold and why."""
    cl = evaluate(files, prm)
    counts = {v: sum(c.verdict == v for c in cl) for v in VERDICTS}
    lines = [
        "# CLAIMS — the paper's claims tested on the full model",
        "",
        "Generated by `snakemake -c2` (rule `claims`, `sloshrom.studies.claims`); do not edit. Every verdict is computed "
        "from the workflow's results (`results/regimes/`); the evidence figures are in `paper_figures/`.",
        "",
        "Summary: " + ", ".join(f"{n} {v}" for v, n in counts.items()) + f" ({len(cl)} claims).",
        "",
        f"Tolerances: a map-wide claim holds when ≥ {MAP_AGREEMENT:.0%} of the relevant grid points agree; a quoted "
        f"threshold when the computed value rounds to it at {THRESHOLD_DIGITS} decimals; a full-model threshold when it "
        f"is within {10 ** -(THRESHOLD_DIGITS - 1)}. Regime labels: `sloshrom.full.regimes` with the thresholds of "
        "`config.yaml` (`regimes: thresholds`); figure-case labels are re-checked with the SMR/regularity thresholds "
        f"changed by ±{SENSITIVITY:.0%}.",
        "",
        "| # | where | the paper says | check | verdict | evidence | figure |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in cl:
        cells = [c.id, c.where, c.statement, c.check, f"**{c.verdict}**", c.evidence, f"`{c.figure}`"]
        lines.append("| " + " | ".join(x.replace("|", "\\|").replace("\n", " ") for x in cells) + " |")
    conv = pd.read_csv(files["convergence"])
    lines += ["", "## Numerical convergence of the regime labels", "",
              "The map classification repeated on a coarse grid of each map set with the RK4 step halved and with "
              "the horizon (transient and window) doubled (rule `regime_convergence`). Stated tolerances: at most "
              f"{CONVERGENCE_LABELS:.0%} of the labels change, and at most {CONVERGENCE_LABELS:.0%} of the regular "
              f"modulated responses (LLE ≤ chaos_lle) move their depth D by more than {CONVERGENCE_STATS:g}·D + "
              f"{CONVERGENCE_DEPTH_ATOL:g} or their modulation period by more than {CONVERGENCE_STATS:g} (relative); "
              "the largest changes are phase-locked SMR cycles that lock onto a neighbouring cycle and small "
              "modulations next to a Neimark–Sacker point, which settle slowly. Chaotic responses have no pathwise "
              "limit: only their labels are required to hold.", "",
              "| map | variant | labels changed | points whose class changed | regular modulated: outside the "
              "tolerance / n; rel. change of depth / period, 99th percentile; max | chaotic modulated (n): max rel. "
              "change of depth | largest λ with a label change | within tolerance |", "|---|---|---|---|---|---|---|---|"]
    for _, r in conv.iterrows():
        stats_ok = r["regular_violations"] <= CONVERGENCE_LABELS * max(r["regular_modulated"], 1)
        ok = r["share_changed"] <= CONVERGENCE_LABELS and stats_ok
        lines.append(f"| {r['map']} | {r['variant']} | {r['labels_changed']}/{r['trajectories']} "
                     f"({r['share_changed']:.2%}) | {r['points_class_changed']}/{r['points']} | "
                     f"{r['regular_violations']}/{r['regular_modulated']}; {_fmt(r['p99_rel_change_depth_regular'], 5)} / "
                     f"{_fmt(r['p99_rel_change_period_regular'], 5)}; {_fmt(r['max_rel_change_depth_regular'], 4)} / "
                     f"{_fmt(r['max_rel_change_period_regular'], 4)} | ({r['chaotic_modulated']}) {_fmt(r['max_rel_change_depth_chaotic'])} | "
                     f"{_fmt(r['changed_lam_max'])} | {'yes' if ok else '**no**'} |")
    lines += ["", "## Claims that did not hold, and why", ""]
    bad = [c for c in cl if c.verdict in ("refuted", "depends on initial conditions")]
    if not bad:
        lines.append("None.")
    for c in bad:
        lines.append(f"- **{c.id}** ({c.where}) — *{c.statement}*: {c.verdict}. {c.why or c.evidence}")
    return "\n".join(lines) + "\n"
