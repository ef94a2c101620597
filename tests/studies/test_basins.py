"""Basins of attraction on a plane of initial states."""

import numpy as np
import pytest

from sloshrom import ParameterError
from sloshrom.studies.basins import BasinSpec, basin_shares, compute_basins, initial_state_plane
from sloshrom.full.regimes import RegimeHorizon

from conftest import FIG8


def test_plane_layout():
    s = BasinSpec("t", FIG8, ("u0", "du0"), (-1, 1), (-2, 2), 3, fixed=(0.0, 0.1, 0.0, 0.2))
    x, y, Y0 = initial_state_plane(s)
    assert Y0.shape == (9, 4) and np.allclose(Y0[:, 1], 0.1) and np.allclose(Y0[:, 3], 0.2)
    assert np.allclose(Y0[:, 0], x) and np.allclose(Y0[:, 2], y) and x[1] == 0.0 and y[3] == 0.0
    with pytest.raises(ParameterError, match="axes"):
        BasinSpec("t", FIG8, ("u0", "u0"), (-1, 1), (-1, 1), 3)


@pytest.mark.slow
def test_fig11_has_two_periodic_attractors_with_the_paper_initial_states_in_different_basins():
    """Fig. 11: (0, 0, 0, 0) and (0, 0, 0.5, 0) reach different periodic responses; both basins are
    substantial. The grid (u0, du0) in {-0.5, 0, 0.5}^2 contains both initial states."""
    s = BasinSpec(
        "fig11",
        FIG8.replace(lam=0.4, A=1.62),
        ("u0", "du0"),
        (-0.5, 0.5),
        (-0.5, 0.5),
        3,
        horizon=RegimeHorizon(300, 300, 1e-9, 1),
    )
    df = compute_basins(s)
    shares = basin_shares(df)
    assert len(shares) == 2 and all(a.startswith("periodic N=") for a in shares.attractor)
    rest = df[(df.u0 == 0) & (df.du0 == 0)].attractor.item()
    kicked = df[(df.u0 == 0) & (df.du0 == 0.5)].attractor.item()
    assert rest != kicked
    assert shares.share.sum() == pytest.approx(1.0)


def test_basin_cases_are_named_once_and_read_from_the_config():
    from sloshrom.studies.regime_cases import basin_case_names, basin_cases

    from conftest import CONFIG

    cases = basin_cases(CONFIG)
    names = basin_case_names(len(CONFIG["fig06"]["A_points"]))
    assert list(cases) == names == ["fig11", "fig12", "fig6b_point1", "fig6b_point2", "fig6b_point3", "smr_coexistence"]
    f6 = CONFIG["fig06"]
    assert cases["fig6b_point2"] == {
        "eps": f6["eps"],
        "k": f6["k"],
        "sigma": f6["sigma"],
        "beta": f6["beta_points"],
        "lam": f6["lam_points"],
        "A": f6["A_points"][1],
    }
    assert cases["smr_coexistence"] == CONFIG["regimes"]["basins"]["smr_coexistence"]
    assert cases["fig11"] == {k: CONFIG["fig11"][k] for k in ("eps", "k", "sigma", "beta", "lam", "A")}


def test_attraction_balls_change_no_attractor_and_shorten_the_runs(caplog):
    """Fig. 11 on a 4 x 4 plane: stopping in the attraction balls of the stable orbits gives the same
    attractor for every initial state as running to tol or the horizon's end, in fewer periods; progress
    lines name the states done of the total."""
    import logging

    from sloshrom.studies.basins import CHUNK

    kw = dict(horizon=RegimeHorizon(300, 300, 1e-9, 1))
    s = BasinSpec("fig11", FIG8.replace(lam=0.4, A=1.62), ("u0", "du0"), (-1.0, 1.0), (-1.0, 1.0), 4, **kw)
    off = BasinSpec("fig11", s.params, s.axes, s.x_range, s.y_range, 4, attraction_balls=False, **kw)
    with caplog.at_level(logging.INFO, logger="sloshrom.studies.regime_maps"):
        a = compute_basins(s)
    b = compute_basins(off)
    assert list(a["attractor"]) == list(b["attractor"]) and a["attractor"].nunique() == 2
    assert (a["on_orbit"] >= 0).all() and (b["on_orbit"] == -1).all()
    assert a["periods_total"].sum() < 0.8 * b["periods_total"].sum()
    assert "basins fig11: 16/16 points (100 %)" in caplog.text and "ETA" in caplog.text and CHUNK >= 16
