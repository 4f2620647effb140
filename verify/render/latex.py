"""reports/report.tex: the report as a LaTeX article, a pure function of a :class:`Report`.

The text compiles with pdflatex from texlive-latex-base/recommended/extra and is pure ASCII (accented
letters become accent commands), so it does not depend on the input encoding a TeX installation
defaults to. The paper's macros are defined in the preamble (from :data:`PAPER_MACROS`, the same table
the Markdown renderer expands); its cross-references become typewriter text.

Fields are typeset by kind (:func:`verify.render.tex.source.classify`): a formula as displayed math, shrunk to
the line width when wider; a sentence of the paper with ``$...$`` as LaTeX text; prose escaped. A
field that would not compile (unbalanced braces, an odd number of ``$``) is shown verbatim in
typewriter type rather than breaking the document.

Paper: the preamble of paper.tex (macros), fig:crawler, fig:resonance, fig:linear (figures).
"""

from __future__ import annotations

import re

from proofs_check.paper.findings import Finding
from proofs_check.results import Status
from verify.render import outline
from verify.render.claims_report import ClaimLine, render_claims
from verify.render.tex.check import KNOWN_TEXT_COMMANDS, known_commands, plausible_math, text_symbols_ok
from verify.render.tex.source import PAPER_MACROS, ascii_latex, braces_balanced, classify, math_pieces, neutralise_refs
from verify.report import FigureRef, Report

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
    pieces = math_pieces(field)
    if pieces is None or not braces_balanced(field):
        return None
    parts = []
    for is_math, piece in pieces:
        if not is_math:  # text: references first (their labels get escaped), then stray specials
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
    pieces = math_pieces(field)
    if pieces is None or len(pieces) == 1:
        return escape(field).strip()
    return "".join(inline_math(piece) if is_math else escape(piece) for is_math, piece in pieces).strip()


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
        r"\usepackage[hidelinks,bookmarks=true,bookmarksopen=true,bookmarksopenlevel=0]{hyperref}",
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


def _link(anchor: str, claim_id: str) -> str:
    return rf"\hyperref[{anchor}]{{{_tt(claim_id)}}}"


def bookmark_text(field: str) -> str:
    """Plain ASCII for a PDF bookmark: math and commands dropped, ``_`` escaped (PDF strings take no
    markup, and hyperref warns on any)."""
    plain = re.sub(r"\\[A-Za-z]+|[{}$^\\~#%&]", "", ascii_latex(field, math_wrap=lambda cmd: "", text_wrap=lambda w: w))
    return " ".join(plain.replace("_", r"\_").split())


def _bookmark(level: int, title: str, name: str) -> str:
    r"""A PDF bookmark (``\pdfbookmark``) at this point; ``name`` made a safe destination name."""
    return rf"\pdfbookmark[{level}]{{{bookmark_text(title) or 'untitled'}}}{{bm-{re.sub(r'[^A-Za-z0-9-]', '-', name)}}}"


class LatexWriter:
    """The pieces of the claims report as LaTeX (see :class:`ClaimsWriter`).

    A claim's line stays in the claims section; its statement and checks go to the appendix, where
    each claim has a bookmark and a label (``<anchor>-details``)."""

    text = staticmethod(text)
    escape = staticmethod(escape)
    formula = staticmethod(formula)
    inline_math = staticmethod(inline_math)
    code = staticmethod(_tt)
    status = staticmethod(_status)
    link = staticmethod(_link)
    detail_key = staticmethod(_tt)

    def ref(self, anchor: str, text_: str) -> str:
        return rf"\hyperref[{anchor}]{{{escape(text_)}}}"

    def label(self, text: str) -> str:
        return rf"\textbf{{{text}}}"

    def begin(self, title: str) -> list[str]:
        return [preamble(title), r"\begin{document}", r"\maketitle", ""]

    def findings_table(self, sentence: str, rows: list[tuple[str, str, str, str, str, str]]) -> list[str]:
        lines = [r"\section*{Findings at a glance}", _bookmark(0, "Findings at a glance", "glance"), text(sentence), ""]
        if rows:
            lines += [r"\begingroup\small",
                      r"\begin{longtable}{@{}>{\raggedright\arraybackslash}p{1.2cm}>{\raggedright\arraybackslash}p{4.2cm}"
                      r">{\raggedright\arraybackslash}p{2.4cm}>{\raggedright\arraybackslash}p{1.9cm}"
                      r">{\raggedright\arraybackslash}p{5.0cm}@{}}",
                      r"\toprule Severity & Finding & Where & Verdict & Why\\ \midrule \endhead",
                      r"\bottomrule \endlastfoot"]
            lines += [rf"\textbf{{{sev}}} & {what} & {where} & {verdict} & {why} \\"
                      for sev, what, where, verdict, why, _affects in rows]
            lines += [r"\end{longtable}", r"\endgroup"]
        return lines

    def section(self, title: str) -> list[str]:
        return [rf"\section*{{{title}}}", _bookmark(0, title, title.lower().replace(" ", "-")), ""]

    def subsection(self, title: str) -> list[str]:
        return [rf"\subsection*{{{text(title)}}}", _bookmark(1, title, "sec-" + title.split(".")[0].strip()), ""]

    def finding_heading(self, finding: Finding, anchor: str) -> list[str]:
        where = f"; {escape(finding.where)}" if finding.where else ""
        return [rf"\subsection*{{{escape(finding.severity)}: {text(finding.title)}}}",
                _bookmark(1, f"{finding.severity}: {finding.title}", anchor) + rf"\label{{{anchor}}}",
                rf"Verdict: {escape(finding.verdict)}{where}.", ""]

    def bullets(self, items: list[str]) -> list[str]:
        return [r"\begin{itemize}", *(rf"\item {item}" for item in items), r"\end{itemize}"]

    def claim_entry(self, line: ClaimLine, body: list[str]) -> tuple[list[str], list[str]]:
        c = line.claim
        place = f" ({escape(line.place)})" if line.place else ""
        facts = ("; " + "; ".join(line.facts)) if line.facts else ""
        main = [_bookmark(2, c.id, line.anchor) + rf"\phantomsection\label{{{line.anchor}}}"
                rf"\hyperref[{line.anchor}-details]{{{_tt(c.id)}}}{place} {text(c.title)}: "
                rf"{_status(c.status)}{escape(line.verdict.removeprefix(c.status.value))}; {text(line.scope)}{facts}.", ""]
        details = [rf"\subsection*{{{_tt(c.id)}: {text(c.title)}}}",
                   _bookmark(1, c.id, line.anchor + "-details") + rf"\label{{{line.anchor}-details}}",
                   rf"{_status(c.status)}{escape(line.verdict.removeprefix(c.status.value))}{place}. "
                   rf"In the claims section: {_link(line.anchor, c.id)}.", "", *body]
        return main, details

    def figure(self, fig: FigureRef) -> list[str]:
        path = f"{fig.stem}.pdf"
        missing = rf"\fbox{{\parbox{{0.8\linewidth}}{{Figure file {_tt(path)} not found: run the report command.}}}}"
        return [r"\begin{figure}[htbp]", r"\centering",
                rf"\IfFileExists{{{path}}}{{\includegraphics[width=\linewidth,height=0.42\textheight,"
                rf"keepaspectratio]{{{path}}}}}{{{missing}}}",
                rf"\caption{{\textbf{{{text(fig.title)}}} ({_tt(fig.label)}). {text(fig.caption)}"
                + (rf" The animation: {_tt(fig.animation)} beside this report." if fig.animation else "") + "}",
                r"\end{figure}", ""]

    def blueprint(self, fig: FigureRef) -> list[str]:
        path = f"{fig.stem}.pdf"
        return [r"\begin{figure}[p]", r"\centering",
                rf"\IfFileExists{{{path}}}{{\includegraphics[width=\linewidth,height=0.85\textheight,keepaspectratio]"
                rf"{{{path}}}}}{{\fbox{{Figure file {_tt(path)} not found: run the report command.}}}}",
                rf"\caption{{\textbf{{{text(fig.title)}}}. {text(fig.caption)} Interactive: {_tt('blueprint.html')} "
                r"beside this report.}", r"\end{figure}", ""]

    def metadata(self, rows: list[tuple[str, str]]) -> list[str]:
        return [r"\begin{longtable}{@{}>{\raggedright\arraybackslash}p{4.5cm}>{\raggedright\arraybackslash}p{10.5cm}@{}}",
                r"\toprule Key & Value\\ \midrule \endhead", r"\bottomrule \endlastfoot",
                *(rf"{_tt(k)} & {escape(v)} \\" for k, v in rows), r"\end{longtable}"]

    def appendix(self, lines: list[str]) -> list[str]:
        if not lines:
            return []
        return ["", r"\clearpage", r"\appendix", r"\section*{Appendix: the claims in detail}",
                _bookmark(0, "Appendix: the claims in detail", "appendix"),
                "Each claim's statement as printed (and corrected), what it uses, and every check: method, "
                "verdict, strength, scope, evidence, tolerance and details.", "", *lines]

    def end(self) -> list[str]:
        return ["", r"\end{document}"]


def render_latex(report: Report) -> str:
    """The whole report as a LaTeX article (deterministic: same report, same text); the outline is
    :func:`verify.render.claims_report.render_claims`'s, shared with the Markdown report."""
    return render_claims(report, LatexWriter())


# ------------------------------------------------------------------ the model report


def _id(label: str) -> str:
    """A claim or hypothesis id in typewriter type that may break after ``:`` ``/`` ``_`` (narrow columns)."""
    return r"\texttt{" + re.sub(r"(:|/|\\_)", r"\1\\allowbreak{}", escape(label)) + "}"


class ModelLatexWriter:
    """The pieces of the per-model report as LaTeX (see :class:`verify.render.model_report.ModelWriter`).

    Paragraphs carry no emphasis here (the Markdown report bolds :class:`~verify.render.outline.Strong`).
    """

    def begin(self, title: str) -> list[str]:
        return [preamble(title), r"\begin{document}", r"\maketitle", ""]

    def prose(self, field: str) -> str:
        return text(field)

    def paragraph(self, parts: list[str | outline.Strong]) -> list[str]:
        return [text("".join(p.text if isinstance(p, outline.Strong) else p for p in parts)), ""]

    def section(self, title: str, ref: str = "") -> list[str]:
        head = rf"\section*{{{title}" + (rf" (\texttt{{{escape(ref)}}})" if ref else "") + "}"
        return [head, ""] if title == "Figures" else [head]

    def _cell(self, cell: outline.Cell) -> str:
        kind, value = cell
        if kind == "raw":
            return value
        if kind == "formulas":
            prose, forms = value
            return text(prose) + "; ".join(inline_math(f) for f in forms)
        if kind == "id":
            return _id(value)
        if kind == "status":
            return rf"\status{{{value}}}"
        if kind == "key":
            return escape(value)
        return text(value)

    def table(self, columns: list[outline.Column], rows: list[list[outline.Cell]]) -> list[str]:
        spec = "".join(rf">{{\raggedright\arraybackslash}}p{{{c.width}}}" for c in columns)
        header = [c.latex_header or c.header[:1].upper() + c.header[1:] for c in columns]
        lines = [rf"\begin{{longtable}}{{@{{}}{spec}@{{}}}}", r"\toprule " + " & ".join(header) + r"\\ \midrule \endhead",
                 r"\bottomrule \endlastfoot"]
        lines += [" & ".join(self._cell(c) for c in row) + r" \\" for row in rows]
        return lines + [r"\end{longtable}", ""]

    def displays(self, formulas: list[str]) -> list[str]:
        return [display_math(e) for e in formulas] + [""]

    def figure(self, fig: dict[str, str]) -> list[str]:
        path = f"{fig['stem']}.pdf"
        return [r"\begin{figure}[htbp]", r"\centering",
                rf"\IfFileExists{{{path}}}{{\includegraphics[width=\linewidth,height=0.4\textheight,"
                rf"keepaspectratio]{{{path}}}}}{{\fbox{{Figure file \texttt{{{escape(path)}}} not found.}}}}",
                rf"\caption{{\textbf{{{text(fig['title'])}}} (\texttt{{{escape(fig['label'])}}}). {text(fig['caption'])}}}",
                r"\end{figure}", ""]

    def end(self) -> list[str]:
        return [r"\end{document}"]
