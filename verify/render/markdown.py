"""reports/REPORT.md: the report as GitHub-flavoured Markdown, a pure function of a :class:`Report`.

Formulas render with the code-hosting site's MathJax: inline as ``$`...`$`` (the backtick form keeps
``_``, ``*`` and ``\\\\`` away from the Markdown parser), displayed as fenced ``math`` blocks. The paper's
macros are expanded (MathJax does not know ``\\Ash`` or ``\\norm``) and its cross-references become
code spans, since the report has none of the paper's labels.
"""

from __future__ import annotations

import html
import re
import unicodedata

from proofs_check.paper.findings import Finding
from proofs_check.results import Status
from verify.render import outline
from verify.render.claims_report import ClaimLine, render_claims
from verify.render.tex.source import braces_balanced, classify, expand_macros, math_pieces, neutralise_refs
from verify.report import FigureRef, Report

_MD_SPECIAL = re.compile(r"([\\`*_\[\]<>|#~])")


def escape(text: str) -> str:
    """Plain text with Markdown's active characters backslash-escaped, on one line (runs of
    whitespace become one space; a leading or trailing space is kept, so segments join cleanly)."""
    return _MD_SPECIAL.sub(r"\\\1", re.sub(r"\s+", " ", text))


def _code(text: str) -> str:
    """A code span that survives backticks in ``text``."""
    text = " ".join(text.split())
    fence = "``" if "`" in text else "`"
    pad = " " if text.startswith("`") or text.endswith("`") else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def _unnest_text_dollars(tex: str) -> str:
    r"""``\text{where $x$}`` -> ``\text{where }x\text{}``: MathJax does not read math inside \text."""
    out, i = [], 0
    pattern = re.compile(r"\\text\s*\{")
    while True:
        m = pattern.search(tex, i)
        if not m:
            out.append(tex[i:])
            return "".join(out)
        depth, j = 1, m.end()
        while j < len(tex) and depth:
            depth += {"{": 1, "}": -1}.get(tex[j], 0) if tex[j - 1] != "\\" else 0
            j += 1
        inner = tex[m.end():j - 1]
        pieces = inner.split("$")
        if len(pieces) % 2 == 1 and len(pieces) > 1:
            parts = [(rf"\text{{{p}}}" if p else "") if k % 2 == 0 else p for k, p in enumerate(pieces)]
            out.append(tex[i:m.start()] + "".join(parts))
        else:
            out.append(tex[i:j])
        i = j


def _prepare_math(tex: str) -> str:
    """Math for MathJax: references neutralised, the paper's macros expanded, one line."""
    tex = neutralise_refs(tex, ref=lambda x: rf"\text{{{x}}}", cite=lambda k, o: rf"\text{{[{k}{', ' + o if o else ''}]}}")
    return " ".join(_unnest_text_dollars(expand_macros(tex)).split())


def inline_math(tex: str) -> str:
    """``$`tex`$``, or a code span when the formula would break the Markdown."""
    math = _prepare_math(tex)
    if "`" in math or not braces_balanced(math):
        return _code(tex)
    return f"$`{math}`$"


def display_math(tex: str) -> str:
    """A fenced ``math`` block."""
    math = _prepare_math(tex)
    if "```" in math or not braces_balanced(math):
        return "```\n" + tex.strip() + "\n```"
    return "```math\n" + math + "\n```"


_COMBINING = {"'": "\u0301", "`": "\u0300", "^": "\u0302", '"': "\u0308", "~": "\u0303"}


def _accent(letter: str, accent: str) -> str:
    """``\\'e`` -> ``é``."""
    return unicodedata.normalize("NFC", letter + _COMBINING[accent])


def _latex_text_to_md(text: str) -> str:
    """A text segment of a LaTeX quote as Markdown: references as code spans, ``\\emph`` as emphasis,
    other text commands reduced to their argument, ties and thin spaces to spaces."""
    refs: list[str] = []

    def hold(code: str) -> str:  # a placeholder that escaping leaves alone
        refs.append(code)
        return f"\x00{len(refs) - 1}\x01"

    text = neutralise_refs(text, ref=lambda x: hold(_code(x)),
                           cite=lambda k, o: hold(_code("[" + k + (", " + o if o else "") + "]")))
    text = re.sub(r"\\(?:emph|textit)\{([^{}]*)\}", "\x02\\1\x02", text)
    text = re.sub(r"\\textbf\{([^{}]*)\}", "\x03\\1\x03", text)
    text = re.sub(r"\\(?:dots|ldots)(?![A-Za-z])(\s*)", r"...\1", text)
    text = re.sub(r"\\(['`^\"~])\{?([A-Za-z])\}?", lambda m: _accent(m.group(2), m.group(1)), text)
    text = re.sub(r"\\[a-zA-Z]+\*?\{([^{}]*)\}", r"\1", text)
    text = re.sub(r"\\[a-zA-Z]+\s*|\\[,;: !]", " ", text)
    text = text.replace("~", " ").replace("---", "\u2014").replace("--", "\u2013")
    out = escape(text.replace("{", "").replace("}", ""))
    out = re.sub("\x00([0-9]+)\x01", lambda m: refs[int(m.group(1))], out)
    return out.replace("\x02", "*").replace("\x03", "**")


def text(field: str) -> str:
    """A prose field (evidence, scope, titles): escaped, with ``$...$`` segments as inline math."""
    pieces = math_pieces(field)
    if pieces is None or len(pieces) == 1:
        return escape(field)
    return "".join(inline_math(piece) if is_math else escape(piece) for is_math, piece in pieces).strip()


def formula(field: str) -> str:
    """A printed/corrected field as a Markdown block: display math, a LaTeX sentence with inline
    math, or escaped prose (see :func:`verify.render.tex.source.classify`)."""
    kind = classify(field)
    if kind == "empty":
        return ""
    if kind == "math":
        return display_math(field)
    if kind == "prose":
        return escape(field).strip()
    pieces = math_pieces(field)
    if pieces is None or not braces_balanced(field):
        return _code(field)
    return "".join(inline_math(piece) if is_math else _latex_text_to_md(piece) for is_math, piece in pieces).strip()


def _cell(value: str) -> str:
    return value.replace("|", "\\|") if value else " "


def _html_text(field: str) -> str:
    """A prose field as plain HTML text (for a ``<summary>``, where Markdown is not read)."""
    return html.escape(" ".join(field.replace("$", "").replace("\\", "").split()), quote=False)


class MarkdownWriter:
    """The pieces of the claims report as GitHub-flavoured Markdown (see :class:`ClaimsWriter`).

    A claim's line is the ``<summary>`` of a ``<details>`` block that folds its statement and checks."""

    text = staticmethod(text)
    escape = staticmethod(escape)
    formula = staticmethod(formula)
    inline_math = staticmethod(inline_math)
    code = staticmethod(_code)

    def status(self, status: Status) -> str:
        return f"**{status.value}**"

    def link(self, anchor: str, claim_id: str) -> str:
        return f"[{_code(claim_id)}](#{anchor})"

    def ref(self, anchor: str, text: str) -> str:
        return f"[{escape(text)}](#{anchor})"

    def label(self, text: str) -> str:
        return f"**{text}**"

    def detail_key(self, key: str) -> str:
        return escape(key)

    def begin(self, title: str) -> list[str]:
        return [f"# {text(title)}", ""]

    def findings_table(self, sentence: str, rows: list[tuple[str, str, str, str, str, str]]) -> list[str]:
        lines = ["## Findings at a glance", "", sentence, ""]
        if rows:
            lines += ["| Severity | Finding | Where in the paper | Verdict | Why | Affects |", "|---|---|---|---|---|---|"]
            lines += [f"| **{sev}** | {what} | {where} | {verdict} | {_cell(why)} | {affects} |"
                      for sev, what, where, verdict, why, affects in rows]
        return lines

    def section(self, title: str) -> list[str]:
        return [f"## {title}", ""]

    def subsection(self, title: str) -> list[str]:
        return [f"### {text(title)}", ""]

    def finding_heading(self, finding: Finding, anchor: str) -> list[str]:
        return [f'### <a id="{anchor}"></a>{finding.severity}: {text(finding.title)}', "",
                f"Verdict: {escape(finding.verdict)}; {escape(finding.where)}." if finding.where
                else f"Verdict: {escape(finding.verdict)}.", ""]

    def bullets(self, items: list[str]) -> list[str]:
        return ["", *(f"- {item}" for item in items), ""]

    def claim_entry(self, line: ClaimLine, body: list[str]) -> tuple[list[str], list[str]]:
        c = line.claim
        place = f" ({html.escape(line.place)})" if line.place else ""
        mark = " (conditional)" if c.conditional_on else ""
        summary = (f'<details><summary><a id="{line.anchor}"></a><code>{html.escape(c.id)}</code>{place} '
                   f"{_html_text(c.title)}: <b>{html.escape(line.verdict)}</b>{mark}</summary>")
        facts = ["; ".join(line.facts)[:1].upper() + "; ".join(line.facts)[1:] + ".", ""] if line.facts else []
        return [summary, "", *facts, *body, "</details>", ""], []

    def figure(self, fig: FigureRef) -> list[str]:
        alt = " ".join(re.sub(r"[\[\]$`\\]", "", fig.title).split())
        lines = [f"#### {text(fig.title)} ({_code(fig.label)})", "", f"![{alt}]({fig.stem}.png)", "",
                 f"*{text(fig.caption)}*" if fig.caption else "", ""]
        if fig.animation:
            lines += [f"The animation: [{escape(fig.animation.rsplit('/', 1)[-1])}]({fig.animation}).", ""]
        return lines

    def blueprint(self, fig: FigureRef) -> list[str]:
        return [f"**Blueprint.** Every claim and what it uses, as a graph: [blueprint.html](blueprint.html) "
                f"(open it in a browser, offline; click a claim for its statement and verdict; filter the findings) "
                f"and [{fig.stem}.svg]({fig.stem}.svg). {text(fig.caption)}", ""]

    def metadata(self, rows: list[tuple[str, str]]) -> list[str]:
        return ["| Key | Value |", "|---|---|"] + [f"| {_code(k)} | {_cell(escape(v))} |" for k, v in rows]

    def appendix(self, lines: list[str]) -> list[str]:
        return []

    def end(self) -> list[str]:
        return []


def render_markdown(report: Report) -> str:
    """The whole report as GitHub-flavoured Markdown (deterministic: same report, same text); the
    outline is :func:`verify.render.claims_report.render_claims`'s."""
    return render_claims(report, MarkdownWriter())


# ------------------------------------------------------------------ the model report


def _model_cell(value: str) -> str:
    # cells arrive escaped (escape writes \|); a pipe in inline math still needs its backslash
    return re.sub(r"(?<!\\)\|", r"\\|", value.replace("\n", " ")) if value else " "


class ModelMarkdownWriter:
    """The pieces of the per-model report as Markdown (see :class:`verify.render.model_report.ModelWriter`)."""

    def begin(self, title: str) -> list[str]:
        return [f"# {escape(title)}", ""]

    def prose(self, text: str) -> str:
        return escape(text)

    def paragraph(self, parts: list[str | outline.Strong]) -> list[str]:
        return ["".join(f"**{escape(p.text)}**" if isinstance(p, outline.Strong) else escape(p) for p in parts), ""]

    def section(self, title: str, ref: str = "") -> list[str]:
        return [f"## {title}" + (f" ({ref})" if ref else ""), ""]

    def _cell(self, cell: outline.Cell) -> str:
        kind, value = cell
        if kind == "raw":
            return value
        if kind == "formulas":
            prose, forms = value
            return escape(prose) + "; ".join(inline_math(f) for f in forms)
        return escape(value)

    def table(self, columns: list[outline.Column], rows: list[list[outline.Cell]]) -> list[str]:
        lines = ["| " + " | ".join(escape(c.header) for c in columns) + " |", "|" + "|".join("---" for _ in columns) + "|"]
        lines += ["| " + " | ".join(_model_cell(self._cell(c)) for c in row) + " |" for row in rows]
        return lines + [""]

    def displays(self, formulas: list[str]) -> list[str]:
        return [display_math(e) + "\n" for e in formulas]

    def figure(self, fig: dict[str, str]) -> list[str]:
        return [f"![{escape(fig['title'])}]({fig['stem']}.png)", "",
                f"**{escape(fig['title'])}** (`{fig['label']}`). {escape(fig['caption'])}", ""]

    def end(self) -> list[str]:
        return []
