"""Running the selected claims for the command line: serially (a status line per claim, and the
examples of a long property check) or in processes (a line per finished group), with a crash inside a
check kept apart from a user error (:class:`CheckCrash`: its traceback, exit 3).
"""

from __future__ import annotations

import dataclasses
import sys
import time
import traceback
from typing import TYPE_CHECKING, Any

from proofs_check.config import RunConfig
from proofs_check.errors import MasseraCheckError
from proofs_check.results import ClaimResult

if TYPE_CHECKING:  # the registry imports every check (sympy-heavy, ~1 s): only the commands that run claims load it
    from proofs_check.claims.registry import Claim


class CheckCrash(Exception):
    def __init__(self, claim_id: str, text: str) -> None:
        super().__init__(claim_id)
        self.claim_id = claim_id
        self.text = text


#: a claim's status line shows its property checks' examples once it has run this long
EXAMPLES_AFTER_SECONDS = 2.0


def run_selected(selected: list[Claim], cfg: RunConfig, quiet: bool, revision: dict | None = None,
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
            raise CheckCrash(crash.claim_id, crash.trace) from None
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
                raise CheckCrash(claim.id, traceback.format_exc()) from None
    finally:
        EXAMPLE_PROGRESS.reset(token)
    if not quiet:
        sys.stderr.write(("\r" if live else "") + f"{len(results)} claims checked in {time.monotonic() - start:.1f}s"
                         + (" " * width if live else "") + "\n")
    return results, (alongside() if alongside is not None else None)
