# Stage "claims": the claim ledger CLAIMS.md (sloshrom.studies.claims) and the computations only it needs.
#
#   claim_fig8_branches     results/regimes/claims/fig8_branches.csv
#                           SN/Hopf points of (11) and folds/NS points of (8) at the dampings of Fig. 8
#   claim_case_sensitivity  results/regimes/claims/case_sensitivity.csv
#                           figure-case labels with the SMR/regularity thresholds changed by +-20%
#   claim_bifurcation_structure
#                           results/regimes/claims/bifurcation_structure.json, hopf_criticality.csv
#                           codim-2 points, largest Hopf damping and supercritical non-saddle intervals of
#                           the Hopf curve of (11) and the NS curve of (8) at the Fig. 6/8 and Fig. 13 sets;
#                           l1 / d of the Hopf / NS points at the dampings of Figs. 6b, 8, 12
#   claims                  CLAIMS.md from these and the results of the regimes stage, and from the same
#                           evaluation the claim table results/claims.csv (one row per claim: its figures,
#                           paper value, computed value, tolerance, verdict), which the notebooks' verdict
#                           cells show (rules notebook_verdicts_*, workflow/rules/notebooks.smk)
# The three claim_* jobs have priority 1, as the regime stage (regimes.smk): on the chain to CLAIMS.md.
#
# Every job is a library function run by `python -m sloshrom.pipeline.jobs <job>` (job named after its
# rule, registry sloshrom.pipeline.jobs.JOBS): the config values it reads as one JSON parameter, its
# data files as input.data, the library files its module imports as input.library. The ledger reads
# result files only; map and basin names are keys of CLAIM_INPUTS, never part of a claim's text.
# Uses CONFIG, job_sources, job_shell, manifest_sections, MANIFEST_ENTRIES (common.smk) and REG,
# REG_MAPS, REG_BASIN_CASES, REG_FIGURE_CASE_SECTIONS (regimes_common.smk); included after both.


#: result files CLAIMS.md reads: name (as sloshrom.studies.claims.results expects) -> path
CLAIM_INPUTS = {
    "thresholds": "results/regimes/thresholds.json",
    "figure_cases": "results/regimes/figure_cases.csv",
    "avf_summary": "results/regimes/averaged_vs_full_summary.csv",
    "avf_series": "results/regimes/averaged_vs_full.csv",
    "convergence": "results/regimes/convergence.csv",
    "fig8_branches": "results/regimes/claims/fig8_branches.csv",
    "case_sensitivity": "results/regimes/claims/case_sensitivity.csv",
    "bifurcation_structure": "results/regimes/claims/bifurcation_structure.json",
    "hopf_criticality": "results/regimes/claims/hopf_criticality.csv",
    **{f"points_{m}": f"results/regimes/maps/{m}/points.csv" for m in REG_MAPS},
    **{
        f"shares_{c}": f"results/regimes/basins/{c}_shares.csv" for c in REG_BASIN_CASES
    },
}

#: the figures CLAIMS.md cites as evidence (inputs, so that the ledger is not older than its evidence)
CLAIM_EVIDENCE_FIGURES = [
    *(f"paper_figures/regime_map_{m}.png" for m in REG_MAPS),
    "paper_figures/basins.png",
    "paper_figures/averaged_vs_full.png",
    "paper_figures/atlas.png",
]

#: what the ledger reads of the config: the map and basin settings (maps are found by their parameter
#: set), the thresholds and state tolerance of the regime labels, and the figure sections whose sets
#: and values the claims name (Fig. 6b points, Fig. 8 dampings, the SMR set of Fig. 13)
CLAIM_PARAMETERS = {
    "regimes": {k: REG[k] for k in ("maps", "basins", "thresholds", "state_tol")},
    **{s: CONFIG[s] for s in ("fig06", "fig08", "fig13")},
}


rule claim_fig8_branches:
    input:
        library=job_sources("claim_fig8_branches"),
        data=[],
    output:
        "results/regimes/claims/fig8_branches.csv",
    log:
        "results/logs/claims/fig8_branches.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=json.dumps(
            {
                "fig08": {
                    k: CONFIG["fig08"][k]
                    for k in ("eps", "sigma", "beta", "k", "lams", "A_max")
                }
            },
            sort_keys=True,
        ),
    shell:
        job_shell("claim_fig8_branches")


rule claim_case_sensitivity:
    input:
        library=job_sources("claim_case_sensitivity"),
        data="results/regimes/figure_cases.csv",
    output:
        "results/regimes/claims/case_sensitivity.csv",
    log:
        "results/logs/claims/case_sensitivity.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=json.dumps({"thresholds": REG["thresholds"]}, sort_keys=True),
    shell:
        job_shell("claim_case_sensitivity")


#: the parameter sets of the bifurcation-structure claims, in this order: those of the Fig. 6/8 and
#: Fig. 13 sections (config parameter_sets, named by the sections' parameter_set)
CLAIM_STRUCTURE_SETS = [
    {
        "name": config[s]["parameter_set"],
        **CONFIG["parameter_sets"][config[s]["parameter_set"]],
    }
    for s in ("fig08", "fig13")
]


rule claim_bifurcation_structure:
    input:
        library=job_sources("claim_bifurcation_structure"),
        data=[],
    output:
        "results/regimes/claims/bifurcation_structure.json",
        "results/regimes/claims/hopf_criticality.csv",
    log:
        "results/logs/claims/bifurcation_structure.log",
    priority: 1
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=json.dumps(
            {
                "parameter_sets": CLAIM_STRUCTURE_SETS,
                "fig06": {
                    k: CONFIG["fig06"][k]
                    for k in ("eps", "sigma", "k", "beta_points", "lam_points")
                },
                "fig08": {
                    k: CONFIG["fig08"][k]
                    for k in ("eps", "sigma", "beta", "k", "lams", "A_max")
                },
                "fig12": {
                    k: CONFIG["fig12"][k] for k in ("eps", "sigma", "beta", "k", "lam")
                },
                "full_model": {
                    k: REG["full_model"][k] for k in ("lam_min", "lam_max")
                },
            },
            sort_keys=True,
        ),
    shell:
        job_shell("claim_bifurcation_structure")


rule claims:
    input:
        library=job_sources("claims"),
        data=list(CLAIM_INPUTS.values()),
        figures=CLAIM_EVIDENCE_FIGURES,
    output:
        "CLAIMS.md",
        "results/claims.csv",
    log:
        "results/logs/regimes/claims.log",
    conda:
        "../envs/sloshrom.yaml"
    threads: 1
    params:
        parameters=json.dumps(
            {**CLAIM_PARAMETERS, "input_names": list(CLAIM_INPUTS)}, sort_keys=True
        ),
    shell:
        job_shell("claims")


# provenance (paper_figures/MANIFEST.json): CLAIMS.md is made from section `regimes`, the figure
# sections of its claims and of the figure cases and basins it reads (and parameter_sets, which
# these sections name)
MANIFEST_ENTRIES.append(
    {
        "path": "CLAIMS.md",
        "notebook": "python -m sloshrom.pipeline.jobs claims",
        "sections": manifest_sections(
            *sorted(
                {
                    "regimes",
                    "fig06",
                    "fig08",
                    "fig11",
                    "fig12",
                    "fig13",
                    *REG_FIGURE_CASE_SECTIONS,
                }
            )
        ),
    }
)
