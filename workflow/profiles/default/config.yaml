# Default profile: Snakemake applies it by itself to every run of this workflow ("Using workflow specific
# profile profiles/default"). Snakemake looks for profiles/default beside the Snakefile, so the checkout's
# root has profiles/default/config.yaml, a link to this file. Options given on the command line
# override these; `--workflow-profile none` runs without them. It sets no cores: give them with -c
# (`snakemake -c2`), as the README does. Snakemake gives this profile precedence over one named with
# --profile (e.g. workflow/profiles/slurm), so it sets only what every run should have: shell commands
# stay unprinted by default (they carry whole config sections as JSON; `-p` shows them) and it does not
# say so here, so that the slurm profile's printshellcmds holds. Checked by tests/workflow/test_profile.py.
show-failed-logs: true      # a failed job prints its log on the console: for a notebook, the failing
                            # cell and its traceback, not only the log's path
keep-going: true            # a failed job stops only the jobs that need its outputs; every other job
                            # still runs, so one failing figure loses no other (the exit status is still 1)
rerun-incomplete: true      # outputs left incomplete by a killed run are rebuilt, not a reason to stop
