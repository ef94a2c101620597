# Stage "publish": the published copy of the canonical results (docs/) and the report's ledgers.
#
#   rule gallery          results/publish/README.md   the gallery page of docs/: every figure with its
#                                                     caption (workflow/report/), the claims on it with
#                                                     their verdicts (results/claims.csv), links to its notebook
#                         results/publish/index.json  what docs/ holds: docs path -> build path
#   rule report_ledgers   results/report/CLAIMS.html, ERRATA.html   the ledgers as HTML for the report
#   rule publish          docs/ (NOT part of `all`): `snakemake -c2 publish` copies what the index lists
#                         into docs/ and removes anything else there; the only rule writing outside
#                         paper_figures/ and results/. Refuses a build made with any config but
#                         config.yaml alone.
#
# The check: `python -m sloshrom.provenance.publish --check` (docs/ against the build, by sha256).
# Library: sloshrom.provenance.publish. Uses FIGURES (figures.smk), REG_MAPS (regimes_common.smk),
# module_shell, dependencies (common.smk); included last.

#: the gallery's library files (rule inputs: a change rewrites the gallery)
PUBLISH_SOURCES = dependencies.module_sources(ROOT, ["sloshrom.provenance.publish"])

#: every figure of the build, in the gallery's order: name, PNG, executed notebook (results/notebooks/
#: <notebook>.ipynb/.html), caption (the report's), its wildcards and the gallery section
PUBLISHED_FIGURES = [
    *(
        {
            "name": fig,
            "notebook": nb,
            "caption": f"workflow/report/{fig}.rst",
            "category": "Paper figures" if fig != "atlas" else "Beyond the paper",
        }
        for fig, nb in FIGURES.items()
    ),
    *(
        {
            "name": f"regime_map_{m}",
            "notebook": f"regime_map_{m}",
            "caption": "workflow/report/regime_map.rst",
            "wildcards": {"map": m},
            "category": "Beyond the paper",
        }
        for m in REG_MAPS
    ),
    *(
        {
            "name": nb,
            "notebook": nb,
            "caption": f"workflow/report/{nb}.rst",
            "category": "Beyond the paper",
        }
        for nb in ("basins", "averaged_vs_full")
    ),
    {
        "name": "errata_comparison",
        "notebook": "errata_comparison",
        "caption": "workflow/report/errata_comparison.rst",
        "category": "Errata",
    },
]
for _f in PUBLISHED_FIGURES:
    _f["png"] = f"paper_figures/{_f['name']}.png"
_PUBLISHED_NOTEBOOKS = list(dict.fromkeys(f["notebook"] for f in PUBLISHED_FIGURES))


rule gallery:
    input:
        library=PUBLISH_SOURCES,
        captions=sorted({f["caption"] for f in PUBLISHED_FIGURES}),
        figures=[f["png"] for f in PUBLISHED_FIGURES],
        # flagged here for the report (rules notebook_verdicts_*, notebooks.smk, make them)
        html=[
            report(
                f"results/notebooks/{nb}.html",
                caption="../report/notebook.rst",
                category="Notebooks",
            )
            for nb in _PUBLISHED_NOTEBOOKS
        ],
        executed=[f"results/notebooks/{nb}.ipynb" for nb in _PUBLISHED_NOTEBOOKS],
        ledgers=["CLAIMS.md", "ERRATA.md"],
        claims_table="results/claims.csv",
        manifest="paper_figures/MANIFEST.json",
    output:
        gallery="results/publish/README.md",
        index="results/publish/index.json",
    log:
        "results/logs/publish/gallery.log",
    conda:
        "../envs/sloshrom.yaml"
    params:
        spec=json.dumps(
            {
                "figures": PUBLISHED_FIGURES,
                "claims": "CLAIMS.md",
                "claims_table": "results/claims.csv",
                "errata": "ERRATA.md",
                "manifest": "paper_figures/MANIFEST.json",
                "config": config,
            },
            sort_keys=True,
        ),
    shell:
        module_shell("sloshrom.provenance.publish", "--gallery {params.spec:q}")


rule report_ledgers:
    input:
        library=PUBLISH_SOURCES,
        claims="CLAIMS.md",
        errata="ERRATA.md",
    output:
        claims=report(
            "results/report/CLAIMS.html",
            caption="../report/claims.rst",
            category="Claims and errata",
        ),
        errata=report(
            "results/report/ERRATA.html",
            caption="../report/errata.rst",
            category="Claims and errata",
        ),
    log:
        "results/logs/publish/report_ledgers.log",
    conda:
        "../envs/sloshrom.yaml"
    shell:
        module_shell(
            "sloshrom.provenance.publish",
            "--html {input.claims:q} {output.claims:q} --html {input.errata:q} {output.errata:q}",
        )


ALL_TARGETS.extend(
    [
        "results/publish/README.md",
        "results/publish/index.json",
        "results/report/CLAIMS.html",
        "results/report/ERRATA.html",
    ]
)


# not in ALL_TARGETS: the only rule that writes outside paper_figures/ and results/
rule publish:
    input:
        rules.gallery.output,
    log:
        "results/logs/publish/publish.log",
    localrule: True
    conda:
        "../envs/sloshrom.yaml"
    shell:
        module_shell("sloshrom.provenance.publish", "--docs docs") + " && cat {log:q}"
