"""Examples per second of every property check (proofs_check.checks.properties), and of the whole verify run.

Baseline: verify's default budgets must keep the full run under 3 minutes; this
prints, per check, the drawn examples, the seconds and the examples per second, at the default budget
and at a larger one, so the cost of --thorough can be predicted (seconds = examples / rate).

With ``--jobs N`` (default 2) the larger budget also runs with its drawn examples in N processes
(the property checks' drawn models in parallel) and prints, per check, the parallel
seconds, the ratio parallel/serial measured in this one run (worker start-up included) and whether
the two verdicts are identical (they must be).

Run: python benchmarks/bench_properties.py [--examples N] [--jobs N]
"""

from __future__ import annotations

import argparse
import dataclasses
import time

from proofs_check.checks.properties.s2_model import check_prop_energy
from proofs_check.checks.properties.s4_massera import check_prop_contraction
from proofs_check.checks.properties.s5_bound import check_prop_stiff_dissipative, check_prop_viscous
from proofs_check.checks.properties.s6_viscous import check_prop_incomp
from proofs_check.checks.properties.s7_stiff import check_prop_stiff_dotV
from proofs_check.config import RunConfig

CHECKS = (check_prop_contraction, check_prop_stiff_dotV,
          check_prop_stiff_dissipative, check_prop_viscous, check_prop_incomp,
          check_prop_energy)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=30, help="examples per check in the second run (default 30)")
    parser.add_argument("--jobs", type=int, default=2, help="processes of the parallel run (default 2; 1: none)")
    args = parser.parse_args(argv)
    print(f"{'check':<32} {'budget':>8} {'examples':>9} {'seconds':>8} {'examples/s':>11}  "
          + (f"{'jobs ' + str(args.jobs):>8} {'ratio':>6} identical" if args.jobs > 1 else ""))
    for label, cfg in (("default", RunConfig()), (str(args.examples), RunConfig(examples=args.examples))):
        total = total_parallel = 0.0
        for check in CHECKS:
            start = time.perf_counter()
            verdict = check(cfg)
            seconds = time.perf_counter() - start
            total += seconds
            count = verdict.details.get("examples", 0)
            line = (f"{check.__name__:<32} {label:>8} {count:>9} {seconds:>8.2f} {count / seconds:>11.2f}  "
                    f"{verdict.status.value:<6}")
            if args.jobs > 1 and label != "default":
                start = time.perf_counter()
                parallel = check(dataclasses.replace(cfg, jobs=args.jobs))
                elapsed = time.perf_counter() - start
                total_parallel += elapsed
                line += f" {elapsed:>8.2f} {elapsed / seconds:>6.2f} {'yes' if parallel == verdict else 'NO'}"
            print(line)
        summary = f"{'all property checks':<32} {label:>8} {'':>9} {total:>8.2f}"
        if total_parallel:
            summary += f" {'':>11}  {'':<6} {total_parallel:>8.2f} {total_parallel / total:>6.2f}"
        print(summary)
    return 0


if __name__ == "__main__":  # the guard the spawned workers of --jobs need
    raise SystemExit(main())
