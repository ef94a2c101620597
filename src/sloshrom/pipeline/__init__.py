"""Plumbing of the Snakemake workflow, as tested Python that the rule files import (in the manner of
showyourwork): config.yaml validated and its parameter sets resolved (:mod:`.config`), which library files
a job depends on (:mod:`.dependencies`), the registry and runner of the workflow's computing jobs, each
declaring what it reads of the config (:mod:`.jobs`), the workflow's tables: job rules, targets, notebook
parameters, the manifest's entries (:mod:`.rules`), the rules' shell commands (:mod:`.commands`, which
name no location of the checkout), the notebook runner that refuses an unknown parameter (:mod:`.notebook`)
and where the workflow may write (:mod:`.checkout`). No mathematics lives here.
"""
