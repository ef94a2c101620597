# Definitions of the regimes stage (workflow/rules/regimes.smk), kept apart from its rules;
# included by the Snakefile after common.smk, before regimes.smk.
# Uses _imports, _module_file, _package_exports, _names_used_from_package of common.smk.

REG = config["regimes"]
REG_MAPS = list(REG["maps"])
REG_TILES = list(range(REG["tiles"]))
REG_SCRIPT = "workflow/scripts/regimes.py"
REG_BASIN_CASES = ["fig11", "fig12", *(f"fig6b_point{n}" for n in range(1, len(config["fig06"]["A_points"]) + 1)),
                   "smr_coexistence"]
REG_FIGURE_CASE_SECTIONS = ["fig10", "fig11", "fig12", "fig13", "fig14d", "fig15c"]
#: the keys of `regimes:` that every simulation reads (sloshrom.studies.regime_maps.map_spec_from_config)
REG_COMMON_KEYS = ["steps_per_period", "horizon", "thresholds", "initial_states", "state_tol"]


def regime_sources(script, command):
    """sloshrom source files that ``command`` of ``script`` imports, transitively (job inputs); the
    imports inside its function cmd_<command> and the module-level helpers it calls."""
    tree = ast.parse(Path(script).read_text())
    funcs = {f.name: f for f in tree.body if isinstance(f, ast.FunctionDef)}
    todo_f, used = [f"cmd_{command}"], set()
    while todo_f:
        name = todo_f.pop()
        if name in used:
            continue
        used.add(name)
        todo_f += [n.func.id for n in ast.walk(funcs[name]) if isinstance(n, ast.Call)
                   and isinstance(n.func, ast.Name) and n.func.id in funcs]
    exports = _package_exports()
    todo = set()
    for name in used:
        todo |= {m for m in _imports(funcs[name]) if m != "sloshrom"}
        todo |= {exports[n] for n in _names_used_from_package(ast.unparse(funcs[name])) if n in exports}
    seen = set()
    while todo:
        mod = todo.pop()
        if mod in seen or mod == "sloshrom":
            continue
        seen.add(mod)
        todo |= _imports(ast.parse(_module_file(mod).read_text()), package_module=mod) - seen
    return sorted(str(_module_file(m).relative_to(workflow.basedir)) for m in seen)


def reg_params(keys=(), sections=(), **extra):
    """JSON parameter of a job: regimes keys, other config sections, extra values."""
    doc = {"regimes": {k: REG[k] for k in [*REG_COMMON_KEYS, *keys]}, **{s: config[s] for s in sections}, **extra}
    return json.dumps(doc, sort_keys=True)


def reg_map_params(wc, **extra):
    return reg_params(name=wc.map, map=REG["maps"][wc.map], **extra)


#: shell command of a job: command {params.cmd}, parameters {params.p}, inputs {params.inputs}
REG_SHELL = (f"NUMBA_NUM_THREADS={{threads}} {shlex.quote(PYTHON)} {{input.script:q}} {{params.cmd}} "
             "--params {params.p:q} --inputs {params.inputs} --outputs {output:q} 2> {log:q}")


def map_figure_parameters(wc):
    m = REG["maps"][wc.map]
    d = f"results/regimes/maps/{wc.map}"
    return json.dumps({"map_name": wc.map, "points_csv": f"{d}/points.csv", "scores_json": f"{d}/scores.json",
                       "boundaries_csv": f"{d}/boundaries.csv", "full_model_csv": f"{d}/full_model.csv",
                       "eps": m["eps"], "k": m["k"], "sigma": m["sigma"], "beta": m["beta"],
                       "dpi": config["figure_output"]["dpi"], "output_stem": f"paper_figures/regime_map_{wc.map}"},
                      sort_keys=True)


#: result files CLAIMS.md is computed from: name (as sloshrom.studies.claims expects) -> path
REG_CLAIM_INPUTS = {
    "thresholds": "results/regimes/thresholds.json",
    "figure_cases": "results/regimes/figure_cases.csv",
    "avf_summary": "results/regimes/averaged_vs_full_summary.csv",
    "avf_series": "results/regimes/averaged_vs_full.csv",
    "convergence": "results/regimes/convergence.csv",
    **{f"points_{m}": f"results/regimes/maps/{m}/points.csv" for m in REG_MAPS},
    **{f"scores_{m}": f"results/regimes/maps/{m}/scores.json" for m in REG_MAPS},
    **{f"boundaries_{m}": f"results/regimes/maps/{m}/boundaries.csv" for m in REG_MAPS},
    **{f"full_model_{m}": f"results/regimes/maps/{m}/full_model.csv" for m in REG_MAPS},
    **{f"shares_{c}": f"results/regimes/basins/{c}_shares.csv" for c in REG_BASIN_CASES},
}


REG_NOTEBOOKS = [*(f"regime_map_{m}" for m in REG_MAPS), "basins", "averaged_vs_full"]

#: the figures CLAIMS.md cites as evidence
REG_EVIDENCE_FIGURES = [f"paper_figures/regime_map_{m}.png" for m in REG_MAPS]
REG_EVIDENCE_FIGURES.extend(["paper_figures/basins.png", "paper_figures/averaged_vs_full.png"])

#: final files of the stage (appended to ALL_TARGETS)
REG_TARGETS = ["CLAIMS.md"]
REG_TARGETS.extend(f"paper_figures/{stem}.{ext}" for stem in REG_NOTEBOOKS for ext in ("png", "pdf", "csv"))
REG_TARGETS.extend(f"results/notebooks/{nb}.html" for nb in REG_NOTEBOOKS)
