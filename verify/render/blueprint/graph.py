"""The blueprint's graph as data (one node a claim, one edge a ``uses``) and in Graphviz's DOT.

Paper: every label (the graph of the claims and their ``uses``).
"""


from __future__ import annotations

import html
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from typing import TYPE_CHECKING, Literal

from proofs_check.results import ClaimResult, Kind, Status, Strength
from verify.render import outline
from verify.report import Report

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics
    pass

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


def node_style(kind: Kind | None, status: Status | None, fill: FillKind, shape: str | None = None, *,
               rechecked: bool = False) -> dict[str, str]:
    """The DOT attributes that draw a node: shape by kind, colour by verdict, fill by strength, a double
    border when the independent re-checker verified its witnesses (``rechecked``).

    ``status`` None: a node with no verdict of the paper's (a result that does not apply to a model),
    drawn grey and dashed.
    """
    border, tint = VERDICT_COLOURS[status] if status is not None else ("#8c959f", "#ffffff")
    styles = ["rounded"] if kind is Kind.EQUATION else []
    out = {"shape": shape or SHAPES.get(kind, "box"), "color": border, "penwidth": "2"}
    if rechecked:
        out["peripheries"] = "2"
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
                'that uses it; a double border: its witnesses were rechecked without sympy (python-flint)</TD></TR>')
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
                                              **node_style(n.kind, n.status, n.fill,
                                                           rechecked=n.claim.rechecked is True)) + ";")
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


#: the caption of the paper's blueprint figure
BLUEPRINT_CAPTION = ("Every claim of the paper in its order, grouped by section, with an arrow from each claim to "
                     "the claims that use it: shape by kind, colour by verdict, fill by strength, "
                     f"{CONDITIONAL_MARK} on a claim resting on a gap or a major misprint.")
