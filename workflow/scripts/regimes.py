"""Jobs of workflow/rules/regimes.smk: file input/output around sloshrom (all mathematics lives there).

    python workflow/scripts/regimes.py <command> --params JSON [--inputs FILE ...] --outputs FILE ...

Commands: tile, merge, boundaries, full_model, thresholds, figure_cases, basins, averaged_vs_full,
convergence, claims. ``--params`` is one JSON document (the config sections the job reads), written
by the rule, so that a changed parameter reruns exactly the jobs that read it. Progress goes to
stderr (the rule's log).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

# sloshrom is imported inside each command (and helper), so that the rule of a command depends on
# exactly the library files that command uses (workflow/rules/regimes.smk: regime_sources)

log = logging.getLogger("regimes")


def _write_csv(df: pd.DataFrame, path) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(path, index=False, lineterminator="\n", float_format=None)


def _write_json(obj, path) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(json.dumps(obj, indent=1, sort_keys=True, default=_jsonable) + "\n")


def _jsonable(x):
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, np.bool_):
        return bool(x)
    raise TypeError(type(x))


def _spec(prm):
    from sloshrom.studies import regime_maps

    return regime_maps.map_spec_from_config(prm["name"], prm["map"], prm["regimes"])


def _options(reg):
    from sloshrom.full.simulation import SolverOptions

    return SolverOptions(steps_per_period=reg["steps_per_period"], samples_per_period=1)


def cmd_tile(prm, inputs, outputs):
    from sloshrom.studies import regime_maps

    spec = _spec(prm)
    df = regime_maps.compute_tile(spec, prm["tile"], prm["n_tiles"])
    _write_csv(df, outputs[0])


def cmd_merge(prm, inputs, outputs):
    from sloshrom.studies import regime_maps

    spec = _spec(prm)
    traj = pd.concat([pd.read_csv(f) for f in inputs], ignore_index=True).sort_values(["i", "j", "ic"])
    pts = regime_maps.summarize_points(traj, spec.state_tol)
    _write_csv(pts, outputs[0])
    scores = regime_maps.agreement_scores(pts)
    scores["trajectories"] = int(len(traj))
    scores["unsettled_trajectories"] = int((~traj["settled"].astype(bool)).sum())
    scores["regime_counts"] = {k: int(v) for k, v in traj["regime"].value_counts().sort_index().items()}
    _write_json(scores, outputs[1])


def cmd_boundaries(prm, inputs, outputs):
    from sloshrom.studies import regime_maps

    spec = _spec(prm)
    _write_csv(regime_maps.analytic_boundaries(spec, prm["regimes"]["boundaries_n_lam"]), outputs[0])


def cmd_full_model(prm, inputs, outputs):
    """Folds and Neimark-Sacker points of the full model along lambda (continuation, no averaging)."""
    from sloshrom.full import periodic_orbits

    spec = _spec(prm)
    fm = prm["regimes"]["full_model"]
    rows = []
    t0 = time.perf_counter()
    for n, lam in enumerate(np.linspace(max(spec.lam_min, 1e-3), spec.lam_max, fm["n_lam"])):
        r = periodic_orbits.full_model_bifurcations(spec.base.replace(lam=float(lam)), spec.A_max, spec.options)
        rows += [("fold_full", lam, a) for a in r["folds"] if a >= spec.A_min]
        rows += [("ns_full", lam, a) for a in r["ns"] if a >= spec.A_min]
        if (n + 1) % 10 == 0:
            log.info("full model %s: %d/%d lambda values, %.0f s", spec.name, n + 1, fm["n_lam"],
                     time.perf_counter() - t0)
    _write_csv(pd.DataFrame(rows, columns=["curve", "lam", "A"]), outputs[0])


def cmd_thresholds(prm, inputs, outputs):
    """The quoted thresholds: closed forms, numerical routes on (11), and the full model's counterparts."""
    import sloshrom as s
    from sloshrom.full import periodic_orbits
    from sloshrom.studies import thresholds as th

    reg = prm["regimes"]
    opts = _options(reg)
    f8 = prm["fig08"]
    p8 = s.Params(eps=f8["eps"], sigma=f8["sigma"], beta=f8["beta"], k=f8["k"], lam=f8["lams"][1], A=1.0)
    f13 = prm["fig13"]
    p13 = s.Params(eps=f13["eps"], sigma=f13["sigma"], beta=f13["beta"], k=f13["k"], lam=f13["lam"], A=f13["A"])
    m8, m13 = reg["maps"]["fig8_set"], reg["maps"]["smr_set"]
    fm = reg["full_model"]
    crit = periodic_orbits.full_model_critical_damping
    out = {
        "lambda_sn": {"closed": s.lambda_sn_critical(p8), "numerical_11": th.lambda_sn_critical_numeric(p8),
                      "full_model": crit(p8, "fold", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"], opts)},
        "lambda_hopf": {"closed": s.lambda_hopf_critical(p8), "numerical_11": th.lambda_hopf_critical_numeric(p8),
                        "full_model": crit(p8, "ns", m8["A_max"], m8["lam_min"], m8["lam_max"], fm["xtol"], opts)},
        "lambda_hopf_smr_set": {
            "closed": s.lambda_hopf_critical(p13), "numerical_11": th.lambda_hopf_critical_numeric(p13),
            "full_model": crit(p13, "ns", m13["A_max"], max(m13["lam_min"], 0.05), m13["lam_max"], fm["xtol"], opts)},
        "a_smr": {"closed": s.a_smr_critical(p13), "numerical": th.a_smr_critical_numeric(p13), "lam": p13.lam},
        "params_fig8": p8.as_dict(), "params_fig13": p13.as_dict(), "xtol_full_model": fm["xtol"],
    }
    # Hopf frequency (24): the frequency of the critical Floquet pair of the full model at its first
    # Neimark-Sacker point on the Fig. 8c branch, against the printed and the derived form of (24)
    from sloshrom.averaged.hopf import hopf_frequency, paper_hopf_frequency

    p8c = p8.replace(lam=f8["lams"][2])
    r = periodic_orbits.full_model_bifurcations(p8c, m8["A_max"], opts)
    b = r["branch"]
    c = np.array([periodic_orbits._complex_abs_max(m) for m in b.multipliers]) - 1.0
    i = next(j for j in range(len(c) - 1) if np.isfinite(c[j] * c[j + 1]) and c[j] * c[j + 1] < 0)
    mu = b.multipliers[i]
    crit_mu = mu[np.argmin(np.where(np.abs(mu.imag) > 1e-12, np.abs(np.abs(mu) - 1.0), np.inf))]
    out["hopf_frequency"] = {"lam": p8c.lam, "A_ns_full": float(b.A[i]), "derived": hopf_frequency(p8c),
                             "printed": paper_hopf_frequency(p8c),
                             "full_model_floquet": abs(float(np.angle(crit_mu))) / (2 * np.pi)}
    _write_json(out, outputs[0])


def _figure_cases(prm):
    """(name, Params, y0) of every time-history figure of sections 4-5, from their config sections."""
    import sloshrom as s

    out = []
    for fig in ("fig10", "fig11", "fig12", "fig13", "fig14d", "fig15c"):
        c = prm[fig]
        p = s.Params(eps=c["eps"], sigma=c["sigma"], beta=c["beta"], k=c["k"], lam=c["lam"], A=c["A"])
        if fig == "fig11":
            out += [("fig11a", p, c["y0_a"]), ("fig11b", p, c["y0_b"])]
        else:
            out.append((fig, p, c["y0"]))
    return out


def cmd_figure_cases(prm, inputs, outputs):
    from sloshrom.full import periodic_orbits
    from sloshrom.studies import regime_maps
    from sloshrom.full import regimes

    reg = prm["regimes"]
    horizon = regimes.RegimeHorizon.from_mapping(reg["horizon"])
    thr = regimes.RegimeThresholds.from_mapping(reg["thresholds"])
    rows = []
    for name, p, y0 in _figure_cases(prm):
        d, _ = regimes.regime_statistics(p, y0, horizon, _options(reg), thr)
        row = {"case": name, **p.as_dict(), "u0": y0[0], "v0": y0[1], "du0": y0[2], "dv0": y0[3]}
        row.update({k: d[k] for k in ("regime", "settled", "converged", "periods_total", "lle") + regimes.STAT_FIELDS})
        row.update(regime_maps.analytic_prediction(p))
        row.update(periodic_orbits.floquet_prediction(p, _options(reg)))
        rows.append(row)
        log.info("figure case %s: %s", name, d["regime"])
    _write_csv(pd.DataFrame(rows), outputs[0])


def _basin_cases(prm):
    reg = prm["regimes"]
    f6, f11, f12 = prm["fig06"], prm["fig11"], prm["fig12"]
    pick = ("eps", "k", "sigma", "beta", "lam", "A")
    cases = {"fig11": {k: f11[k] for k in pick}, "fig12": {k: f12[k] for k in pick}}
    for n, A in enumerate(f6["A_points"], start=1):
        cases[f"fig6b_point{n}"] = {"eps": f6["eps"], "k": f6["k"], "sigma": f6["sigma"], "beta": f6["beta_points"],
                                    "lam": f6["lam_points"], "A": A}
    cases["smr_coexistence"] = dict(reg["basins"]["smr_coexistence"])
    return cases


def cmd_basins(prm, inputs, outputs):
    from sloshrom.studies import basins

    case = prm["case"]
    spec = basins.basin_spec_from_config(case, _basin_cases(prm)[case], prm["regimes"])
    t0 = time.perf_counter()
    df = basins.compute_basins(spec)
    log.info("basins %s: %d initial states in %.0f s", case, len(df), time.perf_counter() - t0)
    _write_csv(df, outputs[0])
    sh = basins.basin_shares(df)
    sh.insert(0, "case", case)
    for k, v in spec.params.as_dict().items():
        sh[k] = v
    _write_csv(sh, outputs[1])


def cmd_averaged_vs_full(prm, inputs, outputs):
    from sloshrom.studies import averaged_vs_full as averaging_error

    reg = prm["regimes"]
    av = reg["averaged_vs_full"]
    series, summary = [], []
    for name, p, y0 in _figure_cases(prm):
        c = averaging_error.compare_averaged_full(p, y0, av["periods"], av["part_tol"], av["persist"], _options(reg))
        series.append(pd.DataFrame({"case": name, "period": c.period, "N_full": c.N_full, "N_avg": c.N_avg,
                                    "error": c.error, "ripple": c.ripple}))
        summary.append({"case": name, **c.summary()})
    _write_csv(pd.concat(series, ignore_index=True), outputs[0])
    _write_csv(pd.DataFrame(summary), outputs[1])


def cmd_convergence(prm, inputs, outputs):
    """Map labels on an n x n grid of each map set: nominal, step halved, horizon doubled."""
    from sloshrom.studies import regime_maps

    reg = prm["regimes"]
    rows = []
    for name in ("fig8_set", "smr_set"):
        m = dict(reg["maps"][name], n_lam=prm["n"], n_A=prm["n"])
        variants = {"nominal": reg, "step_halved": dict(reg, steps_per_period=2 * reg["steps_per_period"]),
                    "horizon_doubled": dict(reg, horizon=dict(reg["horizon"], transient=2 * reg["horizon"]["transient"],
                                                               window=2 * reg["horizon"]["window"]))}
        tables = {}
        for v, r in variants.items():
            tables[v] = regime_maps.compute_tile(regime_maps.map_spec_from_config(name, m, r), 0, 1)
        base = tables["nominal"]
        for v in ("step_halved", "horizon_doubled"):
            t = tables[v]
            changed = base["regime"].to_numpy() != t["regime"].to_numpy()
            same_mod = (base["regime"] == t["regime"]).to_numpy() & (base["regime"] != "periodic").to_numpy()
            chaos = reg["thresholds"]["chaos_lle"]
            regular = same_mod & (base["lle"].to_numpy() <= chaos) & (t["lle"].to_numpy() <= chaos)

            def rel(col, mask, q=100.0):
                if not mask.any():
                    return math.nan
                a, b = base[col].to_numpy()[mask], t[col].to_numpy()[mask]
                return float(np.nanpercentile(np.abs(b - a) / np.abs(a), q))

            # a statistic holds when |change| <= STAT_RTOL*|value| + STAT_ATOL (depth: small modulations near a
            # bifurcation drift slowly; period: in forcing periods)
            from sloshrom.studies.claims import CONVERGENCE_STATS, CONVERGENCE_DEPTH_ATOL

            def violations(mask):
                a, b = base.loc[mask], t.loc[mask]
                bad_d = np.abs(b["depth"] - a["depth"]) > CONVERGENCE_STATS * np.abs(a["depth"]) + CONVERGENCE_DEPTH_ATOL
                bad_t = np.abs(b["period"] - a["period"]) > CONVERGENCE_STATS * np.abs(a["period"])
                return int((bad_d | bad_t).sum())

            pts_b = regime_maps.summarize_points(base, reg["state_tol"])
            pts_t = regime_maps.summarize_points(t, reg["state_tol"])
            rows.append({"map": name, "variant": v, "trajectories": len(base),
                         "labels_changed": int(changed.sum()), "share_changed": float(changed.mean()),
                         "points_class_changed": int((pts_b["found"] != pts_t["found"]).sum()),
                         "points": len(pts_b),
                         "regular_modulated": int(regular.sum()),
                         "regular_violations": violations(regular),
                         "p99_rel_change_depth_regular": rel("depth", regular, 99.0),
                         "p99_rel_change_period_regular": rel("period", regular, 99.0),
                         "max_rel_change_depth_regular": rel("depth", regular),
                         "max_rel_change_period_regular": rel("period", regular),
                         "chaotic_modulated": int((same_mod & ~regular).sum()),
                         "max_rel_change_depth_chaotic": rel("depth", same_mod & ~regular),
                         "changed_lam_max": float(base["lam"][changed].max()) if changed.any() else math.nan})
    _write_csv(pd.DataFrame(rows), outputs[0])


def cmd_claims(prm, inputs, outputs):
    from sloshrom.studies import claims

    files = dict(zip(prm["input_names"], inputs))
    text = claims.render(files, prm)
    Path(outputs[0]).write_text(text)


COMMANDS = {k[4:]: v for k, v in globals().items() if k.startswith("cmd_")}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("command", choices=sorted(COMMANDS))
    ap.add_argument("--params", required=True)
    ap.add_argument("--inputs", nargs="*", default=[])
    ap.add_argument("--outputs", nargs="+", required=True)
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr, format="%(asctime)s %(name)s %(message)s")
    t0 = time.perf_counter()
    COMMANDS[a.command](json.loads(a.params), a.inputs, a.outputs)
    log.info("%s done in %.1f s", a.command, time.perf_counter() - t0)


if __name__ == "__main__":
    main()
