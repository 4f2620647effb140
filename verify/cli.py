"""The ``verify`` command line: run the paper's claims, inspect and simulate models, write reports.

Results go to stdout, diagnostics (progress, errors) to stderr. User errors print one line,
``verify: error: <what>. <fix>``, and exit 2; a crash inside a check is a bug: its traceback is
printed and the exit code is 3.
"""

from __future__ import annotations

import argparse
import dataclasses
import enum
import json
import os
import sys
import time
import traceback
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

# The matrices here are small (dimension ~2n); BLAS threads only contend on the 2 cores the checks
# run on (measured: a 3e4-long dot product took ~5 ms threaded under load). Set before numpy loads.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from proofs_check.config import DEFAULT_SEED, RunConfig  # noqa: E402 - after the settings
from proofs_check.errors import MasseraCheckError  # noqa: E402
from proofs_check.results import ClaimResult, Status  # noqa: E402
from verify.render import text  # noqa: E402

if TYPE_CHECKING:  # the registry imports every check (sympy-heavy, ~1 s): only the commands that run claims load it
    from proofs_check.claims.registry import Claim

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
    common.add_argument("--seed", type=_seed, default=DEFAULT_SEED, help=f"seed of every random draw (default {DEFAULT_SEED})")
    common.add_argument("--thorough", action="store_true", help="larger budgets for property checks")
    common.add_argument("--quiet", action="store_true", help="no progress display on stderr")

    parser = _Parser(prog="verify", description="Verify, by running code, the claims of Gidoni & Margheri's "
                     "Massera-type theorem for a second-order crawler model.", epilog=EPILOG,
                     formatter_class=argparse.RawDescriptionHelpFormatter, parents=[common])
    parser.add_argument("--out", type=_dir_arg, default=Path("reports"), help="report directory (default: reports)")
    parser.add_argument("--strict", action="store_true", help="exit 1 when a claim is not 'holds'")
    pdf = parser.add_mutually_exclusive_group()
    pdf.add_argument("--pdf", action="store_true", help="require reports/report.pdf (an error without pdflatex); "
                     "by default it is compiled when pdflatex is installed")
    pdf.add_argument("--no-pdf", action="store_true", help="do not compile reports/report.pdf")
    parser.add_argument("--no-figures", action="store_true", help="do not draw the figures")
    parser.add_argument("--jobs", type=_positive_int, default=None, metavar="N",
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
    p.add_argument("--jobs", type=_positive_int, default=1, metavar="N",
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

    p = sub.add_parser("model", parents=[common], help="check a model: data, hypotheses (A1)-(A6), theorems, limit cycle")
    p.add_argument("model", help="a model file (TOML) or a built-in name such as paper:ex-linear")
    _add_set(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--report", type=_dir_arg, metavar="DIR", help="write REPORT.md, report.tex (and .pdf), model.json, figures")
    p.add_argument("--tol", type=_positive_float, default=1e-10, help="tolerance on the cycle's fixed point (default 1e-10)")
    p.add_argument("--data-only", action="store_true", help="only load, validate and describe (no dynamics)")
    p.add_argument("--certify", action="store_true",
                   help="also certify the gait in ball arithmetic (verify certify) and put it in the report")

    p = sub.add_parser("cycle", parents=[common], help="the limit cycle: state, multipliers, geometric phase")
    p.add_argument("model", help="a model file (TOML) or a built-in name")
    _add_set(p)
    p.add_argument("--tol", type=_positive_float, default=1e-10, help="tolerance on the fixed point (default 1e-10)")
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("certify", parents=[common], help="certified gait: periodic state, phase, spectral radius (ball arithmetic)")
    p.add_argument("model", help="a model file (TOML) or a built-in name")
    _add_set(p)
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("demo", parents=[common], help="teaching demos that walk through the paper's results")
    p.add_argument("name", nargs="?", help="resonance, competent, incompetent or contraction (none: list them)")
    p.add_argument("--out", type=_dir_arg, default=Path("reports") / "demos", help="figure directory (default reports/demos)")
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("explore", parents=[common], help="explore the paper's open question")
    p.add_argument("question", choices=["resonance"], help="resonance: can strongly monotone friction fail "
                   "to tame an internal resonance?")
    p.add_argument("--budget", type=_positive_int, default=20, help="with --two-block: friction laws to try (default 20)")
    p.add_argument("--two-block", action="store_true", help="the n = 2 search over equal odd laws (ex:resonance's "
                   "crawler) instead of the continuation through the resonances of n >= 3 chains")
    p.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("simulate", parents=[common], help="integrate a model and print the trajectory")
    p.add_argument("model", help="a model file (TOML) or a built-in name")
    _add_set(p)
    p.add_argument("--periods", type=_positive_float, required=True, help="how many periods T to integrate")
    p.add_argument("--samples", type=_positive_int, default=20, help="output samples per period (default 20)")
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="print JSON")
    fmt.add_argument("--csv", action="store_true", help="print CSV")

    p = sub.add_parser("continue", parents=[common], help="continue the limit cycle in one model parameter "
                       "(pseudo-arclength): folds, multipliers crossing the unit circle, unbounded branches")
    p.add_argument("model", help="a model file (TOML) with a [parameters] table")
    _add_set(p)
    p.add_argument("--param", required=True, type=_param_arg(with_count=False), metavar="NAME=START:STOP",
                   help="the continued parameter, e.g. w=1:3")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--plot", type=_file_arg, metavar="PATH", help="write the figure (PATH.png/.pdf, or both for a stem)")
    p.add_argument("--tol", type=_positive_float, default=1e-8, help="accuracy of each branch point (default 1e-8)")
    p.add_argument("--max-steps", type=_positive_int, default=MAX_CONTINUE_STEPS, metavar="N",
                   help=f"continuation steps at most (default {MAX_CONTINUE_STEPS})")
    p.add_argument("--amplitude-limit", type=_positive_float, default=None, metavar="FACTOR",
                   help="max|z| beyond FACTOR times its start ends the branch as unbounded (default 100)")

    p = sub.add_parser("sweep", parents=[common], help="the limit gait on a grid of one or two model parameters")
    p.add_argument("model", help="a model file (TOML) with a [parameters] table")
    _add_set(p)
    p.add_argument("--param", action="append", required=True, type=_param_arg(with_count=True),
                   metavar="NAME=START:STOP:COUNT",
                   help="a swept parameter (once or twice), e.g. A=0:10:11")
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="print JSON")
    fmt.add_argument("--csv", action="store_true", help="print CSV, one row per point")
    p.add_argument("--plot", type=_file_arg, metavar="PATH", help="write the figure (PATH.png/.pdf, or both for a stem)")
    p.add_argument("--tol", type=_positive_float, default=1e-10, help="tolerance on each fixed point (default 1e-10)")
    p.add_argument("--jobs", type=_positive_int, default=None, metavar="N",
                   help="local worker processes (default: the CPU count)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on a Dask distributed cluster (tcp://host:8786)")
    return parser


def _add_set(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", dest="set",
                   help="override a parameter of the model file's [parameters] (repeatable)")


def _overrides(args: argparse.Namespace) -> dict[str, float | str]:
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


def _positive_float(text: str) -> float:
    try:
        val = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not val > 0 or val != val or val == float("inf"):
        raise argparse.ArgumentTypeError(f"'{text}' must be a finite number > 0")
    return val


#: largest seed: numpy's legacy generators (and scipy's) take seeds 0 <= s < 2**32
MAX_SEED = 2**32 - 1


def _seed(text: str) -> int:
    try:
        val = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if not 0 <= val <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"'{text}' must be between 0 and {MAX_SEED} (2**32 - 1)")
    return val


def _dir_arg(text: str) -> Path:
    # Path("") is "." : an empty name (an unset shell variable) must not mean the current directory
    if not text.strip():
        raise argparse.ArgumentTypeError("the directory name is empty")
    return Path(text)


def _param_arg(*, with_count: bool) -> Any:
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


def _file_arg(text: str) -> Path:
    # Path("") is "." too: an empty file name must be refused, not mean the current directory
    if not text.strip():
        raise argparse.ArgumentTypeError("the file name is empty")
    return Path(text)


def _check_paths(args: argparse.Namespace) -> None:
    """Refuse, before any work, every output path the command will write that is /, in a system
    directory, reached through a symbolic link, or of the wrong kind (see :mod:`verify.files`)."""
    from verify import files, output

    if args.command is None:
        output.check_report_dir(args.out, "--out")
    elif args.command == "demo":
        files.check_tree(args.out, "--out", files=sorted(
            p.name for p in Path(args.out).glob(f"demo-{args.name}-*")) if args.name and Path(args.out).is_dir() else ())
    if getattr(args, "report", None) is not None:
        output.check_model_report_dir(args.report, "--report")
    if getattr(args, "plot", None) is not None:
        files.check_plot(args.plot, "--plot")


def _positive_int(text: str) -> int:
    try:
        val = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if val <= 0:
        raise argparse.ArgumentTypeError(f"'{text}' must be > 0")
    return val


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (see :class:`ExitCode`)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)
    cfg = RunConfig(seed=args.seed, thorough=args.thorough)
    try:
        _check_paths(args)
        if getattr(args, "paper", None) is not None:
            _compare_paper(args.paper)
        if args.command is None:
            return _cmd_all(args, cfg, argv)
        if args.command == "claims":
            return _cmd_claims(args, cfg)
        if args.command == "statements":
            return _cmd_statements(args)
        if args.command == "model":
            return _cmd_model(args)
        if args.command == "simulate":
            return _cmd_simulate(args)
        if args.command == "cycle":
            return _cmd_cycle(args)
        if args.command == "certify":
            return _cmd_certify(args)
        if args.command == "demo":
            return _cmd_demo(args)
        if args.command == "explore":
            return _cmd_explore(args)
        if args.command == "continue":
            return _cmd_continue(args)
        if args.command == "sweep":
            return _cmd_sweep(args)
        raise AssertionError(args.command)  # argparse admits only the commands above
    except MasseraCheckError as exc:
        sys.stderr.write(f"verify: error: {exc.one_line()}\n")
        return ExitCode.USAGE
    except BrokenPipeError:  # the reader of stdout went away (verify ... | head): nothing more to say
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # no second error when Python flushes stdout at exit
        return ExitCode.OK
    except OSError as exc:  # a path the user gave cannot be read or written: their input, not our bug
        where = exc.filename if exc.filename is not None else "a file"
        sys.stderr.write(f"verify: error: cannot use '{where}': {exc.strerror or exc}. Give a writable directory "
                         "(--out, --report) or a readable model file\n")
        return ExitCode.USAGE
    except _CheckCrash as crash:
        sys.stderr.write(crash.text)
        sys.stderr.write(f"verify: a check crashed in claim {crash.claim_id}: this is a bug in massera-check\n")
        return ExitCode.CRASH
    except Exception:  # noqa: BLE001 - anything else is a bug too: show it, exit 3
        sys.stderr.write(traceback.format_exc())
        sys.stderr.write("verify: internal error: this is a bug in massera-check\n")
        return ExitCode.CRASH


def entry_point() -> None:
    """The console script ``verify``."""
    sys.exit(main())


# ---------------------------------------------------------------------------- claims
class _CheckCrash(Exception):
    def __init__(self, claim_id: str, text: str) -> None:
        super().__init__(claim_id)
        self.claim_id = claim_id
        self.text = text


def _compare_paper(path: Path) -> None:
    """Print, on stderr, how the labels of the paper at ``path`` differ from the shipped index."""
    from proofs_check.paper.index import index_paper, shipped_index
    from verify.paperindex import compare

    if not path.is_file():
        raise MasseraCheckError(f"--paper {path}: not a file", fix="give the paper's LaTeX source")
    new = index_paper(path.read_text(encoding="utf-8", errors="replace"))
    diff = compare(shipped_index(), new)
    for line in diff:
        sys.stderr.write(f"paper: {line}\n")
    if diff:
        sys.stderr.write(f"paper: {len(diff)} labels differ from the version the checks were written for; "
                         "the verdicts below are for that version\n")
    elif new.sha256 != shipped_index().sha256:
        sys.stderr.write("paper: the labels agree with the checked version; the text differs elsewhere\n")
    else:
        sys.stderr.write("paper: the same source as the checked version\n")


def _revision(spec: str) -> dict:
    """The revision --with names: 'corrected' (every recorded correction) or a TOML file."""
    from proofs_check.paper.revision import corrected_revision, load_revision

    return corrected_revision() if spec == "corrected" else load_revision(spec)


def _cmd_statements(args: argparse.Namespace) -> int:
    from proofs_check import claims as registry
    from proofs_check.paper import statement, statements
    from proofs_check.paper.revision import corrected_revision, revision_toml

    if args.toml:
        print(revision_toml(corrected_revision()), end="")
        return ExitCode.OK
    chosen = [statement(registry.get(i).id) for i in args.ids] if args.ids else [s for s in statements() if s.parts]
    data = [{"id": s.id, "title": s.title,
             "parts": [{"name": p.name, "kind": p.kind, "printed": p.printed, "symbols": list(p.symbols),
                        "line": p.line, **({"corrected": p.corrected} if p.corrected else {})} for p in s.parts]}
            for s in chosen]
    if args.json:
        print(json.dumps(data, indent=2, sort_keys=True))
        return ExitCode.OK
    print(text.format_statements(data))
    return ExitCode.OK


#: a claim's status line shows its property checks' examples once it has run this long
EXAMPLES_AFTER_SECONDS = 2.0


def _run_selected(selected: list[Claim], cfg: RunConfig, quiet: bool, revision: dict | None = None,
                  jobs: int = 1, alongside: Any = None) -> tuple[list[ClaimResult], Any]:
    """The claims' results, and what ``alongside`` (a picklable callable: the figures) returned: with
    processes it runs in the pool beside the claims, otherwise after them."""
    from verify.run import ClaimCrash, run, run_parallel_with

    start = time.monotonic()
    width = max(len(c.id) for c in selected)

    live = not quiet and sys.stderr.isatty()  # a redrawn status line only on a terminal
    cfg = dataclasses.replace(cfg, jobs=jobs)  # where one claim runs alone, its property checks use the processes
    if jobs > 1:
        def done(n: int, total: int) -> None:
            if live:
                sys.stderr.write(f"\r[{n:>3}/{total} groups of claims, {jobs} processes]  {time.monotonic() - start:6.1f}s")
                sys.stderr.flush()
        try:
            results, side = run_parallel_with(selected, cfg, jobs, alongside, revision=revision, done=done)
        except ClaimCrash as crash:
            raise _CheckCrash(crash.claim_id, crash.trace) from None
        if not quiet:
            sys.stderr.write(("\r" if live else "") + f"{len(results)} claims checked in {time.monotonic() - start:.1f}s "
                             f"({jobs} processes" + (", the figures beside them" if alongside else "") + ")"
                             + (" " * width if live else "") + "\n")
        return results, side

    def progress(i: int, total: int, claim: Claim) -> None:
        if live:
            sys.stderr.write(f"\r[{i + 1:>3}/{total}] {claim.id:<{width}}  {time.monotonic() - start:6.1f}s" + " " * 40)
            sys.stderr.flush()

    current: list[tuple[int, Claim]] = []

    def examples(done: int, total: int) -> None:  # a property check of the current claim, on long runs
        if live and current and time.monotonic() - claim_start > EXAMPLES_AFTER_SECONDS:
            i, claim = current[-1]
            elapsed = time.monotonic() - claim_start
            left = elapsed / done * (total - done) if done else float("nan")
            sys.stderr.write(f"\r[{i + 1:>3}/{len(selected)}] {claim.id:<{width}}  {time.monotonic() - start:6.1f}s  "
                             f"examples {done}/{total}, ~{left:.0f}s left ")
            sys.stderr.flush()

    from proofs_check.checks.properties.runner import EXAMPLE_PROGRESS

    token = EXAMPLE_PROGRESS.set(examples)
    results: list[ClaimResult] = []
    cache: dict = {}
    try:
        for claim in selected:
            progress(len(results), len(selected), claim)
            current.append((len(results), claim))
            claim_start = time.monotonic()
            try:
                results.extend(run([claim], cfg, cache=cache, revision=revision))
            except MasseraCheckError:
                raise
            except Exception:  # noqa: BLE001 - a crash is a bug: report it with its traceback
                raise _CheckCrash(claim.id, traceback.format_exc()) from None
    finally:
        EXAMPLE_PROGRESS.reset(token)
    if not quiet:
        sys.stderr.write(("\r" if live else "") + f"{len(results)} claims checked in {time.monotonic() - start:.1f}s"
                         + (" " * width if live else "") + "\n")
    return results, (alongside() if alongside is not None else None)


def _select(ids: list[str]) -> list[Claim]:
    from proofs_check import claims as registry

    if not ids:
        return list(registry.all_claims())
    wanted = {registry.get(i).id for i in ids}  # raises with close matches on an unknown id
    return [c for c in registry.all_claims() if c.id in wanted]  # the paper's order


def _strict_code(results: list[ClaimResult], strict: bool) -> int:
    if strict and any(r.status is not Status.HOLDS for r in results):
        return ExitCode.NOT_HOLDS
    return ExitCode.OK


def _cmd_claims(args: argparse.Namespace, cfg: RunConfig) -> int:
    from proofs_check import claims as registry

    if args.list:
        for c in registry.all_claims():
            print(f"{c.id:<28} {c.kind.value:<12} {c.title}")
        return ExitCode.OK
    revision = _revision(args.revision) if args.revision else None
    selected = _select(args.ids) if args.ids or revision is None else _select(sorted(revision))
    if args.scheduler:
        cfg = dataclasses.replace(cfg, scheduler=args.scheduler)
    results, _ = _run_selected(selected, cfg, args.quiet, revision, jobs=args.jobs)
    if args.json:
        print(json.dumps([r.to_dict() for r in results], indent=2, sort_keys=True))
    else:
        print(text.format_table(results))
    return _strict_code(results, args.strict)


def _cmd_all(args: argparse.Namespace, cfg: RunConfig, argv: list[str]) -> int:
    from verify import files, output

    import functools

    from proofs_check.parallel import default_jobs
    from verify.run import run_metadata

    if args.scheduler:
        cfg = dataclasses.replace(cfg, scheduler=args.scheduler)
    metadata = run_metadata(cfg, argv)  # the checkout as it was before this run rewrote reports/
    jobs = args.jobs or default_jobs()
    # the paper's figures do not depend on the claims' results: with processes they are drawn in the
    # pool beside the claims (the output directory is checked first, so a bad --out fails at once)
    draw = None
    if not args.no_figures and jobs > 1:
        files.make_dir(args.out)  # checked already (_check_paths)
        draw = functools.partial(output.paper_figures, args.out)
    results, figs = _run_selected(_select([]), cfg, args.quiet, jobs=jobs, alongside=draw)
    print(text.format_findings(results))
    print()
    print(text.format_table(results))
    import shutil

    pdf = args.pdf or (not args.no_pdf and shutil.which("pdflatex") is not None)
    if not pdf and not args.no_pdf:
        sys.stderr.write("note: pdflatex not found, reports/report.pdf not built (install: apt-get install "
                         "texlive-latex-base texlive-latex-recommended texlive-latex-extra)\n")
    if shutil.which("dot") is None:
        sys.stderr.write("note: Graphviz's dot not found, reports/blueprint.html and the blueprint figure not "
                         "written (install: apt-get install graphviz)\n")
    written = output.write_reports(results, cfg, argv, out=args.out, figures=not args.no_figures, pdf=pdf,
                                   drawn=figs, metadata=metadata)
    for path in written:
        sys.stderr.write(f"wrote {path}\n")
    return _strict_code(results, args.strict)


# ---------------------------------------------------------------------------- models
#: the keys of the model's description that ``verify model --json`` prints (the LaTeX forms are the report's)
MODEL_JSON_KEYS = ("name", "description", "n", "period", "masses", "stiffness", "rest_lengths", "friction",
                   "initial", "reduced_system", "reduced_system_latex")


def model_json(model: Any, prediction: Any | None) -> dict[str, Any]:
    """The JSON of ``verify model``: the data, and with a prediction ``hypotheses`` keyed by id,
    ``theorems``, ``cycle``, ``attraction``, ``uniqueness``, ``growth`` and ``tolerances``."""
    from proofs_check.description import CLI_EXPLICIT_MAX_N, describe_model

    desc = describe_model(model, explicit_max_n=CLI_EXPLICIT_MAX_N)
    out = {k: desc[k] for k in MODEL_JSON_KEYS if k in desc}
    if prediction is not None:
        pred = prediction.to_dict()
        out["hypotheses"] = {v["id"]: v for v in pred["hypotheses"]["verdicts"]}
        for key in ("theorems", "cycle", "attraction", "uniqueness", "growth", "tolerances", "seed"):
            out[key] = pred[key]
    return out


def _cmd_model(args: argparse.Namespace) -> int:
    from proofs_check.modelfile import load_model

    model = load_model(args.model, _overrides(args))
    prediction = None
    if not args.data_only:
        from proofs_check.prediction import predict_and_confirm

        prediction = predict_and_confirm(model, tol=args.tol, seed=args.seed)
    info = model_json(model, prediction)
    if args.report is not None:
        import shutil

        from verify.output import write_model_report

        assert prediction is not None or not args.data_only
        if prediction is None:
            raise MasseraCheckError("--report needs the dynamics", fix="drop --data-only")
        cert = None
        if args.certify:
            from proofs_check.certificate import certify_gait

            cert = certify_gait(model)
        for path in write_model_report(model, prediction, args.report, pdf=shutil.which("pdflatex") is not None,
                                       certificate=cert):
            sys.stderr.write(f"wrote {path}\n")
    if args.json:
        print(json.dumps(info, indent=2, sort_keys=True, allow_nan=False, default=str))
        return ExitCode.OK
    print(text.format_model(info, prediction))
    return ExitCode.OK


def _cmd_simulate(args: argparse.Namespace) -> int:
    import numpy as np

    from proofs_check.modelfile import load_model
    from proofs_check.dynamics.simulate import simulate

    model = load_model(args.model, _overrides(args))
    if args.periods > MAX_SIMULATE_PERIODS:
        raise MasseraCheckError(f"--periods {args.periods:g} periods of integration exceed the limit of "
                                f"{MAX_SIMULATE_PERIODS} periods", fix=f"use --periods <= {MAX_SIMULATE_PERIODS}")
    horizon = args.periods * model.T
    count = int(round(args.periods * args.samples)) + 1
    if count > MAX_SIMULATE_SAMPLES:
        raise MasseraCheckError(f"--periods {args.periods:g} x --samples {args.samples} = {count - 1} output samples "
                                f"exceed the limit of {MAX_SIMULATE_SAMPLES}", fix="use fewer periods or samples")
    t_eval = np.linspace(0.0, horizon, count)
    n = model.n
    y0 = np.concatenate([np.array(model.initial.x), np.array(model.initial.v)]) if model.initial else np.zeros(2 * n)
    traj = simulate(model, y0, (0.0, horizon), coords="full", t_eval=t_eval)
    names = [f"x{i + 1}" for i in range(n)] + [f"v{i + 1}" for i in range(n)]
    if args.json:
        print(json.dumps({"model": model.name, "t": traj.t.tolist(),
                          **{name: traj.y[i].tolist() for i, name in enumerate(names)}}, indent=1))
    else:
        print(text.format_samples(names, traj.t, traj.y, "," if args.csv else " "))
    return ExitCode.OK


def _cmd_cycle(args: argparse.Namespace) -> int:
    from proofs_check.modelfile import load_model
    from proofs_check.prediction import gated_cycle_summary

    model = load_model(args.model, _overrides(args))
    summary = gated_cycle_summary(model, tol=args.tol)  # found = False, with the reason, outside hyp:A1/A2
    if args.json:
        print(json.dumps({"model": model.name, "cycle": summary.to_dict()}, indent=2, sort_keys=True))
        return ExitCode.OK
    print(text.format_cycle(summary))
    return ExitCode.OK


def _cmd_certify(args: argparse.Namespace) -> int:
    from proofs_check.certificate import certify_gait
    from proofs_check.modelfile import load_model

    model = load_model(args.model, _overrides(args))
    gait = certify_gait(model)
    cert, viscous = gait.to_dict(), gait.viscous
    if args.json:
        print(json.dumps(cert, indent=2, sort_keys=True))
        return ExitCode.OK
    if viscous:
        print(text.format_certificate(model.name, cert))
    else:  # the nonlinear certificate has no det Phi(T) line; its balls in the same format
        print(f"certified gait of {model.name} (Krawczyk, ball arithmetic, python-flint/Arb): {cert['status']}")
        for key in ("spectral_radius", "geometric_phase", "mean_velocity"):
            if key in cert:
                print(f"  {key.replace('_', ' '):<18} {cert[key]['mid']:.15g} +- {cert[key]['rad']:.2e}")
    print(f"  proved: {cert['proved']}")
    if cert.get("consequence"):
        c = cert["consequence"]
        how = f" ({c['strength']}, {c['scope']})" if c["applies"] else ""
        print(f"  consequence{how}: {c['consequence']}")
    return ExitCode.OK


def _cmd_continue(args: argparse.Namespace) -> int:
    from proofs_check.family_continuation import continue_family
    from proofs_check.modelfile import model_family
    from verify.render.continuation import format_branch

    axis = args.param
    result = continue_family(model_family(args.model), axis.name, axis.start, axis.stop, overrides=_overrides(args),
                             tol=args.tol, max_steps=args.max_steps, amplitude_limit=args.amplitude_limit)
    if args.plot is not None:
        from verify.continuation_figures import save_branch_plot

        for path in save_branch_plot(result.branch, args.plot):
            sys.stderr.write(f"wrote {path}\n")
    if args.json:
        print(json.dumps({"continuation": result.to_dict()}, indent=1, allow_nan=False, default=str))
    else:
        print(format_branch(result.branch, a4=result.a4))
    return ExitCode.OK


def _cmd_sweep(args: argparse.Namespace) -> int:
    from proofs_check.modelfile import model_family
    from proofs_check.parallel import default_jobs
    from proofs_check.sweep import run_sweep

    axes = list(args.param)
    family = model_family(args.model)
    overrides = _overrides(args)
    family.values(**overrides)  # an unknown name or a bad value fails here, before any work
    live = not args.quiet and sys.stderr.isatty()
    start = time.monotonic()

    def progress(done: int, total: int) -> None:
        elapsed = time.monotonic() - start
        left = elapsed / done * (total - done) if done else float("nan")
        sys.stderr.write(f"\r[{done:>5}/{total} points]  {elapsed:7.1f}s elapsed, ~{left:7.1f}s left ")
        sys.stderr.flush()

    sweep = run_sweep(family, axes, fixed=overrides, tol=args.tol, jobs=args.jobs or default_jobs(),
                      scheduler=args.scheduler, progress=progress if live else None)
    if live:
        sys.stderr.write("\n")
    if args.plot is not None:
        from verify.sweep_figures import save_sweep_plot

        for path in save_sweep_plot(sweep, args.plot):
            sys.stderr.write(f"wrote {path}\n")
    if args.json:
        print(json.dumps(sweep.to_dict(), indent=1, sort_keys=False, allow_nan=False, default=str))
    else:
        print(_sweep_table(sweep, "," if args.csv else " "))
    return ExitCode.OK


def _sweep_table(sweep: Any, sep: str) -> str:
    """One row per point: the parameters, found, g*/T, rho, method, the varying/shaded verdicts, the
    theorems that apply (';'-joined) and the reason of a point without a cycle."""
    hyps = list(dict.fromkeys(h for p in sweep.points for h in p.hypotheses))
    head = [a.name for a in sweep.axes] + ["found", "mean_velocity", "spectral_radius", "method", *hyps,
                                           "theorems", "reason"]
    num = lambda x: "" if x is None else f"{x:.15g}"  # noqa: E731
    rows = [sep.join(head)]
    for p in sweep.points:
        cells = [num(p.parameters[a.name]) for a in sweep.axes] + [str(p.found).lower(), num(p.mean_velocity),
                 num(p.spectral_radius), p.method or "", *(p.hypotheses.get(h, "") for h in hyps),
                 ";".join(p.theorems), p.reason.replace(sep, ";") if sep == "," else p.reason.replace(" ", "_")]
        rows.append(sep.join(cells))
    return "\n".join(rows)


def _cmd_demo(args: argparse.Namespace) -> int:
    from verify.demos import DEMOS, run_demo

    if args.name is None:
        for name, demo in DEMOS.items():
            print(f"{name:<12} {demo.title}  ({demo.section})")
        return ExitCode.OK
    result = run_demo(args.name, args.out)
    if args.json:
        print(json.dumps(result.to_dict(), indent=2, sort_keys=True, default=str))
    else:
        print(text.format_demo(result))
    return ExitCode.OK


def _cmd_explore(args: argparse.Namespace) -> int:
    from proofs_check.explore import explore_resonance

    if args.budget > MAX_EXPLORE_BUDGET:
        raise MasseraCheckError(f"--budget {args.budget} friction laws exceed the limit of {MAX_EXPLORE_BUDGET} "
                                "friction laws (each costs about a second)", fix=f"use --budget <= {MAX_EXPLORE_BUDGET}")
    if not args.two_block:
        # n >= 3 chains with asymmetric, time-dependent (A4) laws, continued through their resonances
        from proofs_check.explore import DEFAULT_CHAINS, THOROUGH_CHAINS, explore_chain_resonance
        from verify.render.continuation import format_chain_exploration

        chains = explore_chain_resonance(seed=args.seed, sizes=THOROUGH_CHAINS if args.thorough else DEFAULT_CHAINS)
        if args.json:
            print(json.dumps(chains.to_dict(), indent=1, allow_nan=False, default=str))
        else:
            print(format_chain_exploration(chains))
        return ExitCode.OK
    result = explore_resonance(budget=args.budget, seed=args.seed)
    if args.json:
        print(json.dumps(result.to_dict(), indent=2, sort_keys=True, default=str))
    else:
        print(text.format_explore(result))
    return ExitCode.OK
