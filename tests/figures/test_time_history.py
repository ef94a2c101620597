"""Time histories of (5)/(8) and their slow evolution on the SIM plane (Figs. 10-13, 14d, 15c)."""

import numpy as np
import pytest

from sloshrom import ParameterError, a_smr_critical
from sloshrom.figures.plotting import series_frame
from sloshrom.figures.time_history import time_history, time_history_series

from conftest import FIG8, FIG13


def _stable_N(th):
    return sorted(f.N for f in th.fixed if f.stable)


def test_single_periodic_solution_is_reached_fig10():
    """lambda = 0.6 > lambda_SN,cr: from rest the envelope settles on the one fixed point of (11)."""
    th = time_history(FIG8.replace(lam=0.6), [0, 0, 0, 0], 600, 128, 16, 4)
    (N0,) = _stable_N(th)
    tail = th.N[-len(th.N) // 5 :]
    assert np.ptp(tail) < 1e-4  # steady: no modulation left
    # averaging (11) is accurate to O(eps) = 5 %; measured 0.05 %
    assert tail[-1] == pytest.approx(N0, rel=0.01)


def test_two_initial_conditions_end_on_the_two_stable_states_fig11():
    p = FIG8.replace(lam=0.4, A=1.62)
    a = time_history(p, [0, 0, 0, 0], 1000, 128, 16, 4)
    b = time_history(p, [0, 0, 0.5, 0], 1000, 128, 16, 4)
    lo, hi = _stable_N(a)
    assert a.N[-1] == pytest.approx(lo, rel=0.03) and b.N[-1] == pytest.approx(hi, rel=0.03)
    for th in (a, b):
        assert np.ptp(th.N[-400:]) < 1e-4


def test_strongly_modulated_response_fig13():
    assert FIG13.A > a_smr_critical(FIG13)
    th = time_history(FIG13, [0.29, -0.5, 0.9, -0.15], 400, 128, 16, 4)
    late = th.N[len(th.N) // 2 :]
    assert late.max() > 1.0 and late.min() < 0.2  # relaxation between the two stable branches of the SIM
    assert not any(f.stable for f in th.fixed)


def test_step_halving_does_not_move_the_result():
    coarse = time_history(FIG13, [0.29, -0.5, 0.9, -0.15], 200, 128, 16, 4)
    fine = time_history(FIG13, [0.29, -0.5, 0.9, -0.15], 200, 256, 16, 4)
    assert np.array_equal(coarse.tau, fine.tau)
    # RK4 error at h = 2 pi/128 over 200 periods of the SMR (sensitive: relaxation jumps) stays < 1e-3
    assert np.max(np.abs(coarse.N - fine.N)) < 1e-3
    assert np.max(np.abs(coarse.w - fine.w)) < 1e-3


def test_series_cover_both_panels_and_stay_in_the_drawn_window():
    th = time_history(FIG8.replace(lam=0.4, A=1.62), [0, 0, 0.5, 0], 200, 128, 16, 4)
    frame = series_frame(time_history_series(th, "b_"))
    assert set(frame["panel"]) == {"b_time", "b_sim"}
    sim = frame[frame["panel"] == "b_sim"]
    traj = sim[sim["series"] == "slow trajectory"]
    assert len(traj) == len(th.N) and len(frame[frame["series"] == "w"]) == len(th.w) == 200 * 16 + 1
    for name in ("SIM (31)", "SIM of (11)"):
        curve = sim[sim["series"] == name]
        assert curve["y"].max() <= 1.15 * max(traj["y"].max(), th.fixed_C4.max()) + 1e-12


def test_bad_subsampling():
    with pytest.raises(ParameterError, match="slow_samples_per_period"):
        time_history(FIG13, [0, 0, 0, 0], 10, 128, 16, 3)


# --- time_history_figure: the whole figure of a time-history notebook -------------------------------

from sloshrom.figures.plotting import read_figure_csv  # noqa: E402
from sloshrom.figures.time_history import time_history_figure  # noqa: E402

_SHORT = dict(periods=40, steps_per_period=128, samples_per_period=16, slow_samples_per_period=4)
_RUNS = {"a_": [0.29, -0.5, 0.9, -0.15], "b_": [0.0, 0.0, 0.5, 0.0]}


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    stem = tmp_path_factory.mktemp("fig") / "two_runs"
    return stem, time_history_figure(
        FIG13,
        _RUNS,
        title="test figure",
        output_stem=stem,
        dpi=200,
        labels={"a_": "(a) first", "b_": "(b) second"},
        **_SHORT,
    )


def test_figure_writes_png_pdf_and_csv(two_runs):
    stem, res = two_runs
    assert [p.name for p in res.paths] == ["two_runs.png", "two_runs.pdf", "two_runs.csv"]
    png, pdf, csv = res.paths
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and pdf.read_bytes()[:5] == b"%PDF-"
    assert csv.read_text().startswith(
        "# test figure; eps = 0.05, k = 1.3333333333333333, sigma = 0.0, beta = 1.0, lambda = 0.2, A = 0.3\n"
    )


def test_csv_holds_exactly_the_plotted_series(two_runs):
    stem, res = two_runs
    csv = read_figure_csv(res.paths[2])
    assert list(csv.columns) == ["panel", "series", "segment", "x", "y"]
    assert np.array_equal(csv[["x", "y"]].to_numpy(), res.frame[["x", "y"]].to_numpy())  # round-trip exact
    assert csv["panel"].unique().tolist() == ["a_time", "a_sim", "b_time", "b_sim"]
    # the fast time history of each run, every sample, and its envelope
    for pre, th in res.runs.items():
        w = csv[(csv["panel"] == pre + "time") & (csv["series"] == "w")]
        assert np.array_equal(w["x"], th.tau) and np.array_equal(w["y"], th.w)
        N = csv[(csv["panel"] == pre + "time") & (csv["series"] == "N")]
        assert np.array_equal(N["x"], th.t_slow) and np.array_equal(N["y"], th.N)
    # what the axes draw is the CSV, point for point: axes row-major, time panels above the SIM panels
    panels = ["a_time", "b_time", "a_sim", "b_sim"]
    for ax, panel in zip(res.figure.axes, panels):
        drawn = np.concatenate([line.get_xydata() for line in ax.lines])
        assert np.array_equal(drawn, csv.loc[csv["panel"] == panel, ["x", "y"]].to_numpy())
    assert [ax.get_title(loc="left") for ax in res.figure.axes[:2]] == ["(a) first", "(b) second"]


def test_preview_is_the_saved_png(two_runs):
    import matplotlib.pyplot as plt

    _, res = two_runs
    assert res.preview == res.paths.preview and res.preview.png == res.paths[0] and res.preview.dpi == 200
    assert res.preview._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    assert res.figure not in map(plt.figure, plt.get_fignums())  # not left open in pyplot


def test_summary_names_every_run_and_its_steady_states(two_runs):
    _, res = two_runs
    text = res.summary
    assert "run 'a_': y0 = (0.29, -0.5, 0.9, -0.15)" in text and "run 'b_': y0 = (0.0, 0.0, 0.5, 0.0)" in text
    assert text.count("(unstable)") == 2 * len(res.runs["a_"].fixed)  # no stable steady state at Fig. 13's set
    assert f"final {res.runs['b_'].N[-1]:.4f}" in text


def test_rebuild_is_byte_identical(two_runs, tmp_path):
    _, first = two_runs
    again = time_history_figure(
        FIG13,
        _RUNS,
        title="test figure",
        output_stem=tmp_path / "two_runs",
        dpi=200,
        labels={"a_": "(a) first", "b_": "(b) second"},
        **_SHORT,
    )
    for a, b in zip(first.paths, again.paths):
        assert a.read_bytes() == b.read_bytes(), a.name


@pytest.mark.parametrize(
    "change, message",
    [
        (dict(runs={"": [0.0, 0.0, 0.5]}), r"y0 of run '' = \[0.0, 0.0, 0.5\] is not allowed"),
        (dict(runs={"": [0.0, float("nan"), 0.5, 0.0]}), r"y0 of run '' = \[0.0, nan, 0.5, 0.0\]"),
        (dict(runs={}), r"runs = \{\} is not allowed"),
        (dict(labels={"c_": "(c)"}), r"labels = \{'c_': '\(c\)'\} is not allowed.*unknown: \['c_'\]"),
        (dict(dpi=100), r"dpi = 100 is not allowed: need an integer >= 200"),
        (dict(title=""), r"title = '' is not allowed"),
        (dict(p={"eps": 0.05}), r"p = \{'eps': 0.05\} is not allowed"),
        (dict(slow_samples_per_period=3), r"slow_samples_per_period = 3 is not allowed"),
    ],
)
def test_bad_parameters_name_the_value_and_write_nothing(tmp_path, change, message):
    kw = dict(p=FIG13, runs={"": [0.0, 0.0, 0.5, 0.0]}, title="t", output_stem=tmp_path / "f", dpi=200, **_SHORT)
    kw.update(change)
    with pytest.raises(ParameterError, match=message):
        time_history_figure(kw.pop("p"), kw.pop("runs"), **kw)
    assert list(tmp_path.iterdir()) == []
