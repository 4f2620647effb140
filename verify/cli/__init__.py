"""The ``verify`` command line: run the paper's claims, inspect and simulate models, write reports.

Results go to stdout, diagnostics (progress, errors) to stderr. User errors print one line,
``verify: error: <what>. <fix>``, and exit 2; a crash inside a check is a bug: its traceback is
printed and the exit code is 3.

- :mod:`~verify.cli.parser`: the commands, their options and argument types, the exit codes;
- :mod:`~verify.cli.inputs`: the input checked before any work (output paths, the scheduler);
- :mod:`~verify.cli.progress`: the claims run serially or in processes, with a status line;
- :mod:`~verify.cli.claims`, :mod:`~verify.cli.models`, :mod:`~verify.cli.recheck`: the commands, one
  function each;
- here: :func:`main`, which parses, checks the input and dispatches (:data:`COMMANDS`).
"""

from __future__ import annotations

import argparse
import os
import sys
import traceback
from collections.abc import Callable

# The matrices here are small (dimension ~2n); BLAS threads only contend on the 2 cores the checks
# run on (measured: a 3e4-long dot product took ~5 ms threaded under load). Set before numpy loads.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from proofs_check.config import RunConfig  # noqa: E402 - after the settings
from proofs_check.errors import MasseraCheckError  # noqa: E402
from verify.cli import claims, models, recheck  # noqa: E402
from verify.cli.inputs import check_inputs, compare_paper  # noqa: E402
from verify.cli.models import MODEL_JSON_KEYS, model_json  # noqa: E402,F401 (the public names)
from verify.cli.parser import ExitCode, build_parser  # noqa: E402
from verify.cli.progress import CheckCrash  # noqa: E402

Command = Callable[[argparse.Namespace, RunConfig, list[str]], int]
#: each command (None: ``verify`` alone) and the function that runs it
COMMANDS: dict[str | None, Command] = {
    None: claims.cmd_all,
    "claims": lambda args, cfg, argv: claims.cmd_claims(args, cfg),
    "statements": lambda args, cfg, argv: claims.cmd_statements(args),
    "model": lambda args, cfg, argv: models.cmd_model(args),
    "simulate": lambda args, cfg, argv: models.cmd_simulate(args),
    "cycle": lambda args, cfg, argv: models.cmd_cycle(args),
    "certify": lambda args, cfg, argv: models.cmd_certify(args),
    "demo": lambda args, cfg, argv: models.cmd_demo(args),
    "explore": lambda args, cfg, argv: models.cmd_explore(args),
    "continue": lambda args, cfg, argv: models.cmd_continue(args),
    "sweep": lambda args, cfg, argv: models.cmd_sweep(args),
    "recheck": lambda args, cfg, argv: recheck.cmd_recheck(args),
}


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (see :class:`ExitCode`)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)
    cfg = RunConfig(seed=args.seed, thorough=args.thorough)
    try:
        check_inputs(args)
        if getattr(args, "paper", None) is not None:
            compare_paper(args.paper)
        return COMMANDS[args.command](args, cfg, argv)  # argparse admits only these commands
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
    except CheckCrash as crash:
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
