"""N0 versus A diagram of the periodic solutions (Fig. 8): branch, stability, SN and Hopf markers."""

import numpy as np
import pytest

from sloshrom import fixed_points, lambda_hopf_critical, lambda_sn_critical
from sloshrom.averaged.bifurcation_diagram import branch_diagram, split_by_stability
from sloshrom.averaged.stability import eigenvalues
from sloshrom.averaged.fixed_points import branch_forcing, branch_phi2

from conftest import FIG8


@pytest.mark.parametrize("lam", [0.6, 0.4, 0.1])
def test_branch_samples_are_fixed_points_with_their_stability(lam):
    """Each sample (A(N0), N0) is found again by solving the cubic (14) at that A (root finding)."""
    p = FIG8.replace(lam=lam)
    d = branch_diagram(p, 1.3, 300)
    for i in range(0, len(d.N), 23):
        fps = fixed_points(p.replace(A=float(d.A[i])))
        match = min(fps, key=lambda f: abs(f.N - d.N[i]))
        assert match.N == pytest.approx(d.N[i], rel=1e-8)
        if abs(np.max(match.eigenvalues.real)) > 1e-9:  # not at a bifurcation point
            assert match.stable == d.stable[i]


def test_markers_of_fig8_panels():
    """a) lambda = 0.6 > lambda_SN,cr: none; b) 0.268 < 0.4 < 0.577: two SN; c) 0.1: two SN, two Hopf."""
    assert lambda_hopf_critical(FIG8) < 0.4 < lambda_sn_critical(FIG8) < 0.6
    a, b, c = (branch_diagram(FIG8.replace(lam=lam), 1.3, 500) for lam in (0.6, 0.4, 0.1))
    assert a.sn_A.size == 0 and a.hopf_A.size == 0 and np.all(a.stable)
    assert b.sn_A.size == 2 and b.hopf_A.size == 0
    assert c.sn_A.size == 2 and c.hopf_A.size == 2
    # SN: folds of A(N0) (dA/dN0 changes sign); Hopf: a complex pair on the imaginary axis
    for d, lam in ((b, 0.4), (c, 0.1)):
        p = FIG8.replace(lam=lam)
        h = 1e-6
        for N in d.sn_N:
            slope = (branch_forcing(p, N + h) - branch_forcing(p, N - h)) / (2 * h)
            # dA/dN0 is O(1) along the branch; at a fold it vanishes (central difference error ~h^2)
            assert abs(slope) < 1e-6
            assert np.any(d.N == N)  # the fold is one of the samples: solid and dashed meet there
    ev = eigenvalues(FIG8.replace(lam=0.1), branch_phi2(FIG8.replace(lam=0.1), c.hopf_N))
    pair = ev[np.arange(2)[:, None], np.argsort(np.abs(ev.real), axis=1)[:, :2]]
    assert np.all(np.abs(pair.real) < 1e-8) and np.all(np.abs(pair.imag) > 0.01)
    # one Hopf point is on the unstable middle branch (between the two SN amplitudes)
    lo, hi = np.sort(c.sn_N)
    assert np.sum((c.hopf_N > lo) & (c.hopf_N < hi)) == 1


def test_split_by_stability_and_A_cut():
    d = branch_diagram(FIG8.replace(lam=0.4), 1.3, 400, A_max=2.0)
    assert np.nanmax(d.A) <= 2.0 and np.isnan(d.A[-1]) and np.isnan(d.N[-1])
    (As, Ns), (Au, Nu) = split_by_stability(d)
    drawn_s, drawn_u = ~np.isnan(As), ~np.isnan(Au)
    # every sample is drawn by at least one of the two; only neighbours of a change are drawn by both
    visible = ~np.isnan(d.A)
    assert np.all(drawn_s | drawn_u | ~visible)
    both = np.flatnonzero(drawn_s & drawn_u)
    changes = np.flatnonzero(np.diff(d.stable.astype(int)))
    assert set(both) <= set(changes) | set(changes + 1)
    assert np.all(d.stable[drawn_s & ~drawn_u]) and not np.any(d.stable[drawn_u & ~drawn_s])
