"""Benchmark of the teaching notebook (examples/gait-explorer.ipynb): how long its cells take headless.

The notebook must stay quick enough to teach with (target: all cells in <= 60 s on 2 cores). The cells'
time is measured with nbclient's per-cell hooks (the kernel's start is left out: on a shared machine it
alone can take minutes), and set against a baseline run in this process: the two-block gait and its
Floquet multipliers, as the notebook's first computing cell finds them. The ratio is the figure to watch
(a notebook change that makes it grow has made the cells slower than the computation they show).

    PYTHONPATH=. python3 benchmarks/bench_notebook.py     (or after pip install -e '.[test]')
"""

from __future__ import annotations

import pathlib
import time

import nbclient
import nbformat

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "examples" / "gait-explorer.ipynb"
TARGET_SECONDS = 60


def baseline() -> float:
    """The two-block crawler's gait and multipliers (the notebook's cell 3), timed in this process."""
    import numpy as np
    import sympy as sp

    from proofs_check.dynamics.floquet import floquet
    from proofs_check.dynamics.periodic import find_cycle
    from proofs_check.friction import smooth_directional
    from proofs_check.model import CrawlerModel
    from proofs_check.symbols import T

    w = sp.Rational(repr(float(2 * np.pi)))
    law = smooth_directional(sp.Integer(2), sp.Integer(1), sp.Rational(1, 5))
    model = CrawlerModel(name="2-block crawler", period=2 * sp.pi / w, masses=(sp.Integer(1),) * 2,
                         stiffness=sp.Integer(10), friction=(law,) * 2,
                         rest_lengths=(sp.Rational(1, 2) * sp.sin(w * T - sp.pi),))
    t0 = time.perf_counter()
    orbit = find_cycle(model, tol=1e-8)
    floquet(model, orbit)
    return time.perf_counter() - t0


def cells() -> dict[int, float]:
    """Each code cell's seconds, headless (Agg), in a fresh python3 kernel."""
    import os

    os.environ["MPLBACKEND"] = "Agg"
    nb = nbformat.read(NOTEBOOK, as_version=4)
    began: dict[int, float] = {}
    took: dict[int, float] = {}
    client = nbclient.NotebookClient(
        nb, timeout=600, kernel_name="python3",
        on_cell_execute=lambda cell, cell_index: began.__setitem__(cell_index, time.perf_counter()),
        on_cell_executed=lambda cell, cell_index, execute_reply: took.__setitem__(
            cell_index, time.perf_counter() - began[cell_index]))
    client.execute()
    return took


def main() -> None:
    base = baseline()
    took = cells()
    total = sum(took.values())
    print(f"baseline (two-block gait + multipliers): {base:.2f} s")
    print(f"notebook cells: {total:.1f} s (target <= {TARGET_SECONDS} s), ratio to the baseline {total / base:.1f}; "
          "per cell " + ", ".join(f"{i}: {s:.1f} s" for i, s in sorted(took.items())))


if __name__ == "__main__":
    main()
