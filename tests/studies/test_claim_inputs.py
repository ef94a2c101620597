"""The sensitivity claim inputs (sloshrom.studies.claim_inputs): the regime labels of the regime maps re-decided
with the SMR and regularity thresholds scaled by 1 ∓ SENSITIVITY, and merged per point as the map stage merges."""

import numpy as np
import pandas as pd
import pytest

from sloshrom.full.regimes import RegimeThresholds
from sloshrom.studies import claim_inputs
from sloshrom.studies.claim_inputs import MAP_SENSITIVITY_COLUMNS, map_sensitivity, relabel, sensitivity_thresholds
from sloshrom.studies.regime_maps import read_tiles, summarize_points

#: the nominal thresholds (config regimes.thresholds): D_SMR = 0.25, slope ratio 2, period and peak cv 0.1
NOMINAL = RegimeThresholds()

#: a regular modulation (rule 3 passes at every factor) with depth D (D₁ = D₂ = D) and slope ratio s
REGULAR = {"cycles": 10.0, "period_cv": 0.01, "peak_cv": 0.01, "converged": False, "lle": -1e-4, "escaped": False}

#: trajectory -> (its statistics, its label at factors 0.8, 1, 1.2): each scaled threshold decides a label at
#: one factor, on each side of its nominal value (SMR: D ≥ D_SMR and slope ratio ≥ s_SMR; irregular: a cycle
#: cv above its limit), so a missing or inverted scaling of any of the four changes a label
TRAJECTORIES = {
    "depth_below": ({**REGULAR, "depth": 0.22, "slope_ratio": 2.1}, ("smr", "weak-qp", "weak-qp")),
    "depth_above": ({**REGULAR, "depth": 0.28, "slope_ratio": 2.5}, ("smr", "smr", "weak-qp")),
    "slope_below": ({**REGULAR, "depth": 0.4, "slope_ratio": 1.8}, ("smr", "weak-qp", "weak-qp")),
    "slope_above": ({**REGULAR, "depth": 0.4, "slope_ratio": 2.2}, ("smr", "smr", "weak-qp")),
    "period_cv_below": (
        {**REGULAR, "depth": 0.1, "slope_ratio": 1.6, "period_cv": 0.09},
        ("irregular", "weak-qp", "weak-qp"),
    ),
    "period_cv_above": (
        {**REGULAR, "depth": 0.1, "slope_ratio": 1.6, "period_cv": 0.11},
        ("irregular", "irregular", "weak-qp"),
    ),
    "peak_cv_below": (
        {**REGULAR, "depth": 0.1, "slope_ratio": 1.6, "peak_cv": 0.09},
        ("irregular", "weak-qp", "weak-qp"),
    ),
    "peak_cv_above": (
        {**REGULAR, "depth": 0.1, "slope_ratio": 1.6, "peak_cv": 0.11},
        ("irregular", "irregular", "weak-qp"),
    ),
    # rule 1 (not scaled) and an escaped run (labelled before the rule): the same at every factor
    "converged": ({**REGULAR, "depth": 0.3, "slope_ratio": 3.0, "converged": True}, ("periodic",) * 3),
    "escaped": ({**REGULAR, "depth": 0.3, "slope_ratio": 3.0, "escaped": True}, ("escape",) * 3),
}


def _table(names, **cols) -> pd.DataFrame:
    rows = [{**TRAJECTORIES[n][0], "depth_first": TRAJECTORIES[n][0]["depth"]} for n in names]
    t = pd.DataFrame(rows).assign(depth_second=lambda d: d["depth_first"], **cols)
    return t.assign(regime=[TRAJECTORIES[n][1][1] for n in names])


def test_relabel_moves_each_scaled_threshold_and_reproduces_the_classifier():
    """``relabel`` at factor 1 gives the stored labels (those of ``classify_statistics``' decision rule); at
    1 ∓ SENSITIVITY each of D_SMR, s_SMR, the period and peak cv limits decides one label on each side."""
    t = _table(TRAJECTORIES)
    assert list(relabel(t, NOMINAL)) == list(t["regime"])
    scaled = sensitivity_thresholds(NOMINAL)
    assert [f for f, _ in scaled] == [pytest.approx(0.8), pytest.approx(1.2)]
    for (factor, thr), k in zip(scaled, (0, 2)):
        assert list(relabel(t, thr)) == [TRAJECTORIES[n][1][k] for n in TRAJECTORIES], factor
    # the figure cases are scaled by the same helper
    assert scaled[0][1].smr_depth == pytest.approx(0.2) and scaled[1][1].max_peak_cv == pytest.approx(0.12)


def _tile(i: int, names, phi2) -> pd.DataFrame:
    """The trajectories of grid point (i, 0) as a tile file holds them (the columns summarize_points reads)."""
    n = len(names)
    point = {
        "j": 0,
        "lam": 0.1 * (i + 1),
        "A": 0.3,
        "n_fixed": 1,
        "n_stable": 1,
        "n_oscillatory_unstable": 0,
        "predicted": "1P",
        "n_orbits": 1,
        "n_stable_orbits": 1,
        "floquet_predicted": "1P",
        "max_multiplier": 0.9,
        "a_smr": 0.2,
        "smr_possible": True,
    }
    t = _table(names, i=i, ic=list(range(n)), **point, settled=True, periods_total=1200)
    return t.assign(phi2_re=np.real(phi2), phi2_im=np.imag(phi2))


def test_map_sensitivity_relabels_and_merges_each_map(tmp_path, monkeypatch):
    """Two points of a map: at λ₀ a run whose depth lies below D_SMR = 0.25 (SMR only with D_SMR × 0.8), at λ₁
    one above it (SMR but with D_SMR × 1.2): smr_found changes at one factor and not at the other; the periodic
    responses (rule 1, not scaled) and ``found`` stay. Factor 1 gives the map stage's points."""
    tiles = [tmp_path / "tile_0.csv", tmp_path / "tile_1.csv"]
    _tile(0, ["converged", "depth_below", "escaped"], [0.1 + 0.1j, 0.4, np.nan]).to_csv(tiles[0], index=False)
    _tile(1, ["converged", "converged", "depth_above"], [0.5, 0.5 + 0.01j, 0.2]).to_csv(tiles[1], index=False)
    # map b holds the second tile only: the inputs are grouped by their map names
    inputs = [str(tiles[0]), str(tiles[1]), str(tiles[1])]
    prm = {"thresholds": NOMINAL.as_dict(), "state_tol": 0.05, "input_maps": ["a", "a", "b"]}
    out = map_sensitivity(prm, inputs)
    assert list(out.columns) == MAP_SENSITIVITY_COLUMNS
    key = list(zip(out["map"], out["factor"].round(12), out["i"]))
    assert key == [("a", 0.8, 0), ("a", 0.8, 1), ("a", 1.2, 0), ("a", 1.2, 1), ("b", 0.8, 1), ("b", 1.2, 1)]
    assert list(out["smr_found"]) == [True, True, False, False, True, False]
    assert list(out["modulated_found"]) == ["smr", "smr", "weak-qp", "weak-qp", "smr", "weak-qp"]
    assert set(out["found"]) == {"1P+M"} and set(out["n_periodic_found"]) == {1}
    # the nominal points, merged by the map stage's function, from the stored labels
    nominal = summarize_points(read_tiles(inputs[:2]), 0.05)
    assert list(nominal["smr_found"]) == [False, True] and list(nominal["found"]) == ["1P+M", "1P+M"]
    cols = MAP_SENSITIVITY_COLUMNS[2:]
    for factor in (0.8, 1.2):
        a = out[(out["map"] == "a") & np.isclose(out["factor"], factor)].reset_index(drop=True)
        assert a[["i", "j", "lam", "A", "n_periodic_found", "found"]].equals(
            nominal[["i", "j", "lam", "A", "n_periodic_found", "found"]]
        )
    # with the factor at 1 the job gives exactly the map stage's points
    monkeypatch.setattr(claim_inputs, "sensitivity_thresholds", lambda thr: [(1.0, thr)])
    same = map_sensitivity({**prm, "input_maps": ["a", "a"]}, inputs[:2])
    assert same[cols].equals(nominal[cols])
