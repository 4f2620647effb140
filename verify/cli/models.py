"""The commands on one model: ``model``, ``simulate``, ``cycle``, ``certify``, ``continue``,
``sweep``, and the teaching ``demo`` and ``explore``. Each loads its input, calls the engine and
prints what it returned.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from proofs_check.errors import MasseraCheckError
from verify.cli.parser import MAX_EXPLORE_BUDGET, MAX_SIMULATE_PERIODS, MAX_SIMULATE_SAMPLES, ExitCode, overrides
from verify.render import text

#: the keys of the model's description that ``verify model --json`` prints (the LaTeX forms are the report's)
MODEL_JSON_KEYS = ("name", "description", "n", "period", "masses", "stiffness", "rest_lengths", "friction",
                   "initial", "reduced_system", "reduced_system_latex")


def model_json(model: Any, prediction: Any | None) -> dict[str, Any]:
    """The JSON of ``verify model``: the data, and with a prediction ``hypotheses`` keyed by id,
    ``theorems``, ``cycle``, ``attraction``, ``uniqueness``, ``growth`` and ``tolerances``."""
    from proofs_check.description import CLI_EXPLICIT_MAX_N, describe_model

    desc = describe_model(model, explicit_max_n=CLI_EXPLICIT_MAX_N)
    out = {k: desc[k] for k in MODEL_JSON_KEYS if k in desc}
    if prediction is not None:
        pred = prediction.to_dict()
        out["hypotheses"] = {v["id"]: v for v in pred["hypotheses"]["verdicts"]}
        for key in ("theorems", "cycle", "attraction", "uniqueness", "growth", "tolerances", "seed"):
            out[key] = pred[key]
    return out


def cmd_model(args: argparse.Namespace) -> int:
    from proofs_check.modelfile import load_model

    model = load_model(args.model, overrides(args))
    prediction = None
    if not args.data_only:
        from proofs_check.prediction import predict_and_confirm

        prediction = predict_and_confirm(model, tol=args.tol, seed=args.seed)
    info = model_json(model, prediction)
    if args.report is not None:
        import shutil

        from verify.output import write_model_report

        assert prediction is not None or not args.data_only
        if prediction is None:
            raise MasseraCheckError("--report needs the dynamics", fix="drop --data-only")
        cert = None
        if args.certify:
            from proofs_check.certificate import certify_gait

            cert = certify_gait(model)
        for path in write_model_report(model, prediction, args.report, pdf=shutil.which("pdflatex") is not None,
                                       certificate=cert):
            sys.stderr.write(f"wrote {path}\n")
    if args.json:
        print(json.dumps(info, indent=2, sort_keys=True, allow_nan=False, default=str))
        return ExitCode.OK
    print(text.format_model(info, prediction))
    return ExitCode.OK


def cmd_simulate(args: argparse.Namespace) -> int:
    import numpy as np

    from proofs_check.dynamics.simulate import simulate
    from proofs_check.modelfile import load_model

    model = load_model(args.model, overrides(args))
    if args.periods > MAX_SIMULATE_PERIODS:
        raise MasseraCheckError(f"--periods {args.periods:g} periods of integration exceed the limit of "
                                f"{MAX_SIMULATE_PERIODS} periods", fix=f"use --periods <= {MAX_SIMULATE_PERIODS}")
    horizon = args.periods * model.T
    count = int(round(args.periods * args.samples)) + 1
    if count > MAX_SIMULATE_SAMPLES:
        raise MasseraCheckError(f"--periods {args.periods:g} x --samples {args.samples} = {count - 1} output samples "
                                f"exceed the limit of {MAX_SIMULATE_SAMPLES}", fix="use fewer periods or samples")
    t_eval = np.linspace(0.0, horizon, count)
    n = model.n
    y0 = np.concatenate([np.array(model.initial.x), np.array(model.initial.v)]) if model.initial else np.zeros(2 * n)
    traj = simulate(model, y0, (0.0, horizon), coords="full", t_eval=t_eval)
    names = [f"x{i + 1}" for i in range(n)] + [f"v{i + 1}" for i in range(n)]
    if args.json:
        print(json.dumps({"model": model.name, "t": traj.t.tolist(),
                          **{name: traj.y[i].tolist() for i, name in enumerate(names)}}, indent=1))
    else:
        print(text.format_samples(names, traj.t, traj.y, "," if args.csv else " "))
    return ExitCode.OK


def cmd_cycle(args: argparse.Namespace) -> int:
    from proofs_check.modelfile import load_model
    from proofs_check.prediction import gated_cycle_summary

    model = load_model(args.model, overrides(args))
    summary = gated_cycle_summary(model, tol=args.tol)  # found = False, with the reason, outside hyp:A1/A2
    if args.json:
        print(json.dumps({"model": model.name, "cycle": summary.to_dict()}, indent=2, sort_keys=True))
        return ExitCode.OK
    print(text.format_cycle(summary))
    return ExitCode.OK


def cmd_certify(args: argparse.Namespace) -> int:
    from proofs_check.certificate import certify_gait
    from proofs_check.modelfile import load_model

    model = load_model(args.model, overrides(args))
    gait = certify_gait(model)
    cert, viscous = gait.to_dict(), gait.viscous
    if args.json:
        print(json.dumps(cert, indent=2, sort_keys=True))
        return ExitCode.OK
    if viscous:
        print(text.format_certificate(model.name, cert))
    else:  # the nonlinear certificate has no det Phi(T) line; its balls in the same format
        print(f"certified gait of {model.name} (Krawczyk, ball arithmetic, python-flint/Arb): {cert['status']}")
        for key in ("spectral_radius", "geometric_phase", "mean_velocity"):
            if key in cert:
                print(f"  {key.replace('_', ' '):<18} {cert[key]['mid']:.15g} +- {cert[key]['rad']:.2e}")
    print(f"  proved: {cert['proved']}")
    if cert.get("consequence"):
        c = cert["consequence"]
        how = f" ({c['strength']}, {c['scope']})" if c["applies"] else ""
        print(f"  consequence{how}: {c['consequence']}")
    return ExitCode.OK


def cmd_continue(args: argparse.Namespace) -> int:
    from proofs_check.family_continuation import continue_family
    from proofs_check.modelfile import model_family
    from verify.render.continuation import format_branch

    axis = args.param
    result = continue_family(model_family(args.model), axis.name, axis.start, axis.stop, overrides=overrides(args),
                             tol=args.tol, max_steps=args.max_steps, amplitude_limit=args.amplitude_limit)
    if args.plot is not None:
        from verify.continuation_figures import save_branch_plot

        for path in save_branch_plot(result.branch, args.plot):
            sys.stderr.write(f"wrote {path}\n")
    if args.json:
        print(json.dumps({"continuation": result.to_dict()}, indent=1, allow_nan=False, default=str))
    else:
        print(format_branch(result.branch, a4=result.a4))
    return ExitCode.OK


def cmd_sweep(args: argparse.Namespace) -> int:
    from proofs_check.modelfile import model_family
    from proofs_check.parallel import default_jobs
    from proofs_check.sweep import run_sweep

    axes = list(args.param)
    family = model_family(args.model)
    fixed = overrides(args)
    family.values(**fixed)  # an unknown name or a bad value fails here, before any work
    live = not args.quiet and sys.stderr.isatty()
    start = time.monotonic()

    def progress(done: int, total: int) -> None:
        elapsed = time.monotonic() - start
        left = elapsed / done * (total - done) if done else float("nan")
        sys.stderr.write(f"\r[{done:>5}/{total} points]  {elapsed:7.1f}s elapsed, ~{left:7.1f}s left ")
        sys.stderr.flush()

    sweep = run_sweep(family, axes, fixed=fixed, tol=args.tol, jobs=args.jobs or default_jobs(),
                      scheduler=args.scheduler, progress=progress if live else None)
    if live:
        sys.stderr.write("\n")
    if args.plot is not None:
        from verify.sweep_figures import save_sweep_plot

        for path in save_sweep_plot(sweep, args.plot):
            sys.stderr.write(f"wrote {path}\n")
    if args.json:
        print(json.dumps(sweep.to_dict(), indent=1, sort_keys=False, allow_nan=False, default=str))
    else:
        print(sweep_table(sweep, "," if args.csv else " "))
    return ExitCode.OK


def sweep_table(sweep: Any, sep: str) -> str:
    """One row per point: the parameters, found, g*/T, rho, method, the varying/shaded verdicts, the
    theorems that apply (';'-joined) and the reason of a point without a cycle."""
    hyps = list(dict.fromkeys(h for p in sweep.points for h in p.hypotheses))
    head = [a.name for a in sweep.axes] + ["found", "mean_velocity", "spectral_radius", "method", *hyps,
                                           "theorems", "reason"]
    num = lambda x: "" if x is None else f"{x:.15g}"  # noqa: E731
    rows = [sep.join(head)]
    for p in sweep.points:
        cells = [num(p.parameters[a.name]) for a in sweep.axes] + [str(p.found).lower(), num(p.mean_velocity),
                 num(p.spectral_radius), p.method or "", *(p.hypotheses.get(h, "") for h in hyps),
                 ";".join(p.theorems), p.reason.replace(sep, ";") if sep == "," else p.reason.replace(" ", "_")]
        rows.append(sep.join(cells))
    return "\n".join(rows)


def cmd_demo(args: argparse.Namespace) -> int:
    from verify.demos import DEMOS, run_demo

    if args.name is None:
        for name, demo in DEMOS.items():
            print(f"{name:<12} {demo.title}  ({demo.section})")
        return ExitCode.OK
    result = run_demo(args.name, args.out)
    if args.json:
        print(json.dumps(result.to_dict(), indent=2, sort_keys=True, default=str))
    else:
        print(text.format_demo(result))
    return ExitCode.OK


def cmd_explore(args: argparse.Namespace) -> int:
    from proofs_check.explore import explore_resonance

    if args.budget > MAX_EXPLORE_BUDGET:
        raise MasseraCheckError(f"--budget {args.budget} friction laws exceed the limit of {MAX_EXPLORE_BUDGET} "
                                "friction laws (each costs about a second)", fix=f"use --budget <= {MAX_EXPLORE_BUDGET}")
    if not args.two_block:
        # n >= 3 chains with asymmetric, time-dependent (A4) laws, continued through their resonances
        from proofs_check.explore import DEFAULT_CHAINS, THOROUGH_CHAINS, explore_chain_resonance
        from verify.render.continuation import format_chain_exploration

        chains = explore_chain_resonance(seed=args.seed, sizes=THOROUGH_CHAINS if args.thorough else DEFAULT_CHAINS)
        if args.json:
            print(json.dumps(chains.to_dict(), indent=1, allow_nan=False, default=str))
        else:
            print(format_chain_exploration(chains))
        return ExitCode.OK
    result = explore_resonance(budget=args.budget, seed=args.seed)
    if args.json:
        print(json.dumps(result.to_dict(), indent=2, sort_keys=True, default=str))
    else:
        print(text.format_explore(result))
    return ExitCode.OK
