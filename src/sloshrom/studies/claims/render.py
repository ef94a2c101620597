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
    BEYOND,
    CAUSES,
    CONFIRMED,
    CONVERGENCE_DEPTH_ATOL,
    CONVERGENCE_LABELS,
    CONVERGENCE_STATS,
    DEPENDS,
    FRAGILE,
    MAP_DISAGREEMENT,
    BIFURCATION_LAMBDA_TOL,
    NOT_CHECKABLE,
    PAPER,
    REFUTED,
    SENSITIVITY,
    THRESHOLD_DIGITS,
    TOLERANCE_FACTORS,
    VERDICT_MEANINGS,
    VERDICTS,
    AVERAGING_RTOL_PER_EPS,
    tolerance_scale,
)

__all__ = ["evaluate", "render", "ledger"]


def _evaluate_once(R) -> list[Claim]:
    out = [c for entry in CLAIMS for c in entry(R)]
    ids = [c.id for c in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"claim ids {dup} occur twice in the ledger")
    return out


def evaluate(files: dict, prm: dict) -> list[Claim]:
    """All claims, in the order of the ledger, evaluated on the result files ``files`` (name → path, as
    listed by the rule; see :mod:`.results`) with the config values ``prm`` passed to the job.

    The sensitivity run: every claim is evaluated again with each choice-tolerance (:func:`.tolerances.scaled`)
    halved and doubled, and with the regime maps' labels re-decided with the classifier's SMR and regularity
    thresholds moved ±20% (:meth:`.results.Results.label_variant`, when the results hold them). A verdict that
    is not the same in every run becomes *fragile*, and its row says what it is in each (``sensitivity``);
    claims on figure cases re-decide their own labels (case_sensitivity.csv) and mark themselves fragile the
    same way."""
    R = files if isinstance(files, Results) else Results(files, prm)
    base = _evaluate_once(R)
    runs = {}
    for factor in TOLERANCE_FACTORS[1:]:
        with tolerance_scale(factor):
            runs[f"tolerances ×{factor:g}"] = _evaluate_once(R)
    for factor in R.label_factors():
        with R.label_variant(factor):
            runs[f"map thresholds ×{factor:g}"] = _evaluate_once(R)
    for i, c in enumerate(base):
        if c.verdict == NOT_CHECKABLE:
            continue
        others = {name: run[i].verdict for name, run in runs.items()}
        if any(v != c.verdict for v in others.values()):
            told = "; ".join(f"{name}: {v}" for name, v in others.items() if v != c.verdict)
            c.sensitivity = f"as stated: {c.verdict}; {told}" + (f"; {c.sensitivity}" if c.sensitivity else "")
            c.verdict, c.cause = FRAGILE, ""
        elif not c.sensitivity:
            c.sensitivity = "same verdict with the tolerances halved and doubled" + (
                f" and the map thresholds ±{SENSITIVITY:.0%}" if R.label_factors() else ""
            )
    return base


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


def _cell(x: str) -> str:
    return str(x).replace("|", "\\|").replace("\n", " ")


def figure_link(figure: str) -> str:
    """The evidence figure as a link relative to docs/, where CLAIMS.md is published (its figures are copied
    to docs/figures/); "—" if the row has none."""
    if figure in ("", "—"):
        return "—"
    name = figure.rsplit("/", 1)[-1]
    return f"[{name}](figures/{name})"


def quoted(c: Claim) -> str:
    """The row's quote as the paper prints it (LaTeX in $…$, which GitHub renders), in quotation marks."""
    return f"“{c.quote}”" if c.quote else c.statement


# ----------------------------------------------------------------------------- the verdict on the paper
# (CLAIMS.md, the gallery and the README's first screen say it in these words, from the same rows: objects with
# the attributes id, kind, verdict, cause — Claim objects, or the rows of the claim table as namedtuples)
def counts_text(rows) -> str:
    """ "n verdict, …" over :data:`~.tolerances.VERDICTS` (those that occur)."""
    rows = list(rows)
    told = ", ".join(f"{n} {v}" for v in VERDICTS if (n := sum(r.verdict == v for r in rows)))
    return told or "none"


def cause_table(rows) -> list[str]:
    """The refuted rows counted by cause: | cause | refuted rows | what it means | (Markdown lines)."""
    bad = [r for r in rows if r.verdict == REFUTED]
    if not bad:
        return ["No row is refuted."]
    lines = ["| cause | refuted rows | what it means |", "|---|---|---|"]
    for key, meaning in CAUSES.items():
        ids = [r.id for r in bad if r.cause == key]
        if ids:
            lines.append(f"| {key} | {len(ids)}: {', '.join(ids)} | {_cell(meaning)} |")
    return lines


def summary_sentence(paper) -> str:
    """One sentence on the paper as a whole, from its rows: how many statements hold, and why the others fail."""
    paper = list(paper)
    ok = sum(r.verdict == CONFIRMED for r in paper)
    bad = [r for r in paper if r.verdict == REFUTED]
    causes = [k for k in CAUSES if any(r.cause == k for r in bad)]
    return (
        f"Of the paper's {len(paper)} statements tested here, {ok} are confirmed on the model they are about"
        + (f" and {len(bad)} refuted, for {len(causes)} cause(s): {', '.join(causes)}" if bad else "")
        + f" ({counts_text(paper)})."
    )


def verdict_summary(rows) -> list[str]:
    """The verdict on the paper in Markdown: the sentence, the table of the refuted statements by cause, and the
    same for the tests the replication adds, counted separately."""
    rows = list(rows)
    paper = [r for r in rows if r.kind == PAPER]
    beyond = [r for r in rows if r.kind == BEYOND]
    return [
        summary_sentence(paper),
        "",
        *cause_table(paper),
        "",
        f'The replication\'s own tests ("Beyond the paper", counted separately): {counts_text(beyond)}.',
        "",
        *cause_table(beyond),
    ]


def _criteria() -> list[str]:
    return [
        "## Verdicts and criteria",
        "",
        "Verdicts, one per row:",
        "",
        *(f"* **{v}** — {VERDICT_MEANINGS[v]}." for v in VERDICTS),
        "",
        "Criteria, one per kind of statement, with the reason for each tolerance:",
        "",
        f"* *A number the paper quotes* holds when its closed form and an independent numerical route on (11) "
        f"both round to it at the {THRESHOLD_DIGITS} decimals the paper prints. This tolerance is the paper's "
        "printing, not a choice: it is not scaled in the sensitivity run.",
        "* *The bifurcation structure of (11)* (where its Hopf set ends, what a panel of Fig. 8 draws): Newton on "
        f"the defining systems solves to ~1e-13; two dampings agree within {BIFURCATION_LAMBDA_TOL:g}.",
        f"* *The full model (8) against (11)* (its folds, Neimark–Sacker points, critical dampings, SMR onset): "
        "first-order averaging drops terms O(ε) relative to those it keeps, so (11) can promise a relative "
        f"accuracy O(ε); with the constant taken as {AVERAGING_RTOL_PER_EPS:g}, they agree when the relative "
        "difference is at most ε (ε = 0.05 at the paper's sets). Whether that holds here is row A1.",
        f"* *A statement about the (λ, A) plane* holds when at most {MAP_DISAGREEMENT:.0%} of the relevant grid "
        "points of the regime map disagree: the labels change at up to 1% of the points under step halving or "
        "horizon doubling (section below), and an O(ε) displacement of a boundary moves a few per cent of a "
        "100 × 100 map. The shares are counted on the uniform grid of `results/regimes/maps/<map>/points.csv`; "
        "the gallery draws the maps refined along their boundaries (`sloshrom.studies.refined_maps`), whose "
        "nodes are not counted: a refined map's nodes crowd where labels change, and would weigh the boundaries.",
        "* *A regime in a time history* (Figs. 10–14d) is the label of `sloshrom.full.regimes` with the thresholds "
        f"of `config.yaml` (`regimes: thresholds`), re-decided with the SMR and regularity thresholds moved "
        f"±{SENSITIVITY:.0%}: a label that changes makes the row *fragile*.",
        "* *The envelope of (11) against (8)* (row AV): from the same state, after the transient (its length is "
        "reported, not counted against the claim), the relative L2 error of the period means of N and the "
        "relative error of the modulation period must be within the tolerances of `config.yaml` "
        "(`regimes: averaged_vs_full`), which are tied to ε there.",
        "",
        "The sensitivity run: every row is evaluated again with every tolerance that is a choice halved and "
        f"doubled ({', '.join(f'×{f:g}' for f in TOLERANCE_FACTORS[1:])}), and with the regime maps' labels "
        f"re-decided with the classifier's SMR and regularity thresholds moved ±{SENSITIVITY:.0%} "
        "(`results/regimes/claims/map_sensitivity.csv`). A verdict that is not the same in every run is "
        "*fragile*; the *sensitivity* column says what it is in each.",
    ]


def _table(rows: list[Claim], paper: bool) -> list[str]:
    if paper:
        head = "| # | place | the paper says | read as | check | evidence | sensitivity | verdict | cause |"
    else:
        head = "| # | the replication tests | check | evidence | sensitivity | verdict | cause |"
    lines = [head, "|" + "---|" * (9 if paper else 7)]
    for c in rows:
        ev = f"{c.evidence} ({figure_link(c.figure)})" if c.figure not in ("", "—") else c.evidence
        cells = (
            [c.id, c.where, quoted(c), c.reading or "as written", c.check]
            if paper
            else [c.id, f"{c.statement} ({c.where})", c.check]
        )
        cells += [ev, c.sensitivity or "—", f"**{c.verdict}**", c.cause or "—"]
        lines.append("| " + " | ".join(_cell(x) for x in cells) + " |")
    return lines


def render(files: dict, prm: dict, claims: list[Claim] | None = None) -> str:
    """CLAIMS.md: the verdict on the paper (by verdict and cause), the verdicts and criteria, the table of the
    paper's statements, the table of the tests the replication adds, the convergence check, the full model's
    bifurcation points against those of (11), and the rows that did not hold and why; ``claims``: the claims
    already evaluated on these results (default: evaluated here)."""
    R = files if isinstance(files, Results) else Results(files, prm)
    cl = evaluate(R, prm) if claims is None else claims
    paper = [c for c in cl if c.kind == PAPER]
    beyond = [c for c in cl if c.kind == BEYOND]
    lines = [
        "# CLAIMS — the paper's statements, tested",
        "",
        "Generated by `snakemake -c2` (rule `claims`, `sloshrom.studies.claims`); do not edit. Every verdict is "
        "computed from the workflow's results (`results/regimes/`); every quote is checked against the paper's text "
        "by `tests/studies/test_claim_quotes.py`. Links are relative to `docs/`, where this file is published with "
        "its figures.",
        "",
        "## The verdict",
        "",
        *verdict_summary(cl),
        "",
        *_criteria(),
        "",
        "## The paper's statements",
        "",
        "One row per statement, quoted verbatim (the paper's LaTeX as its text prints it), with its place and how "
        "it is read where the reading is a choice. A computation that serves several figures stands once.",
        "",
        *_table(paper, True),
        "",
        "## Beyond the paper",
        "",
        "Tests the replication adds: full-model counterparts of statements the paper makes for (11), the "
        "codimension-two points it does not locate, the accuracy of averaging itself.",
        "",
        *_table(beyond, False),
    ]
    # the convergence table is evidence for every map claim, not a claim of the paper: it follows the ledger
    lines += _convergence_section(R.convergence)
    lines += _curve_distance_section(R)
    lines += ["", "## Rows that did not hold, and why", ""]
    bad = [c for c in cl if c.verdict in (REFUTED, DEPENDS, FRAGILE)]
    if not bad:
        lines.append("None.")
    for c in bad:
        told = f"{c.verdict}" + (f" ({c.cause})" if c.cause else "")
        lines.append(f"- **{c.id}** ({c.where}) — {quoted(c)}: {told}. {c.why or c.evidence}")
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
