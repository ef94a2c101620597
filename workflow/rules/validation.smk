# Stage "validation" (optional, not part of `all`): sloshrom against AUTO-07p.
#
#   rule validation_auto07p   results/validation/auto07p.csv, results/validation/AUTO07P.md
#                             AUTO-07p (through bifpy) on the averaged system (11): folds and Hopf
#                             points in A at several lambda, the fold and Hopf curves in (lambda, A) with
#                             their codimension-two points; on the full model (5), made autonomous by an
#                             appended oscillator: folds and torus points of the 2 pi-periodic orbits;
#                             each set against sloshrom's value (sloshrom.validation.auto07p_table)
#   rule validation           the target: `snakemake -c2 validation`
#
# Needs gfortran and bifpy (`apt-get install gfortran`, `pip install -e ".[validation]"`); without them
# the job stops with a message naming what is missing. Reads config section `validation` (parameter
# sets filled in) as one JSON parameter. The job's rule: workflow/rules/jobs.smk.


rule validation:
    input:
        "results/validation/auto07p.csv",
        "results/validation/AUTO07P.md",
