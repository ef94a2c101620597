"""The three thresholds of the paper, two ways each, at the paper's sets or at any other: the command
``python -m sloshrom.pipeline.thresholds`` (the same as ``sloshrom thresholds``, :mod:`sloshrom.cli`).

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
(:func:`read_configs`; repeatable), validated like the workflow's. Unknown arguments and bad
values are errors (exit status 2) naming what is allowed.
"""

from __future__ import annotations

import argparse
import copy
import sys
from dataclasses import dataclass
from pathlib import Path

from ..model.params import PARAMETER_NAMES, ParameterError, Params
from .config import ConfigError, key_sources, load_config_file, load_schema, parameter_set, repo_root, resolve_config

__all__ = ["DEFAULT_SET", "THRESHOLD_PARAMETERS", "CONFIG_HELP", "PARAMETER_HELP", "read_configs", "paper_sets",
           "ThresholdRow", "thresholds_at", "format_thresholds", "describe_params", "add_arguments",
           "thresholds_text", "main"]

#: the parameter set of config.yaml's ``parameter_sets`` used when none is named (Figs. 4-8, 10-12)
DEFAULT_SET = "fig6_8"

#: the parameters the thresholds take on the command line (A enters none of (17), (25), (45))
THRESHOLD_PARAMETERS = ("eps", "sigma", "beta", "k", "lam")

#: help of the --config option (here and in every subcommand of ``sloshrom``)
CONFIG_HELP = "a config file merged into config.yaml, as snakemake --configfile does (repeatable)"

#: one-line help of each parameter option (eq. (6))
PARAMETER_HELP = {
    "eps": "mass ratio eps, 0 < eps < 1",
    "sigma": "detuning sigma, 1 + eps*sigma > 0",
    "beta": "linear coupling beta >= 0",
    "k": "cubic coupling k (> 0 hardening)",
    "lam": "damping lambda >= 0",
    "A": "forcing amplitude A >= 0",
}


def _merge(dst: dict, src: dict) -> dict:
    for key, value in src.items():
        if isinstance(value, dict) and isinstance(dst.get(key), dict):
            _merge(dst[key], value)
        else:
            dst[key] = copy.deepcopy(value)
    return dst


def read_configs(overlays=()) -> tuple[dict, dict]:
    """(raw, resolved) config: this checkout's config.yaml with the files ``overlays`` merged into it in
    order, as ``snakemake --configfile config.yaml FILE ...`` merges them (a mapping key by key, any other
    value replaced), each file read strictly; validated and resolved, every message naming the file its
    value came from (:mod:`sloshrom.pipeline.config`)."""
    files = [repo_root() / "config.yaml", *map(Path, overlays)]
    layers = [(str(f), load_config_file(f)) for f in files]
    raw: dict = {}
    for _, layer in layers:
        _merge(raw, layer)
    return raw, resolve_config(raw, load_schema(), sources=key_sources(layers))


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

    rows = [row("lambda_cr,SN", "(17)", lambda_sn_critical, lambda_sn_critical_numeric, "bisection on sn_locus"),
            row("lambda_cr,H", "(25)", lambda_hopf_critical, lambda_hopf_critical_numeric, "bisection on hopf_locus")]
    if lam_given:
        rows.append(row("A_cr,SMR", "(45)", a_smr_critical, a_smr_critical_numeric,
                        f"min A solving (43), lam = {p.lam:.10g}"))
    else:
        rows.append(ThresholdRow("A_cr,SMR", "(45)", None, None, "min A solving (43)",
                                 ("depends on lambda (and k): give --lam",)))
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
    """The options of the thresholds command (here and in ``sloshrom thresholds``)."""
    group = parser.add_argument_group("parameter set")
    group.add_argument("--config", metavar="FILE", action="append", default=[], help=CONFIG_HELP)
    group.add_argument("--paper-set", metavar="NAME",
                       help=f"a set of config.yaml's parameter_sets (default {DEFAULT_SET} when a value is given)")
    for name in THRESHOLD_PARAMETERS:
        group.add_argument(f"--{name}", type=float, metavar="X", help=PARAMETER_HELP[name])


def thresholds_text(args: argparse.Namespace) -> str:
    """What the command prints for the parsed ``args`` (:func:`add_arguments`); raises
    :class:`ParameterError` / :class:`~sloshrom.pipeline.config.ConfigError` on bad values."""
    from ..studies.thresholds import report

    cfg = read_configs(args.config)[1]
    given = {n: getattr(args, n) for n in THRESHOLD_PARAMETERS if getattr(args, n) is not None}
    if args.paper_set is None and not given:
        sets = paper_sets(cfg)
        a = describe_params(sets["fig6_8"], ("eps", "sigma", "beta", "k"))
        b = describe_params(sets["fig13"], ("eps", "sigma", "beta", "k", "lam"))
        head = (f"at the sets where the paper quotes them (config.yaml errata: parameter_sets):\n"
                f"  lambda_cr,SN, lambda_cr,H at fig6_8: {a}\n  A_cr,SMR at fig13: {b}")
        return head + "\n" + report(sets)
    name = args.paper_set or DEFAULT_SET
    values = {**parameter_set(cfg, name), "lam": 0.0, "A": 0.0, **given}
    p = Params.from_mapping(values)
    shown = [n for n in THRESHOLD_PARAMETERS if n != "lam" or "lam" in given]
    head = f"at {describe_params(p, shown)} (parameter set {name}" + (
        f" with {', '.join(given)} given)" if given else ")")
    return head + "\n" + format_thresholds(thresholds_at(p, lam_given="lam" in given))


def main(argv=None) -> int:
    """``python -m sloshrom.pipeline.thresholds [--config FILE] [--paper-set NAME] [--eps X ...]``."""
    parser = argparse.ArgumentParser(
        prog="python -m sloshrom.pipeline.thresholds",
        description="lambda_cr,SN (17), lambda_cr,H (25), A_cr,SMR (45): closed form and numerical route, at "
                    "the paper's sets or at --paper-set NAME with --eps --sigma --beta --k --lam given",
        epilog="example: python -m sloshrom.pipeline.thresholds --paper-set fig13 --lam 0.2 "
               "(the same as: sloshrom thresholds ...)")
    add_arguments(parser)
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        print(thresholds_text(args))
    except (ParameterError, ConfigError) as exc:
        for line in str(exc).splitlines():
            print(f"{parser.prog}: error: {line}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
