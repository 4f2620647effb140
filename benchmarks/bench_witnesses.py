"""Benchmark of the witnesses: what recording and re-checking cost a claims run.

Runs a few claims of Sections 2, 3 and 6 twice in one process, once with the witnesses recorded and
rechecked (as ``verify`` does) and once with the export switched off, and prints the ratio (target:
recording and re-checking add at most 25 % to the symbolic checks), and the time of the re-checker alone
on what was recorded (target: the whole paper's witnesses in <= 30 s on 2 cores).

    PYTHONPATH=. python3 benchmarks/bench_witnesses.py     (or after pip install -e .)
"""

from __future__ import annotations

import time
from unittest import mock

from proofs_check import recheck
from proofs_check.claims import all_claims, run_claims
from proofs_check.config import RunConfig

CLAIMS = ("eqcrawl", "eq:Aenergy", "eq:symmetryaction", "eq:reduced", "eq:linear")
TARGET_RATIO = 1.25


def _run() -> tuple[float, list]:
    selected = [c for c in all_claims() if c.id in CLAIMS]
    t0 = time.perf_counter()
    results = run_claims(selected, RunConfig())
    return time.perf_counter() - t0, results


def main() -> None:
    _run()  # warm the caches (sympy's, the registry's imports)
    with mock.patch("proofs_check.witnesses.active", return_value=False):
        baseline, _ = _run()
    recorded, results = _run()
    witnesses = [w for r in results for c in r.checks for w in c.witnesses]
    t0 = time.perf_counter()
    outcomes = [recheck.recheck_witness(w) for w in witnesses]
    alone = time.perf_counter() - t0
    ratio = recorded / baseline
    print(f"claims {', '.join(CLAIMS)}: {baseline:.2f} s without witnesses, {recorded:.2f} s with them "
          f"(ratio {ratio:.2f}, target <= {TARGET_RATIO})")
    print(f"re-checker alone: {len(witnesses)} witnesses in {alone:.2f} s "
          f"({sum(o.status == recheck.RECHECKED for o in outcomes)} rechecked)")


if __name__ == "__main__":
    main()
