"""CLAIMS.md: every registered claim evaluated on the loaded results, the ledger table, the convergence check.

:func:`ledger` is the job function of the rule ``claims`` (``sloshrom.pipeline.jobs``, job ``claims``).
"""

from __future__ import annotations

import pandas as pd

# the claim modules, imported in the order of the ledger: importing them registers their claims
from . import quoted_thresholds, structure, maps, time_histories, experiments  # noqa: F401
from .registry import CLAIMS, Claim, fmt
from .results import Results
from .table import claims_frame
from .tolerances import (
    CONVERGENCE_DEPTH_ATOL,
    CONVERGENCE_LABELS,
    CONVERGENCE_STATS,
    DEPENDS,
    MAP_AGREEMENT,
    REFUTED,
    SENSITIVITY,
    THRESHOLD_DIGITS,
    VERDICTS,
)

__all__ = ["evaluate", "render", "ledger"]


def evaluate(files: dict, prm: dict) -> list[Claim]:
    """All claims, in the order of the ledger, evaluated on the result files ``files`` (name → path, as
    listed by the rule; see :mod:`.results`) with the config values ``prm`` passed to the job."""
    R = files if isinstance(files, Results) else Results(files, prm)
    out = [c for entry in CLAIMS for c in entry(R)]
    ids = [c.id for c in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"claim ids {dup} occur twice in the ledger")
    return out


def _convergence_section(conv: pd.DataFrame) -> list[str]:
    lines = [
        "",
        "## Numerical convergence of the regime labels",
        "",
        "The map classification repeated on a coarse grid of each map set with the RK4 step halved and with "
        "the horizon (transient and window) doubled (rule `regime_convergence`). Stated tolerances: at most "
        f"{CONVERGENCE_LABELS:.0%} of the labels change, and at most {CONVERGENCE_LABELS:.0%} of the regular "
        f"modulated responses (LLE ≤ chaos_lle) move their depth D by more than {CONVERGENCE_STATS:g}·D + "
        f"{CONVERGENCE_DEPTH_ATOL:g} or their modulation period by more than {CONVERGENCE_STATS:g} (relative); "
        "the largest changes are phase-locked SMR cycles that lock onto a neighbouring cycle and small "
        "modulations next to a Neimark–Sacker point, which settle slowly. Chaotic responses have no pathwise "
        "limit: only their labels are required to hold.",
        "",
        "| map | variant | labels changed | points whose class changed | regular modulated: outside the "
        "tolerance / n; rel. change of depth / period, 99th percentile; max | chaotic modulated (n): max rel. "
        "change of depth | largest λ with a label change | within tolerance |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, r in conv.iterrows():
        stats_ok = r["regular_violations"] <= CONVERGENCE_LABELS * max(r["regular_modulated"], 1)
        ok = r["share_changed"] <= CONVERGENCE_LABELS and stats_ok
        lines.append(
            f"| {r['map']} | {r['variant']} | {r['labels_changed']}/{r['trajectories']} "
            f"({r['share_changed']:.2%}) | {r['points_class_changed']}/{r['points']} | "
            f"{r['regular_violations']}/{r['regular_modulated']}; {fmt(r['p99_rel_change_depth_regular'], 5)} / "
            f"{fmt(r['p99_rel_change_period_regular'], 5)}; {fmt(r['max_rel_change_depth_regular'], 4)} / "
            f"{fmt(r['max_rel_change_period_regular'], 4)} | ({r['chaotic_modulated']}) "
            f"{fmt(r['max_rel_change_depth_chaotic'])} | {fmt(r['changed_lam_max'])} | "
            f"{'yes' if ok else '**no**'} |"
        )
    return lines


def _fmt(x, spec: str) -> str:
    return "—" if x is None or x != x else format(x, spec)


def _curve_distance_section(R) -> list[str]:
    """The full model's fold and Neimark–Sacker points against the SN and Hopf points of (11), at the dampings
    the paper draws, and the strong resonances on the full model's NS curve (bifurcation_structure.json)."""
    lines = [
        "",
        "## The full model's bifurcation points against those of (11)",
        "",
        "Folds and Neimark–Sacker points of the 2π-periodic orbits of (8), located on their defining systems "
        "(`sloshrom.full.bifurcation_curves`), against the SN and Hopf points of (11), paired in order of A "
        "(— where one of the two has no partner); and the strong resonances (1:1 to 1:4, θ = 2π/q) on the full "
        "model's Neimark–Sacker curve.",
        "",
        "| set | λ | kind | A of (8) | A of (11) | ΔA | ΔA / A |",
        "|---|---|---|---|---|---|---|",
    ]
    notes = []
    for s in R.structure_sets():
        for row in s.get("distance", []):
            lines.append(
                f"| {s['name']} | {row['lam']:g} | {'fold / SN' if row['kind'] == 'fold' else 'NS / Hopf'} | "
                f"{_fmt(row['A_full'], '.5f')} | {_fmt(row['A_averaged'], '.5f')} | {_fmt(row['dA'], '+.5f')} | "
                f"{_fmt(row['dA_rel'], '+.2%')} |"
            )
        full = s.get("full", {})
        if full.get("error"):
            notes.append(f"- {s['name']}: the full model's NS curve was not computed ({full['error']}).")
        elif "resonances" in full:
            res = full["resonances"]
            th = full.get("theta_range") or []
            span = f"θ ∈ [{th[0]:.4f}, {th[1]:.4f}] along it" if th else "no point"
            notes.append(
                f"- {s['name']}: "
                + (
                    "no strong resonance on the NS curve of (8) (" + span + ")"
                    if not res
                    else "strong resonances on the NS curve of (8): "
                    + "; ".join(f"1:{int(q['q'])} at (λ, A) = ({q['lam']:.4f}, {q['A']:.4f})" for q in res)
                )
                + "."
            )
    return lines + [""] + notes


def render(files: dict, prm: dict, claims: list[Claim] | None = None) -> str:
    """CLAIMS.md: summary, the ledger table, the tolerances, the convergence check, and the claims that did not
    hold and why; ``claims``: the claims already evaluated on these results (default: evaluated here)."""
    R = files if isinstance(files, Results) else Results(files, prm)
    cl = evaluate(R, prm) if claims is None else claims
    counts = {v: sum(c.verdict == v for c in cl) for v in VERDICTS}
    lines = [
        "# CLAIMS — the paper's claims tested on the full model",
        "",
        "Generated by `snakemake -c2` (rule `claims`, `sloshrom.studies.claims`); do not edit. "
        "Every verdict is computed "
        "from the workflow's results (`results/regimes/`); the evidence figures are in `paper_figures/`.",
        "",
        "Summary: " + ", ".join(f"{n} {v}" for v, n in counts.items()) + f" ({len(cl)} claims).",
        "",
        f"Tolerances: a map-wide claim holds when ≥ {MAP_AGREEMENT:.0%} of the relevant grid points agree; "
        f"a quoted threshold when the computed value rounds to it at {THRESHOLD_DIGITS} decimals; "
        "a full-model threshold when it "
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
    # the convergence table is evidence for every map claim, not a claim of the paper: it follows the ledger
    lines += _convergence_section(R.convergence)
    lines += _curve_distance_section(R)
    lines += ["", "## Claims that did not hold, and why", ""]
    bad = [c for c in cl if c.verdict in (REFUTED, DEPENDS)]
    if not bad:
        lines.append("None.")
    for c in bad:
        lines.append(f"- **{c.id}** ({c.where}) — *{c.statement}*: {c.verdict}. {c.why or c.evidence}")
    return "\n".join(lines) + "\n"


def ledger(prm: dict, inputs: list[str]):
    """Job ``claims``: CLAIMS.md and the claim table results/claims.csv (:func:`.table.claims_frame`) from the
    result files ``inputs``, named in order by ``prm["input_names"]`` — both from one evaluation of the claims."""
    names = prm["input_names"]
    if len(names) != len(inputs):
        raise ValueError(f"{len(inputs)} input files for {len(names)} input names")
    R = Results(dict(zip(names, inputs)), prm)
    cl = evaluate(R, prm)
    return render(R, prm, cl), claims_frame(cl)
