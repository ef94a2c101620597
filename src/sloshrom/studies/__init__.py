"""Studies built on the model, the averaged analysis and the full-model numerics.

Modules: :mod:`.thresholds` (the quoted thresholds, two routes), :mod:`.parameter_maps` (Figs. 5, 7),
:mod:`.regime_maps` (regime maps over (lambda, A)), :mod:`.basins` (basins of attraction),
:mod:`.averaged_vs_full` ((11) against (8) from the same state), :mod:`.claims` (the claim ledger CLAIMS.md).
"""
