# Every computing job of the workflow, one rule each, from one table (sloshrom.pipeline.rules.job_rules):
#
#   regime maps     results/regimes/maps/<map>/tile_<t>.csv  (one job per tile of lambda columns)
#                   -> points.csv, scores.json; boundaries.csv (analysis), full_model.csv (folds/NS of (8))
#                   -> refined.csv, refined_predicted.csv, refined.json (the drawn map, refined along its boundaries)
#   basins, averaged vs full, thresholds, figure cases, convergence check -> results/regimes/
#   claim inputs    results/regimes/claims/: SN/Hopf points of (11) and folds/NS of (8) at the dampings of
#                   Fig. 8; figure-case labels with the SMR/regularity thresholds changed by +-20%;
#                   codim-2 points, largest Hopf damping, supercritical non-saddle intervals, l1 / d
#   claims          CLAIMS.md and the claim table results/claims.csv (sloshrom.studies.claims)
#   validation      results/validation/ (AUTO-07p; not part of `all`: workflow/rules/validation.smk)
#
# A job is a library function run by `python -m sloshrom.pipeline.jobs <job>` (registry
# sloshrom.pipeline.jobs.JOBS; the rule is named after the job). Its declaration there says what it
# reads of the config; the rule passes exactly that as one JSON parameter (a change reruns exactly the
# jobs that read it), its data files as input.data and the library files its module imports as
# input.library (a library change reruns it). Priorities, logs and the jobs that show their progress on
# the console are in the table.


from sloshrom.studies.regime_cases import SWEEP_SIZES


wildcard_constraints:
    map=name_alternatives(pipeline_rules.regime_maps(CONFIG)),
    tile=r"\d+",
    case=name_alternatives(pipeline_rules.basin_cases(CONFIG)),
    size=name_alternatives(SWEEP_SIZES),


for _job, _rule in pipeline_rules.job_rules(CONFIG).items():

    rule:
        name:
            _job
        input:
            library=job_sources(_job),
            data=_rule["data"],
            figures=_rule["figures"],
        output:
            _rule["outputs"],
        log:
            _rule["log"],
        priority: _rule["priority"]
        conda:
            "../envs/sloshrom.yaml"
        threads: 1
        resources:
            **_rule["resources"],
        params:
            job=_job,
            parameters=pipeline_rules.job_parameters_function(_job, CONFIG, config),
            console=_rule["console"],
        # one command for all (a shell expression is evaluated again when the job runs, after this loop)
        shell:
            JOB_SHELL
