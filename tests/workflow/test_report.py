"""`snakemake --report`: every figure with its caption, CLAIMS.md, ERRATA.md and every executed notebook,
opened in headless Chromium (Debian's `chromium`; CI installs it in .ci/run).

* The captions (workflow/report/*.rst) render with config.yaml as Snakemake renders them, as
  reStructuredText without a warning, and read as Markdown too (the gallery docs/README.md prints them).
* A miniature build: the workflow's own outputs, as `snakemake --summary` lists them, stood in for by
  small files (each figure a PNG of its own size; the ledgers rendered by the rule's own command), then
  `snakemake --report`. Chromium loads the report, decodes every embedded figure (each must have the size
  of its file: the figure is there and is that file), parses every embedded HTML page, shows one figure
  in the report's viewer and takes a screenshot. The expected sets come from the workflow's outputs, not
  from the report's settings: a figure left without report(...) fails the test.
* The checkout's own build, when there is one (CI runs it after `snakemake -c2`): the same checks on the
  real figures.
"""

from __future__ import annotations

import asyncio
import base64
import io
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import pytest
import yaml

from sloshrom.provenance.publish import markdown_html, render_caption

ROOT = Path(__file__).resolve().parents[2]
REPORT_DIR = ROOT / "workflow" / "report"
SNAKEMAKE = [sys.executable, "-m", "snakemake"]

#: the report's categories (report(..., category=...) in the rule files)
CATEGORIES = {"Paper figures", "Beyond the paper", "Errata", "Claims and errata", "Notebooks"}
#: the readable ledgers (rule report_ledgers)
LEDGERS = {"results/report/CLAIMS.html", "results/report/ERRATA.html"}
WINDOW = (1400, 1000)


def _config():
    return yaml.safe_load((ROOT / "config.yaml").read_text())


def _captions():
    """(caption file, wildcards) of every caption the report and the gallery render."""
    maps = _config()["regimes"]["maps"]
    for f in sorted(REPORT_DIR.glob("*.rst")):
        if f.name == "workflow.rst":
            continue
        for wc in [{"map": m} for m in maps] if f.name == "regime_map.rst" else [{}]:
            yield f, wc


@pytest.mark.parametrize(
    "caption, wildcards", list(_captions()), ids=[f"{f.stem}{'-' + w['map'] if w else ''}" for f, w in _captions()]
)
def test_caption_renders_with_the_config_as_rst_and_reads_as_markdown(caption, wildcards):
    from docutils.core import publish_parts

    text = render_caption(caption.read_text(encoding="utf-8"), _config(), wildcards)  # no unknown field
    assert text.startswith("**") and "None" not in text, text[:200]
    warnings = io.StringIO()
    publish_parts(
        text, writer="html", settings_overrides={"report_level": 2, "halt_level": 5, "warning_stream": warnings}
    )
    assert warnings.getvalue() == "", warnings.getvalue()
    # nothing that Markdown would print as markup: roles, directives, rst links, substitutions
    assert not re.search(r":\w+:`|^\.\. |`[^`]+`_|(?<![\\\w])\|\S", text, re.M), text


# ------------------------------------------------------------------ Chromium through the DevTools protocol


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    pytest.skip(
        "Chromium is not installed (Debian: `apt-get install -y chromium`; CI installs it in .ci/run): "
        "the report cannot be opened in a browser here"
    )


_INSPECT = r"""(async () => {
  const out = {};
  for (const [path, r] of Object.entries(results)) {
    const e = {mime: r.mime_type, caption: r.caption};
    if (r.mime_type.startsWith("image/")) {
      e.image = await new Promise(done => { const im = new Image();
        im.onload = () => done([im.naturalWidth, im.naturalHeight]); im.onerror = () => done(null);
        im.src = r.data_uri; });
    } else if (r.mime_type === "text/html") {
      const doc = new DOMParser().parseFromString(await (await fetch(r.data_uri)).text(), "text/html");
      e.html = {title: doc.title, tables: doc.querySelectorAll("table").length,
                text: doc.body ? doc.body.textContent : ""};
    }
    out[path] = e;
  }
  return {results: out, categories: Object.keys(categories)};
})()"""

_SHOW = r"""(async () => {
  if (!(%s in results)) return null;
  app.setView({content: "img", contentPath: results[%s].data_uri, resultPath: %s});
  await new Promise(done => setTimeout(done, 1000));
  return [...document.querySelectorAll("#app img")].filter(im => im.src.startsWith("data:image/png"))
    .map(im => [im.naturalWidth, im.naturalHeight, im.complete]);
})()"""


def _stop_group(proc) -> None:
    """Stop process ``proc`` and every process of its session (SIGTERM, then SIGKILL to what is left)."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            continue
        time.sleep(0.5)  # the helpers leave after the browser; what is left of the group gets SIGKILL


async def _devtools(report: Path, screenshot: Path, shown: str) -> dict:
    """Open ``report`` in headless Chromium; the report's results as Chromium decodes them (_INSPECT), the
    figure ``shown`` as the report's viewer displays it, and a screenshot of that view."""
    from tornado.websocket import websocket_connect

    # Chromium's helper processes (renderer, zygote, crash handler) can outlive the browser and still write
    # into the profile while it is removed ("Directory not empty: 'Default'"): the browser gets a session of its
    # own and the whole group is stopped before the profile goes
    with tempfile.TemporaryDirectory(ignore_cleanup_errors=True) as profile:
        proc = subprocess.Popen(
            [
                _chromium(),
                "--headless=new",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-dev-shm-usage",
                "--no-first-run",
                f"--user-data-dir={profile}",
                "--remote-debugging-port=0",
                f"--window-size={WINDOW[0]},{WINDOW[1]}",
                "about:blank",
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,
        )
        try:
            for line in proc.stderr:
                m = re.search(r"DevTools listening on ws://[^:]+:(\d+)/", line)
                if m:
                    break
            else:
                raise AssertionError(f"Chromium exited ({proc.wait()}) without opening the DevTools port")
            pages = json.loads(urllib.request.urlopen(f"http://127.0.0.1:{m.group(1)}/json/list").read())
            ws = await websocket_connect(
                next(p for p in pages if p["type"] == "page")["webSocketDebuggerUrl"], max_message_size=1 << 30
            )
            ids = iter(range(1, 1 << 30))

            async def call(method, **params):
                i = next(ids)
                await ws.write_message(json.dumps({"id": i, "method": method, "params": params}))
                while True:
                    msg = json.loads(await ws.read_message())
                    if msg.get("id") == i:
                        assert "error" not in msg, (method, msg["error"])
                        return msg["result"]

            async def evaluate(js):
                r = await call("Runtime.evaluate", expression=js, awaitPromise=True, returnByValue=True)
                assert "exceptionDetails" not in r, r["exceptionDetails"]
                return r["result"]["value"]

            await call("Page.enable")
            await call(
                "Emulation.setDeviceMetricsOverride",
                width=WINDOW[0],
                height=WINDOW[1],
                deviceScaleFactor=1,
                mobile=False,
            )
            await call("Page.navigate", url=report.resolve().as_uri())
            while json.loads(await ws.read_message()).get("method") != "Page.loadEventFired":
                pass
            found = await evaluate(_INSPECT)
            found["shown"] = await evaluate(_SHOW % ((json.dumps(shown),) * 3))
            screenshot.write_bytes(base64.b64decode((await call("Page.captureScreenshot", format="png"))["data"]))
            ws.close()
            return found
        finally:
            _stop_group(proc)


def _open_in_chromium(report: Path, screenshot: Path, shown: str) -> dict:
    _chromium()
    pytest.importorskip("tornado", reason="tornado (a Jupyter dependency, in requirements.lock) drives Chromium")
    return asyncio.run(asyncio.wait_for(_devtools(report, screenshot, shown), timeout=300))


def _check_report(found: dict, pngs: dict[str, tuple[int, int]], html: set[str], screenshot: Path, shown: str):
    """Every figure of ``pngs`` (path -> size) in the report, decoded at its size, with a caption; every HTML
    page of ``html`` in it and parsed; the categories; the figure ``shown`` displayed; a real screenshot."""
    from PIL import Image

    res = found["results"]
    images = {p: r for p, r in res.items() if r["mime"].startswith("image/")}
    assert set(images) == set(pngs), (
        f"missing {sorted(set(pngs) - set(images))}, extra {sorted(set(images) - set(pngs))}"
    )
    for p, r in images.items():
        assert r["image"] == list(pngs[p]), f"{p}: Chromium decoded {r['image']}, the file is {pngs[p]}"
        assert "<strong>" in r["caption"] and "system-message" not in r["caption"], (p, r["caption"][:300])
    pages = {p: r for p, r in res.items() if r["mime"] == "text/html"}
    assert set(pages) == html, f"missing {sorted(html - set(pages))}, extra {sorted(set(pages) - html)}"
    for p, r in pages.items():
        assert r["caption"] and r["html"]["text"].strip(), p
    for p in LEDGERS:
        assert pages[p]["html"]["tables"] >= 1 and pages[p]["html"]["title"] == Path(p).stem + ".md", p
    assert set(found["categories"]) == CATEGORIES
    assert found["shown"] and found["shown"][0] == [*pngs[shown], True], found["shown"]
    with Image.open(screenshot) as im:
        assert im.size == WINDOW
        lo, hi = zip(*im.convert("RGB").getextrema())
        assert max(hi) - min(lo) > 100  # not a blank page


# ------------------------------------------------------------------ the report of a miniature build

IGNORE = shutil.ignore_patterns(
    ".git",
    ".venv",
    "venv",
    ".snakemake",
    "results",
    "docs",
    "__pycache__",
    "*.egg-info",
    ".pytest_cache",
    ".hypothesis",
    "*.png",
    "*.pdf",
    "*.csv",
    "report.html",
    "MANIFEST.json",
    "CLAIMS.md",
    "ERRATA.md",
)


def _outputs(repo: Path) -> list[str]:
    """Every output file of the default target, as `snakemake --summary` lists them."""
    proc = subprocess.run([*SNAKEMAKE, "--summary", "--nolock"], cwd=repo, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("output_file\t"))
    return [line.split("\t")[0] for line in lines[start + 1 :] if "\t" in line]


def _stand_in(repo: Path, outputs: list[str]) -> dict[str, tuple[int, int]]:
    """A small file for every output: each PNG of a size of its own (returned), a titled HTML page per
    notebook, Markdown ledgers with a table; the ledgers' HTML made by the rule's own command."""
    from PIL import Image

    sizes = {}
    for i, rel in enumerate(sorted(outputs)):
        path = repo / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if rel.endswith(".png"):
            sizes[rel] = (120 + 7 * i, 80 + 3 * i)
            Image.new("RGB", sizes[rel], ((37 * i) % 256, 90, 200)).save(path)
        elif rel.endswith(".html"):
            path.write_text(f"<html><head><title>{path.stem}</title></head><body><p>{rel}</p></body></html>\n")
        elif rel.endswith(".md"):
            path.write_text(f"# {path.name}\n\n| # | verdict |\n|---|---|\n| T1 | **confirmed** |\n")
        else:
            path.write_text("stand-in\n")
    for md in ("CLAIMS", "ERRATA"):
        (repo / f"results/report/{md}.html").write_text(markdown_html((repo / f"{md}.md").read_text(), f"{md}.md"))
    return sizes


@pytest.fixture(scope="module")
def miniature(tmp_path_factory):
    repo = tmp_path_factory.mktemp("report") / "sloshrom"
    shutil.copytree(ROOT, repo, ignore=IGNORE, symlinks=True)
    outputs = _outputs(repo)
    sizes = _stand_in(repo, outputs)
    proc = subprocess.run([*SNAKEMAKE, "--report", "report.html", "--nolock"], cwd=repo, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return repo, outputs, sizes


@pytest.mark.slow
def test_report_holds_every_figure_the_ledgers_and_every_notebook(miniature, tmp_path):
    repo, outputs, sizes = miniature
    # what the workflow makes: every PNG (paper, atlas, regime maps, basins, averaged vs full, errata) and
    # every rendered notebook
    notebooks = {p for p in outputs if p.startswith("results/notebooks/") and p.endswith(".html")}
    assert len(sizes) >= 20 and len(notebooks) >= 20
    assert {
        "paper_figures/basins.png",
        "paper_figures/averaged_vs_full.png",
        "paper_figures/errata_comparison.png",
        "paper_figures/atlas.png",
        "paper_figures/regime_map_fig8_set.png",
    } <= set(sizes)
    shot = tmp_path / "report.png"
    found = _open_in_chromium(repo / "report.html", shot, "paper_figures/basins.png")
    _check_report(found, sizes, notebooks | LEDGERS, shot, "paper_figures/basins.png")
    # each page is the file of that name
    for p in notebooks:
        assert found["results"][p]["html"]["title"] == Path(p).stem
    assert "| T1 |" not in found["results"]["results/report/CLAIMS.html"]["html"]["text"]  # a table, not text


@pytest.mark.slow
def test_report_of_the_checkout_build(tmp_path):
    """The same checks on the checkout's own build, with the real figures (CI: after `snakemake -c2`)."""
    from PIL import Image

    if not (ROOT / "results" / "publish" / "index.json").is_file():
        pytest.skip(
            "no complete build in the checkout (results/publish/index.json is made last by "
            "`snakemake -c2`): the miniature build above covers the report"
        )
    outputs = _outputs(ROOT)
    missing = [p for p in outputs if not (ROOT / p).exists()]
    if missing:
        pytest.skip(f"the checkout's build is incomplete ({len(missing)} outputs missing, e.g. {missing[0]})")
    report = tmp_path / "report.html"
    proc = subprocess.run([*SNAKEMAKE, "--report", str(report), "--nolock"], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    pngs = {}
    for p in outputs:
        if p.endswith(".png"):
            with Image.open(ROOT / p) as im:
                pngs[p] = im.size
    notebooks = {p for p in outputs if p.startswith("results/notebooks/") and p.endswith(".html")}
    shot = tmp_path / "report.png"
    _check_report(
        _open_in_chromium(report, shot, "paper_figures/fig08.png"),
        pngs,
        notebooks | LEDGERS,
        shot,
        "paper_figures/fig08.png",
    )
