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
from .tolerances import DEPENDS, FRAGILE, REFUTED, SENSITIVITY, averaging_rtol, current_factor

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


def _labels(R, case: str) -> list[str]:
    """The labels of ``case`` with the SMR/regularity thresholds changed by ±SENSITIVITY (case_sensitivity.csv)."""
    s = R.case_sensitivity
    return sorted(set(s[s["case"] == case]["regime"]))


def _sensitive(R, case: str) -> str:
    """Empty if the label of ``case`` is the same with the SMR/regularity thresholds changed by ±SENSITIVITY,
    else the labels it takes."""
    s = R.case_sensitivity
    labels = set(s[s["case"] == case]["regime"])
    if labels == {R.figure_cases.loc[case, "regime"]}:
        return ""
    return f" (label changes under ±{SENSITIVITY:.0%} thresholds: {sorted(labels)})"


def case_stats(R, case: str, named: bool = True) -> str:
    """The evidence of one figure case: its label, depth, mean amplitude, LLE, stable periodic orbits of (8)
    (``named``: after the case's name)."""
    r = R.figure_cases.loc[case]
    return (
        (f"{case}: " if named else "")
        + f"{r['regime']}{_sensitive(R, case)}, depth {r['depth']:.3f}, ⟨N⟩ {r['mean']:.3f}, "
        f"LLE {fmt(r['lle'], 4)}, stable periodic orbits of (8): {int(r['n_stable_orbits'])}"
    )


def label_verdict(R, cases, ok: bool) -> tuple[str, str]:
    """(verdict, sensitivity) of a row decided by the regime labels of ``cases``: fragile when a label changes
    with the classifier's SMR/regularity thresholds moved ±SENSITIVITY, else :func:`verdict` of ``ok``."""
    moved = [f"{c} takes {', '.join(_labels(R, c))}" for c in cases if _sensitive(R, c)]
    if moved:
        return FRAGILE, f"as stated: {verdict(ok)}; with the thresholds ±{SENSITIVITY:.0%} " + "; ".join(moved)
    return verdict(ok), f"labels unchanged with the thresholds ±{SENSITIVITY:.0%}"


def averaged_modulation(R, case: str, periods: int = 200) -> float:
    """Envelope depth (max − min)/(max + min) of the period means of N of (11) over the last ``periods``."""
    s = R.avf_series
    x = s[s["case"] == case]["N_avg"].to_numpy()[-periods:]
    return float((x.max() - x.min()) / (x.max() + x.min()))


@claim(
    "F10",
    figures=("fig10",),
    quote="Figure 10- single periodic solution",
    place="Fig. 10 caption; section 4",
    reading="from the stated state (at rest) the full model settles on a periodic response, and (8) has exactly "
    "one stable periodic orbit there",
)
def fig10_single_periodic(R):
    """Fig. 10: at λ = 0.6 > λ_cr,SN, from rest, a single periodic solution — the full model's regime from the
    stated state is periodic and (8) has exactly one stable periodic orbit (Floquet)."""
    fc = R.figure_cases
    ok = fc.loc["fig10", "regime"] == "periodic" and fc.loc["fig10", "n_stable_orbits"] == 1
    v, sens = label_verdict(R, ["fig10"], ok)
    return Claim(
        "F10",
        "Fig. 10",
        "single periodic solution (λ = 0.6 > λ_cr,SN, at rest)",
        "classifier on the full model from the stated state; stable periodic orbits (Floquet)",
        v,
        case_stats(R, "fig10") + f" (A = {fc.loc['fig10', 'A']}: not stated in the paper, config fig10)",
        "paper_figures/fig10.png",
        paper="periodic; one stable periodic orbit",
        computed=f"{fc.loc['fig10', 'regime']}; {int(fc.loc['fig10', 'n_stable_orbits'])} stable periodic orbit(s)",
        tolerance=_LABEL,
        why="" if ok else "the full model does not settle on its only periodic response from rest",
        cause="" if ok else "averaging",
        sensitivity=sens,
    )


@claim(
    "F11",
    figures=("fig11",),
    quote="Figure 11-double periodic solution",
    place="Fig. 11 caption; section 4",
    reading="the two stated initial states reach two different periodic responses (the amplitude jump)",
)
def fig11_amplitude_jump(R):
    """Fig. 11: a double periodic solution (amplitude jump) — the two stated initial states reach two periodic
    responses whose mean amplitudes ⟨N⟩ differ by more than the state tolerance."""
    a, b = R.figure_cases.loc["fig11a"], R.figure_cases.loc["fig11b"]
    ok = a["regime"] == b["regime"] == "periodic" and abs(a["mean"] - b["mean"]) > R.prm["regimes"]["state_tol"]
    v, sens = label_verdict(R, ["fig11a", "fig11b"], ok)
    return Claim(
        "F11",
        "Fig. 11",
        "double periodic solution (amplitude jump): the two initial states reach two different periodic responses",
        "classifier from both states; basins of attraction",
        v,
        f"{case_stats(R, 'fig11a')}; {case_stats(R, 'fig11b')}; basins: {describe_basins(R.basins_of_case('fig11a'))}",
        "paper_figures/basins.png",
        paper="two different periodic responses",
        computed=f"{a['regime']} ⟨N⟩ = {a['mean']:.3f} (a), {b['regime']} ⟨N⟩ = {b['mean']:.3f} (b)",
        tolerance=f"both periodic, ⟨N⟩ apart by more than state_tol = {R.prm['regimes']['state_tol']:g}",
        why="" if ok else "the two stated states do not reach two periodic responses in the full model",
        cause="" if ok else "averaging",
        sensitivity=sens,
    )


@claim(
    "F12",
    figures=("fig12",),
    quote="The case of coexistence of both periodic solution and weakly quasiperiodic regime",
    place='section 4; Fig. 12 caption ("Quasi-periodic solution")',
    reading="at the Fig. 12 point a periodic response and a weakly quasi-periodic one coexist, and the stated "
    "state (u̇₀ = 0.5) reaches the quasi-periodic one",
)
def fig12_weakly_quasi_periodic(R):
    """Fig. 12 and section 4: a periodic solution coexists with a weakly quasi-periodic regime, which the state
    u̇₀ = 0.5 shows — the full model's regime from that state is weak-qp; if not, whether weak-qp is reached
    from any state of the basin plane (depends on initial conditions) and what (11) does from that state."""
    sh = R.basins_of_case("fig12")
    ok = R.figure_cases.loc["fig12", "regime"] == "weak-qp"
    avg_mod = averaged_modulation(R, "fig12")
    periodic_depth = R.prm["regimes"]["thresholds"]["periodic_depth"]
    point = R.figure_cases.loc["fig12"].to_dict()
    v, sens = label_verdict(R, ["fig12"], ok)
    if not ok and v != FRAGILE:
        v = DEPENDS if "weak-qp" in basin_attractors(sh) else REFUTED
    return Claim(
        "F12",
        "Fig. 12 and section 4",
        "coexistence of a periodic solution and a weakly quasi-periodic regime; "
        "the state u̇0 = 0.5 shows the quasi-periodic one",
        "classifier from the stated state; basins; (11) from the same state",
        v,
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
            "this damping (row M3)"
        ),
        cause="" if ok or v != REFUTED else "subcritical",
        sensitivity=sens,
    )


def _same_case(R, a: str, b: str) -> bool:
    """Whether figure cases ``a`` and ``b`` are one computation (same parameters and initial state)."""
    fc = R.figure_cases
    cols = [c for c in ("eps", "sigma", "beta", "k", "lam", "A", "u0", "v0", "du0", "dv0") if c in fc.columns]
    return all(fc.loc[a, c] == fc.loc[b, c] for c in cols)


@claim(
    "F13",
    family=True,
    figures=("fig13", "fig15c"),
    quote="Figure 13- SMR regime",
    place="Fig. 13 caption; Fig. 15c (the same parameters and state)",
    reading="from the stated state, at A = 0.3 > A_cr,SMR = 0.176, the full model shows a strongly modulated "
    "response; Fig. 15c draws the same run over more periods (one computation, listed once)",
)
def fig13_smr(R):
    """Figs. 13, 15c: a strongly modulated response at A = 0.3 > A_cr,SMR = 0.176 (45) from the stated state —
    the full model's regime is smr; Fig. 15c's case is evaluated only if it is another computation."""
    cases = ["fig13"] + ([] if _same_case(R, "fig13", "fig15c") else ["fig15c"])
    out = []
    for case in cases:
        ok = R.figure_cases.loc[case, "regime"] == "smr"
        v, sens = label_verdict(R, [case], ok)
        same = " (Fig. 15c: the same run)" if case == "fig13" and len(cases) == 1 else ""
        out.append(
            Claim(
                f"F13-{case}",
                f"Fig. {case[3:]}",
                "SMR regime (A = 0.3 > A_cr,SMR = 0.176)",
                "classifier on the full model from the stated state",
                v,
                case_stats(R, case, named=False) + same,
                f"paper_figures/{case}.png",
                paper="smr",
                computed=_label(R, case),
                tolerance=_LABEL,
                why="" if ok else "the full model does not show SMR from the stated state",
                cause="" if ok else "necessary",
                sensitivity=sens,
            )
        )
    return out


@claim(
    "F14d",
    figures=("fig14d",),
    quote="Figure 14- Nonlinear beatings response regime",
    place="Fig. 14 caption, panel d (the current model)",
    reading="from the state at rest (β and the initial state are not stated: config fig14d) the full model shows a "
    "regular modulation (weak-qp)",
)
def fig14d_beatings(R):
    """Fig. 14d: nonlinear beatings, a regular modulation — the full model's regime from rest is weak-qp."""
    ok = R.figure_cases.loc["fig14d", "regime"] == "weak-qp"
    v, sens = label_verdict(R, ["fig14d"], ok)
    return Claim(
        "F14d",
        "Fig. 14d",
        "nonlinear beatings (a regular modulation)",
        "classifier from the state at rest (β and the initial state not stated: config fig14d)",
        v,
        case_stats(R, "fig14d"),
        "paper_figures/fig14d.png",
        paper="weak-qp (regular beatings)",
        computed=_label(R, "fig14d"),
        tolerance=_LABEL,
        why="" if ok else "the full model's response from rest is not a regular modulation",
        cause="" if ok else "averaging",
        sensitivity=sens,
    )


@claim(
    "SIM1",
    figures=("fig10", "fig11", "fig12"),
    quote="is shown in Figure 10 in terms of time history simulation and slow flow evolution on the SIM",
    place="section 4 (Figs. 10–12)",
    reading="the slow trajectory of the full model (period means on the plane (N, 4|C|²)) lies on the SIM (31) "
    "over the second half of each run of Figs. 10–12, within the accuracy of first-order averaging (median "
    "relative residual of 4|C|² at most ε); the slow manifold of (11) at the run's ε is the second route",
)
def slow_flow_on_the_sim(R):
    """Section 4: Figs. 10–12 show the slow flow evolving on the SIM (31) — the median relative residual of the
    full model's slow trajectory from (31) must be within :func:`~.tolerances.averaging_rtol` (sim_distance.csv),
    for every run; the residual from the slow manifold of (11) says what the trajectory follows instead."""
    t = R.sim_distance
    tol = averaging_rtol(float(t["eps"].max()))
    on = t["residual_sim31"] <= tol
    ok = bool(on.all())
    ev = "; ".join(
        f"{r['case']}: {r['residual_sim31']:.1%} from (31), {r['residual_sim11']:.1%} from the slow manifold of (11)"
        for _, r in t.iterrows()
    )
    return Claim(
        "SIM1",
        "section 4",
        "the slow flow of Figs. 10–12 evolves on the SIM (31)",
        f"median relative residual of 4|C|² from the SIM (31) over the second half of each run (tolerance {tol:.3g})",
        verdict(ok),
        ev,
        "paper_figures/fig10.png",
        paper="on the SIM (31)",
        computed=f"{int(on.sum())} of {len(t)} runs within {tol:.3g} of (31)",
        tolerance=f"median |Δ(4|C|²)|/4|C|² ≤ ε = {tol:.3g} (scaled)",
        why=""
        if ok
        else "the SIM (31) is the ε → 0 limit of (28)–(29), which drops the O(ε(1 + |σ| + β)) terms of (11): at the "
        "Fig. 6/8 set (εσ = εβ = 0.25) the full model's slow trajectory lies off (31), nearer the slow manifold of "
        "(11) at the run's ε",
        cause="" if ok else "averaging",
    )


#: the column of the averaged-vs-full summary that holds the verdict of its criterion, per sensitivity factor
_DESCRIBES = {1.0: "describes", 0.5: "describes_half", 2.0: "describes_double"}


@claim(
    "AV",
    family=True,
    quote="The analytical predictions were validated numerically.",
    place="section 6 (the comparison of section 4)",
    reading="for each time history of sections 4–5 (Figs. 10–13, 14d, 15c), the envelope of (11) from the same "
    "initial state describes that of (8) after the transient: the criterion of the header (relative L2 error of "
    "the envelope and error of the modulation period), one for every case",
)
def averaged_envelope_describes_full_model(R):
    """Sections 4, 6: the modulation envelope of the averaged system (11) describes the full model (8) — for each
    figure case, after the transient, the relative L2 error of the period means of N and the relative error of
    the modulation period are within the stated tolerances (:mod:`sloshrom.studies.averaged_vs_full`; the
    verdicts with the tolerances halved and doubled are columns of the summary)."""
    s = R.avf_summary
    col = _DESCRIBES[current_factor()]
    groups: dict[tuple, list[str]] = {}
    for case in s.index:
        # one computation (Figs. 13 and 15c share parameters and state) is listed once, under all its names
        key = tuple(
            f"{s.at[case, c]:.12g}" if isinstance(s.at[case, c], float) else str(s.at[case, c]) for c in s.columns
        )
        groups.setdefault(key, []).append(case)
    out = []
    for names in groups.values():
        case = names[0]
        # cell by cell: a row (iterrows) would turn the integer columns into floats
        r = {c: s.at[case, c] for c in s.columns}
        ok = bool(r[col])
        modulates = bool(np.isfinite(r["mod_period_full"]) or np.isfinite(r["mod_period_avg"]))
        periods = (
            f"modulation period (8) {fmt(r['mod_period_full'], 2)}, (11) {fmt(r['mod_period_avg'], 2)}: "
            f"error {fmt(r['mod_period_error'], 3)}"
            if modulates
            else "neither modulates"
        )
        ev = (
            f"transient {int(r['transient_periods'])} periods (not counted); over the next "
            f"{int(r['window_periods'])}: relative L2 error {r['rel_l2_error']:.3f}; {periods}; median ripple of N "
            f"within a period {r['median_ripple']:.3f}"
        )
        why = ""
        if not ok:
            why = (
                "(11) runs through its modulation at another rate or shape, so the envelopes drift apart"
                if modulates
                else "(11) settles on another response than (8), or at another amplitude"
            )
        label = "+".join(names)
        out.append(
            Claim(
                f"AV-{label}",
                "section 4",
                "the modulation envelope of the averaged system (11) describes the full model (8)",
                "(11) and (8) from the figure's state; period means of N after the transient",
                verdict(ok),
                ev,
                "paper_figures/averaged_vs_full.png",
                why=why,
                cause="" if ok else "averaging",
                paper="the envelope of (11) follows that of (8)",
                computed=f"relative L2 error {r['rel_l2_error']:.3f}; period error {fmt(r['mod_period_error'], 3)}",
                tolerance=f"relative L2 error ≤ {r['l2_tol']:g}, period error ≤ {r['period_tol']:g} (×"
                f"{current_factor():g} in the sensitivity run)",
                figures=tuple(dict.fromkeys(_figure_of_case(n) for n in names)),
            )
        )
    return out


@claim(
    "H1",
    figures=("fig07", "fig08", "errata_comparison"),
    quote=r"\Omega_H &= \pm \frac{1}{2} \sqrt{\frac{\varepsilon(1 + \varepsilon\sigma)}{1 + \varepsilon}}",
    place="eq. (24), second line",
    reading="the Hopf frequency: the frequency of the critical Floquet pair of the full model at its first "
    "Neimark–Sacker point on the Fig. 8c branch must be nearer the printed form than the derived one",
)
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
        why=""
        if d_pr < d_der
        else f"(24) as printed has εσ where the derivation from Appendix C gives εσ² ({R.erratum('(24b)')})",
        cause="" if d_pr < d_der else "misprint",
    )
