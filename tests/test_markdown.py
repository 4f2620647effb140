"""REPORT.md: the golden file, the outline's order, formulas as MathJax, determinism; and the shared
LaTeX-source helpers (classification of fields, macro expansion) the renderers rely on."""

from __future__ import annotations

import dataclasses
import pathlib
import re

import pytest
import sympy as sp
from sample_report import sample_report

from proofs_check.paper.findings import summarize
from proofs_check.results import CheckResult, Method, Status
from verify.render.markdown import display_math, escape, formula, render_markdown
from verify.render.tex.source import classify, expand_macros, neutralise_refs
from verify.report import Report

GOLDEN = pathlib.Path(__file__).parent / "golden" / "REPORT.md"


def test_golden(request: pytest.FixtureRequest) -> None:
    text = render_markdown(sample_report())
    if request.config.getoption("--update-golden", default=False):
        GOLDEN.parent.mkdir(exist_ok=True)
        GOLDEN.write_text(text, encoding="utf-8")
    assert GOLDEN.is_file(), "golden file missing: run pytest tests/test_markdown.py --update-golden"
    assert text == GOLDEN.read_text(encoding="utf-8"), "REPORT.md changed: review, then --update-golden"


def test_deterministic_and_free_of_timestamps_and_paths() -> None:
    a, b = render_markdown(sample_report()), render_markdown(sample_report())
    assert a == b
    assert not re.search(r"\d{4}-\d{2}-\d{2}|\d{2}:\d{2}:\d{2}", a), "a timestamp in the report"
    assert "/tmp" not in a and "/work" not in a and "/root" not in a


def test_outline_order() -> None:
    report = sample_report()
    text = render_markdown(report)
    assert text.startswith(f"# {escape(report.title)}\n")
    heads = [text.index(h) for h in ("## Findings at a glance", "| Severity | Finding |",
                                     "## Findings\n", "## Claims", "## Figures", "## Metadata")]
    assert heads == sorted(heads)
    # claims in registry order, each with its anchor, its line the summary of a folded block
    positions = [text.index(f'<details><summary><a id="claim-{c.id.replace(":", "-")}"></a>') for c in report.results]
    assert positions == sorted(positions)
    assert text.count("<details>") == text.count("</details>") == len(report.results)


def test_findings_list_every_claim_that_does_not_hold_worst_first() -> None:
    report = sample_report()
    text = render_markdown(report)
    findings = text[text.index("## Findings\n"):text.index("## Claims")]
    heads = re.findall(r'^### <a id="finding-([^"]+)"></a>(\w+): ', findings, flags=re.M)
    assert [h[0] for h in heads] == [f.id.replace(":", "-") for f in report.findings]
    entries = re.findall(r"^\[`([^`]+)`\]\(#claim-[^)]+\)[^:]*: \*\*(\w+)\*\*", findings, flags=re.M)
    assert {e[0] for e in entries} == {c.id for c in report.results if c.status is not Status.HOLDS}
    misprint = findings[findings.index('<a id="finding-eq-dotE">'):]
    misprint = misprint[:misprint.index("### ", 4)]
    assert "**Corrected.**" in misprint and r"\max\left(m_{1}, m_{2}\right)" in misprint
    assert "th:contrazione survives" in misprint  # the check's consequences
    assert "used by [`th:contrazione`](#claim-th-contrazione)" in misprint  # the reverse of `uses`


def test_an_altered_report_changes_the_findings() -> None:
    """A claim turned from holds to fails must appear among the findings (and the golden file differ)."""
    report = sample_report()
    first = report.results[0]
    bad_check = dataclasses.replace(first.checks[0], status=Status.FAILS, evidence="counterexample m = (1, -1)")
    altered = Report(title=report.title, results=(dataclasses.replace(first, status=Status.FAILS, checks=(bad_check,)),)
                     + report.results[1:], figures=report.figures, metadata=report.metadata)
    text = render_markdown(altered)
    altered = dataclasses.replace(altered, findings=summarize(altered.results))
    text = render_markdown(altered)
    findings = text[text.index("## Findings\n"):text.index("## Claims")]
    assert "[`eq:massmatrix`](#claim-eq-massmatrix)" in findings and "Counterexample m = (1, -1)" in findings
    assert text != render_markdown(report)


def test_formulas_render_for_mathjax() -> None:
    text = render_markdown(sample_report())
    for block in re.findall(r"```math\n(.*?)\n```", text, flags=re.S):
        for macro in (r"\norm", r"\Ash", r"\EE", r"\coloneqq", r"\eqref", r"\diag{"):
            assert macro not in block, f"{macro} left in a math block: {block}"
        assert "$" not in block, "a $ inside a math block (\\text{... $x$} must be split)"
    assert "`(eq:reduced)`" in text  # \eqref as a code span
    assert "$`(z,v)`$" in text  # inline math of a LaTeX sentence
    assert "![Example ex:linear](figures/fig-linear.png)" in text


def test_sympy_latex_becomes_a_math_block() -> None:
    expr = sp.Le(sp.Function("E")(sp.Symbol("t")), sp.exp(-sp.Symbol("mu") * sp.Symbol("t")))
    assert formula(sp.latex(expr)) == "```math\n" + sp.latex(expr) + "\n```"


def test_prose_is_escaped_not_math() -> None:
    out = formula("A_sh is positive definite for k > 0 | and *more*")
    assert out == r"A\_sh is positive definite for k \> 0 \| and \*more\*"


def test_unbalanced_formula_falls_back_to_code() -> None:
    assert display_math(r"\frac{1}{2").startswith("```\n")


def test_table_cells_escape_pipes() -> None:
    report = sample_report()
    check = CheckResult(name="c", method=Method.NUMERIC, status=Status.HOLDS, scope="|x| < 1", evidence="ok")
    claim = dataclasses.replace(report.results[0], checks=(check,))
    report = Report(title="t", results=(dataclasses.replace(claim, status=Status.FAILS, title="M < N | 1"),))
    report = dataclasses.replace(report, findings=summarize(report.results))
    text = render_markdown(report)
    row = next(line for line in text.splitlines() if line.startswith("| **major** |"))
    assert row.count("|") - row.count(r"\|") == 7  # six columns, pipes escaped
    summary = next(line for line in text.splitlines() if line.startswith("<details><summary>"))
    assert "M &lt; N | 1" in summary  # HTML in the summary, where Markdown is not read
    assert r"\|x\| \< 1" in text  # the scope, escaped Markdown in the check's line


# ------------------------------------------------------------------ texsource


@pytest.mark.parametrize("field, kind", [
    ("", "empty"),
    (sp.latex(sp.Piecewise((1, sp.Symbol("x") > 0), (0, True))), "math"),  # \text{for}, \text{otherwise}
    (sp.latex(sp.Matrix([[1, -1], [-1, 1]])), "math"),
    (sp.latex(sp.Symbol("zstar") + sp.Symbol("lambda_min")), "math"),
    (r"\nabla_x\EE(t,x)=\A x -\ell(t) \qquad\text{where\, $\ell(t)= P^\top\Ash L(t)$}", "math"),
    (r"$F_i(t,0)=0$ for every $t\in \R$", "latex"),
    ("F is continuous and T-periodic in t", "prose"),
    ("positive definite", "prose"),
])
def test_classify(field: str, kind: str) -> None:
    assert classify(field) == kind


def test_expand_macros_nested_and_with_arguments() -> None:
    out = expand_macros(r"\norm{\Ash z}_{\M}^2 + \scal{a}{b} + \abs{x}\dd s")
    assert "\\" + "norm" not in out and r"\Ash" not in out and r"\scal" not in out
    assert r"\left\lVert {{{\mathbb{A}}_\mathrm{sh}}}z\right\rVert" in out
    assert r"\left\langle a,b\right\rangle" in out
    # a trailing letter does not fuse with a control word of the expansion
    assert r"\lVertv" not in expand_macros(r"\norm{v}")


def test_neutralise_refs() -> None:
    out = neutralise_refs(r"by \eqref{eq:dotE}, \ref{hyp:A4}\label{x} and \cite[Sec.~1]{Hale80}",
                          ref=lambda x: f"<{x}>", cite=lambda k, o: f"[{k}|{o}]")
    assert out == "by <(eq:dotE)>, <hyp:A4> and [Hale80|Sec.~1]"
