"""The claims report, walked once: findings first, then the claims by section (with their figures),
the metadata, and the checks in detail.

:func:`render_claims` goes through a :class:`~verify.report.Report` in the order of
:mod:`verify.render.outline` and asks a :class:`ClaimsWriter` for each piece, so REPORT.md and report.tex
share one skeleton (what a finding, a claim and a check show, and in which order) and differ only in
their writers (:class:`verify.render.markdown.MarkdownWriter`, :class:`verify.render.latex.LatexWriter`).

What a referee reads first: the findings table (severity, paper place, verdict and strength, why,
what it affects), then one entry per finding (a chain of related claims is one entry), each claim with
its printed and corrected statement and what was verified. Below it every claim has one line
(verdict, strength, scope, place); its statement and checks fold away (Markdown ``<details>``) or go to
the appendix (LaTeX). A check shared by several claims, or already shown in a finding, is written once
and referred to afterwards. Pure: same report, same text.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Protocol

from proofs_check.paper.findings import Finding
from proofs_check.results import CheckResult, ClaimResult, Status
from verify.render import outline
from verify.render.tex.source import classify
from verify.report import FigureRef, Report

#: what a report without findings says in their place
NO_FINDINGS = "Every claim holds as printed, within the scope of its checks."


@dataclass(frozen=True)
class ClaimLine:
    """The one line a claim gets in the claims section: ``place`` ("(7.4), line 797"), ``verdict``
    ("holds - proof"), ``scope``, and the prose facts that follow (conditional on, undecided)."""

    claim: ClaimResult
    anchor: str
    place: str
    verdict: str
    scope: str
    facts: tuple[str, ...]


class ClaimsWriter(Protocol):
    """The pieces of the claims report in one format. Inline pieces return a string, blocks a list
    of lines ("" a blank line; runs of blank lines collapse to one)."""

    def text(self, field: str) -> str:
        """A prose field (evidence, scope, title) with ``$...$`` as inline math."""

    def escape(self, text: str) -> str:
        """Plain text, escaped."""

    def formula(self, field: str) -> str:
        """A printed/corrected statement as a block ("" for an empty field)."""

    def inline_math(self, tex: str) -> str:
        """A formula within a line (math mode, or verbatim when it would not typeset)."""

    def code(self, text: str) -> str:
        """An identifier (claim id, check name) in typewriter type."""

    def status(self, status: Status) -> str:
        """A status word, emphasised."""

    def link(self, anchor: str, claim_id: str) -> str:
        """A link to the entry of claim ``claim_id`` (whose target is ``anchor``)."""

    def ref(self, anchor: str, text: str) -> str:
        """A link with a plain-text label to any target of the report."""

    def label(self, text: str) -> str:
        """A bold run-in label ("Printed.")."""

    def detail_key(self, key: str) -> str:
        """The dotted key of a check's details."""

    def begin(self, title: str) -> list[str]: ...

    def findings_table(self, sentence: str, rows: list[tuple[str, str, str, str, str, str]]) -> list[str]:
        """The findings first: ``sentence``, then (severity, finding, where, verdict, why, affects) rows."""

    def section(self, title: str) -> list[str]:
        """A part of the report: Findings, Claims, Metadata."""

    def subsection(self, title: str) -> list[str]:
        """A section of the paper, within Claims."""

    def finding_heading(self, finding: Finding, anchor: str) -> list[str]:
        """The heading of one finding (a claim or a chain), carrying the link target ``anchor``."""

    def bullets(self, items: list[str]) -> list[str]: ...

    def claim_entry(self, line: ClaimLine, body: list[str]) -> tuple[list[str], list[str]]:
        """A claim's line and its folded ``body`` (statement, checks): (lines in the claims section,
        lines of the appendix)."""

    def figure(self, fig: FigureRef) -> list[str]: ...

    def blueprint(self, fig: FigureRef) -> list[str]:
        """Where the dependency graph of the claims is (blueprint.html, the figure ``fig``)."""

    def metadata(self, rows: list[tuple[str, str]]) -> list[str]:
        """The metadata table of (dotted key, formatted value) rows (never empty)."""

    def appendix(self, lines: list[str]) -> list[str]:
        """The appendix that holds the claims' bodies ([] where they were folded in place)."""

    def end(self) -> list[str]: ...


def _inline(w: ClaimsWriter, field: str) -> str:
    """A printed/corrected field within a line: a formula as inline math, a sentence of the paper or
    prose as the writer typesets them (:func:`verify.render.tex.source.classify`)."""
    return w.inline_math(field) if classify(field) == "math" else w.formula(field)


def _place(claim: ClaimResult) -> str:
    parts = [claim.number] if claim.number else []
    if claim.line:
        parts.append(f"line {claim.line}")
    return ", ".join(parts)


def _verdict(claim: ClaimResult) -> str:
    return (claim.status.value + (f" - {claim.strength.value}" if claim.strength else "")
            + {True: ", rechecked", False: ", witness rejected"}.get(claim.rechecked, ""))


def finding_anchor(finding: Finding) -> str:
    """The link target of a finding's entry (``finding-stiff-body``)."""
    return "finding-" + outline.anchor(finding.id).removeprefix("claim-")


def _standing(claim: ClaimResult, w: ClaimsWriter, anchors: dict[str, str]) -> list[str]:
    """What stayed undecided, the gaps it rests on, which statement was judged (as facts)."""
    facts = []
    if claim.statement != "paper":
        facts.append(f"statement judged: {w.escape(claim.statement)}")
    if claim.conditional_on:
        ids = [w.link(anchors[u], u) if u in anchors else w.code(u) for u in claim.conditional_on]
        facts.append("conditional on " + _and(ids) + " (a gap, or a misprint whose correction changes what may be used)")
    if claim.undecided:
        facts.append("undecided: " + ", ".join(w.code(u) for u in claim.undecided))
    return facts


def _sentence(text: str) -> str:
    """``text`` as the start of a sentence: first letter capitalised unless it begins an identifier
    (``cor:contrazione_lip``, ``mu_i``) or a symbol."""
    text = text.strip()
    first = text.split(" ", 1)[0]
    if not text or not text[0].islower() or any(ch in first for ch in ":_()=") or len(first) == 1:
        return text
    return text[0].upper() + text[1:]


def _and(items: list[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1] if items else ""


def _findings_table(report: Report, w: ClaimsWriter, anchors: dict[str, str]) -> list[str]:
    sentence = outline.counts_sentence(report.results, report.findings)
    rows = []
    by_id = {r.id: r for r in report.results}
    for f in report.findings:
        flags = [by_id[c].rechecked for c in f.claims if c in by_id]
        rechecked = ", witness rejected" if False in flags else (", rechecked" if flags and all(flags) else "")
        title = w.ref(finding_anchor(f), f.title) if len(f.claims) > 1 else w.link(anchors[f.claims[0]], f.claims[0])
        if len(f.claims) > 1:
            title += ": " + " -> ".join(w.link(anchors[c], c) for c in f.claims)
        rows.append((f.severity, title, w.escape(f.where) or "-", f.verdict + rechecked, w.escape(f.why),
                     ", ".join(w.code(a) for a in f.affects[:6]) + (" ..." if len(f.affects) > 6 else "") or "-"))
    return w.findings_table(sentence, rows)


class _Seen:
    """What the report has written, and where: a check in full once (in the claims section), its
    evidence once (in a finding, or with the check)."""

    def __init__(self) -> None:
        self.checks: dict[tuple[str, str], tuple[str, str]] = {}
        self.evidence: dict[str, tuple[str, str]] = {}

    def check(self, check: CheckResult, anchor: str, place: str) -> tuple[str, str] | None:
        """None the first time ``check`` is met (it is recorded at ``anchor``), else where it was."""
        key = (check.name, check.evidence)
        if key in self.checks:
            return self.checks[key]
        self.checks[key] = (anchor, place)
        return None

    def evidence_at(self, evidence: str, anchor: str, place: str) -> tuple[str, str] | None:
        """None the first time a piece of evidence is met (recorded at ``anchor``), else where it was."""
        if evidence in self.evidence:
            return self.evidence[evidence]
        self.evidence[evidence] = (anchor, place)
        return None


def _affects(report: Report, claim: ClaimResult, w: ClaimsWriter, anchors: dict[str, str]) -> str:
    """What a finding affects, as one sentence: the consequence stated by the check that carries the
    finding (the first that states one), then the claims that use it."""
    consequence = next((c.consequences for c in outline.finding_checks(claim) if c.consequences), "")
    users = [w.link(anchors[u], u) for u in outline.used_by(report, claim.id)]
    used = f"it is used by {_and(users)}" if users else "no later claim uses it"
    if not consequence:
        return _sentence(used) + "."
    return w.text(_sentence(consequence.rstrip().rstrip("."))) + f"; {used}."


def _finding(report: Report, finding: Finding, w: ClaimsWriter, anchors: dict[str, str], seen: _Seen) -> list[str]:
    by_id = {c.id: c for c in report.results}
    anchor = finding_anchor(finding)
    lines = w.finding_heading(finding, anchor)
    lines += [f"{w.label('Why.')} {w.escape(_sentence(finding.why))}.", ""]
    for cid in finding.claims:
        claim = by_id[cid]
        head = f"{w.link(anchors[cid], cid)}" + (f" ({w.escape(_place(claim))})" if _place(claim) else "")
        head += f": {w.status(claim.status)} - {claim.strength.value}" if claim.strength else f": {w.status(claim.status)}"
        facts = _standing(claim, w, anchors)
        items = []
        if claim.printed:
            items.append(f"{w.label('Printed.')} {_inline(w, claim.printed)}")
        if claim.corrected:
            items.append(f"{w.label('Corrected.')} {_inline(w, claim.corrected)}")
        true = []
        for check in outline.finding_checks(claim):
            earlier = seen.evidence_at(check.evidence, anchor, cid)
            shown = w.text(_sentence(check.evidence.rstrip().rstrip("."))) if earlier is None \
                else f"as shown for {w.link(earlier[0], earlier[1])}"
            true.append(f"{shown} ({check.method.value}, {check.strength.value}).")
        if not claim.checks:
            true.append(w.text(_sentence(claim.reason or "no check implemented")) + ".")
        items.append(f"{w.label('What is true.')} " + " ".join(true))
        items.append(f"{w.label('What it affects.')} {_affects(report, claim, w, anchors)}")
        lines += [head + ("; " + "; ".join(facts) if facts else "") + "."] + w.bullets(items)
    return lines


def _check_line(check: CheckResult, w: ClaimsWriter, anchor: str, seen: _Seen, place: str) -> str:
    head = f"{w.code(check.name)} ({check.method.value}; {w.status(check.status)}, {check.strength.value})"
    earlier = seen.check(check, anchor, place)
    if earlier is not None:
        return f"{head}: as under {w.link(earlier[0], earlier[1])}."
    shown = seen.evidence_at(check.evidence, anchor, place)
    evidence = w.text(check.evidence) if shown is None else f"the evidence shown for {w.link(shown[0], shown[1])}"
    parts = [f"{head}, {w.text(check.scope)}: {evidence}" + ("" if evidence.rstrip().endswith(".") else ".")]
    if check.tolerance:
        parts.append(f"Tolerance: {w.text(check.tolerance)}.")
    if check.recheck:
        said = {True: "rechecked", False: "rejected", None: "not rechecked"}[check.rechecked]
        parts.append(f"Re-checker (python-flint, no sympy): {said}: {w.text(check.recheck)}.")
    if check.printed:
        parts.append(f"Checked as printed: {_inline(w, check.printed)}.")
    if check.corrected:
        parts.append(f"Corrected: {_inline(w, check.corrected)}.")
    if check.consequences:
        parts.append(f"Consequences: {w.text(check.consequences)}")
    rows = outline.flatten(check.details)
    if rows:
        parts.append("Details: " + "; ".join(f"{w.detail_key(k)} = {w.escape(v)}" for k, v in rows) + ".")
    return " ".join(parts)


def _claim(claim: ClaimResult, w: ClaimsWriter, anchor: str, anchors: dict[str, str], seen: _Seen,
           in_finding: bool) -> tuple[list[str], list[str]]:
    facts = tuple(_standing(claim, w, anchors))
    line = ClaimLine(claim, anchor, _place(claim), _verdict(claim), outline.claim_scope(claim), facts)
    items: list[str] = []
    if claim.printed and not in_finding:
        items.append(f"{w.label('Printed.')} {_inline(w, claim.printed)}")
    if claim.corrected and not in_finding:
        items.append(f"{w.label('Corrected.')} {_inline(w, claim.corrected)}")
    if claim.uses:
        items.append(f"{w.label('Uses.')} " + ", ".join(w.link(anchors[u], u) if u in anchors else w.code(u)
                                                        for u in claim.uses) + ".")
    if not claim.checks:
        items.append(w.text(claim.reason or "No check is implemented for this claim."))
    items += [_check_line(c, w, anchor, seen, claim.id) for c in claim.checks]
    return w.claim_entry(line, w.bullets(items))


def _figures_by_section(report: Report) -> tuple[dict[str, list[FigureRef]], list[FigureRef]]:
    """The figures placed after the section of the claim they illustrate (``FigureRef.claim``), and
    those without a claim of the report (shown at the end)."""
    section_of = {c.id: c.section for c in report.results}
    placed: dict[str, list[FigureRef]] = {}
    rest: list[FigureRef] = []
    for fig in report.figures:
        if fig.claim in section_of:
            placed.setdefault(section_of[fig.claim], []).append(fig)
        else:
            rest.append(fig)
    return placed, rest


def render_claims(report: Report, w: ClaimsWriter) -> str:
    """The whole claims report in ``w``'s format (deterministic: same report, same text).

    Order: title, findings table, one entry per finding (worst first), one line per claim in registry
    order grouped by the paper's sections with their figures, metadata, the appendix of check bodies.
    """
    anchors = outline.anchors(report)
    seen = _Seen()
    lines = w.begin(report.title)
    lines += _findings_table(report, w, anchors) + [""]
    if report.blueprint is not None:
        lines += w.blueprint(report.blueprint)
    lines += w.section("Findings")
    if not report.findings:
        lines += [NO_FINDINGS, ""]
    in_finding = {cid for f in report.findings for cid in f.claims}
    for finding in report.findings:
        lines += _finding(report, finding, w, anchors, seen)
    lines += w.section("Claims")
    placed, rest = _figures_by_section(report)
    appendix: list[str] = []
    for section in outline.sections(report):
        lines += w.subsection(section.title) if section.title else []
        for claim in section.claims:
            main, extra = _claim(claim, w, anchors[claim.id], anchors, seen, claim.id in in_finding)
            lines += main
            appendix += extra
        for fig in placed.get(section.title, []):
            lines += w.figure(fig)
    if rest:
        lines += w.section("Figures")
        for fig in rest:
            lines += w.figure(fig)
    lines += w.section("Metadata")
    rows = outline.flatten(report.metadata)
    lines += w.metadata(rows) if rows else ["No metadata recorded."]
    lines += w.appendix(appendix)
    lines += w.end()
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).strip() + "\n"
