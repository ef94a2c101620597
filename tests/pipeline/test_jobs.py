"""sloshrom.pipeline.jobs: the registry, the runner (one result per output, atomic writes) and the CLI."""

from __future__ import annotations

import json
import os
import textwrap
from pathlib import Path

import pandas as pd
import pytest

from sloshrom.pipeline import jobs

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def fake_jobs(tmp_path, monkeypatch):
    """Jobs of a throw-away module: three results (DataFrame, dict, str), one result, a failing job."""
    (tmp_path / "fake_jobs_mod.py").write_text(
        textwrap.dedent("""
        import numpy as np
        import pandas as pd

        def three(prm, inputs):
            df = pd.DataFrame({"x": [0.1, 1 / 3], "n": [1, 2]})
            return df, {"b": np.float64(prm["v"]), "a": np.int64(2), "ok": np.bool_(True), "inputs": inputs}, "text\\n"

        def one(prm, inputs):
            return {"v": prm["v"]}

        def fails(prm, inputs):
            raise RuntimeError("the computation failed")
    """)
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setitem(jobs.JOBS, "three", jobs.Job("fake_jobs_mod:three"))
    monkeypatch.setitem(jobs.JOBS, "one", jobs.Job("fake_jobs_mod:one"))
    monkeypatch.setitem(jobs.JOBS, "fails", jobs.Job("fake_jobs_mod:fails"))
    return tmp_path


def test_run_writes_one_result_per_output(fake_jobs):
    out = [fake_jobs / "o" / "a.csv", fake_jobs / "o" / "b.json", fake_jobs / "o" / "c.txt"]
    jobs.run("three", {"v": 0.5}, ["in1", "in2"], [str(p) for p in out])
    assert out[0].read_text() == "x,n\n0.1,1\n0.3333333333333333,2\n"
    assert json.loads(out[1].read_text()) == {"a": 2, "b": 0.5, "ok": True, "inputs": ["in1", "in2"]}
    assert out[1].read_text().startswith('{\n "a": 2')  # sorted keys, indent 1
    assert out[2].read_text() == "text\n"
    assert not [p for p in (fake_jobs / "o").iterdir() if p.suffix == ".tmp"]


@pytest.mark.parametrize("job, outputs", [("three", 2), ("three", 4), ("one", 2)])
def test_a_wrong_number_of_results_writes_nothing(fake_jobs, job, outputs):
    paths = [str(fake_jobs / f"out{i}.json") for i in range(outputs)]
    with pytest.raises(ValueError, match=f"job {job} returned [0-9]+ results for {outputs} outputs"):
        jobs.run(job, {"v": 1.0}, [], paths)
    assert not any(Path(p).exists() for p in paths)


def test_write_is_atomic(tmp_path, monkeypatch):
    target = tmp_path / "r.csv"
    target.write_text("old\n")

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        jobs.write_result(pd.DataFrame({"x": [1]}), target)
    assert target.read_text() == "old\n"  # the old file is intact, no partial new one
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv"]  # and no temporary file is left


def test_a_failing_job_leaves_no_output(fake_jobs):
    path = fake_jobs / "never.json"
    with pytest.raises(RuntimeError, match="the computation failed"):
        jobs.run("fails", {}, [], [str(path)])
    assert not path.exists()


def test_a_result_of_another_type_is_refused(tmp_path):
    with pytest.raises(TypeError, match="need a DataFrame, dict or str"):
        jobs.write_result(3.0, tmp_path / "x.txt")
    assert not list(tmp_path.iterdir())


def test_cli(fake_jobs):
    out = fake_jobs / "cli.json"
    jobs.main(["one", "--params", '{"v": 2.5}', "--outputs", str(out)])
    assert json.loads(out.read_text()) == {"v": 2.5}


def test_a_job_logs_its_seconds_inside_the_integration_kernels(fake_jobs, monkeypatch, caplog):
    """The last log line of a job adds the kernel clock's seconds (benchmarks/build.py's floor), per kernel."""
    from sloshrom.full import jit

    out = fake_jobs / "cli.json"
    monkeypatch.setattr(jit, "kernel_seconds", lambda: {})
    with caplog.at_level("INFO", logger="sloshrom.jobs"):
        jobs.main(["one", "--params", '{"v": 2.5}', "--outputs", str(out)])
    assert caplog.records[-1].getMessage().startswith("one done in ") and "kernels" not in caplog.text
    caplog.clear()
    monkeypatch.setattr(jit, "kernel_seconds", lambda: {"regimes._ensemble": 5.04, "simulation._rk4": 0.25})
    with caplog.at_level("INFO", logger="sloshrom.jobs"):
        jobs.main(["one", "--params", '{"v": 2.5}', "--outputs", str(out)])
    assert (
        caplog.records[-1]
        .getMessage()
        .endswith("; integration kernels 5.3 s (regimes._ensemble 5.0 s, simulation._rk4 0.2 s)")
    )


def test_unknown_job_names_the_known_ones():
    with pytest.raises(KeyError, match="unknown job 'nope'.*regime_map_tile"):
        jobs.job_function("nope")


def test_every_registered_job_resolves_to_a_library_function():
    for name, target in jobs.JOBS.items():
        module, _, func = target.function.partition(":")
        assert module.startswith("sloshrom.") and func, name
        assert callable(jobs.job_function(name)), name
        sources = jobs.job_sources(ROOT, name)
        assert "src/sloshrom/pipeline/jobs.py" in sources
        assert "src/sloshrom/" + module.split(".", 1)[1].replace(".", "/") + ".py" in sources, name


def test_job_sources_follow_the_job_module():
    conv = jobs.job_sources(ROOT, "regime_convergence")
    assert {
        "src/sloshrom/studies/convergence.py",
        "src/sloshrom/studies/regime_maps.py",
        "src/sloshrom/full/regimes.py",
    } <= set(conv)
    avf = jobs.job_sources(ROOT, "regime_averaged_vs_full")
    assert "src/sloshrom/studies/regime_maps.py" not in avf and "src/sloshrom/studies/regime_cases.py" in avf


def test_a_refused_value_ends_the_job_with_one_line_and_exit_2(monkeypatch, capsys):
    # e.g. a regime-map tile whose table cannot fit in memory (studies.regime_maps.TileCost): no traceback
    from sloshrom.model.params import ParameterError
    from sloshrom.pipeline import jobs

    def refuse(*args):
        raise ParameterError("map m tile 1/1: 4000000 points need about 9.9 GiB for the tile's table")

    monkeypatch.setattr(jobs, "run", refuse)
    with pytest.raises(SystemExit) as stop:
        jobs.main(["claims", "--params", "{}", "--outputs", "x.csv"])
    err = capsys.readouterr().err
    assert stop.value.code == 2
    assert err == "job claims refused: map m tile 1/1: 4000000 points need about 9.9 GiB for the tile's table\n"
