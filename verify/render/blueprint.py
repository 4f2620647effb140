"""The paper's blueprint: every claim as a node of its dependency graph, coloured by verdict and strength.

As in the blueprints of large formalisation projects, the picture shows at a glance where the weak
links are and what rests on them:

- **nodes**: one per claim, in the paper's order, grouped by section; shape by kind (:data:`SHAPES`),
  border and tint by verdict (:data:`VERDICT_COLOURS`), fill by strength (:data:`STRENGTH_FILL`:
  solid for a proof, a gradient for a finite range, a ring for named instances, no fill for
  evidence), a dagger on a claim ``conditional_on`` a gap or a major misprint;
- **edges**: from the registry's ``uses``, drawn from the claim used to the claim using it.

:func:`blueprint` builds the graph as data from the run's :class:`~verify.report.Report` (the
renderers' input); :func:`to_dot` writes it in Graphviz's language, which :mod:`verify.graphviz` has
``dot`` lay out (the one layout engine; no layout is computed here). :func:`render_html` is
reports/blueprint.html: the laid-out SVG inline, with inline scripts and styles (KaTeX for the
statements, vendored under ``assets/katex``) so the page works offline; clicking a node shows the
claim. :func:`model_blueprint` is the small graph of a model report (the results that apply to a
model and the hypotheses they need, coloured by the model's verdicts), :func:`model_to_dot` its DOT.

All of these are pure: text in, text out, no file and no subprocess (running ``dot`` and writing the
files is :mod:`verify.graphviz`'s).

Paper: every label (the graph of the claims and their ``uses``).
"""

from __future__ import annotations

import base64
import html
import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from typing import TYPE_CHECKING, Any, Literal

from proofs_check.results import ClaimResult, Kind, Status, Strength

from verify.render import outline
from verify.render.tex.source import classify, dollar_positions, expand_macros, neutralise_refs
from verify.report import Report

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics
    from proofs_check.hypotheses.model import HypothesesReport
    from proofs_check.prediction import TheoremPrediction

#: Graphviz node shape of each kind of claim (Lean blueprints: boxes for definitions, ovals for results)
SHAPES: dict[Kind, str] = {
    Kind.HYPOTHESIS: "hexagon",
    Kind.DEFINITION: "box",
    Kind.EQUATION: "box",  # rounded (see _node_style): a formula, not a definition
    Kind.THEOREM: "doubleoctagon",
    Kind.PROPOSITION: "octagon",
    Kind.LEMMA: "ellipse",
    Kind.COROLLARY: "egg",
    Kind.EXAMPLE: "note",
    Kind.REMARK: "tab",
    Kind.STATEMENT: "parallelogram",
}
#: (border, tint) of each verdict; the tint fills the node as its strength says
VERDICT_COLOURS: dict[Status, tuple[str, str]] = {
    Status.HOLDS: ("#1a7f37", "#aceebb"),
    Status.MISPRINT: ("#bc4c00", "#ffc680"),
    Status.GAP: ("#8250df", "#d8b9ff"),
    Status.FAILS: ("#cf222e", "#ffaba8"),
    Status.UNDETERMINED: ("#57606a", "#d0d7de"),
}
FillKind = Literal["solid", "gradient", "ring", "none"]
#: how a node is filled for each strength (None: a verdict no check reached, i.e. undetermined)
STRENGTH_FILL: dict[Strength | None, FillKind] = {
    Strength.PROOF: "solid", Strength.FINITE: "gradient", Strength.INSTANCE: "ring",
    Strength.EVIDENCE: "none", None: "none",
}
#: what each fill says, for the legends
FILL_MEANING: dict[FillKind, str] = {
    "solid": "solid: proof (symbolic for general n, or certified exactly)",
    "gradient": "gradient: finite (exact for every n up to a stated N)",
    "ring": "ring: instance (exact or certified for named models)",
    "none": "no fill, dashed border: evidence (floating point or property runs)",
}
#: the mark after the label of a claim that rests on a gap or a major misprint
CONDITIONAL_MARK = "\u2020"
#: the font of the layout; the same family in the SVG, the PDF and the page
FONT = "DejaVu Sans"
ASSETS = resources.files("verify.render") / "assets"


# ------------------------------------------------------------------ the graph as data


@dataclass(frozen=True)
class Node:
    """One claim of the blueprint: what the picture and the panel show.

    ``key`` is the claim's HTML id (:func:`verify.render.outline.anchors`); ``affected``: a finding
    (a claim that does not hold) or a claim resting on one through ``uses``, transitively.
    """

    id: str
    key: str
    kind: Kind
    status: Status
    strength: Strength | None
    section: str
    title: str
    line: int
    number: str
    label: str
    conditional_on: tuple[str, ...]
    uses: tuple[str, ...]
    used_by: tuple[str, ...]
    affected: bool
    claim: ClaimResult

    @property
    def fill(self) -> FillKind:
        return STRENGTH_FILL[self.strength]


@dataclass(frozen=True)
class Edge:
    """``user`` uses ``used`` (drawn from ``used`` to ``user``)."""

    used: str
    user: str
    key: str


@dataclass(frozen=True)
class Blueprint:
    """The graph: nodes in the paper's order, edges in the order of each claim's ``uses``."""

    nodes: tuple[Node, ...]
    edges: tuple[Edge, ...]
    sections: tuple[str, ...]

    def node(self, claim_id: str) -> Node:
        return next(n for n in self.nodes if n.id == claim_id)


def _label(claim: ClaimResult) -> str:
    """A node's text: the id, then the number as typeset (or the source line), then the dagger."""
    place = claim.number or (f"line {claim.line}" if claim.line else "")
    mark = f" {CONDITIONAL_MARK}" if claim.conditional_on else ""
    return claim.id + mark + (f"\n{place}" if place else "")


def blueprint(report: Report) -> Blueprint:
    """The dependency graph of the report's claims.

    Every result is a node; every ``uses`` entry naming a claim of the report an edge (an entry naming
    a claim outside the report, as with ``verify claims`` on a selection, has no node to point to).
    """
    results = report.results
    keys = outline.anchors(report)
    known = {c.id for c in results}
    used_by: dict[str, list[str]] = {c.id: [] for c in results}
    edges = []
    for claim in results:
        for u in dict.fromkeys(claim.uses):
            if u in known and u != claim.id:
                used_by[u].append(claim.id)
                edges.append(Edge(used=u, user=claim.id, key=f"{keys[u]}--{keys[claim.id]}"))
    affected = {c.id for c in results if c.status is not Status.HOLDS}
    todo = list(affected)
    while todo:
        for user in used_by[todo.pop()]:
            if user not in affected:
                affected.add(user)
                todo.append(user)
    nodes = tuple(Node(id=c.id, key=keys[c.id], kind=c.kind, status=c.status, strength=c.strength,
                       section=c.section, title=c.title, line=c.line, number=c.number, label=_label(c),
                       conditional_on=c.conditional_on, uses=tuple(u for u in dict.fromkeys(c.uses) if u in known),
                       used_by=tuple(used_by[c.id]), affected=c.id in affected, claim=c) for c in results)
    return Blueprint(nodes=nodes, edges=tuple(edges), sections=tuple(s.title for s in outline.sections(report)))


# ------------------------------------------------------------------ Graphviz


def _q(text: str) -> str:
    """A DOT double-quoted string (newlines as centred line breaks)."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _attrs(**attrs: str | float) -> str:
    return "[" + ", ".join(f"{k}={_q(str(v))}" for k, v in attrs.items()) + "]"


def node_style(kind: Kind | None, status: Status | None, fill: FillKind, shape: str | None = None) -> dict[str, str]:
    """The DOT attributes that draw a node: shape by kind, colour by verdict, fill by strength.

    ``status`` None: a node with no verdict of the paper's (a result that does not apply to a model),
    drawn grey and dashed.
    """
    border, tint = VERDICT_COLOURS[status] if status is not None else ("#8c959f", "#ffffff")
    styles = ["rounded"] if kind is Kind.EQUATION else []
    out = {"shape": shape or SHAPES.get(kind, "box"), "color": border, "penwidth": "2"}
    if fill == "solid":
        styles.append("filled")
        out["fillcolor"] = tint
    elif fill == "gradient":
        styles.append("filled")
        out.update(fillcolor=f"{tint}:#ffffff", gradientangle="270")
    elif fill == "ring":
        styles.append("radial")
        out["fillcolor"] = f"#ffffff:{tint}"
    else:
        styles += ["filled", "dashed"]
        out["fillcolor"] = "#ffffff"
    if status is None:
        styles.append("dashed")
    out["style"] = ",".join(dict.fromkeys(styles))
    return out


def _graph_header(name: str) -> list[str]:
    """The opening of a graph: top to bottom, one font, grey edges."""
    graph = _attrs(rankdir="TB", newrank="true", nodesep="0.25", ranksep="0.45", fontname=FONT, fontsize="13",
                   labeljust="l", bgcolor="white", pad="0.2")
    return [f"digraph {_q(name)} {{", f"  graph {graph};",
            f"  node {_attrs(fontname=FONT, fontsize='10', margin='0.08,0.04')};",
            f"  edge {_attrs(color='#8c959f', arrowsize='0.6', penwidth='1')};"]


def _legend_node() -> list[str]:
    """The legend of the static figure: an HTML-like table (the page has its own, in HTML)."""
    rows = []
    cells = "".join(f'<TD BGCOLOR="{VERDICT_COLOURS[s][1]}" COLOR="{VERDICT_COLOURS[s][0]}" BORDER="2">{s.value}</TD>'
                    for s in Status)
    rows.append(f'<TR><TD ALIGN="LEFT"><B>verdict</B></TD>{cells}</TR>')
    fills = "; ".join(FILL_MEANING[f] for f in ("solid", "gradient", "ring", "none"))
    rows.append(f'<TR><TD ALIGN="LEFT"><B>strength</B></TD><TD COLSPAN="{len(Status)}" ALIGN="LEFT">{html.escape(fills)}</TD></TR>')
    shapes = "; ".join(f"{SHAPES[k]} {k.value}" for k in Kind)
    rows.append(f'<TR><TD ALIGN="LEFT"><B>shape</B></TD><TD COLSPAN="{len(Status)}" ALIGN="LEFT">'
                f'{html.escape(shapes)} (rounded box: equation)</TD></TR>')
    rows.append(f'<TR><TD ALIGN="LEFT"><B>{CONDITIONAL_MARK}</B></TD><TD COLSPAN="{len(Status)}" ALIGN="LEFT">'
                'conditional on a gap or a major misprint it rests on; an arrow runs from a claim to a claim '
                'that uses it</TD></TR>')
    table = '<TABLE BORDER="0" CELLBORDER="1" CELLSPACING="2" CELLPADDING="3">' + "".join(rows) + "</TABLE>"
    return [f'  "legend" [shape=plaintext, fontsize="9", id="legend", label=<{table}>];']


def _section_order(bp: Blueprint, by_section: Mapping[str, Sequence[Node]]) -> list[str]:
    """Each section's heading and the invisible edges that stack the sections in the paper's order:
    the last claims of a section (those no claim of the section uses) above the next heading, the
    heading above the first claims of its section (those that use no claim of their section)."""
    lines = []
    for k, title in enumerate(bp.sections):
        below = by_section[title]
        ids_below = {n.id for n in below}
        heading = f"section-{k}"
        lines.append(f"  {_q(heading)} " + _attrs(label=title, id=heading, shape="plaintext", fontsize="14",
                                                   fontcolor="#24292f", **{"class": "bp-section"}) + ";")
        if k:
            above = by_section[bp.sections[k - 1]]
            ids_above = {n.id for n in above}
            lines += [f"  {_q(n.id)} -> {_q(heading)} [style=invis];" for n in above if not set(n.used_by) & ids_above]
        lines += [f"  {_q(heading)} -> {_q(n.id)} [style=invis];" for n in below if not set(n.uses) & ids_below]
    return lines


def to_dot(bp: Blueprint, *, legend: bool = False) -> str:
    """The blueprint in Graphviz's language: the sections in the paper's order, each under its
    heading, each claim's node (``id`` its HTML key, ``class`` its verdict, strength and kind, for
    the page's script and styles), then the edges. Deterministic: everything in the graph's order.

    The sections are not Graphviz clusters: edges between sections would be routed around the
    clusters' boxes; the headings and invisible edges keep the order instead.
    """
    lines = _graph_header("blueprint")
    by_section: dict[str, list[Node]] = {}
    for n in bp.nodes:
        by_section.setdefault(n.section, []).append(n)
    for n in bp.nodes:
        cls = f"bp-node status-{n.status.value} strength-{n.strength.value if n.strength else 'none'} kind-{n.kind.value}"
        lines.append(f"  {_q(n.id)} " + _attrs(label=n.label, id=n.key, **{"class": cls},
                                              tooltip=f"{n.id}: {n.status.value}",
                                              **node_style(n.kind, n.status, n.fill)) + ";")
    lines += _section_order(bp, by_section)
    order = {title: k for k, title in enumerate(bp.sections)}
    section_of = {n.id: order[n.section] for n in bp.nodes}
    for e in bp.edges:
        # an edge back to an earlier section (the appendix's lemmas used in section 2) does not rank
        # its ends: the sections stay in the paper's order
        extra = {"constraint": "false"} if section_of[e.used] > section_of[e.user] else {}
        lines.append(f"  {_q(e.used)} -> {_q(e.user)} " + _attrs(id=e.key, **{"class": "bp-edge"}, **extra) + ";")
    if legend:
        lines += _legend_node()
        # below everything: the legend hangs from the last claims of the last section, invisibly
        last = by_section[bp.sections[-1]] if bp.sections else []
        ids = {n.id for n in last}
        lines += [f"  {_q(n.id)} -> \"legend\" [style=invis];" for n in last if not set(n.used_by) & ids]
    lines.append("}")
    return "\n".join(lines) + "\n"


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
    positions = dollar_positions(field)
    if kind == "prose" or len(positions) % 2:
        return [["text", field]]
    out, last = [], 0
    for a, b in zip(positions[::2], positions[1::2]):
        out += _text_segments(field[last:a]) + [["math", _math(field[a + 1:b])]]
        last = b + 1
    return out + _text_segments(field[last:])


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
            f"{html.escape(shapes)} (rounded box: equation). An arrow runs from a claim to a claim that uses it.</p></div>")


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


# ------------------------------------------------------------------ the model report's graph


@dataclass(frozen=True)
class ModelNode:
    """A node of a model's graph: a result of the paper or a hypothesis (or an unlabelled condition)."""

    id: str
    kind: Kind | None
    status: Status | None
    label: str


def model_blueprint(hypotheses: HypothesesReport, theorems: Sequence[TheoremPrediction]
                    ) -> tuple[tuple[ModelNode, ...], tuple[tuple[str, str], ...]]:
    """The results of the paper for one model and the hypotheses they need, as (nodes, edges).

    ``hypotheses`` a :class:`~proofs_check.hypotheses.model.HypothesesReport` (its verdicts name the
    hypotheses' statuses), ``theorems`` the :class:`~proofs_check.prediction.TheoremPrediction` of
    each result. A hypothesis is coloured by the status the result's ``statuses`` give it (for
    hyp:stiffbody the corrected (A6), the one the proof needs); a result by what the model shows:
    ``holds`` when it applies and the dynamics confirm it, ``fails`` when they contradict it,
    ``undetermined`` when it applies or may apply but nothing decided, no verdict (grey, dashed) when
    it does not apply. A result whose proof has a gap this model falls into gets the dagger. Edges
    (hypothesis, result) in the order of each result's ``needs``.
    """
    from proofs_check import paper

    kinds = {s.id: s.kind for s in paper.statements()}
    verdicts = {v.id: v.status for v in hypotheses.verdicts}
    hyp_status: dict[str, Status] = {}
    nodes: list[ModelNode] = []
    edges: list[tuple[str, str]] = []
    for t in theorems:
        if t.applies == "no":
            status, word = None, "does not apply"
        elif t.confirmed is False:
            status, word = Status.FAILS, "contradicted"
        elif t.applies == "yes" and t.confirmed is True:
            status, word = Status.HOLDS, "applies, confirmed"
        else:
            status, word = Status.UNDETERMINED, "applies" if t.applies == "yes" else "may apply"
        mark = f" {CONDITIONAL_MARK}" if t.proof_gap else ""
        nodes.append(ModelNode(t.id, kinds.get(t.id, Kind.THEOREM), status, f"{t.id}{mark}\n{word}"))
        for h in t.needs:
            hyp_status.setdefault(h, Status(t.statuses.get(h, verdicts.get(h, Status.UNDETERMINED))))
            edges.append((h, t.id))
    # hyp:stiffbody is judged in its corrected form for the results (applicable_theorems)
    hyps = [ModelNode(h, Kind.HYPOTHESIS if h in kinds else None, s,
                      f"{h}\n{'corrected: ' if h == 'hyp:stiffbody' else ''}{s.value}") for h, s in hyp_status.items()]
    return tuple(hyps + nodes), tuple(edges)


def model_to_dot(hypotheses: HypothesesReport, theorems: Sequence[TheoremPrediction]) -> str:
    """A model's graph in Graphviz's language: the hypotheses in one row above the results."""
    nodes, edges = model_blueprint(hypotheses, theorems)
    lines = _graph_header("model blueprint")
    hyp_ids = {a for a, _ in edges}
    lines.append("  { rank=same; " + " ".join(_q(n.id) for n in nodes if n.id in hyp_ids) + " }")
    for n in nodes:
        style = node_style(n.kind, n.status, "solid" if n.status is not None else "none",
                           shape=None if n.kind is not None else "hexagon")
        lines.append(f"  {_q(n.id)} " + _attrs(label=n.label, **style) + ";")
    status = {n.id: n.status for n in nodes}
    for h, t in edges:
        colour = VERDICT_COLOURS[status[h]][0] if status[h] is not Status.HOLDS else "#8c959f"
        lines.append(f"  {_q(h)} -> {_q(t)} " + _attrs(color=colour) + ";")
    lines.append("}")
    return "\n".join(lines) + "\n"


#: the model graph's caption, for the report that shows it
MODEL_BLUEPRINT_CAPTION = ("The results of the paper for this model and the hypotheses each needs: a hypothesis "
                           "coloured by its verdict for the model, a result green when it applies and the dynamics "
                           "confirm it, red when they contradict it, grey when undecided, dashed when it does not "
                           f"apply; {CONDITIONAL_MARK}: the published proof has a gap this model falls into.")
#: the caption of the paper's blueprint figure
BLUEPRINT_CAPTION = ("Every claim of the paper in its order, grouped by section, with an arrow from each claim to "
                     "the claims that use it: shape by kind, colour by verdict, fill by strength, "
                     f"{CONDITIONAL_MARK} on a claim resting on a gap or a major misprint.")
