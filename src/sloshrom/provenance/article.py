"""The replication article (``article/``, Typst): the data it reads, its metadata, and its compilation.

Usage (what the rules ``article_data`` and ``article`` of workflow/rules/article.smk run)::

    python -m sloshrom.provenance.article --data '<spec json>' --output results/article/data.json
    python -m sloshrom.provenance.article --compile article/article.typ --pdf results/article/article.pdf \\
        --pages results/article/pages --metadata-source article/metadata.yaml \\
        --metadata results/article/metadata.yaml --data-file results/article/data.json

The article types no number. Every number, table and verdict it shows is in ``results/article/data.json``
(:func:`article_data`), which this module writes from the workflow's results: the claim table
(``results/claims.csv``, read through :func:`sloshrom.studies.claims.table.read_claims`, the interface of the
ledger; the sentences and tables by cause are :mod:`sloshrom.studies.claims.render`'s, the same words as
CLAIMS.md), the thresholds (``results/regimes/thresholds.json``), the errata as records
(``results/errata.json``, written with ERRATA.md), the AUTO-07p table, the averaged-versus-full summary, the
manifest's file hashes, the config sections it describes, and the pinned environment (``requirements.lock``).
The Typst source reads that file with ``json()`` and the figures from ``paper_figures/``; the numeric-literal
test (tests/provenance/test_article.py) holds its prose to that.

The title's prefix is computed (:func:`title_prefix`): ReScience C's ``[Re]`` for a replication that
reproduces the paper's results, ``[¬Re]`` for one that does not. The rule: ``[Re]`` when no statement of the
paper is refuted for a cause other than a misprint (a misprint is the paper's typing, which the derivation
corrects, not a result that fails); otherwise ``[¬Re]``, and the article names the rows that decide it.

The PDF is byte-reproducible: Typst's embedded fonts only (no system font can change the layout), no date
(``set document(date: none)`` in the template), and the commit shown is that of the article's sources
(:func:`source_commit`: the last commit that changed anything outside ``docs/``), which a later commit of the
published copy does not change. One page image per section (:data:`SECTIONS`) is rendered by Typst itself
(PNG, :data:`PAGE_PPI`), for the published copy.
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

if TYPE_CHECKING:  # the claim table's type, for the annotations only (pandas is imported where it is read)
    import pandas as pd

__all__ = [
    "SECTIONS",
    "PAGE_PPI",
    "RE",
    "NOT_RE",
    "title_prefix",
    "source_commit",
    "locked_versions",
    "article_data",
    "article_metadata",
    "compile_article",
    "section_pages",
    "main",
]

#: the article's sections, by the Typst label of their heading (``= Title <sec:label>``), in order; one page
#: image each (the page on which the section starts) goes to the published copy
SECTIONS = (
    "abstract",
    "model",
    "methods",
    "figures",
    "tank",
    "thresholds",
    "errata",
    "ledger",
    "full-model",
    "maps",
    "auto07p",
    "reproducibility",
    "references",
)
#: resolution of the page images (pixels per inch): legible on screen, ~100 kB a page
PAGE_PPI = 72

RE, NOT_RE = "[Re]", "[¬Re]"

#: the packages whose pinned version the article names (requirements.lock)
KEY_PACKAGES = ("numpy", "scipy", "numba", "sympy", "matplotlib", "pandas", "snakemake", "papermill", "typst")


# ----------------------------------------------------------------------------------------------- the verdict


def title_prefix(claims: pd.DataFrame) -> dict:
    """ReScience's prefix from the claim table (:func:`~sloshrom.studies.claims.table.read_claims`):
    ``{"prefix", "rule", "deciding"}``. ``[Re]`` when no statement of the paper (kind ``paper``) is refuted for a
    cause other than ``misprint``; else ``[¬Re]``. ``deciding``: the ids of the rows that make it ``[¬Re]``
    (none for ``[Re]``)."""
    paper = claims[claims["kind"] == "paper"]
    deciding = paper[(paper["verdict"] == "refuted") & (paper["cause"] != "misprint")]
    return {
        "prefix": NOT_RE if len(deciding) else RE,
        "rule": "[Re] when no statement of the paper is refuted for a cause other than a misprint of the paper; "
        "otherwise [¬Re]",
        "deciding": list(deciding["id"]),
    }


# ----------------------------------------------------------------------------------------------- provenance


def source_commit(root) -> dict:
    """The commit of the article's sources: the last commit that changed anything outside ``docs/`` (so a commit
    of the published copy alone does not change it), and whether the working tree differs from it there.
    The commit reads "none (not a git checkout)" outside a git checkout."""
    root = Path(root)

    def git(*args):
        return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True)

    rev = git("rev-list", "-1", "HEAD", "--", ".", ":!docs")
    if rev.returncode or not rev.stdout.strip():
        return {"commit": "none (not a git checkout)", "short": "none (not a git checkout)", "dirty": False}
    commit = rev.stdout.strip()
    dirty = bool(git("status", "--porcelain", "--untracked-files=no", "--", ".", ":!docs").stdout.strip())
    if git("rev-parse", "--is-shallow-repository").stdout.strip() == "true":
        # the history before the clone's depth is missing: the last commit outside docs/ may lie beyond it, so
        # the one found is marked (`git fetch --unshallow` gives the true one; CI unshallows before building)
        return {"commit": f"{commit} (shallow clone)", "short": f"{commit[:12]} (shallow clone)", "dirty": dirty}
    return {"commit": commit, "short": commit[:12], "dirty": dirty}


def locked_versions(lock_text: str, names=KEY_PACKAGES) -> dict:
    """``{package: version}`` of ``names`` as ``requirements.lock`` pins them, and the Python it is made for
    (key ``python``, from its header ``... with Python 3.11``). A name the lock does not pin is an error."""
    pins = dict(re.findall(r"(?m)^([A-Za-z0-9_.-]+)==([^\s\\]+)", lock_text))
    pins = {k.lower(): v for k, v in pins.items()}
    missing = [n for n in names if n.lower() not in pins]
    if missing:
        raise ValueError(f"requirements.lock pins no {missing}: the article names their versions")
    py = re.search(r"with Python (\d+\.\d+)", lock_text)
    return {"python": py.group(1) if py else "unknown", **{n: pins[n.lower()] for n in names}}


# ----------------------------------------------------------------------------------------------- the data


def _f(x, spec: str) -> str:
    """One number as the article prints it; a missing one as an em dash (never 'nan')."""
    try:
        x = float(x)
    except (TypeError, ValueError):
        return "—"
    return "—" if x != x else format(x, spec)


def _sci(x) -> str:
    """A relative difference or tolerance, ``3.3e-09`` (the template's ``sci`` typesets it as 3.3 × 10⁻⁹)."""
    return _f(x, ".1e")


def _plain(text: str) -> str:
    """A caption's title without the Markdown of the report's captions (escaped bars, code quotes)."""
    return text.replace("\\|", "|").replace("``", "").replace("`", "")


#: the columns of the claim table the article shows
CLAIM_FIELDS = ("id", "kind", "where", "statement", "verdict", "cause", "evidence", "why", "sensitivity")


def _claim_rows(claims: pd.DataFrame) -> list[dict]:
    return claims[list(CLAIM_FIELDS)].to_dict("records")


def _ledger(claims: pd.DataFrame) -> dict:
    from ..studies.claims.render import counts_text, summary_sentence
    from ..studies.claims.tolerances import CAUSES

    rows = list(claims.itertuples(index=False))
    out = {"sentence": summary_sentence(r for r in rows if r.kind == "paper")}
    for kind in ("paper", "beyond"):
        mine = [r for r in rows if r.kind == kind]
        bad = [r for r in mine if r.verdict == "refuted"]
        out[kind] = {
            "n": str(len(mine)),
            "text": counts_text(mine),
            "causes": [
                {"cause": c, "meaning": m, "ids": ", ".join(ids), "n": str(len(ids))}
                for c, m in CAUSES.items()
                if (ids := [r.id for r in bad if r.cause == c])
            ],
        }
    return out


def _thresholds(claims: pd.DataFrame, th: dict) -> list[dict]:
    """The three quoted thresholds: the paper's value, the closed form and the numerical route on (11), and the
    verdict of their row (T1, T2, T3 of the ledger)."""
    rows = claims.set_index("id")
    spec = (
        ("T1", "λ_cr,H", "(25)", th["lambda_hopf"]["closed"], th["lambda_hopf"]["numerical_11"]),
        ("T2", "λ_cr,SN", "(17)", th["lambda_sn"]["closed"], th["lambda_sn"]["numerical_11"]),
        ("T3", "A_cr,SMR", "(45)", th["a_smr"]["closed"], th["a_smr"]["numerical"]),
    )
    return [
        {
            "id": cid,
            "symbol": sym,
            "eq": eq,
            "paper": rows.loc[cid, "paper"],
            "closed": _f(closed, ".6f"),
            "numerical": _f(num, ".6f"),
            "difference": _sci(abs(float(closed) - float(num))),
            "verdict": rows.loc[cid, "verdict"],
        }
        for cid, sym, eq, closed, num in spec
    ]


def _full_vs_averaged(th: dict, avf: pd.DataFrame) -> dict:
    def critical(key, name, eq):
        d = th[key]
        rel = abs(d["full_model"] - d["closed"]) / d["closed"]
        return {
            "name": name,
            "eq": eq,
            "averaged": _f(d["closed"], ".4f"),
            "full": _f(d["full_model"], ".4f"),
            "bisection": _f(d["full_model_bisection"], ".4f"),
            "relative": _f(100 * rel, ".1f"),
        }

    cases = [
        {
            "case": r.case,
            "l2": _f(r.rel_l2_error, ".3f"),
            "period": _f(r.mod_period_error, ".3f"),
            "transient": _f(r.transient_periods, ".0f"),
            "l2_tol": _f(r.l2_tol, "g"),
            "period_tol": _f(r.period_tol, "g"),
            "describes": "yes" if str(r.describes) == "True" else "no",
        }
        for r in avf.itertuples(index=False)
    ]
    return {
        "critical": [
            critical("lambda_hopf", "λ_cr,H, Fig. 6/8 set", "(25)"),
            critical("lambda_hopf_smr_set", "λ_cr,H, SMR set", "(25)"),
            critical("lambda_sn", "λ_cr,SN, Fig. 6/8 set", "(17)"),
        ],
        "xtol": _f(th["xtol_full_model"], "g"),
        "cases": cases,
        "n_describes": str(sum(c["describes"] == "yes" for c in cases)),
        "n_cases": str(len(cases)),
    }


def _auto07p(auto: pd.DataFrame) -> dict:
    groups = []
    for (system, pset, kind), g in auto.groupby(["system", "parameter_set", "kind"], sort=False):
        groups.append(
            {
                "system": "(11)" if system == "averaged" else "(5)",
                "set": pset,
                "kind": kind,
                "n": str(len(g)),
                "pass": str(int((g["verdict"] == "pass").sum())),
                "na": str(int(g["verdict"].isna().sum())),
                "max": _sci(g["rel_diff"].max()),
                "tol": _sci(g["tolerance"].max()),
            }
        )
    v = auto["verdict"]
    return {
        "n": str(len(auto)),
        "pass": str(int((v == "pass").sum())),
        "fail": str(int((v == "fail").sum())),
        "na": str(int(v.isna().sum())),
        "groups": groups,
        "notes": sorted({str(n) for n in auto.loc[v.isna(), "note"].dropna()}),
    }


def _errata(errata: dict) -> dict:
    changes = [e for e in errata["errata"] if e["verdict"] == "misprint that changes a result"]
    return {
        "verdicts": [{"verdict": k, "n": str(n)} for k, n in errata["verdicts"].items() if n],
        "n_errata": str(len(errata["errata"])),
        "n_rows": str(sum(errata["verdicts"].values())),
        "changes": changes,
        "n_changes": str(len(changes)),
        "others": [
            {"number": e["number"], "eq": e["eq"], "verdict": e["verdict"]}
            for e in errata["errata"]
            if e["verdict"] != "misprint that changes a result"
        ],
    }


def _figures(spec: dict, claims: pd.DataFrame, config: dict) -> list[dict]:
    from ..studies.claims.table import figure_sentence, verdict_frame
    from .captions import caption_title, render_caption

    keys = claims["figures"].str.split()
    out = []
    for f in spec["figures"]:
        n = f["name"]
        rows = claims[keys.apply(lambda ks, n=n: n in ks)]
        caption = render_caption(Path(f["caption"]).read_text(encoding="utf-8"), config, f.get("wildcards"))
        out.append(
            {
                "name": n,
                "title": _plain(caption_title(caption, n)),
                "category": f["category"],
                "file": "/" + f["pdf"],
                "sentence": figure_sentence(verdict_frame(rows)) if len(rows) else "no claim of the ledger is on it",
                "ids": ", ".join(rows["id"]),
            }
        )
    return out


def _manifest(manifest: dict) -> dict:
    files = manifest["files"]
    return {
        "n": str(len(files)),
        "files": [
            {"path": p, "sha256": e["sha256"][:16]} for p, e in sorted(files.items()) if p.endswith((".png", ".md"))
        ],
    }


def _parameter_sets(cfg: dict) -> list[dict]:
    return [
        {
            "name": name,
            **{k: _f(p[k], ".4g") for k in ("eps", "sigma", "beta", "k")},
        }
        for name, p in cfg["parameter_sets"].items()
    ]


def _maps(cfg: dict) -> list[dict]:
    from ..numerics.quadtree import fine_shape

    return [
        {
            "name": name,
            "set": m["parameter_set"],
            "n_lam": str(m["n_lam"]),
            "n_A": str(m["n_A"]),
            "lam": f"[{_f(m['lam_min'], 'g')}, {_f(m['lam_max'], 'g')}]",
            "A": f"[{_f(m['A_min'], 'g')}, {_f(m['A_max'], 'g')}]",
            # the drawn map's effective resolution (sloshrom.studies.refined_maps): (n - 1) 2^L + 1 per axis
            "drawn": "{} × {}".format(*fine_shape((m["n_lam"], m["n_A"]), m["refine_levels"])),
        }
        for name, m in cfg["regimes"]["maps"].items()
    ]


def _methods(cfg: dict) -> dict:
    r = cfg["regimes"]
    return {
        "steps_per_period": str(r["steps_per_period"]),
        "transient": str(r["horizon"]["transient"]),
        "window": str(r["horizon"]["window"]),
        "n_random": str(r["initial_states"]["n_random"]),
        "smr_depth": _f(r["thresholds"]["smr_depth"], "g"),
        "periodic_depth": _f(r["thresholds"]["periodic_depth"], "g"),
        "chaos_lle": _f(r["thresholds"]["chaos_lle"], "g"),
    }


def article_data(spec: dict, root=".") -> dict:
    """Everything the article shows, as text (numbers formatted here, once), from the files ``spec`` names
    (``claims``, ``thresholds``, ``errata``, ``auto07p``, ``averaged_vs_full``, ``manifest``, ``lock``,
    ``metadata``), the gallery's figure list ``spec["figures"]`` and the config sections ``spec["config"]``
    (``parameter_sets``, ``regimes``). ``root``: the checkout (for the commit of the sources)."""
    import pandas as pd

    from ..studies.claims.table import read_claims

    root = Path(root)
    claims = read_claims(root / spec["claims"])
    th = json.loads((root / spec["thresholds"]).read_text(encoding="utf-8"))
    errata = json.loads((root / spec["errata"]).read_text(encoding="utf-8"))
    auto = pd.read_csv(root / spec["auto07p"])
    avf = pd.read_csv(root / spec["averaged_vs_full"])
    manifest = json.loads((root / spec["manifest"]).read_text(encoding="utf-8"))
    meta = yaml.safe_load((root / spec["metadata"]).read_text(encoding="utf-8"))
    cfg = spec["config"]
    prefix = title_prefix(claims)
    rows = _claim_rows(claims)
    return {
        "title": {**prefix, "title": f"{prefix['prefix']} {meta['title']}"},
        "build": {
            **source_commit(root),
            "version": manifest["software"]["version"],
            "packages": locked_versions((root / spec["lock"]).read_text(encoding="utf-8")),
        },
        "ledger": _ledger(claims),
        "claims": rows,
        "thresholds": _thresholds(claims, th),
        "full_vs_averaged": _full_vs_averaged(th, avf),
        "errata": _errata(errata),
        "auto07p": _auto07p(auto),
        "figures": _figures(spec, claims, spec["report_config"]),
        "manifest": _manifest(manifest),
        "parameter_sets": _parameter_sets(cfg),
        "maps": _maps(cfg),
        "methods": _methods(cfg),
        "inputs": spec,
    }


def article_metadata(source: dict, data: dict) -> dict:
    """ReScience C's ``metadata.yaml``: the hand-written fields of ``article/metadata.yaml`` with the computed
    title (its prefix, :func:`title_prefix`) and the code's commit filled in."""
    meta = dict(source)
    meta["title"] = data["title"]["title"]
    code = [dict(c) for c in meta.get("code", [])]
    for c in code:
        c["commit"] = data["build"]["commit"]
    meta["code"] = code
    return meta


# ----------------------------------------------------------------------------------------------- the PDF


def section_pages(source, root) -> dict[str, int]:
    """The page on which each section of :data:`SECTIONS` starts: ``{label: page}``, from the metadata the
    template places at each heading (``<section-page>``). A section missing from the source is an error."""
    import typst

    found = json.loads(
        typst.query(str(source), "<section-page>", field="value", root=str(root), ignore_system_fonts=True)
    )
    pages = {v["label"]: int(v["page"]) for v in found}
    missing = [s for s in SECTIONS if s not in pages]
    if missing:
        raise ValueError(f"{source} has no section(s) {missing} (sloshrom.provenance.article.SECTIONS)")
    return {s: pages[s] for s in SECTIONS}


def compile_article(source, pdf, pages_dir, root=".") -> list[Path]:
    """Typeset ``source`` to ``pdf`` with Typst's embedded fonts only, and write the page on which each section
    starts as ``pages_dir/<section>.png``; returns the page images."""
    import tempfile

    import typst

    root, pdf, pages_dir = Path(root), Path(pdf), Path(pages_dir)
    pdf.parent.mkdir(parents=True, exist_ok=True)
    pages_dir.mkdir(parents=True, exist_ok=True)
    data = typst.compile(str(source), root=str(root), ignore_system_fonts=True)
    tmp = pdf.with_name(pdf.name + ".tmp")
    tmp.write_bytes(data)
    tmp.replace(pdf)
    wanted = section_pages(source, root)
    out = []
    with tempfile.TemporaryDirectory() as d:
        typst.compile(
            str(source),
            output=str(Path(d) / "page-{0p}.png"),
            format="png",
            ppi=PAGE_PPI,
            root=str(root),
            ignore_system_fonts=True,
        )
        images = sorted(Path(d).glob("page-*.png"))
        for label, page in wanted.items():
            target = pages_dir / f"{label}.png"
            target.write_bytes(images[page - 1].read_bytes())
            out.append(target)
    for stale in set(pages_dir.glob("*.png")) - set(out):
        stale.unlink()
    return out


# ----------------------------------------------------------------------------------------------- command line


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="JSON spec of the article's inputs (rule article_data)")
    ap.add_argument("--output", type=Path, help="where the data goes (results/article/data.json)")
    ap.add_argument("--compile", type=Path, help="the article's Typst source (rule article)")
    ap.add_argument("--pdf", type=Path)
    ap.add_argument("--pages", type=Path, help="folder of the section page images")
    ap.add_argument("--data-file", type=Path, help="the data the article read (for its metadata)")
    ap.add_argument("--metadata-source", type=Path, help="article/metadata.yaml")
    ap.add_argument("--metadata", type=Path, help="the metadata with the computed title")
    a = ap.parse_args(argv)
    from ..pipeline.jobs import write_result  # the workflow's one atomic write

    if a.data:
        data = article_data(json.loads(a.data))
        write_result(json.dumps(data, indent=1, ensure_ascii=False, sort_keys=True) + "\n", a.output)
        print(f"wrote {a.output}: {data['title']['title']}", file=sys.stderr)
    if a.compile:
        pages = compile_article(a.compile, a.pdf, a.pages)
        data = json.loads(a.data_file.read_text(encoding="utf-8"))
        meta = article_metadata(yaml.safe_load(a.metadata_source.read_text(encoding="utf-8")), data)
        write_result(yaml.safe_dump(meta, sort_keys=False, allow_unicode=True, width=100), a.metadata)
        print(f"wrote {a.pdf} and {len(pages)} page images in {a.pages}", file=sys.stderr)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
