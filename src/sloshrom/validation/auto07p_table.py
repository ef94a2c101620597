"""The table of sloshrom against AUTO-07p, and the workflow job that makes it (results/validation/).

One row per special point: ``system`` ("averaged" (11) or "full" (5)), ``parameter_set``, ``kind`` (fold,
hopf, torus; cusp, bautin, fold-hopf, bogdanov-takens), λ, A from each side, the relative difference, the
tolerance and the verdict. Points are paired by nearest value; a point found by one side only is a row with
the other side empty and the verdict "fail" (or "n/a" with the reason, for AUTO's spurious Bautin points
next to a fold–Hopf point, see :func:`codim2_rows`).

sloshrom's values:

* (11), one parameter: folds :func:`~sloshrom.averaged.saddle_node.sn_points`, Hopf points
  :func:`~sloshrom.averaged.hopf.hopf_points_closed` ((24), corrected Appendix C);
* (11), codimension two: :func:`sloshrom.averaged.continuation.codim2_points`;
* (5): folds and Neimark–Sacker points of the 2π-periodic orbits on their defining systems
  (:func:`~sloshrom.full.bifurcation_curves.fold_points`,
  :func:`~sloshrom.full.bifurcation_curves.neimark_sacker_points`);
  the values interpolated between continuation steps, which miss 1e-4, are reported in ``note``.
"""

from __future__ import annotations

import math

import pandas as pd

from ..model.params import Params

__all__ = [
    "TOLERANCES",
    "COLUMNS",
    "rel_diff",
    "verdict",
    "pair_nearest",
    "point_rows",
    "codim2_rows",
    "table",
    "failures",
    "summary_markdown",
    "auto07p_job",
]

#: relative tolerance of each (system, kind)
TOLERANCES = {
    ("averaged", "fold"): 1e-6,
    ("averaged", "hopf"): 1e-6,
    ("averaged", "cusp"): 1e-5,
    ("averaged", "bautin"): 1e-5,
    ("averaged", "fold-hopf"): 1e-5,
    ("averaged", "bogdanov-takens"): 1e-5,
    ("full", "fold"): 1e-4,
    ("full", "torus"): 1e-4,
}

COLUMNS = [
    "system",
    "parameter_set",
    "kind",
    "lam",
    "A_sloshrom",
    "A_auto",
    "lam_sloshrom",
    "lam_auto",
    "rel_diff",
    "tolerance",
    "verdict",
    "sloshrom_method",
    "note",
]


def rel_diff(a: float, b: float) -> float:
    """|a − b| / max(|a|, |b|) (0 if both are 0; NaN if either is missing)."""
    if a is None or b is None or not (math.isfinite(a) and math.isfinite(b)):
        return math.nan
    s = max(abs(a), abs(b))
    return 0.0 if s == 0.0 else abs(a - b) / s


def verdict(rel: float, tol: float) -> str:
    """ "pass" if rel ≤ tol, else "fail" (a missing point, rel = NaN, fails)."""
    return "pass" if math.isfinite(rel) and rel <= tol else "fail"


def pair_nearest(ours, theirs, distance=lambda a, b: abs(a - b)) -> list[tuple]:
    """Pairs (i, j) of indices of ``ours`` and ``theirs``, closest first, each index used once; the unpaired
    of either side as (i, None) / (None, j). Sorted by the paired or single value of ``ours``/``theirs``."""
    ours, theirs = list(ours), list(theirs)
    cand = sorted((distance(a, b), i, j) for i, a in enumerate(ours) for j, b in enumerate(theirs))
    used_i, used_j, pairs = set(), set(), []
    for _, i, j in cand:
        if i not in used_i and j not in used_j:
            pairs.append((i, j))
            used_i.add(i)
            used_j.add(j)
    pairs += [(i, None) for i in range(len(ours)) if i not in used_i]
    pairs += [(None, j) for j in range(len(theirs)) if j not in used_j]
    return pairs


def point_rows(
    system: str, parameter_set: str, kind: str, lam: float, ours, theirs, method: str, notes=None
) -> list[dict]:
    """Rows of one kind of point at one λ: sloshrom's A values ``ours`` against AUTO's ``theirs``; ``notes``
    (optional, per value of ``ours``) go to the note column."""
    tol = TOLERANCES[(system, kind)]
    rows = []
    for i, j in pair_nearest(ours, theirs):
        a = float(ours[i]) if i is not None else math.nan
        b = float(theirs[j]) if j is not None else math.nan
        r = rel_diff(a, b)
        note = notes[i] if notes is not None and i is not None else ""
        if i is None:
            note = "found by AUTO only"
        elif j is None:
            note = (note + "; " if note else "") + "found by sloshrom only"
        rows.append(
            dict(
                system=system,
                parameter_set=parameter_set,
                kind=kind,
                lam=float(lam),
                A_sloshrom=a,
                A_auto=b,
                lam_sloshrom=float(lam),
                lam_auto=float(lam),
                rel_diff=r,
                tolerance=tol,
                verdict=verdict(r, tol),
                sloshrom_method=method,
                note=note,
            )
        )
    return sorted(rows, key=lambda d: d["A_auto"] if math.isfinite(d["A_auto"]) else d["A_sloshrom"])


def codim2_rows(parameter_set: str, ours, theirs, method: str, explain=None) -> list[dict]:
    """Rows of the codimension-two points: ``ours`` and ``theirs`` are lists of (kind, λ, A); pairs of one kind
    by nearest (λ, A); the relative difference is the larger of those of λ and A. ``explain(kind, λ, A)``
    may return a reason why an AUTO-only point is not a real one (verdict "n/a"), or None."""
    rows = []
    for kind in sorted({k for k, _, _ in ours} | {k for k, _, _ in theirs}):
        mine = [(l, a) for k, l, a in ours if k == kind]
        auto = [(l, a) for k, l, a in theirs if k == kind]
        tol = TOLERANCES[("averaged", kind)]
        dist = lambda x, y: math.hypot(x[0] - y[0], x[1] - y[1])  # noqa: E731
        for i, j in pair_nearest(mine, auto, dist):
            lo, ao = mine[i] if i is not None else (math.nan, math.nan)
            la, aa = auto[j] if j is not None else (math.nan, math.nan)
            r = max(rel_diff(lo, la), rel_diff(ao, aa)) if i is not None and j is not None else math.nan
            v, note = verdict(r, tol), ""
            if i is None:
                note = "found by AUTO only"
                why = explain(kind, la, aa) if explain else None
                if why:
                    v, note = "n/a", f"{note}: {why}"
            elif j is None:
                note = "found by sloshrom only"
            rows.append(
                dict(
                    system="averaged",
                    parameter_set=parameter_set,
                    kind=kind,
                    lam=la if math.isfinite(la) else lo,
                    A_sloshrom=ao,
                    A_auto=aa,
                    lam_sloshrom=lo,
                    lam_auto=la,
                    rel_diff=r,
                    tolerance=tol,
                    verdict=v,
                    sloshrom_method=method,
                    note=note,
                )
            )
    return rows


def table(rows) -> pd.DataFrame:
    """The comparison table (columns :data:`COLUMNS`)."""
    return pd.DataFrame(list(rows), columns=COLUMNS)


def failures(df: pd.DataFrame) -> pd.DataFrame:
    """The rows whose verdict is "fail"."""
    return df[df["verdict"] == "fail"]


def _fmt(x, digits=10):
    return "" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}g}"


def summary_markdown(df: pd.DataFrame, meta: dict) -> str:
    """results/validation/AUTO07P.md: the verdict counts, the table, and the notes of ``meta``. Nothing of
    the run that made it (no run time: the job's log has it), so that equal results give equal bytes:
    docs/AUTO07P.md is this file, checked by sha256 (:mod:`sloshrom.provenance.publish`)."""
    n = df["verdict"].value_counts().to_dict()
    lines = [
        "# sloshrom against AUTO-07p",
        "",
        f"AUTO-07p {meta.get('bifpy', '')} through bifpy; {len(df)} points: "
        f"{n.get('pass', 0)} pass, {n.get('fail', 0)} fail, {n.get('n/a', 0)} n/a. "
        "Tolerances (relative): folds and Hopf points of (11) 1e-6, codimension-two points 1e-5, folds and "
        "torus (Neimark-Sacker) points of the full model (5) 1e-4.",
        "",
    ]
    lines += [f"- {m}" for m in meta.get("notes", [])]
    lines += [
        "",
        "| system | set | kind | λ | A sloshrom | A AUTO | rel. diff | tol | verdict | note |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in df.itertuples():
        lam = (
            _fmt(r.lam, 8)
            if r.kind in ("fold", "hopf", "torus")
            else f"{_fmt(r.lam_sloshrom, 10)} / {_fmt(r.lam_auto, 10)}"
        )
        lines.append(
            f"| {r.system} | {r.parameter_set} | {r.kind} | {lam} | {_fmt(r.A_sloshrom)} | "
            f"{_fmt(r.A_auto)} | {_fmt(r.rel_diff, 2)} | {r.tolerance:g} | {r.verdict} | {r.note} |"
        )
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------------
# the job (workflow/rules/validation.smk)
# --------------------------------------------------------------------------------------------------


def _sloshrom_codim2(p: Params, lam_min: float, lam_max: float, A_max: float):
    """sloshrom's codimension-two points (kind, λ, A) of (11) and the method used."""
    from ..averaged.continuation import codim2_points

    pts = codim2_points(p, lam_min=lam_min, lam_max=lam_max, A_max=A_max)
    keep = ("cusp", "bautin", "fold-hopf", "bogdanov-takens")
    return (
        [(q.kind, float(q.lam), float(q.A)) for q in pts if q.kind in keep],
        "sloshrom.averaged.continuation.codim2_points",
    )


def _bautin_explainer(p: Params, auto_points):
    """Why an AUTO-only Bautin point is not one: AUTO's GH test function changes sign across the pole of l₁
    at a fold-Hopf point, so a GH next to a ZH where sloshrom's l₁ is far from 0 is that sign change."""
    from ..averaged.criticality import hopf_criticality

    zh = [(a.lam, a.A) for a in auto_points if a.kind == "fold-hopf"]

    def explain(kind, lam, A):
        if kind != "bautin" or not any(abs(lam - l) < 0.02 and abs(A - a) < 0.02 for l, a in zh):
            return None
        hs = hopf_criticality(p.replace(lam=float(lam)))
        if not hs:
            return None
        h = min(hs, key=lambda h: abs(h.A - A))
        if abs(h.A - A) < 1e-3 and abs(h.l1) > 1.0:
            return (
                f"next to the fold-Hopf point, where l1 has a pole; sloshrom's l1 there is {h.l1:.3g}, not 0 "
                "(AUTO's GH test function changes sign across the pole)"
            )
        return None

    return explain


def auto07p_job(prm: dict, inputs: list[str]):
    """Job ``validation_auto07p``: run AUTO-07p (:mod:`.auto07p`) on (11) and (5) at the config's sets and
    dampings and compare with sloshrom. Returns [the table, the Markdown summary]. Stops with
    :class:`~sloshrom.validation.auto07p.AutoUnavailable` (install hint) where gfortran or bifpy is missing."""
    from . import auto07p
    from ..full.bifurcation_curves import fold_points, neimark_sacker_points
    from ..averaged.hopf import hopf_points_closed
    from ..averaged.saddle_node import sn_points

    auto07p.require_auto()
    cfg = prm["validation"]
    av, fu = cfg["averaged"], cfg["full"]
    rows, notes = [], []
    for name, s in cfg["parameter_sets"].items():
        p = Params.from_mapping(s, lam=float(av["lams"][0]), A=0.0)
        # (11), one parameter
        for lam in av["lams"]:
            q = p.replace(lam=float(lam))
            got = auto07p.averaged_one_parameter(q, [lam], av["A_max"])
            sn, hb = sn_points(q)[0], hopf_points_closed(q)
            sn, hb = sn[sn <= av["A_max"]], hb[hb <= av["A_max"]]
            rows += point_rows(
                "averaged", name, "fold", lam, sn, [a.A for a in got if a.kind == "fold"], "saddle_node.sn_points"
            )
            rows += point_rows(
                "averaged",
                name,
                "hopf",
                lam,
                hb,
                [a.A for a in got if a.kind == "hopf"],
                "hopf.hopf_points_closed (24)",
            )
        # (11), codimension two
        got = auto07p.averaged_two_parameter(
            p.replace(lam=float(av["codim2_lam_start"])),
            float(av["codim2_lam_start"]),
            av["A_max"],
            av["lam_min"],
            av["lam_max"],
        )
        mine, method = _sloshrom_codim2(p, av["lam_min"], av["lam_max"], av["A_max"])
        rows += codim2_rows(name, mine, [(a.kind, a.lam, a.A) for a in got], method, _bautin_explainer(p, got))
        # (5)
        for lam in fu["lams"]:
            q = p.replace(lam=float(lam))
            got = auto07p.full_one_parameter(q, [lam], fu["A_max"], ntst=fu["ntst"])
            # sloshrom's points on their defining systems (full.bifurcation_curves), and the values interpolated
            # between continuation steps that they replace (A_guess), for the note column
            found = {
                "fold": [s for s in fold_points(q, fu["A_max"]) if s.converged],
                "torus": [
                    s
                    for s in neimark_sacker_points(q, fu["A_max"], criticality=False)
                    if s.converged and s.complex_pair
                ],
            }
            for kind, pts in found.items():
                nts = [f"interpolated between continuation steps: {s.A_guess:.6f}" for s in pts]
                rows += point_rows(
                    "full",
                    name,
                    kind,
                    lam,
                    [s.A for s in pts],
                    [a.A for a in got if a.kind == kind],
                    "full.bifurcation_curves (defining systems)",
                    nts,
                )
    df = table(rows)
    try:
        from importlib.metadata import version

        bv = f"(bifpy {version('bifpy')})"
    except Exception:  # pragma: no cover
        bv = ""
    notes.append(
        "sloshrom's full-model values solve the fold / Neimark-Sacker defining systems by Newton "
        "(sloshrom.full.bifurcation_curves: bordered det(M - I), bialternate product); the values "
        "interpolated between continuation steps that they replace are in the note column."
    )
    md = summary_markdown(df, {"bifpy": bv, "notes": notes})
    return [df, md]
