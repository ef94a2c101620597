"""Claims M1–M3, S1–S3, P1–P3, F8a–c: the paper's statements about the (λ, A) plane, on the regime maps.

The rows on the Hopf scenario (M3, P2, P3, F8c) also state the criticality of the Hopf points of (11) and the NS
points of (8) they rest on (:mod:`.structure`).

Each grid point of a map (``points.csv``) holds the prediction of the averaged system (11) (its fixed
points and their stability: ``n_stable``, ``predicted``; A_crit,SMR (45): ``a_smr``, ``smr_possible``),
that of the full model's own periodic orbits (Floquet: ``floquet_predicted``), and what trajectories of
the full model (8) from several initial states reach (``n_periodic_found``, ``modulated_found``,
``smr_found``, ``found``). Maps are picked by their parameter set, never by name; the marked points of
Fig. 6b are found in the basin files by their (λ, A).
"""

from __future__ import annotations

import math

import numpy as np

from .registry import Claim, claim, fmt, nearest, number, share, verdict
from .structure import criticality_text, local_reason, structure_text
from .tolerances import MAP_AGREEMENT, NOT_CHECKABLE

__all__ = ["FIG6B_POINTS", "basin_attractors", "describe_basins"]


def basin_attractors(sh) -> dict:
    """Share of the plane of initial states per kind of attractor (all periodic responses as one kind)."""
    kinds = {}
    for a, s in zip(sh["attractor"], sh["share"]):
        kind = "periodic" if a.startswith("periodic") else a
        kinds[kind] = kinds.get(kind, 0.0) + s
    return kinds


def describe_basins(sh) -> str:
    return "; ".join(f"{a}: {s:.1%}" for a, s in zip(sh["attractor"], sh["share"]))


# ----------------------------------------------------------------------------- fixed points <-> periodic responses
@claim("M1", family=True)
def periodic_solutions_are_fixed_points(R):
    """Section 3.1: the periodic solutions of (8) correspond to the stable fixed points of (11) — on each
    map, the number of distinct periodic responses found equals the number of stable fixed points of (11)
    at ≥ MAP_AGREEMENT of the points."""
    out = []
    for m in R.hardening_maps():
        pts = m.points
        k, n, sh = share(pts["n_periodic_found"] == pts["n_stable"], np.ones(len(pts)))
        out.append(
            Claim(
                f"M1-{m.name}",
                "section 3.1",
                "periodic solutions of (8) correspond to (stable) fixed points of (11)",
                f"{m.name} map: number of distinct periodic responses found (rest, random, fixed-point and orbit "
                "initial "
                "states) = number of stable fixed points of (11)",
                verdict(sh >= MAP_AGREEMENT),
                f"{k}/{n} points ({sh:.1%})",
                m.figure,
                paper="as many periodic responses of (8) as stable fixed points of (11), at every point",
                computed=f"{sh:.1%} of the points ({k}/{n})",
                tolerance=f"≥ {MAP_AGREEMENT:.0%} of the points",
                why=""
                if sh >= MAP_AGREEMENT
                else "see the Hopf-boundary rows: where (11) has no stable fixed point "
                "the full model may still have a stable periodic response, and conversely",
            )
        )
    return out


@claim("M2", figures=("fig04", "fig06"))
def amplitude_jump_inside_the_sn_contour(R):
    """Section 3.1.1, Figs. 4, 6: inside the SN contour (16) (14) has three roots, two of them stable
    periodic solutions (the amplitude jump), outside one — on the Fig. 6/8 map, two periodic responses are
    found at ≥ MAP_AGREEMENT of the points where (11) has two stable fixed points, and at ≤ 1 − MAP_AGREEMENT
    of the others."""
    m = R.fig8_map
    pts = m.points
    k, n, sh = share(pts["n_periodic_found"] >= 2, pts["n_stable"] == 2)
    k2, n2, sh2 = share(pts["n_periodic_found"] >= 2, pts["n_stable"] < 2)
    return Claim(
        "M2",
        "section 3.1.1, Figs. 4, 6",
        "inside the SN contour (16) there are three periodic solutions (two stable: amplitude jump), outside one",
        f"{m.name} map: among points where (11) has two stable fixed "
        "points, share with two periodic responses found; and outside, share with two found",
        verdict(sh >= MAP_AGREEMENT and sh2 <= 1 - MAP_AGREEMENT),
        f"inside: {k}/{n} ({sh:.1%}); outside: {k2}/{n2} ({sh2:.1%}) — full-model folds on the figure",
        m.figure,
        paper="two periodic responses inside the SN contour (16), one outside",
        computed=f"two found at {sh:.1%} of the points inside, {sh2:.1%} outside",
        tolerance=f"≥ {MAP_AGREEMENT:.0%} inside, ≤ {1 - MAP_AGREEMENT:.0%} outside",
    )


@claim("M3", family=True)
def hopf_gives_quasi_periodic_response(R):
    """Section 3.2.1, Figs. 6, 8: past a Hopf point (24) the periodic solution loses stability and a (weakly)
    quasi-periodic response forms — on each map, a modulated response (weak-qp, smr or irregular) is found
    at ≥ MAP_AGREEMENT of the points where (11) has an unstable focus or no stable fixed point."""
    out = []
    for m in R.hardening_maps():
        pts = m.points
        pred_mod = pts["predicted"].str.contains("M")
        k, n, sh = share(pts["found"].str.contains("M"), pred_mod)
        kq, _, _ = share(pts["modulated_found"].str.contains("weak-qp"), pred_mod)
        kf, nf, shf = share(pts["floquet_predicted"].str.contains("M"), pred_mod)
        ok = sh >= MAP_AGREEMENT
        crit = structure_text(R, m.spec)
        why = ""
        if not ok:
            # the full model's own Floquet analysis tells a displaced Hopf curve from a subcritical bifurcation
            why = (
                f"on the {m.name} map, of the {n} points where (11) predicts a modulated response, the full "
                f"model's own periodic orbit is oscillatory-unstable at {kf} ({shf:.0%}; the rest: the Hopf curve "
                "of (11) is displaced, see the full-model Neimark–Sacker points on the figure), yet a modulated "
                f"response is reached at only {k}: where the orbit is unstable, trajectories jump to the other "
                "periodic branch — the bifurcation is subcritical (no stable torus nearby): "
                + (
                    f"the Hopf curve of (11) and the NS curve of (8) are supercritical off the saddle branch only on "
                    f"{crit} (rows B1, B1f), and elsewhere subcritical (l₁ > 0, d > 0) or on the saddle branch"
                    if crit
                    else "no criticality was computed at this set"
                )
            )
        out.append(
            Claim(
                f"M3-{m.name}",
                "section 3.2.1, Figs. 6, 8",
                "past a Hopf point the periodic solution loses stability and a (weakly) quasi-periodic response forms",
                f"{m.name} map: among points where (11) has an unstable focus or no stable fixed point, share where a "
                "modulated response (weak-qp, smr or irregular) is found",
                verdict(ok),
                f"{k}/{n} points ({sh:.1%}); weak-qp at {kq}; full-model orbits oscillatory-unstable at {kf}/{nf}"
                + (f"; supercritical off the saddle branch: {crit}" if crit else ""),
                m.figure,
                why=why,
                paper="a modulated response wherever (11) has an unstable focus or no stable fixed point",
                computed=f"{sh:.1%} of these points ({k}/{n})",
                tolerance=f"≥ {MAP_AGREEMENT:.0%} of the points",
                figures=("fig06", "fig08")
                if m.has_set(R.prm["fig08"])
                else ("fig13",)
                if m.has_set(R.prm["fig13"])
                else (),
            )
        )
    return out


# ----------------------------------------------------------------------------- SMR conditions
@claim("S1", figures=("fig13", "fig15c"))
def smr_needs_a_above_a_crit(R):
    """Section 3.2.2, eq. (45): SMR can be observed only for A > A_crit,SMR(λ, k) — on the SMR map, every
    point where SMR is found lies above the curve (45); the evidence also says how far from sufficient
    the condition is (the smallest A with SMR on the λ column of the quoted threshold)."""
    m = R.smr_map
    pts = m.points
    k, n, _ = share(pts["smr_possible"], pts["smr_found"])
    ks, ns_, shs = share(pts["smr_found"], pts["smr_possible"])
    col = pts[pts["lam"] == nearest(pts["lam"], R.thresholds["a_smr"]["lam"])]
    a_first = col[col["smr_found"]]["A"].min() if col["smr_found"].any() else math.nan
    return Claim(
        "S1",
        "section 3.2.2, eq. (45)",
        "in order to observe SMR, A > A_crit,SMR(λ, k) must hold",
        f"{m.name} map: share of the points where SMR is found that lie above A_crit,SMR(λ) (45)",
        verdict(k == n) if n > 0 else NOT_CHECKABLE,
        f"{k}/{n} SMR points above the curve; A > A_crit,SMR is not sufficient: SMR found at {ks}/{ns_} points above "
        f"it ({shs:.0%}); at λ = {col['lam'].iloc[0]:.3f} the smallest A with SMR is {fmt(a_first)} vs A_crit,SMR = "
        f"{col['a_smr'].iloc[0]:.3f}",
        m.figure,
        paper="SMR only where A > A_crit,SMR(λ, k) (45)",
        computed=f"{k}/{n} SMR points above (45)",
        tolerance="all of them",
    )


@claim("S2", figures=("fig09",))
def smr_only_below_lambda_sim(R):
    """Section 3.2.2, eq. (32): the SIM (31) folds, hence relaxation (SMR), exist only for λ < 1/√3 — on the
    SMR map, no SMR at λ ≥ 1/√3."""
    m = R.smr_map
    pts = m.points
    k, n, _ = share(pts["smr_found"], pts["lam"] >= 1 / math.sqrt(3))
    return Claim(
        "S2",
        "section 3.2.2, eq. (32)",
        "the SIM folds (relaxation, SMR) exist only for λ < 1/√3",
        f"{m.name} map: SMR found at λ ≥ 1/√3?",
        (verdict(k == 0) if n else NOT_CHECKABLE),
        f"SMR at {k}/{n} points with λ ≥ 1/√3",
        m.figure,
        paper=f"no SMR at λ ≥ 1/√3 = {1 / math.sqrt(3):.4f}",
        computed=f"SMR at {k}/{n} points with λ ≥ 1/√3",
        tolerance="none",
    )


@claim("S3", figures=("fig09",))
def smr_only_for_hardening(R):
    """Section 3.2.2 after (32): relaxation motion (SMR) exists only for a hardening nonlinearity k > 0 — on
    the map of the SMR set with k reversed, no SMR anywhere."""
    m = R.softening_map
    soft = m.points
    k = int(soft["smr_found"].sum())
    return Claim(
        "S3",
        "section 3.2.2 after (32)",
        "relaxation motion (SMR) exists only for hardening nonlinearity k > 0",
        f"{m.name} map (the SMR set with k = {number(m.spec['k'])}): any SMR found?",
        verdict(k == 0),
        f"SMR at {k}/{len(soft)} points; modulated responses of any kind at "
        f"{int(soft['found'].str.contains('M').sum())}; "
        f"points where every trajectory escaped (unbounded: the softening potential has a barrier) "
        f"{int((soft['found'] == 'E').sum())}, where some did {int((soft['n_escaped'] > 0).sum())}",
        m.figure,
        paper=f"no SMR at k = {number(m.spec['k'])} < 0",
        computed=f"SMR at {k}/{len(soft)} points",
        tolerance="none",
    )


# ----------------------------------------------------------------------------- the marked points of Fig. 6b
#: the paper's marked points of Fig. 6b (caption and section 3.2.1): number, A, what the paper says there, the
#: kinds of response that statement needs, and whether they must be the only ones (λ is not stated: config
#: fig06.lam_points)
FIG6B_POINTS = (
    (1, 0.1, "existence of periodic solutions", frozenset({"periodic"}), True),
    (2, 1.0, "coexistence of both weakly and strongly quasiperiodic regimes", frozenset({"weak-qp", "smr"}), False),
    (3, 1.4, "coexistence of both periodic and strongly quasiperiodic regimes", frozenset({"periodic", "smr"}), False),
)


def _fig6b_point(R, number_: int, A: float, text: str, want: frozenset, only: bool) -> Claim:
    """Fig. 6b, point ``number_`` at A: the basins of attraction computed at (λ, A) (the Fig. 6b set, λ of
    config fig06.lam_points) must show the responses ``want`` (``only``: and no other kind); the map row
    at that A shows along which λ the combination is found at all."""
    cid, f6, reg = f"P{number_}", R.prm["fig06"], R.prm["regimes"]
    statement = f"point {number_} (A = {A}): {text}"
    point = {
        "eps": f6["eps"],
        "k": f6["k"],
        "sigma": f6["sigma"],
        "beta": f6["beta_points"],
        "lam": f6["lam_points"],
        "A": A,
    }
    sh = R.basins_at(point)
    if sh is None:
        # the config moved or dropped this point: the paper's statement is about A = A only
        return Claim(
            cid,
            "Fig. 6b",
            statement,
            "basins of attraction at the point",
            NOT_CHECKABLE,
            f"no basins computed at λ = {f6['lam_points']}, A = {A} (config fig06.A_points, lam_points)",
            "paper_figures/basins.png",
        )
    m = R.fig6b_map
    lam, A_b = sh["lam"].iloc[0], sh["A"].iloc[0]
    found = set(basin_attractors(sh))
    ok = want <= found and (not only or found == want)
    pts = m.points
    row = pts[pts["A"] == nearest(pts["A"], A_b)]
    modulated = want - {"periodic"}
    lam_ok = sorted(
        row[
            row["modulated_found"].apply(lambda s: all(w in s.split("+") for w in modulated))
            & ((row["n_periodic_found"] > 0) | ("periodic" not in want))
        ]["lam"].round(3)
    )
    return Claim(
        cid,
        "Fig. 6b",
        statement,
        f"basins of attraction at A = {A_b}, λ = {lam} (λ not stated in the paper: config fig06.lam_points, "
        f"CHOICE) on a {reg['basins']['n']}² plane of ({', '.join(reg['basins']['axes'])}); and the {m.name} map row "
        f"A = {row['A'].iloc[0]:.3f}, all λ",
        verdict(ok),
        f"attractors: {describe_basins(sh)}; map row: λ with {'+'.join(sorted(want))} found: "
        f"{lam_ok[:8] if lam_ok else 'none'}" + (f"; {criticality_text(R, point, lam)}" if modulated else ""),
        "paper_figures/basins.png",
        paper=" and ".join(sorted(want)) + (" only" if only else ""),
        computed=f"attractors: {describe_basins(sh)}",
        tolerance="each of these kinds is reached from the plane of initial states"
        + (", and no other" if only else ""),
        why=""
        if ok
        else (
            f"no modulated response reaches the plane of initial states at this point, and along the "
            f"whole map row A = {row['A'].iloc[0]:.3f} {'none' if not lam_ok else 'only few'} of the "
            "λ values shows the claimed combination; the zones of Fig. 6b are read from the SN/Hopf "
            f"curves of (11), but {local_reason(R, point, lam)}: no small stable modulation is born "
            "there (rows M3, B1)"
        ),
    )


def _register_fig6b_point(n: int, A: float, text: str, want: frozenset, only: bool) -> None:
    def fig6b_point(R):
        return _fig6b_point(R, n, A, text, want, only)

    fig6b_point.__name__ = fig6b_point.__qualname__ = f"fig6b_point{n}"
    fig6b_point.__doc__ = f"Fig. 6b, point {n} (A = {A}): {text} (:func:`_fig6b_point`)."
    claim(f"P{n}", figures=("fig06",))(fig6b_point)


for _point in FIG6B_POINTS:
    _register_fig6b_point(*_point)


# ----------------------------------------------------------------------------- the panels of Fig. 8
def _fig8_panel(R, letter: str, lam: float, loci) -> Claim:
    """Fig. 8, one panel: what the paper says at damping λ follows from where λ lies with respect to the
    thresholds (17), (25) (from thresholds.json), not from the panel's position — λ > λ_cr,SN: one periodic
    solution for every A, no SN, no Hopf point; λ_cr,H < λ < λ_cr,SN: saddle-nodes, no Hopf point, two stable
    periodic solutions between them; λ < λ_cr,H: Hopf points, the lower branch unstable between them.
    Checked on the loci of (11) and the full model's branch at λ (fig8_branches.csv) and on the nearest
    column of the Fig. 6/8 map."""
    th, m = R.thresholds, R.fig8_map
    pts = m.points
    col = pts[pts["lam"] == nearest(pts["lam"], lam)]
    lam_c = col["lam"].iloc[0]
    sn, hopf, folds, ns = (
        [round(float(a), 3) for a in loci.get(c, [])] for c in ("SN", "Hopf", "fold_full", "ns_full")
    )
    full = f"full model (continuation) at λ = {lam}: folds {folds or 'none'}, NS {ns or 'none'}"
    k, n, sh = share(col["found"] == col["predicted"], np.ones(len(col)))
    if lam > th["lambda_sn"]["closed"]:
        stmt = f"λ = {lam} > λ_cr,SN: a single periodic solution for every A (no SN, no Hopf)"
        n1 = int((col["found"] == "1P").sum())
        ok = not sn and not hopf and n1 == len(col)
        ev = f"(11): SN {sn or 'none'}, Hopf {hopf or 'none'}; map column λ = {lam_c:.3f}: '1P' at {n1}/{len(col)}"
        got, tol = (
            f"(11): SN {sn or 'none'}, Hopf {hopf or 'none'}; one periodic response at {n1}/{len(col)}",
            "no SN or Hopf point; one periodic response at every point of the column",
        )
        why = "" if ok else f"the full model finds other than one periodic response at {len(col) - n1} points"
    elif lam > th["lambda_hopf"]["closed"]:
        stmt = f"λ_cr,H < λ = {lam} < λ_cr,SN: saddle-nodes, no Hopf point; two stable periodic solutions between them"
        ok = bool(sn) and not hopf and sh >= MAP_AGREEMENT
        ev = (
            f"(11): SN at A = {sn}, Hopf {hopf or 'none'}; map column "
            f"λ = {lam_c:.3f}: found = predicted at {k}/{n} ({sh:.0%})"
        )
        got, tol = (
            f"(11): SN at A = {sn}, Hopf {hopf or 'none'}; found = predicted at {sh:.0%}",
            f"SN points, no Hopf point; found = predicted at ≥ {MAP_AGREEMENT:.0%} of the column",
        )
        why = "" if ok else "the bistable interval of the full model differs from the SN interval of (11)"
    else:
        stmt = f"λ = {lam} < λ_cr,H: Hopf points on the lower branch, which is unstable between them"
        km, nm, shm = share(col["found"].str.contains("M"), col["predicted"].str.contains("M"))
        ok = bool(hopf) and shm >= MAP_AGREEMENT
        ev = (
            f"(11): Hopf at A = {hopf}; map column λ = {lam_c:.3f}: modulated response found "
            f"at {km}/{nm} points between them; {criticality_text(R, R.prm['fig08'], lam)}"
        )
        got, tol = (
            f"(11): Hopf at A = {hopf}; modulated response at {km}/{nm} points between them",
            f"Hopf points; a modulated response at ≥ {MAP_AGREEMENT:.0%} of the points between them",
        )
        why = (
            ""
            if ok
            else (
                "in the full model the lower branch loses stability later (its NS points differ from the "
                "Hopf points of (11)) and no stable modulated response exists where it is unstable: "
                f"trajectories leave for the upper periodic branch — {local_reason(R, R.prm['fig08'], lam)} "
                "(rows M3, F12, B1)"
            )
        )
    return Claim(
        f"F8{letter}",
        f"Fig. 8{letter}",
        stmt,
        "SN/Hopf loci of (11) at that λ, the full model's "
        "branch (continuation), and the full model on the nearest map column",
        verdict(ok),
        ev + "; " + full,
        m.figure,
        why=why,
        computed=got,
        tolerance=tol,
    )


@claim("F8", family=True, figures=("fig08",))
def fig8_panels(R):
    """Fig. 8a–c: the fixed-point branch of (11) at the three dampings of the figure (config fig08.lams, the
    panels in that order), each checked as :func:`_fig8_panel` says."""
    b = R.fig8_branches
    out = []
    for letter, lam in zip("abcdefghijklmnopqrstuvwxyz", R.prm["fig08"]["lams"]):
        rows = b[np.isclose(b["lam"], lam, rtol=1e-12, atol=0.0)]
        loci = {c: sorted(g["A"]) for c, g in rows.groupby("curve")}
        out.append(_fig8_panel(R, letter, lam, loci))
    return out
