"""Benchmark: `verify` over the whole paper (claims, figures, reports, PDF), in N processes against one.

Both runs are fresh processes (wall time includes start-up, imports, the worker pool, the figures,
the blueprint and pdflatex where installed) writing to temporary directories; the script prints the
two wall times, their ratio, the target (<= 40 s on a 2-core machine), and whether the two
runs wrote the same claims.json (apart from the command line in its metadata) and the same figures,
byte for byte (they must: the processes change how long it takes, never what it finds).

Usage::

    python benchmarks/bench_verify.py            # --jobs 2 against --jobs 1 (about 2 minutes)
    python benchmarks/bench_verify.py --jobs 4
"""

from __future__ import annotations

import argparse
import json
import pathlib
import subprocess
import sys
import tempfile
import time

#: the target for the whole run on the 2-core machine
TARGET_SECONDS = 40.0


def run_verify(out: pathlib.Path, jobs: int) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "verify", "--out", str(out), "--quiet", "--jobs", str(jobs)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def claims(out: pathlib.Path) -> dict:
    data = json.loads((out / "claims.json").read_text())
    data.get("metadata", {}).pop("command", None)
    return data


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2, help="processes of the parallel run (default 2)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        serial_dir, parallel_dir = pathlib.Path(tmp, "serial"), pathlib.Path(tmp, "parallel")
        serial = run_verify(serial_dir, 1)
        parallel = run_verify(parallel_dir, args.jobs)
        same_claims = claims(serial_dir) == claims(parallel_dir)
        figures = sorted(p.name for p in (serial_dir / "figures").iterdir())
        same_figures = all((serial_dir / "figures" / f).read_bytes() == (parallel_dir / "figures" / f).read_bytes()
                           for f in figures)
    print(f"| run | wall (s) |\n|---|---|\n| verify --jobs 1 | {serial:.1f} |\n| verify --jobs {args.jobs} | {parallel:.1f} |")
    print(f"\nratio jobs {args.jobs} / jobs 1: {parallel / serial:.2f}; target <= {TARGET_SECONDS:.0f} s: "
          f"{'met' if parallel <= TARGET_SECONDS else 'missed'}")
    print(f"same claims.json: {'yes' if same_claims else 'NO'}; same figures ({len(figures)} files): "
          f"{'yes' if same_figures else 'NO'}")
    return 0 if same_claims and same_figures else 1


if __name__ == "__main__":
    raise SystemExit(main())
