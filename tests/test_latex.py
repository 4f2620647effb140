"""report.tex: the golden file, escaping, formulas by kind, and that pdflatex compiles it: the sample
report with its figures, and every statement the claims registry quotes from the paper."""

from __future__ import annotations

import dataclasses
import os
import pathlib
import re
import shutil

import numpy as np
import pytest
import sympy as sp
from sample_report import sample_report

from proofs_check.results import CheckResult, ClaimResult, Kind, Method, Status
from verify import figures
from verify.pdf import build_pdf
from verify.render.latex import display_math, escape, formula, render_latex, text
from verify.render.tex.check import plausible_math
from verify.report import Report

GOLDEN = pathlib.Path(__file__).parent / "golden" / "report.tex"
# skipped on a user's machine without LaTeX; under CI (which installs it) a missing pdflatex fails the test
needs_pdflatex = pytest.mark.skipif(shutil.which("pdflatex") is None and not os.environ.get("CI"),
                                    reason="pdflatex not installed (CI installs texlive-latex-base/recommended/extra)")


def test_golden(request: pytest.FixtureRequest) -> None:
    tex = render_latex(sample_report())
    if request.config.getoption("--update-golden", default=False):
        GOLDEN.parent.mkdir(exist_ok=True)
        GOLDEN.write_text(tex, encoding="utf-8")
    assert GOLDEN.is_file(), "golden file missing: run pytest tests/test_latex.py --update-golden"
    assert tex == GOLDEN.read_text(encoding="utf-8"), "report.tex changed: review, then --update-golden"


def test_deterministic_ascii_and_free_of_timestamps() -> None:
    a, b = render_latex(sample_report()), render_latex(sample_report())
    assert a == b
    assert a.isascii(), "report.tex must not depend on the input encoding"
    assert r"\date{}" in a and r"\today" not in a
    assert not re.search(r"\d{4}-\d{2}-\d{2}", a)


def test_outline_order() -> None:
    tex = render_latex(sample_report())
    heads = [tex.index(h) for h in (r"\section*{Findings at a glance}", r"\section*{Findings}", r"\section*{Claims}",
                                    r"\section*{Figures}", r"\section*{Metadata}", r"\appendix",
                                    r"\end{document}")]
    assert heads == sorted(heads)
    for suffix in ("", "-details"):  # the claim's line, then its entry in the appendix, in registry order
        labels = [tex.index(rf"\label{{claim-{c.id.replace(':', '-')}{suffix}}}") for c in sample_report().results]
        assert labels == sorted(labels)


@pytest.mark.parametrize("raw, escaped", [
    ("50% & #1", r"50\% \& \#1"),
    ("a_b {c} $d$ ~ ^", r"a\_b \{c\} \$d\$ $\sim$ \^{}"),
    ("back\\slash", r"back\textbackslash{}slash"),
    ("x < y > z | w", r"x $<$ y $>$ z $|$ w"),
    ("Carathéodory µ ≤ 1 – ok", r"Carath\'{e}odory $\mu$ $\leq$ 1 -- ok"),
])
def test_escape(raw: str, escaped: str) -> None:
    assert escape(raw) == escaped


def test_text_keeps_balanced_inline_math() -> None:
    assert text(r"rate $\mu_1 > 0$ found") == r"rate \(\mu_1 > 0\) found"
    assert text("costs $5") == r"costs \$5"  # an odd number of $ is text


def test_formula_by_kind() -> None:
    expr = sp.latex(sp.Le(sp.Function("E")(sp.Symbol("t")), sp.exp(-sp.Symbol("t"))))
    assert formula(expr) == "\\begin{center}\n\\fitmath{" + expr + "}\n\\end{center}"
    assert formula("A_sh is positive definite") == r"A\_sh is positive definite"
    sentence = formula(r"by \eqref{eq:2n_system} and \ref{hyp:A4}\label{x}, $F_i(t,0)=0$ for every $t$")
    assert sentence == r"by {\mbox{\texttt{(eq:2n\_system)}}} and {\mbox{\texttt{hyp:A4}}}, \(F_i(t,0)=0\) for every \(t\)"
    # a field that would not compile is shown verbatim
    assert display_math(r"\frac{1}{2").startswith(r"\begin{flushleft}\ttfamily")
    assert formula(r"odd $x$ and $y").startswith(r"\begin{flushleft}\ttfamily")


@pytest.mark.parametrize("tex, ok", [
    (sp.latex(sp.Piecewise((1, sp.Symbol("x") > 0), (0, True))), True),
    (sp.latex(sp.Matrix([[1, -1], [-1, 1]])), True),
    (sp.latex(sp.Integral(sp.sin(sp.Symbol("x")), (sp.Symbol("x"), 0, sp.pi))), True),
    (r"\nabla_x\EE(t,x)=\A x \qquad\text{where\, $\ell(t)= P^\top\Ash L(t)$}", True),
    (r"x_1^2 + f'(x)^2 + \dot x_1^{\prime}", True),
    (r"\frac{1}{2", False), (r"\right)\left(", False), (r"\begin{cases}\\end{cases}", False),
    (r"x^2^3", False), (r"x^2'", False), (r"x_", False), (r"x^\text{a}", False), (r"a & b", False),
    (r"\frac{1}", False), (r"\unknownmacro x", False), (r"\text{\Ash}", False), (r"\'e", False),
    (r"50%", False), ("x\\", False), (r"a \\ b", False),
])
def test_plausible_math(tex: str, ok: bool) -> None:
    assert plausible_math(tex) is ok


def _compile(tex: str, workdir: pathlib.Path) -> pathlib.Path:
    path = workdir / "report.tex"
    path.write_text(tex, encoding="ascii")
    return build_pdf(path, keep_log=True)


@needs_pdflatex
def test_sample_report_compiles_with_figures(tmp_path: pathlib.Path) -> None:
    """The realistic sample (every status, sympy.latex output, \\eqref and \\norm in quotes, special
    characters in prose) with real figure files compiles with -halt-on-error."""
    report = sample_report()
    t = np.linspace(0.0, 4.0, 201)
    z = 5 * np.cos(2 * np.pi * t)
    figures.fig_linear([(t, z, 0.1 * t, 0.1 + 0 * t)], tmp_path / "figures" / "fig-linear")
    figures.fig_convergence(t, np.exp(-t), tmp_path / "figures" / "fig-convergence")
    pdf = _compile(render_latex(report), tmp_path)
    assert pdf.stat().st_size > 10_000
    log = (tmp_path / "report.log").read_text(encoding="latin-1")
    assert "not found: run the report command" not in log
    assert "LaTeX Warning: Reference" not in log, "a \\hyperref to a missing label"


@needs_pdflatex
def test_pdf_has_bookmarks_per_section_and_claim(tmp_path: pathlib.Path) -> None:
    """hyperref writes one \\BOOKMARK line per bookmark into report.out: the parts of the report,
    each finding, each section of the paper, each claim (its line and its appendix entry)."""
    import subprocess

    report = sample_report()
    (tmp_path / "report.tex").write_text(render_latex(report), encoding="ascii")
    for _ in range(2):
        subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "report.tex"], cwd=tmp_path,
                       capture_output=True, check=True, timeout=120)
    marks = re.findall(r"\\BOOKMARK \[(\d)\]\[-\]\{bm-([^}.]+)", (tmp_path / "report.out").read_text(encoding="latin-1"))
    names = [name for _, name in marks]
    for part in ("glance", "findings", "claims", "metadata", "appendix"):
        assert part in names
    for claim in report.results:
        slug = re.sub(r"[^A-Za-z0-9-]", "-", f"claim-{claim.id.replace(':', '-')}")
        assert slug in names and slug + "-details" in names, claim.id
    assert sum(name.startswith("finding-") for name in names) == len(report.findings)
    assert {lvl for lvl, _ in marks} == {"0", "1", "2"}


@needs_pdflatex
def test_every_registry_quote_compiles(tmp_path: pathlib.Path) -> None:
    """Each statement the registry quotes from the paper, typeset as claim and as check field, in
    one document: catches a macro of the paper the preamble does not define."""
    from proofs_check.claims import all_claims
    registry = all_claims()
    results = []
    for claim in registry:
        check = CheckResult(name="quote", method=Method.SYMBOLIC, status=Status.HOLDS, scope="as printed",
                            evidence="typeset only", printed=claim.printed)
        results.append(ClaimResult(id=claim.id, kind=claim.kind, section=claim.section, title=claim.title,
                                   printed=claim.printed, checks=(check,), status=Status.HOLDS, uses=claim.uses))
    tex = render_latex(Report(title="All quotes of the registry", results=tuple(results)))
    assert "ttfamily" not in tex.split(r"\begin{document}")[1], "a quote fell back to verbatim"
    _compile(tex, tmp_path)


@needs_pdflatex
def test_a_broken_formula_does_not_break_the_document(tmp_path: pathlib.Path) -> None:
    """Unbalanced braces, a stray $, every special character: shown verbatim, the PDF still builds."""
    report = sample_report()
    check = CheckResult(name="weird_fields", method=Method.NUMERIC, status=Status.MISPRINT, scope="# $ % & _ { } ~ ^ \\",
                        evidence="100% of $x & y_1 {broken", tolerance="a \\ b", printed=r"\frac{1}{2",
                        corrected=r"x^{2} \leq \left( y", consequences="none ~ really")
    claim = ClaimResult(id="stmt:weird_id#1", kind=Kind.STATEMENT, section="S & T", title="50% {weird}",
                        printed=r"$x$ and $y", checks=(check,), status=Status.MISPRINT, corrected=check.corrected)
    _compile(render_latex(dataclasses.replace(report, results=report.results + (claim,), figures=())), tmp_path)


#: fragments a garbled field may contain: LaTeX specials, half commands, unknown macros, non-ASCII
_FRAGMENTS = list("abcxyz ") + ["\\", "{", "}", "$", "%", "&", "#", "_", "^", "~", "<", ">", "|", "é", "µ", "≤", "ð",
                                r"\frac{", r"\left(", r"\right)", r"\text{", r"\eqref{eq:a_b}", r"\norm{", r"\Ash",
                                " the ", " for ", "x^2", "\\\\", r"\alpha", r"\begin{cases}", r"\end{cases}", "\n",
                                r"\label{q}", r"\cite{K}", "--", "'", '"', "`", "*", "[", "]", r"\unknownmacro"]


@needs_pdflatex
@pytest.mark.parametrize("seed", [0, 1])
def test_garbled_fields_never_break_the_document(tmp_path: pathlib.Path, seed: int) -> None:
    """150 claims whose every field is a random string of fragments: each is typeset or shown
    verbatim, and the document compiles. Garbage the heuristics miss would fail here."""
    import random

    rng = random.Random(seed)

    def field() -> str:
        return "".join(rng.choice(_FRAGMENTS) for _ in range(rng.randint(1, 12)))

    results = []
    for i in range(150):
        status = rng.choice(list(Status))
        check = CheckResult(name=field() or "n", method=rng.choice(list(Method)), status=status, scope=field() or "s",
                            evidence=field() or "e", tolerance=field(), printed=field(), corrected=field() or "c",
                            consequences=field(), details={field(): 1.5})
        results.append(ClaimResult(id=f"id:{i}{field()}", kind=rng.choice(list(Kind)), section=field(), title=field(),
                                   printed=field(), checks=(check,), status=status, reason=field(),
                                   corrected=check.corrected, uses=(field(),)))
    report = Report(title=field(), results=tuple(results), metadata={field(): field()})
    _compile(render_latex(report), tmp_path)
