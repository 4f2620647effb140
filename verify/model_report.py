"""The per-model report of ``verify model FILE --report DIR``: REPORT.md, report.tex, model.json, figures/.

:func:`model_report_data` gathers everything shown (the model's data with its formulas from
``sympy.latex``, the :class:`~proofs_check.prediction.Prediction`, the figures, a metadata block with
versions and the seed); :func:`render_model_markdown` and :func:`render_model_latex` are pure
functions of that dict; :func:`write_model_report` draws the figures and writes the files. The output
is deterministic: no timestamps, no absolute paths, one float format (:data:`FLOAT_FORMAT`).

Paper: eq:reduced, hyp:A1 - hyp:stiffbody, th:Massera_red, th:attractor_viscous, th:attractor_stiff,
prop:incomp, fig:crawler.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel
from proofs_check.prediction import Prediction

from verify import latex as vlatex
from verify import markdown as vmd
from verify.report import FigureRef

#: the one float format of the report's text (JSON keeps full precision)
FLOAT_FORMAT = "{:.8g}"
#: explicit reduced equations are shown up to this n; beyond, the general form eq:reduced only
EXPLICIT_MAX_N = 8
#: periods and samples per period of the solutions drawn in the figures
FIGURE_PERIODS = 10
FIGURE_SAMPLES_PER_PERIOD = 100
#: shape components drawn at most (long chains would make the shape panel unreadable)
FIGURE_MAX_SHAPE_ROWS = 4
#: every how many periods the growth table prints max |z|
GROWTH_TABLE_STRIDE = 5

_CONFIRMED = {True: "confirmed", False: "not confirmed", None: "undecided"}


# ------------------------------------------------------------------ data


def _num(x: Any) -> str:
    """One number (or a JSON non-finite string) in the report's float format."""
    if isinstance(x, bool) or x is None:
        return str(x)
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        return FLOAT_FORMAT.format(x)
    return str(x)


def _value(x: Any) -> str:
    """A constant or witness value: numbers formatted, lists as [a, b], dicts as k = v."""
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_value(v) for v in x) + "]"
    if isinstance(x, dict):
        # sorted: the text must not depend on key order (model.json is written with sorted keys)
        return ", ".join(f"{k} = {_value(x[k])}" for k in sorted(x))
    return _num(x)


def general_form_latex(n: int) -> list[str]:
    """eq:reduced in matrix form, from sympy.latex of matrix symbols of the right shapes.

    Paper: eq:reduced.
    """
    z = sp.MatrixSymbol("z", n - 1, 1)
    v = sp.MatrixSymbol("v", n, 1)
    P = sp.MatrixSymbol("P", n - 1, n)
    M = sp.MatrixSymbol(r"\mathbb{M}", n, n)
    A = sp.MatrixSymbol(r"\Ash", n - 1, n - 1)
    F = sp.MatrixSymbol("F(t, v)", n, 1)
    ell = sp.MatrixSymbol(r"\ell(t)", n, 1)
    zdot = sp.MatrixSymbol(r"\dot{z}", n - 1, 1)
    vdot = sp.MatrixSymbol(r"\dot{v}", n, 1)
    first = sp.Eq(zdot, P * v, evaluate=False)
    second = sp.Eq(sp.MatAdd(M * vdot, F, P.T * A * z, -ell, evaluate=False), sp.ZeroMatrix(n, 1), evaluate=False)
    return [sp.latex(first, order="none"), sp.latex(second, order="none")]


def describe(model: CrawlerModel) -> dict[str, Any]:
    """The model's data, each formula also as sympy.latex, and its reduced system (explicit for n <= 8).

    Paper: eq:2n_system, eq:reduced.
    """
    n = model.n
    out: dict[str, Any] = {
        "name": model.name, "description": model.description, "n": n,
        "period": str(model.period), "period_latex": sp.latex(model.period),
        "masses": [str(m) for m in model.masses], "masses_latex": [sp.latex(m) for m in model.masses],
        "stiffness": (str(model.stiffness) if model.scalar_stiffness
                      else [[str(e) for e in row] for row in model.stiffness.tolist()]),
        "stiffness_latex": (sp.latex(model.stiffness) + r"\, I" if model.scalar_stiffness
                            else sp.latex(sp.Matrix(model.stiffness))),
        "friction": [str(law.expr) for law in model.friction],
        "friction_latex": [sp.latex(law.expr) for law in model.friction],
        "reduced_general_latex": general_form_latex(n),
    }
    if model.rest_length_template is None:
        out["rest_lengths"] = [str(L) for L in model.rest_lengths]
        out["rest_lengths_latex"] = [sp.latex(L) for L in model.rest_lengths]
    else:
        out["rest_lengths"] = {"template": str(model.rest_length_template)}
        out["rest_lengths_latex"] = [sp.latex(model.rest_length_template)]
    if model.initial is not None:
        out["initial"] = {"x": [float(x) for x in model.initial.x], "v": [float(v) for v in model.initial.v]}
    if n <= EXPLICIT_MAX_N:
        state, rhs = model.reduced_system()
        out["reduced_system_latex"] = [sp.latex(sp.Eq(sp.Symbol(rf"\dot{{{sp.latex(s)}}}"), sp.simplify(e)))
                                       for s, e in zip(state, rhs)]
    return out


def model_report_data(model: CrawlerModel, prediction: Prediction,
                      figures: list[FigureRef] | tuple[FigureRef, ...] = ()) -> dict[str, Any]:
    """Everything the report shows, as JSON data (model.json is this dict)."""
    from verify.run import package_versions

    return {
        "model": describe(model),
        "prediction": prediction.to_dict(),
        "figures": [{"label": f.label, "stem": f.stem, "title": f.title, "caption": f.caption} for f in figures],
        "metadata": {"versions": package_versions(), "seed": prediction.seed},
    }


# ------------------------------------------------------------------ Markdown


def _md_cell(text: str) -> str:
    # cells arrive escaped (vmd.escape writes \|); a pipe in inline math still needs its backslash
    return re.sub(r"(?<!\\)\|", r"\\|", text.replace("\n", " ")) if text else " "


def _md_table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(_md_cell(c) for c in row) + " |" for row in rows]
    return lines + [""]


def _cycle_rows(cycle: dict[str, Any]) -> list[tuple[str, str]]:
    """(quantity, value) rows of the limit cycle, shared by both renderers."""
    rows = [("method", str(cycle.get("method", ""))),
            ("z*(0)", _value(cycle["state0"]["z"])), ("v*(0)", _value(cycle["state0"]["v"])),
            ("residual |phi_T(eta*) - eta*|", _num(cycle.get("residual"))),
            ("error estimate |eta0 - eta*|", _num(cycle.get("error_estimate")))]
    mult = cycle.get("floquet_multipliers")
    if mult is not None:
        rows.append(("Floquet multipliers", ", ".join(f"{_num(re_)}{'+' if im >= 0 else '-'}{_num(abs(im))}i"
                                                      for re_, im in mult)))
    rows += [("spectral radius rho", _num(cycle.get("spectral_radius"))),
             ("rate -log(rho)/T", _num(cycle.get("rate"))),
             ("geometric phase g*", _num(cycle.get("geometric_phase"))),
             ("mean velocity g*/T", _num(cycle.get("mean_velocity")))]
    return rows


def _hyp_rows(pred: dict[str, Any]) -> list[list[str]]:
    rows = []
    for v in pred["hypotheses"]["verdicts"]:
        why = v["evidence"] + (f" Witness: {_value(v['witness'])}." if v.get("witness") else "")
        rows.append([v["id"], v["status"], _value(v.get("constants") or {}), why])
    return rows


def _theorem_rows(pred: dict[str, Any]) -> list[list[str]]:
    return [[t["id"], t["applies"], t["predicts"], _CONFIRMED[t["confirmed"]], t["evidence"]] for t in pred["theorems"]]


def _attraction_rows(pred: dict[str, Any]) -> list[list[str]]:
    rows = []
    for k, r in enumerate(pred["attraction"]["runs"], start=1):
        if not r.get("completed"):
            rows.append([str(k), _num(r["initial_distance"]), str(r["periods"]), "failed", "", r.get("reason", "")])
            continue
        rows.append([str(k), _num(r["initial_distance"]), str(r["periods"]), _num(r["final_distance"]),
                     _num(r["fitted_rate"]), "yes" if r["converged"] else "no"])
    return rows


def _uniqueness_rows(pred: dict[str, Any]) -> list[list[str]]:
    rows = []
    for k, r in enumerate(pred["uniqueness"]["runs"], start=1):
        if r.get("found"):
            rows.append([str(k), _num(r["distance_to_cycle"]), "yes" if r["same"] else "no"])
        else:
            rows.append([str(k), "not found", r.get("reason", "")])
    return rows


def _growth_rows(growth: dict[str, Any]) -> list[list[str]]:
    per = growth.get("max_abs_z_per_period", [])
    return [[str(j), _num(per[j])] for j in range(0, len(per), GROWTH_TABLE_STRIDE)] + \
        ([[str(len(per) - 1), _num(per[-1])]] if per and (len(per) - 1) % GROWTH_TABLE_STRIDE else [])


def _model_rows(m: dict[str, Any]) -> list[tuple[str, str, list[str]]]:
    """(quantity, prose, formulas) rows of the model's data, shared by both renderers."""
    rows = [("blocks n", str(m["n"]), []), ("period T", "", [m["period_latex"]]),
            ("masses m_i", "", m["masses_latex"]), ("stiffness A_sh", "", [m["stiffness_latex"]])]
    rows.append(("rest lengths L_i(t)" if isinstance(m["rest_lengths"], list) else "rest-length template L(t, i, n)",
                 "", m["rest_lengths_latex"]))
    rows.append(("friction F_i(t, v)", "", m["friction_latex"]))
    if "initial" in m:
        rows.append(("initial state", f"x = {_value(m['initial']['x'])}, v = {_value(m['initial']['v'])}", []))
    return rows


def render_model_markdown(data: dict[str, Any]) -> str:
    """REPORT.md of one model (pure: same data, same text)."""
    m, pred = data["model"], data["prediction"]
    lines = [f"# Model report: {vmd.escape(m['name'])}", ""]
    if m.get("description"):
        lines += [vmd.escape(m["description"]), ""]
    lines += ["## Model", ""]
    lines += _md_table(["quantity", "value"],
                       [[vmd.escape(q), vmd.escape(prose) + "; ".join(vmd.inline_math(f) for f in forms)]
                        for q, prose, forms in _model_rows(m)])
    lines += ["## Reduced system (eq:reduced)", ""]
    lines += [vmd.display_math(e) + "\n" for e in m["reduced_general_latex"]]
    if "reduced_system_latex" in m:
        lines += ["Explicitly:", ""] + [vmd.display_math(e) + "\n" for e in m["reduced_system_latex"]]
    else:
        lines += [f"(n = {m['n']} > {EXPLICIT_MAX_N}: the general form only.)", ""]
    lines += ["## Hypotheses", ""]
    lines += _md_table(["hypothesis", "status", "constants", "evidence / witness"],
                       [[vmd.escape(c) for c in row] for row in _hyp_rows(pred)])
    lines += ["## Results of the paper and their confirmation", ""]
    lines += _md_table(["result", "applies", "predicts", "numerically", "evidence"],
                       [[vmd.escape(c) for c in row] for row in _theorem_rows(pred)])
    cycle = pred["cycle"]
    lines += ["## Limit cycle", ""]
    if cycle.get("found"):
        lines += _md_table(["quantity", "value"], [[vmd.escape(q), vmd.escape(v)] for q, v in _cycle_rows(cycle)])
    else:
        lines += [f"No periodic solution found: {vmd.escape(cycle.get('reason', ''))}", ""]
    att, uni = pred["attraction"], pred["uniqueness"]
    lines += ["## Attraction and uniqueness", ""]
    if att.get("computed"):
        lines += [f"Forward solutions of eq:reduced from {att['starts']} seeded random starts (seed "
                  f"{pred['seed']}); distance to the cycle at t = jT; expected rate -log(rho)/T = "
                  f"{_num(att['expected_rate'])}.", ""]
        lines += _md_table(["start", "initial distance", "periods", "final distance", "fitted rate", "converged"],
                           [[vmd.escape(c) for c in row] for row in _attraction_rows(pred)])
        lines += [f"Newton shooting from {uni['starts']} other seeded starts:", ""]
        lines += _md_table(["start", "distance to the cycle", "same cycle"],
                           [[vmd.escape(c) for c in row] for row in _uniqueness_rows(pred)])
    else:
        lines += [vmd.escape(att.get("reason", "")), ""]
    growth = pred["growth"]
    lines += ["## Horizon run and growth", ""]
    if growth.get("completed"):
        lines += [f"{growth['periods']} periods from the {vmd.escape(growth['start_is'])}: trend "
                  f"**{growth['trend']}**, slope of max \\|z\\| {_num(growth['slope_per_period'])} per period, "
                  f"ratio last/first window {_num(growth['window_ratio'])}.", ""]
        lines += _md_table(["period", "max \\|z\\|"], _growth_rows(growth))
    else:
        lines += [f"The forward integration failed: {vmd.escape(growth.get('reason', ''))}", ""]
    if data["figures"]:
        lines += ["## Figures", ""]
        for f in data["figures"]:
            lines += [f"![{vmd.escape(f['title'])}]({f['stem']}.png)", "",
                      f"**{vmd.escape(f['title'])}** (`{f['label']}`). {vmd.escape(f['caption'])}", ""]
    lines += ["## Tolerances", ""]
    lines += _md_table(["quantity", "tolerance"],
                       [[vmd.escape(k), vmd.escape(v)] for k, v in sorted(pred["tolerances"].items())])
    lines += ["## Metadata", ""]
    meta = [[f"versions.{k}", vmd.escape(str(v))] for k, v in sorted(data["metadata"]["versions"].items())]
    meta.append(["seed", str(data["metadata"]["seed"])])
    lines += _md_table(["key", "value"], meta)
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).strip() + "\n"


# ------------------------------------------------------------------ LaTeX


def _tex_table(spec: str, header: list[str], rows: list[list[str]]) -> list[str]:
    lines = [rf"\begin{{longtable}}{{@{{}}{spec}@{{}}}}", r"\toprule " + " & ".join(header) + r"\\ \midrule \endhead",
             r"\bottomrule \endlastfoot"]
    lines += [" & ".join(row) + r" \\" for row in rows]
    return lines + [r"\end{longtable}", ""]


def _id(label: str) -> str:
    """A claim or hypothesis id in typewriter type that may break after ``:`` ``/`` ``_`` (narrow columns)."""
    return r"\texttt{" + re.sub(r"(:|/|\\_)", r"\1\\allowbreak{}", vlatex.escape(label)) + "}"


def _p(width: str) -> str:
    return rf">{{\raggedright\arraybackslash}}p{{{width}}}"


def render_model_latex(data: dict[str, Any]) -> str:
    """report.tex of one model (pure: same data, same text); compiles with pdflatex."""
    m, pred = data["model"], data["prediction"]
    t = vlatex.text
    lines = [vlatex.preamble(f"Model report: {m['name']}"), r"\begin{document}", r"\maketitle", ""]
    if m.get("description"):
        lines += [t(m["description"]), ""]
    lines += [r"\section*{Model}"]
    lines += _tex_table(_p("4cm") + _p("11cm"), ["Quantity", "Value"],
                        [[t(q), t(prose) + "; ".join(vlatex.inline_math(f) for f in forms)]
                         for q, prose, forms in _model_rows(m)])
    lines += [r"\section*{Reduced system (\texttt{eq:reduced})}"]
    lines += [vlatex.display_math(e) for e in m["reduced_general_latex"]] + [""]
    if "reduced_system_latex" in m:
        lines += ["Explicitly:", ""] + [vlatex.display_math(e) for e in m["reduced_system_latex"]] + [""]
    else:
        lines += [t(f"(n = {m['n']} > {EXPLICIT_MAX_N}: the general form only.)"), ""]
    lines += [r"\section*{Hypotheses}"]
    lines += _tex_table(_p("2.4cm") + _p("1.5cm") + _p("3.6cm") + _p("6.8cm"),
                        ["Hypothesis", "Status", "Constants", "Evidence / witness"],
                        [[_id(row[0]), rf"\status{{{row[1]}}}", t(row[2]), t(row[3])] for row in _hyp_rows(pred)])
    lines += [r"\section*{Results of the paper and their confirmation}"]
    lines += _tex_table(_p("2.4cm") + _p("1.6cm") + _p("3.4cm") + _p("2.1cm") + _p("4.7cm"),
                        ["Result", "Applies", "Predicts", "Numerically", "Evidence"],
                        [[_id(row[0])] + [t(c) for c in row[1:]] for row in _theorem_rows(pred)])
    cycle = pred["cycle"]
    lines += [r"\section*{Limit cycle}"]
    if cycle.get("found"):
        lines += _tex_table(_p("5cm") + _p("10cm"), ["Quantity", "Value"], [[t(q), t(v)] for q, v in _cycle_rows(cycle)])
    else:
        lines += [t("No periodic solution found: " + cycle.get("reason", "")), ""]
    att, uni = pred["attraction"], pred["uniqueness"]
    lines += [r"\section*{Attraction and uniqueness}"]
    if att.get("computed"):
        lines += [t(f"Forward solutions of eq:reduced from {att['starts']} seeded random starts (seed {pred['seed']}); "
                    f"distance to the cycle at t = jT; expected rate -log(rho)/T = {_num(att['expected_rate'])}."), ""]
        lines += _tex_table(_p("1.1cm") + _p("2.4cm") + _p("1.4cm") + _p("2.6cm") + _p("2.4cm") + _p("2cm"),
                            ["Start", "Initial distance", "Periods", "Final distance", "Fitted rate", "Converged"],
                            [[t(c) for c in row] for row in _attraction_rows(pred)])
        lines += [t(f"Newton shooting from {uni['starts']} other seeded starts:"), ""]
        lines += _tex_table(_p("1.2cm") + _p("5cm") + _p("8cm"), ["Start", "Distance to the cycle", "Same cycle"],
                            [[t(c) for c in row] for row in _uniqueness_rows(pred)])
    else:
        lines += [t(att.get("reason", "")), ""]
    growth = pred["growth"]
    lines += [r"\section*{Horizon run and growth}"]
    if growth.get("completed"):
        lines += [t(f"{growth['periods']} periods from the {growth['start_is']}: trend {growth['trend']}, slope of "
                    f"max |z| {_num(growth['slope_per_period'])} per period, ratio last/first window "
                    f"{_num(growth['window_ratio'])}."), ""]
        lines += _tex_table(_p("2cm") + _p("5cm"), ["Period", r"max $|z|$"], _growth_rows(growth))
    else:
        lines += [t("The forward integration failed: " + growth.get("reason", "")), ""]
    if data["figures"]:
        lines += [r"\section*{Figures}", ""]
        for f in data["figures"]:
            path = f"{f['stem']}.pdf"
            lines += [r"\begin{figure}[htbp]", r"\centering",
                      rf"\IfFileExists{{{path}}}{{\includegraphics[width=\linewidth,height=0.4\textheight,"
                      rf"keepaspectratio]{{{path}}}}}{{\fbox{{Figure file \texttt{{{vlatex.escape(path)}}} not found.}}}}",
                      rf"\caption{{\textbf{{{t(f['title'])}}} (\texttt{{{vlatex.escape(f['label'])}}}). {t(f['caption'])}}}",
                      r"\end{figure}", ""]
    lines += [r"\section*{Tolerances}"]
    lines += _tex_table(_p("3cm") + _p("12cm"), ["Quantity", "Tolerance"],
                        [[vlatex.escape(k), t(v)] for k, v in sorted(pred["tolerances"].items())])
    lines += [r"\section*{Metadata}"]
    meta = [[vlatex.escape(f"versions.{k}"), vlatex.escape(str(v))] for k, v in sorted(data["metadata"]["versions"].items())]
    meta.append(["seed", str(data["metadata"]["seed"])])
    lines += _tex_table(_p("5cm") + _p("10cm"), ["Key", "Value"], meta)
    lines += [r"\end{document}"]
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).strip() + "\n"


# ------------------------------------------------------------------ figures and files


def _full_from_reduced(eta: np.ndarray, n: int) -> np.ndarray:
    """(x, v) with x_1 = 0 from (z, v) (lemma:reconst)."""
    z, v = eta[: n - 1], eta[n - 1:]
    return np.concatenate([[0.0], np.cumsum(z), v])


def _figure_starts(model: CrawlerModel, pred: dict[str, Any]) -> list[np.ndarray]:
    """Initial states (x, v) of the drawn solutions: the attraction starts, else the horizon start
    and two seeded perturbations of it."""
    n = model.n
    runs = pred["attraction"]["runs"]
    if runs:
        return [_full_from_reduced(np.array(r["start"]), n) for r in runs[:3]]
    eta = np.array(pred["growth"]["start"], dtype=float)
    rng = np.random.default_rng(pred["seed"])
    others = [eta + 0.1 * (1.0 + np.max(np.abs(eta))) * rng.uniform(-1, 1, eta.shape) for _ in range(2)]
    return [_full_from_reduced(e, n) for e in [eta, *others]]


def write_figures(model: CrawlerModel, pred: dict[str, Any], fig_dir: Path, root: Path) -> list[FigureRef]:
    """Crawler, solutions (shape, barycentre), convergence (or growth), phase portrait with the cycle.

    Paper: fig:crawler, fig:linear (the same panels for this model), th:Massera_red.
    """
    from proofs_check.dynamics.gait import trajectory_arrays
    from proofs_check.dynamics.simulate import simulate
    from verify.figures import fig_convergence, fig_crawler, fig_linear, fig_phase

    name, T, n = model.name, model.T, model.n
    refs = [fig_crawler(model, fig_dir / "crawler", label="fig:model-crawler", title=f"The crawler {name}",
                        caption=f"n = {n} blocks with their masses, joined by active elastic links.", root=root)]
    trajs = []
    for k, y0 in enumerate(_figure_starts(model, pred), start=1):
        samples = FIGURE_PERIODS * FIGURE_SAMPLES_PER_PERIOD + 1
        try:
            a = trajectory_arrays(model, tuple(y0), FIGURE_PERIODS * T, samples)
        except IntegrationError:
            continue  # a start whose solution leaves the integrable range is not drawn
        trajs.append({"t": a["t"], "z": a["z"][:FIGURE_MAX_SHAPE_ROWS], "xbar": a["barycentre"],
                      "xbar_dot": a["barycentre_velocity"], "label": f"solution {k}", "v": a["v"]})
    if trajs:
        refs.append(fig_linear([{k: v for k, v in tr.items() if k != "v"} for tr in trajs], fig_dir / "solutions",
                               period=T, label="fig:model-solutions", title=f"Solutions of {name}",
                               caption=(f"{len(trajs)} solutions over {FIGURE_PERIODS} periods: shape z(t) (at most "
                                        f"{FIGURE_MAX_SHAPE_ROWS} components), barycentre position and velocity, "
                                        "and the velocity on the last two periods."), root=root))
    att = pred["attraction"]
    done = [r for r in att["runs"] if r.get("completed")]
    if done:
        L = min(len(r["distances"]) for r in done)
        refs.append(fig_convergence(T * np.arange(L), {f"start {k}": np.array(r["distances"][:L])
                                                       for k, r in enumerate(done, start=1)},
                                    fig_dir / "convergence", ylabel=r"$|\eta(jT) - \eta^*|_\infty$",
                                    rate=att.get("expected_rate"), label="fig:model-convergence",
                                    title=f"Convergence to the cycle of {name}",
                                    caption=("Distance of forward solutions of eq:reduced to the cycle at t = jT; "
                                             "dashed: the Floquet rate -log(rho)/T."), root=root))
    elif pred["growth"].get("completed"):
        per = np.array(pred["growth"]["max_abs_z_per_period"])
        refs.append(fig_convergence(T * np.arange(len(per)), {"max |z| over the period": per}, fig_dir / "growth",
                                    ylabel=r"$\max |z|$", label="fig:model-growth", title=f"Growth of the shape of {name}",
                                    caption="No cycle was found: max |z| over each period of the horizon run.", root=root))
    if trajs:
        zs = np.array([tr["z"][0] for tr in trajs])
        zd = np.array([tr["v"][1] - tr["v"][0] for tr in trajs])
        cycle = None
        if pred["cycle"].get("found"):
            c = pred["cycle"]["state0"]
            ts = np.linspace(0.0, T, FIGURE_SAMPLES_PER_PERIOD + 1)
            tr = simulate(model, np.array(c["z"] + c["v"]), (0.0, T), coords="reduced", t_eval=ts)
            cycle = (tr.z[0], tr.v[1] - tr.v[0])
        refs.append(fig_phase(zs, zd, fig_dir / "phase", cycle=cycle, label="fig:model-phase",
                              title=f"Phase portrait of {name}",
                              caption=("The first shape component z_1 against its velocity v_2 - v_1 for the drawn "
                                       "solutions" + ("; black: the cycle." if cycle is not None else ".")), root=root))
    return refs


def write_model_report(model: CrawlerModel, prediction: Prediction, out_dir: Path, *, pdf: bool = False) -> list[Path]:
    """Write out_dir/REPORT.md, report.tex, model.json and figures/ (and report.pdf with ``pdf``).

    Returns the paths written (figures as their PNG and PDF files).
    """
    out_dir = Path(out_dir)
    fig_dir = out_dir / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    pred = prediction.to_dict()
    figures = write_figures(model, pred, fig_dir, out_dir)
    data = model_report_data(model, prediction, figures)
    written = []
    for name, text in (("REPORT.md", render_model_markdown(data)), ("report.tex", render_model_latex(data)),
                       ("model.json", json.dumps(data, sort_keys=True, indent=2, allow_nan=False) + "\n")):
        path = out_dir / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    for f in figures:
        written += [out_dir / (f.stem + ".png"), out_dir / (f.stem + ".pdf")]
    if pdf:
        from verify.pdf import build_pdf
        written.append(build_pdf(out_dir / "report.tex"))
    return written
