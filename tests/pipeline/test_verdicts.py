"""The verdict runner (sloshrom.pipeline.verdicts): every notebook's verdict cells executed again against the claim
table, in one kernel reset between notebooks, written all together with their HTML pages or not at all."""

import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from sloshrom.pipeline.verdicts import VerdictError, add_verdict, add_verdicts, main, render_html
from sloshrom.studies.claims import Claim
from sloshrom.studies.claims.table import claims_frame

VERDICT = "from sloshrom.studies.claims.table import verdict\n\nverdict(output_stem)"


@pytest.fixture(autouse=True)
def _kernel_or_skip():
    from jupyter_client.kernelspec import KernelSpecManager

    if "python3" not in KernelSpecManager().find_kernel_specs():
        pytest.skip("no python3 Jupyter kernel (ipykernel) in this environment")


def _table(tmp_path, *claims):
    path = tmp_path / "claims.csv"
    rows = [
        Claim(cid, "Fig. 8", f"statement {cid}", "check", "confirmed", f"evidence {cid}", figure, paper=paper)
        for cid, figure, paper in claims
    ]
    claims_frame(rows).to_csv(path, index=False)
    return path


def _notebook(path, verdict_source=VERDICT, tagged=True, stem="paper_figures/fig08", extra=""):
    """A notebook as a figure rule leaves it: parameters, a work cell with its output (the runner must not execute
    it again: it would fail), and the verdict cell, executed as In [7]."""
    nb = nbformat.v4.new_notebook(
        metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}}
    )
    params = nbformat.v4.new_code_cell(f'output_stem: str = "{stem}"{extra}', metadata={"tags": ["parameters"]})
    work = nbformat.v4.new_code_cell("x = 1 / 0  # a cell the runner must not execute again")
    work.outputs = [nbformat.v4.new_output("stream", name="stdout", text="made by the figure rule\n")]
    last = nbformat.v4.new_code_cell(
        verdict_source, metadata={"tags": ["verdict"] if tagged else []}, execution_count=7
    )
    nb.cells = [nbformat.v4.new_markdown_cell("# test"), params, work, last]
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return Path(path)


def _shown(nb, cell=3):
    return [o for o in nb.cells[cell].outputs if o["output_type"] in ("display_data", "execute_result")]


def test_add_verdict_executes_only_the_verdict_cell(tmp_path):
    table = _table(tmp_path, ("T1", "paper_figures/fig08.png", "0.268"))
    src = _notebook(tmp_path / "in.ipynb")
    out = tmp_path / "out" / "final.ipynb"
    add_verdict(src, table, out)
    nb = nbformat.read(out, as_version=4)
    assert nb.cells[2].outputs[0]["text"] == "made by the figure rule\n"  # kept, not executed again
    (shown,) = _shown(nb)
    assert shown["metadata"]["sloshrom"] == {"verdict": "table", "figure": "fig08"}
    assert "T1" in shown["data"]["text/html"] and "0.268" in shown["data"]["text/markdown"]
    assert shown["execution_count"] == 7  # the cell's own In [7], not the kernel's count (3)

    with pytest.raises(FileNotFoundError, match="nope.csv"):
        add_verdict(src, tmp_path / "nope.csv", tmp_path / "x.ipynb")
    with pytest.raises(VerdictError, match="no code cell tagged 'verdict'"):
        add_verdict(_notebook(tmp_path / "untagged.ipynb", "1", tagged=False), table, tmp_path / "x.ipynb")
    with pytest.raises(VerdictError, match="the verdict cell 3 failed: NameError"):
        add_verdict(_notebook(tmp_path / "bad.ipynb", "verdict(output_stem)"), table, tmp_path / "x.ipynb")
    with pytest.raises(VerdictError, match="shows no verdict table"):
        add_verdict(_notebook(tmp_path / "silent.ipynb", "print('no table')"), table, tmp_path / "x.ipynb")
    assert not (tmp_path / "x.ipynb").exists() and not list(tmp_path.glob(".x.ipynb.*"))
    shutil.rmtree(tmp_path / "out")


def test_one_kernel_serves_every_notebook_and_is_reset_between_them(tmp_path):
    table = _table(tmp_path, ("T1", "paper_figures/fig08.png", "0.268"), ("T2", "paper_figures/fig04.png", "0.577"))
    a = _notebook(tmp_path / "ex" / "a.ipynb", stem="paper_figures/fig08", extra="\nonly_in_a = 1")
    b = _notebook(tmp_path / "ex" / "b.ipynb", stem="paper_figures/fig04")
    jobs = [
        (a, tmp_path / "out" / "a.ipynb", tmp_path / "out" / "a.html"),
        (b, tmp_path / "out" / "b.ipynb", tmp_path / "out" / "b.html"),
    ]
    add_verdicts(jobs, table)
    for (_, out, html), cid, other in zip(jobs, ("T1", "T2"), ("T2", "T1")):
        (shown,) = _shown(nbformat.read(out, as_version=4))  # each notebook its own figure's rows
        assert cid in shown["data"]["text/html"] and other not in shown["data"]["text/html"]
        assert f"<td>{cid}</td>" in html.read_text()
    # a name set by notebook a's parameters is gone when b's verdict cell runs: no notebook sees another's
    leak = _notebook(tmp_path / "ex" / "leak.ipynb", "print(only_in_a)\n" + VERDICT, stem="paper_figures/fig04")
    with pytest.raises(VerdictError, match=r"leak.ipynb: the verdict cell 3 failed: NameError: name 'only_in_a'"):
        add_verdicts(
            [
                (a, tmp_path / "new" / "a.ipynb", tmp_path / "new" / "a.html"),
                (leak, tmp_path / "new" / "leak.ipynb", None),
            ],
            table,
        )
    # ... and nothing was written, not even notebook a's verdict, which had succeeded
    assert not (tmp_path / "new").exists() or not list((tmp_path / "new").iterdir())


def test_the_html_page_is_what_jupyter_nbconvert_makes(tmp_path):
    """The page rendered in-process is byte for byte the one of the command line (``jupyter nbconvert --to html``),
    which the rule ran for every notebook before."""
    table = _table(tmp_path, ("T1", "paper_figures/fig08.png", "0.268"))
    out, html = tmp_path / "out" / "fig08_x.ipynb", tmp_path / "out" / "fig08_x.html"
    add_verdicts([(_notebook(tmp_path / "in.ipynb"), out, html)], table)
    subprocess.run(
        [
            sys.executable,
            "-m",
            "nbconvert",
            "--to",
            "html",
            "--log-level",
            "WARN",
            "--output-dir",
            str(tmp_path / "cli"),
            "--output",
            "fig08_x.html",
            str(out),
        ],
        check=True,
    )
    assert html.read_bytes() == (tmp_path / "cli" / "fig08_x.html").read_bytes()
    assert render_html(nbformat.read(out, as_version=4), "fig08_x") == html.read_text()


def test_the_command_writes_every_notebook_and_page_and_reports_a_failure(tmp_path, capsys):
    table = _table(tmp_path, ("T1", "paper_figures/fig08.png", "0.268"))
    _notebook(tmp_path / "ex" / "n1.ipynb")
    _notebook(tmp_path / "ex" / "n2.ipynb", stem="paper_figures/fig99")  # CLAIMS.md has no row on fig99
    args = ["--claims", str(table), "--executed", str(tmp_path / "ex"), "--output-dir", str(tmp_path / "out")]
    assert main([*args, "n1", "n2"]) == 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["n1.html", "n1.ipynb", "n2.html", "n2.ipynb"]
    (shown,) = _shown(nbformat.read(tmp_path / "out" / "n2.ipynb", as_version=4))
    assert shown["metadata"]["sloshrom"]["verdict"] == "none"
    _notebook(tmp_path / "ex" / "n3.ipynb", "print('no table')")
    assert main([*args, "n3"]) == 1
    assert "n3.ipynb: the verdict cell 3 shows no verdict table" in capsys.readouterr().err
    assert not (tmp_path / "out" / "n3.ipynb").exists()
