"""The per-model report of ``verify model FILE --report DIR``: REPORT.md and report.tex, walked once.

The data is model.json's dict (:func:`verify.output.model_report_data`): the model's description
(:func:`proofs_check.description.describe_model`, formulas from ``sympy.latex``), the
:class:`~proofs_check.prediction.Prediction` as ``to_dict()``, the figures, a metadata block;
the prediction is read back with ``Prediction.from_dict`` and rendered from its attributes.
:func:`render_model` walks it once against a :class:`ModelWriter`; :func:`render_model_markdown` and
:func:`render_model_latex` are that walk with the Markdown and LaTeX writers. Pure: same data, same
text, numbers in :data:`verify.render.outline.MODEL_REPORT_FLOAT_FORMAT`.

Paper: eq:reduced, hyp:A1 - hyp:stiffbody, th:Massera_red, th:attractor_viscous, th:attractor_stiff,
prop:incomp, fig:crawler.
"""

from __future__ import annotations

import math
import re
from typing import Any, Protocol

from proofs_check.description import EXPLICIT_MAX_N
from proofs_check.dynamics.gait import CycleSummary
from proofs_check.prediction import HorizonRun, Prediction
from proofs_check.results import to_json_value
from verify.render import outline
from verify.render.latex import ModelLatexWriter
from verify.render.markdown import ModelMarkdownWriter
from verify.render.outline import Cell, Column, Strong

#: every how many periods the growth table prints max |z|
GROWTH_TABLE_STRIDE = 5

_CONFIRMED = {True: "confirmed", False: "not confirmed", None: "undecided"}

class ModelWriter(Protocol):
    """The pieces of the model report in one format (blocks as lists of lines)."""

    def begin(self, title: str) -> list[str]: ...

    def prose(self, text: str) -> str: ...

    def paragraph(self, parts: list[str | Strong]) -> list[str]: ...

    def section(self, title: str, ref: str = "") -> list[str]:
        """A section, with the paper's label ``ref`` it shows (``eq:reduced``) after the title."""

    def table(self, columns: list[Column], rows: list[list[Cell]]) -> list[str]: ...

    def displays(self, formulas: list[str]) -> list[str]:
        """Displayed formulas (sympy.latex), one after the other."""

    def figure(self, fig: dict[str, str]) -> list[str]: ...

    def end(self) -> list[str]: ...


# ------------------------------------------------------------------ values


def _num(x: Any) -> str:
    """One number (or a JSON non-finite string) in the report's float format."""
    if isinstance(x, bool) or x is None:
        return str(x)
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        # non-finite floats as model.json spells them (to_json_value), so a render of the typed
        # prediction and one of model.json read back agree
        return outline.MODEL_REPORT_FLOAT_FORMAT.format(x) if math.isfinite(x) else str(to_json_value(x))
    return str(x)


def _value(x: Any) -> str:
    """A constant or witness value: numbers formatted, lists as [a, b], dicts as k = v."""
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_value(v) for v in x) + "]"
    if isinstance(x, dict):
        # sorted: the text must not depend on key order (model.json is written with sorted keys)
        return ", ".join(f"{k} = {_value(x[k])}" for k in sorted(x))
    return _num(x)


# ------------------------------------------------------------------ rows


def _cycle_rows(cycle: CycleSummary) -> list[tuple[str, str]]:
    """(quantity, value) rows of the limit cycle, shared by both renderers."""
    assert cycle.state0 is not None
    rows = [("method", str(cycle.method or "")),
            ("z*(0)", _value(list(cycle.state0.z))), ("v*(0)", _value(list(cycle.state0.v))),
            ("residual |phi_T(eta*) - eta*|", _num(cycle.residual)),
            ("error estimate |eta0 - eta*|", _num(cycle.error_estimate))]
    mult = cycle.floquet_multipliers
    if mult is not None:
        rows.append(("Floquet multipliers", ", ".join(f"{_num(z.real)}{'+' if z.imag >= 0 else '-'}{_num(abs(z.imag))}i"
                                                      for z in mult)))
    rows += [("spectral radius rho", _num(cycle.spectral_radius)),
             ("rate -log(rho)/T", _num(cycle.rate)),
             ("geometric phase g*", _num(cycle.geometric_phase)),
             ("mean velocity g*/T", _num(cycle.mean_velocity))]
    return rows


def _hyp_rows(pred: Prediction) -> list[list[str]]:
    rows = []
    for v in pred.hypotheses.verdicts:
        why = v.evidence + (f" Witness: {_value(v.witness)}." if v.witness else "")
        rows.append([v.id, v.status.value, _value(v.constants or {}), why])
    return rows


def _theorem_rows(pred: Prediction) -> list[list[str]]:
    return [[t.id, t.applies, t.predicts, _CONFIRMED[t.confirmed], t.evidence] for t in pred.theorems]


def _attraction_rows(pred: Prediction) -> list[list[str]]:
    rows = []
    for k, r in enumerate(pred.attraction.runs, start=1):
        if not r.completed:
            rows.append([str(k), _num(r.initial_distance), str(r.periods), "failed", "", r.reason])
            continue
        rows.append([str(k), _num(r.initial_distance), str(r.periods), _num(r.final_distance),
                     _num(r.fitted_rate), "yes" if r.converged else "no"])
    return rows


def _uniqueness_rows(pred: Prediction) -> list[list[str]]:
    rows = []
    for k, r in enumerate(pred.uniqueness.runs, start=1):
        if r.found:
            rows.append([str(k), _num(r.distance_to_cycle), "yes" if r.same else "no"])
        else:
            rows.append([str(k), "not found", r.reason])
    return rows


def _growth_rows(growth: HorizonRun) -> list[list[str]]:
    per = growth.max_abs_z_per_period
    return [[str(j), _num(per[j])] for j in range(0, len(per), GROWTH_TABLE_STRIDE)] + \
        ([[str(len(per) - 1), _num(per[-1])]] if per and (len(per) - 1) % GROWTH_TABLE_STRIDE else [])


def _model_rows(m: dict[str, Any]) -> list[list[Cell]]:
    """(quantity, value) rows of the model's data."""
    rows = [("blocks n", str(m["n"]), []), ("period T", "", [m["period_latex"]]),
            ("masses m_i", "", m["masses_latex"]), ("stiffness A_sh", "", [m["stiffness_latex"]])]
    rows.append(("rest lengths L_i(t)" if isinstance(m["rest_lengths"], list) else "rest-length template L(t, i, n)",
                 "", m["rest_lengths_latex"]))
    rows.append(("friction F_i(t, v)", "", m["friction_latex"]))
    if "initial" in m:
        rows.append(("initial state", f"x = {_value(m['initial']['x'])}, v = {_value(m['initial']['v'])}", []))
    return [[("prose", q), ("formulas", (prose, forms))] for q, prose, forms in rows]


def _prose_rows(rows: list[list[str]]) -> list[list[Cell]]:
    return [[("prose", c) for c in row] for row in rows]


def _balls(value: Any) -> str:
    """A ball ``{mid, rad}`` as ``mid +- rad``; lists and mappings of balls item by item."""
    if isinstance(value, dict) and {"mid", "rad"} <= set(value):
        return f"{_num(value['mid'])} +- {outline.format_number(value['rad'])}"
    if isinstance(value, dict):
        return "; ".join(f"{k} = {_balls(value[k])}" for k in sorted(value))
    if isinstance(value, list):
        return "(" + ", ".join(_balls(v) for v in value) + ")"
    return _num(value)


def _list(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1] if items else ""


def conclusion(data: dict[str, Any]) -> str:
    """The report's opening paragraph: which hypotheses hold, what the published results give for
    this model, how fast the computed gait moves, what is certified."""
    pred = Prediction.from_dict(data["prediction"])
    verdicts = pred.hypotheses.verdicts
    held = [v.id for v in verdicts if v.status.value == "holds"]
    failed = [v.id for v in verdicts if v.status.value in ("fails", "misprint", "gap")]
    open_ = [v.id for v in verdicts if v.status.value == "undetermined"]
    parts = [f"This model satisfies {_list(held)}" if held else "This model satisfies none of the hypotheses checked"]
    if failed:
        parts[-1] += f" but not {_list(failed)}"
    if open_:
        parts[-1] += f"; {_list(open_)} could not be decided"
    applies = [t for t in pred.theorems if t.applies == "yes"]
    if applies:
        groups = {True: "confirmed by the computed dynamics", False: "contradicted by the computed dynamics",
                  None: "not decided numerically"}
        said = [f"{_list([t.id for t in applies if t.confirmed is flag])} ({how})"
                for flag, how in groups.items() if any(t.confirmed is flag for t in applies)]
        parts.append("the published results that apply are " + "; ".join(said))
        gaps = [t.id for t in applies if t.proof_gap]
        if gaps:
            parts.append(f"the published proof of {_list(gaps)} has a gap this model falls into, so there the "
                         "computed dynamics are evidence, not the theorem")
        main = next((t for t in applies if t.id == "th:Massera_red"), None)
        if main is not None:
            parts.append(f"th:Massera_red predicts {main.predicts}")
    else:
        parts.append("no published result of the paper applies to it")
    cycle = pred.cycle
    if cycle.found:
        parts.append(f"the computed gait advances {_num(cycle.geometric_phase)} per period (mean velocity "
                     f"{_num(cycle.mean_velocity)}), with spectral radius {_num(cycle.spectral_radius)}")
    else:
        parts.append("no periodic gait was found: " + cycle.reason.rstrip("."))
    cert = data.get("certificate")
    if cert and cert.get("status") not in (None, "undetermined"):
        parts.append("certified (ball arithmetic): " + str(cert.get("proved", "")).rstrip("."))
    elif cert:
        parts.append("nothing is certified: " + str(cert.get("reason", cert.get("proved", ""))).rstrip("."))
    else:
        parts.append("nothing is certified here (verify model FILE --report DIR --certify adds a certificate)")
    return "; ".join(parts) + "."


def render_model(data: dict[str, Any], w: ModelWriter) -> str:
    """The model report in ``w``'s format: model, reduced system, hypotheses, results and their
    confirmation, limit cycle, attraction and uniqueness, horizon run, figures, tolerances, metadata."""
    m, pred = data["model"], Prediction.from_dict(data["prediction"])
    lines = w.begin(f"Model report: {m['name']}")
    lines += w.paragraph([Strong("Conclusion."), " " + conclusion(data)])
    if m.get("description"):
        lines += [w.prose(m["description"]), ""]
    lines += w.section("Model")
    lines += w.table([Column("quantity", "4cm"), Column("value", "11cm")], _model_rows(m))
    lines += w.section("Reduced system", ref="eq:reduced") + w.displays(m["reduced_general_latex"])
    if "reduced_system_latex" in m:
        lines += ["Explicitly:", ""] + w.displays(m["reduced_system_latex"])
    else:
        lines += w.paragraph([f"(n = {m['n']} > {EXPLICIT_MAX_N}: the general form only.)"])
    lines += w.section("Hypotheses")
    lines += w.table([Column("hypothesis", "2.4cm"), Column("status", "1.5cm"), Column("constants", "3.6cm"),
                      Column("evidence / witness", "6.8cm")],
                     [[("id", r[0]), ("status", r[1]), ("prose", r[2]), ("prose", r[3])] for r in _hyp_rows(pred)])
    lines += w.section("Results of the paper and their confirmation")
    lines += w.table([Column("result", "2.4cm"), Column("applies", "1.6cm"), Column("predicts", "3.4cm"),
                      Column("numerically", "2.1cm"), Column("evidence", "4.7cm")],
                     [[("id", r[0])] + [("prose", c) for c in r[1:]] for r in _theorem_rows(pred)])
    cycle = pred.cycle
    lines += w.section("Limit cycle")
    if cycle.found:
        lines += w.table([Column("quantity", "5cm"), Column("value", "10cm")],
                         _prose_rows([list(r) for r in _cycle_rows(cycle)]))
    else:
        lines += w.paragraph(["No periodic solution found: " + cycle.reason])
    cert = data.get("certificate")
    if cert:
        lines += w.section("Certificate", ref="th:Massera_red")
        rows = [[("prose", "status"), ("prose", str(cert.get("status", "")))],
                [("prose", "proved"), ("prose", str(cert.get("proved", "")))]]
        for key in ("state0", "geometric_phase", "mean_velocity", "spectral_radius"):
            if key in cert:
                rows.append([("prose", key.replace("_", " ")), ("prose", _balls(cert[key]))])
        consequence = cert.get("consequence")
        if isinstance(consequence, dict) and consequence.get("consequence"):
            rows.append([("prose", "consequence"), ("prose", str(consequence["consequence"]))])
        lines += w.table([Column("quantity", "4cm"), Column("enclosure (ball arithmetic)", "11cm")], rows)
    att, uni = pred.attraction, pred.uniqueness
    lines += w.section("Attraction and uniqueness")
    if att.computed:
        lines += w.paragraph([f"Forward solutions of eq:reduced from {att.starts} seeded random starts (seed "
                              f"{pred.seed}); distance to the cycle at t = jT; expected rate -log(rho)/T = "
                              f"{_num(att.expected_rate)}."])
        lines += w.table([Column("start", "1.1cm"), Column("initial distance", "2.4cm"), Column("periods", "1.4cm"),
                          Column("final distance", "2.6cm"), Column("fitted rate", "2.4cm"),
                          Column("converged", "2cm")], _prose_rows(_attraction_rows(pred)))
        lines += w.paragraph([f"Newton shooting from {uni.starts} other seeded starts:"])
        lines += w.table([Column("start", "1.2cm"), Column("distance to the cycle", "5cm"),
                          Column("same cycle", "8cm")], _prose_rows(_uniqueness_rows(pred)))
    else:
        lines += w.paragraph([att.reason])
    growth = pred.growth
    lines += w.section("Horizon run and growth")
    if growth.completed:
        lines += w.paragraph([f"{growth.periods} periods from the {growth.start_is}: trend ",
                              Strong(growth.trend), f", slope of max |z| {_num(growth.slope_per_period)} per "
                              f"period, ratio last/first window {_num(growth.window_ratio)}."])
        lines += w.table([Column("period", "2cm"), Column("max |z|", "5cm", latex_header=r"max $|z|$")],
                         [[("raw", c) for c in row] for row in _growth_rows(growth)])
    else:
        lines += w.paragraph(["The forward integration failed: " + growth.reason])
    if data["figures"]:
        lines += w.section("Figures")
        for f in data["figures"]:
            lines += w.figure(f)
    lines += w.section("Tolerances")
    lines += w.table([Column("quantity", "3cm"), Column("tolerance", "12cm")],
                     [[("key", k), ("prose", v)] for k, v in sorted(pred.tolerances.items())])
    lines += w.section("Metadata")
    meta: list[list[Cell]] = [[("key", k), ("key", str(data["metadata"][k]))]
                              for k in ("tool_commit", "paper_sha256") if k in data["metadata"]]
    meta += [[("key", f"versions.{k}"), ("key", str(v))] for k, v in sorted(data["metadata"]["versions"].items())]
    meta.append([("raw", "seed"), ("raw", str(data["metadata"]["seed"]))])
    lines += w.table([Column("key", "5cm"), Column("value", "10cm")], meta)
    lines += w.end()
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).strip() + "\n"


def render_model_markdown(data: dict[str, Any]) -> str:
    """REPORT.md of one model (pure: same data, same text)."""
    return render_model(data, ModelMarkdownWriter())


def render_model_latex(data: dict[str, Any]) -> str:
    """report.tex of one model (pure: same data, same text); compiles with pdflatex."""
    return render_model(data, ModelLatexWriter())
