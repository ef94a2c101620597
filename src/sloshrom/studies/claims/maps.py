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
from .tolerances import BEYOND, NOT_CHECKABLE, averaging_rtol, map_agreement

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
@claim(
    "M1",
    family=True,
    quote="Periodic solutions of system (8) correspond to fixed points of system (11)",
    place="section 3.1, after (11)",
    reading="as many distinct periodic responses of (8) as stable fixed points of (11), point by point, on the "
    "regime maps of both parameter sets of the paper",
)
def periodic_solutions_are_fixed_points(R):
    """Section 3.1: the periodic solutions of (8) correspond to the stable fixed points of (11) — on each
    map, the number of distinct periodic responses found equals the number of stable fixed points of (11)
    at ≥ :func:`~.tolerances.map_agreement` of the points."""
    out = []
    agree = map_agreement()
    for m in R.hardening_maps():
        pts = m.points
        k, n, sh = share(pts["n_periodic_found"] == pts["n_stable"], np.ones(len(pts)))
        out.append(
            Claim(
                f"M1-{m.name}",
                "section 3.1",
                "periodic solutions of (8) correspond to (stable) fixed points of (11)",
                "number of distinct periodic responses found (rest, random, fixed-point and orbit initial states) = "
                "number of stable fixed points of (11), on the map",
                verdict(sh >= agree),
                f"{k}/{n} points ({sh:.1%})",
                m.figure,
                paper="as many periodic responses of (8) as stable fixed points of (11), at every point",
                computed=f"{sh:.1%} of the points ({k}/{n})",
                tolerance=f"≥ {agree:.0%} of the points",
                why=""
                if sh >= agree
                else "where (11) has no stable fixed point the full model may still have a stable periodic "
                "response, and conversely (row M3)",
                cause="" if sh >= agree else "averaging",
            )
        )
    return out


@claim(
    "M2",
    figures=("fig04", "fig06"),
    quote="The single solution zone and three solutions zones correspond to the cases of negative and positive "
    "values of the discriminant, respectively",
    place="section 3.1.1, after (16); Fig. 4",
    reading="three fixed points of (11) (inside the SN contour (16)) are two stable periodic responses and a "
    "saddle (the amplitude jump of Fig. 11): the full model shows two periodic responses inside the contour and "
    "one outside, on the Fig. 6/8 map",
)
def amplitude_jump_inside_the_sn_contour(R):
    """Section 3.1.1, Figs. 4, 6: inside the SN contour (16) (14) has three roots, two of them stable
    periodic solutions (the amplitude jump), outside one — on the Fig. 6/8 map, two periodic responses are
    found at ≥ map_agreement() of the points where (11) has two stable fixed points, and at ≤ 1 − map_agreement()
    of the others."""
    m = R.fig8_map
    pts = m.points
    agree = map_agreement()
    k, n, sh = share(pts["n_periodic_found"] >= 2, pts["n_stable"] == 2)
    k2, n2, sh2 = share(pts["n_periodic_found"] >= 2, pts["n_stable"] < 2)
    return Claim(
        "M2",
        "section 3.1.1, Figs. 4, 6",
        "inside the SN contour (16) there are three periodic solutions (two stable: amplitude jump), outside one",
        f"{m.name} map: among points where (11) has two stable fixed "
        "points, share with two periodic responses found; and outside, share with two found",
        verdict(sh >= agree and sh2 <= 1 - agree),
        f"inside: {k}/{n} ({sh:.1%}); outside: {k2}/{n2} ({sh2:.1%}) — full-model folds on the figure",
        m.figure,
        paper="two periodic responses inside the SN contour (16), one outside",
        computed=f"two found at {sh:.1%} of the points inside, {sh2:.1%} outside",
        tolerance=f"≥ {agree:.0%} inside, ≤ {1 - agree:.0%} outside",
        why="" if sh >= agree and sh2 <= 1 - agree else "the bistable region of (8) is not the SN contour of (11)",
        cause="" if sh >= agree and sh2 <= 1 - agree else "averaging",
    )


@claim(
    "M3",
    family=True,
    figures=("atlas",),
    quote="the first one is weak quasiperiodic response, which corresponds to loss of stability of the periodic "
    "regime and formation of the limit cycle through Hopf bifurcation",
    place="section 3.2 (the mechanism of Figs. 6, 8, 12)",
    reading="a definition that asserts the mechanism the paper relies on: where (11) predicts that the periodic "
    "response has lost stability through its Hopf bifurcation (an unstable focus or no stable fixed point), a "
    "modulated response forms; checked on the full model's regime maps at both parameter sets of the paper, "
    "with the criticality of the Hopf curve of (11) and of the Neimark–Sacker curve of (8) (l₁, d) as the cause",
)
def hopf_gives_quasi_periodic_response(R):
    """Section 3.2.1, Figs. 6, 8: past a Hopf point (24) the periodic solution loses stability and a (weakly)
    quasi-periodic response forms — on each map, a modulated response (weak-qp, smr or irregular) is found
    at ≥ map_agreement() of the points where (11) has an unstable focus or no stable fixed point."""
    out = []
    agree = map_agreement()
    for m in R.hardening_maps():
        pts = m.points
        pred_mod = pts["predicted"].str.contains("M")
        k, n, sh = share(pts["found"].str.contains("M"), pred_mod)
        kq, _, _ = share(pts["modulated_found"].str.contains("weak-qp"), pred_mod)
        kf, nf, shf = share(pts["floquet_predicted"].str.contains("M"), pred_mod)
        ok = sh >= agree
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
                    f"{crit}, and elsewhere subcritical (l₁ > 0, d > 0) or on the saddle branch"
                    if crit
                    else "no criticality was computed at this set"
                )
            )
        out.append(
            Claim(
                f"M3-{m.name}",
                "section 3.2",
                "past a Hopf point of (11) the periodic solution loses stability and a (weakly) quasi-periodic "
                "response forms",
                "on the map, among points where (11) has an unstable focus or no stable fixed point, the share where "
                "a modulated response (weak-qp, smr or irregular) is found",
                verdict(ok),
                f"{k}/{n} points ({sh:.1%}); weak-qp at {kq}; full-model orbits oscillatory-unstable at {kf}/{nf}"
                + (f"; supercritical off the saddle branch: {crit}" if crit else ""),
                m.figure,
                why=why,
                paper="a modulated response wherever (11) has an unstable focus or no stable fixed point",
                computed=f"{sh:.1%} of these points ({k}/{n})",
                tolerance=f"≥ {agree:.0%} of the points",
                cause="" if ok else "subcritical",
                figures=("fig06", "fig08")
                if m.has_set(R.prm["fig08"])
                else ("fig13",)
                if m.has_set(R.prm["fig13"])
                else (),
            )
        )
    return out


# ----------------------------------------------------------------------------- SMR conditions
@claim(
    "S1",
    figures=("fig13", "fig15c"),
    quote="in order to observe SMR regime, the following condition should hold",
    place="section 3.2.2, after (45)",
    reading="A > A_crit,SMR(λ, k) (45) is necessary: every point of the SMR map where the full model shows SMR "
    "lies above (45) (whether it is where SMR begins: row S4)",
)
def smr_needs_a_above_a_crit(R):
    """Section 3.2.2, eq. (45): SMR can be observed only for A > A_crit,SMR(λ, k) — on the SMR map, every
    point where SMR is found lies above the curve (45)."""
    m = R.smr_map
    pts = m.points
    k, n, _ = share(pts["smr_possible"], pts["smr_found"])
    ks, ns_, shs = share(pts["smr_found"], pts["smr_possible"])
    return Claim(
        "S1",
        "section 3.2.2, eq. (45)",
        "in order to observe SMR, A > A_crit,SMR(λ, k) must hold",
        f"{m.name} map: share of the points where SMR is found that lie above A_crit,SMR(λ) (45)",
        verdict(k == n) if n > 0 else NOT_CHECKABLE,
        f"{k}/{n} SMR points above the curve; SMR found at {ks}/{ns_} of the points above it ({shs:.0%})",
        m.figure,
        paper="SMR only where A > A_crit,SMR(λ, k) (45)",
        computed=f"{k}/{n} SMR points above (45)",
        tolerance="all of them",
        why="" if k == n else "the full model shows SMR below A_crit,SMR (45)",
        cause="" if k == n else "averaging",
    )


def smr_onset(R) -> tuple[list[tuple[float, float, float]], float]:
    """For each λ column of the SMR map with SMR: (λ, the smallest A with SMR, A_crit,SMR (45) there); and the
    map's step in A (its resolution of an onset)."""
    pts = R.smr_map.points
    As = np.unique(pts["A"])
    step = float(np.min(np.diff(As))) if len(As) > 1 else math.nan
    out = []
    for lam, col in pts.groupby("lam"):
        hit = col[col["smr_found"]]
        if len(hit) and np.isfinite(col["a_smr"]).any():
            out.append((float(lam), float(hit["A"].min()), float(col["a_smr"].dropna().iloc[0])))
    return out, step


@claim(
    "S4",
    figures=("fig13", "fig15c"),
    quote="the minimal excitation amplitude for existence of SMR regime corresponds to",
    place="section 3.2.2, before (45)",
    reading="A_crit,SMR (45) is where SMR begins: on every λ column of the SMR map with SMR, the smallest A at "
    "which the full model shows SMR lies within the map's A-step plus the accuracy of first-order averaging "
    "(relative ε) of (45)",
)
def smr_onset_at_a_crit(R):
    """Section 3.2.2, (44)–(45): A_crit,SMR is the least forcing at which SMR exists — on the SMR map, the onset
    of SMR on each λ column (its smallest A with SMR) against (45), within the A-step of the map plus the
    relative accuracy ε of first-order averaging, at ≥ map_agreement() of the columns."""
    m = R.smr_map
    onset, step = smr_onset(R)
    eps = m.spec["eps"]
    within = [a1 - a0 <= step + averaging_rtol(eps) * a0 for _, a1, a0 in onset]
    k, n, sh = share(within, np.ones(len(within)))
    excess = np.array([(a1 - a0) / a0 for _, a1, a0 in onset]) if onset else np.array([math.nan])
    ok = n > 0 and sh >= map_agreement()
    at = min(onset, key=lambda r: abs(r[0] - R.thresholds["a_smr"]["lam"])) if onset else None
    at_text = f"; at λ = {at[0]:.3f}: SMR from A = {at[1]:.3f}, (45) {at[2]:.3f}" if at else ""
    return Claim(
        "S4",
        "section 3.2.2, eq. (45)",
        "A_crit,SMR (45) is the least A at which SMR exists",
        f"{m.name} map: on each λ column with SMR, its smallest A with SMR against A_crit,SMR (45)",
        verdict(ok) if n else NOT_CHECKABLE,
        f"onset within the tolerance on {k}/{n} columns; onset above (45) by a median {np.median(excess):.0%} "
        f"(range {np.min(excess):.0%} to {np.max(excess):.0%}){at_text}",
        m.figure,
        paper="SMR from A_crit,SMR (45) on",
        computed=f"onset within the tolerance on {k}/{n} columns ({sh:.0%}); median excess {np.median(excess):.0%}",
        tolerance=f"onset − (45) ≤ A-step {step:.3g} + ε·(45), ε = {eps:g} scaled, on ≥ {map_agreement():.0%} of "
        "the columns",
        why=""
        if ok
        else "(45) is where the slow flow (37) first has folded singularities, which a relaxation cycle needs; the "
        "full model reaches the cycle only at larger forcing, so (45) bounds the onset from below but does not "
        "locate it",
        cause="" if ok else "necessary",
    )


@claim(
    "S2",
    figures=("fig09",),
    quote=r"The boundary value between single and triplet solutions zones corresponds to $\lambda = 1/\sqrt{3}$",
    place="section 3.2.2, after (32)",
    reading="the SIM (31) folds, and so relaxation (SMR) can exist, only for λ < 1/√3: the full model shows no SMR "
    "at λ ≥ 1/√3. A weak test: the row says the largest λ with SMR, and the test cannot tell 1/√3 from any "
    "damping above it",
)
def smr_only_below_lambda_sim(R):
    """Section 3.2.2, eq. (32): the SIM (31) folds, hence relaxation (SMR), exist only for λ < 1/√3 — on the
    SMR map, no SMR at λ ≥ 1/√3; the evidence says the largest λ with SMR (what the test can resolve)."""
    m = R.smr_map
    pts = m.points
    k, n, _ = share(pts["smr_found"], pts["lam"] >= 1 / math.sqrt(3))
    lam_top = float(pts[pts["smr_found"]]["lam"].max()) if pts["smr_found"].any() else math.nan
    s = R.structure_at(m.spec)
    lh = f"; λ_H,cr (25) at this set {s['lambda_hopf_closed']:.3f}" if s else ""
    return Claim(
        "S2",
        "section 3.2.2, eq. (32)",
        "the SIM folds (relaxation, SMR) exist only for λ < 1/√3",
        f"{m.name} map: SMR found at λ ≥ 1/√3?",
        (verdict(k == 0) if n else NOT_CHECKABLE),
        f"SMR at {k}/{n} points with λ ≥ 1/√3; the largest λ with SMR is {fmt(lam_top)}{lh}: the map cannot tell "
        f"1/√3 from any damping in [{fmt(lam_top)}, 1/√3]",
        m.figure,
        paper=f"no SMR at λ ≥ 1/√3 = {1 / math.sqrt(3):.4f}",
        computed=f"SMR at {k}/{n} points with λ ≥ 1/√3; largest λ with SMR {fmt(lam_top)}",
        tolerance="none",
        why="" if k == 0 else "the full model shows SMR where the SIM (31) has no fold",
        cause="" if k == 0 else "averaging",
    )


@claim(
    "S3",
    figures=("fig09",),
    quote="Thus, relaxation motion exists only for hardening cubic nonlinearity, corresponds to positive value of "
    "parameter k",
    place="section 3.2.2, after (32)",
    reading="on the map of the SMR set with k reversed, no SMR among the responses that stay bounded (the "
    "softening full model escapes at most points: row K1; the test has power only where it does not)",
)
def smr_only_for_hardening(R):
    """Section 3.2.2 after (32): relaxation motion (SMR) exists only for a hardening nonlinearity k > 0 — on
    the map of the SMR set with k reversed, no SMR anywhere; the evidence says at how many points a
    trajectory stayed bounded (the test's power)."""
    m = R.softening_map
    soft = m.points
    k = int(soft["smr_found"].sum())
    bounded = int((soft["found"] != "E").sum())
    return Claim(
        "S3",
        "section 3.2.2 after (32)",
        "relaxation motion (SMR) exists only for hardening nonlinearity k > 0",
        f"{m.name} map (the SMR set with k = {number(m.spec['k'])}): any SMR found?",
        verdict(k == 0) if bounded else NOT_CHECKABLE,
        f"SMR at {k} of the {bounded} points (of {len(soft)}) where some trajectory stays bounded; modulated "
        f"responses of any kind at {int(soft['found'].str.contains('M').sum())}; every trajectory escaped "
        f"(unbounded: the softening potential has a barrier) at {len(soft) - bounded}, some at "
        f"{int((soft['n_escaped'] > 0).sum())}",
        m.figure,
        paper=f"no SMR at k = {number(m.spec['k'])} < 0",
        computed=f"SMR at {k} of {bounded} bounded points",
        tolerance="none",
        why="" if k == 0 else "the softening full model shows SMR",
        cause="" if k == 0 else "averaging",
    )


@claim("K1", figures=("fig09",), kind=BEYOND)
def softening_model_follows_11(R):
    """Beyond the paper: for softening (k < 0; h > h*, section 2.1) the averaged system (11) describes the full
    model — on the softening map, the full model reaches the response (11) predicts (found = predicted) at
    ≥ map_agreement() of the points."""
    m = R.softening_map
    pts = m.points
    k, n, sh = share(pts["found"] == pts["predicted"], np.ones(len(pts)))
    kb, nb, _ = share(pts["found"] != "E", pts["predicted"] != "E")
    ok = sh >= map_agreement()
    return Claim(
        "K1",
        "sections 2.1, 3.2.2",
        f"at k = {number(m.spec['k'])} < 0 (softening) the full model (8) reaches the responses (11) predicts",
        f"{m.name} map: share of the points where what the full model reaches (rest, random, fixed-point and orbit "
        "initial states) equals what (11) predicts",
        verdict(ok),
        f"found = predicted at {k}/{n} ({sh:.1%}); (11) predicts a bounded response at {nb}/{n}, the full model "
        f"keeps one at {kb} of them",
        m.figure,
        paper="found = predicted",
        computed=f"{sh:.1%} of the points ({k}/{n})",
        tolerance=f"≥ {map_agreement():.0%} of the points",
        why=""
        if ok
        else "for k < 0 the potential ½εβw² + ¼kw⁴ of the relative displacement w = v − u in (5) has a barrier at "
        "w² = εβ/|k|; from most initial states the full model escapes over it, which the averaged system (11), "
        "which keeps only the first harmonic of the cubic, cannot show: at this forcing (11) does not describe "
        "the softening model",
        cause="" if ok else "escape",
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
#: how the caption writes each point's A (the quote of rows P1–P3)
_FIG6B_A = {1: "0.1", 2: "1", 3: "1.4"}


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
        f"attractors: {describe_basins(sh)}; map row: {_lam_list(lam_ok, len(row))} with "
        f"{'+'.join(sorted(want))} found" + (f"; {criticality_text(R, point, lam)}" if modulated else ""),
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
            "there (row M3)"
        ),
        cause="" if ok else "subcritical",
    )


def _lam_list(lams: list, n: int) -> str:
    """The λ values of a map row where a combination is found, all of them: "none", the values, or (many) their
    count and range."""
    if not lams:
        return f"none of its {n} λ"
    if len(lams) <= 12:
        return f"{len(lams)} of its {n} λ ({', '.join(f'{x:g}' for x in lams)})"
    return f"{len(lams)} of its {n} λ (from {lams[0]:g} to {lams[-1]:g})"


def _register_fig6b_point(n: int, A: float, text: str, want: frozenset, only: bool) -> None:
    def fig6b_point(R):
        return _fig6b_point(R, n, A, text, want, only)

    fig6b_point.__name__ = fig6b_point.__qualname__ = f"fig6b_point{n}"
    fig6b_point.__doc__ = f"Fig. 6b, point {n} (A = {A}): {text} (:func:`_fig6b_point`)."
    claim(
        f"P{n}",
        figures=("fig06",),
        quote=f"point {n}: $A = {_FIG6B_A[n]}$ {text}",
        place="Fig. 6b caption; section 3.2.1",
        reading="λ is not stated: config fig06.lam_points (λ = 0.1, the damping of Figs. 8c and 12); the basins of "
        "attraction at the point must show "
        + ("only periodic responses" if only else "each of the responses named")
        + "; the map row at that A says along which λ the combination is found at all",
    )(fig6b_point)


for _point in FIG6B_POINTS:
    _register_fig6b_point(*_point)


# ----------------------------------------------------------------------------- the panels of Fig. 8
def _fig8_panel(R, letter: str, lam: float, loci) -> Claim:
    """Fig. 8, one panel: what the paper says at damping λ follows from where λ lies with respect to the
    thresholds (17), (25) (from thresholds.json), not from the panel's position — λ > λ_cr,SN: one periodic
    solution for every A, no SN, no Hopf point; λ_cr,H < λ < λ_cr,SN: saddle-nodes, no Hopf point, two stable
    periodic solutions between them; λ < λ_cr,H: Hopf points (stars), the branch unstable (dashed) between them.
    Checked on the loci of (11) and the full model's branch at λ (fig8_branches.csv) and on the nearest
    column of the Fig. 6/8 map. Panel c is a diagram of (11): whether a modulated response forms where its
    branch is unstable is the statement of row M3, not of the panel."""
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
        agree = map_agreement()
        stmt = f"λ_cr,H < λ = {lam} < λ_cr,SN: saddle-nodes, no Hopf point; two stable periodic solutions between them"
        ok = bool(sn) and not hopf and sh >= agree
        ev = (
            f"(11): SN at A = {sn}, Hopf {hopf or 'none'}; map column "
            f"λ = {lam_c:.3f}: found = predicted at {k}/{n} ({sh:.0%})"
        )
        got, tol = (
            f"(11): SN at A = {sn}, Hopf {hopf or 'none'}; found = predicted at {sh:.0%}",
            f"SN points, no Hopf point; found = predicted at ≥ {agree:.0%} of the column",
        )
        why = "" if ok else "the bistable interval of the full model differs from the SN interval of (11)"
    else:
        stmt = f"λ = {lam} < λ_cr,H: Hopf points (stars) on the branch, unstable (dashed) between them"
        ok = bool(hopf) and bool(ns)
        ev = (
            f"(11): Hopf at A = {hopf or 'none'}, SN at A = {sn or 'none'}; the full model's periodic orbit is "
            f"Floquet-unstable between its NS points {ns or 'none'}; what the full model reaches there: row M3"
        )
        got, tol = (
            f"(11): Hopf at A = {hopf or 'none'}; (8): NS at A = {ns or 'none'}",
            "Hopf points of (11), and NS points of the full model's branch, at this λ",
        )
        why = "" if ok else "no Hopf point at this damping, in (11) or in the full model"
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
        cause="" if ok else "averaging",
        reading=f"panel {letter}: what the diagram of (11) draws at λ = {lam}, and whether the full model's "
        "responses (map column) and its own periodic branch (continuation) show it",
    )


@claim(
    "F8",
    family=True,
    figures=("fig08",),
    merged=False,
    quote=r"Stable solutions- solid lines, unstable solutions- dashed line; a) $\lambda = 0.6 > \lambda_{cr,SN}$; "
    r"b) $\lambda_{cr,H} < \lambda = 0.4 < \lambda_{cr,SN}$; c) $\lambda = 0.1 < \lambda_{cr,H}$",
    place="Fig. 8 caption (SN: triangles, Hopf: stars)",
)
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
