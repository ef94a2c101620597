"""Plumbing of the Snakemake workflow, as tested Python that the rule files import (in the manner of
showyourwork): which library files a job depends on (:mod:`.dependencies`) and the registry and
runner of the workflow's computing jobs (:mod:`.jobs`). No mathematics lives here.
"""
