"""Benchmark: ``verify sweep`` of a 100-block chain, 200 points, in 2 processes against serial.

The chain is proofs_check.examples.benchmark_chain(100) written as a model file whose forcing
amplitude is a parameter a (a = 0.2 is the benchmark chain), swept over a = 0.05 ... 0.4. Both runs
use the same blocks of the grid (proofs_check.sweep.BLOCK_POINTS), so their results are identical;
the script checks that and prints the wall times and their ratio, measured in this one run (the
parallel time includes starting the worker processes and their imports).

Usage::

    python benchmarks/bench_sweep.py                 # 200 points, --jobs 2 vs serial
    python benchmarks/bench_sweep.py --points 40     # a quicker look
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from proofs_check.modelfile import model_family  # noqa: E402
from proofs_check.sweep import parse_axis, run_sweep  # noqa: E402

N_BLOCKS = 100
#: benchmark_chain(n) with its amplitude 0.2 as the parameter a
CHAIN = f"""
name = "chain-{N_BLOCKS}-param"
period = 1
masses = [{", ".join(["1"] * N_BLOCKS)}]
stiffness = 10
rest_lengths = "a*sin(2*pi*t - 2*pi*i/n)"
friction = "(1 + sin(2*pi*t)/2)*v + 3/10*v**3"

[parameters]
a = 0.2
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=200)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "chain.toml"
        path.write_text(CHAIN, encoding="utf-8")
        family = model_family(path)
        axes = [parse_axis(f"a=0.05:0.4:{args.points}")]
        run_sweep(family, [parse_axis("a=0.2:0.2:1")])  # warm the caches (hypotheses of the laws) as both runs see them
        t0 = time.perf_counter()
        serial = run_sweep(family, axes, jobs=1)
        t1 = time.perf_counter()
        parallel = run_sweep(family, axes, jobs=args.jobs)
        t2 = time.perf_counter()
    same = serial.to_dict() == parallel.to_dict()
    found = sum(p.found for p in serial.points)
    print(f"sweep of a {N_BLOCKS}-block chain, {args.points} points ({found} cycles found), "
          f"methods: {sorted({p.method for p in serial.points if p.method})}")
    print(f"  serial        {t1 - t0:8.2f} s  ({(t1 - t0) / args.points * 1e3:6.1f} ms per point)")
    print(f"  --jobs {args.jobs:<6} {t2 - t1:8.2f} s  (spawned workers, their imports included)")
    print(f"  ratio parallel / serial = {(t2 - t1) / (t1 - t0):.2f}   results identical point for point: {same}")
    if not same:
        raise SystemExit("parallel results differ from the serial run")


if __name__ == "__main__":
    main()
