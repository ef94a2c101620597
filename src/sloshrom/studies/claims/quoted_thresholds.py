"""Claims T1–T3, T1f, T2f: the thresholds the paper quotes, on the averaged system (11) and on the full model (8).

All numbers come from ``results/regimes/thresholds.json`` (closed forms, the numerical routes on (11) of
:mod:`sloshrom.studies.thresholds`, and the full model's critical dampings by continuation).
"""

from __future__ import annotations

from .registry import Claim, claim, number, verdict
from .tolerances import BEYOND, THRESHOLD_DIGITS, averaging_rtol

__all__ = ["quoted_threshold", "FIG8_CAPTION", "FIG13_CAPTION"]

#: the caption of Fig. 8 (and of Figs. 10–12) that quotes both critical dampings
FIG8_CAPTION = (
    r"$k = 4/3, \sigma = 5, \varepsilon = 0.05, \beta = 5 \Rightarrow \lambda_{cr,H} = 0.268, "
    r"\lambda_{cr,SN} = 0.577$"
)
#: the caption of Fig. 13 that quotes the SMR threshold
FIG13_CAPTION = r"$\lambda = 0.2 \Rightarrow A > A_{cr,SMR} = 0.176$"


def quoted_threshold(cid, where, name, quoted, closed, numerical, eq, figure) -> Claim:
    """A quoted threshold holds when its closed form ``eq`` and the independent numerical route on (11)
    both round to the quoted value at :data:`THRESHOLD_DIGITS` decimals (the paper's printed digits: this
    tolerance is not scaled by the sensitivity run)."""
    ok = round(closed, THRESHOLD_DIGITS) == quoted and round(numerical, THRESHOLD_DIGITS) == quoted
    return Claim(
        cid,
        where,
        f"{name} = {quoted}",
        f"closed form {eq} and an independent numerical route on the "
        "averaged system (11) (sloshrom.studies.thresholds)",
        verdict(ok),
        f"closed form {closed:.6f}, numerical {numerical:.6f}",
        figure,
        paper=f"{quoted}",
        computed=f"{closed:.6f} (closed form {eq}); {numerical:.6f} (numerical, on (11))",
        tolerance=f"both round to {quoted} at {THRESHOLD_DIGITS} decimals (the digits the paper prints)",
        why="" if ok else f"{name} computed from {eq} does not round to the quoted {quoted}",
        cause="" if ok else "misprint",
    )


@claim(
    "T1",
    figures=("fig07", "fig08"),
    quote=FIG8_CAPTION,
    place="Fig. 8 caption (also Figs. 7, 10–12)",
    reading="the first number: λ_cr,H (25) at the Fig. 6/8 set is 0.268 to the printed digits",
)
def lambda_hopf_quoted(R):
    """Figs. 7, 8 captions: λ_cr,H = 0.268 at k = 4/3, σ = 5, ε = 0.05, β = 5 — the damping above which (11)
    has no Hopf point, closed form (25) and the damping where the Hopf locus (24) of (11) empties."""
    th = R.thresholds["lambda_hopf"]
    return quoted_threshold(
        "T1",
        "Figs. 7, 8 captions; eq. (25)",
        "λ_cr,H",
        0.268,
        th["closed"],
        th["numerical_11"],
        "(25)",
        R.fig8_map.figure,
    )


@claim(
    "T2",
    figures=("fig04", "fig08"),
    quote=FIG8_CAPTION,
    place="Fig. 8 caption (also Figs. 10–12)",
    reading="the second number: λ_cr,SN (17) at the Fig. 6/8 set is 0.577 to the printed digits",
)
def lambda_sn_quoted(R):
    """Fig. 8 caption: λ_cr,SN = 0.577 — the damping above which (11) has no saddle-node, closed form (17)
    (the cusp of the SN contour (16)) and the damping where the SN locus of (11) empties."""
    th = R.thresholds["lambda_sn"]
    return quoted_threshold(
        "T2", "Fig. 8 caption; eq. (17)", "λ_cr,SN", 0.577, th["closed"], th["numerical_11"], "(17)", R.fig8_map.figure
    )


@claim(
    "T3",
    figures=("fig13", "fig15c"),
    quote=FIG13_CAPTION,
    place="Fig. 13 caption",
    reading="A_crit,SMR (45) at λ = 0.2, k = 4/3 is 0.176 to the printed digits",
)
def a_smr_quoted(R):
    """Fig. 13 caption: A_cr,SMR = 0.176 at λ = 0.2, k = 4/3 — the least forcing for strongly modulated
    responses, closed form (45) and the least A at which (43) has folded singularities."""
    th = R.thresholds["a_smr"]
    k = R.prm["fig13"]["k"]
    return quoted_threshold(
        "T3",
        "Fig. 13 caption; eq. (45)",
        f"A_cr,SMR (λ = {number(th['lam'])}, k = {number(k)})",
        0.176,
        th["closed"],
        th["numerical"],
        "(45)",
        R.smr_map.figure,
    )


def _full_model_threshold(R, cid, key, name, quoted, eq, kind) -> Claim:
    """The full model's counterpart of λ_cr (11): the largest λ at which the periodic branch of (8) still has
    the bifurcation ``kind`` ("Hopf": Neimark–Sacker points; "SN": folds) must lie within the relative accuracy
    of first-order averaging (:func:`~.tolerances.averaging_rtol`: ε) of the closed form ``eq``."""
    th = R.thresholds
    full, closed = th[key]["full_model"], th[key]["closed"]
    f8 = R.prm["fig08"]
    tol = averaging_rtol(f8["eps"])
    rel = abs(full - closed) / closed
    ok = rel <= tol
    what = "Neimark–Sacker points (the Hopf points of (11))" if kind == "Hopf" else "folds (saddle-nodes)"
    curve = "Neimark–Sacker" if kind == "Hopf" else "fold"
    second = th[key].get("full_model_bisection")
    also = (
        f'; second route, bisection on λ of "the branch has {what}" to {th["xtol_full_model"]}: {second:.4f}'
        if second is not None
        else ""
    )
    return Claim(
        cid,
        f"sections 3.1.1, 3.2.1; eq. {eq}",
        f"the full model (8) has its last {kind} ({curve}) point at {name} {eq} = {closed:.4f}, within the "
        "accuracy of first-order averaging",
        f"largest λ of the full model's {curve} curve of 2π-periodic orbits of (8), continued in (λ, A) on its "
        f"defining system (Floquet multipliers; no averaging) through its turning point in λ, against {eq}",
        verdict(ok),
        f"full model: {full:.4f} vs {eq} {closed:.4f}: relative difference {rel:.1%} (tolerance ε = "
        f"{f8['eps']:g} relative){also}",
        R.fig8_map.figure,
        paper=f"{closed:.4f} ({eq}, from (11))",
        computed=f"{full:.4f} (full model (8))" + (f"; {second:.4f} (bisection)" if second is not None else ""),
        tolerance=f"relative difference ≤ {tol:.3g} (first-order averaging: O(ε))",
        why=(
            ""
            if ok
            else f"the full model still has {what} at λ = {full:.3f} > {closed:.3f}: the averaged "
            f"system (11) misplaces the bifurcation set by O(εβ, εσ) = ({f8['eps'] * f8['beta']:.2f}, "
            f"{f8['eps'] * f8['sigma']:.2f}), which are not small at the Fig. 6/8 set"
        ),
        cause="" if ok else "averaging",
    )


@claim("T1f", figures=("fig08", "atlas"), kind=BEYOND)
def lambda_hopf_full_model(R):
    """Beyond the paper: λ_cr,H (25) on the full model (8) — its periodic branch must lose its last
    Neimark–Sacker point within first-order averaging's accuracy of (25)."""
    return _full_model_threshold(R, "T1f", "lambda_hopf", "λ_cr,H", 0.268, "(25)", "Hopf")


@claim("T2f", figures=("fig04", "fig08", "atlas"), kind=BEYOND)
def lambda_sn_full_model(R):
    """Beyond the paper: λ_cr,SN (17) on the full model (8) — its periodic branch must lose its last fold
    within first-order averaging's accuracy of (17)."""
    return _full_model_threshold(R, "T2f", "lambda_sn", "λ_cr,SN", 0.577, "(17)", "SN")
