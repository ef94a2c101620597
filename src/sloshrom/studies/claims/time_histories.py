"""Claims F10–F15c, AV-*, H1: the time histories of sections 4–5 and the Hopf frequency (24), on the full model.

A figure case is a row of ``figure_cases.csv`` (its parameters, its initial state, the regime label of
the full model from that state, the envelope statistics, the stable periodic orbits of (8)); its
labels under changed thresholds are in ``case_sensitivity.csv``, the averaged system (11) from the
same state in ``averaged_vs_full*.csv``, the basins at its parameters in the basin files.
"""

from __future__ import annotations

import re

import numpy as np

from .maps import basin_attractors, describe_basins
from .registry import Claim, claim, fmt, verdict
from .structure import criticality_text, local_reason
from .tolerances import DEPENDS, REFUTED, SENSITIVITY

__all__ = ["case_stats", "averaged_modulation"]


#: what decides the regime of a figure case (the verdict-table tolerance of F10-F15c)
_LABEL = f"regime label of sloshrom.full.regimes (config regimes: thresholds; re-checked at ±{SENSITIVITY:.0%})"


def _label(R, case: str) -> str:
    """The regime label of ``case`` with its envelope depth (the computed value of its verdict row)."""
    r = R.figure_cases.loc[case]
    return f"{r['regime']}{_sensitive(R, case)} (depth {r['depth']:.3f})"


def _figure_of_case(case: str) -> str:
    """The figure of a figure case: ``fig11a`` → ``fig11`` (the two runs of Fig. 11), else the case itself."""
    return re.sub(r"^(fig\d+)[ab]$", r"\1", case)


def _sensitive(R, case: str) -> str:
    """Empty if the label of ``case`` is the same with the SMR/regularity thresholds changed by ±SENSITIVITY,
    else the labels it takes."""
    s = R.case_sensitivity
    labels = set(s[s["case"] == case]["regime"])
    if labels == {R.figure_cases.loc[case, "regime"]}:
        return ""
    return f" (label changes under ±{SENSITIVITY:.0%} thresholds: {sorted(labels)})"


def case_stats(R, case: str) -> str:
    """The evidence of one figure case: its label, depth, mean amplitude, LLE, stable periodic orbits of (8)."""
    r = R.figure_cases.loc[case]
    return (
        f"{case}: {r['regime']}{_sensitive(R, case)}, depth {r['depth']:.3f}, ⟨N⟩ {r['mean']:.3f}, "
        f"LLE {fmt(r['lle'], 4)}, stable periodic orbits of (8): {int(r['n_stable_orbits'])}"
    )


def averaged_modulation(R, case: str, periods: int = 200) -> float:
    """Envelope depth (max − min)/(max + min) of the period means of N of (11) over the last ``periods``."""
    s = R.avf_series
    x = s[s["case"] == case]["N_avg"].to_numpy()[-periods:]
    return float((x.max() - x.min()) / (x.max() + x.min()))


@claim("F10", figures=("fig10",))
def fig10_single_periodic(R):
    """Fig. 10: at λ = 0.6 > λ_cr,SN, from rest, a single periodic solution — the full model's regime from the
    stated state is periodic and (8) has exactly one stable periodic orbit (Floquet)."""
    fc = R.figure_cases
    ok = fc.loc["fig10", "regime"] == "periodic" and fc.loc["fig10", "n_stable_orbits"] == 1
    return Claim(
        "F10",
        "Fig. 10",
        "single periodic solution (λ = 0.6 > λ_cr,SN, at rest)",
        "classifier on the full model from the stated state; stable periodic orbits (Floquet)",
        verdict(ok),
        case_stats(R, "fig10") + f" (A = {fc.loc['fig10', 'A']}: not stated in the paper, config fig10)",
        "paper_figures/fig10.png",
        paper="periodic; one stable periodic orbit",
        computed=f"{fc.loc['fig10', 'regime']}; {int(fc.loc['fig10', 'n_stable_orbits'])} stable periodic orbit(s)",
        tolerance=_LABEL,
    )


@claim("F11", figures=("fig11",))
def fig11_amplitude_jump(R):
    """Fig. 11: a double periodic solution (amplitude jump) — the two stated initial states reach two periodic
    responses whose mean amplitudes ⟨N⟩ differ by more than the state tolerance."""
    a, b = R.figure_cases.loc["fig11a"], R.figure_cases.loc["fig11b"]
    ok = a["regime"] == b["regime"] == "periodic" and abs(a["mean"] - b["mean"]) > R.prm["regimes"]["state_tol"]
    return Claim(
        "F11",
        "Fig. 11",
        "double periodic solution (amplitude jump): the two initial states reach two different periodic responses",
        "classifier from both states; basins of attraction",
        verdict(ok),
        f"{case_stats(R, 'fig11a')}; {case_stats(R, 'fig11b')}; basins: {describe_basins(R.basins_of_case('fig11a'))}",
        "paper_figures/basins.png",
        paper="two different periodic responses",
        computed=f"{a['regime']} ⟨N⟩ = {a['mean']:.3f} (a), {b['regime']} ⟨N⟩ = {b['mean']:.3f} (b)",
        tolerance=f"both periodic, ⟨N⟩ apart by more than state_tol = {R.prm['regimes']['state_tol']:g}",
    )


@claim("F12", figures=("fig12",))
def fig12_weakly_quasi_periodic(R):
    """Fig. 12 and section 4: a periodic solution coexists with a weakly quasi-periodic regime, which the state
    u̇₀ = 0.5 shows — the full model's regime from that state is weak-qp; if not, whether weak-qp is reached
    from any state of the basin plane (depends on initial conditions) and what (11) does from that state."""
    sh = R.basins_of_case("fig12")
    ok = R.figure_cases.loc["fig12", "regime"] == "weak-qp"
    avg_mod = averaged_modulation(R, "fig12")
    periodic_depth = R.prm["regimes"]["thresholds"]["periodic_depth"]
    point = R.figure_cases.loc["fig12"].to_dict()
    return Claim(
        "F12",
        "Fig. 12 and section 4",
        "coexistence of a periodic solution and a weakly quasi-periodic regime; "
        "the state u̇0 = 0.5 shows the quasi-periodic one",
        "classifier from the stated state; basins; (11) from the same state",
        verdict(ok) if ok else (DEPENDS if "weak-qp" in basin_attractors(sh) else REFUTED),
        f"{case_stats(R, 'fig12')}; basins: {describe_basins(sh)}; (11) from the same state: envelope depth "
        f"{avg_mod:.2e} over its last 200 periods; {criticality_text(R, point, point['lam'])}",
        "paper_figures/averaged_vs_full.png",
        paper="weak-qp (from u̇0 = 0.5)",
        computed=f"{R.figure_cases.loc['fig12', 'regime']}; attractors of the basin plane: "
        f"{', '.join(sorted(basin_attractors(sh)))}",
        tolerance=_LABEL,
        why=""
        if ok
        else (
            "the full model has no weakly quasi-periodic attractor here: the periodic orbit next to the "
            "lower fixed point of (11) is stable in (8) (Floquet, row M3), and the averaged system itself "
            f"{'settles on a fixed point' if avg_mod < periodic_depth else 'modulates'} from the same "
            "state — the transient modulation of the figure decays onto the upper periodic response; "
            f"{local_reason(R, point, point['lam'])}, so no small stable modulation is born at "
            "this damping (row B1)"
        ),
    )


def _smr_case(R, case: str, cid: str) -> Claim:
    """Figs. 13, 15c: at A = 0.3 > A_cr,SMR = 0.176 (45) the response from the stated state is an SMR."""
    return Claim(
        cid,
        f"Fig. {case[3:]}",
        "SMR regime (A = 0.3 > A_cr,SMR = 0.176)",
        "classifier on the full model from the stated state",
        verdict(R.figure_cases.loc[case, "regime"] == "smr"),
        case_stats(R, case),
        f"paper_figures/{case}.png",
        paper="smr",
        computed=_label(R, case),
        tolerance=_LABEL,
    )


@claim("F13")
def fig13_smr(R):
    """Fig. 13: a strongly modulated response at A = 0.3 > A_cr,SMR = 0.176 (45) (:func:`_smr_case`)."""
    return _smr_case(R, "fig13", "F13")


@claim("F15c")
def fig15c_smr(R):
    """Fig. 15c: the SMR of Fig. 13 over five times as many periods (:func:`_smr_case`)."""
    return _smr_case(R, "fig15c", "F15c")


@claim("F14d")
def fig14d_beatings(R):
    """Fig. 14d: nonlinear beatings, a regular modulation — the full model's regime from rest is weak-qp."""
    return Claim(
        "F14d",
        "Fig. 14d",
        "nonlinear beatings (a regular modulation)",
        "classifier from the state at rest (β and the initial state not stated: config fig14d)",
        verdict(R.figure_cases.loc["fig14d", "regime"] == "weak-qp"),
        case_stats(R, "fig14d"),
        "paper_figures/fig14d.png",
        paper="weak-qp (regular beatings)",
        computed=_label(R, "fig14d"),
        tolerance=_LABEL,
    )


@claim("AV", family=True)
def averaged_envelope_describes_full_model(R):
    """Section 4: the modulation envelope of the averaged system (11) describes the full model (8) — for each
    figure case, the period means of N of (11) and (8) from the same state never part (differ by more than
    part_tol for persist periods) and end within part_tol."""
    out = []
    s = R.avf_summary
    for case in s.index:
        # cell by cell: a row (iterrows) would turn the integer columns into floats
        r = {col: s.at[case, col] for col in s.columns}
        part, fin, tol = r["part_period"], r["final_error"], r["part_tol"]
        never = not np.isfinite(part)
        ok = never and fin <= tol
        ev = ("never part" if never else f"part at period {int(part)}") + (
            f"; max error {r['max_error_before_part']:.3f} before; final error {fin:.3f}; "
            f"median ripple of N within a period {r['median_ripple']:.3f}"
        )
        why = ""
        if not ok:
            why = (
                "they part for good: both modulate, but (11) runs through its cycles at another rate and shape, so "
                "the envelopes drift apart"
                if fin > tol
                else "they part during the transient (the initial state is far from the slow manifold of (11), and the "
                "fast terms (11) drops are not small there) and meet again on the same periodic response"
            )
        out.append(
            Claim(
                f"AV-{case}",
                "section 4",
                f"{case}: the modulation envelope of the averaged system (11) describes the full model (8)",
                f"(11) and (8) from the figure's state; period means of N; they part where the difference "
                f"exceeds {tol} for {r['persist']} periods",
                verdict(ok),
                ev,
                "paper_figures/averaged_vs_full.png",
                why=why,
                paper="the envelope of (11) follows that of (8)",
                computed=("never part" if never else f"part at period {int(part)}") + f"; final error {fin:.3f}",
                tolerance=f"never apart by more than {tol} for {r['persist']} periods; final error ≤ {tol}",
                figures=(_figure_of_case(case),),
            )
        )
    return out


@claim("H1", figures=("fig07", "fig08", "errata_comparison"))
def hopf_frequency(R):
    """Eq. (24): the Hopf frequency as printed, Ω_H = ½√(ε(1+εσ)/(1+ε)) — the frequency of the critical Floquet
    pair of the full model at its first Neimark–Sacker point on the Fig. 8c branch must be nearer to the
    printed form than to the derived ½√(ε(1+εσ²)/(1+ε)) (ERRATA.md, (24b))."""
    hf = R.thresholds["hopf_frequency"]
    d_der = abs(hf["full_model_floquet"] - hf["derived"]) / hf["derived"]
    d_pr = abs(hf["full_model_floquet"] - hf["printed"]) / hf["printed"]
    return Claim(
        "H1",
        "eq. (24)",
        "Ω_H = ½√(ε(1+εσ)/(1+ε)) (printed)",
        f"frequency of the critical Floquet pair of the full model at its first Neimark–Sacker point on the "
        f"Fig. 8c branch (λ = {hf['lam']}, A = {hf['A_ns_full']:.4f})",
        verdict(d_pr < d_der),
        f"full model {hf['full_model_floquet']:.4f}; printed (24) {hf['printed']:.4f} ({d_pr:.0%} off); derived "
        f"½√(ε(1+εσ²)/(1+ε)) {hf['derived']:.4f} ({d_der:.0%} off)",
        R.fig8_map.figure,
        paper=f"{hf['printed']:.4f} (printed (24))",
        computed=f"{hf['full_model_floquet']:.4f} (full model, Floquet)",
        tolerance=f"nearer the printed form than the derived {hf['derived']:.4f}",
        why="" if d_pr < d_der else "(24) as printed has εσ where the derivation from Appendix C gives εσ² (ERRATA.md)",
    )
