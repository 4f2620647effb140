"""Time every symbolic check (proofs_check.checks.symbolic): seconds per check function and the total.

Baseline: the target, all symbolic checks together < 60 s on the 2-core reference machine.
Run: python benchmarks/bench_symbolic.py [--n-max N]. Each check runs once in this process, in the
order below (sympy's cache is warm for later checks, as in a real `verify` run).
"""

from __future__ import annotations

import argparse
import importlib
import sys
import time

from proofs_check.config import RunConfig

#: the target, in seconds, for all symbolic checks together
TARGET_SECONDS = 60.0
#: modules of proofs_check.checks.symbolic in the paper's order
MODULES = ("model", "relative", "massera", "resonance", "bound", "viscous", "stiff", "appendix")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-max", type=int, default=12, help="largest concrete n (default 12)")
    args = parser.parse_args(argv)
    cfg = RunConfig(n_max=args.n_max)
    total = cpu = 0.0
    rows = []
    for name in MODULES:
        mod = importlib.import_module(f"proofs_check.checks.symbolic.{name}")
        for fname in sorted(f for f, fn in vars(mod).items()
                            if f.startswith("check_") and (getattr(fn, "__module__", "") + ".").startswith(mod.__name__ + ".")):
            t0, c0 = time.perf_counter(), time.process_time()
            verdict = getattr(mod, fname)(cfg)
            dt, dc = time.perf_counter() - t0, time.process_time() - c0
            total += dt
            cpu += dc
            rows.append((f"{name}.{fname}", verdict.status.value, dt, dc))
    width = max(len(r[0]) for r in rows)
    print(f"{'check':<{width}}  {'status':<12} {'wall':>9} {'cpu':>9}")
    for label, status, dt, dc in rows:
        print(f"{label:<{width}}  {status:<12} {dt:7.2f} s {dc:7.2f} s")
    # cpu time is reported too: on a shared machine wall time grows with other sessions' load
    print(f"{'total':<{width}}  {'':<12} {total:7.2f} s {cpu:7.2f} s  (target < {TARGET_SECONDS:.0f} s wall: "
          f"{'met' if total < TARGET_SECONDS else 'MISSED'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
