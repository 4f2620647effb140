"""The argument parser of ``verify``: the commands and their options, the argument types (each a
one-line usage error for a bad value), the exit codes and the limits a command line may ask for.

:func:`build_parser` is exposed for the tests and the documentation.
"""

from __future__ import annotations

import argparse
import enum
import sys
from pathlib import Path
from typing import Any, NoReturn

from proofs_check.config import DEFAULT_SEED
from proofs_check.errors import MasseraCheckError

EPILOG = """examples:
  verify                                  run every claim, print the table, write reports/
  verify claims eq:dotE stmt:eig-PPT      run two claims
  verify claims --list                    list the claim ids in the paper's order
  verify claims th:contrazione --json     machine-readable result
  verify model paper:ex-linear            a built-in model: data and reduced system
  verify model models/three-block-cubic.toml --json
  verify simulate paper:ex-resonance --periods 10 --csv
"""


#: most rows `verify simulate` prints (a million rows is ~100 MB of CSV; more is a mistake, not a plot)
MAX_SIMULATE_SAMPLES = 1_000_000
#: most periods `verify simulate` integrates: ~10 s for the paper's models (each period ~1 ms of
#: DOP853 steps); the integrator's own work budget (MAX_RHS_EVALUATIONS) bounds stiffer models
MAX_SIMULATE_PERIODS = 10_000
#: default steps of `verify continue` (each ~0.2-1 s for short chains)
MAX_CONTINUE_STEPS = 200
#: most friction laws `verify explore resonance` tries: each law is a ~1 s integration and shooting
MAX_EXPLORE_BUDGET = 500


class ExitCode(enum.IntEnum):
    """Exit status of ``verify``."""

    OK = 0            # every check ran (findings such as a misprint are results, not errors)
    NOT_HOLDS = 1     # --strict and some claim is not `holds`
    USAGE = 2         # bad usage or bad input (one line on stderr)
    CRASH = 3         # a check crashed: a bug; the traceback is printed


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors in the project's format."""

    def error(self, message: str) -> NoReturn:
        sys.stderr.write(f"verify: error: {message}. Run '{self.prog} --help' for usage.\n")
        raise SystemExit(ExitCode.USAGE)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``verify`` (exposed for tests and docs)."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--seed", type=seed_arg, default=DEFAULT_SEED, help=f"seed of every random draw (default {DEFAULT_SEED})")
    common.add_argument("--thorough", action="store_true", help="larger budgets for property checks")
    common.add_argument("--quiet", action="store_true", help="no progress display on stderr")

    parser = _Parser(prog="verify", description="Verify, by running code, the claims of Gidoni & Margheri's "
                     "Massera-type theorem for a second-order crawler model.", epilog=EPILOG,
                     formatter_class=argparse.RawDescriptionHelpFormatter, parents=[common])
    parser.add_argument("--version", action="version", version=f"verify (massera-check) {_version()}")
    parser.add_argument("--out", type=dir_arg, default=Path("reports"), help="report directory (default: reports)")
    parser.add_argument("--strict", action="store_true", help="exit 1 when a claim is not 'holds'")
    pdf = parser.add_mutually_exclusive_group()
    pdf.add_argument("--pdf", action="store_true", help="require reports/report.pdf (an error without pdflatex); "
                     "by default it is compiled when pdflatex is installed")
    pdf.add_argument("--no-pdf", action="store_true", help="do not compile reports/report.pdf")
    parser.add_argument("--no-figures", action="store_true", help="do not draw the figures")
    parser.add_argument("--jobs", type=positive_int, default=None, metavar="N",
                        help="run independent claims in N processes (default: the CPU count); the results are "
                             "those of a serial run")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="compute the property checks' drawn examples on a "
                        "Dask distributed cluster (tcp://host:8786); the results are those of a local run")
    parser.add_argument("--paper", type=Path, metavar="PATH", help="a version of the paper's LaTeX source: name "
                        "the labels that moved, appeared or vanished against the index the checks were written for")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)

    p = sub.add_parser("claims", parents=[common], help="run selected claims", epilog=EPILOG,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("ids", nargs="*", help="claim ids (the paper's labels); none: all")
    p.add_argument("--json", action="store_true", help="print JSON instead of the table")
    p.add_argument("--list", action="store_true", help="list the claim ids and exit")
    p.add_argument("--strict", action="store_true", help="exit 1 when a claim is not 'holds'")
    p.add_argument("--jobs", type=positive_int, default=1, metavar="N",
                   help="run independent claims in N processes (default 1); one claim: its property checks' drawn "
                        "examples in N processes; the results are those of a serial run")
    p.add_argument("--scheduler", metavar="ADDRESS", help="compute the property checks' drawn examples on a Dask "
                   "distributed cluster (tcp://host:8786); the results are those of a local run")
    p.add_argument("--with", dest="revision", metavar="FILE", help="judge the statements of FILE (TOML: "
                   "[claim-id] tables of part = \"expression\"; 'corrected' for every recorded correction) "
                   "instead of the printed ones")

    p = sub.add_parser("statements", parents=[common], help="the checkable parts of each claim's statement")
    p.add_argument("ids", nargs="*", help="claim ids (none: every claim with parts)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--toml", action="store_true", help="print the corrected parts as a revision file for --with")

    p = sub.add_parser("recheck", parents=[common], help="verify the witnesses of a run again, without sympy "
                       "(python-flint); exit 1 if one is rejected")
    p.add_argument("dir", nargs="?", default="reports/witnesses",
                   help="the witnesses directory a run wrote (default: reports/witnesses)")

    p = sub.add_parser("model", parents=[common], help="check a model: data, hypotheses (A1)-(A6), theorems, limit cycle")
    p.add_argument("model", help="a model file (TOML) or a built-in name such as paper:ex-linear")
    add_set(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--report", type=dir_arg, metavar="DIR", help="write REPORT.md, report.tex (and .pdf), model.json, figures")
    p.add_argument("--tol", type=positive_float, default=1e-10, help="tolerance on the cycle's fixed point (default 1e-10)")
    p.add_argument("--data-only", action="store_true", help="only load, validate and describe (no dynamics)")
    p.add_argument("--certify", action="store_true",
                   help="also certify the gait in ball arithmetic (verify certify) and put it in the report")

    p = sub.add_parser("cycle", parents=[common], help="the limit cycle: state, multipliers, geometric phase")
    p.add_argument("model", help="a model file (TOML) or a built-in name")
    add_set(p)
    p.add_argument("--tol", type=positive_float, default=1e-10, help="tolerance on the fixed point (default 1e-10)")
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("certify", parents=[common], help="certified gait: periodic state, phase, spectral radius (ball arithmetic)")
    p.add_argument("model", help="a model file (TOML) or a built-in name")
    add_set(p)
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("demo", parents=[common], help="teaching demos that walk through the paper's results")
    p.add_argument("name", nargs="?", help="resonance, competent, incompetent or contraction (none: list them)")
    p.add_argument("--out", type=dir_arg, default=Path("reports") / "demos", help="figure directory (default reports/demos)")
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("explore", parents=[common], help="explore the paper's open question")
    p.add_argument("question", choices=["resonance"], help="resonance: can strongly monotone friction fail "
                   "to tame an internal resonance?")
    p.add_argument("--budget", type=positive_int, default=20, help="with --two-block: friction laws to try (default 20)")
    p.add_argument("--two-block", action="store_true", help="the n = 2 search over equal odd laws (ex:resonance's "
                   "crawler) instead of the continuation through the resonances of n >= 3 chains")
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("simulate", parents=[common], help="integrate a model and print the trajectory")
    p.add_argument("model", help="a model file (TOML) or a built-in name")
    add_set(p)
    p.add_argument("--periods", type=positive_float, required=True, help="how many periods T to integrate")
    p.add_argument("--samples", type=positive_int, default=20, help="output samples per period (default 20)")
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="print JSON")
    fmt.add_argument("--csv", action="store_true", help="print CSV")

    p = sub.add_parser("continue", parents=[common], help="continue the limit cycle in one model parameter "
                       "(pseudo-arclength): folds, multipliers crossing the unit circle, unbounded branches")
    p.add_argument("model", help="a model file (TOML) with a [parameters] table")
    add_set(p)
    p.add_argument("--param", required=True, type=param_arg(with_count=False), metavar="NAME=START:STOP",
                   help="the continued parameter, e.g. w=1:3")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--plot", type=file_arg, metavar="PATH", help="write the figure (PATH.png/.pdf, or both for a stem)")
    p.add_argument("--tol", type=positive_float, default=1e-8, help="accuracy of each branch point (default 1e-8)")
    p.add_argument("--max-steps", type=positive_int, default=MAX_CONTINUE_STEPS, metavar="N",
                   help=f"continuation steps at most (default {MAX_CONTINUE_STEPS})")
    p.add_argument("--amplitude-limit", type=positive_float, default=None, metavar="FACTOR",
                   help="max|z| beyond FACTOR times its start ends the branch as unbounded (default 100)")

    p = sub.add_parser("sweep", parents=[common], help="the limit gait on a grid of one or two model parameters")
    p.add_argument("model", help="a model file (TOML) with a [parameters] table")
    add_set(p)
    p.add_argument("--param", action="append", required=True, type=param_arg(with_count=True),
                   metavar="NAME=START:STOP:COUNT",
                   help="a swept parameter (once or twice), e.g. A=0:10:11")
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="print JSON")
    fmt.add_argument("--csv", action="store_true", help="print CSV, one row per point")
    p.add_argument("--plot", type=file_arg, metavar="PATH", help="write the figure (PATH.png/.pdf, or both for a stem)")
    p.add_argument("--tol", type=positive_float, default=1e-10, help="tolerance on each fixed point (default 1e-10)")
    p.add_argument("--jobs", type=positive_int, default=None, metavar="N",
                   help="local worker processes (default: the CPU count)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on a Dask distributed cluster (tcp://host:8786)")
    return parser


def _version() -> str:
    """The installed distribution's version (pyproject.toml's), or the package's own when not installed."""
    from importlib import metadata

    try:
        return metadata.version("massera-check")
    except metadata.PackageNotFoundError:  # run from a checkout without pip install
        from proofs_check import __version__

        return __version__


def add_set(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", dest="set",
                   help="override a parameter of the model file's [parameters] (repeatable)")


def overrides(args: argparse.Namespace) -> dict[str, float | str]:
    """--set NAME=VALUE pairs (VALUE a number or a constant expression such as 2*pi)."""
    out: dict[str, float | str] = {}
    for item in getattr(args, "set", None) or []:
        name, eq, value = item.partition("=")
        if not eq or not name.strip() or not value.strip():
            raise MasseraCheckError(f"--set {item!r}: not of the form NAME=VALUE", fix="write e.g. --set A=3")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            out[name.strip()] = value.strip()  # an expression: the safe parser judges it
    return out


def positive_float(text: str) -> float:
    try:
        val = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not val > 0 or val != val or val == float("inf"):
        raise argparse.ArgumentTypeError(f"'{text}' must be a finite number > 0")
    return val


#: largest seed: numpy's legacy generators (and scipy's) take seeds 0 <= s < 2**32
MAX_SEED = 2**32 - 1


def seed_arg(text: str) -> int:
    try:
        val = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if not 0 <= val <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"'{text}' must be between 0 and {MAX_SEED} (2**32 - 1)")
    return val


def dir_arg(text: str) -> Path:
    # Path("") is "." : an empty name (an unset shell variable) must not mean the current directory
    if not text.strip():
        raise argparse.ArgumentTypeError("the directory name is empty")
    return Path(text)


def param_arg(*, with_count: bool) -> Any:
    """The argparse type of --param: a swept grid NAME=START:STOP:COUNT (``with_count``, verify sweep) or
    an interval NAME=START:STOP (verify continue), as a :class:`proofs_check.sweep.Axis`."""
    def parse(text: str) -> Any:
        from proofs_check.sweep import parse_axis

        try:
            return parse_axis(text, with_count=with_count)
        except MasseraCheckError as exc:
            raise argparse.ArgumentTypeError(exc.one_line().rstrip(".").removeprefix("--param ")) from None

    parse.__name__ = "--param"
    return parse


def file_arg(text: str) -> Path:
    # Path("") is "." too: an empty file name must be refused, not mean the current directory
    if not text.strip():
        raise argparse.ArgumentTypeError("the file name is empty")
    return Path(text)


def positive_int(text: str) -> int:
    try:
        val = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if val <= 0:
        raise argparse.ArgumentTypeError(f"'{text}' must be > 0")
    return val
