"""reports/report.tex: the report as a LaTeX article, a pure function of a :class:`Report`.

The text compiles with pdflatex from texlive-latex-base/recommended/extra and is pure ASCII (accented
letters become accent commands), so it does not depend on the input encoding a TeX installation
defaults to. The paper's macros are defined in the preamble (from :data:`PAPER_MACROS`, the same table
the Markdown renderer expands); its cross-references become typewriter text.

Fields are typeset by kind (:func:`verify.texsource.classify`): a formula as displayed math, shrunk to
the line width when wider; a sentence of the paper with ``$...$`` as LaTeX text; prose escaped. A
field that would not compile (unbalanced braces, an odd number of ``$``) is shown verbatim in
typewriter type rather than breaking the document.

Paper: the preamble of paper.tex (macros), fig:crawler, fig:resonance, fig:linear (figures).
"""

from __future__ import annotations

import re

from proofs_check.results import CheckResult, ClaimResult, Status

from verify import outline
from verify.report import FigureRef, Report
from verify.texcheck import KNOWN_TEXT_COMMANDS, known_commands, plausible_math, text_symbols_ok
from verify.texsource import PAPER_MACROS, ascii_latex, braces_balanced, classify, dollar_positions, neutralise_refs

#: text-mode replacements of LaTeX's special characters; < > | need math mode in OT1 fonts
_TEXT_SPECIAL = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#", "%": r"\%",
    "_": r"\_", "~": r"$\sim$", "^": r"\^{}", "<": r"$<$", ">": r"$>$", "|": r"$|$",
}

#: colours of the statuses (RGB), in the preamble as status<name>
STATUS_COLOURS: dict[Status, str] = {
    Status.HOLDS: "0,110,40", Status.MISPRINT: "200,100,0", Status.GAP: "120,40,160",
    Status.FAILS: "190,0,0", Status.UNDETERMINED: "100,100,100",
}


def escape(text: str) -> str:
    """Prose as LaTeX text: special characters escaped, non-ASCII as ASCII commands, one line (runs
    of whitespace become one space, kept at the ends so that segments join cleanly)."""
    out = "".join(_TEXT_SPECIAL.get(ch, ch) for ch in re.sub(r"\s+", " ", text))
    return ascii_latex(out, math_wrap=lambda cmd: f"${cmd}$")


def _tt(text: str) -> str:
    """Typewriter text that may break after ``:`` ``-`` ``_`` (claim ids, check names, paths)."""
    return r"\texttt{" + re.sub(r"(:|-|\\_)", r"\1\\allowbreak{}", escape(text)) + "}"


def _ref_tt(label: str) -> str:
    # braced, so that it is one token even after ^ or _
    return r"{\mbox{\texttt{" + escape(label) + "}}}"


def _neutralise(tex: str) -> str:
    return neutralise_refs(tex, ref=_ref_tt,
                           cite=lambda k, o: "[" + _ref_tt(k) + (", " + escape(o) if o else "") + "]")


def _prepare_math(tex: str) -> str:
    """A formula for math mode: references neutralised, non-ASCII symbols as math commands."""
    return ascii_latex(" ".join(_neutralise(tex).split()), math_wrap=lambda cmd: f"{{{cmd}}}",
                       text_wrap=lambda word: rf"\text{{{word}}}")


def _verbatim(field: str) -> str:
    return r"\begin{flushleft}\ttfamily " + escape(field) + r"\end{flushleft}"


def display_math(tex: str) -> str:
    r"""A displayed formula, shrunk to the line when wider (``\fitmath`` of the preamble)."""
    math = _prepare_math(tex)
    if not plausible_math(math):
        return _verbatim(tex)
    return "\\begin{center}\n\\fitmath{" + math + "}\n\\end{center}"


def inline_math(tex: str) -> str:
    math = _prepare_math(tex)
    if not plausible_math(math):
        return _tt(tex)
    return r"\(" + math + r"\)"


def _latex_text(field: str) -> str | None:
    r"""A sentence of the paper as LaTeX text, or None when it would not compile on its own.

    Its text parts keep their commands (``\emph``, ``~``) but lose the characters that are errors
    in text mode (``# & _ ^``) or comment out the rest (``%``); its math parts must be plausible.
    """
    positions = dollar_positions(field)
    if len(positions) % 2 or not braces_balanced(field):
        return None
    bounds = [-1] + positions + [len(field)]
    parts = []
    for k in range(len(bounds) - 1):
        piece = field[bounds[k] + 1:bounds[k + 1]]
        if k % 2 == 0:  # text: references first (their labels get escaped), then stray specials
            if not known_commands(piece, KNOWN_TEXT_COMMANDS) or not text_symbols_ok(piece):
                return None
            piece = re.sub(r"(?<!\\)([#&_^%])", lambda m: _TEXT_SPECIAL[m.group(1)], _neutralise(piece))
            piece = re.sub(r"\\\\(\[[^\]]*\])?", " ", piece)  # a line break can start a paragraph
            parts.append(ascii_latex(piece, math_wrap=lambda cmd: f"${cmd}$"))
        else:
            math = _prepare_math(piece)
            if not plausible_math(math):
                return None
            parts.append(r"\(" + math + r"\)")  # never $$, which would open a display
    return " ".join("".join(parts).split())


def text(field: str) -> str:
    """A prose field (evidence, scope, title): escaped, with balanced ``$...$`` kept as math."""
    positions = dollar_positions(field)
    if not positions or len(positions) % 2:
        return escape(field).strip()
    bounds = [-1] + positions + [len(field)]
    parts = []
    for k in range(len(bounds) - 1):
        piece = field[bounds[k] + 1:bounds[k + 1]]
        parts.append(escape(piece) if k % 2 == 0 else inline_math(piece))
    return "".join(parts).strip()


def formula(field: str) -> str:
    """A printed/corrected field as a block: displayed math, a LaTeX sentence, or escaped prose."""
    kind = classify(field)
    if kind == "empty":
        return ""
    if kind == "math":
        return display_math(field)
    if kind == "prose":
        return escape(field).strip()
    sentence = _latex_text(field)
    return _verbatim(field) if sentence is None else sentence


# ------------------------------------------------------------------ preamble


def _macro_definitions() -> str:
    lines = []
    for m in PAPER_MACROS:
        if m.operator:
            lines.append(rf"\DeclareMathOperator{{\{m.name}}}{{{m.body}}}")
        elif m.nargs:
            lines.append(rf"\newcommand{{\{m.name}}}[{m.nargs}]{{{m.body}}}")
        else:
            lines.append(rf"\newcommand{{\{m.name}}}{{{m.body}}}")
    return "\n".join(lines)


def preamble(title: str) -> str:
    """The preamble: standard TeX Live packages only, the paper's macros, status colours."""
    colours = "\n".join(rf"\definecolor{{status{s.value}}}{{RGB}}{{{rgb}}}" for s, rgb in STATUS_COLOURS.items())
    return "\n".join([
        r"\documentclass[11pt,a4paper]{article}",
        r"\usepackage[margin=2.3cm]{geometry}",
        r"\usepackage{amsmath,amssymb,mathtools,bm}",
        r"\usepackage{array,booktabs,longtable}",
        r"\usepackage{graphicx}",
        r"\usepackage{xcolor}",
        r"\usepackage[hidelinks]{hyperref}",
        "% dsfont (the paper's \\mathds{1}) is in texlive-fonts-extra; without it, blackboard bold",
        r"\IfFileExists{dsfont.sty}{\usepackage{dsfont}}{}",
        r"\providecommand{\mathds}[1]{\mathbb{#1}}",
        "% commands sympy.latex may emit that LaTeX lacks (MathJax has \\gt and \\lt; \\mathscr needs mathrsfs)",
        r"\providecommand{\gt}{>}",
        r"\providecommand{\lt}{<}",
        r"\providecommand{\mathscr}{\mathcal}",
        "% the paper's macros (paper.tex, preamble)",
        _macro_definitions(),
        "% a displayed formula shrunk to the line width when wider",
        r"\newsavebox{\fitmathbox}",
        (r"\newcommand{\fitmath}[1]{\sbox{\fitmathbox}{$\displaystyle #1$}"
         r"\ifdim\wd\fitmathbox>\linewidth\resizebox{\linewidth}{!}{\usebox{\fitmathbox}}"
         r"\else\usebox{\fitmathbox}\fi}"),
        colours,
        r"\newcommand{\status}[1]{\textbf{\textcolor{status#1}{#1}}}",
        r"\setlength{\parindent}{0pt}",
        r"\setlength{\parskip}{0.5ex plus 0.5ex}",
        r"\setlength{\LTpre}{0.5ex}",
        r"\title{" + escape(title) + "}",
        r"\author{massera-check}",
        r"\date{}",
    ])


# ------------------------------------------------------------------ sections


def _status(status: Status) -> str:
    return rf"\status{{{status.value}}}"


def _summary(report: Report, anchors: dict[str, str]) -> list[str]:
    counts = ", ".join(f"{n} {s.value}" for s, n in outline.status_counts(report))
    lines = [r"\section*{Summary}",
             f"{len(report.results)} claims checked: {counts}." if report.results else "No claims were checked.",
             "",
             # \small and these widths: bold 'undetermined' and 'proposition' fit, the sum fits the page
             r"\begingroup\small",
             r"\begin{longtable}{@{}>{\raggedright\arraybackslash}p{3.3cm}>{\raggedright\arraybackslash}p{2.1cm}"
             r">{\raggedright\arraybackslash}p{2.6cm}>{\raggedright\arraybackslash}p{2.2cm}"
             r">{\raggedright\arraybackslash}p{4.4cm}@{}}",
             r"\toprule Claim & Kind & Status & Methods & Scope\\ \midrule \endhead",
             r"\bottomrule \endlastfoot"]
    for c in report.results:
        lines.append(rf"\hyperref[{anchors[c.id]}]{{{_tt(c.id)}}} & {c.kind.value} & {_status(c.status)} & "
                     rf"{', '.join(outline.claim_methods(c)) or 'none'} & {text(outline.claim_scope(c))} \\")
    lines += [r"\end{longtable}", r"\endgroup"]
    return lines


def _finding(report: Report, claim: ClaimResult, anchors: dict[str, str]) -> list[str]:
    lines = [rf"\subsection*{{{_tt(claim.id)}: {text(claim.title)}}}",
             rf"{_status(claim.status)}: {escape(outline.STATUS_MEANING[claim.status])}. "
             rf"Full entry: \hyperref[{anchors[claim.id]}]{{{_tt(claim.id)}}}.", "",
             r"\textbf{Printed.}", "", formula(claim.printed) or "(no statement recorded)", "",
             r"\textbf{What is true.}", r"\begin{itemize}"]
    for check in outline.finding_checks(claim):
        lines.append(rf"\item {_tt(check.name)} ({check.method.value}, {check.status.value}): {text(check.evidence)}")
    if not claim.checks:
        lines.append(rf"\item {text(claim.reason or 'no check implemented')}")
    lines.append(r"\end{itemize}")
    if claim.corrected:
        lines += [r"\textbf{Corrected statement.}", "", formula(claim.corrected), ""]
    affects = [text(a) for a in outline.claim_consequences(claim)]
    users = outline.used_by(report, claim.id)
    if users:
        affects.append("used by " + ", ".join(rf"\hyperref[{anchors[u]}]{{{_tt(u)}}}" for u in users))
    lines += [rf"\textbf{{What it affects.}} {'; '.join(affects) or 'no later claim uses it'}.", ""]
    return lines


def _check(index: int, check: CheckResult) -> list[str]:
    lines = [rf"\paragraph*{{Check {index}: {_tt(check.name)}}}", r"\begin{description}",
             rf"\item[Method] {check.method.value}", rf"\item[Status] {_status(check.status)}",
             rf"\item[Scope] {text(check.scope)}"]
    if check.tolerance:
        lines.append(rf"\item[Tolerance] {text(check.tolerance)}")
    lines.append(rf"\item[Evidence] {text(check.evidence)}")
    if check.consequences:
        lines.append(rf"\item[Consequences] {text(check.consequences)}")
    if check.details:
        details = "; ".join(f"{_tt(k)} = {escape(v)}" for k, v in outline.flatten(check.details))
        lines.append(rf"\item[Details] {details}")
    lines.append(r"\end{description}")
    for label, field in (("Checked as printed", check.printed), ("Corrected", check.corrected)):
        if field:
            lines += [f"{label}:", "", formula(field), ""]
    return lines


def _claim(report: Report, claim: ClaimResult, anchors: dict[str, str]) -> list[str]:
    facts = [f"Kind: {claim.kind.value}", f"status: {_status(claim.status)}"]
    if claim.uses:
        facts.append("uses: " + ", ".join(_tt(u) for u in claim.uses))
    lines = [rf"\subsubsection*{{{_tt(claim.id)}: {text(claim.title)}}}",
             rf"\phantomsection\label{{{anchors[claim.id]}}}",
             "; ".join(facts) + ".", "", "Printed:", "", formula(claim.printed) or "(no statement recorded)", ""]
    if claim.reason:
        lines += [f"Reason: {text(claim.reason)}", ""]
    if claim.corrected:
        lines += ["Corrected:", "", formula(claim.corrected), ""]
    if not claim.checks:
        lines += ["No check is implemented for this claim.", ""]
    for k, check in enumerate(claim.checks, start=1):
        lines += _check(k, check)
    return lines


def _figure(fig: FigureRef) -> list[str]:
    path = f"{fig.stem}.pdf"
    missing = rf"\fbox{{\parbox{{0.8\linewidth}}{{Figure file {_tt(path)} not found: run the report command.}}}}"
    return [r"\begin{figure}[htbp]", r"\centering",
            rf"\IfFileExists{{{path}}}{{\includegraphics[width=\linewidth,height=0.42\textheight,"
            rf"keepaspectratio]{{{path}}}}}{{{missing}}}",
            rf"\caption{{\textbf{{{text(fig.title)}}} ({_tt(fig.label)}). {text(fig.caption)}}}",
            r"\end{figure}", ""]


def render_latex(report: Report) -> str:
    """The whole report as a LaTeX article (deterministic: same report, same text).

    Same outline as :func:`verify.markdown.render_markdown`: summary, findings, claims by section,
    figures, metadata.
    """
    anchors = outline.anchors(report)
    lines = [preamble(report.title), r"\begin{document}", r"\maketitle", ""]
    lines += _summary(report, anchors) + [""]
    lines += [r"\section*{Findings}"]
    found = outline.findings(report)
    if not found:
        lines += ["Every claim holds as printed, within the scope of its checks.", ""]
    for claim in found:
        lines += _finding(report, claim, anchors)
    lines += [r"\section*{Claims}", ""]
    for section in outline.sections(report):
        if section.title:
            lines += [rf"\subsection*{{{text(section.title)}}}", ""]
        for claim in section.claims:
            lines += _claim(report, claim, anchors)
    if report.figures:
        lines += [r"\section*{Figures}", ""]
        for fig in report.figures:
            lines += _figure(fig)
    lines += [r"\section*{Metadata}"]
    rows = outline.flatten(report.metadata)
    if rows:
        lines += [r"\begin{longtable}{@{}>{\raggedright\arraybackslash}p{4.5cm}>{\raggedright\arraybackslash}p{10.5cm}@{}}",
                  r"\toprule Key & Value\\ \midrule \endhead", r"\bottomrule \endlastfoot"]
        lines += [rf"{_tt(k)} & {escape(v)} \\" for k, v in rows]
        lines.append(r"\end{longtable}")
    else:
        lines.append("No metadata recorded.")
    lines += ["", r"\end{document}"]
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).strip() + "\n"
