"""Tests of verify.render.model_report: the per-model report (REPORT.md, report.tex, model.json, figures).

Paper: eq:reduced, th:attractor_viscous (ex:linear's report), fig:crawler.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from proofs_check.description import EXPLICIT_MAX_N
from proofs_check.description import describe_model as describe
from proofs_check.modelfile import load_model, model_from_dict
from proofs_check.prediction import predict_and_confirm
from verify.output import write_model_report
from verify.pdf import build_pdf
from verify.render.model_report import render_model_latex, render_model_markdown

FIGURES = ("crawler", "solutions", "convergence", "phase")


def _require_pdflatex() -> None:
    """Skip without pdflatex on a developer machine; on CI (env CI set) its absence is a failure."""
    if shutil.which("pdflatex") is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is not installed on CI: the LaTeX report cannot be checked")
        pytest.skip("pdflatex not found on PATH (install texlive-latex-base/recommended/extra)")


@pytest.fixture(scope="module")
def linear_report(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[Path], object, object]:
    model = load_model("paper:ex-linear")
    pred = predict_and_confirm(model)
    out = tmp_path_factory.mktemp("ex-linear")
    return out, write_model_report(model, pred, out), model, pred


def test_files_written(linear_report) -> None:
    out, written, _, _ = linear_report
    for name in ("REPORT.md", "report.tex", "model.json"):
        assert (out / name) in written and (out / name).is_file()
    for stem in FIGURES:
        for ext in ("png", "pdf"):
            path = out / "figures" / f"{stem}.{ext}"
            assert path in written and path.stat().st_size > 0


def test_content(linear_report) -> None:
    out, _, _, pred = linear_report
    md = (out / "REPORT.md").read_text(encoding="utf-8")
    for section in ("## Model", "## Reduced system", "## Hypotheses", "## Results of the paper",
                    "## Limit cycle", "## Figures", "## Metadata"):
        assert section in md
    assert "th:attractor\\_viscous | yes |" in md and "| confirmed |" in md
    assert "0.1903399" in md  # mean velocity in the report's float format
    # formulas come from sympy.latex (the explicit equations of eq:reduced for n = 2)
    assert r"\dot{z_{1}} = - v_{1} + v_{2}" in md
    for stem in FIGURES:
        assert f"(figures/{stem}.png)" in md
    assert str(out) not in md and str(out) not in (out / "report.tex").read_text(encoding="utf-8")
    data = json.loads((out / "model.json").read_text(encoding="utf-8"))
    assert data["prediction"] == pred.to_dict()
    assert set(data["metadata"]) == {"versions", "seed", "tool_commit", "paper_sha256"}


def test_renderers_deterministic(linear_report) -> None:
    out, _, _, _ = linear_report
    data = json.loads((out / "model.json").read_text(encoding="utf-8"))
    # a render of the data read back from model.json is the written text, and two renders agree
    assert render_model_markdown(data) == (out / "REPORT.md").read_text(encoding="utf-8")
    assert render_model_latex(data) == (out / "report.tex").read_text(encoding="utf-8")
    assert render_model_markdown(data) == render_model_markdown(json.loads(json.dumps(data)))


def test_second_write_identical(linear_report, tmp_path: Path) -> None:
    out, _, model, pred = linear_report
    write_model_report(model, pred, tmp_path)
    for name in ("REPORT.md", "report.tex", "model.json"):
        assert (tmp_path / name).read_text(encoding="utf-8") == (out / name).read_text(encoding="utf-8"), name


def test_latex_compiles(linear_report) -> None:
    _require_pdflatex()
    out, _, _, _ = linear_report
    pdf = build_pdf(out / "report.tex")
    assert pdf.is_file() and pdf.stat().st_size > 10_000


def test_long_chain_general_form_and_escaping(linear_report, tmp_path: Path) -> None:
    """n > 8: only the general form of eq:reduced; LaTeX specials in the description are escaped
    (the altered report compiles), and a formula-free description stays prose."""
    n = EXPLICIT_MAX_N + 2
    model = model_from_dict({"name": "chain", "description": "50% & #1 of $x_1$ ~ {odd}", "period": 1,
                             "masses": [1] * n, "stiffness": 2, "rest_lengths": "0.1*sin(2*pi*t - i)",
                             "friction": "v"})
    desc = describe(model)
    assert "reduced_system_latex" not in desc and len(desc["reduced_general_latex"]) == 2
    data = json.loads((linear_report[0] / "model.json").read_text(encoding="utf-8"))
    data["model"] = json.loads(json.dumps(desc))
    data["figures"] = []
    md = render_model_markdown(data)
    assert "the general form only" in md and r"\dot{z} = P v" in md
    tex = render_model_latex(data)
    _require_pdflatex()
    (tmp_path / "report.tex").write_text(tex, encoding="utf-8")
    assert build_pdf(tmp_path / "report.tex").is_file()


def test_the_report_opens_with_its_conclusion(linear_report) -> None:
    """The first paragraph says which hypotheses hold, which results apply and were confirmed, how
    fast the gait moves, and that nothing is certified without --certify."""
    out, _, _, pred = linear_report
    md = (out / "REPORT.md").read_text(encoding="utf-8")
    first = md.split("\n\n")[1]
    assert first.startswith("**Conclusion.** This model satisfies hyp:A1")
    assert "th:attractor\\_viscous" in first and "confirmed by the computed dynamics" in first
    assert "0.1903399 per period" in first
    assert "nothing is certified here" in first
    assert "not hyp:stiffbody" in first  # ex:linear's masses are equal but its friction laws differ


def test_conclusion_follows_the_prediction(linear_report) -> None:
    """A prediction whose cycle was not found, or whose theorems do not apply, changes the sentence."""
    import dataclasses

    from proofs_check.dynamics.gait import CycleSummary
    from verify.output import model_report_data
    from verify.render.model_report import conclusion

    _, _, model, pred = linear_report
    none_apply = dataclasses.replace(pred, theorems=tuple(dataclasses.replace(t, applies="no") for t in pred.theorems),
                                     cycle=CycleSummary(model=model.name, n=2, period=1.0, found=False,
                                                        reason="its solutions grow like t"))
    text = conclusion(model_report_data(model, none_apply))
    assert "no published result of the paper applies to it" in text and "its solutions grow like t" in text
    assert "0.1903399" not in text


def test_certify_adds_the_certificate(tmp_path: Path) -> None:
    """--certify: the certified balls in their own section, the conclusion says what was proved, the
    consequence (th:Massera_red instance) is stated; a successful PDF build leaves no log."""
    from verify.cli import main

    assert main(["model", "paper:ex-linear", "--report", str(tmp_path), "--certify"]) == 0
    md = (tmp_path / "REPORT.md").read_text(encoding="utf-8")
    assert "certified (ball arithmetic): the unique T-periodic state" in md.split("\n\n")[1]
    section = md[md.index("## Certificate"):md.index("## Attraction")]
    assert "0.1903399 +- " in section and "th:Massera\\_red with the certified orbit" in section
    data = json.loads((tmp_path / "model.json").read_text(encoding="utf-8"))
    assert data["certificate"]["status"] == "proved" and data["metadata"]["tool_commit"]
    if shutil.which("pdflatex"):
        assert (tmp_path / "report.pdf").is_file() and not (tmp_path / "report.log").exists()


def test_the_model_report_shows_the_graph_of_its_results(linear_report) -> None:
    """The small blueprint (results and the hypotheses they need, coloured by the model's verdicts)
    is a figure of the model report, as PNG (REPORT.md), PDF (report.tex) and SVG."""
    out, written, _, _ = linear_report
    for ext in ("png", "pdf", "svg"):
        assert (out / "figures" / f"blueprint-model.{ext}").stat().st_size > 1000
    md = (out / "REPORT.md").read_text(encoding="utf-8")
    assert "![The paper's results for paper:ex-linear](figures/blueprint-model.png)" in md
