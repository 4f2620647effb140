"""reports/REPORT.md: the report as GitHub-flavoured Markdown, a pure function of a :class:`Report`.

Formulas render with the code-hosting site's MathJax: inline as ``$`...`$`` (the backtick form keeps
``_``, ``*`` and ``\\\\`` away from the Markdown parser), displayed as fenced ``math`` blocks. The paper's
macros are expanded (MathJax does not know ``\\Ash`` or ``\\norm``) and its cross-references become
code spans, since the report has none of the paper's labels.
"""

from __future__ import annotations

import re
import unicodedata

from proofs_check.results import CheckResult, ClaimResult, Status

from verify import outline
from verify.report import FigureRef, Report
from verify.texsource import braces_balanced, classify, dollar_positions, expand_macros, neutralise_refs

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
    positions = dollar_positions(field)
    if not positions or len(positions) % 2:
        return escape(field)
    out, last = [], 0
    for a, b in zip(positions[::2], positions[1::2]):
        out.append(escape(field[last:a]))
        out.append(inline_math(field[a + 1:b]))
        last = b + 1
    out.append(escape(field[last:]))
    return "".join(out).strip()


def formula(field: str) -> str:
    """A printed/corrected field as a Markdown block: display math, a LaTeX sentence with inline
    math, or escaped prose (see :func:`verify.texsource.classify`)."""
    kind = classify(field)
    if kind == "empty":
        return ""
    if kind == "math":
        return display_math(field)
    if kind == "prose":
        return escape(field).strip()
    positions = dollar_positions(field)
    if len(positions) % 2 or not braces_balanced(field):
        return _code(field)
    out, last = [], 0
    for a, b in zip(positions[::2], positions[1::2]):
        out.append(_latex_text_to_md(field[last:a]))
        out.append(inline_math(field[a + 1:b]))
        last = b + 1
    out.append(_latex_text_to_md(field[last:]))
    return "".join(out).strip()


def _cell(value: str) -> str:
    return value.replace("|", "\\|") if value else " "


# ------------------------------------------------------------------ sections


def _summary(report: Report, anchors: dict[str, str]) -> list[str]:
    counts = ", ".join(f"{n} {s.value}" for s, n in outline.status_counts(report))
    lines = [f"{len(report.results)} claims checked: {counts}." if report.results else "No claims were checked.", ""]
    lines += ["| Claim | Kind | Status | Methods | Scope |", "|---|---|---|---|---|"]
    for c in report.results:
        status = c.status.value if c.status is Status.HOLDS else f"**{c.status.value}**"
        lines.append(f"| [{_code(c.id)}](#{anchors[c.id]}) | {c.kind.value} | {status} | "
                     f"{', '.join(outline.claim_methods(c)) or 'none'} | {_cell(text(outline.claim_scope(c)))} |")
    return lines


def _finding(report: Report, claim: ClaimResult, anchors: dict[str, str]) -> list[str]:
    lines = [f"### {_code(claim.id)}: {text(claim.title)} ({claim.status.value})", ""]
    lines += [f"**{claim.status.value}**: {outline.STATUS_MEANING[claim.status]}. [Full entry](#{anchors[claim.id]}).", ""]
    lines += ["**Printed.**", "", formula(claim.printed) or "(no statement recorded)", ""]
    lines += ["**What is true.**", ""]
    for check in outline.finding_checks(claim):
        lines.append(f"- {_code(check.name)} ({check.method.value}, {check.status.value}): {text(check.evidence)}")
    if not claim.checks:
        lines.append(f"- {text(claim.reason or 'no check implemented')}")
    lines.append("")
    if claim.corrected:
        lines += ["**Corrected statement.**", "", formula(claim.corrected), ""]
    affects = list(outline.claim_consequences(claim))
    users = outline.used_by(report, claim.id)
    if users:
        affects.append("used by " + ", ".join(f"[{_code(u)}](#{anchors[u]})" for u in users))
    lines += [f"**What it affects.** {'; '.join(text(a) if not a.startswith('used by ') else a for a in affects) or 'no later claim uses it'}.", ""]
    return lines


def _check(index: int, check: CheckResult) -> list[str]:
    lines = [f"##### Check {index}: {_code(check.name)}", ""]
    rows = [("Method", check.method.value), ("Status", f"**{check.status.value}**"),
            ("Scope", text(check.scope))]
    if check.tolerance:
        rows.append(("Tolerance", text(check.tolerance)))
    rows.append(("Evidence", text(check.evidence)))
    if check.consequences:
        rows.append(("Consequences", text(check.consequences)))
    if check.details:
        rows.append(("Details", "; ".join(f"{escape(k)} = {escape(v)}" for k, v in outline.flatten(check.details))))
    lines += [f"- {name}: {value}" for name, value in rows]
    lines.append("")
    for label, field in (("Checked as printed", check.printed), ("Corrected", check.corrected)):
        if field:
            lines += [f"{label}:", "", formula(field), ""]
    return lines


def _claim(report: Report, claim: ClaimResult, anchors: dict[str, str]) -> list[str]:
    lines = [f'<a id="{anchors[claim.id]}"></a>', "", f"#### {_code(claim.id)}: {text(claim.title)}", ""]
    facts = [f"Kind: {claim.kind.value}", f"status: **{claim.status.value}**"]
    if claim.uses:
        facts.append("uses: " + ", ".join(_code(u) for u in claim.uses))
    lines += ["; ".join(facts) + ".", ""]
    lines += ["Printed:", "", formula(claim.printed) or "(no statement recorded)", ""]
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
    alt = " ".join(re.sub(r"[\[\]$`\\]", "", fig.title).split())
    return [f"### {text(fig.title)} ({_code(fig.label)})", "", f"![{alt}]({fig.stem}.png)", "",
            f"*{text(fig.caption)}*" if fig.caption else "", ""]


def render_markdown(report: Report) -> str:
    """The whole report as GitHub-flavoured Markdown (deterministic: same report, same text).

    Order: title, summary table, findings, one section per claim in registry order, figures, metadata.
    """
    anchors = outline.anchors(report)
    lines = [f"# {text(report.title)}", ""]
    lines += _summary(report, anchors) + [""]
    lines += ["## Findings", ""]
    found = outline.findings(report)
    if not found:
        lines += ["Every claim holds as printed, within the scope of its checks.", ""]
    for claim in found:
        lines += _finding(report, claim, anchors)
    lines += ["## Claims", ""]
    for section in outline.sections(report):
        lines += [f"### {text(section.title)}", ""] if section.title else []
        for claim in section.claims:
            lines += _claim(report, claim, anchors)
    if report.figures:
        lines += ["## Figures", ""]
        for fig in report.figures:
            lines += _figure(fig)
    lines += ["## Metadata", ""]
    rows = outline.flatten(report.metadata)
    if rows:
        lines += ["| Key | Value |", "|---|---|"] + [f"| {_code(k)} | {_cell(escape(v))} |" for k, v in rows]
    else:
        lines.append("No metadata recorded.")
    text_out = "\n".join(lines)
    return re.sub(r"\n{3,}", "\n\n", text_out).strip() + "\n"
