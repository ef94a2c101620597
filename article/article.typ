// The replication article, in the form of ReScience C. Built by `snakemake -c2 article`
// (workflow/rules/article.smk) into results/article/article.pdf; published as docs/article/article.pdf.
//
// No number is typed here: every number, table and verdict is read from results/article/data.json
// (D, written by rule article_data from the workflow's results, sloshrom.provenance.article) and every
// figure from paper_figures/. tests/provenance/test_article.py fails on a numeric literal in this file
// that is not an equation, an equation or section label, or a reference. Layout: template.typ.

#import "template.typ": *
#show: rescience

#title-block()

#heading(numbering: none)[Abstract] <abstract>

Farid and Gendelman model a partially filled tank as a linear oscillator carrying a sloshing mass on a
linear-plus-cubic spring, and derive its response regimes from a slow flow obtained by first-order averaging:
periodic responses with their saddle-node (SN) and Hopf bifurcations, weakly modulated (quasi-periodic)
responses, and strongly modulated responses (SMR) organised by a slow invariant manifold (SIM)
@farid-gendelman. We recompute every figure of its sections 2–3, each of its quoted thresholds and each of its
statements about the dynamics from one Python library and a Snakemake workflow that rebuilds them from one
configuration file, and we test every statement on the model it is about: the averaged system (11), from
which the paper derives it, or the full equations of motion (5)/(8), which it describes.

#D.ledger.sentence Of the #D.thresholds.len() thresholds the paper quotes,
#D.thresholds.filter(t => t.verdict == "confirmed").len() are confirmed by their closed forms and by an
independent numerical route (@thresholds). The refuted statements, by the cause the ledger names and explains
(@ledger): #listing(D.ledger.paper.causes.map(c => [#c.cause (#c.ids)])). The title is
*#D.title.prefix* by the rule "#D.title.rule"; the rows that decide it are #D.title.deciding.join(", ").
The replication's own tests, counted apart: #D.ledger.beyond.text.

= The paper and its model <model>

The tank and the liquid that does not slosh form a linear oscillator of displacement $u$; the first sloshing
mode, in the equivalent mechanical model of @dodge @farid-gendelman-internal, is a small mass, relative size $epsilon$, on a spring with a cubic term $k$ and a damper $lambda$,
displacement $v$. In the time $tau$ normalised by the forcing frequency, with detuning $sigma$, linear
coupling $beta$ and forcing amplitude $A$, the equations of motion are (5):

$ dot.double(u) + (1 + epsilon sigma) u + epsilon^2 beta (u - v) + epsilon lambda (dot(u) - dot(v))
    + epsilon k (u - v)^3 = epsilon A cos tau, $
$ dot.double(v) + epsilon beta (v - u) + lambda (dot(v) - dot(u)) + k (v - u)^3 = 0. $

With $X = u + epsilon v$ and the relative displacement $w = u - v$ (7) they become (8), and with the complex
amplitudes $dot(X) + i X = phi_1 e^(i t)$, $dot(w) + i w = phi_2 e^(i t)$ (9), averaging over the fast
time gives the slow flow (11),

$ phi_1' + (i epsilon (1 - sigma)) / (2 (1 + epsilon)) phi_1
    - (i epsilon (1 + epsilon sigma)) / (2 (1 + epsilon)) phi_2 = (epsilon A) / 2, $
$ phi_2' + i / 2 (1 - epsilon eta) phi_2 + (lambda (1 + epsilon)) / 2 phi_2
    - (i (1 + epsilon sigma)) / (2 (1 + epsilon)) phi_1 - (3 k i (1 + epsilon)) / 8 |phi_2|^2 phi_2
    = (epsilon A) / 2, $

with $eta = (1 + epsilon sigma) / (1 + epsilon) + beta (1 + epsilon)$. Its fixed points are the periodic
responses of (8); their saddle-nodes lie on the contour (16), which exists for $lambda < lambda_(c r, S N)$
(17); their Hopf points satisfy (24) and exist for $lambda < lambda_(c r, H)$ (25). On the slow time scale
$T_1$ the amplitude $N = |phi_2|$ relaxes onto the slow invariant manifold (31),

$ Z (lambda^2 + (1 - (3 k) / 4 Z)^2) = 4 |C(T_1)|^2, quad Z = N^2, $

whose folded part allows relaxation cycles, the SMR, above the threshold $A_(c r i t, S M R)(lambda, k)$ (45).
The paper's parameter sets, as `config.yaml` states them:

#records(D.parameter_sets, (("set", "name"), ($epsilon$, "eps"), ($sigma$, "sigma"), ($beta$, "beta"),
  ($k$, "k")))

Each figure states its own damping $lambda$ and forcing $A$ on these sets (`config.yaml`, one section per figure).

= Methods <methods>

*One library, one workflow.* All mathematics is in the package `sloshrom`, in layers that import only
downward: the model, the averaged analysis of (11), the full model's numerics, the studies, the figures. A
Snakemake workflow @snakemake runs each figure's notebook through papermill with parameters from
`config.yaml` only, and the studies as jobs; NumPy, SciPy and Matplotlib do the numerics and plots
@numpy @scipy @matplotlib. The equations of the paper are derived again with SymPy from the energies (1)–(3),
and every printed equation is compared with its derivation; the code follows the derivation where they
differ (@errata).

*Closed forms and independent routes.* Each threshold is computed twice. $lambda_(c r, S N)$ (17): the
closed form, and the damping at which the numerical saddle-node locus of (11) becomes empty, by bisection.
$lambda_(c r, H)$ (25): the closed form, and the damping at which the eigenvalue-based Hopf locus of (11)
becomes empty. $A_(c r i t, S M R)$ (45): the closed form, and the smallest $A$ at which (43) is solvable,
found numerically.

*The full model and its integrator.* The full model (5) is integrated by the classical fourth-order
Runge–Kutta method with #D.methods.steps_per_period fixed steps per forcing period, compiled with Numba; every
integrator of the library takes its step from one function. A regime is read off the envelope $N(tau)$
after #D.methods.transient forcing periods, over a window of #D.methods.window periods. The map of a
parameter plane integrates, at every point, from the tank at rest, #D.methods.n_random seeded random states,
every fixed point of (11) and a state next to every stable periodic orbit of (5).

*The regime classifier.* Each trajectory is labelled periodic, weak-qp, smr or irregular from its modulation
depth $D = (N_max - N_min) / (N_max + N_min)$, the regularity of its modulation cycles, the ratio of the
largest to the mean slope of $N$ (a jump, not a beat) and the largest Lyapunov exponent: periodic below
$D = #D.methods.periodic_depth$, SMR at $D >= #D.methods.smr_depth$ with jumps, irregular when the exponent
exceeds #D.methods.chaos_lle or the cycles are irregular. The thresholds are choices; every verdict that uses
them is recomputed with them moved (the sensitivity run below).

*Continuation and criticality.* One pseudo-arclength engine continues every curve: the fold and Hopf curves
of (11) in $(lambda, A)$ on their defining systems, and the fold and Neimark–Sacker (NS) curves of the full
model's $2 pi$-periodic orbits, whose defining systems use the monodromy matrix of the RK4 period map and its
bialternate product — no averaging. The criticality of a Hopf point of (11) is the sign of its first Lyapunov
coefficient $l_1$, by Kuznetsov's projection formula @kuznetsov; that of an NS point of (8), the sign of its
normal-form coefficient $d$. Codimension-two points (cusp, Bautin, fold–Hopf) are located where these
change.

*AUTO-07p.* The folds, Hopf and codimension-two points of (11), and the folds and torus points of the full
model made autonomous, are computed again by AUTO-07p @auto07p-manual through the PyPI package `bifpy` and compared
with the library's values (@auto07p).

*The ledger.* Every statement of the paper is a row of the claim ledger (`CLAIMS.md`), quoted verbatim with
its place and how it is read, with a check, its evidence and a verdict: confirmed, confirmed for (11) only,
depends on initial conditions, fragile, refuted (with a cause) or not checkable. The sensitivity run
evaluates every row again with every tolerance that is a choice halved and doubled, and with the regime maps
relabelled at the classifier's thresholds moved down and up; a verdict that changes is *fragile*.

= Results <results>

== The recomputed figures <figures>

Every figure of the paper's sections 2–3 is recomputed, and
#D.figures.filter(f => f.category != "Paper figures").len() figures are added: the regime maps of the full
model, the bifurcation atlas, the basins of the coexisting responses, the full model against (11), the
errata, a measured sloshing record and a real tank. The verdict sentence of each is written from its rows of the ledger:

#records(D.figures, (("figure", "title"), ("verdict (from its rows of the ledger)", "sentence")),
  widths: (1fr, 2fr))

#fig("fig08")

#fig2("fig12", "fig13")

== A real tank <tank>

The paper argues from tanks but computes with the dimensionless parameters of (6). Here a tank is mapped to the
model (4): the first mode's mass and frequency by Graham and Rodriguez @graham-rodriguez (Dodge @dodge for the
upright cylinder), the cubic spring from the third-order frequency of a standing wave of Tadjbakhsh and
Keller @tadjbakhsh-keller, mapped to the sloshing mass's displacement through the liquid's centre of mass, and
the damping of the laminar boundary layers. Each step is derived with sympy from linear potential theory. As
printed, (6) needs a length that it leaves out (`ERRATA.md`, (6)); the regimes do not depend on it. The sloshing
degree of freedom of (4), under the tank motion of a measured record @faltinsen-2000, is compared with the
measured wave at the wall, with tolerances fixed before the comparison and no parameter fitted:

#for id in ("X1a", "X1b", "X2") {
  let r = D.claims.find(c => c.id == id)
  [- *#r.id* (#r.verdict#if r.cause != "" [, cause #r.cause]): #r.statement. #r.evidence]
}

#fig("tank_experiment")

For an example tank on a structure, the regimes of the paper (the saddle-node, Hopf and SMR boundaries of
section 3) are drawn in dimensional forcing frequency and force, with the wave height at the wall they imply. In
the paper's scaling the sloshing mode's linear frequency is $sqrt(epsilon beta) Omega$, well below the
forcing's, so the resonance that the regimes need asks the cubic term to raise it by a finite fraction; for this
tank that lies beyond the waves the third-order theory describes.

#fig("tank_atlas")

== The three thresholds, two ways each <thresholds>

The paper quotes #D.thresholds.len() thresholds. Each is computed by its closed form and by the independent numerical route
on (11) of @methods; the verdict holds when both round to the printed digits.

#records(D.thresholds, (("row", "id"), ("threshold", "symbol"), ("eq.", "eq"), ("paper", "paper"),
  ("closed form", "closed"), ("numerical route", "numerical"), ("|difference|", "difference", sci),
  ("verdict", "verdict")))

== The errata that change a result <errata>

Of the #D.errata.n_rows equations and statements compared with their derivation, the verdicts are
#listing(D.errata.verdicts.map(v => [#v.n #v.verdict])). The #D.errata.n_errata rows that do not hold are
the errata E1, E2, … of `ERRATA.md`. These #D.errata.n_changes change a result when the printed form is used
literally; the library follows the derivation:

#texts[#for e in D.errata.changes [
  - *#e.number #e.eq* (section #e.section): #e.summary
    #for x in e.effects [ _#x.quantity, #x.where:_ printed #x.printed\; derived #x.derived. ]
]]

The other errata are misprints without effect or approximations:
#listing(D.errata.others.map(e => [#e.number #e.eq (#e.verdict)])).

== The claim ledger <ledger>

#D.ledger.sentence The refuted statements by cause:

#records(D.ledger.paper.causes, (("cause", "cause"), ("rows", "ids"), ("what it means", "meaning")),
  widths: (auto, auto, 1fr))

The statements that are not checkable concern quantities the model does not hold (the total mass of a system).
The paper's comparison with experiments is tested against one measured record (@tank). The replication's own tests
("beyond the paper", counted apart): #D.ledger.beyond.text.

#records(D.ledger.beyond.causes, (("cause", "cause"), ("rows", "ids"), ("what it means", "meaning")),
  widths: (auto, auto, 1fr))

Every statement of the paper, with its place and its verdict (the paper's words, the reading, the check and
the evidence of each are in `CLAIMS.md`):

#let ledger-columns = (("row", "id"), ("place", "where"), ("statement, as tested", "statement"),
  ("verdict", "verdict"), ("cause", "cause"))
#records(D.claims.filter(r => r.kind == "paper"), ledger-columns, widths: (auto, 1fr, 2fr, auto, auto))

The replication's own tests, beyond the paper:

#records(D.claims.filter(r => r.kind == "beyond"), ledger-columns, widths: (auto, 1fr, 2fr, auto, auto))

*Why the refuted rows fail.* Each explanation is the ledger's, computed with its evidence; first the paper's
statements, then the replication's own tests.

#let refuted = D.claims.filter(r => r.verdict == "refuted")
#for kind in ("paper", "beyond") [
  #texts[#for r in refuted.filter(r => r.kind == kind) [
    - *#r.id* (#r.where\; #r.cause). #r.evidence#if r.why != "" [ — #r.why]
  ]]
]

*The fragile rows*, whose verdict changes in the sensitivity run:
#for r in D.claims.filter(r => r.verdict == "fragile") [
  - *#r.id*: #r.sensitivity.
]

== The full model against (11) <full-model>

First-order averaging promises (11) to be within $O(epsilon)$ of the full model. The full model's own
critical dampings — the largest $lambda$ of its continued fold and NS curves, and a second route by
bisection to #D.full_vs_averaged.xtol — against those of (11):

#records(D.full_vs_averaged.critical, (("quantity", "name"), ("eq.", "eq"), ("(11), closed form", "averaged"),
  ("full model (5)", "full"), ("bisection", "bisection"), ("relative difference (%)", "relative")))

The envelope of (11) against that of (8) from the same state, for each time-history figure: the relative $L_2$
error of the period means of $N$ after the transient, and the relative error of the modulation period. (11)
describes (8) in #D.full_vs_averaged.n_describes of #D.full_vs_averaged.n_cases cases:

#records(D.full_vs_averaged.cases, (("case", "case"), ("transient (periods)", "transient"),
  ([rel. $L_2$ error], "l2"), ("tolerance", "l2_tol"), ("rel. period error", "period"),
  ("tolerance", "period_tol"), ("(11) describes (8)", "describes")))

#fig("averaged_vs_full")

== The regime maps and the atlas <maps>

The full model is mapped over $(lambda, A)$ at the paper's parameter sets and with a softening spring, each
map against the SN and Hopf loci of (11), the SMR threshold (45) and the full model's own folds and NS
points. The ledger counts on the uniform $n_lambda times n_A$ grid; the figures draw each map refined along its
boundaries, where neighbouring labels differ (a quadtree, checked against brute force in each map's busiest
window), to the resolution in the last column:

#records(D.maps, (("map", "name"), ("set", "set"), ($n_lambda$, "n_lam"), ($n_A$, "n_A"), ($lambda$, "lam"),
  ($A$, "A"), ("drawn", "drawn")))

#fig("regime_map_fig8_set")

#fig("regime_map_smr_set")

The bifurcation atlas of (11) draws the fold and Hopf curves with their criticality, and the codimension-two
points where the criticality changes:

#fig("atlas")

== Agreement with AUTO-07p <auto07p>

AUTO-07p computes #D.auto07p.n points again: #D.auto07p.pass agree within the tolerance, #D.auto07p.fail
disagree, and #D.auto07p.na are found by one program only. Grouped by system, parameter set and kind (the
largest relative difference of each group; every row is in `AUTO07P.md`):

#records(D.auto07p.groups, (("system", "system"), ("set", "set"), ("kind", "kind"), ("points", "n"),
  ("agree", "pass"), ("found by one only", "na"), ("largest rel. difference", "max", sci),
  ("tolerance", "tol", sci)))

The points found by one program only:
#for n in D.auto07p.notes [
  - #n.
]

= Reproducibility <reproducibility>

*Rebuild.* On a machine with Python and pip, one command installs the pinned environment and rebuilds every
figure; this article also needs the AUTO-07p stage (gfortran and bifpy), and `publish` copies it, with the
figures, the ledgers and the notebooks, into `docs/`:

```sh
python3 -m venv .venv && . .venv/bin/activate && pip install -r requirements.lock
pip install --no-deps -e . && snakemake -c2
apt-get install gfortran && pip install -e ".[validation]" && snakemake -c2 article
snakemake -c2 publish && sloshrom verify --published --all-stages
```

*Verify.* `sloshrom verify` rebuilds into a temporary directory and compares every output's sha256 with the
manifest; `sloshrom verify --published` checks the published copy (`docs/`, this article included)
against the build. The same inputs give byte-identical outputs: figures, ledgers, notebooks and this PDF.

*Environment.* Python #D.build.packages.python, with the pins of `requirements.lock`: NumPy
#D.build.packages.numpy, SciPy #D.build.packages.scipy, Numba #D.build.packages.numba, SymPy
#D.build.packages.sympy, Matplotlib #D.build.packages.matplotlib, pandas #D.build.packages.pandas, Snakemake
#D.build.packages.snakemake, papermill #D.build.packages.papermill and Typst #D.build.packages.typst @typst.
sloshrom #D.build.version, sources at commit #raw(D.build.commit).

*The manifest.* `paper_figures/MANIFEST.json` records, for each of its #D.manifest.n files, its sha256, the
notebook and the config sections that made it, and the software. The figures and ledgers, with their sha256 abbreviated:

#records(D.manifest.files, (("file", "path"), ("sha256", "sha256")))

*How to cite.* Cite the paper @farid-gendelman and this replication (`CITATION.cff`). Its metadata in the form
of ReScience C @rescience are in `metadata.yaml` beside this PDF. The paper's text gives no venue, year or DOI,
and none is supplied here from memory; the companion paper on strongly nonlinear sloshing is
@farid-gendelman-strong, and the response regimes it builds on are those of
@gendelman-starosvetsky-feldman @starosvetsky-gendelman.

#heading(numbering: none)[References] <references>

#bibliography("references.yml", title: none, style: "ieee")
