"""The claim ledger CLAIMS.md: every quantitative or regime claim of the paper, its check, its verdict.

Each claim is one small function of the workflow's result files (regime maps, basins, figure cases,
the averaged-vs-full comparison, the thresholds, and the claim inputs of
:mod:`sloshrom.studies.claim_inputs`), registered with its id (:mod:`.registry`) in the order of the
ledger; it reads them only through one loaded :class:`~.results.Results` object, so every verdict comes
from a computation done by a job, and only the paper's own words and numbers (the claims) are typed
here. No text depends on the name of a regime map or on a position in a config list: maps are found by
their parameter set, the marked points of Fig. 6b by their (λ, A), the statement of a Fig. 8 panel by
where its λ lies. Verdicts:

the verdicts and their meanings are :data:`.tolerances.VERDICT_MEANINGS` (confirmed, confirmed for (11) only,
depends on initial conditions, fragile, refuted — with a cause of :data:`.tolerances.CAUSES` —, not checkable).
Rows are of two kinds: a statement of the paper, quoted verbatim with its place (registered with the claim
function, :func:`.registry.claim`, and checked against the paper's text by a test), or a test the replication
adds ("Beyond the paper"), counted separately.

Tolerances of the verdicts are the constants of :mod:`.tolerances`, stated in CLAIMS.md; those that are choices
are halved and doubled in a sensitivity run (:func:`.render.evaluate`), and a verdict that changes there is
fragile. Modules: :mod:`.quoted_thresholds` (T*), :mod:`.structure` (B*, A1: the bifurcation structure behind
the Hopf scenario, and the criticality the Hopf rows state), :mod:`.maps` (M*, S*, K1, P*, F8*),
:mod:`.time_histories` (F10–F14d, AV, H1), :mod:`.experiments` (X*), :mod:`.render` (:func:`evaluate`,
:func:`render`, the job :func:`ledger`, which also writes the claim table results/claims.csv), :mod:`.table`
(the claim table and the verdict table that ends every notebook: :func:`verdict`). The rules
``notebook_verdicts_*`` execute every notebook's verdict cells
against the claim table (:mod:`sloshrom.pipeline.verdicts`).
"""

from .registry import CLAIMS, Claim, claim
from .render import evaluate, ledger, render
from .results import MissingResult, Results
from .table import MissingClaimsTable, VerdictTable, claims_frame, read_claims, verdict, verdict_rows
from .tolerances import (
    CAUSES,
    CONVERGENCE_DEPTH_ATOL,
    CONVERGENCE_LABELS,
    CONVERGENCE_STATS,
    MAP_DISAGREEMENT,
    SENSITIVITY,
    THRESHOLD_DIGITS,
    VERDICT_MEANINGS,
    VERDICTS,
)

__all__ = [
    "Claim",
    "CLAIMS",
    "claim",
    "evaluate",
    "render",
    "ledger",
    "Results",
    "MissingResult",
    "VERDICTS",
    "VERDICT_MEANINGS",
    "CAUSES",
    "MAP_DISAGREEMENT",
    "THRESHOLD_DIGITS",
    "SENSITIVITY",
    "CONVERGENCE_LABELS",
    "CONVERGENCE_STATS",
    "CONVERGENCE_DEPTH_ATOL",
    "verdict",
    "verdict_rows",
    "read_claims",
    "claims_frame",
    "VerdictTable",
    "MissingClaimsTable",
]
