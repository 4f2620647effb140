"""Benchmark: the limit cycle to 1e-10 by proofs_check.dynamics.periodic against brute-force forward integration.

Baseline (what a user would do): integrate period after period with solve_ivp (DOP853, rtol = atol =
1e-12) until the state at multiples of T is within 1e-10 of the limit (the limit taken from our
solver, so the baseline's stopping rule is its TRUE error, not its increment). Where the baseline
would run for minutes (n >= 100), it is estimated as (periods needed) x (measured cost per period),
with the periods needed from the spectral radius: log(1e-10 / d0) / log(rho).

Usage::

    python benchmarks/bench_cycle.py              # all figures; n = 10,000 included (~ 10 s)
    python benchmarks/bench_cycle.py --quick      # skip n = 10,000 and the cost-exponent sweep
    python benchmarks/bench_cycle.py --brute-100  # also run the n = 100 baseline (~ 15 s)
    python benchmarks/bench_cycle.py --files      # only the model-file table : `verify cycle`
                                                  # as a subprocess, n = 2 ... 100,000, both file forms
    python benchmarks/bench_cycle.py --files --max-n 10000   # the same without n = 100,000

The file table writes the chain as a model file in both forms (an explicit per-link list of n-1
rest-length expressions, as a generating script writes it, and the one-line template in i and n),
runs ``verify cycle FILE --json`` in a fresh process (wall time includes interpreter start-up and
imports) and reads its peak memory from the child's rusage. Its baseline is brute force measured in
the same run: the cost of one period of forward integration (DOP853, rtol = atol = 1e-12) on the
same model times the periods needed for 1e-10, log(1e-10 / |eta*|) / log(rho), with rho from the
cycle's own Floquet estimate. The cost exponent is the least-squares slope of log(wall - start-up)
against log n over n = 1000 ... max n (start-up: the wall time of n = 2).

The benchmark chain: m = 1, k = 10, f = (1 + 0.5 sin 2 pi t) v + 0.3 v^3, L_i = 0.2 sin(2 pi t - 2 pi i/n), T = 1.
"""

from __future__ import annotations

import argparse
import inspect
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from proofs_check.dynamics.floquet import floquet  # noqa: E402
from proofs_check.dynamics.periodic import find_cycle  # noqa: E402
from proofs_check.examples import ex_linear  # noqa: E402
from proofs_check.friction import linear_cubic  # noqa: E402
from proofs_check.model import CrawlerModel  # noqa: E402
from proofs_check.symbols import I_SYM, N_SYM, T  # noqa: E402

TOL = 1e-10
#: cap of the actually-run baseline (periods); beyond it the baseline is estimated
BRUTE_CAP = 5000


def chain(n: int) -> CrawlerModel:
    """The benchmark chain (m = 1, k = 10, cubic viscous friction, a travelling wave of rest lengths)."""
    law = linear_cubic(1 + sp.Rational(1, 2) * sp.sin(2 * sp.pi * T), sp.Rational(3, 10))
    return CrawlerModel(name=f"chain-{n}", period=sp.Integer(1), masses=(sp.Integer(1),) * n,
                        stiffness=sp.Integer(10), friction=(law,) * n,
                        rest_length_template=sp.Rational(1, 5) * sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM))


def one_period(model: CrawlerModel, eta: np.ndarray) -> np.ndarray:
    res = solve_ivp(model.reduced_rhs, (0.0, model.T), eta, method="DOP853", rtol=1e-12, atol=1e-12)
    assert res.success, res.message
    return res.y[:, -1]


def brute_force(model: CrawlerModel, eta0: np.ndarray, ref: np.ndarray, cap: int = BRUTE_CAP) -> tuple[int, float, float]:
    """Periods until |eta_k - ref| <= TOL, the wall time, and the last increment."""
    eta = eta0.copy()
    t0 = time.perf_counter()
    inc = np.inf
    for k in range(1, cap + 1):
        nxt = one_period(model, eta)
        inc = float(np.max(np.abs(nxt - eta)))
        eta = nxt
        if np.max(np.abs(eta - ref)) <= TOL:
            return k, time.perf_counter() - t0, inc
    return -1, time.perf_counter() - t0, inc


def best_time(fn, repeat: int = 3) -> tuple[float, object]:
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def cost_per_period(model: CrawlerModel, eta: np.ndarray, periods: int = 3) -> float:
    t0 = time.perf_counter()
    for _ in range(periods):
        eta = one_period(model, eta)
    return (time.perf_counter() - t0) / periods


def periods_needed(rho: float, d0: float) -> float:
    return math.log(TOL / d0) / math.log(rho)


def subprocess_wall(n: int) -> tuple[float, str]:
    """Wall time of a fresh interpreter that imports, builds the n-chain and finds its cycle (start-up included)."""
    code = ("import time; t0 = time.perf_counter()\n"
            f"import sys; sys.path.insert(0, {str(ROOT)!r}); sys.path.insert(0, {str(ROOT / 'benchmarks')!r})\n"
            # the chain's definition is copied, not imported: this script imports scipy.integrate,
            # which the harmonic-balance path does not need and which costs ~0.5 s of start-up
            "import sympy as sp\nfrom proofs_check.friction import linear_cubic\nfrom proofs_check.model import CrawlerModel\n"
            "from proofs_check.symbols import I_SYM, N_SYM, T\nfrom proofs_check.dynamics.periodic import find_cycle\n"
            + inspect.getsource(chain)
            + f"t1 = time.perf_counter(); m = chain({n}); m.L(0.0); t2 = time.perf_counter()\n"
            f"o = find_cycle(m, tol={TOL}); t3 = time.perf_counter()\n"
            "print(f'{o.method}: {o.iterations} Newton, {o.details.get(\"nodes\")} nodes, {o.details.get(\"krylov\")} '\n"
            "      f'Krylov, error estimate {o.error_estimate:.1e}; imports {t1 - t0:.2f} s, model {t2 - t1:.2f} s, '\n"
            "      f'cycle {t3 - t2:.2f} s')")
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return time.perf_counter() - t0, out.stdout.strip()


#: chain sizes of the model-file table
FILE_NS = (2, 10, 100, 1000, 10_000, 100_000)
FRICTION_TEXT = "(1 + 0.5*sin(2*pi*t))*v + 0.3*v**3"


def write_chain_file(directory: Path, n: int, form: str) -> Path:
    """The benchmark chain as a model file: ``form`` "explicit" (n-1 rest-length texts) or "template"."""
    lines = [f'name = "chain-{n}-{form}"', "period = 1", f'masses = [{", ".join(["1"] * n)}]', "stiffness = 10",
             f'friction = "{FRICTION_TEXT}"']
    if form == "template":
        lines.append('rest_lengths = "0.2*sin(2*pi*t - 2*pi*i/n)"')
    else:
        lines.append("rest_lengths = [" + ", ".join(f'"0.2*sin(2*pi*t - 2*pi*{i}/{n})"' for i in range(1, n)) + "]")
    path = directory / f"chain-{n}-{form}.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def run_verify_cycle(path: Path) -> tuple[float, float, dict]:
    """Wall seconds, peak resident memory (MB) and the JSON of ``verify cycle PATH --json`` in a fresh process."""
    import json
    import os
    import tempfile

    cmd = [sys.executable, "-m", "verify", "cycle", str(path), "--json"]
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=out, stderr=err, cwd=ROOT)
        _, status, usage = os.wait4(proc.pid, 0)  # this child's own rusage (ru_maxrss in kB on Linux)
        wall = time.perf_counter() - t0
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        if proc.returncode != 0:
            raise RuntimeError(f"verify cycle {path.name} failed ({proc.returncode}): {err.read().decode()[-400:]}")
        return wall, usage.ru_maxrss / 1024.0, json.loads(out.read())["cycle"]


def file_table(max_n: int) -> None:
    """The model-file table: `verify cycle` on both file forms against brute force, and the cost exponent."""
    import tempfile

    print("\n## `verify cycle` on model files (fresh process: wall incl. start-up), against brute force\n")
    print("| n | form | wall (s) | peak memory (MB) | method | error estimate | rho | "
          "brute force (estimated) | ratio |")
    print("|---|---|---|---|---|---|---|---|---|")
    walls: dict[str, list[tuple[int, float]]] = {"explicit": [], "template": []}
    with tempfile.TemporaryDirectory() as tmp:
        for n in (k for k in FILE_NS if k <= max_n):
            model = chain(n)
            d = 2 * n - 1
            model.reduced_rhs(0.0, np.zeros(d))
            cpp = cost_per_period(model, np.zeros(d), periods=1 if n >= 10_000 else 3)
            for form in ("explicit", "template"):
                wall, peak, cyc = run_verify_cycle(write_chain_file(Path(tmp), n, form))
                walls[form].append((n, wall))
                rho = cyc.get("spectral_radius")
                state = np.array(cyc["state0"]["z"] + cyc["state0"]["v"])
                periods = periods_needed(rho, float(np.max(np.abs(state)))) if rho else float("nan")
                brute = periods * cpp
                print(f"| {n} | {form} | {wall:.2f} | {peak:.0f} | {cyc['method']} | {cyc['error_estimate']:.1e} | "
                      f"{rho:.8f} | {periods:.0f} periods x {cpp * 1e3:.1f} ms = {brute:.3g} s | {brute / wall:.2g}x |")
    start_up = walls["template"][0][1] if walls["template"][0][0] == 2 else 0.0
    for form, pts in walls.items():
        big = [(n, w - start_up) for n, w in pts if n >= 1000 and w > start_up]
        if len(big) >= 2:
            slope = np.polyfit(np.log([n for n, _ in big]), np.log([w for _, w in big]), 1)[0]
            print(f"\ncost exponent ({form}, n = {big[0][0]} .. {big[-1][0]}, wall minus the n = 2 start-up "
                  f"{start_up:.2f} s): {slope:.2f} (target <= 1.15)")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="skip n = 10,000 and the cost-exponent sweep")
    ap.add_argument("--brute-100", action="store_true", help="run the n = 100 baseline instead of estimating it")
    ap.add_argument("--files", action="store_true", help="only the model-file table (verify cycle, both forms)")
    ap.add_argument("--max-n", type=int, default=max(FILE_NS), help="largest n of the model-file table")
    args = ap.parse_args(argv)
    if args.files:
        file_table(args.max_n)
        return 0

    print(f"# limit cycle to {TOL:g}: proofs_check.dynamics.periodic vs brute-force forward integration\n")
    print("| case | baseline | ours | ratio | notes |")
    print("|---|---|---|---|---|")

    # ---- Example linear
    model = ex_linear()
    model.reduced_rhs(0.0, np.zeros(3))
    t_ours, orbit = best_time(lambda: find_cycle(model, tol=TOL))
    k, t_brute, _ = brute_force(model, model.initial_reduced(), orbit.state0)
    print(f"| ex:linear (n = 2) | {k} periods, {t_brute * 1e3:.1f} ms | {orbit.method}, {t_ours * 1e3:.1f} ms | "
          f"{t_brute / t_ours:.1f}x (target >= 10x) | error estimate {orbit.error_estimate:.1e} |")

    # ---- 10-block chain
    model = chain(10)
    model.reduced_rhs(0.0, np.zeros(19))
    start = np.zeros(19)
    t_sh, sh = best_time(lambda: find_cycle(model, tol=TOL, method="shooting", initial=start))
    t_hb, hb = best_time(lambda: find_cycle(model, tol=TOL, method="harmonic"))
    k, t_brute, _ = brute_force(model, start, sh.state0)
    print(f"| chain n = 10 | {k} periods, {t_brute * 1e3:.0f} ms | harmonic {t_hb * 1e3:.1f} ms; shooting "
          f"{t_sh * 1e3:.0f} ms | {t_brute / t_hb:.0f}x harmonic, {t_brute / t_sh:.1f}x shooting (target >= 5x) | "
          f"|hb - shooting| = {np.max(np.abs(hb.state0 - sh.state0)):.1e} |")

    # ---- n = 100: baseline run or estimated
    model = chain(100)
    model.reduced_rhs(0.0, np.zeros(199))
    t_hb, hb = best_time(lambda: find_cycle(model, tol=TOL))
    fl = floquet(model, hb)
    d0 = float(np.max(np.abs(hb.state0)))
    cpp = cost_per_period(model, np.zeros(199))
    est = periods_needed(fl.spectral_radius, d0)
    if args.brute_100:
        k, t_brute, inc = brute_force(model, np.zeros(199), hb.state0)
        base = f"{k} periods, {t_brute:.1f} s (run)"
    else:
        t_brute = est * cpp
        base = f"~{est:.0f} periods x {cpp * 1e3:.1f} ms = {t_brute:.1f} s (estimated)"
    print(f"| chain n = 100 | {base} | {t_hb * 1e3:.0f} ms | {t_brute / t_hb:.0f}x | rho = {fl.spectral_radius:.6f} "
          f"({'all multipliers' if fl.exact else 'Arnoldi estimate'}) |")

    # ---- n = 1000: ours in a fresh interpreter; baseline estimated
    wall, info = subprocess_wall(1000)
    model = chain(1000)
    model.reduced_rhs(0.0, np.zeros(1999))
    hb = find_cycle(model, tol=TOL)
    t0 = time.perf_counter()
    fl = floquet(model, hb)
    t_rho = time.perf_counter() - t0
    cpp = cost_per_period(model, np.zeros(1999), periods=2)
    est = periods_needed(fl.spectral_radius, float(np.max(np.abs(hb.state0))))
    inc_error = TOL / (1.0 - fl.spectral_radius)
    print(f"| chain n = 1000 | ~{est:.0f} periods x {cpp * 1e3:.1f} ms = {est * cpp / 60:.0f} min (estimated) | "
          f"{wall:.2f} s wall incl. start-up (target <= 2 s) | {est * cpp / wall:.0f}x | {info}; rho ~ "
          f"{fl.spectral_radius:.8f} (1 - rho = {1 - fl.spectral_radius:.3e}, Arnoldi, {t_rho:.1f} s); stopping "
          f"brute force at increment 1e-10 leaves a true error ~1e-10/(1 - rho) = {inc_error:.1e} |")

    if not args.quick:
        wall, info = subprocess_wall(10_000)
        print(f"| chain n = 10,000 | (estimated: ~100x the n = 1000 periods) | {wall:.2f} s wall incl. start-up "
              f"(target <= 20 s) | | {info} |")
        print("\n## cost of the cycle against n (harmonic balance, in-process, model built beforehand)\n")
        print("| n | seconds | nodes | Newton | Krylov |")
        print("|---|---|---|---|---|")
        ns, ts = [], []
        for n in (100, 300, 1000, 3000, 10_000):
            model = chain(n)
            model.L(0.0)
            t, o = best_time(lambda: find_cycle(model, tol=TOL), repeat=2)
            ns.append(n)
            ts.append(t)
            print(f"| {n} | {t:.3f} | {o.details['nodes']} | {o.iterations} | {o.details['krylov']} |")
        slope = np.polyfit(np.log(ns), np.log(ts), 1)[0]
        print(f"\ncost exponent over n = 100..10,000: {slope:.2f} (goal <= 1.2)")
        file_table(args.max_n)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
