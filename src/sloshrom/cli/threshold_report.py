"""``sloshrom thresholds``: the three thresholds of the paper, two ways each, at the paper's sets or at
any other.

* With no parameter option: the table of :func:`sloshrom.studies.thresholds.report` at the sets where the
  paper quotes the thresholds, as config.yaml states them (``errata: parameter_sets: fig6_8, fig13``: the
  sets of ``parameter_sets`` with the λ, A of Figs. 6/8 and Fig. 13) — λ_cr,SN (17) = 0.577 and
  λ_cr,H (25) = 0.268 at the Fig. 6/8 set, A_cr,SMR (45) = 0.176 at the Fig. 13 set, λ = 0.2.
* With ``--paper-set NAME`` and/or ``--eps --sigma --beta --k --lam``: all three at that one set
  (:func:`thresholds_at`, table :func:`format_thresholds`): the set NAME of config.yaml's
  ``parameter_sets`` (default ``fig6_8``) with the values given replacing its own. λ_cr,SN and λ_cr,H do not
  depend on λ or A; A_cr,SMR (45) needs λ (``--lam``). A threshold the set does not have (no fold by (19),
  no Hopf point by (24), no SMR fold by (41)) is reported as such, with the library's reason.

``--config FILE`` merges a config file into config.yaml, as ``snakemake --configfile`` does
(:func:`sloshrom.cli.options.load_config`; repeatable), validated like the workflow's.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass

from ..model.params import PARAMETER_NAMES, Params
from ..pipeline.config import parameter_set
from .options import DEFAULT_SET, add_parameter_options, load_config

__all__ = [
    "THRESHOLD_PARAMETERS",
    "paper_sets",
    "ThresholdRow",
    "thresholds_at",
    "format_thresholds",
    "describe_params",
    "add_arguments",
    "thresholds_text",
]

#: the parameters the thresholds take on the command line (A enters none of (17), (25), (45))
THRESHOLD_PARAMETERS = ("eps", "sigma", "beta", "k", "lam")


def paper_sets(cfg: dict) -> dict[str, Params]:
    """The sets the thresholds are quoted at, from the resolved config: ``fig6_8`` and ``fig13``."""
    sets = cfg["errata"]["parameter_sets"]
    return {name: Params.from_mapping(sets[name]) for name in ("fig6_8", "fig13")}


@dataclass(frozen=True)
class ThresholdRow:
    """One threshold at one set: its closed form and its numerical route, each None where the set has
    none; ``notes`` then say why, in the words of the library's :class:`ParameterError` (closed form) or
    of the numerical route's bracket error."""

    name: str
    equation: str
    closed: float | None
    numerical: float | None
    route: str
    notes: tuple[str, ...] = ()


def _try(f, p):
    try:
        return float(f(p)), None
    except ValueError as exc:  # ParameterError, or the numerical route's "locus already empty" bracket
        return None, str(exc)


def thresholds_at(p: Params, lam_given: bool = True) -> list[ThresholdRow]:
    """λ_cr,SN (17), λ_cr,H (25) and A_cr,SMR (45) at ``p``, each by its closed form and by its numerical
    route (:mod:`sloshrom.studies.thresholds`: bisection on λ of the numerical SN / Hopf loci of (11), the
    least A solving (43)), the two computed independently. ``lam_given=False``: p.lam is a placeholder,
    and A_cr,SMR, which depends on λ, is not computed."""
    from ..averaged.hopf import lambda_hopf_critical
    from ..averaged.saddle_node import lambda_sn_critical
    from ..averaged.slow_invariant_manifold import a_smr_critical, a_smr_critical_numeric
    from ..studies.thresholds import lambda_hopf_critical_numeric, lambda_sn_critical_numeric

    def row(name, eq, closed, numeric, route):
        c, why_c = _try(closed, p)
        n, why_n = _try(numeric, p)
        notes = [f"closed form {eq}: {why_c}"] if why_c else []
        notes += [f"numerical: {why_n}"] if why_n else []
        return ThresholdRow(name, eq, c, n, route, tuple(notes))

    rows = [
        row("lambda_cr,SN", "(17)", lambda_sn_critical, lambda_sn_critical_numeric, "bisection on sn_locus"),
        row("lambda_cr,H", "(25)", lambda_hopf_critical, lambda_hopf_critical_numeric, "bisection on hopf_locus"),
    ]
    if lam_given:
        rows.append(
            row("A_cr,SMR", "(45)", a_smr_critical, a_smr_critical_numeric, f"min A solving (43), lam = {p.lam:.10g}")
        )
    else:
        rows.append(
            ThresholdRow(
                "A_cr,SMR", "(45)", None, None, "min A solving (43)", ("depends on lambda (and k): give --lam",)
            )
        )
    return rows


def format_thresholds(rows: list[ThresholdRow]) -> str:
    """The rows as a table in the layout of :func:`sloshrom.studies.thresholds.report` (without its column
    of the paper's values), then one line per missing value, saying why."""

    def cell(x):
        return f"{x:>14.6f}" if x is not None else f"{'none':>14}"

    lines = [f"{'threshold':<14}{'eq.':<6}{'closed form':>14}{'numerical':>14}  numerical route"]
    lines += [f"{r.name:<14}{r.equation:<6}{cell(r.closed)}{cell(r.numerical)}  {r.route}" for r in rows]
    lines += [f"{r.name}, {note}" for r in rows for note in r.notes]
    return "\n".join(lines)


def describe_params(p: Params, names=PARAMETER_NAMES) -> str:
    """``eps = 0.05, sigma = 5, ...``: the values of ``names`` of ``p``, printed plainly."""
    return ", ".join(f"{n} = {getattr(p, n):.10g}" for n in names)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``sloshrom thresholds``: those of :func:`~sloshrom.cli.options.add_parameter_options`
    for the parameters of :data:`THRESHOLD_PARAMETERS`."""
    add_parameter_options(
        parser,
        THRESHOLD_PARAMETERS,
        f"a set of config.yaml's parameter_sets (default {DEFAULT_SET} when a value is given)",
    )


def thresholds_text(args: argparse.Namespace) -> str:
    """What the command prints for the parsed ``args`` (:func:`add_arguments`); raises
    :class:`~sloshrom.model.params.ParameterError` / :class:`~sloshrom.pipeline.config.ConfigError` /
    :class:`~sloshrom.cli.options.CLIError` on bad values."""
    from ..studies.thresholds import report

    cfg = load_config(args)
    given = {n: getattr(args, n) for n in THRESHOLD_PARAMETERS if getattr(args, n) is not None}
    if args.paper_set is None and not given:
        sets = paper_sets(cfg)
        a = describe_params(sets["fig6_8"], ("eps", "sigma", "beta", "k"))
        b = describe_params(sets["fig13"], ("eps", "sigma", "beta", "k", "lam"))
        head = (
            f"at the sets where the paper quotes them (config.yaml errata: parameter_sets):\n"
            f"  lambda_cr,SN, lambda_cr,H at fig6_8: {a}\n  A_cr,SMR at fig13: {b}"
        )
        return head + "\n" + report(sets)
    name = args.paper_set or DEFAULT_SET
    values = {**parameter_set(cfg, name), "lam": 0.0, "A": 0.0, **given}
    p = Params.from_mapping(values)
    shown = [n for n in THRESHOLD_PARAMETERS if n != "lam" or "lam" in given]
    head = f"at {describe_params(p, shown)} (parameter set {name}" + (
        f" with {', '.join(given)} given)" if given else ")"
    )
    return head + "\n" + format_thresholds(thresholds_at(p, lam_given="lam" in given))
