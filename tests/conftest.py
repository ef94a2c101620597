"""Shared fixtures: the paper's parameter sets, as config.yaml states them (section parameter_sets)."""
import pytest

from sloshrom.pipeline.config import paper_params, read_config

CONFIG = read_config()  # config.yaml of this checkout, validated, parameter sets filled in

#: Figs. 4, 6, 8, 10-12: k = 4/3, sigma = 5, eps = 0.05, beta = 5 (set fig6_8), at the point of Figs. 8b, 11
FIG8 = paper_params(CONFIG, "fig6_8", lam=0.4, A=1.62)
#: Figs. 9, 13, 15c: k = 4/3, sigma = 0, eps = 0.05, beta = 1 (set fig13), at the point of Fig. 13
FIG13 = paper_params(CONFIG, "fig13", lam=0.2, A=0.3)


@pytest.fixture
def fig8():
    return FIG8


@pytest.fixture
def fig13():
    return FIG13


def linear_system_matrix(p):
    """M of (5) with k = 0 written as y' = M y + (0, 0, eps*A*cos(tau), 0), y = (u, v, u', v'):
    an exact reference for the integrator and the Floquet routines (typed from (5), not from code)."""
    import numpy as np

    e = p.eps
    return np.array([[0, 0, 1, 0], [0, 0, 0, 1],
                     [-(1 + e * p.sigma) - e * e * p.beta, e * e * p.beta, -e * p.lam, e * p.lam],
                     [e * p.beta, -e * p.beta, p.lam, -p.lam]])
