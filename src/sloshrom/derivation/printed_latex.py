r"""The printed equations as the paper prints them: its LaTeX, copied verbatim, one entry per row of ERRATA.md.

:mod:`.printed` transcribes every printed equation once as sympy, the form the checks use; sympy
normalises it (it multiplies out, reorders, factors), so that form cannot be held against the paper
by eye. Here every row of the ERRATA.md table gets the paper's own text of the same equation,
:data:`PRINTED_LATEX`, copied character for character from the paper's text (LaTeX as printed); only
the equation number (``\tag{n}``, ``\quad (n)``), the ``$$`` around it and, where a row is one part
of a display, the other parts are left out. A row whose printed form is a sentence (with inline
math) holds the sentence (``words``).

:func:`parse` reads the subset of LaTeX these equations use into sympy, so that
tests/derivation/test_printed_transcription.py can check, for every entry, that it occurs in the
paper and that it is the sympy transcription of :mod:`.printed`: the two transcriptions are made
independently and held against each other, and either one changed fails the test.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import Callable, Mapping

import sympy as sp

from . import symbols as S

__all__ = [
    "PrintedLatex",
    "PRINTED_LATEX",
    "latex_of",
    "Fn",
    "Operator",
    "Relation",
    "PM",
    "DEFAULT_NAMES",
    "symbol_name",
    "parse",
    "inline_math",
    "LatexError",
]


@dataclass(frozen=True)
class PrintedLatex:
    """The printed form of one row of ERRATA.md as the paper prints it.

    ``pieces``: verbatim substrings of the paper's text, in the paper's order (a display split over
    several ``$$`` blocks, as γ₂ of Appendix C, is several pieces). ``words``: the pieces are
    sentences with inline ``$…$`` math (the printed form is a statement in words), else LaTeX. ``note``:
    where the pieces stand in the paper, when it is not simply the display of the row's number."""

    eq: str
    pieces: tuple[str, ...]
    words: bool = False
    note: str = ""


#: row of the ERRATA.md table → its printed form as printed (the order of the paper)
PRINTED_LATEX: dict[str, PrintedLatex] = {}


def latex_of(eq: str, *pieces: str, words: bool = False, note: str = "") -> PrintedLatex:
    """Register the printed LaTeX (or sentence) of row ``eq`` (copied once)."""
    if eq in PRINTED_LATEX:
        raise ValueError(f"eq = {eq!r} is not allowed: already copied")
    PRINTED_LATEX[eq] = PrintedLatex(eq, tuple(pieces), words, note)
    return PRINTED_LATEX[eq]


# --- section 2.2 -----------------------------------------------------------------------------
latex_of(
    "(1)",
    r"\begin{aligned} T &= \frac{1}{2}Mu_{tt}^2 + \frac{1}{2}mv_v^2 \\ "
    r"V &= \frac{1}{2}k_1u^2 + \frac{1}{2}k_2(v-u)^2 + \frac{1}{4}\bar{k}(v-u)^4 \end{aligned}",
)
latex_of(
    "(2)",
    r"L = T - V = \frac{1}{2}Mu_{tt}^2 + \frac{1}{2}mv_v^2 - \frac{1}{2}k_1u^2 - \frac{1}{2}k_2(v-u)^2 "
    r"- \frac{1}{4}\bar{k}(v-u)^4",
)
latex_of("(3)", r"D = \frac{1}{2}c(v_t - u_t)^2")
latex_of(
    "(4)",
    r"\begin{aligned} Mu_{tt} + k_1u + k_2(u-v) + c(\dot{u} - \dot{v}) + \bar{k}(u-v)^3 &= \bar{A}\cos(\Omega t) \\ "
    r"mv_{tt} + k_2(v-u) + c(\dot{v} - \dot{u}) + \bar{k}(v-u)^3 &= 0 \end{aligned}",
)
latex_of(
    "(5)",
    r"\begin{aligned} \ddot{u} + (1 + \varepsilon\sigma)u + \varepsilon^2\beta(u-v) + \varepsilon\lambda(\dot{u} - "
    r"\dot{v}) + \varepsilon k(u-v)^3 &= \varepsilon A\cos(\tau) \\ "
    r"\ddot{v} + \varepsilon\beta(v-u) + \lambda(\dot{v} - \dot{u}) + k(v-u)^3 &= 0 \end{aligned}",
)
latex_of(
    "(6)",
    r"\begin{aligned} \omega_1^2 = \frac{k_1}{M}, \omega_2^2 = \frac{k_2}{m}, \Omega = \frac{\omega_1}{\sqrt{1 + "
    r"\varepsilon\sigma}}, \varepsilon A = \frac{\bar{A}}{M\Omega^2} \\ "
    r"\varepsilon\beta = \left(\frac{\omega_2}{\omega_1}\right)^2 (1 + \varepsilon\sigma), "
    r"k = \frac{\bar{k}}{m\Omega^2}, "
    r"\lambda = \frac{c}{m\Omega} \end{aligned}",
)
latex_of("(7)", r"\begin{aligned} X(t) &= u(t) + \varepsilon v(t) \\ w(t) &= u(t) - v(t) \end{aligned}")
latex_of(
    "(8)",
    r"\begin{aligned} \ddot{X} + \frac{1+\varepsilon\sigma}{1+\varepsilon}X + \frac{\varepsilon(1+\varepsilon\sigma)}"
    r"{1+\varepsilon}w &= \varepsilon A \cos(t) \\ \ddot{w} + \frac{1+\varepsilon\sigma}{1+\varepsilon}X + "
    r"\varepsilon\eta w + (1+\varepsilon)\lambda\dot{w} + k(1+\varepsilon)w^3 &= \varepsilon A \cos(t) \end{aligned}",
    r"\eta = \frac{1+\varepsilon\sigma}{1+\varepsilon} + \beta(1+\varepsilon)",
    note="the second display is η, defined below (8)",
)

# --- section 3.1 -----------------------------------------------------------------------------
latex_of(
    "(9)",
    r"\begin{aligned} \dot{X} + iX &= \varphi_1 e^{it} \\ \dot{w} + iw &= \varphi_2 e^{it} \end{aligned}",
)
latex_of(
    "(10)",
    r"\begin{aligned} \dot{\varphi}_1 + \frac{i\varepsilon(1-\sigma)}{2(1+\varepsilon)}(\varphi_1 + \bar{\varphi}_1 "
    r"e^{-2it}) - \frac{i\varepsilon(1+\varepsilon\sigma)}{2(1+\varepsilon)}(\varphi_2 - \bar{\varphi}_2 e^{-2it}) &= "
    r"\frac{\varepsilon A}{2}(1 - e^{-2it}) \\ \dot{\varphi}_2 + \frac{i}{2}(1-\varepsilon\eta)(\varphi_2 - "
    r"\bar{\varphi}_2 e^{-2it}) + \frac{\lambda(1+\varepsilon)}{2}(\varphi_2 + \bar{\varphi}_2 e^{-2it}) - "
    r"\frac{i(1+\varepsilon\sigma)}{2(1+\varepsilon)}(\varphi_1 - \bar{\varphi}_1 e^{-2it}) &= \frac{\varepsilon A}{2}"
    r"(1 - e^{-2it}) \\ + \frac{ik(1+\varepsilon)}{8}(\varphi_2 e^{it} + \bar{\varphi}_2 e^{-it})^3 e^{-it} &= "
    r"\frac{\varepsilon A}{2}(1 - e^{-2it}) \end{aligned}",
    note="the third row continues the second; the printed layout repeats its right-hand side",
)
latex_of(
    "(11)",
    r"\begin{aligned} \varphi_1' + \frac{i\varepsilon(1-\sigma)}{2(1+\varepsilon)}\varphi_1 - \frac{i\varepsilon(1+"
    r"\varepsilon\sigma)}{2(1+\varepsilon)}\varphi_2 &= \frac{\varepsilon A}{2} \\ \varphi_2' + \frac{i}{2}(1-"
    r"\varepsilon\eta)\varphi_2 + \frac{\lambda(1+\varepsilon)}{2}\varphi_2 - \frac{i(1+\varepsilon\sigma)}{2(1+"
    r"\varepsilon)}\varphi_1 - \frac{3ki(1+\varepsilon)}{8}|\varphi_2|^2\varphi_2 &= \frac{\varepsilon A}{2} "
    r"\end{aligned}",
)
latex_of(
    "App. B",
    r"c_{11} = \frac{i\varepsilon(1-\sigma)}{2(1+\varepsilon)}; c_{12} = \frac{i\varepsilon(1+\varepsilon\sigma)}{2(1+"
    r"\varepsilon)}; c_{21} = \frac{i(1+\varepsilon\sigma)}{2(1+\varepsilon)}",
    r"c_{22} = \frac{\lambda(1+\varepsilon)}{2}; c_{23} = \frac{i}{2} \left(\frac{(1-\varepsilon^2\sigma)}{(1+"
    r"\varepsilon)} - \varepsilon\beta(1+\varepsilon) \right); c_{24} = \frac{3ki(1+\varepsilon)}{8}",
)
latex_of(
    "(12)",
    r"\begin{aligned} \frac{i\varepsilon(1-\sigma)}{2(1+\varepsilon)}\varphi_{10} - \frac{i\varepsilon(1+"
    r"\varepsilon\sigma)}{2(1+\varepsilon)}\varphi_{20} &= \frac{\varepsilon A}{2} \\ \frac{i}{2}(1-\varepsilon\eta)"
    r"\varphi_{20} + \frac{\lambda(1+\varepsilon)}{2}\varphi_{20} - \frac{i(1+\varepsilon\sigma)}{2(1+\varepsilon)}"
    r"\varphi_{10} - \frac{3ki(1+\varepsilon)}{8}|\varphi_{20}|^2\varphi_{20} &= \frac{\varepsilon A}{2} \end{aligned}",
)
latex_of(
    "(13)",
    r"\begin{aligned} N_0^2 \left(a_1^2 + (a_2 + a_3 N_0^2)^2 \right) &= a_4^2 A^2 \\ "
    r"\varphi_{20} &= N_0 e^{i\theta_0} \end{aligned}",
)
latex_of(
    "App. A",
    r"\alpha_1 = \lambda^2 + \frac{\sigma^2}{(1-\sigma)^2} + \frac{2\beta\varepsilon\sigma}{1-\sigma} + "
    r"\beta^2\varepsilon^2",
    r"\alpha_2 = \frac{3k}{2(1-\sigma)}(\sigma + \varepsilon\beta(1-\sigma))",
    r"\alpha_3 = \frac{9k^2}{16}",
    r"\alpha_4 = -\frac{A^2}{(1-\sigma)^2}",
)
latex_of("(14)", r"\alpha_3 Z_0^3 + \alpha_2 Z_0^2 + \alpha_1 Z_0 + \alpha_4 = 0")
latex_of("(15)", r"3\alpha_3 Z_0^2 + 2\alpha_2 Z_0 + \alpha_1 = 0")
latex_of(
    "(16)",
    r"3\alpha_3 (\alpha_1 \alpha_2 - 9\alpha_3 \alpha_4)^2 + 2\alpha_2 (\alpha_1 \alpha_2 - 9\alpha_3 \alpha_4) "
    r"(6\alpha_1 \alpha_3 - 2\alpha_2^2) + \alpha_1 (6\alpha_1 \alpha_3 - 2\alpha_2^2)^2 = 0",
)
latex_of(
    "text after (16)",
    "The single solution zone and three solutions zones correspond to the cases of negative and positive values "
    "of the discriminant, respectively.",
    words=True,
)
latex_of("(17)", r"\lambda_{SN,cr} = \frac{1}{\sqrt{3}} \left| \frac{\sigma}{1-\sigma} + \varepsilon\beta \right|")
latex_of(
    "(18)",
    r"A_{SN,cr} = \frac{4}{9} \sqrt{\frac{2}{|k(\sigma-1)|}} (\sigma - \varepsilon\beta(\sigma-1))^{3/2}",
)
latex_of("(19)", r"k(\bar{\beta}-1)\sigma^2 + k(1-2\bar{\beta}) + k\bar{\beta} < 0")
latex_of(
    "(20)",
    r"\sigma_{1,2} = 1 + \frac{1 \pm \text{sgn}(k)}{2(\bar{\beta}-1)} \Rightarrow \sigma_1 = 1, \sigma_2 = "
    r"\frac{\bar{\beta}}{\bar{\beta}-1}",
)
latex_of(
    "text after (20)",
    r"For positive values of k , SN bifurcations are obtained for $1 < \sigma < \bar{\beta}/(\bar{\beta}-1)$ if "
    r"$\bar{\beta} > 1$, and for $\sigma < \bar{\beta}/(\bar{\beta}-1)$ or $\sigma > 1$ if $0 < \bar{\beta} < 1$. "
    r"For negative values of k , SN bifurcations are obtained for $\bar{\beta}/(\bar{\beta}-1) < \sigma < 1$ if "
    r"$0 < \bar{\beta} < 1$, and for $\sigma < 0$ or $\sigma > \bar{\beta}/(\bar{\beta}-1)$ if $\bar{\beta} > 1$.",
    r"For the special case of $\bar{\beta} = 0$ and $k > 0$, described by Starosvetsky and Gendelman [48], SN "
    r"bifurcations are obtained for $\sigma < 0$ or $\sigma > 1$.",
    words=True,
)

# --- section 3.2.1 ---------------------------------------------------------------------------
latex_of(
    "(21)",
    r"\begin{aligned}\varphi_1 &= \varphi_{10} + \delta_1 \\ \varphi_2 &= \varphi_{20} + \delta_2\end{aligned}",
)
latex_of(
    "(22)",
    r"\begin{pmatrix} \delta_1' \\ \bar{\delta}_1' \\ \delta_2' \\ \bar{\delta}_2' \end{pmatrix} = \begin{pmatrix} "
    r"-c_{11} & 0 & c_{12} & 0 \\ 0 & c_{11} & 0 & -c_{12} \\ c_{21} & 0 & -(c_{22} + c_{23}) + "
    r"2c_{24}|\varphi_{20}|^2 & c_{24}\varphi_{20}^2 \\ 0 & -c_{21} & -c_{24}\bar{\varphi}_{20}^2 & -(c_{22} - c_{23}) "
    r"- 2c_{24}|\varphi_{20}|^2 "
    r"\end{pmatrix} \begin{pmatrix} \delta_1 \\ \bar{\delta}_1 \\ \delta_2 \\ \bar{\delta}_2 \end{pmatrix}",
)
latex_of("(23)", r"P(\mu) = \mu^4 + \gamma_1\mu^3 + \gamma_2\mu^2 + \gamma_3\mu + \gamma_4")
latex_of("App. C γ₁", r"\gamma_1 = \lambda(1+\varepsilon)")
latex_of(
    "App. C γ₂",
    r"\gamma_2 = \frac{27}{64}k^2(1+\varepsilon)^2N^4 + \frac{3k(1+\varepsilon)}{4} \left(\frac{\varepsilon\sigma^2-1}"
    r"{1+\varepsilon} + \varepsilon\beta(1+\varepsilon) \right) N^2",
    r"+ \frac{1}{4} \left(\lambda^2(1+\varepsilon)^2 + (\varepsilon^2\sigma+1) + "
    r"2\varepsilon\beta(\varepsilon^2\sigma-1) "
    r"+ \varepsilon^2\beta^2(1+\varepsilon)^2 \right)",
    note="printed over two lines",
)
latex_of("App. C γ₃", r"\gamma_3 = \frac{1}{4}\varepsilon\lambda(\varepsilon\sigma^2+1)")
latex_of(
    "App. C γ₄",
    r"\gamma_4 = \frac{27}{256}\varepsilon^2k^2(1-\sigma)^2N^4 + \frac{3k\varepsilon^2(1-\sigma)}{16}(\sigma + "
    r"\varepsilon\beta(1-\sigma))N^2",
    r"+ \frac{\varepsilon^2}{16} \left(\lambda^2(1-\sigma)^2 + \sigma^2 + 2\varepsilon\beta\sigma(1-\sigma) + "
    r"\varepsilon^2\beta^2(1-\sigma)^2 \right)",
    note="printed over two lines",
)
latex_of(
    "text below (23)",
    r"That implies $\Omega_H^2 = \gamma_1 / \gamma_3$ and $\gamma_3^2 / \gamma_1^2 - \gamma_2\gamma_3 / \gamma_1 + "
    r"\gamma_4 = 0 \Rightarrow \Delta_3 = 0$.",
    words=True,
)
latex_of("(24a)", r"\gamma_3^2 - \gamma_1\gamma_2\gamma_3 + \gamma_4\gamma_1^2 &= 0", note="the first row of (24)")
latex_of(
    "(24b)",
    r"\Omega_H &= \pm \frac{1}{2} \sqrt{\frac{\varepsilon(1 + \varepsilon\sigma)}{1 + \varepsilon}}",
    note="the second row of (24)",
)
latex_of(
    "(25)",
    r"\lambda_{H,cr} = \frac{1}{\sqrt{3}} \left| \bar{\beta} + \frac{\varepsilon\sigma - 1}{(1 + \varepsilon)} \right|",
)

# --- section 3.2.2 ---------------------------------------------------------------------------
latex_of(
    "(26)",
    r"\frac{d^2}{dt^2} \varphi_2 + \frac{d}{dt} \left(\bar{c}_1 \varphi_2 + \bar{c}_2 |\varphi_2|^2 \varphi_2 "
    r"\right) - "
    r"\left(\bar{c}_3 \varphi_2 + \bar{c}_4 |\varphi_2|^2 \varphi_2 + \frac{\varepsilon A}{2} \bar{c}_5 \right) = 0",
)
latex_of(
    "App. D",
    r"\bar{c}_1 = c_{11} + c_{22} + c_{23}",
    r"\bar{c}_2 = -c_{24}",
    r"\bar{c}_3 = c_{12}c_{21} - c_{11}(c_{22} + c_{23})",
    r"\bar{c}_4 = c_{11}c_{24}",
    r"\bar{c}_5 = c_{11} + c_{21}",
)
latex_of(
    "(27)",
    r"\begin{aligned} \varphi_2 &= \varphi_2(T_0, T_1) \\ T_n &= \varepsilon^n t, \quad n = 0, 1, \dots \\ "
    r"\frac{d}{dt} &= D_0 + \varepsilon D_1 \end{aligned}",
)
latex_of(
    "(28)",
    r"\begin{aligned} \mathbf{O}(\mathbf{1}): & D_0^2 \varphi_2 + D_0 \left[\left(\frac{\lambda}{2} + \frac{i}{2} "
    r"\right) \varphi_2 - \frac{3ki}{8} |\varphi_2|^2 \varphi_2 \right] = 0 \\ \mathbf{O}(\varepsilon): & 2D_0 D_1 "
    r"\varphi_2 + D_0 \left[\left(\frac{i(1-\sigma)}{2} + \frac{\lambda}{2} - \frac{i}{2}(1+\beta) \right) \varphi_2 - "
    r"\frac{3ki}{8} |\varphi_2|^2 \varphi_2 \right] \\ & + D_1 \left[\left(\frac{\lambda}{2} + \frac{i}{2} \right) "
    r"\varphi_2 - \frac{3ki}{8} |\varphi_2|^2 \varphi_2 \right] - \left(-\frac{1}{4}(1+i(1-\sigma)(\lambda+i)) "
    r"\varphi_2 - \frac{3k(1-\sigma)}{16} |\varphi_2|^2 \varphi_2 + \frac{Ai}{4} \right) = 0 \end{aligned}",
)
latex_of(
    "(29)",
    r"D_0 \varphi_2 + \left[\left(\frac{\lambda}{2} + \frac{i}{2} \right) \varphi_2 - \frac{3ki}{8} |\varphi_2|^2 "
    r"\varphi_2 \right] = C(T_1)",
)
latex_of(
    "(30)",
    r"\left[\left(\frac{\lambda}{2} + \frac{i}{2} \right) \Phi - \frac{3ki}{8} |\Phi|^2 \Phi \right] = C(T_1)",
)
latex_of("(31)", r"Z \left(\lambda^2 + \left(1 - \frac{3k}{4} Z \right)^2 \right) = 4 |C(T_1)|^2")
latex_of(
    "(32)",
    r"\frac{27k^2}{16} Z^2 - 3kZ + \lambda^2 + 1 = 0 \quad \text{or} \quad Z_{1,2} = \frac{8 \pm 4\sqrt{1-3\lambda^2}}"
    r"{9k}",
)
latex_of(
    "text after (32)",
    r"The boundary value between single and triplet solutions zones corresponds to $\lambda = 1/\sqrt{3}$ and "
    r"referred as saddle-node (SN) bifurcation. It can be easily concluded from equation (32), SN bifurcation can "
    r"take place only for positive value of parameter k , for which polynomial (32) has positive roots, "
    r"corresponding to real values of $N_{1,2} = \sqrt{Z_{1,2}}$.",
    words=True,
)
latex_of(
    "(33)",
    r"D_1 \left[\left(\frac{\lambda}{2} + \frac{i}{2} \right) \Phi - \frac{3ki}{8} |\Phi|^2 \Phi \right] - "
    r"\left(-\frac{1}{4} (1+i(1-\sigma)) (\lambda+i) \Phi - \frac{3k(1-\sigma)}{16} |\Phi|^2 \Phi + \frac{Ai}{4} "
    r"\right) = 0",
)
latex_of(
    "(34)",
    r"\left(\frac{\lambda+i}{2} - \frac{3ki|\Phi|^2}{4} \right) D_1 \Phi - \frac{3ki}{8} \Phi^2 D_1 \bar{\Phi} = "
    r"G(\Phi, \bar{\Phi})",
)
latex_of(
    "(35)",
    r"D_1 \Phi = \frac{(h_1 - ih_2)G + h_3 i \Phi^2 \bar{G}}{h_1^2 + h_2^2 - h_3^2 |\Phi|^4}",
    r"h_1 = \frac{\lambda}{2}, h_2 = \frac{1}{2} - \frac{3k|\Phi|^2}{4}, h_3 = \frac{3k}{8}",
    note="the first two lines of (35)",
)
latex_of(
    "(35) G",
    r"G(\Phi, \bar{\Phi}) = \frac{1}{4} \left(-(1+i(1-\sigma))(\lambda+i)\Phi - \frac{3k(1-\sigma)}{4} |\Phi|^2 + iA "
    r"\right)",
    note="the last line of (35)",
)
latex_of(
    "(36)",
    r"\begin{aligned}\frac{\partial N}{\partial T_1} &= \frac{-\frac{3k}{4}A \cos \theta N^2 - \lambda N + \lambda A "
    r"\sin \theta + A \cos \theta}{2\left(\lambda^2 + 1 - 3kN^2 + \frac{27k^2}{16}N^4\right)} \\ \frac{\partial "
    r"\theta}{\partial T_1} &= \frac{-\frac{27k^2}{16}(1-\sigma)N^4 + \frac{3k}{4}(1-4\sigma)N^2 + \frac{9k}{4}A \sin "
    r"\theta N + (\sigma - \lambda^2(1-\sigma)) + \frac{\lambda A \cos \theta - A \sin \theta}{N}}{2\left(\lambda^2 + "
    r"1 - 3kN^2 + \frac{27k^2}{16}N^4\right)}\end{aligned}",
)
latex_of(
    "(37)",
    r"\begin{aligned}\frac{\partial N}{\partial T_1} &= \frac{f_1(N, \theta)}{g(N)} \\ \frac{\partial \theta}"
    r"{\partial T_1} &= \frac{f_2(N, \theta)}{g(N)}\end{aligned}",
    r"2\left(\lambda^2 + 1 - 3kN^2 + \frac{27k^2}{16}N^4\right)",
    note="the second display is g(N), “their identical denominator”, as printed in (36)",
)
latex_of(
    "App. E ξ, ρ₁",
    r"\xi_{11} = A \left(1 - \frac{3k}{4} N^2 \right)",
    r"\xi_{12} = \lambda A",
    r"\xi_{21} = \lambda A",
    r"\xi_{22} = -A \left(1 - \frac{9k}{4} N^2 \right)",
    r"\rho_1 = \lambda N",
)
latex_of(
    "App. E ρ₂",
    r"\rho_2 = \frac{27k^2}{16} N^5 - \frac{3k}{4} (1 - 4\sigma) N^3 - (\sigma - \lambda^2 (1 - \sigma)) N",
)
latex_of(
    "text after (38)",
    r"\det(\xi) = \xi_{11}\xi_{22} - \xi_{12}\xi_{21} = -\frac{A^2}{2}g(N) \neq 0",
    note="displayed between (38) and (39)",
)
latex_of("(39)", r"\alpha_3 N_0^6 + \alpha_2 N_0^4 + \alpha_1 N_0^2 + \alpha_4 = 0")
latex_of("(40)", r"g(N) = 0 \Rightarrow \frac{27k^2}{16}N_0^4 - 3kN_0^2 + \lambda^2 + 1 = 0")
latex_of("(41)", r"N_0 = \sqrt{\frac{8 \pm 4\sqrt{1-3\lambda^2}}{9k}}")
latex_of(
    "(42)",
    r"\begin{aligned} A\left(1 - \frac{3k}{4}N_0^2\right)\cos\theta_0 + \lambda A\sin\theta_0 &= \lambda N_0 \\ "
    r"\lambda A\cos\theta_0 - A\left(1 - \frac{9k}{4}N_0^2\right)\sin\theta_0 &= \frac{27k^2}{16}N_0^2 - "
    r"\frac{3k}{4}(1-4\sigma)N_0^3 - (\sigma - \lambda^2(1-\sigma))N_0 \end{aligned}",
)
latex_of(
    "(43)",
    r"\begin{aligned} \cos(\theta_0 + \gamma_0) &= \frac{\lambda N_0}{\sqrt{\left(1 - \frac{3k}{4}N_0^2\right)^2 + "
    r"\lambda^2}} \\ \sin\gamma_0 &= \frac{\lambda}{\sqrt{\left(1 - \frac{3k}{4}N_0^2\right)^2 + \lambda^2}} "
    r"\end{aligned}",
)
latex_of(
    "(44)",
    r"A_{SMR1,2} = \lambda \sqrt{\frac{2}{|k|}} \sqrt{\frac{2 \pm \sqrt{1-3\lambda^2}}{1+3\lambda^2 \mp "
    r"\sqrt{1-3\lambda^2}}}",
)
latex_of(
    "(45)",
    r"A_{crit,SMR} = \lambda \sqrt{\frac{2}{|k|}} \sqrt{\frac{2 - \sqrt{1 - 3\lambda^2}}{1 + 3\lambda^2 + "
    r"\sqrt{1 - 3\lambda^2}}}",
)

# --- numbers quoted in captions (rows named as in printed_vs_derived) --------------------------
latex_of("Fig. 8, 10-12 captions: λ_cr,SN", r"\lambda_{cr,SN} = 0.577", note="in the captions of Figs. 8 and 10–12")
latex_of("Fig. 8, 10-12 captions: λ_cr,H", r"\lambda_{cr,H} = 0.268", note="in the captions of Figs. 8 and 10–12")
latex_of("Fig. 13 caption: A_cr,SMR", r"A_{cr,SMR} = 0.176", note="in the caption of Fig. 13")


# ============================================================================ reading the LaTeX
class LatexError(ValueError):
    """The text is outside the subset of LaTeX :func:`parse` reads."""


#: ± in a parsed expression (∓ is −PM): substitute ±1 for the two signs
PM = sp.Symbol("pm")


class Fn:
    """A name that is applied: to a parenthesised argument list (``G(\\Phi, \\bar{\\Phi})``) or, without
    parentheses, to the next atom (``\\cos \\theta``)."""

    def __init__(self, f: Callable):
        self.f = f

    def __call__(self, *args):
        return self.f(*args)


class Operator:
    """A linear operator written before its operand (``D_0``, ``\\frac{d}{dt}``): it applies to the product
    of the factors after it in its term; ``D_0^2`` is applied twice."""

    def __init__(self, f: Callable):
        self.f = f

    def __call__(self, x):
        return self.f(x)

    def __pow__(self, n):
        if not (isinstance(n, (int, sp.Integer)) and int(n) >= 1):
            raise LatexError(f"power {n} of an operator")
        return Operator(lambda x: functools.reduce(lambda acc, _: self.f(acc), range(int(n)), x))


@dataclass(frozen=True)
class Relation:
    """One statement of a display: ``sides[0] ops[0] sides[1] ...`` (a lone expression has no ops)."""

    sides: tuple
    ops: tuple[str, ...]

    @property
    def lhs(self):
        return self.sides[0]

    @property
    def rhs(self):
        return self.sides[-1]

    def residual(self):
        """Left minus right side of a single relation ``a = b`` (``a < 0``: a)."""
        if len(self.sides) != 2:
            raise LatexError(f"not a single relation: {len(self.sides)} sides")
        return self.sides[0] - self.sides[1]


_TOKEN = re.compile(
    r"\\text\{[^}]*\}|\\mathbf\{[^}]*\}|\\(?:begin|end)\{[a-z]+\}|\\\\|\\[A-Za-z]+|\\.|\d+(?:\.\d+)?|\S"
)
_GREEK = set(
    r"\alpha \beta \gamma \delta \varepsilon \epsilon \eta \theta \lambda \mu \xi \rho \sigma \tau \varphi \phi "
    r"\omega \Omega \Phi \Delta \Gamma".split()
)
_SKIP = {r"\left", r"\right", r"\,", r"\;", r"\!", r"\ ", r"\begin{aligned}", r"\end{aligned}", r"\displaystyle"}
_RELATIONS = {"=": "=", "<": "<", ">": ">", r"\neq": "!=", r"\leq": "<=", r"\geq": ">="}
_SEPARATORS = {r"\\", ",", ";", ":", r"\quad", r"\qquad", r"\Rightarrow", r"\text{or}"}
_DECORATIONS = {r"\bar", r"\dot", r"\ddot", r"\hat", r"\tilde"}
_CLOSE = {"(": ")", "[": "]", "{": "}"}
_PARTIAL = r"\partial"
#: commands read as names (symbols), besides those in the names given
_NAME_COMMANDS = _GREEK | {r"\dots"}

#: the paper's symbols (symbols.py, with their assumptions), i and e; other names become plain symbols named
#: as symbols.py names them (``\varphi_1`` → ``varphi_1``, ``\bar{\varphi}_1`` → ``\bar{\varphi}_1``,
#: ``c_{11}`` → ``c_11``)
DEFAULT_NAMES: dict[str, object] = {
    r"\varepsilon": S.eps,
    r"\sigma": S.sigma,
    r"\beta": S.beta,
    "k": S.k,
    r"\lambda": S.lam,
    "A": S.A,
    "N": S.N,
    "Z": S.Z,
    r"\theta": S.theta,
    r"\mu": S.mu,
    r"\tau": S.tau,
    "t": S.t,
    "i": sp.I,
    "e": sp.E,
    r"\cos": Fn(sp.cos),
    r"\sin": Fn(sp.sin),
}


def symbol_name(key: str) -> str:
    """The sympy name of a LaTeX name as :func:`parse` keys it: a Greek letter without its backslash, a
    decorated name as written, the subscript after ``_`` (``\\gamma_{1}`` → ``gamma_1``)."""
    m = re.fullmatch(r"(.*?)(?:_\{(.*)\})?('*)", key)
    base, sub, primes = m.group(1), m.group(2), m.group(3)
    name = base[1:] if re.fullmatch(r"\\[A-Za-z]+", base) else base
    return name + (f"_{sub}" if sub else "") + primes


def inline_math(sentence: str) -> list[str]:
    """The inline ``$…$`` formulas of a sentence, in order."""
    return re.findall(r"\$([^$]+)\$", sentence)


def parse(latex: str, names: Mapping[str, object] | None = None, absolute: Callable | None = None) -> list[Relation]:
    """Read ``latex`` (a display of the paper) into its statements, in order.

    Statements are separated by ``\\\\``, ``,``, ``;``, ``:``, ``\\quad``, ``\\Rightarrow`` and ``\\text{or}``;
    each is a chain of expressions joined by ``=``, ``<``, ``>``, ``\\neq`` (``&`` is ignored). A name is
    looked up by its key — the LaTeX name with its subscript in braces and its primes, e.g. ``\\varphi_{2}``,
    ``\\bar{\\varphi}_{20}``, ``u_{tt}``, ``\\delta_{1}'`` — first in ``names``, then in :data:`DEFAULT_NAMES`,
    else it becomes ``Symbol(symbol_name(key))``. A value may be a sympy object, an :class:`Fn` or an
    :class:`Operator`. ``absolute`` maps the argument of ``|…|`` to its value (default ``Abs``; for complex
    amplitudes ``|φ|`` is √(φφ̄)). Juxtaposition is multiplication, ``/`` divides by the next factor,
    ``e^{x}`` is exp(x), ``\\pm``/``\\mp`` are ``±PM``; ``\\frac{d}{dt}``, ``\\frac{d^2}{dt^2}`` are operators
    in the name ``t``. Anything else raises :class:`LatexError`.
    """
    return _Reader(latex, {**DEFAULT_NAMES, **(names or {})}, absolute or sp.Abs).statements()


class _Reader:
    def __init__(self, text: str, names: Mapping, absolute: Callable):
        self.tokens = [t for t in _TOKEN.findall(text) if t not in _SKIP and t != r"\text{is }"]
        self.pos, self.names, self.absolute, self.abs_depth = 0, names, absolute, 0

    # ------------------------------------------------------------------ tokens
    def peek(self, ahead: int = 0):
        i = self.pos + ahead
        return self.tokens[i] if i < len(self.tokens) else None

    def next(self):
        tok = self.peek()
        if tok is None:
            raise LatexError("unexpected end")
        self.pos += 1
        return tok

    def expect(self, tok):
        got = self.next()
        if got != tok:
            raise LatexError(f"expected {tok!r}, got {got!r} at token {self.pos - 1}: {self.tokens[: self.pos]}")

    def raw_group(self) -> list[str]:
        """The tokens of a ``{…}`` group (or of one token), consumed."""
        if self.peek() != "{":
            return [self.next()]
        self.next()
        depth, out = 1, []
        while True:
            tok = self.next()
            depth += {"{": 1, "}": -1}.get(tok, 0)
            if depth == 0:
                return out
            out.append(tok)

    # ------------------------------------------------------------------ grammar
    def statements(self) -> list[Relation]:
        out = []
        while self.peek() is not None:
            if self.peek() in _SEPARATORS or self.peek() == "&":
                self.next()
                continue
            out.append(self.relation())
            if self.peek() is not None and self.peek() not in _SEPARATORS:
                raise LatexError(f"unexpected {self.peek()!r} after a statement")
        return out

    def relation(self) -> Relation:
        sides, ops = [self.expr()], []
        while True:
            while self.peek() == "&":
                self.next()
            if self.peek() not in _RELATIONS:
                return Relation(tuple(sides), tuple(ops))
            ops.append(_RELATIONS[self.next()])
            while self.peek() == "&":
                self.next()
            sides.append(self.expr())

    _SIGNS = {"+": 1, "-": -1, r"\pm": PM, r"\mp": -PM}

    def expr(self):
        sign = self._SIGNS[self.next()] if self.peek() in self._SIGNS else 1
        total = sign * self.term()
        while self.peek() in self._SIGNS:
            total = total + self._SIGNS[self.next()] * self.term()
        return total

    def starts_factor(self) -> bool:
        tok = self.peek()
        if tok is None or tok in self._SIGNS or tok in _RELATIONS or tok in _SEPARATORS:
            return False
        if tok == "|":
            return self.abs_depth == 0
        return tok not in {")", "]", "}", "&", "^", "_", "'", r"\end{pmatrix}"}

    def term(self):
        factors = []  # in order; '/' factors as reciprocals
        while self.starts_factor():
            if self.peek() in (r"\cdot", r"\times"):
                self.next()
                continue
            if self.peek() == "/":
                self.next()
                f = self.factor()
                if isinstance(f, Operator):
                    raise LatexError("division by an operator")
                factors.append(1 / f)
            else:
                factors.append(self.factor())
        if not factors:
            raise LatexError(f"expected a term at {self.peek()!r}")
        value = None  # the product of the factors after the current one: an operator applies to it
        for f in reversed(factors):
            if isinstance(f, Operator):
                if value is None:
                    raise LatexError("an operator without operand")
                value = f(value)
            else:
                value = f if value is None else f * value
        return value

    def factor(self):
        base = self.atom()
        while self.peek() == "^":
            self.next()
            if self.peek() == "{":
                self.next()
                exponent = self.expr()
                self.expect("}")
            else:
                tok = self.next()
                if not re.fullmatch(r"\d", tok):
                    raise LatexError(f"exponent {tok!r} without braces")
                exponent = sp.Integer(tok)
            base = base**exponent
        return base

    def atom(self):
        tok = self.peek()
        if re.fullmatch(r"\d+(?:\.\d+)?", tok):
            self.next()
            return sp.Rational(tok)
        if tok in _CLOSE:
            self.next()
            inner = self.expr()
            self.expect(_CLOSE[tok])
            return inner
        if tok == "|":
            self.next()
            self.abs_depth += 1
            inner = self.expr()
            self.expect("|")
            self.abs_depth -= 1
            return self.absolute(inner)
        if tok == r"\frac":
            return self.fraction()
        if tok == r"\sqrt":
            self.next()
            self.expect("{")
            inner = self.expr()
            self.expect("}")
            return sp.sqrt(inner)
        if tok == r"\begin{pmatrix}":
            return self.matrix()
        return self.name()

    def fraction(self):
        self.expect(r"\frac")
        start = self.pos
        num, den = "".join(self.raw_group()), "".join(self.raw_group())
        derivative = re.fullmatch(r"d(?:\^(\d))?", num), re.fullmatch(r"dt(?:\^(\d))?", den)
        if all(derivative) and derivative[0].group(1) == derivative[1].group(1):
            var, n = self.names.get("t", S.t), int(derivative[0].group(1) or 1)
            return Operator(lambda g: sp.diff(g, var, n))
        if num.startswith(r"\partial") and den.startswith(r"\partial"):
            return sp.Symbol("d" + num[len(_PARTIAL) :] + "/d" + den[len(_PARTIAL) :])
        self.pos = start
        self.expect("{")
        top = self.expr()
        self.expect("}")
        self.expect("{")
        bottom = self.expr()
        self.expect("}")
        return top / bottom

    def matrix(self):
        self.expect(r"\begin{pmatrix}")
        rows, row = [], []
        while True:
            row.append(self.expr())
            tok = self.next()
            if tok == "&":
                continue
            rows.append(row)
            row = []
            if tok == r"\end{pmatrix}":
                return sp.Matrix(rows)
            if tok != r"\\":
                raise LatexError(f"unexpected {tok!r} in a matrix")

    def key(self) -> str:
        tok = self.next()
        if tok in _DECORATIONS:
            self.expect("{")
            inner = self.key()
            self.expect("}")
            base = f"{tok}{{{inner}}}"
        elif tok.startswith(r"\mathbf{") or tok.startswith(r"\text{"):
            base = tok[tok.index("{") + 1 : -1].strip()
        elif re.fullmatch(r"[A-Za-z]", tok) or tok in _NAME_COMMANDS or tok in self.names:
            base = tok
        else:
            raise LatexError(f"unknown token {tok!r}")
        if self.peek() == "_":
            self.next()
            base += "_{" + "".join(self.raw_group()) + "}"
        while self.peek() == "'":
            self.next()
            base += "'"
        return base

    def name(self):
        key = self.key()
        value = self.names[key] if key in self.names else sp.Symbol(symbol_name(key))
        if isinstance(value, Fn):
            if self.peek() == "(":
                self.next()
                args = [self.expr()]
                while self.peek() == ",":
                    self.next()
                    args.append(self.expr())
                self.expect(")")
                return value(*args)
            return value(self.atom())
        return value
