"""``verify recheck [DIR]``: the witnesses of a run verified again by the independent re-checker.

Reads ``DIR/*.json`` (default ``reports/witnesses``), prints one line a claim (``rechecked``,
``not rechecked: <why>``, ``rejected: <why>``) and a summary, and exits 1 when a witness is rejected.
Imports no sympy: :mod:`proofs_check.recheck` uses python-flint alone.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from proofs_check.errors import MasseraCheckError
from verify.cli.parser import ExitCode


def cmd_recheck(args: argparse.Namespace) -> int:
    from proofs_check import recheck

    directory = Path(args.dir)
    if not directory.is_dir():
        raise MasseraCheckError(f"'{args.dir}' is not a directory of witness files",
                                fix="give the witnesses directory a run wrote (reports/witnesses), or run "
                                    "'verify' first")
    outcomes = recheck.recheck_tree(directory)
    if not outcomes:
        raise MasseraCheckError(f"'{args.dir}' holds no witness file (*.json)",
                                fix="give the witnesses directory a run wrote (reports/witnesses)")
    width = max(len(c) for c in outcomes)
    counts = {recheck.RECHECKED: 0, recheck.NOT_RECHECKED: 0, recheck.REJECTED: 0}
    for claim, o in outcomes.items():
        counts[o.status] += 1
        line = o.status if o.status == recheck.RECHECKED else f"{o.status}: {o.why}"
        sys.stdout.write(f"{claim:<{width}}  {line}\n")
    sys.stdout.write(f"{counts[recheck.RECHECKED]} claims rechecked, {counts[recheck.NOT_RECHECKED]} not rechecked, "
                     f"{counts[recheck.REJECTED]} rejected\n")
    return ExitCode.NOT_HOLDS if counts[recheck.REJECTED] else ExitCode.OK
