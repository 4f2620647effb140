"""reports/blueprint.html: the laid-out graph inline with a panel for the clicked claim and the
findings filter, self-contained (KaTeX vendored; no request leaves the page).
"""


from __future__ import annotations

import base64
import html
import json
import re
from typing import TYPE_CHECKING, Any

from proofs_check.results import Kind, Status
from verify.render import outline
from verify.render.blueprint.graph import (
    ASSETS,
    CONDITIONAL_MARK,
    FILL_MEANING,
    SHAPES,
    VERDICT_COLOURS,
    Node,
    blueprint,
)
from verify.render.tex.source import classify, expand_macros, math_pieces, neutralise_refs
from verify.report import Report

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics
    pass


# ------------------------------------------------------------------ the page


def _text_segments(text: str) -> list[list[str]]:
    """LaTeX prose as plain text: references as "(label)", simple commands dropped, ``~`` a space."""
    text = neutralise_refs(text, ref=lambda x: x, cite=lambda k, o: f"[{k}{', ' + o if o else ''}]")
    text = re.sub(r"\\(?:emph|textit|textbf|text|mathrm)\{([^{}]*)\}", r"\1", text)
    text = re.sub(r"\\(?:dots|ldots)(?![A-Za-z])", "...", text)
    text = re.sub(r"\\[,;: !]|~", " ", text).replace("---", "\u2014").replace("--", "\u2013")
    return [["text", text]] if text else []


def _math(tex: str) -> str:
    """Math for KaTeX: references as text, the paper's macros expanded (KaTeX knows none of them)."""
    tex = neutralise_refs(tex, ref=lambda x: rf"\text{{{x}}}", cite=lambda k, o: rf"\text{{[{k}]}}")
    return " ".join(expand_macros(tex).split())


def segments(field: str) -> list[list[str]]:
    """A statement as ``[kind, text]`` pieces for the page's script: ``text`` (shown as text),
    ``math`` (inline) and ``display`` (KaTeX typesets both); prose stays text
    (:func:`verify.render.tex.source.classify` tells them apart, as for REPORT.md)."""
    kind = classify(field)
    if kind == "empty":
        return []
    if kind == "math":
        return [["display", _math(field)]]
    pieces = math_pieces(field)
    if kind == "prose" or pieces is None:
        return [["text", field]]
    out: list[list[str]] = []
    for is_math, piece in pieces:
        out += [["math", _math(piece)]] if is_math else _text_segments(piece)
    return out


def _panel_data(n: Node) -> dict[str, Any]:
    """What the panel shows of one claim (JSON for the page's script)."""
    c = n.claim
    return {
        "id": n.id, "key": n.key, "kind": n.kind.value, "title": n.title, "section": n.section,
        "line": n.line, "number": n.number, "status": n.status.value,
        "strength": n.strength.value if n.strength else None, "scope": outline.claim_scope(c),
        "statement": c.statement, "printed": segments(c.printed), "printed_source": c.printed,
        "corrected": segments(c.corrected), "corrected_source": c.corrected, "reason": c.reason,
        "undecided": list(c.undecided), "conditional_on": list(n.conditional_on),
        "uses": list(n.uses), "used_by": list(n.used_by), "affected": n.affected,
        "checks": [{"name": k.name, "method": k.method.value, "status": k.status.value,
                    "strength": k.strength.value if k.strength else None, "scope": k.scope,
                    "evidence": k.evidence, "tolerance": k.tolerance, "consequences": k.consequences,
                    "corrected": segments(k.corrected) if k.status is Status.MISPRINT else []}
                   for k in c.checks],
    }


def _asset(name: str) -> str:
    return (ASSETS / name).read_text(encoding="utf-8")


def _katex_css() -> str:
    """KaTeX's styles with each font as a data: URL (woff2 only: every browser that runs the page
    reads it), so the page requests nothing."""
    fonts = ASSETS / "katex" / "fonts"

    def inline(m: re.Match[str]) -> str:
        data = base64.b64encode((fonts / f"{m.group(1)}.woff2").read_bytes()).decode("ascii")
        return f'src:url(data:font/woff2;base64,{data}) format("woff2")'

    css = re.sub(r'src:url\(fonts/(KaTeX_[A-Za-z0-9_-]+)\.woff2\) format\("woff2"\)[^;}]*', inline,
                 _asset("katex/katex.min.css"))
    assert "url(fonts/" not in css, "a KaTeX font the page would have to fetch"
    return css


def _script_json(data: Any) -> str:
    """JSON safe inside a <script> element (no ``</``, no HTML comment openers)."""
    text = json.dumps(data, sort_keys=True, ensure_ascii=True, separators=(",", ":"), allow_nan=False)
    return text.replace("</", "<\\/").replace("<!--", "<\\!--")


def _legend_html() -> str:
    """The page's legend: verdict colours, strength fills, the dagger, the shapes."""
    items = []
    for s in Status:
        border, tint = VERDICT_COLOURS[s]
        items.append(f'<li><span class="swatch" style="border-color:{border};background:{tint}"></span>{s.value}: '
                     f"{html.escape(outline.STATUS_MEANING[s])}</li>")
    fills = "".join(f'<li><span class="swatch fill-{f}"></span>{html.escape(FILL_MEANING[f])}</li>'
                    for f in ("solid", "gradient", "ring", "none"))
    shapes = ", ".join(f"{SHAPES[k]}: {k.value}" for k in Kind)
    return (f'<div class="legend"><h2>Legend</h2><ul class="verdicts">{"".join(items)}</ul>'
            f'<ul class="fills">{fills}</ul>'
            f"<p>{CONDITIONAL_MARK} conditional on a gap or a major misprint it rests on. Shapes: "
            f"{html.escape(shapes)} (rounded box: equation). An arrow runs from a claim to a claim that uses it. "
            "A double border: the claim's witnesses were rechecked without sympy (python-flint, "
            "<code>verify recheck</code>).</p></div>")


def render_html(report: Report, svg: str) -> str:
    """reports/blueprint.html: one self-contained page (no request leaves it: scripts, styles, fonts
    inline) with ``svg``, the graph :func:`to_dot` wrote as laid out by dot
    (:func:`verify.graphviz.layout_svg`), a panel for the clicked claim and the findings filter."""
    bp = blueprint(report)
    data = {"claims": [_panel_data(n) for n in bp.nodes],
            "edges": [{"key": e.key, "used": e.used, "user": e.user} for e in bp.edges]}
    counts = ", ".join(f"{n} {s.value}" for s, n in outline.status_counts(report))
    findings = sum(1 for n in bp.nodes if n.status is not Status.HOLDS)
    title = html.escape(f"Blueprint: {report.title}" if report.title else "Blueprint")
    return "\n".join([
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        # the page may load nothing from anywhere: the browser refuses what a stray URL would fetch
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
        "style-src 'unsafe-inline'; font-src data:; img-src data:\">",
        f"<title>{title}</title>",
        f"<style>{_katex_css()}</style>",
        f"<style>{_asset('blueprint.css')}</style>",
        "</head>",
        "<body>",
        '<header><h1>Blueprint of the paper\'s claims</h1>',
        f'<p class="summary">{len(bp.nodes)} claims ({html.escape(counts)}), {len(bp.edges)} uses; '
        f"{findings} claims that do not hold as printed affect {sum(n.affected for n in bp.nodes)} claims. Click a claim for its "
        "statement, verdict and evidence.</p>",
        '<div class="controls"><label><input type="checkbox" id="findings-filter"> show only the findings and '
        'what they affect</label> <button type="button" id="zoom-out" title="zoom out">&minus;</button>'
        '<button type="button" id="zoom-in" title="zoom in">+</button>'
        '<button type="button" id="zoom-fit" title="fit the width">fit</button></div>',
        _legend_html(),
        "</header>",
        '<main><div id="graph">' + svg + "</div>",
        '<aside id="panel" aria-live="polite"><p class="hint">Click a claim of the graph.</p></aside></main>',
        f'<script type="application/json" id="blueprint-data">{_script_json(data)}</script>',
        f"<script>{_asset('katex/katex.min.js')}</script>",
        f"<script>{_asset('blueprint.js')}</script>",
        "</body>",
        "</html>",
    ]) + "\n"
