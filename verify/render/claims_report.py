"""The claims report, walked once: title, summary, findings, claims by section, figures, metadata.

:func:`render_claims` goes through a :class:`~verify.report.Report` in the order of
:mod:`verify.render.outline` and asks a :class:`ClaimsWriter` for each piece, so REPORT.md and report.tex
share one skeleton (what a finding, a claim and a check show, and in which order) and differ only in
their writers (:class:`verify.render.markdown.MarkdownWriter`, :class:`verify.render.latex.LatexWriter`).
Pure: same report, same text.
"""

from __future__ import annotations

import re
from typing import Protocol

from proofs_check.results import CheckResult, ClaimResult, Status

from verify.render import outline
from verify.report import FigureRef, Report

#: what a report without findings says in their place
NO_FINDINGS = "Every claim holds as printed, within the scope of its checks."


class ClaimsWriter(Protocol):
    """The pieces of the claims report in one format. Inline pieces return a string, blocks a list
    of lines ("" a blank line; runs of blank lines collapse to one)."""

    def text(self, field: str) -> str:
        """A prose field (evidence, scope, title) with ``$...$`` as inline math."""

    def escape(self, text: str) -> str:
        """Plain text, escaped."""

    def formula(self, field: str) -> str:
        """A printed/corrected statement as a block ("" for an empty field)."""

    def code(self, text: str) -> str:
        """An identifier (claim id, check name) in typewriter type."""

    def status(self, status: Status) -> str:
        """A status word, emphasised."""

    def link(self, anchor: str, claim_id: str) -> str:
        """A link to the entry of claim ``claim_id`` (whose target is ``anchor``)."""

    def label(self, text: str) -> str:
        """A bold run-in label ("Printed.")."""

    def detail_key(self, key: str) -> str:
        """The dotted key of a check's details."""

    def begin(self, title: str) -> list[str]: ...

    def summary(self, sentence: str, rows: list[tuple[str, str, Status, str, str]]) -> list[str]:
        """The summary: ``sentence``, then a table of (link, kind, status, methods, scope) rows."""

    def findings_table(self, sentence: str, rows: list[tuple[str, str, str, str, str, str]]) -> list[str]:
        """The findings first: ``sentence``, then (severity, finding, where, verdict, why, affects) rows."""

    def section(self, title: str) -> list[str]:
        """A part of the report: Findings, Claims, Figures, Metadata."""

    def subsection(self, title: str) -> list[str]:
        """A section of the paper, within Claims."""

    def finding_heading(self, claim: ClaimResult, anchor: str) -> list[str]:
        """The heading of a finding and the meaning of its status, with a link to the full entry."""

    def bullets(self, items: list[str]) -> list[str]: ...

    def claim_heading(self, claim: ClaimResult, anchor: str) -> list[str]:
        """The heading of a claim's entry, carrying its link target ``anchor``."""

    def check_heading(self, index: int, name: str) -> list[str]: ...

    def fields(self, rows: list[tuple[str, str]]) -> list[str]:
        """A list of (name, value) pairs."""

    def figure(self, fig: FigureRef) -> list[str]: ...

    def metadata(self, rows: list[tuple[str, str]]) -> list[str]:
        """The metadata table of (dotted key, formatted value) rows (never empty)."""

    def end(self) -> list[str]: ...


def _summary(report: Report, w: ClaimsWriter, anchors: dict[str, str]) -> list[str]:
    counts = ", ".join(f"{n} {s.value}" for s, n in outline.status_counts(report))
    sentence = f"{len(report.results)} claims checked: {counts}." if report.results else "No claims were checked."
    rows = [(w.link(anchors[c.id], c.id), c.kind.value, c.status,
             (", ".join(outline.claim_methods(c)) or "none") + (f"; {c.strength.value}" if c.strength else ""),
             w.text(outline.claim_scope(c))) for c in report.results]
    return w.summary(sentence, rows)


def _standing(claim: ClaimResult, w: ClaimsWriter, anchors: dict[str, str] | None = None) -> list[str]:
    """How strong the verdict is, what stayed undecided, and the gaps it rests on (as facts)."""
    facts = []
    if claim.strength:
        facts.append(f"strength: {claim.strength.value}")
    if claim.statement != "paper":
        facts.append(f"statement judged: {w.escape(claim.statement)}")
    if claim.undecided:
        facts.append("undecided: " + ", ".join(w.code(u) for u in claim.undecided))
    if claim.conditional_on:
        ids = [w.link(anchors[u], u) if anchors and u in anchors else w.code(u) for u in claim.conditional_on]
        facts.append("conditional on " + ", ".join(ids) + " (a gap, or a misprint whose correction changes what may be used)")
    return facts


def _findings_table(report: Report, w: ClaimsWriter, anchors: dict[str, str]) -> list[str]:
    strengths: dict[str, int] = {}
    for c in report.results:
        if c.status is Status.HOLDS and c.strength:
            strengths[c.strength.value] = strengths.get(c.strength.value, 0) + 1
    held = sum(strengths.values())
    by = ", ".join(f"{n} by {s}" for s, n in sorted(strengths.items(), key=lambda kv: -kv[1]))
    severities = [f.severity for f in report.findings]
    counted = ", ".join(f"{severities.count(s)} {s}" for s in ("major", "minor", "typo") if s in severities)
    sentence = (f"{len(report.results)} claims: {held} hold ({by}); {len(report.findings)} findings ({counted})."
                if report.results else "No claims were checked.")
    rows = []
    for f in report.findings:
        title = w.link(anchors[f.claims[0]], f.claims[0]) if len(f.claims) == 1 else w.escape(f.title)
        if len(f.claims) > 1:
            title += ": " + " -> ".join(w.link(anchors[c], c) for c in f.claims)
        rows.append((f.severity, title, w.escape(f.where) or "-", f.verdict, w.escape(f.why),
                     ", ".join(w.code(a) for a in f.affects[:6]) + (" ..." if len(f.affects) > 6 else "") or "-"))
    return w.findings_table(sentence, rows)


def _finding(report: Report, claim: ClaimResult, w: ClaimsWriter, anchors: dict[str, str]) -> list[str]:
    lines = w.finding_heading(claim, anchors[claim.id])
    standing = _standing(claim, w, anchors)
    if standing:
        lines += ["; ".join(standing).capitalize() + ".", ""]
    lines += [w.label("Printed."), "", w.formula(claim.printed) or "(no statement recorded)", ""]
    items = [f"{w.code(check.name)} ({check.method.value}, {check.status.value}): {w.text(check.evidence)}"
             for check in outline.finding_checks(claim)]
    if not claim.checks:
        items.append(w.text(claim.reason or "no check implemented"))
    lines += [w.label("What is true.")] + w.bullets(items)
    if claim.corrected:
        lines += [w.label("Corrected statement."), "", w.formula(claim.corrected), ""]
    affects = [w.text(a) for a in outline.claim_consequences(claim)]
    users = outline.used_by(report, claim.id)
    if users:
        affects.append("used by " + ", ".join(w.link(anchors[u], u) for u in users))
    lines += [f"{w.label('What it affects.')} {'; '.join(affects) or 'no later claim uses it'}.", ""]
    return lines


def _check(index: int, check: CheckResult, w: ClaimsWriter) -> list[str]:
    rows = [("Method", check.method.value), ("Status", w.status(check.status)), ("Strength", check.strength.value),
            ("Scope", w.text(check.scope))]
    if check.tolerance:
        rows.append(("Tolerance", w.text(check.tolerance)))
    rows.append(("Evidence", w.text(check.evidence)))
    if check.consequences:
        rows.append(("Consequences", w.text(check.consequences)))
    if check.details:
        rows.append(("Details", "; ".join(f"{w.detail_key(k)} = {w.escape(v)}" for k, v in outline.flatten(check.details))))
    lines = w.check_heading(index, check.name) + w.fields(rows)
    for label, field in (("Checked as printed", check.printed), ("Corrected", check.corrected)):
        if field:
            lines += [f"{label}:", "", w.formula(field), ""]
    return lines


def _claim(claim: ClaimResult, w: ClaimsWriter, anchor: str) -> list[str]:
    facts = [f"Kind: {claim.kind.value}", f"status: {w.status(claim.status)}"] + _standing(claim, w)
    if claim.line:
        facts.insert(1, "paper: " + w.escape(f"line {claim.line}" + (f", {claim.number}" if claim.number else "")))
    if claim.uses:
        facts.append("uses: " + ", ".join(w.code(u) for u in claim.uses))
    lines = w.claim_heading(claim, anchor)
    lines += ["; ".join(facts) + ".", "", "Printed:", "", w.formula(claim.printed) or "(no statement recorded)", ""]
    if claim.reason:
        lines += [f"Reason: {w.text(claim.reason)}", ""]
    if claim.corrected:
        lines += ["Corrected:", "", w.formula(claim.corrected), ""]
    if not claim.checks:
        lines += ["No check is implemented for this claim.", ""]
    for k, check in enumerate(claim.checks, start=1):
        lines += _check(k, check, w)
    return lines


def render_claims(report: Report, w: ClaimsWriter) -> str:
    """The whole claims report in ``w``'s format (deterministic: same report, same text).

    Order: title, summary table, findings (worst first), one entry per claim in registry order grouped
    by the paper's sections, figures, metadata (:mod:`verify.render.outline`).
    """
    anchors = outline.anchors(report)
    lines = w.begin(report.title)
    lines += _findings_table(report, w, anchors) + [""]
    lines += _summary(report, w, anchors) + [""]
    lines += w.section("Findings")
    found = outline.findings(report)
    if not found:
        lines += [NO_FINDINGS, ""]
    for claim in found:
        lines += _finding(report, claim, w, anchors)
    lines += w.section("Claims")
    for section in outline.sections(report):
        lines += w.subsection(section.title) if section.title else []
        for claim in section.claims:
            lines += _claim(claim, w, anchors[claim.id])
    if report.figures:
        lines += w.section("Figures")
        for fig in report.figures:
            lines += w.figure(fig)
    lines += w.section("Metadata")
    rows = outline.flatten(report.metadata)
    lines += w.metadata(rows) if rows else ["No metadata recorded."]
    lines += w.end()
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).strip() + "\n"
