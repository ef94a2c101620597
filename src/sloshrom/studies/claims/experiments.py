"""Claims F2, X1–X3: the tank of section 2 (Fig. 2's modal masses), and statements nothing in the model can test
(comparisons with experiments and CFD, tank data)."""

from __future__ import annotations

from .registry import Claim, claim, verdict
from .tolerances import NOT_CHECKABLE

#: how "decreases rapidly" is read (a reading, stated in the row; not a tolerance of the sensitivity run)
RAPID = 0.1


@claim(
    "F2",
    figures=("fig02",),
    quote="the mass of each modal pendulum decreases rapidly with increasing mode number (Figure 2)",
    place="section 2.1, Fig. 2",
    reading=f"the premise of the one-mode model: the second mode carries less than {RAPID:g} of the first mode's "
    "mass at every depth Fig. 2 draws (a reading of 'rapidly', not a tolerance); the third falls again",
)
def modal_masses_fall_fast(R):
    """Section 2.1, Fig. 2: the modal masses of a cylindrical tank fall fast with the mode number — m₂/m₁ < RAPID
    and m₃ < m₂ at every depth of Fig. 2 (modal_masses.json)."""
    mm = R.modal_masses
    ok = mm["m2_m1_max"] < RAPID and mm["m3_m2_max"] < 1.0
    h0, h1 = mm["h_over_R"]
    return Claim(
        "F2",
        "section 2.1, Fig. 2",
        "the modal masses fall fast with the mode number",
        f"Dodge's m_n/m_F (SP-106) at the {mm['n_points']} depths h/R ∈ [{h0:g}, {h1:g}] of Fig. 2",
        verdict(ok),
        f"largest m₂/m₁ {mm['m2_m1_max']:.3f}, largest m₃/m₂ {mm['m3_m2_max']:.3f}; m₁/m_F from "
        f"{mm['m1_mF'][0]:.3f} to {mm['m1_mF'][1]:.3f}; the first mode holds at least {mm['m1_share_min']:.1%} of "
        "the three modes' mass",
        "paper_figures/fig02.png",
        paper=f"m₂/m₁ < {RAPID:g}",
        computed=f"m₂/m₁ ≤ {mm['m2_m1_max']:.3f}",
        tolerance="none (the reading's bound)",
        why="" if ok else "the second mode is not small against the first at some depth of Fig. 2",
        cause="" if ok else "misprint",
    )


_NO_DATA = "no data of the cited experiments or of h/l in the model"


@claim(
    "X1",
    figures=("fig14d", "fig15c"),
    quote="qualitative comparison demonstrates considerable similarity between the regimes detected by this model "
    "and the regimes documented experimentally and numerically",
    place="section 6; section 5, Figs. 14a–c, 15a–b",
)
def agreement_with_experiments(R):
    """Section 5, Figs. 14a–c, 15a–b: the regimes agree qualitatively with experiments and CFD — the model
    holds no data of the cited experiments."""
    return Claim(
        "X1",
        "section 5, Figs. 14a-c, 15a-b",
        "the regimes agree qualitatively with experiments and CFD (Faltinsen, Hill, Frandsen, Zhang, Ikeda)",
        _NO_DATA,
        NOT_CHECKABLE,
        "—",
        "—",
    )


@claim(
    "X2",
    figures=("fig02",),
    quote="Hardening nonlinearity, corresponds to fluid level of $h < h^*$ and positive value of parameter k , "
    "whereas softening nonlinearity corresponds to $h > h^*$ and negative value of parameter k",
    place="section 2.1",
)
def hardening_and_fill_depth(R):
    """Section 2.1: hardening (k > 0) corresponds to a fill depth h < h*, softening to h > h* — the model's k
    is a parameter, not computed from h/l."""
    return Claim(
        "X2",
        "section 2.1",
        "hardening (k > 0) corresponds to h < h*, softening to h > h*",
        _NO_DATA,
        NOT_CHECKABLE,
        "—",
        "—",
    )


@claim(
    "X3",
    figures=("fig02",),
    quote="Since the mass of the sloshing liquid in realistic conditions does not exceed 10% of the total mass of "
    "the system",
    place="abstract; section 1",
    reading="the total mass is the tank's, the structure's and the liquid's: the model holds it only through its "
    "parameter ε = m/M (0.05 and 0.1 in the paper's sets, which agree with the statement), and Fig. 2 gives "
    "the sloshing mass as a share of the liquid's mass only",
)
def sloshing_mass_share(R):
    """Abstract, section 1: the sloshing mass is at most 10 % of the total mass — the model takes ε = m/M as a
    parameter and holds no structure mass, so nothing computed can test it."""
    return Claim(
        "X3",
        "abstract; section 1",
        "the mass of the sloshing liquid does not exceed 10% of the total mass",
        "no structure or tank mass in the model (ε = m/M is a parameter)",
        NOT_CHECKABLE,
        "—",
        "—",
    )
